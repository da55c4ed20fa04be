/*
 * glx_font.c -- text with glXUseXFont, as old GLX demos draw it.
 *
 * Opens a window on $DISPLAY, turns the "fixed" font's printable glyphs and some of the
 * "cursor" font's (whose glyphs stick out left of and below their origin) into display
 * lists with glXUseXFont, draws a line of each with glCallLists, and reads the frame
 * back with glReadPixels. The same strings drawn by the X server itself with
 * XDrawString into a 1-bit pixmap must light exactly the same pixels. Prints the frame
 * as '#'/'.' rows (so the test can compare two GL implementations line by line), then
 * the error checks: without a current context glXUseXFont does nothing; with the
 * argument "softgl" also those Mesa's client-side glXUseXFont does not make: a bad font
 * is BadFont at the program's X error handler (Xlib's XQueryFont swallows the
 * server's), GLXBadContextState inside glNewList. Exits 0 only if every check passes.
 */
#include <GL/gl.h>
#include <GL/glx.h>
#include <X11/Xlib.h>
#include <X11/Xutil.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define W 260
#define H 48

static int failures;
static int last_error;

static int on_error(Display *dpy, XErrorEvent *e)
{
    (void)dpy;
    last_error = e->error_code;
    return 0;
}

static void check(int ok, const char *what)
{
    printf("%-58s %s\n", what, ok ? "ok" : "FAIL");
    if (!ok)
        failures++;
}

static const char text[] = "Hello, GLX! {x|y} 0123 ~_@";
/* Cursor-font glyphs (even codes are shapes; odd ones their masks). */
static const unsigned char cursor_glyphs[] = {0, 2, 34, 52, 58, 68, 86, 114, 150};

/* Baselines of the two lines, in GL's (bottom-up) rows. */
#define BASE1 30
#define BASE2 8

