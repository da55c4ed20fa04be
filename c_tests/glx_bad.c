/*
 * glx_bad.c -- bad input to GLX, and windows that change under a current context.
 *
 * Every documented GLX error must reach the program's X error handler (installed
 * with XSetErrorHandler) or come back as NULL/False; none may crash. Checks: a window
 * resized while current (the next frame has the new size), drawing to GL_FRONT of a
 * double-buffered window (shown at glFlush without a swap), GLXBadContext and BadMatch
 * from glXMakeCurrent, glXCopyContext and glXCreateContext, GLXBadDrawable for a
 * drawable that is none, and an X window destroyed while current: drawing, glFlush and
 * glXUseXFont go on without an X error, glXSwapBuffers is GLXBadCurrentWindow. The
 * swap-control extensions are not claimed (softgl has no retrace to pace swaps to),
 * and glXGetProcAddress agrees.
 * Prints one line per check; exits 0 only if all pass.
 */
#include <GL/gl.h>
#include <GL/glx.h>
#include <X11/Xlib.h>
#include <X11/Xutil.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int failures;
static int last_error, errors;

static int on_error(Display *dpy, XErrorEvent *e)
{
    (void)dpy;
    last_error = e->error_code;
    errors++;
    return 0;
}

static void check(int ok, const char *what)
{
    printf("%-62s %s\n", what, ok ? "ok" : "FAIL");
    if (!ok)
        failures++;
}

static Window make_window(Display *dpy, XVisualInfo *vi, int w, int h)
{
    XSetWindowAttributes a;
    XEvent e;
    Window root = RootWindow(dpy, vi->screen), win;
    a.colormap = XCreateColormap(dpy, root, vi->visual, AllocNone);
    a.border_pixel = 0;
    a.event_mask = StructureNotifyMask;
    win = XCreateWindow(dpy, root, 0, 0, w, h, 0, vi->depth, InputOutput, vi->visual,
                        CWColormap | CWBorderPixel | CWEventMask, &a);
    XMapWindow(dpy, win);
    do
        XNextEvent(dpy, &e);
    while (e.type != MapNotify || e.xmap.window != win);
    return win;
}

/* The green channel of the window's pixel (x, y), y counted from the top. */
static int green_at(Display *dpy, Window w, Visual *vis, int x, int y)
{
    XImage *img = XGetImage(dpy, w, x, y, 1, 1, AllPlanes, ZPixmap);
    unsigned long p, m = vis->green_mask;
    int s = 0;
    if (!img)
        return -1;
    p = XGetPixel(img, 0, 0);
    XDestroyImage(img);
    while (m && !(m & 1)) {
        m >>= 1;
        s++;
    }
    return (int)((p & vis->green_mask) >> s);
}

static void clear(float r, float g, float b)
{
    glClearColor(r, g, b, 1);
    glClear(GL_COLOR_BUFFER_BIT);
}

