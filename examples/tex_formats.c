/*
 * tex_formats.c -- every internal format of OpenGL 1.5 from every external format
 * and type, the unpack modes and the pixel transfer applied to texture images.
 *
 * Each upload is a 4 x 2 texture drawn 1:1 with NEAREST filtering as a 4 x 4 tile:
 * the bottom two rows show the texture's RGB (REPLACE), the top two its alpha
 * (COMBINE, REPLACE of the texture's SRC_ALPHA), so both the colour and the alpha
 * the GL stored are visible exactly.
 *
 *   the main grid: one row per internal format (1..4, the base formats, every
 *     sized format of table 3.16, the generic compressed formats of table 3.18),
 *     one column per external format x type: RGBA RGB BGRA BGR LUMINANCE
 *     LUMINANCE_ALPHA ALPHA RED GREEN BLUE COLOR_INDEX with every scalar type,
 *     then the packed types of 1.2 with RGB / RGBA / BGRA;
 *   below it: depth textures (DEPTH_COMPONENT, 16, 24, 32) from every scalar type
 *     shown as luminance; the unpack modes (alignment, row length, skip pixels and
 *     rows, swap bytes, LSB first, image height and skip images of a 3D texture);
 *     the pixel transfer (scale, bias, colour maps, index shift/offset, depth scale
 *     and bias) applied by glTexImage and glTexSubImage.
 */
#include "lecture.h"

#ifndef GL_BGR
#define GL_BGR 0x80E0
#define GL_BGRA 0x80E1
#endif
#ifndef GL_UNSIGNED_BYTE_3_3_2
#define GL_UNSIGNED_BYTE_3_3_2 0x8032
#define GL_UNSIGNED_SHORT_4_4_4_4 0x8033
#define GL_UNSIGNED_SHORT_5_5_5_1 0x8034
#define GL_UNSIGNED_INT_8_8_8_8 0x8035
#define GL_UNSIGNED_INT_10_10_10_2 0x8036
#define GL_UNSIGNED_BYTE_2_3_3_REV 0x8362
#define GL_UNSIGNED_SHORT_5_6_5 0x8363
#define GL_UNSIGNED_SHORT_5_6_5_REV 0x8364
#define GL_UNSIGNED_SHORT_4_4_4_4_REV 0x8365
#define GL_UNSIGNED_SHORT_1_5_5_5_REV 0x8366
#define GL_UNSIGNED_INT_8_8_8_8_REV 0x8367
#define GL_UNSIGNED_INT_2_10_10_10_REV 0x8368
#endif
#ifndef GL_COMBINE
#define GL_COMBINE 0x8570
#define GL_COMBINE_RGB 0x8571
#define GL_SOURCE0_RGB 0x8580
#define GL_OPERAND0_RGB 0x8590
#endif
#ifndef GL_COMPRESSED_RGB
#define GL_COMPRESSED_ALPHA 0x84E9
#define GL_COMPRESSED_LUMINANCE 0x84EA
#define GL_COMPRESSED_LUMINANCE_ALPHA 0x84EB
#define GL_COMPRESSED_INTENSITY 0x84EC
#define GL_COMPRESSED_RGB 0x84ED
#define GL_COMPRESSED_RGBA 0x84EE
#endif
#ifndef GL_DEPTH_COMPONENT16
#define GL_DEPTH_COMPONENT16 0x81A5
#define GL_DEPTH_COMPONENT24 0x81A6
#define GL_DEPTH_COMPONENT32 0x81A7
#endif
#ifndef GL_TEXTURE_3D
#define GL_TEXTURE_3D 0x806F
#define GL_UNPACK_SKIP_IMAGES 0x806D
#define GL_UNPACK_IMAGE_HEIGHT 0x806E
#endif

#define TW 4 /* texture width */
#define TH 2 /* texture height */
#define TILE 4
#define COLS 100
#define W (COLS * TILE)
#define H 256

