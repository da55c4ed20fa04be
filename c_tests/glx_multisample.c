/*
 * glx_multisample.c -- multisample windows through GLX (GL 1.3 multisampling,
 * GLX_ARB_multisample), as a program asks for them.
 *
 * Checks the extension strings; that glXChooseVisual and glXChooseFBConfig find a
 * multisample visual for GLX_SAMPLE_BUFFERS 1, GLX_SAMPLES 2 and that, unasked, a
 * single-sample one comes first; GL_SAMPLE_BUFFERS/GL_SAMPLES and GL_MULTISAMPLE in
 * the context. Then it draws a white rectangle whose right edge is at x = 10.5 and a
 * triangle with a diagonal edge, in a multisample and in a single-sample window:
 * the multisample window's edge pixels are partly covered (the half-covered column
 * reads 128), the single-sample window's are 0 or 255. The resolve is seen by
 * glReadPixels, glCopyPixels, glCopyTexImage2D, glBlitFramebuffer into a framebuffer
 * object, and by the window itself after glXSwapBuffers (XGetImage). Then, in the
 * multisample window, glDisable(GL_MULTISAMPLE) must draw the single-sample window's
 * image exactly, and alpha to coverage / sample coverage keep 2 and 3 of the 4 samples
 * (the counts llvmpipe keeps in 4-sample framebuffer objects). Prints one line
 * per check; exits 0 only if all pass. Measured on Mesa 22.3's llvmpipe: it passes
 * all but the checks that glReadPixels or glCopyPixels straight after drawing, where
 * its back buffer still reads one sample, 0 or 255 (glCopyTexImage2D after them sees
 * 128); that includes the coverage check (255 and 0: sample 0 kept, then dropped).
 */
#include <GL/glx.h>
#include <GL/glext.h>
#include <X11/Xlib.h>
#include <X11/Xutil.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define W 64
#define H 64

static int failures;

static void check(int ok, const char *what)
{
    printf("%-60s %s\n", what, ok ? "ok" : "FAIL");
    if (!ok)
        failures++;
}

static int has_word(const char *list, const char *word)
{
    size_t n = strlen(word);
    for (const char *p = list; p && (p = strstr(p, word)); p += n)
        if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0'))
            return 1;
    return 0;
}

/* White on black: a rectangle x in [2, 10.5), y in [2, 30), and a triangle whose
 * hypotenuse crosses pixels diagonally. */
static void scene(void)
{
    glViewport(0, 0, W, H);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, W, 0, H, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glColor3f(1, 1, 1);
    glRectf(2, 2, 10.5f, 30);
    glBegin(GL_TRIANGLES);
    glVertex2f(20, 2);
    glVertex2f(60, 2);
    glVertex2f(20, 31);
    glEnd();
}

/* Pixels of row y from x0 to x1 (red channel) that are neither 0 nor 255. */
static int partial(const unsigned char *rgba, int y, int x0, int x1)
{
    int n = 0;
    for (int x = x0; x < x1; x++) {
        unsigned char r = rgba[(y * W + x) * 4];
        n += r != 0 && r != 255;
    }
    return n;
}

static int red_at(int x, int y)
{
    unsigned char p[4];
    glReadPixels(x, y, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p);
    return p[0];
}

static Window window_for(Display *dpy, XVisualInfo *vi)
{
    XSetWindowAttributes swa;
    memset(&swa, 0, sizeof swa);
    swa.colormap = XCreateColormap(dpy, RootWindow(dpy, vi->screen), vi->visual, AllocNone);
    Window w = XCreateWindow(dpy, RootWindow(dpy, vi->screen), 0, 0, W, H, 0, vi->depth,
                             InputOutput, vi->visual, CWColormap, &swa);
    XMapWindow(dpy, w);
    XSync(dpy, False);
    return w;
}

