/* Renders a small scene through EGL with no window system and writes it as a binary PPM.
 *
 * Usage: egl_render MODE OUT.ppm
 *   device       eglQueryDevicesEXT + eglGetPlatformDisplayEXT(EGL_PLATFORM_DEVICE_EXT),
 *                a context made current with no surface, drawing into a framebuffer
 *                object (as MuJoCo's MUJOCO_GL=egl does)
 *   surfaceless  eglGetPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA), no surface, FBO
 *   pbuffer      the surfaceless platform, drawing into a 64x48 pbuffer surface
 *   x11          eglGetPlatformDisplay(EGL_PLATFORM_X11_KHR, XOpenDisplay(NULL)), a 64x48
 *                X window surface (eglCreatePlatformWindowSurface), shown by
 *                eglSwapBuffers and read back from the X server (XGetImage)
 *   x11-default  eglGetDisplay(EGL_DEFAULT_DISPLAY) with DISPLAY set, eglCreateWindowSurface
 *
 * The scene: smooth-shaded triangles under the depth test, a lit sphere-like fan and a
 * textured quad (a checker, GL_NEAREST), GL 1.x fixed function. Built against the
 * system's EGL and GL headers, linked with -lEGL -lOpenGL -lX11: which EGL it reaches
 * is up to LD_LIBRARY_PATH (Mesa's through glvnd, or softgl by those names).
 */
#include <X11/Xlib.h>
#include <X11/Xutil.h>
#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/gl.h>
#include <GL/glext.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define W 64
#define H 48

static void die(const char *what)
{
    fprintf(stderr, "egl_render: %s failed (EGL error 0x%x)\n", what, eglGetError());
    exit(1);
}

static void draw_scene(void)
{
    static GLubyte checker[8 * 8 * 4];
    GLuint tex;
    int i, j;

    glViewport(0, 0, W, H);
    glClearColor(0.1f, 0.2f, 0.3f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1, 1, -1, 1, -2, 2);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    glShadeModel(GL_SMOOTH);
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0); glVertex3f(-0.9f, -0.9f, 0.5f);
    glColor3f(0, 1, 0); glVertex3f(0.9f, -0.7f, -0.5f);
    glColor3f(0, 0, 1); glVertex3f(0.0f, 0.9f, 0.0f);
    glColor3f(1, 1, 0); glVertex3f(-0.9f, 0.5f, -0.2f);
    glColor3f(1, 0, 1); glVertex3f(0.2f, -0.9f, -0.2f);
    glColor3f(0, 1, 1); glVertex3f(0.9f, 0.8f, -0.2f);
    glEnd();

    /* A lit fan. */
    {
        GLfloat pos[] = {0.5f, 0.5f, 1.0f, 0.0f};
        GLfloat diffuse[] = {0.9f, 0.8f, 0.6f, 1.0f};
        glEnable(GL_LIGHTING);
        glEnable(GL_LIGHT0);
        glLightfv(GL_LIGHT0, GL_POSITION, pos);
        glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, diffuse);
        glBegin(GL_TRIANGLE_FAN);
        glNormal3f(0, 0, 1);
        glVertex3f(-0.5f, -0.3f, 0.8f);
        for (i = 0; i <= 12; i++) {
            float a = (float)i / 12.0f * 6.2831853f;
            glNormal3f(cosf(a) * 0.8f, sinf(a) * 0.8f, 0.6f);
            glVertex3f(-0.5f + 0.35f * cosf(a), -0.3f + 0.35f * sinf(a), 0.8f);
        }
        glEnd();
        glDisable(GL_LIGHTING);
    }

    /* A textured quad. */
    for (i = 0; i < 8; i++)
        for (j = 0; j < 8; j++) {
            GLubyte *p = checker + 4 * (i * 8 + j);
            int on = (i + j) & 1;
            p[0] = on ? 240 : 30;
            p[1] = on ? 200 : 60;
            p[2] = on ? 40 : 200;
            p[3] = 255;
        }
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, checker);
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glBegin(GL_QUADS);
    glTexCoord2f(0, 0); glVertex3f(0.2f, -0.8f, 0.9f);
    glTexCoord2f(1, 0); glVertex3f(0.85f, -0.8f, 0.9f);
    glTexCoord2f(1, 1); glVertex3f(0.85f, -0.1f, 0.9f);
    glTexCoord2f(0, 1); glVertex3f(0.2f, -0.1f, 0.9f);
    glEnd();
    glDisable(GL_TEXTURE_2D);
    glDeleteTextures(1, &tex);
}

static void write_ppm(const char *path)
{
    static GLubyte px[W * H * 4];
    FILE *f;
    int x, y;
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, px);
    if (glGetError() != GL_NO_ERROR) {
        fprintf(stderr, "egl_render: a GL error\n");
        exit(1);
    }
    f = fopen(path, "wb");
    if (!f)
        exit(1);
    fprintf(f, "P6\n%d %d\n255\n", W, H);
    for (y = H - 1; y >= 0; y--)
        for (x = 0; x < W; x++)
            fwrite(px + 4 * (y * W + x), 1, 3, f);
    fclose(f);
}