static const GLint internal_formats[] = {
    1, 2, 3, 4,
    GL_ALPHA, GL_ALPHA4, GL_ALPHA8, GL_ALPHA12, GL_ALPHA16,
    GL_LUMINANCE, GL_LUMINANCE4, GL_LUMINANCE8, GL_LUMINANCE12, GL_LUMINANCE16,
    GL_LUMINANCE_ALPHA, GL_LUMINANCE4_ALPHA4, GL_LUMINANCE6_ALPHA2, GL_LUMINANCE8_ALPHA8,
    GL_LUMINANCE12_ALPHA4, GL_LUMINANCE12_ALPHA12, GL_LUMINANCE16_ALPHA16,
    GL_INTENSITY, GL_INTENSITY4, GL_INTENSITY8, GL_INTENSITY12, GL_INTENSITY16,
    GL_RGB, GL_R3_G3_B2, GL_RGB4, GL_RGB5, GL_RGB8, GL_RGB10, GL_RGB12, GL_RGB16,
    GL_RGBA, GL_RGBA2, GL_RGBA4, GL_RGB5_A1, GL_RGBA8, GL_RGB10_A2, GL_RGBA12, GL_RGBA16,
    GL_COMPRESSED_ALPHA, GL_COMPRESSED_LUMINANCE, GL_COMPRESSED_LUMINANCE_ALPHA,
    GL_COMPRESSED_INTENSITY, GL_COMPRESSED_RGB, GL_COMPRESSED_RGBA,
};
#define N_INTERNAL (int)(sizeof internal_formats / sizeof internal_formats[0])

static const GLenum scalar_formats[] = {
    GL_RGBA, GL_RGB, GL_BGRA, GL_BGR, GL_LUMINANCE, GL_LUMINANCE_ALPHA, GL_ALPHA,
    GL_RED, GL_GREEN, GL_BLUE, GL_COLOR_INDEX,
};
static const GLenum scalar_types[] = {
    GL_UNSIGNED_BYTE, GL_BYTE, GL_UNSIGNED_SHORT, GL_SHORT, GL_UNSIGNED_INT, GL_INT, GL_FLOAT,
};

struct packed {
    GLenum format, type;
};
static const struct packed packed_types[] = {
    {GL_RGB, GL_UNSIGNED_BYTE_3_3_2}, {GL_RGB, GL_UNSIGNED_BYTE_2_3_3_REV},
    {GL_RGB, GL_UNSIGNED_SHORT_5_6_5}, {GL_RGB, GL_UNSIGNED_SHORT_5_6_5_REV},
    {GL_RGBA, GL_UNSIGNED_SHORT_4_4_4_4}, {GL_BGRA, GL_UNSIGNED_SHORT_4_4_4_4},
    {GL_RGBA, GL_UNSIGNED_SHORT_4_4_4_4_REV}, {GL_BGRA, GL_UNSIGNED_SHORT_4_4_4_4_REV},
    {GL_RGBA, GL_UNSIGNED_SHORT_5_5_5_1}, {GL_BGRA, GL_UNSIGNED_SHORT_5_5_5_1},
    {GL_RGBA, GL_UNSIGNED_SHORT_1_5_5_5_REV}, {GL_BGRA, GL_UNSIGNED_SHORT_1_5_5_5_REV},
    {GL_RGBA, GL_UNSIGNED_INT_8_8_8_8}, {GL_BGRA, GL_UNSIGNED_INT_8_8_8_8},
    {GL_RGBA, GL_UNSIGNED_INT_8_8_8_8_REV}, {GL_BGRA, GL_UNSIGNED_INT_8_8_8_8_REV},
    {GL_RGBA, GL_UNSIGNED_INT_10_10_10_2}, {GL_BGRA, GL_UNSIGNED_INT_10_10_10_2},
    {GL_RGBA, GL_UNSIGNED_INT_2_10_10_10_REV}, {GL_BGRA, GL_UNSIGNED_INT_2_10_10_10_REV},
};
#define N_PACKED (int)(sizeof packed_types / sizeof packed_types[0])

/* Component c of texel n, in [0, 1]: every texel and component different. */
static float value(int n, int c)
{
    return (float)((n * 37 + c * 91 + 13) % 101) / 100.0f;
}

static int components(GLenum format)
{
    switch (format) {
    case GL_RGBA: case GL_BGRA: return 4;
    case GL_RGB: case GL_BGR: return 3;
    case GL_LUMINANCE_ALPHA: return 2;
    default: return 1;
    }
}

