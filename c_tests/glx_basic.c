/*
 * glx_basic.c -- a GLX program, as a user writes one, checked against OSMesa.
 *
 * Built with -lGL -lOSMesa, both of which name softgl. It opens a window on $DISPLAY,
 * draws a scene through GLX, swaps, reads the window back with XGetImage and compares
 * it with the same scene rendered by OSMesa into memory: they must be equal. Then it
 * resizes the window and checks the frame follows; draws into a single-buffered
 * window (shown at glFlush), a GLX pixmap (read back with XGetImage) and a pbuffer
 * (whose pixels must survive a switch to another drawable); checks
 * glXCreateContextAttribsARB, glXCopyContext, glXQueryDrawable, glXGetProcAddress and
 * the errors of bad drawables and contexts, which must reach our X error handler.
 * Prints one line per check; exits 0 only if all pass.
 */
#include <GL/glx.h>
#include <GL/osmesa.h>
#include <X11/Xlib.h>
#include <X11/Xutil.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#ifndef GLX_CONTEXT_MAJOR_VERSION_ARB
#define GLX_CONTEXT_MAJOR_VERSION_ARB 0x2091
#define GLX_CONTEXT_MINOR_VERSION_ARB 0x2092
#define GLX_CONTEXT_PROFILE_MASK_ARB 0x9126
#define GLX_CONTEXT_CORE_PROFILE_BIT_ARB 0x1
#define GLX_CONTEXT_COMPATIBILITY_PROFILE_BIT_ARB 0x2
#endif
#define GLX_CONTEXT_ES2_PROFILE_BIT 0x4

typedef GLXContext (*CreateAttribs)(Display *, GLXFBConfig, GLXContext, Bool, const int *);

static int failures;
static int last_error; /* error_code of the last X error our handler saw */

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

/* The scene: a smooth triangle behind a depth-tested flat quad, sized by the viewport. */
static void scene(int w, int h)
{
    glViewport(0, 0, w, h);
    glClearColor(0.1f, 0.2f, 0.3f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1, 1, -1, 1, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glShadeModel(GL_SMOOTH);
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0);
    glVertex3f(-0.9f, -0.9f, 0.5f);
    glColor3f(0, 1, 0);
    glVertex3f(0.9f, -0.8f, 0.5f);
    glColor3f(0, 0, 1);
    glVertex3f(0.0f, 0.9f, 0.5f);
    glEnd();
    glColor3f(1, 1, 0);
    glBegin(GL_QUADS);
    glVertex3f(-0.5f, -0.3f, 0.0f);
    glVertex3f(0.4f, -0.3f, 0.0f);
    glVertex3f(0.4f, 0.3f, 0.0f);
    glVertex3f(-0.5f, 0.3f, 0.0f);
    glEnd();
}

/* The scene rendered by OSMesa, top row first, RGBA. */
static unsigned char *osmesa_scene(int w, int h)
{
    OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    unsigned char *buf = calloc((size_t)w * h, 4);
    if (!c || !buf || !OSMesaMakeCurrent(c, buf, GL_UNSIGNED_BYTE, w, h))
        return NULL;
    OSMesaPixelStore(OSMESA_Y_UP, 0);
    scene(w, h);
    glFinish();
    OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
    OSMesaDestroyContext(c);
    return buf;
}

static int shift_of(unsigned long m)
{
    int s = 0;
    while (m && !(m & 1)) {
        m >>= 1;
        s++;
    }
    return s;
}

/* Pixels of `d` that differ from `ref` in red, green or blue. */
static long differing(Display *dpy, Drawable d, Visual *vis, int w, int h, const unsigned char *ref)
{
    XImage *img = XGetImage(dpy, d, 0, 0, w, h, AllPlanes, ZPixmap);
    long bad = 0;
    int x, y;
    if (!img)
        return -1;
    for (y = 0; y < h; y++)
        for (x = 0; x < w; x++) {
            unsigned long p = XGetPixel(img, x, y);
            const unsigned char *r = ref + ((size_t)y * w + x) * 4;
            if (((p & vis->red_mask) >> shift_of(vis->red_mask)) != r[0] ||
                ((p & vis->green_mask) >> shift_of(vis->green_mask)) != r[1] ||
                ((p & vis->blue_mask) >> shift_of(vis->blue_mask)) != r[2])
                bad++;
        }
    XDestroyImage(img);
    return bad;
}

