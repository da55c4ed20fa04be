/*
 * glx_frames.c -- a plain Xlib + GLX program that presents frames until it is ended:
 * frame k (from 1) is cleared to the colour (10k, 255 - 10k, 128) with a white
 * triangle in its middle. Double-buffered (glXSwapBuffers) by default, single-buffered
 * (glFlush) with the argument "single". Prints the GL vendor first, so a test can tell
 * which library drew. For `softgl run --frames N --dump DIR`, which ends it.
 */
#include <GL/gl.h>
#include <GL/glx.h>
#include <X11/Xlib.h>
#include <stdio.h>
#include <string.h>

int main(int argc, char **argv)
{
    int single = argc > 1 && !strcmp(argv[1], "single");
    int dbl[] = {GLX_RGBA, GLX_DOUBLEBUFFER, GLX_RED_SIZE, 8, GLX_GREEN_SIZE, 8,
                 GLX_BLUE_SIZE, 8, None};
    int sgl[] = {GLX_RGBA, GLX_RED_SIZE, 8, GLX_GREEN_SIZE, 8, GLX_BLUE_SIZE, 8, None};
    Display *dpy = XOpenDisplay(NULL);
    XVisualInfo *vi;
    XSetWindowAttributes swa;
    Window win;
    GLXContext ctx;
    int k;
    if (!dpy)
        return 2;
    vi = glXChooseVisual(dpy, DefaultScreen(dpy), single ? sgl : dbl);
    if (!vi)
        return 3;
    swa.colormap = XCreateColormap(dpy, RootWindow(dpy, vi->screen), vi->visual, AllocNone);
    swa.border_pixel = 0;
    win = XCreateWindow(dpy, RootWindow(dpy, vi->screen), 0, 0, 64, 48, 0, vi->depth,
                        InputOutput, vi->visual, CWColormap | CWBorderPixel, &swa);
    XMapWindow(dpy, win);
    ctx = glXCreateContext(dpy, vi, NULL, True);
    if (!ctx || !glXMakeCurrent(dpy, win, ctx))
        return 4;
    printf("vendor: %s\n", (const char *)glGetString(GL_VENDOR));
    fflush(stdout);
    glViewport(0, 0, 64, 48);
    for (k = 1;; k++) {
        int c = (10 * k) % 256;
        glClearColor(c / 255.0f, (255 - c) / 255.0f, 128 / 255.0f, 1);
        glClear(GL_COLOR_BUFFER_BIT);
        glColor3f(1, 1, 1);
        glBegin(GL_TRIANGLES);
        glVertex2f(-0.5f, -0.5f);
        glVertex2f(0.5f, -0.5f);
        glVertex2f(0, 0.5f);
        glEnd();
        if (single)
            glFlush();
        else
            glXSwapBuffers(dpy, win);
        if (k > 1000)
            return 5; /* nobody ended us */
    }
}
