/*
 * point_sprites.c -- GL_ARB_point_sprite: textured points, the particle systems' way
 * of drawing a quad with one vertex.
 *
 * With GL_POINT_SPRITE_ARB enabled a point of size S is the S x S square of pixels
 * whose centres lie inside it (round antialiased points become squares), and on each
 * texture unit where glTexEnv(GL_POINT_SPRITE_ARB, GL_COORD_REPLACE_ARB, GL_TRUE) was
 * set, the vertex's s and t are replaced per fragment by
 *     s = 1/2 + (x_f + 1/2 - x_w) / S,   t = 1/2 - (y_f + 1/2 - y_w) / S
 * -- s runs 0..1 left to right, t runs 0..1 from the TOP down (the texture's first
 * row, painted red-marked here, lands in the sprite's upper-left corner). Across a
 * sprite ds/dx = 1/S, so mipmapping picks the level of a quad S pixels wide.
 *
 *   top row:    coordinate replacement on, sizes 3 .. 48: the checkerboard shrinks
 *               and greys out through the mipmap levels (trilinear filtering);
 *               sprites off the pixel grid show s, t follow the exact position
 *   middle row: replacement off, GL_POINT_SMOOTH on: still squares (a sprite ignores
 *               smoothing), each one flat colour, the texel at its glTexCoord
 *   bottom:     in perspective, sprites going away from the eye along the view axis
 *               with the distance attenuation of GL 1.4 (size 32 * sqrt(1 / (0.1 d^2)):
 *               concentric rings), and below, a row going away at a constant size 10
 */
#define GL_GLEXT_PROTOTYPES /* glPointParameterfv is OpenGL 1.4 */
#include "lecture.h"

#ifndef GL_POINT_SPRITE_ARB
#define GL_POINT_SPRITE_ARB 0x8861
#define GL_COORD_REPLACE_ARB 0x8862
#endif

#define TEX 32

/* The checkerboard and its mipmaps, each level the 2x2 box average of the one above
 * (made here rather than by gluBuild2DMipmaps so both GLs get the same texels). */
static void load_checker_mipmaps(void)
{
    static const unsigned char navy[3] = {30, 40, 110}, cream[3] = {240, 230, 200};
    static unsigned char level[TEX * TEX * 3], next[TEX * TEX * 3];
    int size = TEX, lvl = 0, x, y, c;

    make_checker(level, TEX, TEX, 8, navy, cream);
    /* Mark the first texel row's first cell red: it shows where t = 0 lands. */
    for (y = 0; y < 8; y++)
        for (x = 0; x < 8; x++) {
            unsigned char *p = level + 3 * (y * TEX + x);
            p[0] = 220, p[1] = 40, p[2] = 30;
        }
    for (;;) {
        glTexImage2D(GL_TEXTURE_2D, lvl, GL_RGB, size, size, 0, GL_RGB, GL_UNSIGNED_BYTE, level);
        if (size == 1)
            break;
        for (y = 0; y < size / 2; y++)
            for (x = 0; x < size / 2; x++)
                for (c = 0; c < 3; c++) {
                    int s = level[3 * ((2 * y) * size + 2 * x) + c] +
                            level[3 * ((2 * y) * size + 2 * x + 1) + c] +
                            level[3 * ((2 * y + 1) * size + 2 * x) + c] +
                            level[3 * ((2 * y + 1) * size + 2 * x + 1) + c];
                    next[3 * (y * (size / 2) + x) + c] = (unsigned char)((s + 2) / 4);
                }
        size /= 2;
        lvl++;
        memcpy(level, next, (size_t)size * size * 3);
    }
}

static void sprite(float x, float y, float size)
{
    glPointSize(size);
    glBegin(GL_POINTS);
    glVertex2f(x, y);
    glEnd();
}

int main(int argc, char **argv)
{
    static const float sizes[8] = {3, 6, 8, 12, 16, 24, 32, 48};
    static const float tints[3][3] = {{1, 1, 1}, {1, 0.85f, 0.6f}, {0.7f, 0.9f, 1}};
    static const GLfloat atten[3] = {0, 0, 0.1f}, no_atten[3] = {1, 0, 0};
    float x;
    int i;

    lecture_open(320, 240);
    glClearColor(0.15f, 0.15f, 0.18f, 1);
    glClear(GL_COLOR_BUFFER_BIT);

    load_checker_mipmaps();
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glEnable(GL_TEXTURE_2D);
    glEnable(GL_POINT_SPRITE_ARB);

    /* Window coordinates for the two upper rows. */
    glViewport(0, 0, 320, 240);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 320, 0, 240, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    /* Top row: s, t replaced. The first four sit off the pixel grid. */
    glTexEnvi(GL_POINT_SPRITE_ARB, GL_COORD_REPLACE_ARB, GL_TRUE);
    x = 8;
    for (i = 0; i < 8; i++) {
        float off = i < 4 ? 0.3f * (i + 1) : 0;
        glColor3fv(tints[i % 3]);
        x += sizes[i] / 2 + 4;
        sprite(x + off, 212 + off, sizes[i]);
        x += sizes[i] / 2;
    }

    /* Middle row: no replacement, smoothing on -- flat squares all the same. */
    glTexEnvi(GL_POINT_SPRITE_ARB, GL_COORD_REPLACE_ARB, GL_FALSE);
    glEnable(GL_POINT_SMOOTH);
    x = 8;
    for (i = 0; i < 8; i++) {
        glColor3f(1, 1, 1);
        /* The centre of cell (i mod 4, i / 4) of the 4 x 4 checkerboard. */
        glTexCoord2f(((i % 4) + 0.5f) / 4, ((i / 4) + 0.5f) / 4);
        x += sizes[i] / 2 + 4;
        sprite(x, 156, sizes[i]);
        x += sizes[i] / 2;
    }
    glDisable(GL_POINT_SMOOTH);

    /* Bottom: perspective, attenuated sprites going away, and constant ones below. */
    glTexEnvi(GL_POINT_SPRITE_ARB, GL_COORD_REPLACE_ARB, GL_TRUE);
    glViewport(0, 0, 320, 128);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.5, 0.5, -0.2, 0.2, 1, 60);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glColor3f(1, 1, 1);
    glPointSize(32);
    glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, atten);
    /* Near to far, each on the view axis, so every farther (smaller) sprite lands on
       the nearer ones: concentric rings, one a sprite. On the axis the eye distance is
       |z|, which Mesa takes for every point, where GL 1.5 section 3.3 asks for the
       distance from the eye (softgl's choice) -- off the axis the two differ. */
    glBegin(GL_POINTS);
    for (i = 0; i < 10; i++)
        glVertex3f(0, 0, -(2.4f + 2.2f * i));
    glEnd();
    glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, no_atten);
    glPointSize(10);
    glBegin(GL_POINTS);
    for (i = 0; i < 10; i++) {
        float d = 2.4f + 2.2f * i, ndc_x = -0.85f + 1.7f * i / 9;
        glVertex3f(ndc_x * 0.5f * d, -0.55f * 0.2f * d, -d);
    }
    glEnd();

    return lecture_close(argc, argv, "point_sprites");
}
