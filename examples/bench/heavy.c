/*
 * heavy.c -- the heaviest draw of some of `softgl bench --programs`' programs, alone,
 * in an off-screen OSMesa context, for A/B runs of two builds (the programs themselves
 * run under Xvfb with their own timing and are too noisy for that).
 *
 *   heavy SCENE FRAMES WIDTH HEIGHT OUT.ppm
 *
 * prints "frame MS" per frame (the draw and glFinish), then writes the last frame as a
 * binary PPM (top row first). Scenes, each as the program's call trace shows it:
 *
 *   blur  xscreensaver-gl's glblur overlay: a 128^2 LUMINANCE texture (LINEAR, REPEAT,
 *         MODULATE) on 15 window-filling quads of colour (1, 1, 1, alpha), each
 *         texture rectangle a little inside the last, blended SRC_ALPHA, ONE.
 *   grid  armagetronad's menu background: one window-filling quad of a 256^2 RGB5
 *         texture made of luminance data, LINEAR_MIPMAP_LINEAR, REPEAT, MODULATE by
 *         (0.2, 0.2, 0.2, 1), 16 x 12 repeats turned by the texture matrix, with the
 *         alpha test GREATER 0 and the SRC_ALPHA, ONE_MINUS_SRC_ALPHA blend.
 *
 * Inputs are made with integer arithmetic, so every build draws the same image.
 */
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glu.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

static int W, H;

static double now_ms(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
}

/* A luminance pattern: soft rings and a checker, in integers. */
static void pattern(unsigned char *l, int s)
{
    int i, j;
    for (j = 0; j < s; j++)
        for (i = 0; i < s; i++) {
            int dx = i - s / 2, dy = j - s / 2;
            int r = (dx * dx + dy * dy) * 64 / (s * s / 4);
            int v = (r * 37 % 200) + ((((i >> 4) ^ (j >> 4)) & 1) ? 40 : 0);
            l[j * s + i] = (unsigned char)(v > 255 ? 255 : v);
        }
}

static void blur_setup(void)
{
    static unsigned char l[128 * 128];
    GLuint t;
    pattern(l, 128);
    glGenTextures(1, &t);
    glBindTexture(GL_TEXTURE_2D, t);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE, 128, 128, 0, GL_LUMINANCE,
                 GL_UNSIGNED_BYTE, l);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glEnable(GL_TEXTURE_2D);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE);
    glEnable(GL_BLEND);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, W, H, 0, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

static void blur_frame(void)
{
    int times = 15, i;
    float inc = 0.02f * (25.0f / times), spost = 0, alpha = 0.2f;
    float alpha_inc = alpha / times;
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_QUADS);
    for (i = 0; i < times; i++) {
        glColor4f(1, 1, 1, alpha);
        glTexCoord2f(0 + spost, 1 - spost);
        glVertex2f(0, 0);
        glTexCoord2f(0 + spost, 0 + spost);
        glVertex2f(0, (float)H);
        glTexCoord2f(1 - spost, 0 + spost);
        glVertex2f((float)W, (float)H);
        glTexCoord2f(1 - spost, 1 - spost);
        glVertex2f((float)W, 0);
        spost += inc;
        alpha -= alpha_inc;
    }
    glEnd();
}

static void grid_setup(void)
{
    static unsigned char l[256 * 256];
    static const GLfloat m[16] = {0.8f, 0.2f, 0, 0, -0.2f, 0.8f, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    GLuint t;
    pattern(l, 256);
    glGenTextures(1, &t);
    glBindTexture(GL_TEXTURE_2D, t);
    glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_TRUE);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB5, 256, 256, 0, GL_LUMINANCE, GL_UNSIGNED_BYTE, l);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glEnable(GL_TEXTURE_2D);
    glEnable(GL_ALPHA_TEST);
    glAlphaFunc(GL_GREATER, 0);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glEnable(GL_BLEND);
    glMatrixMode(GL_TEXTURE);
    glLoadMatrixf(m);
    glMatrixMode(GL_MODELVIEW);
}

static void grid_frame(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glColor4f(0.2f, 0.2f, 0.2f, 1);
    glBegin(GL_QUADS);
    glTexCoord2d(0.3010661, 0.1806397);
    glVertex2f(-1, -1);
    glTexCoord2d(16.3010654, 0.1806397);
    glVertex2f(1, -1);
    glTexCoord2d(16.3010654, -11.8193607);
    glVertex2f(1, 1);
    glTexCoord2d(0.3010661, -11.8193607);
    glVertex2f(-1, 1);
    glEnd();
}

int main(int argc, char **argv)
{
    const char *scene;
    int frames, f, x, y;
    unsigned char *px;
    OSMesaContext ctx;
    FILE *out;
    if (argc != 6) {
        fprintf(stderr, "usage: heavy SCENE FRAMES WIDTH HEIGHT OUT.ppm\n");
        return 2;
    }
    scene = argv[1];
    frames = atoi(argv[2]);
    W = atoi(argv[3]);
    H = atoi(argv[4]);
    px = malloc((size_t)W * H * 4);
    ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, px, GL_UNSIGNED_BYTE, W, H)) {
        fprintf(stderr, "heavy: no OSMesa context\n");
        return 1;
    }
    glViewport(0, 0, W, H);
    if (!strcmp(scene, "blur"))
        blur_setup();
    else if (!strcmp(scene, "grid"))
        grid_setup();
    else {
        fprintf(stderr, "heavy: unknown scene %s\n", scene);
        return 2;
    }
    for (f = 0; f < frames; f++) {
        double t0 = now_ms();
        if (!strcmp(scene, "blur"))
            blur_frame();
        else
            grid_frame();
        glFinish();
        printf("frame %.3f\n", now_ms() - t0);
    }
    out = fopen(argv[5], "wb");
    if (!out)
        return 1;
    fprintf(out, "P6\n%d %d\n255\n", W, H);
    for (y = H - 1; y >= 0; y--)
        for (x = 0; x < W; x++)
            fwrite(px + ((size_t)y * W + x) * 4, 1, 3, out);
    fclose(out);
    OSMesaDestroyContext(ctx);
    return 0;
}
