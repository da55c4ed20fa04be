/* An OpenGL ES 1.1 context through EGL with no window system (EGL_MESA_platform_surfaceless
 * and a 64x64 pbuffer): a lit quad from fixed-point arrays with x-suffixed matrix, light and
 * material calls, a paletted texture, a point sprite of it, points from a point size array,
 * a triangle of byte positions; the image is written to argv[1] (PPM). Then the spec's
 * errors for the ES entry points, counted as "N checks, M failed". Built with -lEGL -lGLESv1_CM: run on softgl by name, or on Mesa.
 * Prints the GL_RENDERER and GL_VERSION it ran on.
 */
#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GLES/gl.h>
#include <GLES/glext.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#ifndef GL_IMPLEMENTATION_COLOR_READ_TYPE_OES
#define GL_IMPLEMENTATION_COLOR_READ_TYPE_OES 0x8B9A
#define GL_IMPLEMENTATION_COLOR_READ_FORMAT_OES 0x8B9B
#endif
#ifndef GL_MODELVIEW_MATRIX_FLOAT_AS_INT_BITS_OES
#define GL_MODELVIEW_MATRIX_FLOAT_AS_INT_BITS_OES 0x898D
#endif

#define W 64
#define H 64
#define X(f) ((GLfixed)((f) * 65536.0))

static int checks, failed;