/* Fills `buf` with `count` groups of `format`/`type` (scalar types only). Signed
 * types get some negative values (clamped to 0 by the GL), floats some above 1. */
static size_t fill_scalar(void *buf, GLenum format, GLenum type, int count, int first)
{
    int k = components(format), n, c;
    size_t i = 0;
    for (n = 0; n < count; n++)
        for (c = 0; c < k; c++, i++) {
            float v = value(n + first, c);
            float s = v * 1.2f - 0.1f; /* signed/float: a little outside [0, 1] */
            if (format == GL_COLOR_INDEX)
                v = (float)((n + first) * 5 + 3) / 255.0f; /* indices 3, 8, 13, ... */
            switch (type) {
            case GL_UNSIGNED_BYTE: ((GLubyte *)buf)[i] = (GLubyte)(v * 255 + 0.5f); break;
            case GL_BYTE: ((GLbyte *)buf)[i] = (GLbyte)(format == GL_COLOR_INDEX ? v * 255 / 2 : s * 127); break;
            case GL_UNSIGNED_SHORT: ((GLushort *)buf)[i] = (GLushort)(format == GL_COLOR_INDEX ? v * 255 : v * 65535); break;
            case GL_SHORT: ((GLshort *)buf)[i] = (GLshort)(format == GL_COLOR_INDEX ? v * 255 : s * 32767); break;
            case GL_UNSIGNED_INT: ((GLuint *)buf)[i] = (GLuint)(format == GL_COLOR_INDEX ? v * 255 : v * 4294967040.0); break;
            case GL_INT: ((GLint *)buf)[i] = (GLint)(format == GL_COLOR_INDEX ? v * 255 : s * 2147483520.0); break;
            default: ((GLfloat *)buf)[i] = format == GL_COLOR_INDEX ? v * 255 : s * 1.1f; break;
            }
        }
    return i;
}

static unsigned bits(float v, int b)
{
    return (unsigned)(v * (float)((1u << b) - 1) + 0.5f);
}

/* Fills `buf` with `count` packed pixels; components in the order the format names
 * them, the first component in the type's first (most significant unless _REV) field. */
static void fill_packed(void *buf, GLenum type, int count)
{
    int n;
    for (n = 0; n < count; n++) {
        float a = value(n, 0), b = value(n, 1), c = value(n, 2), d = value(n, 3);
        switch (type) {
        case GL_UNSIGNED_BYTE_3_3_2: ((GLubyte *)buf)[n] = (GLubyte)(bits(a, 3) << 5 | bits(b, 3) << 2 | bits(c, 2)); break;
        case GL_UNSIGNED_BYTE_2_3_3_REV: ((GLubyte *)buf)[n] = (GLubyte)(bits(c, 2) << 6 | bits(b, 3) << 3 | bits(a, 3)); break;
        case GL_UNSIGNED_SHORT_5_6_5: ((GLushort *)buf)[n] = (GLushort)(bits(a, 5) << 11 | bits(b, 6) << 5 | bits(c, 5)); break;
        case GL_UNSIGNED_SHORT_5_6_5_REV: ((GLushort *)buf)[n] = (GLushort)(bits(c, 5) << 11 | bits(b, 6) << 5 | bits(a, 5)); break;
        case GL_UNSIGNED_SHORT_4_4_4_4: ((GLushort *)buf)[n] = (GLushort)(bits(a, 4) << 12 | bits(b, 4) << 8 | bits(c, 4) << 4 | bits(d, 4)); break;
        case GL_UNSIGNED_SHORT_4_4_4_4_REV: ((GLushort *)buf)[n] = (GLushort)(bits(d, 4) << 12 | bits(c, 4) << 8 | bits(b, 4) << 4 | bits(a, 4)); break;
        case GL_UNSIGNED_SHORT_5_5_5_1: ((GLushort *)buf)[n] = (GLushort)(bits(a, 5) << 11 | bits(b, 5) << 6 | bits(c, 5) << 1 | (n & 1)); break;
        case GL_UNSIGNED_SHORT_1_5_5_5_REV: ((GLushort *)buf)[n] = (GLushort)((n & 1) << 15 | bits(c, 5) << 10 | bits(b, 5) << 5 | bits(a, 5)); break;
        case GL_UNSIGNED_INT_8_8_8_8: ((GLuint *)buf)[n] = bits(a, 8) << 24 | bits(b, 8) << 16 | bits(c, 8) << 8 | bits(d, 8); break;
        case GL_UNSIGNED_INT_8_8_8_8_REV: ((GLuint *)buf)[n] = bits(d, 8) << 24 | bits(c, 8) << 16 | bits(b, 8) << 8 | bits(a, 8); break;
        case GL_UNSIGNED_INT_10_10_10_2: ((GLuint *)buf)[n] = bits(a, 10) << 22 | bits(b, 10) << 12 | bits(c, 10) << 2 | (unsigned)(n % 4); break;
        default: /* 2_10_10_10_REV */
            ((GLuint *)buf)[n] = (unsigned)(n % 4) << 30 | bits(c, 10) << 20 | bits(b, 10) << 10 | bits(a, 10); break;
        }
    }
}

