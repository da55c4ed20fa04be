/* EGL's errors for bad arguments (EGL 1.5 and the extensions softgl claims), each call
 * checked for its return value and the error eglGetError then reports. Prints one line
 * per failed check and exits 1 if any failed.
 *
 * Usage: egl_errors [glvnd]   (no window system needed: the surfaceless and device
 *        platforms). With `glvnd`, the checks libglvnd's libEGL answers itself before
 *        any vendor sees the call (eglBindAPI) are left out.
 *
 * Checks that depend on what an implementation offers (OpenGL ES, GL versions above
 * 1.5) are made only when the implementation says it lacks them, so the program can be
 * run against Mesa too, to check the expectations themselves.
 */
#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/gl.h>
#include <stdio.h>
#include <string.h>
#include <pthread.h>

static int failures, checks;

#define EXPECT(call, want_ret, want_err)                                                  \
    do {                                                                                  \
        long long got_ = (long long)(call);                                               \
        EGLint err_ = eglGetError();                                                      \
        checks++;                                                                         \
        if (got_ != (long long)(want_ret) || err_ != (want_err)) {                        \
            printf("FAIL line %d: %s returned %lld error 0x%x, want %lld error 0x%x\n",     \
                   __LINE__, #call, got_, err_, (long long)(want_ret), (want_err));         \
            failures++;                                                                   \
        }                                                                                 \
    } while (0)

static EGLDisplay dpy;
static EGLContext shared_ctx;

static void *other_thread(void *arg)
{
    (void)arg;
    eglBindAPI(EGL_OPENGL_API);
    /* Current on the main thread: another thread may not bind it. */
    EXPECT(eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, shared_ctx), EGL_FALSE,
           EGL_BAD_ACCESS);
    EXPECT(eglGetCurrentContext(), 0, EGL_SUCCESS);
    return NULL;
}