static void check_gl(GLenum want, const char *what, int line) {
    GLenum e = glGetError();
    checks++;
    if (e != want) {
        failed++;
        printf("FAIL line %d: %s: error 0x%x, want 0x%x\n", line, what, e, want);
    }
    while (glGetError() != GL_NO_ERROR)
        ;
}
#define GLERR(call, want)                                                                    \
    do {                                                                                     \
        call;                                                                                \
        check_gl(want, #call, __LINE__);                                                     \
    } while (0)
#define TRUE_(cond)                                                                          \
    do {                                                                                     \
        checks++;                                                                            \
        if (!(cond)) {                                                                       \
            failed++;                                                                        \
            printf("FAIL line %d: %s\n", __LINE__, #cond);                                   \
        }                                                                                    \
    } while (0)

/* A 4x4 paletted (PALETTE4_RGB8) checker of four colours, level 0 only. */
static unsigned char palette_image[16 * 3 + 8];

static void make_palette(void) {
    static const unsigned char pal[4][3] = {
        {255, 40, 40}, {40, 255, 40}, {40, 40, 255}, {250, 250, 60}};
    memset(palette_image, 0, sizeof palette_image);
    memcpy(palette_image, pal, sizeof pal);
    for (int y = 0; y < 4; y++)
        for (int x = 0; x < 4; x += 2) {
            int a = (x + y) % 4, b = (x + 1 + y) % 4;
            palette_image[48 + (y * 4 + x) / 2] = (unsigned char)(a << 4 | b);
        }
}

static void draw(void) {
    static const GLfixed quad[] = {X(-0.9), X(-0.9), X(0.1), X(-0.9),
                                   X(-0.9), X(0.1),  X(0.1), X(0.1)};
    static const GLfixed normals[] = {0, 0, X(1), X(0.3), 0, X(0.95),
                                      0, X(0.3), X(0.95), X(0.2), X(0.2), X(0.96)};
    static const GLfixed tquad[] = {X(0.0), X(0.0), X(0.9), X(0.0),
                                    X(0.0), X(0.9), X(0.9), X(0.9)};
    static const GLfixed tc[] = {0, 0, X(1), 0, 0, X(1), X(1), X(1)};
    static const GLfixed colors[] = {X(1), X(1), X(1), X(1), X(1), X(0.5), X(0.5), X(1),
                                     X(0.5), X(1), X(0.5), X(1), X(1), X(1), X(1), X(1)};
    static const GLfixed pts[] = {X(-0.8), X(0.5), X(-0.6), X(0.5), X(-0.4), X(0.5),
                                  X(-0.2), X(0.5)};
    static const GLfixed sizes[] = {X(1), X(3), X(5), X(7)};
    static const GLfixed ident[16] = {X(1), 0, 0, 0, 0, X(1), 0, 0, 0, 0, X(1), 0, 0, 0, 0, X(1)};
    GLfixed pos[] = {X(0.5), X(0.8), X(1), 0};
    GLfixed diffuse[] = {X(0.9), X(0.8), X(0.7), X(1)};
    GLfixed ambient[] = {X(0.2), X(0.2), X(0.25), X(1)};
    GLfixed mat[] = {X(0.8), X(0.6), X(0.3), X(1)};
    GLfixed spec[] = {X(0.5), X(0.5), X(0.5), X(1)};
    GLuint tex;

    glViewport(0, 0, W, H);
    glClearColorx(X(0.1), X(0.15), X(0.2), X(1));
    glClearDepthx(X(1));
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrthox(X(-1), X(1), X(-1), X(1), X(-2), X(2));
    glMatrixMode(GL_MODELVIEW);
    glLoadMatrixx(ident);

    /* The lit quad: fixed-point positions and normals, x-suffixed light and material. */
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightxv(GL_LIGHT0, GL_POSITION, pos);
    glLightxv(GL_LIGHT0, GL_DIFFUSE, diffuse);
    glLightxv(GL_LIGHT0, GL_SPECULAR, spec);
    glLightModelxv(GL_LIGHT_MODEL_AMBIENT, ambient);
    glMaterialxv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, mat);
    glMaterialxv(GL_FRONT_AND_BACK, GL_SPECULAR, spec);
    glMaterialx(GL_FRONT_AND_BACK, GL_SHININESS, X(16));
    glPushMatrix();
    glTranslatex(X(0.05), X(0.05), 0);
    glRotatex(X(10), 0, 0, X(1));
    glScalex(X(1), X(1), X(1));
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glVertexPointer(2, GL_FIXED, 0, quad);
    glNormalPointer(GL_FIXED, 0, normals);
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    glDisableClientState(GL_NORMAL_ARRAY);
    glPopMatrix();
    glDisable(GL_LIGHTING);

    /* The paletted texture, modulated by fixed-point colours. */
    make_palette();
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glCompressedTexImage2D(GL_TEXTURE_2D, 0, GL_PALETTE4_RGB8_OES, 4, 4, 0,
                           (GLsizei)sizeof palette_image, palette_image);
    glTexParameterx(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameterx(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexEnvx(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glEnable(GL_TEXTURE_2D);
    glEnableClientState(GL_TEXTURE_COORD_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glVertexPointer(2, GL_FIXED, 0, tquad);
    glTexCoordPointer(2, GL_FIXED, 0, tc);
    glColorPointer(4, GL_FIXED, 0, colors);
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    glDisableClientState(GL_TEXTURE_COORD_ARRAY);
    glDisableClientState(GL_COLOR_ARRAY);

    /* A point sprite (OES_point_sprite) of the same texture, 8 pixels wide. */
    {
        static const GLfixed sprite[] = {X(0.5), X(-0.15)};
        glColor4x(X(1), X(1), X(1), X(1));
        glEnable(GL_POINT_SPRITE_OES);
        glTexEnvx(GL_POINT_SPRITE_OES, GL_COORD_REPLACE_OES, GL_TRUE);
        glPointSizex(X(8));
        glVertexPointer(2, GL_FIXED, 0, sprite);
        glDrawArrays(GL_POINTS, 0, 1);
        glPointSizex(X(1));
        glDisable(GL_POINT_SPRITE_OES);
    }
    glDisable(GL_TEXTURE_2D);

    /* Points sized by the point size array. */
    glColor4x(X(1), X(1), 0, X(1));
    glVertexPointer(2, GL_FIXED, 0, pts);
    glEnableClientState(GL_POINT_SIZE_ARRAY_OES);
    glPointSizePointerOES(GL_FIXED, 0, sizes);
    glDrawArrays(GL_POINTS, 0, 4);
    glDisableClientState(GL_POINT_SIZE_ARRAY_OES);

    /* A triangle of byte positions (OES_byte_coordinates), scaled into a corner. */
    {
        static const GLbyte tri[] = {30, -90, 90, -90, 60, -30};
        glPushMatrix();
        glScalex(X(0.01), X(0.01), X(1));
        glColor4x(X(0.2), X(0.9), X(0.9), X(1));
        glVertexPointer(2, GL_BYTE, 0, tri);
        glDrawArrays(GL_TRIANGLES, 0, 3);
        glPopMatrix();
    }
    glDisableClientState(GL_VERTEX_ARRAY);
    glFinish();
}

static void errors(EGLDisplay dpy, EGLConfig cfg, EGLContext ctx, int softgl) {
    static const GLfixed v[8] = {0};
    GLfixed f[16];
    GLint i[16];
    EGLint ev = 0;
    const char *ext = (const char *)glGetString(GL_EXTENSIONS);

    TRUE_(strncmp((const char *)glGetString(GL_VERSION), "OpenGL ES-CM 1.1", 16) == 0);
    TRUE_(ext && strstr(ext, "GL_OES_read_format"));
    TRUE_(ext && strstr(ext, "GL_OES_compressed_paletted_texture"));
    TRUE_(ext && strstr(ext, "GL_OES_point_size_array"));
    TRUE_(ext && strstr(ext, "GL_OES_point_sprite"));
    TRUE_(ext && strstr(ext, "GL_OES_byte_coordinates"));
    TRUE_(eglQueryContext(dpy, ctx, EGL_CONTEXT_CLIENT_TYPE, &ev) && ev == EGL_OPENGL_ES_API);
    {
        /* eglGetProcAddress serves the ES names, the OES ones too. */
        PFNGLORTHOFOESPROC orthof = (PFNGLORTHOFOESPROC)eglGetProcAddress("glOrthofOES");
        TRUE_(orthof != NULL);
        TRUE_(eglGetProcAddress("glPointSizePointerOES") != NULL);
        TRUE_(eglGetProcAddress("glGetFixedv") != NULL || eglGetProcAddress("glGetFixedvOES"));
        if (orthof) {
            GLERR(orthof(-1, 1, -1, 1, 1, 1), GL_INVALID_VALUE);
        }
    }
    TRUE_(eglQueryContext(dpy, ctx, EGL_CONTEXT_CLIENT_VERSION, &ev) && ev == 1);
    {
        const EGLint v4[] = {EGL_CONTEXT_CLIENT_VERSION, 4, EGL_NONE};
        const EGLint prof[] = {EGL_CONTEXT_CLIENT_VERSION, 1, EGL_CONTEXT_OPENGL_PROFILE_MASK,
                               EGL_CONTEXT_OPENGL_COMPATIBILITY_PROFILE_BIT, EGL_NONE};
        TRUE_(eglCreateContext(dpy, cfg, EGL_NO_CONTEXT, v4) == EGL_NO_CONTEXT &&
              eglGetError() == EGL_BAD_MATCH);
        TRUE_(eglCreateContext(dpy, cfg, EGL_NO_CONTEXT, prof) == EGL_NO_CONTEXT &&
              eglGetError() == EGL_BAD_ATTRIBUTE);
        if (softgl) {
            /* No OpenGL ES 2 or later. */
            const EGLint v2[] = {EGL_CONTEXT_CLIENT_VERSION, 2, EGL_NONE};
            TRUE_(eglCreateContext(dpy, cfg, EGL_NO_CONTEXT, v2) == EGL_NO_CONTEXT &&
                  eglGetError() == EGL_BAD_MATCH);
        }
    }
    while (glGetError() != GL_NO_ERROR)
        ;

    /* Arrays. */
    GLERR(glVertexPointer(2, GL_FIXED, -1, v), GL_INVALID_VALUE);
    GLERR(glVertexPointer(5, GL_FIXED, 0, v), GL_INVALID_VALUE);
    GLERR(glVertexPointer(2, 0x1234, 0, v), GL_INVALID_ENUM);
    GLERR(glNormalPointer(GL_FIXED, 0, v), GL_NO_ERROR);
    GLERR(glVertexPointer(1, GL_BYTE, 0, v), GL_INVALID_VALUE);
    GLERR(glTexCoordPointer(2, GL_BYTE, 0, v), GL_NO_ERROR);
    GLERR(glColorPointer(3, GL_FIXED, 0, v), GL_INVALID_VALUE);
    GLERR(glPointSizePointerOES(GL_SHORT, 0, v), GL_INVALID_ENUM);
    GLERR(glPointSizePointerOES(GL_FIXED, -1, v), GL_INVALID_VALUE);
    GLERR(glPointSizePointerOES(GL_FLOAT, 0, v), GL_NO_ERROR);
    GLERR(glGetIntegerv(GL_POINT_SIZE_ARRAY_TYPE_OES, i), GL_NO_ERROR);
    TRUE_(i[0] == GL_FLOAT);

    /* Paletted textures. */
    GLERR(glCompressedTexImage2D(GL_TEXTURE_2D, 1, GL_PALETTE4_RGB8_OES, 4, 4, 0,
                                 (GLsizei)sizeof palette_image, palette_image),
          GL_INVALID_VALUE);
    GLERR(glCompressedTexImage2D(GL_TEXTURE_2D, 0, GL_PALETTE4_RGB8_OES, 4, 4, 0,
                                 (GLsizei)sizeof palette_image - 1, palette_image),
          GL_INVALID_VALUE);
    GLERR(glCompressedTexImage2D(GL_TEXTURE_2D, 0, GL_PALETTE4_RGB8_OES, 4, 4, 1,
                                 (GLsizei)sizeof palette_image, palette_image),
          GL_INVALID_VALUE);
    GLERR(glCompressedTexImage2D(GL_TEXTURE_2D, 0, 0x1234, 4, 4, 0,
                                 (GLsizei)sizeof palette_image, palette_image),
          GL_INVALID_ENUM);
    /* Paletted images cannot be modified: INVALID_OPERATION as the extension says
     * (Mesa answers INVALID_VALUE). */
    GLERR(glCompressedTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 4, 4, GL_PALETTE4_RGB8_OES,
                                    (GLsizei)sizeof palette_image, palette_image),
          softgl ? GL_INVALID_OPERATION : GL_INVALID_VALUE);
    GLERR(glGetIntegerv(GL_NUM_COMPRESSED_TEXTURE_FORMATS, i), GL_NO_ERROR);
    TRUE_(i[0] >= 10);

    /* Fixed-point state commands and their queries. */
    GLERR(glTexEnvx(GL_TEXTURE_ENV, 0x1234, 0), GL_INVALID_ENUM);
    GLERR(glTexEnvx(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE), GL_NO_ERROR);
    GLERR(glGetTexEnvxv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, f), GL_NO_ERROR);
    TRUE_(f[0] == GL_REPLACE);
    GLERR(glTexParameterx(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE), GL_NO_ERROR);
    GLERR(glGetTexParameterxv(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, f), GL_NO_ERROR);
    TRUE_(f[0] == GL_CLAMP_TO_EDGE);
    GLERR(glLightx(GL_LIGHT0, GL_SPOT_EXPONENT, X(200)), GL_INVALID_VALUE);
    GLERR(glMaterialx(GL_FRONT_AND_BACK, GL_SHININESS, X(200)), GL_INVALID_VALUE);
    GLERR(glLightx(GL_LIGHT0, GL_SPOT_EXPONENT, X(2.5)), GL_NO_ERROR);
    GLERR(glGetLightxv(GL_LIGHT0, GL_SPOT_EXPONENT, f), GL_NO_ERROR);
    TRUE_(f[0] == X(2.5));
    GLERR(glGetMaterialxv(GL_FRONT, GL_SHININESS, f), GL_NO_ERROR);
    TRUE_(f[0] == X(16));
    GLERR(glLineWidthx(0), GL_INVALID_VALUE);
    GLERR(glPointSizex(X(-1)), GL_INVALID_VALUE);
    GLERR(glFogx(GL_FOG_MODE, 0x1234), GL_INVALID_ENUM);
    GLERR(glFogx(GL_FOG_MODE, GL_EXP2), GL_NO_ERROR);
    GLERR(glGetFixedv(GL_FOG_MODE, f), GL_NO_ERROR);
    /* An enum through glGetFixedv is converted as an integer (Mesa). */
    TRUE_(f[0] == (GLfixed)GL_EXP2 << 16);
    GLERR(glLineWidthx(X(2)), GL_NO_ERROR);
    GLERR(glGetFixedv(GL_LINE_WIDTH, f), GL_NO_ERROR);
    TRUE_(f[0] == X(2));
    GLERR(glAlphaFuncx(0x1234, 0), GL_INVALID_ENUM);
    GLERR(glMatrixMode(GL_MODELVIEW), GL_NO_ERROR);
    GLERR(glLoadIdentity(), GL_NO_ERROR);
    {
        GLfixed eq[4] = {X(1), X(-2), X(0.5), X(3)}, got[4] = {0};
        GLfloat eqf[4] = {0.5f, 0.25f, -1.0f, 2.0f}, gotf[4] = {0};
        GLERR(glClipPlanex(GL_CLIP_PLANE0, eq), GL_NO_ERROR);
        GLERR(glGetClipPlanex(GL_CLIP_PLANE0, got), GL_NO_ERROR);
        TRUE_(memcmp(eq, got, sizeof eq) == 0);
        GLERR(glClipPlanef(GL_CLIP_PLANE1, eqf), GL_NO_ERROR);
        GLERR(glGetClipPlanef(GL_CLIP_PLANE1, gotf), GL_NO_ERROR);
        TRUE_(memcmp(eqf, gotf, sizeof eqf) == 0);
        GLERR(glClipPlanex(0x1234, eq), GL_INVALID_ENUM);
    }
    GLERR(glFrustumf(-1, 1, -1, 1, 0, 2), GL_INVALID_VALUE);
    GLERR(glFrustumx(X(-1), X(1), X(-1), X(1), X(1), X(1)), GL_INVALID_VALUE);
    GLERR(glDepthRangef(0.25f, 0.75f), GL_NO_ERROR);
    GLERR(glGetFixedv(GL_DEPTH_RANGE, f), GL_NO_ERROR);
    TRUE_(f[0] == X(0.25) && f[1] == X(0.75));
    if (strstr(ext, "GL_OES_matrix_get")) { /* softgl has it, Mesa does not */
        GLERR(glGetIntegerv(GL_MODELVIEW_MATRIX_FLOAT_AS_INT_BITS_OES, i), GL_NO_ERROR);
        float one = 1.0f;
        GLint bits;
        memcpy(&bits, &one, 4);
        TRUE_(i[0] == bits && i[1] == 0);
    }
    {
        GLint fmt = 0, type = 0;
        unsigned char px[4];
        GLERR(glGetIntegerv(GL_IMPLEMENTATION_COLOR_READ_FORMAT_OES, &fmt), GL_NO_ERROR);
        GLERR(glGetIntegerv(GL_IMPLEMENTATION_COLOR_READ_TYPE_OES, &type), GL_NO_ERROR);
        if (fmt == GL_RGBA && type == GL_UNSIGNED_BYTE)
            GLERR(glReadPixels(0, 0, 1, 1, (GLenum)fmt, (GLenum)type, px), GL_NO_ERROR);
        else
            TRUE_(fmt != 0 && type != 0);
    }
}

int main(int argc, char **argv) {
    const EGLint cattr[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE,
                            EGL_OPENGL_ES_BIT, EGL_RED_SIZE, 8, EGL_DEPTH_SIZE, 16, EGL_NONE};
    const EGLint pattr[] = {EGL_WIDTH, W, EGL_HEIGHT, H, EGL_NONE};
    const EGLint xattr[] = {EGL_CONTEXT_CLIENT_VERSION, 1, EGL_NONE};
    EGLConfig cfg;
    EGLint n = 0;
    EGLDisplay dpy;
    EGLSurface surf;
    EGLContext ctx;
    static unsigned char px[W * H * 4];
    const char *renderer;

    if (argc < 2) {
        fprintf(stderr, "usage: %s OUT.ppm\n", argv[0]);
        return 2;
    }
    dpy = eglGetPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, NULL);
    if (!dpy || !eglInitialize(dpy, NULL, NULL)) {
        fprintf(stderr, "no surfaceless EGL display (0x%x)\n", eglGetError());
        return 1;
    }
    if (!eglChooseConfig(dpy, cattr, &cfg, 1, &n) || n != 1) {
        fprintf(stderr, "no OpenGL ES pbuffer config\n");
        return 1;
    }
    surf = eglCreatePbufferSurface(dpy, cfg, pattr);
    if (!eglBindAPI(EGL_OPENGL_ES_API)) {
        fprintf(stderr, "eglBindAPI(EGL_OPENGL_ES_API) failed\n");
        return 1;
    }
    ctx = eglCreateContext(dpy, cfg, EGL_NO_CONTEXT, xattr);
    if (!surf || !ctx || !eglMakeCurrent(dpy, surf, surf, ctx)) {
        fprintf(stderr, "no OpenGL ES 1 context (0x%x)\n", eglGetError());
        return 1;
    }
    renderer = (const char *)glGetString(GL_RENDERER);
    printf("renderer: %s\nversion: %s\n", renderer, (const char *)glGetString(GL_VERSION));
    draw();
    glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, px);
    {
        FILE *f = fopen(argv[1], "wb");
        if (!f)
            return 1;
        fprintf(f, "P6\n%d %d\n255\n", W, H);
        for (int y = H - 1; y >= 0; y--)
            for (int x = 0; x < W; x++)
                fwrite(&px[(y * W + x) * 4], 1, 3, f);
        fclose(f);
    }
    errors(dpy, cfg, ctx, strstr(renderer, "softgl") != NULL);
    printf("%d checks, %d failed\n", checks, failed);
    eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglTerminate(dpy);
    return failed ? 1 : 0;
}