static int type_size(GLenum type)
{
    switch (type) {
    case GL_UNSIGNED_BYTE: case GL_BYTE: case GL_UNSIGNED_BYTE_3_3_2: case GL_UNSIGNED_BYTE_2_3_3_REV: return 1;
    case GL_UNSIGNED_SHORT: case GL_SHORT: case GL_UNSIGNED_SHORT_5_6_5: case GL_UNSIGNED_SHORT_5_6_5_REV:
    case GL_UNSIGNED_SHORT_4_4_4_4: case GL_UNSIGNED_SHORT_4_4_4_4_REV:
    case GL_UNSIGNED_SHORT_5_5_5_1: case GL_UNSIGNED_SHORT_1_5_5_5_REV: return 2;
    default: return 4;
    }
}

/* Reverses the bytes of every `size`-byte element (for UNPACK_SWAP_BYTES). */
static void swap_bytes(void *buf, size_t elements, int size)
{
    unsigned char *p = buf;
    size_t i;
    int j;
    for (i = 0; i < elements; i++, p += size)
        for (j = 0; j < size / 2; j++) {
            unsigned char t = p[j];
            p[j] = p[size - 1 - j];
            p[size - 1 - j] = t;
        }
}

/* Draws the bound texture (target) at tile (col, row): RGB below, alpha above. */
static void draw_tile(GLenum target, int col, int row, float r)
{
    float x = (float)(col * TILE), y = (float)(H - (row + 1) * TILE);
    int half;
    glEnable(target);
    for (half = 0; half < 2; half++) {
        float y0 = y + (float)(half * TH);
        if (half == 0) {
            glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
        } else {
            glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE);
            glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_REPLACE);
            glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_RGB, GL_TEXTURE);
            glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND0_RGB, GL_SRC_ALPHA);
        }
        glBegin(GL_QUADS);
        glTexCoord3f(0, 0, r); glVertex2f(x, y0);
        glTexCoord3f(1, 0, r); glVertex2f(x + TW, y0);
        glTexCoord3f(1, 1, r); glVertex2f(x + TW, y0 + TH);
        glTexCoord3f(0, 1, r); glVertex2f(x, y0 + TH);
        glEnd();
    }
    glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND0_RGB, GL_SRC_COLOR);
    glDisable(target);
}

