/*
 * lecture.h -- what every program of the texture-mapping lecture shares.
 *
 *   lecture_open(w, h)       an off-screen OpenGL context (OSMesa) of w x h pixels
 *   lecture_close(...)       finish, report GL errors, save the picture as a PPM file
 *   make_test_picture(...)   the picture we paste on our polygons (the slides used a
 *                            photo of a rooster; we paint a picture in C instead)
 *   make_checker(...)        a two-colour checkerboard
 *
 * Build any lecture program with
 *   cc prog.c $(pkg-config --cflags --libs osmesa glu) -lm
 * and run it as  ./a.out [output.ppm]
 */
#ifndef LECTURE_H
#define LECTURE_H

#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glu.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Tokens of OpenGL 1.3/1.4, in case an old gl.h lacks them. */
#ifndef GL_CLAMP_TO_EDGE
#define GL_CLAMP_TO_EDGE 0x812F
#endif
#ifndef GL_CLAMP_TO_BORDER
#define GL_CLAMP_TO_BORDER 0x812D
#endif
#ifndef GL_MIRRORED_REPEAT
#define GL_MIRRORED_REPEAT 0x8370
#endif

static OSMesaContext lecture_ctx;
static unsigned char *lecture_pixels; /* RGBA, row 0 is the BOTTOM row */
static int lecture_w, lecture_h;

/* Create an RGBA context with a 24-bit depth and an 8-bit stencil buffer, drawing
 * into memory we own, and make it current. Exits on failure. */
static inline void lecture_open(int w, int h)
{
    lecture_w = w;
    lecture_h = h;
    lecture_ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    if (!lecture_ctx) {
        fprintf(stderr, "OSMesaCreateContextExt failed\n");
        exit(1);
    }
    lecture_pixels = calloc((size_t)w * (size_t)h, 4);
    if (!lecture_pixels) {
        fprintf(stderr, "out of memory\n");
        exit(1);
    }
    if (!OSMesaMakeCurrent(lecture_ctx, lecture_pixels, GL_UNSIGNED_BYTE, w, h)) {
        fprintf(stderr, "OSMesaMakeCurrent failed\n");
        exit(1);
    }
}

/* Wait for OpenGL to finish, report any GL error, write the picture to argv[1]
 * (or "<name>.ppm") as a binary PPM, top row first, and tear the context down.
 * Returns the program's exit status: 0 only when all went well. */
static inline int lecture_close(int argc, char **argv, const char *name)
{
    char fallback[256];
    const char *path = argc > 1 ? argv[1] : fallback;
    int status = 0, n, y;
    GLenum err;
    FILE *f;

    snprintf(fallback, sizeof fallback, "%s.ppm", name);
    glFinish();
    for (n = 0; n < 8 && (err = glGetError()) != GL_NO_ERROR; n++) {
        fprintf(stderr, "%s: glGetError() = 0x%04x\n", name, (unsigned)err);
        status = 1;
    }

    f = fopen(path, "wb");
    if (!f) {
        perror(path);
        return 1;
    }
    fprintf(f, "P6\n%d %d\n255\n", lecture_w, lecture_h);
    for (y = lecture_h - 1; y >= 0; y--) { /* PPM wants the top row first */
        const unsigned char *row = lecture_pixels + (size_t)y * lecture_w * 4;
        int x;
        for (x = 0; x < lecture_w; x++)
            fwrite(row + 4 * x, 1, 3, f); /* drop alpha */
    }
    if (fclose(f) != 0) {
        perror(path);
        status = 1;
    }

    OSMesaDestroyContext(lecture_ctx);
    free(lecture_pixels);
    return status;
}

/* A tiny linear congruential generator: the same "noise" on every machine. */
static unsigned lecture_seed = 12345u;
static inline int lecture_noise(int amplitude)
{
    lecture_seed = lecture_seed * 1103515245u + 12345u;
    return (int)((lecture_seed >> 16) % (unsigned)(2 * amplitude + 1)) - amplitude;
}

static inline unsigned char clamp255(int v)
{
    return (unsigned char)(v < 0 ? 0 : v > 255 ? 255 : v);
}

/*
 * The test picture, w x h RGB texels (w and h at least 16), row 0 at the bottom
 * as glTexImage2D expects. It is made to make sampling errors visible:
 *   - a colour gradient everywhere (red grows to the right, green upwards),
 *   - bottom-left: a black and white checkerboard (nearest vs linear),
 *   - bottom-right: thin diagonal stripes (aliasing, MIP-maps),
 *   - top-right: concentric rings (moire),
 *   - top-left: a big letter "F", so mirrored or rotated textures are obvious,
 *   - a one-texel frame: red left, blue right, green bottom, yellow top (clamping),
 *   - a little deterministic noise on top of it all.
 * Only integer arithmetic, so every machine paints the same picture.
 */
static inline void make_test_picture(unsigned char *rgb, int w, int h)
{
    int x, y;
    int cell = w / 16 > 2 ? w / 16 : 2; /* checker cell, in texels */
    int stripe = w / 64 > 1 ? w / 64 : 1; /* stripe width */
    lecture_seed = 12345u;
    for (y = 0; y < h; y++) {
        for (x = 0; x < w; x++) {
            unsigned char *p = rgb + 3 * ((size_t)y * w + x);
            int r = 255 * x / (w - 1), g = 255 * y / (h - 1), b = 160;
            int left = x < w / 2, bottom = y < h / 2;
            if (left && bottom) { /* checkerboard */
                int on = ((x / cell) + (y / cell)) & 1;
                r = g = b = on ? 240 : 20;
            } else if (!left && bottom) { /* diagonal stripes */
                if (((x + y) / stripe) % 3 == 0) {
                    r = 250; g = 250; b = 40;
                }
            } else if (!left && !bottom) { /* rings around the quadrant's centre */
                int dx = 2 * x - (3 * w) / 2, dy = 2 * y - (3 * h) / 2;
                int d2 = (dx * dx + dy * dy) * 64 / (w * w / 16 + 1);
                if ((d2 / 16) % 2 == 0) {
                    r = 30; g = 60; b = 220;
                }
            } else { /* letter F in the top-left quadrant */
                int u = (x * 8) / (w / 2), v = ((y - h / 2) * 8) / (h / 2); /* 0..7 */
                int bar = (u >= 2 && u <= 3 && v >= 1 && v <= 6) /* stem */
                          || (u >= 2 && u <= 6 && v == 6)        /* top bar */
                          || (u >= 2 && u <= 5 && v == 4);       /* middle bar */
                if (bar) {
                    r = 200; g = 20; b = 200;
                }
            }
            if (x == 0) { r = 255; g = 0; b = 0; }
            else if (x == w - 1) { r = 0; g = 0; b = 255; }
            else if (y == 0) { r = 0; g = 200; b = 0; }
            else if (y == h - 1) { r = 255; g = 230; b = 0; }
            else {
                int n = lecture_noise(6);
                r += n;
                g += n;
                b += n;
            }
            p[0] = clamp255(r);
            p[1] = clamp255(g);
            p[2] = clamp255(b);
        }
    }
}

/* A w x h RGB checkerboard with squares of `cell` texels in colours a and b. */
static inline void make_checker(unsigned char *rgb, int w, int h, int cell,
                         const unsigned char a[3], const unsigned char b[3])
{
    int x, y;
    for (y = 0; y < h; y++)
        for (x = 0; x < w; x++)
            memcpy(rgb + 3 * ((size_t)y * w + x), (((x / cell) + (y / cell)) & 1) ? b : a, 3);
}

#endif /* LECTURE_H */