int main(void)
{
    Display *dpy = XOpenDisplay(NULL);
    if (!dpy) {
        printf("no display\n");
        return 1;
    }
    int scr = DefaultScreen(dpy);
    char line[160];

    check(has_word(glXQueryExtensionsString(dpy, scr), "GLX_ARB_multisample"),
          "GLX_ARB_multisample in glXQueryExtensionsString");
    check(has_word(glXGetClientString(dpy, GLX_EXTENSIONS), "GLX_ARB_multisample"),
          "GLX_ARB_multisample in glXGetClientString");

    int ms_attrs[] = {GLX_RGBA, GLX_DOUBLEBUFFER, GLX_RED_SIZE, 8, GLX_SAMPLE_BUFFERS, 1,
                      GLX_SAMPLES, 2, None};
    XVisualInfo *ms = glXChooseVisual(dpy, scr, ms_attrs);
    check(ms != NULL, "glXChooseVisual finds SAMPLE_BUFFERS 1, SAMPLES 2");
    if (!ms)
        return 1;
    int sb = -1, samples = -1;
    glXGetConfig(dpy, ms, GLX_SAMPLE_BUFFERS, &sb);
    glXGetConfig(dpy, ms, GLX_SAMPLES, &samples);
    snprintf(line, sizeof line, "its GLX_SAMPLE_BUFFERS %d, GLX_SAMPLES %d (>= 2)", sb, samples);
    check(sb == 1 && samples >= 2, line);

    int ss_attrs[] = {GLX_RGBA, GLX_DOUBLEBUFFER, GLX_RED_SIZE, 8, None};
    XVisualInfo *ss = glXChooseVisual(dpy, scr, ss_attrs);
    sb = -1;
    if (ss)
        glXGetConfig(dpy, ss, GLX_SAMPLE_BUFFERS, &sb);
    check(ss && sb == 0, "unasked, glXChooseVisual gives a single-sample visual");

    int fb_ms[] = {GLX_SAMPLE_BUFFERS, 1, GLX_SAMPLES, 2, None};
    int n = 0;
    GLXFBConfig *cs = glXChooseFBConfig(dpy, scr, fb_ms, &n);
    int all_ms = n > 0;
    for (int i = 0; i < n; i++) {
        glXGetFBConfigAttrib(dpy, cs[i], GLX_SAMPLE_BUFFERS, &sb);
        all_ms &= sb == 1;
    }
    check(all_ms, "glXChooseFBConfig(SAMPLE_BUFFERS 1) gives only multisample configs");
    if (cs)
        XFree(cs);
    cs = glXChooseFBConfig(dpy, scr, (int[]){GLX_DOUBLEBUFFER, 1, None}, &n);
    sb = -1;
    if (n > 0)
        glXGetFBConfigAttrib(dpy, cs[0], GLX_SAMPLE_BUFFERS, &sb);
    check(sb == 0, "glXChooseFBConfig sorts single-sample configs first");
    if (cs)
        XFree(cs);

    /* The single-sample window: hard edges. */
    Window sw = window_for(dpy, ss);
    GLXContext sc = glXCreateContext(dpy, ss, NULL, True);
    glXMakeCurrent(dpy, sw, sc);
    GLint v = -1;
    glGetIntegerv(GL_SAMPLE_BUFFERS, &v);
    check(v == 0, "single-sample window: GL_SAMPLE_BUFFERS 0");
    static unsigned char img[W * H * 4];
    scene();
    glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, img);
    static unsigned char ss_img[W * H * 4];
    memcpy(ss_img, img, sizeof img);
    int ss_partial = partial(img, 20, 0, W);
    snprintf(line, sizeof line, "single-sample edges: %d partly covered pixels (0)", ss_partial);
    check(ss_partial == 0, line);

    /* The multisample window. */
    Window mw = window_for(dpy, ms);
    GLXContext mc = glXCreateContext(dpy, ms, NULL, True);
    glXMakeCurrent(dpy, mw, mc);
    GLint gsb = -1, gs = -1;
    glGetIntegerv(GL_SAMPLE_BUFFERS, &gsb);
    glGetIntegerv(GL_SAMPLES, &gs);
    snprintf(line, sizeof line, "multisample window: GL_SAMPLE_BUFFERS %d, GL_SAMPLES %d", gsb, gs);
    check(gsb == 1 && gs == samples, line);
    check(glIsEnabled(GL_MULTISAMPLE), "GL_MULTISAMPLE is enabled by default");
    scene();
    glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, img);
    int ms_partial = partial(img, 20, 0, W);
    snprintf(line, sizeof line, "multisample edges: %d partly covered pixels (> 0)", ms_partial);
    check(ms_partial > 0, line);
    int half = img[(20 * W + 10) * 4];
    snprintf(line, sizeof line, "glReadPixels resolves the half-covered column: %d (128)", half);
    check(half == 128 && img[(20 * W + 9) * 4] == 255 && img[(20 * W + 11) * 4] == 0, line);

    /* glCopyPixels reads the resolve and writes it to every sample. */
    glRasterPos2i(40, 40);
    glCopyPixels(8, 10, 4, 4, GL_COLOR);
    int copied = red_at(42, 40);
    snprintf(line, sizeof line, "glCopyPixels copies the resolve: %d (128)", copied);
    check(copied == 128 && red_at(41, 40) == 255 && red_at(43, 40) == 0, line);

    /* glCopyTexImage2D reads the resolve. */
    GLuint tex;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 8, 20, 4, 1, 0);
    unsigned char texels[16];
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
    snprintf(line, sizeof line, "glCopyTexImage2D copies the resolve: %d (128)", texels[8]);
    check(texels[8] == 128 && texels[4] == 255 && texels[12] == 0, line);

    /* glBlitFramebuffer resolves into a single-sample object; not into itself with a
     * rectangle of another size. */
    PFNGLGENFRAMEBUFFERSPROC gen_fb =
        (PFNGLGENFRAMEBUFFERSPROC)glXGetProcAddress((const GLubyte *)"glGenFramebuffers");
    PFNGLBINDFRAMEBUFFERPROC bind_fb =
        (PFNGLBINDFRAMEBUFFERPROC)glXGetProcAddress((const GLubyte *)"glBindFramebuffer");
    PFNGLFRAMEBUFFERTEXTURE2DPROC fb_tex = (PFNGLFRAMEBUFFERTEXTURE2DPROC)glXGetProcAddress(
        (const GLubyte *)"glFramebufferTexture2D");
    PFNGLBLITFRAMEBUFFERPROC blit =
        (PFNGLBLITFRAMEBUFFERPROC)glXGetProcAddress((const GLubyte *)"glBlitFramebuffer");
    while (glGetError())
        ;
    blit(0, 0, 16, 16, 0, 0, 8, 8, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    check(glGetError() == GL_INVALID_OPERATION,
          "a scaling blit into the multisample window: INVALID_OPERATION");
    GLuint dst_tex, fbo;
    glGenTextures(1, &dst_tex);
    glBindTexture(GL_TEXTURE_2D, dst_tex);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, W, H, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    gen_fb(1, &fbo);
    bind_fb(GL_DRAW_FRAMEBUFFER, fbo);
    fb_tex(GL_DRAW_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, dst_tex, 0);
    blit(0, 0, W, H, 0, 0, W, H, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    GLenum blit_err = glGetError();
    bind_fb(GL_FRAMEBUFFER, fbo);
    int blitted = red_at(10, 20);
    bind_fb(GL_FRAMEBUFFER, 0);
    snprintf(line, sizeof line, "glBlitFramebuffer resolves into an object: %d (128), error 0x%x",
             blitted, blit_err);
    check(blit_err == 0 && blitted == 128, line);

    /* What the window shows after a swap is the resolve. */
    glXSwapBuffers(dpy, mw);
    glFinish();
    XImage *xi = XGetImage(dpy, mw, 0, 0, W, H, AllPlanes, ZPixmap);
    int shown = -1;
    if (xi) {
        unsigned long px = XGetPixel(xi, 10, H - 1 - 20);
        shown = (int)((px & xi->red_mask) >> (__builtin_ctzl(xi->red_mask)));
        XDestroyImage(xi);
    }
    snprintf(line, sizeof line, "the swapped window shows the resolve: %d (128)", shown);
    check(shown == 128, line);

    /* GL_MULTISAMPLE disabled: the multisample window draws as the single-sample one. */
    glDisable(GL_MULTISAMPLE);
    scene();
    glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glEnable(GL_MULTISAMPLE);
    check(memcmp(img, ss_img, sizeof img) == 0,
          "MULTISAMPLE disabled draws the single-sample window's image");

    /* The multisample fragment operations: alpha 0.5 covers 2 of 4 samples, sample
     * coverage 0.25 inverted 3 of 4 (128 and 191 on llvmpipe's 4-sample objects). */
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_SAMPLE_ALPHA_TO_COVERAGE);
    glColor4f(1, 1, 1, 0.5f);
    glRectf(0, 0, 8, 8);
    glDisable(GL_SAMPLE_ALPHA_TO_COVERAGE);
    glSampleCoverage(0.25f, GL_TRUE);
    glEnable(GL_SAMPLE_COVERAGE);
    glColor4f(1, 1, 1, 1);
    glRectf(8, 0, 16, 8);
    glDisable(GL_SAMPLE_COVERAGE);
    int a2c = red_at(4, 4), cov = red_at(12, 4);
    snprintf(line, sizeof line, "alpha to coverage %d (128), sample coverage 0.25 inverted %d (191)",
             a2c, cov);
    check(a2c == 128 && cov == 191, line);

    glXMakeCurrent(dpy, None, NULL);
    glXDestroyContext(dpy, mc);
    glXDestroyContext(dpy, sc);
    XCloseDisplay(dpy);
    printf(failures ? "%d FAILED\n" : "OK\n", failures);
    return failures != 0;
}