/* The window's pixels as the X server has them. */
static void write_window_ppm(Display *x, Window win, const char *path)
{
    XImage *img = XGetImage(x, win, 0, 0, W, H, AllPlanes, ZPixmap);
    FILE *f;
    int px, py;
    if (!img) {
        fprintf(stderr, "egl_render: XGetImage failed\n");
        exit(1);
    }
    f = fopen(path, "wb");
    if (!f)
        exit(1);
    fprintf(f, "P6\n%d %d\n255\n", W, H);
    for (py = 0; py < H; py++)
        for (px = 0; px < W; px++) {
            unsigned long p = XGetPixel(img, px, py);
            unsigned char rgb[3] = {(unsigned char)((p & img->red_mask) >> 16),
                                    (unsigned char)((p & img->green_mask) >> 8),
                                    (unsigned char)(p & img->blue_mask)};
            fwrite(rgb, 1, 3, f);
        }
    fclose(f);
    XDestroyImage(img);
}

/* A mapped 64x48 window of the visual EGL's config names. */
static Window make_window(Display *x, EGLDisplay dpy, EGLConfig config)
{
    XVisualInfo tmpl, *vi;
    XSetWindowAttributes attr;
    XEvent ev;
    EGLint vid;
    int n;
    Window root = RootWindow(x, DefaultScreen(x)), win;
    if (!eglGetConfigAttrib(dpy, config, EGL_NATIVE_VISUAL_ID, &vid))
        die("eglGetConfigAttrib(EGL_NATIVE_VISUAL_ID)");
    tmpl.visualid = (VisualID)vid;
    vi = XGetVisualInfo(x, VisualIDMask, &tmpl, &n);
    if (!vi) {
        fprintf(stderr, "egl_render: no X visual 0x%x\n", vid);
        exit(1);
    }
    attr.colormap = XCreateColormap(x, root, vi->visual, AllocNone);
    attr.background_pixel = 0;
    attr.border_pixel = 0;
    attr.event_mask = StructureNotifyMask;
    win = XCreateWindow(x, root, 0, 0, W, H, 0, vi->depth, InputOutput, vi->visual,
                        CWColormap | CWBackPixel | CWBorderPixel | CWEventMask, &attr);
    XFree(vi);
    XMapWindow(x, win);
    /* Drawing before the window is viewable would be lost. */
    do
        XWindowEvent(x, win, StructureNotifyMask, &ev);
    while (ev.type != MapNotify);
    return win;
}

