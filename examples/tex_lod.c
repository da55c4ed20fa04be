/*
 * tex_lod.c -- the level of detail: which mipmap level a fragment reads.
 *
 * Every level of the mipmapped textures has its own colour (with a one-texel
 * checkerboard in it, so NEAREST and LINEAR filtering look different), and each cell
 * of the 8 x 8 grid draws a square whose texture scale gives a known λ before bias:
 *
 *   row 0: GL_TEXTURE_LOD_BIAS of the texture unit (glTexEnv, TEXTURE_FILTER_CONTROL)
 *          -1.5 .. +2, λ = 1.4 before bias, NEAREST_MIPMAP_NEAREST / LINEAR_MIPMAP_LINEAR
 *   row 1: the same with the bias on the texture object, then both together (they
 *          add), and a bias beyond MAX_TEXTURE_LOD_BIAS
 *   row 2: MIN_LOD and MAX_LOD clamping λ, BASE_LEVEL and MAX_LEVEL limiting the levels
 *   row 3: GENERATE_MIPMAP (1.4): levels made from the base image by glTexImage2D,
 *          made again after glTexSubImage2D, and after glCopyTexSubImage2D
 *   row 4: the switch-over point c: MAG_FILTER LINEAR with MIN_FILTER
 *          NEAREST_MIPMAP_* has c = 0.5, so 0 < λ <= 0.5 is still magnification
 *          (linear); with MAG_FILTER NEAREST c = 0
 *   row 5: a 3D texture whose r changes across the square (its depth counts in ρ)
 *   row 6: cube maps: λ from the face's own s and t, at three scales
 *   row 7: one receding plane over the whole width, LINEAR_MIPMAP_LINEAR
 */
#include "lecture.h"
#include <math.h>

#ifndef GL_TEXTURE_LOD_BIAS
#define GL_TEXTURE_LOD_BIAS 0x8501
#define GL_TEXTURE_FILTER_CONTROL 0x8500
#endif
#ifndef GL_GENERATE_MIPMAP
#define GL_GENERATE_MIPMAP 0x8191
#endif
#ifndef GL_TEXTURE_MIN_LOD
#define GL_TEXTURE_MIN_LOD 0x813A
#define GL_TEXTURE_MAX_LOD 0x813B
#define GL_TEXTURE_BASE_LEVEL 0x813C
#define GL_TEXTURE_MAX_LEVEL 0x813D
#endif
#ifndef GL_TEXTURE_CUBE_MAP
#define GL_TEXTURE_CUBE_MAP 0x8513
#define GL_TEXTURE_CUBE_MAP_POSITIVE_X 0x8515
#endif
#ifndef GL_TEXTURE_3D
#define GL_TEXTURE_3D 0x806F
#endif

#define CELL 32
#define W (8 * CELL)
#define H (8 * CELL)

static const unsigned char level_colour[8][3] = {
    {230, 40, 40}, {240, 160, 30}, {230, 230, 40}, {50, 200, 60},
    {40, 200, 210}, {50, 80, 230}, {180, 60, 220}, {240, 240, 240},
};

/* Level `lvl` of size w x h (x d) in its colour, a one-texel checker darkening it;
 * `tint` shifts the colour (cube faces). */
static void level_image(unsigned char *p, int w, int h, int d, int lvl, int tint)
{
    int x, y, z;
    for (z = 0; z < d; z++)
        for (y = 0; y < h; y++)
            for (x = 0; x < w; x++, p += 3) {
                int dark = (x + y + z) & 1, c;
                for (c = 0; c < 3; c++) {
                    int v = level_colour[lvl][c] - (dark ? 70 : 0) + (c == 2 ? tint : -tint / 2);
                    p[c] = clamp255(v);
                }
            }
}

