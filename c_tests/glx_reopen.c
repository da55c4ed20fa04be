/* glx_reopen: a program that closes its Display and opens another (piglit does when its
 * -fbo framework falls back to a window) often gets the same Display address back and
 * the same XIDs for its new windows. softgl keeps each window's buffers by (Display,
 * XID): what it kept for the first connection must be gone, so the second window gets
 * the depth and stencil buffers of its own config, not the first window's.
 * Prints OK on success; run under an X server with DISPLAY set. */
#include <GL/glx.h>
#include <GL/gl.h>
#include <X11/Xlib.h>
#include <stdio.h>
#include <stdlib.h>

static int fail(const char *what) {
    printf("FAIL: %s\n", what);
    return 1;
}

/* Opens a display, makes a window of a config with `depth` and `stencil` bits current,
 * and reports what GL sees; `check` also clears and reads back the stencil buffer. */
static int round_trip(int depth, int stencil, int check, Window *win, Display **seen) {
    Display *dpy = XOpenDisplay(NULL);
    if (!dpy) return fail("XOpenDisplay");
    int attr[] = {GLX_RENDER_TYPE, GLX_RGBA_BIT, GLX_DRAWABLE_TYPE, GLX_WINDOW_BIT,
                  GLX_RED_SIZE, 1, GLX_DEPTH_SIZE, depth, GLX_STENCIL_SIZE, stencil,
                  GLX_DOUBLEBUFFER, True, None};
    int n = 0;
    GLXFBConfig *cfgs = glXChooseFBConfig(dpy, DefaultScreen(dpy), attr, &n);
    if (!cfgs || n == 0) return fail("glXChooseFBConfig");
    /* The first config with exactly the asked-for bits (0 means none at all). */
    GLXFBConfig cfg = NULL;
    for (int i = 0; i < n && !cfg; i++) {
        int d, s;
        glXGetFBConfigAttrib(dpy, cfgs[i], GLX_DEPTH_SIZE, &d);
        glXGetFBConfigAttrib(dpy, cfgs[i], GLX_STENCIL_SIZE, &s);
        if ((depth == 0) == (d == 0) && (stencil == 0) == (s == 0)) cfg = cfgs[i];
    }
    if (!cfg) return fail("no config with the asked-for buffers");
    XVisualInfo *vi = glXGetVisualFromFBConfig(dpy, cfg);
    XSetWindowAttributes swa = {0};
    swa.colormap = XCreateColormap(dpy, RootWindow(dpy, vi->screen), vi->visual, AllocNone);
    *win = XCreateWindow(dpy, RootWindow(dpy, vi->screen), 0, 0, 32, 32, 0, vi->depth,
                         InputOutput, vi->visual, CWColormap, &swa);
    GLXContext ctx = glXCreateNewContext(dpy, cfg, GLX_RGBA_TYPE, NULL, True);
    if (!ctx || !glXMakeCurrent(dpy, *win, ctx)) return fail("glXMakeCurrent");
    GLint d = -1, s = -1;
    glGetIntegerv(GL_DEPTH_BITS, &d);
    glGetIntegerv(GL_STENCIL_BITS, &s);
    printf("display %p window 0x%lx: depth %d stencil %d\n", (void *)dpy, *win, d, s);
    int bad = (depth == 0) != (d == 0) || (stencil == 0) != (s == 0);
    if (check && !bad) {
        glClearStencil(0x5a);
        glClear(GL_STENCIL_BUFFER_BIT);
        GLubyte v = 0;
        glReadPixels(3, 3, 1, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, &v);
        if (glGetError() != GL_NO_ERROR || v != 0x5a) bad = 1;
    }
    *seen = dpy;
    glXMakeCurrent(dpy, None, NULL);
    glXDestroyContext(dpy, ctx);
    XFree(vi);
    XFree(cfgs);
    XCloseDisplay(dpy);
    return bad ? fail("the window's buffers are not its config's") : 0;
}

int main(void) {
    Window w1, w2;
    Display *d1, *d2;
    if (round_trip(0, 0, 0, &w1, &d1)) return 1;
    if (round_trip(24, 8, 1, &w2, &d2)) return 1;
    /* Report whether the case the test is about happened (it does on Xvfb). */
    printf("same display address: %s, same window id: %s\n", d1 == d2 ? "yes" : "no",
           w1 == w2 ? "yes" : "no");
    printf("OK\n");
    return 0;
}