int main(int argc, char **argv)
{
    int softgl = argc > 1 && strcmp(argv[1], "softgl") == 0;
    int attrs[] = {GLX_RGBA, GLX_RED_SIZE, 8, GLX_GREEN_SIZE, 8, GLX_BLUE_SIZE, 8, GLX_DOUBLEBUFFER, None};
    Display *dpy = XOpenDisplay(NULL);
    XVisualInfo *vi;
    XSetWindowAttributes wa;
    Window win;
    GLXContext ctx;
    XFontStruct *fixed, *cursor;
    GLuint base, cbase;
    int error_base, event_base;
    static unsigned char px[W * H * 4];
    static char lit[H][W];
    Pixmap pm;
    GC gc;
    XImage *img;
    long diff = 0, count = 0;
    int x, y;

    if (!dpy) {
        printf("no display\n");
        return 2;
    }
    XSetErrorHandler(on_error);
    glXQueryExtension(dpy, &error_base, &event_base);
    vi = glXChooseVisual(dpy, DefaultScreen(dpy), attrs);
    if (!vi) {
        printf("no visual\n");
        return 2;
    }
    wa.colormap = XCreateColormap(dpy, RootWindow(dpy, vi->screen), vi->visual, AllocNone);
    wa.border_pixel = 0;
    win = XCreateWindow(dpy, RootWindow(dpy, vi->screen), 0, 0, W, H, 0, vi->depth, InputOutput,
                        vi->visual, CWColormap | CWBorderPixel, &wa);
    ctx = glXCreateContext(dpy, vi, NULL, True);
    fixed = XLoadQueryFont(dpy, "fixed");
    cursor = XLoadQueryFont(dpy, "cursor");
    if (!ctx || !fixed || !cursor) {
        printf("no context or font\n");
        return 2;
    }

    /* Without a current context: nothing happens. */
    glXUseXFont(fixed->fid, 32, 96, 1);
    check(last_error == 0, "glXUseXFont without a current context: no error");

    glXMakeCurrent(dpy, win, ctx);
    base = glGenLists(96);
    cbase = glGenLists(256);
    glXUseXFont(fixed->fid, 32, 96, base);
    glXUseXFont(cursor->fid, 0, 256, cbase);
    check(glIsList(base) && glIsList(base + 95) && glIsList(cbase + 150), "lists made");
    /* The program's unpack state is left as it was. */
    {
        GLint a = 0;
        glPixelStorei(GL_UNPACK_ALIGNMENT, 8);
        glXUseXFont(fixed->fid, 'A', 1, base + 'A' - 32);
        glGetIntegerv(GL_UNPACK_ALIGNMENT, &a);
        check(a == 8 && glGetError() == GL_NO_ERROR, "unpack state kept, no GL error");
        glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    }

    glViewport(0, 0, W, H);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, W, 0, H, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glColor3f(1, 1, 1);
    glRasterPos2i(4, BASE1);
    glListBase(base - 32);
    glCallLists((GLsizei)strlen(text), GL_UNSIGNED_BYTE, text);
    glRasterPos2i(12, BASE2);
    glListBase(cbase);
    glCallLists(sizeof cursor_glyphs, GL_UNSIGNED_BYTE, cursor_glyphs);
    glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, px);
    glXSwapBuffers(dpy, win);
    for (y = 0; y < H; y++)
        for (x = 0; x < W; x++)
            lit[H - 1 - y][x] = px[(y * W + x) * 4 + 1] > 127;

    printf("pixels:\n");
    for (y = 0; y < H; y++) {
        for (x = 0; x < W; x++)
            putchar(lit[y][x] ? '#' : '.');
        putchar('\n');
    }
    printf("end\n");

    /* The X server's own drawing of the same strings. */
    pm = XCreatePixmap(dpy, RootWindow(dpy, vi->screen), W, H, 1);
    gc = XCreateGC(dpy, pm, 0, NULL);
    XSetForeground(dpy, gc, 0);
    XFillRectangle(dpy, pm, gc, 0, 0, W, H);
    XSetForeground(dpy, gc, 1);
    XSetFont(dpy, gc, fixed->fid);
    XDrawString(dpy, pm, gc, 4, H - BASE1, text, (int)strlen(text));
    XSetFont(dpy, gc, cursor->fid);
    XDrawString(dpy, pm, gc, 12, H - BASE2, (const char *)cursor_glyphs, sizeof cursor_glyphs);
    img = XGetImage(dpy, pm, 0, 0, W, H, 1, XYPixmap);
    for (y = 0; y < H; y++)
        for (x = 0; x < W; x++) {
            int want = XGetPixel(img, x, y) != 0;
            count += want;
            diff += want != lit[y][x];
        }
    printf("lit by X: %ld, differing: %ld\n", count, diff);
    check(count > 200 && diff == 0, "glyphs light the pixels XDrawString lights");

    /* Errors. */
    if (softgl) {
        last_error = 0;
        glXUseXFont((Font)0x7ffff0, 32, 4, base);
        XSync(dpy, False);
        check(last_error == BadFont, "a bad font: BadFont");
        last_error = 0;
        glNewList(base, GL_COMPILE);
        glXUseXFont(fixed->fid, 32, 4, base);
        glEndList();
        check(last_error == error_base + 1, "inside glNewList: GLXBadContextState");
        last_error = 0;
        glXUseXFont(fixed->fid, 0x7ffffff0, 20, base);
        check(last_error == 0 && glGetError() == GL_NO_ERROR, "codes outside the font: empty lists");
    }

    glXMakeCurrent(dpy, None, NULL);
    glXDestroyContext(dpy, ctx);
    XFreePixmap(dpy, pm);
    XFreeGC(dpy, gc);
    XDestroyImage(img);
    XFreeFont(dpy, fixed);
    XFreeFont(dpy, cursor);
    XDestroyWindow(dpy, win);
    XCloseDisplay(dpy);
    printf(failures ? "FAILED\n" : "OK\n");
    return failures != 0;
}
