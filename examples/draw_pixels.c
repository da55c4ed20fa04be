/*
 * draw_pixels.c -- putting images straight into the framebuffer.
 *
 * glDrawPixels writes a rectangle of pixels at the current raster position, after
 * unpacking them from client memory and passing them through the pixel transfer
 * stage; glBitmap draws a 1-bit image in the raster colour, the way fonts were
 * drawn. A 4 x 4 grid of 64 x 64 cells, from the top left:
 *   row 1: the same picture as RGBA bytes (zoomed 2x), BGR bytes, packed RGB 5-6-5,
 *          packed RGBA 4-4-4-4 (REV) -- four ways to say the same colours
 *   row 2: LUMINANCE floats; LUMINANCE_ALPHA shorts blended over a stripe;
 *          RED, GREEN and BLUE drawn one by one through glColorMask; ALPHA bytes
 *          blended over a colour
 *   row 3: COLOR_INDEX through a palette (the I_TO_R/G/B maps); zoom 0.5; zoom
 *          -1.4 (mirrored, fractional); scale and bias, then MAP_COLOR inversion
 *   row 4: text drawn with glBitmap (the raster position advances per glyph);
 *          a depth image drawn under a quad with the depth test; a stencil image
 *          used as a mask for a fill
 */
#define GL_GLEXT_PROTOTYPES /* glWindowPos (OpenGL 1.4) is declared in glext.h */
#include "lecture.h"

#define P 32 /* picture size */

static unsigned char rgba[P * P * 4];

static void make_picture(void)
{
    int x, y;
    for (y = 0; y < P; y++)
        for (x = 0; x < P; x++) {
            unsigned char *p = rgba + 4 * (y * P + x);
            p[0] = (unsigned char)(x * 255 / (P - 1));
            p[1] = (unsigned char)(y * 255 / (P - 1));
            p[2] = ((x / 4 + y / 4) & 1) ? 220 : 40;
            p[3] = (unsigned char)((x + y) * 255 / (2 * P - 2));
        }
}

/* An 8 x 8 font for the letters we need, rows from the bottom (as glBitmap reads). */
static const unsigned char glyph_S[8] = {0x7c, 0xc6, 0x06, 0x7c, 0xc0, 0xc6, 0x7c, 0x00};
static const unsigned char glyph_O[8] = {0x7c, 0xc6, 0xc6, 0xc6, 0xc6, 0xc6, 0x7c, 0x00};
static const unsigned char glyph_F[8] = {0xc0, 0xc0, 0xc0, 0xf8, 0xc0, 0xc0, 0xfe, 0x00};
static const unsigned char glyph_T[8] = {0x18, 0x18, 0x18, 0x18, 0x18, 0x18, 0xff, 0x00};
static const unsigned char glyph_G[8] = {0x7c, 0xc6, 0xce, 0xc0, 0xc0, 0xc6, 0x7c, 0x00};
static const unsigned char glyph_L[8] = {0xfe, 0xc0, 0xc0, 0xc0, 0xc0, 0xc0, 0xc0, 0x00};
static const unsigned char glyph_P[8] = {0xc0, 0xc0, 0xc0, 0xfc, 0xc6, 0xc6, 0xfc, 0x00};
static const unsigned char glyph_X[8] = {0xc6, 0x6c, 0x38, 0x38, 0x6c, 0xc6, 0xc6, 0x00};
static const unsigned char glyph_I[8] = {0x7e, 0x18, 0x18, 0x18, 0x18, 0x18, 0x7e, 0x00};
static const unsigned char glyph_E[8] = {0xfe, 0xc0, 0xc0, 0xf8, 0xc0, 0xc0, 0xfe, 0x00};

static void text(const char *s)
{
    for (; *s; s++) {
        const unsigned char *g = NULL;
        switch (*s) {
        case 'S': g = glyph_S; break;
        case 'O': g = glyph_O; break;
        case 'F': g = glyph_F; break;
        case 'T': g = glyph_T; break;
        case 'G': g = glyph_G; break;
        case 'L': g = glyph_L; break;
        case 'P': g = glyph_P; break;
        case 'X': g = glyph_X; break;
        case 'I': g = glyph_I; break;
        case 'E': g = glyph_E; break;
        }
        /* A space draws nothing but still moves the raster position. */
        glBitmap(g ? 8 : 0, g ? 8 : 0, 0, 0, 9, 0, g);
    }
}

static void cell(int col, int row, int dx, int dy)
{
    /* Row 1 is the top one. */
    glWindowPos2i(col * 64 + dx, (3 - row) * 64 + dy);
}