/* A mipmapped 64 x 64 2D texture with coloured levels 0..6. */
static GLuint coloured_2d(void)
{
    static unsigned char img[64 * 64 * 3];
    GLuint t;
    int lvl, s;
    glGenTextures(1, &t);
    glBindTexture(GL_TEXTURE_2D, t);
    for (lvl = 0, s = 64; s >= 1; lvl++, s /= 2) {
        level_image(img, s, s, 1, lvl, 0);
        glTexImage2D(GL_TEXTURE_2D, lvl, GL_RGB, s, s, 0, GL_RGB, GL_UNSIGNED_BYTE, img);
    }
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    return t;
}

/* A square of `size` pixels at cell (col, row) whose texture coordinates make
 * ρ = 2^lambda for a texture `tex_size` texels wide (row 0 is at the top). */
static void square(int col, int row, int size, float lambda, int tex_size)
{
    float x = (float)(col * CELL + (CELL - size) / 2), y = (float)(H - (row + 1) * CELL + (CELL - size) / 2);
    float k = powf(2.0f, lambda) * (float)size / (float)tex_size, s0 = 0.0131f;
    glBegin(GL_QUADS);
    glTexCoord2f(s0, s0); glVertex2f(x, y);
    glTexCoord2f(s0 + k, s0); glVertex2f(x + size, y);
    glTexCoord2f(s0 + k, s0 + k); glVertex2f(x + size, y + size);
    glTexCoord2f(s0, s0 + k); glVertex2f(x, y + size);
    glEnd();
}

static void min_filter(GLenum target, GLenum f)
{
    glTexParameteri(target, GL_TEXTURE_MIN_FILTER, f);
}