int main(int argc, char **argv)
{
    static const EGLint config_attribs[] = {
        EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8, EGL_ALPHA_SIZE, 8,
        EGL_DEPTH_SIZE, 24, EGL_STENCIL_SIZE, 8,
        EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT,
        EGL_NONE};
    static const EGLint window_config_attribs[] = {
        EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8,
        EGL_DEPTH_SIZE, 24, EGL_STENCIL_SIZE, 8,
        EGL_SURFACE_TYPE, EGL_WINDOW_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT,
        EGL_NONE};
    static const EGLint pbuffer_attribs[] = {EGL_WIDTH, W, EGL_HEIGHT, H, EGL_NONE};
    Display *x = NULL;
    Window win = 0;
    int x11 = strncmp(argv[argc > 1 ? 1 : 0], "x11", 3) == 0;
    const char *mode;
    EGLDisplay dpy;
    EGLConfig config;
    EGLContext ctx;
    EGLSurface surface = EGL_NO_SURFACE;
    EGLint n, major, minor;
    int use_fbo;

    if (argc != 3) {
        fprintf(stderr, "usage: egl_render device|surfaceless|pbuffer|x11|x11-default OUT.ppm\n");
        return 2;
    }
    mode = argv[1];
    if (strcmp(mode, "device") == 0) {
        PFNEGLQUERYDEVICESEXTPROC query_devices =
            (PFNEGLQUERYDEVICESEXTPROC)eglGetProcAddress("eglQueryDevicesEXT");
        PFNEGLGETPLATFORMDISPLAYEXTPROC get_display =
            (PFNEGLGETPLATFORMDISPLAYEXTPROC)eglGetProcAddress("eglGetPlatformDisplayEXT");
        EGLDeviceEXT devices[4];
        if (!query_devices || !get_display)
            die("eglGetProcAddress");
        if (!query_devices(4, devices, &n) || n < 1)
            die("eglQueryDevicesEXT");
        dpy = get_display(EGL_PLATFORM_DEVICE_EXT, devices[0], NULL);
    } else if (strcmp(mode, "x11") == 0) {
        x = XOpenDisplay(NULL);
        if (!x)
            die("XOpenDisplay");
        dpy = eglGetPlatformDisplay(EGL_PLATFORM_X11_KHR, x, NULL);
    } else if (strcmp(mode, "x11-default") == 0) {
        x = XOpenDisplay(NULL);
        if (!x)
            die("XOpenDisplay");
        dpy = eglGetDisplay(EGL_DEFAULT_DISPLAY);
    } else {
        dpy = eglGetPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, NULL);
    }
    if (dpy == EGL_NO_DISPLAY)
        die("eglGetPlatformDisplay");
    if (!eglInitialize(dpy, &major, &minor))
        die("eglInitialize");
    if (!eglChooseConfig(dpy, x11 ? window_config_attribs : config_attribs, &config, 1, &n) ||
        n < 1)
        die("eglChooseConfig");
    if (!eglBindAPI(EGL_OPENGL_API))
        die("eglBindAPI");
    ctx = eglCreateContext(dpy, config, EGL_NO_CONTEXT, NULL);
    if (ctx == EGL_NO_CONTEXT)
        die("eglCreateContext");
    use_fbo = strcmp(mode, "pbuffer") != 0 && !x11;
    if (x11) {
        win = make_window(x, dpy, config);
        if (strcmp(mode, "x11") == 0)
            surface = eglCreatePlatformWindowSurface(dpy, config, &win, NULL);
        else
            surface = eglCreateWindowSurface(dpy, config, (EGLNativeWindowType)win, NULL);
        if (surface == EGL_NO_SURFACE)
            die("eglCreateWindowSurface");
    } else if (!use_fbo) {
        surface = eglCreatePbufferSurface(dpy, config, pbuffer_attribs);
        if (surface == EGL_NO_SURFACE)
            die("eglCreatePbufferSurface");
    }
    if (!eglMakeCurrent(dpy, surface, surface, ctx))
        die("eglMakeCurrent");

    if (use_fbo) {
        PFNGLGENFRAMEBUFFERSPROC gen_fb =
            (PFNGLGENFRAMEBUFFERSPROC)eglGetProcAddress("glGenFramebuffers");
        PFNGLBINDFRAMEBUFFERPROC bind_fb =
            (PFNGLBINDFRAMEBUFFERPROC)eglGetProcAddress("glBindFramebuffer");
        PFNGLGENRENDERBUFFERSPROC gen_rb =
            (PFNGLGENRENDERBUFFERSPROC)eglGetProcAddress("glGenRenderbuffers");
        PFNGLBINDRENDERBUFFERPROC bind_rb =
            (PFNGLBINDRENDERBUFFERPROC)eglGetProcAddress("glBindRenderbuffer");
        PFNGLRENDERBUFFERSTORAGEPROC storage =
            (PFNGLRENDERBUFFERSTORAGEPROC)eglGetProcAddress("glRenderbufferStorage");
        PFNGLFRAMEBUFFERRENDERBUFFERPROC attach =
            (PFNGLFRAMEBUFFERRENDERBUFFERPROC)eglGetProcAddress("glFramebufferRenderbuffer");
        PFNGLCHECKFRAMEBUFFERSTATUSPROC status =
            (PFNGLCHECKFRAMEBUFFERSTATUSPROC)eglGetProcAddress("glCheckFramebufferStatus");
        GLuint fb, rb[2];
        if (!gen_fb || !bind_fb || !gen_rb || !bind_rb || !storage || !attach || !status)
            die("eglGetProcAddress of the framebuffer object functions");
        gen_fb(1, &fb);
        bind_fb(GL_FRAMEBUFFER, fb);
        gen_rb(2, rb);
        bind_rb(GL_RENDERBUFFER, rb[0]);
        storage(GL_RENDERBUFFER, GL_RGBA8, W, H);
        attach(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, rb[0]);
        bind_rb(GL_RENDERBUFFER, rb[1]);
        storage(GL_RENDERBUFFER, GL_DEPTH24_STENCIL8, W, H);
        attach(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, rb[1]);
        attach(GL_FRAMEBUFFER, GL_STENCIL_ATTACHMENT, GL_RENDERBUFFER, rb[1]);
        if (status(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
            fprintf(stderr, "egl_render: framebuffer incomplete\n");
            return 1;
        }
    }
    draw_scene();
    if (x11) {
        if (!eglSwapBuffers(dpy, surface))
            die("eglSwapBuffers");
        XSync(x, False);
        write_window_ppm(x, win, argv[2]);
    } else {
        write_ppm(argv[2]);
    }
    printf("EGL %d.%d, %s; GL_RENDERER %s\n", major, minor, eglQueryString(dpy, EGL_VENDOR),
           (const char *)glGetString(GL_RENDERER));

    eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    if (surface != EGL_NO_SURFACE)
        eglDestroySurface(dpy, surface);
    eglDestroyContext(dpy, ctx);
    eglTerminate(dpy);
    if (x)
        XCloseDisplay(x);
    return 0;
}