static void wait_map(Display *dpy, Window w)
{
    XEvent e;
    do
        XNextEvent(dpy, &e);
    while (e.type != MapNotify || e.xmap.window != w);
}

static Window make_window(Display *dpy, XVisualInfo *vi, int w, int h)
{
    XSetWindowAttributes a;
    Window root = RootWindow(dpy, vi->screen), win;
    a.colormap = XCreateColormap(dpy, root, vi->visual, AllocNone);
    a.background_pixel = 0;
    a.border_pixel = 0;
    a.event_mask = StructureNotifyMask;
    win = XCreateWindow(dpy, root, 0, 0, w, h, 0, vi->depth, InputOutput, vi->visual,
                        CWColormap | CWBackPixel | CWBorderPixel | CWEventMask, &a);
    XMapWindow(dpy, win);
    wait_map(dpy, win);
    return win;
}

static void compare_with_osmesa(Display *dpy, Drawable d, Visual *vis, int w, int h, const char *what)
{
    /* OSMesaMakeCurrent replaces the thread's GLX binding: note it, to restore it. */
    GLXContext ctx = glXGetCurrentContext();
    GLXDrawable draw = glXGetCurrentDrawable(), read = glXGetCurrentReadDrawable();
    unsigned char *ref = osmesa_scene(w, h);
    long bad = ref ? differing(dpy, d, vis, w, h, ref) : -1;
    char line[128];
    if (ctx)
        glXMakeContextCurrent(dpy, draw, read, ctx);
    snprintf(line, sizeof line, "%s: %ldx%ld, %ld pixels differ from OSMesa", what, (long)w,
             (long)h, bad);
    check(bad == 0, line);
    free(ref);
}