int main(int argc, char **argv)
{
    static const EGLint gl_pbuffer[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT,
                                        EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT,
                                        EGL_DEPTH_SIZE, 24, EGL_NONE};
    static const EGLint bad_attrib[] = {0x7777, 1, EGL_NONE};
    static const EGLint v20[] = {EGL_CONTEXT_MAJOR_VERSION, 2, EGL_NONE};
    static const EGLint v33core[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 3,
                                     EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                     EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
    static const EGLint v15compat[] = {EGL_CONTEXT_MAJOR_VERSION, 1, EGL_CONTEXT_MINOR_VERSION, 5,
                                       EGL_NONE};
    static const EGLint fwd[] = {EGL_CONTEXT_OPENGL_FORWARD_COMPATIBLE, EGL_TRUE, EGL_NONE};
    static const EGLint pb[] = {EGL_WIDTH, 16, EGL_HEIGHT, 8, EGL_NONE};
    static const EGLint neg[] = {EGL_WIDTH, -1, EGL_HEIGHT, 8, EGL_NONE};
    static const EGLint pb_tex[] = {EGL_TEXTURE_FORMAT, EGL_TEXTURE_RGBA, EGL_NONE};
    static const EGLint pb_target[] = {EGL_WIDTH, 4, EGL_HEIGHT, 4, EGL_TEXTURE_TARGET,
                                       EGL_TEXTURE_2D, EGL_NONE};
    PFNEGLQUERYDEVICESEXTPROC query_devices =
        (PFNEGLQUERYDEVICESEXTPROC)eglGetProcAddress("eglQueryDevicesEXT");
    PFNEGLQUERYDEVICESTRINGEXTPROC device_string =
        (PFNEGLQUERYDEVICESTRINGEXTPROC)eglGetProcAddress("eglQueryDeviceStringEXT");
    PFNEGLQUERYDISPLAYATTRIBEXTPROC display_attrib =
        (PFNEGLQUERYDISPLAYATTRIBEXTPROC)eglGetProcAddress("eglQueryDisplayAttribEXT");
    EGLDisplay uninit, dev_dpy;
    EGLDeviceEXT dev;
    EGLConfig config, configs[64];
    EGLContext ctx, ctx2;
    EGLSurface surf;
    EGLint n, v, major, minor;
    EGLAttrib av;
    const char *apis, *client;
    int has_es, dead = 0xdead;
    int glvnd = argc > 1 && strcmp(argv[1], "glvnd") == 0;
    pthread_t t;

    /* ---- before any display ---- */
    client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    EXPECT(client != NULL, 1, EGL_SUCCESS);
    EXPECT(client && strstr(client, "EGL_MESA_platform_surfaceless") != NULL, 1, EGL_SUCCESS);
    EXPECT(eglQueryString(EGL_NO_DISPLAY, EGL_VENDOR), 0, EGL_BAD_DISPLAY);
    EXPECT(eglInitialize((EGLDisplay)&dead, &major, &minor), EGL_FALSE, EGL_BAD_DISPLAY);
    EXPECT(eglGetPlatformDisplay(0x1234, EGL_DEFAULT_DISPLAY, NULL), 0, EGL_BAD_PARAMETER);
    EXPECT(eglGetPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, (void *)&dead, NULL), 0,
           EGL_BAD_PARAMETER);
    EXPECT(eglGetError(), EGL_SUCCESS, EGL_SUCCESS);

    /* ---- devices ---- */
    EXPECT(query_devices != NULL && device_string != NULL, 1, EGL_SUCCESS);
    EXPECT(query_devices(0, &dev, &n), EGL_FALSE, EGL_BAD_PARAMETER);
    EXPECT(query_devices(1, &dev, NULL), EGL_FALSE, EGL_BAD_PARAMETER);
    EXPECT(query_devices(0, NULL, &n), EGL_TRUE, EGL_SUCCESS);
    EXPECT(n >= 1, 1, EGL_SUCCESS);
    EXPECT(query_devices(1, &dev, &n), EGL_TRUE, EGL_SUCCESS);
    EXPECT(device_string((EGLDeviceEXT)&dead, EGL_EXTENSIONS), 0, EGL_BAD_DEVICE_EXT);
    EXPECT(device_string(dev, 0x7777), 0, EGL_BAD_PARAMETER);
    EXPECT(eglGetPlatformDisplay(EGL_PLATFORM_DEVICE_EXT, (void *)&dead, NULL), 0,
           EGL_BAD_PARAMETER);
    dev_dpy = eglGetPlatformDisplay(EGL_PLATFORM_DEVICE_EXT, dev, NULL);
    EXPECT(dev_dpy != EGL_NO_DISPLAY, 1, EGL_SUCCESS);

    /* ---- an uninitialized display ---- */
    uninit = eglGetPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, NULL);
    eglTerminate(uninit);
    eglGetError();
    EXPECT(eglChooseConfig(uninit, gl_pbuffer, &config, 1, &n), EGL_FALSE,
           EGL_NOT_INITIALIZED);
    EXPECT(eglQueryString(uninit, EGL_VENDOR), 0, EGL_NOT_INITIALIZED);
    EXPECT(eglMakeCurrent(uninit, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT), EGL_TRUE,
           EGL_SUCCESS);

    dpy = uninit;
    EXPECT(eglInitialize(dpy, &major, &minor), EGL_TRUE, EGL_SUCCESS);
    EXPECT(major == 1 && minor >= 4, 1, EGL_SUCCESS);
    EXPECT(display_attrib != NULL, 1, EGL_SUCCESS);
    if (display_attrib) {
        EXPECT(display_attrib(dpy, 0x7777, &av), EGL_FALSE, EGL_BAD_ATTRIBUTE);
    }
    EXPECT(eglQueryString(dpy, 0x7777), 0, EGL_BAD_PARAMETER);
    apis = eglQueryString(dpy, EGL_CLIENT_APIS);
    has_es = apis && strstr(apis, "OpenGL_ES") != NULL;

    /* ---- configs ---- */
    EXPECT(eglGetConfigs(dpy, configs, 64, NULL), EGL_FALSE, EGL_BAD_PARAMETER);
    EXPECT(eglChooseConfig(dpy, gl_pbuffer, &config, 1, NULL), EGL_FALSE, EGL_BAD_PARAMETER);
    EXPECT(eglChooseConfig(dpy, bad_attrib, &config, 1, &n), EGL_FALSE, EGL_BAD_ATTRIBUTE);
    EXPECT(eglChooseConfig(dpy, gl_pbuffer, &config, 1, &n), EGL_TRUE, EGL_SUCCESS);
    EXPECT(n, 1, EGL_SUCCESS);
    EXPECT(eglGetConfigAttrib(dpy, config, 0x7777, &v), EGL_FALSE, EGL_BAD_ATTRIBUTE);
    EXPECT(eglGetConfigAttrib(dpy, (EGLConfig)&dead, EGL_DEPTH_SIZE, &v), EGL_FALSE,
           EGL_BAD_CONFIG);
    EXPECT(eglGetConfigAttrib(dpy, config, EGL_DEPTH_SIZE, &v), EGL_TRUE, EGL_SUCCESS);
    EXPECT(v >= 24, 1, EGL_SUCCESS);

    /* ---- client APIs and contexts ---- */
    /* A thread starts with OpenGL ES bound where it is supported (EGL 1.5 3.7). */
    if (has_es)
        EXPECT(eglQueryAPI(), EGL_OPENGL_ES_API, EGL_SUCCESS);
    EXPECT(eglBindAPI(0x7777), EGL_FALSE, EGL_BAD_PARAMETER);
    if (!has_es && !glvnd)
        EXPECT(eglBindAPI(EGL_OPENGL_ES_API), EGL_FALSE, EGL_BAD_PARAMETER);
    if (!has_es) {
        /* No API is bound yet on this thread: there is nothing to create. */
        EXPECT(eglCreateContext(dpy, config, EGL_NO_CONTEXT, NULL), 0, EGL_BAD_MATCH);
    }
    EXPECT(eglBindAPI(EGL_OPENGL_API), EGL_TRUE, EGL_SUCCESS);
    EXPECT(eglQueryAPI(), EGL_OPENGL_API, EGL_SUCCESS);
    EXPECT(eglCreateContext(dpy, (EGLConfig)&dead, EGL_NO_CONTEXT, NULL), 0, EGL_BAD_CONFIG);
    EXPECT(eglCreateContext(dpy, config, EGL_NO_CONTEXT, bad_attrib), 0, EGL_BAD_ATTRIBUTE);
    EXPECT(eglCreateContext(dpy, config, (EGLContext)&dead, NULL), 0, EGL_BAD_CONTEXT);
    EXPECT(eglCreateContext(dpy, config, EGL_NO_CONTEXT, fwd), 0, EGL_BAD_MATCH);
    if (strcmp(eglQueryString(dpy, EGL_VENDOR), "softgl") == 0) {
        /* OpenGL 1.5 compatibility only. */
        EXPECT(eglCreateContext(dpy, config, EGL_NO_CONTEXT, v20), 0, EGL_BAD_MATCH);
        EXPECT(eglCreateContext(dpy, config, EGL_NO_CONTEXT, v33core), 0, EGL_BAD_MATCH);
    }
    ctx = eglCreateContext(dpy, config, EGL_NO_CONTEXT, v15compat);
    EXPECT(ctx != EGL_NO_CONTEXT, 1, EGL_SUCCESS);
    shared_ctx = ctx;
    ctx2 = eglCreateContext(dpy, config, ctx, NULL);
    EXPECT(ctx2 != EGL_NO_CONTEXT, 1, EGL_SUCCESS);
    EXPECT(eglQueryContext(dpy, ctx, 0x7777, &v), EGL_FALSE, EGL_BAD_ATTRIBUTE);
    EXPECT(eglQueryContext(dpy, (EGLContext)&dead, EGL_CONFIG_ID, &v), EGL_FALSE,
           EGL_BAD_CONTEXT);
    EXPECT(eglQueryContext(dpy, ctx, EGL_CONTEXT_CLIENT_TYPE, &v), EGL_TRUE, EGL_SUCCESS);
    EXPECT(v, EGL_OPENGL_API, EGL_SUCCESS);

    /* ---- surfaces ---- */
    EXPECT(eglCreatePbufferSurface(dpy, config, bad_attrib), 0, EGL_BAD_ATTRIBUTE);
    EXPECT(eglCreatePbufferSurface(dpy, config, neg), 0, EGL_BAD_PARAMETER);
    EXPECT(eglCreatePbufferSurface(dpy, (EGLConfig)&dead, pb), 0, EGL_BAD_CONFIG);
    if (!has_es || strcmp(eglQueryString(dpy, EGL_VENDOR), "softgl") == 0) {
        /* Texture binding is for OpenGL ES configs; softgl's configs (ES ones too) bind
         * to no texture (EGL_BIND_TO_TEXTURE_RGBA false). */
        EXPECT(eglCreatePbufferSurface(dpy, config, pb_tex), 0, EGL_BAD_ATTRIBUTE);
    }
    if (has_es) {
        /* A texture target without a texture format (section 3.5.2). */
        EXPECT(eglCreatePbufferSurface(dpy, config, pb_target), 0, EGL_BAD_MATCH);
    }
    EXPECT(eglCreatePlatformWindowSurface(dpy, config, &dead, NULL), 0, EGL_BAD_NATIVE_WINDOW);
    EXPECT(eglCreatePlatformPixmapSurface(dpy, config, &dead, NULL), 0, EGL_BAD_NATIVE_PIXMAP);
    surf = eglCreatePbufferSurface(dpy, config, pb);
    EXPECT(surf != EGL_NO_SURFACE, 1, EGL_SUCCESS);
    EXPECT(eglQuerySurface(dpy, surf, EGL_WIDTH, &v), EGL_TRUE, EGL_SUCCESS);
    EXPECT(v, 16, EGL_SUCCESS);
    EXPECT(eglQuerySurface(dpy, surf, 0x7777, &v), EGL_FALSE, EGL_BAD_ATTRIBUTE);
    EXPECT(eglQuerySurface(dpy, (EGLSurface)&dead, EGL_WIDTH, &v), EGL_FALSE, EGL_BAD_SURFACE);
    EXPECT(eglSwapBuffers(dpy, surf), EGL_FALSE, EGL_BAD_SURFACE);

    /* ---- making current ---- */
    EXPECT(eglMakeCurrent(EGL_NO_DISPLAY, EGL_NO_SURFACE, EGL_NO_SURFACE, ctx), EGL_FALSE,
           EGL_BAD_DISPLAY);
    EXPECT(eglMakeCurrent(dpy, surf, EGL_NO_SURFACE, ctx), EGL_FALSE, EGL_BAD_MATCH);
    EXPECT(eglMakeCurrent(dpy, surf, surf, EGL_NO_CONTEXT), EGL_FALSE, EGL_BAD_MATCH);
    EXPECT(eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, (EGLContext)&dead), EGL_FALSE,
           EGL_BAD_CONTEXT);
    EXPECT(eglMakeCurrent(dpy, (EGLSurface)&dead, (EGLSurface)&dead, ctx), EGL_FALSE,
           EGL_BAD_SURFACE);
    EXPECT(eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, ctx), EGL_TRUE, EGL_SUCCESS);
    EXPECT(eglGetCurrentContext() == ctx, 1, EGL_SUCCESS);
    EXPECT(eglGetCurrentSurface(EGL_DRAW), 0, EGL_SUCCESS);
    EXPECT(eglGetCurrentSurface(0x7777), 0, EGL_BAD_PARAMETER);
    pthread_create(&t, NULL, other_thread, NULL);
    pthread_join(t, NULL);
    EXPECT(eglMakeCurrent(dpy, surf, surf, ctx), EGL_TRUE, EGL_SUCCESS);
    EXPECT(eglGetCurrentSurface(EGL_READ) == surf, 1, EGL_SUCCESS);
    EXPECT(eglSwapBuffers(dpy, surf), EGL_TRUE, EGL_SUCCESS);
    EXPECT(eglSwapInterval(dpy, 1), EGL_TRUE, EGL_SUCCESS);
    EXPECT(eglWaitNative(0x7777), EGL_FALSE, EGL_BAD_PARAMETER);
    EXPECT(eglWaitClient(), EGL_TRUE, EGL_SUCCESS);
    /* A texture made in one context is seen by the other of its share group. */
    {
        GLuint tex;
        glGenTextures(1, &tex);
        glBindTexture(GL_TEXTURE_2D, tex);
        EXPECT(eglMakeCurrent(dpy, surf, surf, ctx2), EGL_TRUE, EGL_SUCCESS);
        EXPECT(glIsTexture(tex), GL_TRUE, EGL_SUCCESS);
    }
    /* Destroyed while current: still current until let go. */
    EXPECT(eglDestroySurface(dpy, surf), EGL_TRUE, EGL_SUCCESS);
    EXPECT(eglGetCurrentSurface(EGL_DRAW) == surf, 1, EGL_SUCCESS);
    EXPECT(eglDestroySurface(dpy, surf), EGL_FALSE, EGL_BAD_SURFACE);
    EXPECT(eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT), EGL_TRUE,
           EGL_SUCCESS);
    EXPECT(eglGetCurrentContext(), 0, EGL_SUCCESS);
    EXPECT(eglDestroyContext(dpy, ctx2), EGL_TRUE, EGL_SUCCESS);
    EXPECT(eglDestroyContext(dpy, ctx2), EGL_FALSE, EGL_BAD_CONTEXT);

    /* ---- sync objects ---- */
    EXPECT(eglCreateSync(dpy, EGL_SYNC_FENCE, NULL), 0, EGL_BAD_MATCH);
    EXPECT(eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, ctx), EGL_TRUE, EGL_SUCCESS);
    EXPECT(eglCreateSync(dpy, 0x7777, NULL), 0, EGL_BAD_PARAMETER);
    {
        EGLSync s = eglCreateSync(dpy, EGL_SYNC_FENCE, NULL);
        EXPECT(s != EGL_NO_SYNC, 1, EGL_SUCCESS);
        EXPECT(eglClientWaitSync(dpy, s, 0, EGL_FOREVER), EGL_CONDITION_SATISFIED, EGL_SUCCESS);
        EXPECT(eglGetSyncAttrib(dpy, s, EGL_SYNC_STATUS, &av), EGL_TRUE, EGL_SUCCESS);
        EXPECT(av, EGL_SIGNALED, EGL_SUCCESS);
        EXPECT(eglGetSyncAttrib(dpy, s, 0x7777, &av), EGL_FALSE, EGL_BAD_ATTRIBUTE);
        EXPECT(eglDestroySync(dpy, s), EGL_TRUE, EGL_SUCCESS);
        EXPECT(eglDestroySync(dpy, s), EGL_FALSE, EGL_BAD_PARAMETER);
    }
    EXPECT(eglReleaseThread(), EGL_TRUE, EGL_SUCCESS);
    EXPECT(eglGetCurrentContext(), 0, EGL_SUCCESS);
    EXPECT(eglTerminate(dpy), EGL_TRUE, EGL_SUCCESS);
    EXPECT(eglTerminate((EGLDisplay)&dead), EGL_FALSE, EGL_BAD_DISPLAY);

    printf("%d checks, %d failed (%s)\n", checks, failures,
           failures ? "FAIL" : "ok");
    return failures ? 1 : 0;
}