static void nearest(GLenum target)
{
    glTexParameteri(target, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(target, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
}

/* Index-to-RGBA maps for COLOR_INDEX images (always used in RGBA mode). */
static void index_maps(void)
{
    GLfloat m[4][256];
    int i;
    for (i = 0; i < 256; i++) {
        m[0][i] = (float)(i % 64) / 63.0f;
        m[1][i] = (float)(i % 32) / 31.0f;
        m[2][i] = (float)(255 - i) / 255.0f;
        m[3][i] = (float)((i * 7) % 256) / 255.0f;
    }
    glPixelMapfv(GL_PIXEL_MAP_I_TO_R, 256, m[0]);
    glPixelMapfv(GL_PIXEL_MAP_I_TO_G, 256, m[1]);
    glPixelMapfv(GL_PIXEL_MAP_I_TO_B, 256, m[2]);
    glPixelMapfv(GL_PIXEL_MAP_I_TO_A, 256, m[3]);
}

int main(int argc, char **argv)
{
    static unsigned char buf[8192];
    GLuint tex;
    int row, col, i, t;

    lecture_open(W, H);
    glClearColor(0.5f, 0.0f, 0.5f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, W, 0, H, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    index_maps();

    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    nearest(GL_TEXTURE_2D);

    /* The main grid: internal format x external format/type. */
    for (row = 0; row < N_INTERNAL; row++) {
        col = 0;
        for (i = 0; i < (int)(sizeof scalar_formats / sizeof scalar_formats[0]); i++)
            for (t = 0; t < (int)(sizeof scalar_types / sizeof scalar_types[0]); t++, col++) {
                fill_scalar(buf, scalar_formats[i], scalar_types[t], TW * TH, 0);
                glTexImage2D(GL_TEXTURE_2D, 0, internal_formats[row], TW, TH, 0,
                             scalar_formats[i], scalar_types[t], buf);
                draw_tile(GL_TEXTURE_2D, col, row, 0);
            }
        for (i = 0; i < N_PACKED; i++, col++) {
            fill_packed(buf, packed_types[i].type, TW * TH);
            glTexImage2D(GL_TEXTURE_2D, 0, internal_formats[row], TW, TH, 0,
                         packed_types[i].format, packed_types[i].type, buf);
            draw_tile(GL_TEXTURE_2D, col, row, 0);
        }
    }
    row = N_INTERNAL;

    /* Depth textures from every scalar type, shown as luminance (the default
     * DEPTH_TEXTURE_MODE); DEPTH_SCALE/BIAS on the last column of each row. */
    {
        static const GLint depth_formats[] = {GL_DEPTH_COMPONENT, GL_DEPTH_COMPONENT16,
                                             GL_DEPTH_COMPONENT24, GL_DEPTH_COMPONENT32};
        int d;
        for (d = 0; d < 4; d++, row++) {
            for (t = 0; t < 7; t++) {
                fill_scalar(buf, GL_LUMINANCE, scalar_types[t], TW * TH, 3);
                glTexImage2D(GL_TEXTURE_2D, 0, depth_formats[d], TW, TH, 0,
                             GL_DEPTH_COMPONENT, scalar_types[t], buf);
                draw_tile(GL_TEXTURE_2D, t, row, 0);
            }
            glPixelTransferf(GL_DEPTH_SCALE, 0.5f);
            glPixelTransferf(GL_DEPTH_BIAS, 0.25f);
            fill_scalar(buf, GL_LUMINANCE, GL_FLOAT, TW * TH, 3);
            glTexImage2D(GL_TEXTURE_2D, 0, depth_formats[d], TW, TH, 0, GL_DEPTH_COMPONENT,
                         GL_FLOAT, buf);
            draw_tile(GL_TEXTURE_2D, 7, row, 0);
            glPixelTransferf(GL_DEPTH_SCALE, 1);
            glPixelTransferf(GL_DEPTH_BIAS, 0);
        }
    }

    /* Unpack modes, all into RGBA8 (row `row`) and RGB8 (row + 1). */
    {
        static const GLint targets[2] = {GL_RGBA8, GL_RGB8};
        int k;
        for (k = 0; k < 2; k++) {
            col = 0;
            /* alignment 1, 2, 4, 8 with 3-byte RGB and 1-byte LUMINANCE groups */
            for (i = 1; i <= 8; i *= 2) {
                GLenum fmts[2] = {GL_RGB, GL_LUMINANCE};
                int f;
                for (f = 0; f < 2; f++, col++) {
                    int k2 = components(fmts[f]), stride = (TW * k2 + i - 1) / i * i, y, x;
                    memset(buf, 0xEE, sizeof buf);
                    for (y = 0; y < TH; y++)
                        for (x = 0; x < TW * k2; x++)
                            buf[y * stride + x] = (GLubyte)(255 * value(y * TW + x / k2, x % k2));
                    glPixelStorei(GL_UNPACK_ALIGNMENT, i);
                    glTexImage2D(GL_TEXTURE_2D, 0, targets[k], TW, TH, 0, fmts[f], GL_UNSIGNED_BYTE, buf);
                    draw_tile(GL_TEXTURE_2D, col, row + k, 0);
                }
            }
            glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
            /* row length 7, skip pixels 2, skip rows 1, for several types */
            for (t = 0; t < 7; t++, col++) {
                int sz = type_size(scalar_types[t]);
                fill_scalar(buf, GL_RGBA, scalar_types[t], 7 * 3, 5);
                glPixelStorei(GL_UNPACK_ROW_LENGTH, 7);
                glPixelStorei(GL_UNPACK_SKIP_PIXELS, 2);
                glPixelStorei(GL_UNPACK_SKIP_ROWS, 1);
                glPixelStorei(GL_UNPACK_ALIGNMENT, sz);
                glTexImage2D(GL_TEXTURE_2D, 0, targets[k], TW, TH, 0, GL_RGBA, scalar_types[t], buf);
                draw_tile(GL_TEXTURE_2D, col, row + k, 0);
            }
            glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
            glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
            glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
            glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
            /* swap bytes: every multi-byte scalar type and the packed 16/32-bit ones;
             * LSB_FIRST on as well, which only bitmaps heed */
            glPixelStorei(GL_UNPACK_SWAP_BYTES, GL_TRUE);
            glPixelStorei(GL_UNPACK_LSB_FIRST, GL_TRUE);
            for (t = 2; t < 7; t++, col++) {
                size_t n = fill_scalar(buf, GL_BGRA, scalar_types[t], TW * TH, 1);
                swap_bytes(buf, n, type_size(scalar_types[t]));
                glTexImage2D(GL_TEXTURE_2D, 0, targets[k], TW, TH, 0, GL_BGRA, scalar_types[t], buf);
                draw_tile(GL_TEXTURE_2D, col, row + k, 0);
            }
            for (i = 2; i < N_PACKED; i++, col++) {
                fill_packed(buf, packed_types[i].type, TW * TH);
                swap_bytes(buf, TW * TH, type_size(packed_types[i].type));
                glTexImage2D(GL_TEXTURE_2D, 0, targets[k], TW, TH, 0, packed_types[i].format,
                             packed_types[i].type, buf);
                draw_tile(GL_TEXTURE_2D, col, row + k, 0);
            }
            glPixelStorei(GL_UNPACK_SWAP_BYTES, GL_FALSE);
            fill_scalar(buf, GL_RGBA, GL_UNSIGNED_BYTE, TW * TH, 2);
            glTexImage2D(GL_TEXTURE_2D, 0, targets[k], TW, TH, 0, GL_RGBA, GL_UNSIGNED_BYTE, buf);
            draw_tile(GL_TEXTURE_2D, col++, row + k, 0);
            glPixelStorei(GL_UNPACK_LSB_FIRST, GL_FALSE);

            /* a 3D texture 4x2x2 taken from the middle of 3 images of 3 rows:
             * IMAGE_HEIGHT 3, SKIP_IMAGES 1, SKIP_ROWS 1; both slices drawn */
            {
                GLuint t3;
                int s;
                fill_scalar(buf, GL_RGBA, GL_UNSIGNED_BYTE, TW * 3 * 4, 7);
                glGenTextures(1, &t3);
                glBindTexture(GL_TEXTURE_3D, t3);
                nearest(GL_TEXTURE_3D);
                glPixelStorei(GL_UNPACK_IMAGE_HEIGHT, 3);
                glPixelStorei(GL_UNPACK_SKIP_IMAGES, 1);
                glPixelStorei(GL_UNPACK_SKIP_ROWS, 1);
                glTexImage3D(GL_TEXTURE_3D, 0, targets[k], TW, TH, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, buf);
                glPixelStorei(GL_UNPACK_IMAGE_HEIGHT, 0);
                glPixelStorei(GL_UNPACK_SKIP_IMAGES, 0);
                glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
                for (s = 0; s < 2; s++)
                    draw_tile(GL_TEXTURE_3D, col++, row + k, 0.25f + 0.5f * (float)s);
                glDeleteTextures(1, &t3);
                glBindTexture(GL_TEXTURE_2D, tex);
            }
        }
        row += 2;
    }

    /* Pixel transfer on texture images: one row per internal format of a few kinds. */
    {
        static const GLint targets[4] = {GL_RGBA8, GL_RGB5_A1, GL_LUMINANCE_ALPHA, GL_INTENSITY8};
        GLfloat ramp[16];
        int k;
        for (i = 0; i < 16; i++)
            ramp[i] = (float)((i * 11) % 16) / 15.0f;
        for (k = 0; k < 4; k++, row++) {
            col = 0;
            glPixelTransferf(GL_RED_SCALE, 0.45f); /* no ties at the map index */
            glPixelTransferf(GL_GREEN_BIAS, 0.25f);
            glPixelTransferf(GL_BLUE_SCALE, -1.0f);
            glPixelTransferf(GL_BLUE_BIAS, 1.0f);
            glPixelTransferf(GL_ALPHA_SCALE, 2.0f);
            for (t = 0; t < 7; t++, col++) {
                fill_scalar(buf, GL_RGBA, scalar_types[t], TW * TH, 4);
                glTexImage2D(GL_TEXTURE_2D, 0, targets[k], TW, TH, 0, GL_RGBA, scalar_types[t], buf);
                draw_tile(GL_TEXTURE_2D, col, row, 0);
            }
            /* the colour maps after scale and bias */
            glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 16, ramp);
            glPixelMapfv(GL_PIXEL_MAP_A_TO_A, 2, ramp + 6);
            glPixelTransferi(GL_MAP_COLOR, GL_TRUE);
            for (t = 0; t < 7; t++, col++) {
                fill_scalar(buf, GL_RGBA, scalar_types[t], TW * TH, 4);
                glTexImage2D(GL_TEXTURE_2D, 0, targets[k], TW, TH, 0, GL_RGBA, scalar_types[t], buf);
                draw_tile(GL_TEXTURE_2D, col, row, 0);
            }
            /* ... and by glTexSubImage2D, over the left half of a defined image */
            fill_scalar(buf, GL_RGBA, GL_UNSIGNED_BYTE, TW * TH, 9);
            glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, TW / 2, TH, GL_LUMINANCE_ALPHA, GL_UNSIGNED_BYTE, buf);
            draw_tile(GL_TEXTURE_2D, col++, row, 0);
            glPixelTransferi(GL_MAP_COLOR, GL_FALSE);
            glPixelTransferf(GL_RED_SCALE, 1);
            glPixelTransferf(GL_GREEN_BIAS, 0);
            glPixelTransferf(GL_BLUE_SCALE, 1);
            glPixelTransferf(GL_BLUE_BIAS, 0);
            glPixelTransferf(GL_ALPHA_SCALE, 1);
            /* colour indices: shift, offset, then the index-to-RGBA maps */
            for (i = 0; i < 4; i++, col++) {
                glPixelTransferi(GL_INDEX_SHIFT, i - 1);
                glPixelTransferi(GL_INDEX_OFFSET, 7 * i);
                fill_scalar(buf, GL_COLOR_INDEX, i % 2 ? GL_SHORT : GL_UNSIGNED_BYTE, TW * TH, 2 * k);
                glTexImage2D(GL_TEXTURE_2D, 0, targets[k], TW, TH, 0, GL_COLOR_INDEX,
                             i % 2 ? GL_SHORT : GL_UNSIGNED_BYTE, buf);
                draw_tile(GL_TEXTURE_2D, col, row, 0);
            }
            glPixelTransferi(GL_INDEX_SHIFT, 0);
            glPixelTransferi(GL_INDEX_OFFSET, 0);
            /* a colour index sub-image into a colour texture */
            fill_scalar(buf, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, TW * TH, 20);
            glTexSubImage2D(GL_TEXTURE_2D, 0, 1, 0, 2, TH, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, buf);
            draw_tile(GL_TEXTURE_2D, col++, row, 0);
        }
    }

    glDeleteTextures(1, &tex);
    return lecture_close(argc, argv, "tex_formats");
}