int main(void)
{
    Display *dpy = XOpenDisplay(NULL);
    int major = 0, minor = 0, n = 0, error_base = 0, event_base = 0;
    int dbl[] = {GLX_RGBA, GLX_DOUBLEBUFFER, GLX_RED_SIZE, 1, GLX_DEPTH_SIZE, 1, None};
    int sgl[] = {GLX_RGBA, GLX_RED_SIZE, 1, GLX_STENCIL_SIZE, 0, GLX_DEPTH_SIZE, 1, None};
    XVisualInfo *vi, *vs;
    GLXContext ctx, ctx2;
    Window win, win2;
    int value = 0;
    unsigned int uval = 0;

    if (!dpy) {
        printf("cannot open display\n");
        return 2;
    }
    XSetErrorHandler(on_error);

    check(glXQueryExtension(dpy, NULL, NULL), "glXQueryExtension with NULL out-pointers");
    check(glXQueryExtension(dpy, &error_base, &event_base), "glXQueryExtension");
    check(glXQueryVersion(dpy, &major, &minor) && major == 1 && minor == 4,
          "glXQueryVersion is 1.4");
    check(glXGetClientString(dpy, GLX_VENDOR) && glXQueryServerString(dpy, 0, GLX_EXTENSIONS) &&
              glXQueryExtensionsString(dpy, 0) && glXGetClientString(dpy, 12345),
          "GLX strings are never NULL");

    /* A double-buffered window: draw, swap, read back. */
    vi = glXChooseVisual(dpy, DefaultScreen(dpy), dbl);
    check(vi != NULL, "glXChooseVisual(double, depth)");
    if (!vi)
        return 1;
    check(glXGetConfig(dpy, vi, GLX_DOUBLEBUFFER, &value) == 0 && value == 1,
          "glXGetConfig GLX_DOUBLEBUFFER");
    check(glXGetConfig(dpy, vi, GLX_DEPTH_SIZE, &value) == 0 && value >= 1,
          "glXGetConfig GLX_DEPTH_SIZE");
    check(glXGetConfig(dpy, vi, GLX_RGBA, &value) == 0 && value == 1, "glXGetConfig GLX_RGBA");
    ctx = glXCreateContext(dpy, vi, NULL, True);
    check(ctx != NULL && glXIsDirect(dpy, ctx), "glXCreateContext, direct");
    win = make_window(dpy, vi, 96, 64);
    check(glXMakeCurrent(dpy, win, ctx), "glXMakeCurrent");
    check(glXGetCurrentContext() == ctx && glXGetCurrentDrawable() == win &&
              glXGetCurrentReadDrawable() == win && glXGetCurrentDisplay() == dpy,
          "glXGetCurrent*");
    scene(96, 64);
    glXSwapBuffers(dpy, win);
    XSync(dpy, False);
    compare_with_osmesa(dpy, win, vi->visual, 96, 64, "window after glXSwapBuffers");

    /* Follow a resize: the next frame has the window's new size. */
    XResizeWindow(dpy, win, 130, 70);
    XSync(dpy, False);
    glXSwapBuffers(dpy, win); /* notices the new size */
    scene(130, 70);
    glXSwapBuffers(dpy, win);
    XSync(dpy, False);
    compare_with_osmesa(dpy, win, vi->visual, 130, 70, "resized window");

    /* Single-buffered: glFlush shows the drawing. */
    vs = glXChooseVisual(dpy, DefaultScreen(dpy), sgl);
    check(vs && glXGetConfig(dpy, vs, GLX_DOUBLEBUFFER, &value) == 0 && value == 0,
          "glXChooseVisual(single) is single-buffered");
    ctx2 = glXCreateContext(dpy, vs, NULL, True);
    win2 = make_window(dpy, vs, 50, 40);
    check(glXMakeCurrent(dpy, win2, ctx2), "glXMakeCurrent(single-buffered)");
    scene(50, 40);
    glFlush();
    XSync(dpy, False);
    compare_with_osmesa(dpy, win2, vs->visual, 50, 40, "single-buffered window after glFlush");

    /* glXCopyContext copies attribute groups into a context current nowhere. */
    glXMakeCurrent(dpy, win, ctx);
    glClearColor(0.25f, 0.5f, 0.75f, 1.0f);
    glXCopyContext(dpy, ctx, ctx2, GL_COLOR_BUFFER_BIT);
    glXMakeCurrent(dpy, win2, ctx2);
    {
        GLfloat cc[4];
        glGetFloatv(GL_COLOR_CLEAR_VALUE, cc);
        check(cc[0] == 0.25f && cc[1] == 0.5f && cc[2] == 0.75f,
              "glXCopyContext(GL_COLOR_BUFFER_BIT) copies the clear colour");
    }
    last_error = 0;
    glXCopyContext(dpy, ctx, ctx2, GL_ALL_ATTRIB_BITS); /* ctx2 is current: BadAccess */
    XSync(dpy, False);
    check(last_error == BadAccess, "glXCopyContext into a current context: BadAccess");
    /* The colour-buffer group came from a double-buffered context, so it carried
     * GL_DRAW_BUFFER = GL_BACK; this context's drawables have only a front buffer. */
    glDrawBuffer(GL_FRONT);
    glReadBuffer(GL_FRONT);

    /* A GLX pixmap. */
    {
        Pixmap pm = XCreatePixmap(dpy, RootWindow(dpy, vs->screen), 40, 30, vs->depth);
        GLXPixmap gp = glXCreateGLXPixmap(dpy, vs, pm);
        check(gp != 0 && glXMakeCurrent(dpy, gp, ctx2), "glXCreateGLXPixmap, glXMakeCurrent");
        scene(40, 30);
        glFinish();
        XSync(dpy, False);
        compare_with_osmesa(dpy, pm, vs->visual, 40, 30, "GLX pixmap after glFinish");
        glXMakeCurrent(dpy, None, NULL);
        glXDestroyGLXPixmap(dpy, gp);
        XFreePixmap(dpy, pm);
    }

    /* GLX 1.3: FBConfigs, a pbuffer whose pixels outlive a switch of drawable. */
    {
        int pattr[] = {GLX_DRAWABLE_TYPE, GLX_PBUFFER_BIT, GLX_RENDER_TYPE, GLX_RGBA_BIT,
                       GLX_DEPTH_SIZE, 16, None};
        int pb_size[] = {GLX_PBUFFER_WIDTH, 33, GLX_PBUFFER_HEIGHT, 17, None};
        GLXFBConfig *cfgs = glXChooseFBConfig(dpy, DefaultScreen(dpy), pattr, &n);
        GLXFBConfig *all;
        int total = 0, id = 0;
        check(cfgs && n > 0, "glXChooseFBConfig(pbuffer, depth 16)");
        all = glXGetFBConfigs(dpy, DefaultScreen(dpy), &total);
        check(all && total >= n, "glXGetFBConfigs");
        if (cfgs && n > 0) {
            GLXContext pc = glXCreateNewContext(dpy, cfgs[0], GLX_RGBA_TYPE, NULL, True);
            GLXPbuffer pb = glXCreatePbuffer(dpy, cfgs[0], pb_size);
            unsigned char px[4] = {0};
            XVisualInfo *fv = glXGetVisualFromFBConfig(dpy, cfgs[0]);
            check(fv != NULL, "glXGetVisualFromFBConfig");
            check(glXGetFBConfigAttrib(dpy, cfgs[0], GLX_DEPTH_SIZE, &value) == Success &&
                      value >= 16,
                  "glXGetFBConfigAttrib GLX_DEPTH_SIZE");
            check(glXGetFBConfigAttrib(dpy, cfgs[0], 0x7777, &value) == GLX_BAD_ATTRIBUTE,
                  "glXGetFBConfigAttrib(unknown): GLX_BAD_ATTRIBUTE");
            check(pc && pb && glXMakeContextCurrent(dpy, pb, pb, pc), "pbuffer current");
            glXQueryDrawable(dpy, pb, GLX_WIDTH, &uval);
            check(uval == 33, "glXQueryDrawable GLX_WIDTH of the pbuffer");
            glXQueryContext(dpy, pc, GLX_FBCONFIG_ID, &value);
            glXGetFBConfigAttrib(dpy, cfgs[0], GLX_FBCONFIG_ID, &id);
            check(value == id, "glXQueryContext GLX_FBCONFIG_ID");
            glClearColor(1, 0, 1, 1);
            glClear(GL_COLOR_BUFFER_BIT);
            /* Away to a window (of a compatible config) and back. */
            if (fv) {
                Window w3 = make_window(dpy, fv, 20, 20);
                glXMakeContextCurrent(dpy, w3, w3, pc);
                glClearColor(0, 1, 0, 1);
                glClear(GL_COLOR_BUFFER_BIT);
                glXMakeContextCurrent(dpy, pb, pb, pc);
                XFree(fv);
            }
            glReadPixels(5, 5, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
            check(px[0] == 255 && px[1] == 0 && px[2] == 255,
                  "pbuffer keeps its pixels across a switch of drawable");
            glXMakeContextCurrent(dpy, None, None, NULL);
            glXDestroyPbuffer(dpy, pb);
            glXDestroyContext(dpy, pc);
        }
        XFree(cfgs);
        XFree(all);
    }

    /* GLX_ARB_create_context. */
    {
        CreateAttribs create =
            (CreateAttribs)glXGetProcAddressARB((const GLubyte *)"glXCreateContextAttribsARB");
        int pattr[] = {GLX_DRAWABLE_TYPE, GLX_WINDOW_BIT, GLX_DOUBLEBUFFER, True, None};
        int compat[] = {GLX_CONTEXT_MAJOR_VERSION_ARB, 1, GLX_CONTEXT_MINOR_VERSION_ARB, 5, None};
        int core[] = {GLX_CONTEXT_MAJOR_VERSION_ARB, 3, GLX_CONTEXT_MINOR_VERSION_ARB, 3,
                      GLX_CONTEXT_PROFILE_MASK_ARB, GLX_CONTEXT_CORE_PROFILE_BIT_ARB, None};
        int es[] = {GLX_CONTEXT_MAJOR_VERSION_ARB, 2, GLX_CONTEXT_PROFILE_MASK_ARB,
                    GLX_CONTEXT_ES2_PROFILE_BIT, None};
        int nonsense[] = {GLX_CONTEXT_MAJOR_VERSION_ARB, 1, GLX_CONTEXT_MINOR_VERSION_ARB, 7, None};
        GLXFBConfig *cfgs = glXChooseFBConfig(dpy, DefaultScreen(dpy), pattr, &n);
        GLXContext c;
        check(create != NULL && cfgs != NULL, "glXGetProcAddressARB(glXCreateContextAttribsARB)");
        if (create && cfgs) {
            c = create(dpy, cfgs[0], NULL, True, compat);
            check(c != NULL, "glXCreateContextAttribsARB 1.5 compatibility");
            if (c)
                glXDestroyContext(dpy, c);
            last_error = 0;
            c = create(dpy, cfgs[0], NULL, True, core);
            XSync(dpy, False);
            check(c == NULL && last_error == error_base + 9,
                  "3.3 core: NULL and GLXBadFBConfig");
            last_error = 0;
            c = create(dpy, cfgs[0], NULL, True, es);
            check(c == NULL && last_error == error_base + 13, "ES2 profile: GLXBadProfileARB");
            last_error = 0;
            c = create(dpy, cfgs[0], NULL, True, nonsense);
            check(c == NULL && last_error == BadMatch, "version 1.7: BadMatch");
        }
        XFree(cfgs);
    }

    /* Bad visuals, configs, contexts and drawables: GLX's errors, NULL or False. */
    {
        XVisualInfo bogus = *vi;
        int bad_attr[] = {0x7777, 1, None};
        int pb_bad[] = {GLX_PBUFFER_WIDTH, 4, 0x7777, 1, None};
        GLXFBConfig *cfgs = glXGetFBConfigs(dpy, DefaultScreen(dpy), &n);
        bogus.visualid = 0x7fffffff;
        check(glXGetConfig(dpy, &bogus, GLX_RGBA, &value) == GLX_BAD_VISUAL,
              "glXGetConfig(unknown visual): GLX_BAD_VISUAL");
        last_error = 0;
        check(glXCreateContext(dpy, &bogus, NULL, True) == NULL && last_error == BadValue,
              "glXCreateContext(unknown visual): NULL and BadValue");
        last_error = 0;
        check(glXCreateContext(dpy, vi, (GLXContext)&bogus, True) == NULL &&
                  last_error == error_base + 0,
              "glXCreateContext(bad share list): NULL and GLXBadContext");
        last_error = 0;
        check(glXCreateNewContext(dpy, (GLXFBConfig)&bogus, GLX_RGBA_TYPE, NULL, True) == NULL &&
                  last_error == error_base + 9,
              "glXCreateNewContext(bad config): NULL and GLXBadFBConfig");
        check(glXChooseFBConfig(dpy, DefaultScreen(dpy), bad_attr, &n) == NULL,
              "glXChooseFBConfig(unknown attribute): NULL");
        check(glXChooseVisual(dpy, DefaultScreen(dpy), bad_attr) == NULL,
              "glXChooseVisual(unknown attribute): NULL");
        last_error = 0;
        check(cfgs && glXCreatePbuffer(dpy, cfgs[0], pb_bad) == None && last_error == BadValue,
              "glXCreatePbuffer(unknown attribute): None and BadValue");
        last_error = 0;
        glXDestroyPbuffer(dpy, (GLXPbuffer)0x7ffffff1);
        XSync(dpy, False);
        check(last_error == error_base + 10, "glXDestroyPbuffer(bad): GLXBadPbuffer");
        last_error = 0;
        glXQueryDrawable(dpy, (GLXDrawable)0x7ffffff2, GLX_WIDTH, &uval);
        check(last_error == error_base + 2, "glXQueryDrawable(bad): GLXBadDrawable");
        last_error = 0;
        glXDestroyContext(dpy, (GLXContext)&bogus);
        check(last_error == error_base + 0, "glXDestroyContext(bad): GLXBadContext");
        check(glXGetFBConfigs(dpy, 99, &n) == NULL && n == 0, "glXGetFBConfigs(bad screen): NULL");
        XFree(cfgs);
    }

    /* Bad input reaches the error handler, never a crash. */
    glXMakeCurrent(dpy, win, ctx);
    last_error = 0;
    check(!glXMakeCurrent(dpy, (GLXDrawable)0x7ffffff0, ctx) &&
              last_error == error_base + 2,
          "glXMakeCurrent(bad drawable): False and GLXBadDrawable");
    check(glXGetCurrentContext() == ctx, "the previous binding stays after a failed MakeCurrent");
    last_error = 0;
    check(!glXMakeCurrent(dpy, win, (GLXContext)&value) && last_error == error_base + 0,
          "glXMakeCurrent(bad context): False and GLXBadContext");
    check(glXGetProcAddress((const GLubyte *)"glXSwapBuffers") == (void (*)(void))glXSwapBuffers &&
              glXGetProcAddress((const GLubyte *)"glEnable") == (void (*)(void))glEnable &&
              glXGetProcAddress((const GLubyte *)"glNoSuchFunction") == NULL,
          "glXGetProcAddress finds GL and GLX functions, not others");

    /* GLX 1.3 windows, and a window destroyed while current. */
    {
        int wattr[] = {GLX_DRAWABLE_TYPE, GLX_WINDOW_BIT, GLX_DOUBLEBUFFER, True, GLX_DEPTH_SIZE, 24,
                       None};
        GLXFBConfig *cfgs = glXChooseFBConfig(dpy, DefaultScreen(dpy), wattr, &n);
        XVisualInfo *fv = cfgs ? glXGetVisualFromFBConfig(dpy, cfgs[0]) : NULL;
        if (fv) {
            Window xw = make_window(dpy, fv, 64, 32);
            GLXWindow gw = glXCreateWindow(dpy, cfgs[0], xw, NULL);
            GLXContext wc = glXCreateNewContext(dpy, cfgs[0], GLX_RGBA_TYPE, ctx, True);
            check(gw && wc && glXMakeContextCurrent(dpy, gw, gw, wc),
                  "glXCreateWindow, glXCreateNewContext sharing, current");
            uval = 0;
            glXQueryDrawable(dpy, gw, GLX_HEIGHT, &uval);
            check(uval == 32, "glXQueryDrawable GLX_HEIGHT of a GLXWindow");
            last_error = 0;
            glXCreateWindow(dpy, cfgs[0], xw, NULL);
            XSync(dpy, False);
            check(last_error == BadAlloc, "a second glXCreateWindow on one window: BadAlloc");
            scene(64, 32);
            glXSwapBuffers(dpy, gw);
            XSync(dpy, False);
            compare_with_osmesa(dpy, xw, fv->visual, 64, 32, "GLXWindow after glXSwapBuffers");
            glXMakeContextCurrent(dpy, None, None, NULL);
            glXDestroyWindow(dpy, gw);
            /* Destroyed while current: the swap reports GLXBadCurrentWindow. */
            glXMakeCurrent(dpy, xw, wc);
            XDestroyWindow(dpy, xw);
            XSync(dpy, False);
            last_error = 0;
            glXSwapBuffers(dpy, xw);
            XSync(dpy, False);
            check(last_error == error_base + 5,
                  "glXSwapBuffers on a destroyed current window: GLXBadCurrentWindow");
            glXMakeCurrent(dpy, None, NULL);
            glXDestroyContext(dpy, wc);
            XFree(fv);
        } else
            check(0, "glXGetVisualFromFBConfig(double, depth 24)");
        XFree(cfgs);
    }

    glXMakeCurrent(dpy, None, NULL);
    check(glXGetCurrentContext() == NULL, "released");
    glXDestroyContext(dpy, ctx);
    glXDestroyContext(dpy, ctx2);
    XFree(vi);
    XFree(vs);
    XCloseDisplay(dpy);
    printf("%s\n", failures ? "FAIL" : "OK");
    return failures ? 1 : 0;
}