int main(int argc, char **argv)
{
    static unsigned char bgr[P * P * 3];
    static unsigned short rgb565[P * P], rgba4444[P * P], la16[P * P * 2];
    static float lum[P * P];
    static unsigned char index[P * P], alpha[P * P], red[P * P];
    static float depth[64 * 64];
    static unsigned char stencil[64 * 64];
    GLfloat palette_r[16], palette_g[16], palette_b[16], palette_a[16];
    GLfloat identity[256], invert[256];
    int i, x, y;

    lecture_open(256, 256);
    make_picture();
    for (i = 0; i < P * P; i++) {
        const unsigned char *p = rgba + 4 * i;
        bgr[3 * i + 0] = p[2];
        bgr[3 * i + 1] = p[1];
        bgr[3 * i + 2] = p[0];
        rgb565[i] = (unsigned short)(((p[0] >> 3) << 11) | ((p[1] >> 2) << 5) | (p[2] >> 3));
        /* 4-4-4-4 REV: red in the lowest nibble. */
        rgba4444[i] = (unsigned short)((p[0] >> 4) | ((p[1] >> 4) << 4) | ((p[2] >> 4) << 8) | (0xf << 12));
        lum[i] = (p[0] + p[1]) / 510.0f;
        la16[2 * i] = (unsigned short)(p[1] * 257);
        la16[2 * i + 1] = (unsigned short)(p[3] * 257);
        index[i] = (unsigned char)(((i % P) / 4 + (i / P) / 4) % 16);
        alpha[i] = p[3];
        red[i] = p[0];
    }
    for (i = 0; i < 256; i++) {
        identity[i] = i / 255.0f;
        invert[i] = 1.0f - i / 255.0f;
    }
    for (i = 0; i < 16; i++) {
        palette_r[i] = (i & 1) ? 1.0f : 0.2f;
        palette_g[i] = (i & 2) ? 0.9f : 0.1f;
        palette_b[i] = (i & 4) ? 0.8f : 0.3f;
        palette_a[i] = 1.0f;
    }

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 256, 0, 256, -1, 1); /* one unit a pixel, for glRect and the quad */
    glMatrixMode(GL_MODELVIEW);
    glClearColor(0.15f, 0.15f, 0.2f, 1);
    glClearStencil(0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);

    /* Row 1: one picture, four formats. */
    cell(0, 0, 0, 0);
    glPixelZoom(2, 2);
    glDrawPixels(P, P, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
    glPixelZoom(1, 1);
    cell(1, 0, 16, 16);
    glDrawPixels(P, P, GL_BGR, GL_UNSIGNED_BYTE, bgr);
    cell(2, 0, 16, 16);
    glDrawPixels(P, P, GL_RGB, GL_UNSIGNED_SHORT_5_6_5, rgb565);
    cell(3, 0, 16, 16);
    glDrawPixels(P, P, GL_RGBA, GL_UNSIGNED_SHORT_4_4_4_4_REV, rgba4444);

    /* Row 2: one- and two-channel formats. */
    cell(0, 1, 16, 16);
    glDrawPixels(P, P, GL_LUMINANCE, GL_FLOAT, lum);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glColor3f(0.9f, 0.5f, 0.1f);
    glRecti(64 + 16, 128 + 28, 64 + 48, 128 + 36);
    cell(1, 1, 16, 16);
    glDrawPixels(P, P, GL_LUMINANCE_ALPHA, GL_UNSIGNED_SHORT, la16);
    glDisable(GL_BLEND);
    cell(2, 1, 16, 16);
    glColorMask(1, 0, 0, 0);
    glDrawPixels(P, P, GL_RED, GL_UNSIGNED_BYTE, red);
    glColorMask(0, 1, 0, 0);
    glDrawPixels(P, P, GL_GREEN, GL_UNSIGNED_BYTE, alpha);
    glColorMask(0, 0, 1, 0);
    glDrawPixels(P, P, GL_BLUE, GL_UNSIGNED_BYTE, index);
    glColorMask(1, 1, 1, 1);
    glColor3f(0.2f, 0.6f, 1.0f);
    glRecti(192 + 8, 128 + 8, 192 + 56, 128 + 56);
    glEnable(GL_BLEND);
    glBlendFunc(GL_ZERO, GL_SRC_ALPHA); /* darken by the image's alpha */
    cell(3, 1, 16, 16);
    glDrawPixels(P, P, GL_ALPHA, GL_UNSIGNED_BYTE, alpha);
    glDisable(GL_BLEND);

    /* Row 3: colour indices, zoom, transfer. */
    glPixelMapfv(GL_PIXEL_MAP_I_TO_R, 16, palette_r);
    glPixelMapfv(GL_PIXEL_MAP_I_TO_G, 16, palette_g);
    glPixelMapfv(GL_PIXEL_MAP_I_TO_B, 16, palette_b);
    glPixelMapfv(GL_PIXEL_MAP_I_TO_A, 16, palette_a);
    cell(0, 2, 16, 16);
    glDrawPixels(P, P, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, index);
    cell(1, 2, 24, 24);
    glPixelZoom(0.5f, 0.5f);
    glDrawPixels(P, P, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
    cell(2, 2, 56, 8);
    glPixelZoom(-1.4f, 1.4f); /* no group edge falls on a pixel centre */
    glDrawPixels(P, P, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
    glPixelZoom(1, 1);
    /* MAP_COLOR looks every component up in its map: invert green only. */
    glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 256, identity);
    glPixelMapfv(GL_PIXEL_MAP_G_TO_G, 256, invert);
    glPixelMapfv(GL_PIXEL_MAP_B_TO_B, 256, identity);
    glPixelMapfv(GL_PIXEL_MAP_A_TO_A, 256, identity);
    glPixelTransferi(GL_MAP_COLOR, GL_TRUE);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, P / 2);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, P);
    cell(3, 2, 36, 16);
    /* Blue is masked off: Mesa's llvmpipe looks blue up differently from softpipe
     * (measured: b' = b/2 + 1/2 with an identity map), so it makes a poor golden. */
    glColorMask(1, 1, 0, 1);
    glDrawPixels(P / 2, P, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
    glColorMask(1, 1, 1, 1);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glPixelTransferi(GL_MAP_COLOR, GL_FALSE);
    glPixelTransferf(GL_RED_SCALE, 0.5f);
    glPixelTransferf(GL_BLUE_BIAS, 0.25f);
    cell(3, 2, 4, 16);
    glDrawPixels(P / 2, P, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
    glPixelTransferf(GL_RED_SCALE, 1);
    glPixelTransferf(GL_BLUE_BIAS, 0);

    /* Row 4: text, depth and stencil images. */
    glColor3f(1.0f, 1.0f, 0.3f);
    cell(0, 3, 4, 40);
    text("SOFT GL");
    glColor3f(0.4f, 1.0f, 0.6f);
    cell(0, 3, 4, 24);
    text("PIXELS");
    glColor3f(1.0f, 0.4f, 0.4f);
    cell(0, 3, 4, 8);
    text("TO FX");

    /* A depth ramp drawn into the depth buffer (colour from the raster position)... */
    for (y = 0; y < 64; y++)
        for (x = 0; x < 64; x++)
            depth[y * 64 + x] = (float)x / 63.0f;
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_ALWAYS);
    glColor3f(0.3f, 0.3f, 0.9f);
    cell(2, 3, 0, 0);
    glDrawPixels(64, 64, GL_DEPTH_COMPONENT, GL_FLOAT, depth);
    /* ...then a quad at depth 0.5 wins where the ramp is farther. */
    glDepthFunc(GL_LESS);
    glColor3f(1.0f, 0.6f, 0.2f);
    glBegin(GL_QUADS);
    glVertex3f(128 + 8, 8, 0);
    glVertex3f(128 + 56, 8, 0);
    glVertex3f(128 + 56, 56, 0);
    glVertex3f(128 + 8, 56, 0);
    glEnd();
    glDisable(GL_DEPTH_TEST);

    /* A disc written straight into the stencil buffer, then a fill through it. */
    for (y = 0; y < 64; y++)
        for (x = 0; x < 64; x++) {
            int dx = x - 32, dy = y - 32;
            stencil[y * 64 + x] = (unsigned char)(dx * dx + dy * dy < 26 * 26 ? 1 + (x / 8 + y / 8) % 2 : 0);
        }
    cell(3, 3, 0, 0);
    glDrawPixels(64, 64, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, stencil);
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_EQUAL, 1, 0xff);
    glColor3f(0.9f, 0.9f, 0.9f);
    glRecti(192, 0, 256, 64);
    glStencilFunc(GL_EQUAL, 2, 0xff);
    glColor3f(0.8f, 0.1f, 0.5f);
    glRecti(192, 0, 256, 64);
    glDisable(GL_STENCIL_TEST);

    return lecture_close(argc, argv, "draw_pixels");
}
