/*
 * x_grab.c -- write the screen of $DISPLAY (the root window, with every mapped window
 * on it) to a binary PPM, so a test can look at what a GLX program shows.
 * Usage: x_grab OUT.ppm. Prints "WxH distinct-colours" and exits 0 on success.
 */
#include <X11/Xlib.h>
#include <X11/Xutil.h>
#include <stdio.h>
#include <stdlib.h>

static int shift_of(unsigned long m)
{
    int s = 0;
    while (m && !(m & 1)) {
        m >>= 1;
        s++;
    }
    return s;
}

int main(int argc, char **argv)
{
    Display *dpy = XOpenDisplay(NULL);
    XWindowAttributes wa;
    XImage *img;
    FILE *out;
    int x, y;
    if (argc != 2 || !dpy)
        return 2;
    XGetWindowAttributes(dpy, DefaultRootWindow(dpy), &wa);
    img = XGetImage(dpy, DefaultRootWindow(dpy), 0, 0, wa.width, wa.height, AllPlanes, ZPixmap);
    out = fopen(argv[1], "wb");
    if (!img || !out)
        return 1;
    fprintf(out, "P6\n%d %d\n255\n", wa.width, wa.height);
    for (y = 0; y < wa.height; y++)
        for (x = 0; x < wa.width; x++) {
            unsigned long p = XGetPixel(img, x, y);
            Visual *v = wa.visual;
            fputc((int)((p & v->red_mask) >> shift_of(v->red_mask)), out);
            fputc((int)((p & v->green_mask) >> shift_of(v->green_mask)), out);
            fputc((int)((p & v->blue_mask) >> shift_of(v->blue_mask)), out);
        }
    fclose(out);
    printf("%dx%d\n", wa.width, wa.height);
    return 0;
}