int main(int argc, char **argv)
{
    static unsigned char img[64 * 64 * 64 * 3];
    static const float biases[4] = {-1.5f, -0.7f, 0.6f, 2.0f};
    GLuint t2d, tgen, t3d, tcube;
    int i, lvl, s, f;

    lecture_open(W, H);
    glClearColor(0.1f, 0.1f, 0.1f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, W, 0, H, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);

    t2d = coloured_2d();
    glEnable(GL_TEXTURE_2D);

    /* row 0: the unit's bias */
    for (i = 0; i < 4; i++) {
        glTexEnvf(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, biases[i]);
        min_filter(GL_TEXTURE_2D, GL_NEAREST_MIPMAP_NEAREST);
        square(i, 0, 28, 1.4f, 64);
        min_filter(GL_TEXTURE_2D, GL_LINEAR_MIPMAP_LINEAR);
        square(4 + i, 0, 28, 1.4f, 64);
    }
    glTexEnvf(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, 0);

    /* row 1: the object's bias, then object + unit, then a bias past the maximum */
    min_filter(GL_TEXTURE_2D, GL_NEAREST_MIPMAP_NEAREST);
    for (i = 0; i < 4; i++) {
        glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_LOD_BIAS, biases[i]);
        square(i, 1, 28, 1.4f, 64);
    }
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_LOD_BIAS, 1.2f);
    glTexEnvf(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, -2.3f);
    square(4, 1, 28, 1.4f, 64); /* 1.4 + 1.2 - 2.3 = 0.3 */
    glTexEnvf(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, 1.1f);
    square(5, 1, 28, 1.4f, 64); /* 1.4 + 2.3 = 3.7 */
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_LOD_BIAS, 0);
    glTexEnvf(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, 100.0f); /* clamped to the max */
    square(6, 1, 28, -3.0f, 64);
    glTexEnvf(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, -100.0f);
    square(7, 1, 28, 4.4f, 64);
    glTexEnvf(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, 0);

    /* row 2: MIN_LOD / MAX_LOD, BASE_LEVEL / MAX_LEVEL */
    min_filter(GL_TEXTURE_2D, GL_LINEAR_MIPMAP_LINEAR);
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MIN_LOD, 2.3f);
    square(0, 2, 28, 0.6f, 64);
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MIN_LOD, -1000);
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_LOD, 1.6f);
    square(1, 2, 28, 4.2f, 64);
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MIN_LOD, 1.4f);
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_LOD, 1.4f);
    square(2, 2, 28, -2.0f, 64); /* magnification by λ's sign? no: λ is clamped first */
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MIN_LOD, -1000);
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_LOD, 1000);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, 2);
    square(3, 2, 28, 0.7f, 16); /* λ relative to level 2's size */
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 3);
    square(4, 2, 28, 3.3f, 16); /* stops at level 3 */
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, 1);
    min_filter(GL_TEXTURE_2D, GL_NEAREST_MIPMAP_NEAREST);
    square(5, 2, 28, 1.3f, 32);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 1); /* one level: mipmapping on it alone */
    square(6, 2, 28, 2.6f, 32);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, 0);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 1000);
    min_filter(GL_TEXTURE_2D, GL_LINEAR);
    square(7, 2, 28, 2.6f, 64); /* no mipmapping: level 0 only */

    /* row 3: GENERATE_MIPMAP */
    glGenTextures(1, &tgen);
    glBindTexture(GL_TEXTURE_2D, tgen);
    glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_TRUE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    make_test_picture(img, 64, 64);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 64, 64, 0, GL_RGB, GL_UNSIGNED_BYTE, img);
    min_filter(GL_TEXTURE_2D, GL_NEAREST_MIPMAP_NEAREST);
    square(0, 3, 28, 1.3f, 64);
    square(1, 3, 28, 2.3f, 64);
    min_filter(GL_TEXTURE_2D, GL_LINEAR_MIPMAP_LINEAR);
    square(2, 3, 28, 1.6f, 64);
    /* a sub-image (a red block) regenerates the levels below the base */
    memset(img, 0, 24 * 24 * 3);
    for (i = 0; i < 24 * 24; i++)
        img[3 * i] = 250;
    glTexSubImage2D(GL_TEXTURE_2D, 0, 8, 8, 24, 24, GL_RGB, GL_UNSIGNED_BYTE, img);
    min_filter(GL_TEXTURE_2D, GL_NEAREST_MIPMAP_NEAREST);
    square(3, 3, 28, 1.3f, 64);
    square(4, 3, 28, 2.3f, 64);
    min_filter(GL_TEXTURE_2D, GL_LINEAR_MIPMAP_LINEAR);
    square(5, 3, 28, 1.6f, 64);
    /* a copy from the framebuffer (row 0's first cells) regenerates them too */
    glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 0, 32, 2, H - 30, 32, 28);
    square(6, 3, 28, 2.6f, 64);
    /* turning GENERATE_MIPMAP off keeps the levels; a new base image leaves them */
    glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_FALSE);
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 24, 24, GL_RGB, GL_UNSIGNED_BYTE, img);
    square(7, 3, 28, 2.6f, 64);

    /* row 4: the switch-over point */
    glBindTexture(GL_TEXTURE_2D, t2d);
    {
        static const GLenum mins[4] = {GL_NEAREST_MIPMAP_NEAREST, GL_NEAREST_MIPMAP_LINEAR,
                                       GL_NEAREST_MIPMAP_NEAREST, GL_LINEAR_MIPMAP_NEAREST};
        static const GLenum mags[4] = {GL_LINEAR, GL_LINEAR, GL_NEAREST, GL_LINEAR};
        for (i = 0; i < 4; i++) {
            min_filter(GL_TEXTURE_2D, mins[i]);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, mags[i]);
            square(2 * i, 4, 28, 0.3f, 64);     /* 0 < λ < 0.5 */
            square(2 * i + 1, 4, 28, 0.8f, 64); /* λ > 0.5 */
        }
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    }
    glDisable(GL_TEXTURE_2D);

    /* row 5: a 3D texture, 32^3 with coloured levels; r runs across the square */
    glGenTextures(1, &t3d);
    glBindTexture(GL_TEXTURE_3D, t3d);
    for (lvl = 0, s = 32; s >= 1; lvl++, s /= 2) {
        level_image(img, s, s, s, lvl, 0);
        glTexImage3D(GL_TEXTURE_3D, lvl, GL_RGB, s, s, s, 0, GL_RGB, GL_UNSIGNED_BYTE, img);
    }
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glEnable(GL_TEXTURE_3D);
    for (i = 0; i < 8; i++) {
        float x = (float)(i * CELL + 2), y = (float)(H - 6 * CELL + 2), k = 0.4f, dr = 0.3f * (float)i;
        min_filter(GL_TEXTURE_3D, i < 4 ? GL_NEAREST_MIPMAP_NEAREST : GL_LINEAR_MIPMAP_LINEAR);
        if (i >= 4)
            dr = 0.3f * (float)(i - 4) + 0.15f;
        glBegin(GL_QUADS);
        glTexCoord3f(0.01f, 0.01f, 0.2f); glVertex2f(x, y);
        glTexCoord3f(0.01f + k, 0.01f, 0.2f + dr); glVertex2f(x + 28, y);
        glTexCoord3f(0.01f + k, 0.01f + k, 0.2f + dr); glVertex2f(x + 28, y + 28);
        glTexCoord3f(0.01f, 0.01f + k, 0.2f); glVertex2f(x, y + 28);
        glEnd();
    }
    glDisable(GL_TEXTURE_3D);

    /* row 6: a cube map, 64 x 64 faces with coloured levels (each face tinted) */
    glGenTextures(1, &tcube);
    glBindTexture(GL_TEXTURE_CUBE_MAP, tcube);
    for (f = 0; f < 6; f++)
        for (lvl = 0, s = 64; s >= 1; lvl++, s /= 2) {
            level_image(img, s, s, 1, lvl, 12 * f - 30);
            glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + f, lvl, GL_RGB, s, s, 0, GL_RGB,
                         GL_UNSIGNED_BYTE, img);
        }
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glEnable(GL_TEXTURE_CUBE_MAP);
    for (i = 0; i < 8; i++) {
        /* directions (a·u, a·v, ±1) over the square: face s and t change by a/size
         * per pixel, so λ = log2(64·a/size) on +Z (i even) and -Z (i odd) */
        float x = (float)(i * CELL + 2), y = (float)(H - 7 * CELL + 2);
        float a = (i / 2 == 0) ? 0.31f : (i / 2 == 1) ? 0.58f : (i / 2 == 2) ? 0.95f : 0.77f;
        float z = (i & 1) ? -1.0f : 1.0f;
        min_filter(GL_TEXTURE_CUBE_MAP, i < 6 ? GL_NEAREST_MIPMAP_NEAREST : GL_LINEAR_MIPMAP_LINEAR);
        glBegin(GL_QUADS);
        glTexCoord3f(-a + 0.01f, -a + 0.01f, z); glVertex2f(x, y);
        glTexCoord3f(a + 0.01f, -a + 0.01f, z); glVertex2f(x + 28, y);
        glTexCoord3f(a + 0.01f, a + 0.01f, z); glVertex2f(x + 28, y + 28);
        glTexCoord3f(-a + 0.01f, a + 0.01f, z); glVertex2f(x, y + 28);
        glEnd();
    }
    glDisable(GL_TEXTURE_CUBE_MAP);

    /* row 7: a receding plane, LINEAR_MIPMAP_LINEAR */
    glBindTexture(GL_TEXTURE_2D, t2d);
    min_filter(GL_TEXTURE_2D, GL_LINEAR_MIPMAP_LINEAR);
    glEnable(GL_TEXTURE_2D);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1, 1, -0.125, 0.125, 1, 40);
    glMatrixMode(GL_MODELVIEW);
    glViewport(0, 0, W, CELL);
    glBegin(GL_QUADS);
    glTexCoord2f(0, 0); glVertex3f(-1, -0.125f, -1);
    glTexCoord2f(1, 0); glVertex3f(1, -0.125f, -1);
    glTexCoord2f(1, 30); glVertex3f(1, -0.125f, -40);
    glTexCoord2f(0, 30); glVertex3f(-1, -0.125f, -40);
    glEnd();
    glDisable(GL_TEXTURE_2D);

    glDeleteTextures(1, &t2d);
    glDeleteTextures(1, &tgen);
    glDeleteTextures(1, &t3d);
    glDeleteTextures(1, &tcube);
    return lecture_close(argc, argv, "tex_lod");
}