int main(void)
{
    int attrs[] = {GLX_RGBA, GLX_DOUBLEBUFFER, GLX_DEPTH_SIZE, 16, None};
    Display *dpy = XOpenDisplay(NULL);
    XVisualInfo *vi;
    GLXContext ctx, ctx2;
    Window win, win2;
    int eb, evb, vp[4];
    XFontStruct *font;

    if (!dpy) {
        printf("no display\n");
        return 2;
    }
    XSetErrorHandler(on_error);
    glXQueryExtension(dpy, &eb, &evb);
    vi = glXChooseVisual(dpy, DefaultScreen(dpy), attrs);
    ctx = vi ? glXCreateContext(dpy, vi, NULL, True) : NULL;
    ctx2 = vi ? glXCreateContext(dpy, vi, NULL, True) : NULL;
    if (!ctx || !ctx2) {
        printf("no visual or context\n");
        return 2;
    }
    win = make_window(dpy, vi, 64, 48);
    check(glXMakeCurrent(dpy, win, ctx), "glXMakeCurrent");

    {
        static const char *const names[][2] = {
            {"GLX_EXT_swap_control", "glXSwapIntervalEXT"},
            {"GLX_MESA_swap_control", "glXSwapIntervalMESA"},
            {"GLX_SGI_swap_control", "glXSwapIntervalSGI"},
        };
        const char *ext = glXQueryExtensionsString(dpy, DefaultScreen(dpy));
        int i, consistent = ext != NULL;
        for (i = 0; i < 3 && ext; i++)
            consistent &= !strstr(ext, names[i][0]) &&
                          glXGetProcAddress((const GLubyte *)names[i][1]) == NULL;
        check(consistent, "no swap control claimed, none found by glXGetProcAddress");
        check(glXGetProcAddress((const GLubyte *)"glXUseXFont") == (void (*)(void))glXUseXFont,
              "glXGetProcAddress(glXUseXFont)");
    }

    /* Front-buffer drawing shows at glFlush, without a swap. */
    clear(0, 0, 0);
    glXSwapBuffers(dpy, win);
    glDrawBuffer(GL_FRONT);
    clear(0, 1, 0);
    glFlush();
    check(green_at(dpy, win, vi->visual, 10, 10) == 255, "glDrawBuffer(GL_FRONT) + glFlush shows on the window");
    glDrawBuffer(GL_BACK);

    /* A resize: the next frame is the window's new size. */
    XResizeWindow(dpy, win, 100, 80);
    XSync(dpy, False);
    clear(1, 0, 0);
    glXSwapBuffers(dpy, win);
    clear(0, 1, 0);
    glXSwapBuffers(dpy, win);
    check(green_at(dpy, win, vi->visual, 95, 75) == 255, "after a resize the frame covers the new size");
    glXMakeCurrent(dpy, win, ctx);
    glGetIntegerv(GL_VIEWPORT, vp);
    check(vp[2] == 64 && vp[3] == 48, "the viewport is the program's to change (spec 2.11.1)");

    /* Bad contexts and drawables. */
    last_error = 0;
    check(!glXMakeCurrent(dpy, win, (GLXContext)&vp) && last_error == eb + 0,
          "glXMakeCurrent(no context): GLXBadContext");
    last_error = 0;
    check(!glXMakeCurrent(dpy, None, ctx) && last_error == BadMatch, "glXMakeCurrent(None, ctx): BadMatch");
    last_error = 0;
    check(!glXMakeCurrent(dpy, (GLXDrawable)0x3fffff0, ctx) && last_error == eb + 2,
          "glXMakeCurrent(no drawable): GLXBadDrawable");
    check(glXGetCurrentContext() == ctx, "the binding stays after failures");
    last_error = 0;
    glXCopyContext(dpy, ctx2, ctx2, GL_ALL_ATTRIB_BITS);
    XSync(dpy, False);
    check(last_error == BadMatch, "glXCopyContext(src == dst): BadMatch");
    last_error = 0;
    glXCopyContext(dpy, (GLXContext)&vp, ctx2, GL_ALL_ATTRIB_BITS);
    check(last_error == eb + 0, "glXCopyContext(no context): GLXBadContext");
    last_error = 0;
    check(glXCreateContext(dpy, NULL, NULL, True) == NULL, "glXCreateContext(NULL visual): NULL");
    check(glXCreateContext(dpy, vi, (GLXContext)&vp, True) == NULL && last_error == eb + 0,
          "glXCreateContext(share = no context): GLXBadContext");
    last_error = 0;
    glXDestroyContext(dpy, (GLXContext)&vp);
    check(last_error == eb + 0, "glXDestroyContext(no context): GLXBadContext");
    last_error = 0;
    glXSwapBuffers(dpy, (GLXDrawable)0x3fffff0);
    check(last_error == eb + 2, "glXSwapBuffers(no drawable): GLXBadDrawable");

    /* The window goes away while current. */
    win2 = make_window(dpy, vi, 40, 30);
    check(glXMakeCurrent(dpy, win2, ctx2), "glXMakeCurrent(second window)");
    XDestroyWindow(dpy, win2);
    XSync(dpy, False);
    errors = 0;
    clear(0, 0, 1);
    glBegin(GL_TRIANGLES);
    glVertex2f(-1, -1);
    glVertex2f(1, -1);
    glVertex2f(0, 1);
    glEnd();
    glDrawBuffer(GL_FRONT);
    glFlush();
    glFinish();
    glDrawBuffer(GL_BACK);
    font = XLoadQueryFont(dpy, "fixed");
    if (font)
        glXUseXFont(font->fid, 32, 10, glGenLists(10));
    XSync(dpy, False);
    check(errors == (font ? 1 : 0) && (!font || last_error == eb + 5),
          "drawing after XDestroyWindow: no X error (glXUseXFont: GLXBadCurrentWindow)");
    last_error = 0;
    glXSwapBuffers(dpy, win2);
    XSync(dpy, False);
    check(last_error == eb + 5, "glXSwapBuffers(destroyed window): GLXBadCurrentWindow");
    errors = 0;
    check(glXMakeCurrent(dpy, win, ctx2), "glXMakeCurrent away from the destroyed window");
    XSync(dpy, False);
    check(errors == 0, "  without an X error");

    /* Both contexts drew to `win` in turn: they share its buffers. */
    clear(0, 1, 0);
    glXMakeCurrent(dpy, win, ctx);
    {
        unsigned char px[4] = {0};
        glReadPixels(3, 3, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
        check(px[1] == 255 && px[0] == 0, "two contexts on one window share its back buffer");
    }

    glXMakeCurrent(dpy, None, NULL);
    glXDestroyContext(dpy, ctx);
    glXDestroyContext(dpy, ctx2);
    XDestroyWindow(dpy, win);
    XCloseDisplay(dpy);
    printf(failures ? "FAILED\n" : "OK\n");
    return failures != 0;
}
