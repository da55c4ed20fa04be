/*
 * min_filters.c -- the six minification filters side by side.
 *
 * Columns, left to right:
 *   GL_NEAREST, GL_LINEAR,                          (level 0 only)
 *   GL_NEAREST_MIPMAP_NEAREST, GL_LINEAR_MIPMAP_NEAREST, (nearest level)
 *   GL_NEAREST_MIPMAP_LINEAR, GL_LINEAR_MIPMAP_LINEAR    (blend two levels)
 * Top row: our picture, its MIP-maps made by gluBuild2DMipmaps.
 * Bottom row: a texture whose levels we load one by one with glTexImage2D, each
 * level a different solid colour, so you can see which level OpenGL picks where:
 *   level 0 red, 1 orange, 2 yellow, 3 green, 4 cyan, 5 blue, 6 magenta.
 * The plane recedes, so every pixel shows more texels the further away it is.
 */
#include "lecture.h"

#define CELL_W 96
#define CELL_H 128

static void draw_plane(void)
{
    glBegin(GL_TRIANGLES); /* one quad as two separate triangles */
        glTexCoord2f(0, 0);  glVertex3f(-0.8f, 0, 1);
        glTexCoord2f(1, 0);  glVertex3f( 0.8f, 0, 1);
        glTexCoord2f(1, 12); glVertex3f( 0.8f, 0, -23);

        glTexCoord2f(0, 0);  glVertex3f(-0.8f, 0, 1);
        glTexCoord2f(1, 12); glVertex3f( 0.8f, 0, -23);
        glTexCoord2f(0, 12); glVertex3f(-0.8f, 0, -23);
    glEnd();
}

int main(int argc, char **argv)
{
    static const GLenum min_filter[6] = {
        GL_NEAREST, GL_LINEAR, GL_NEAREST_MIPMAP_NEAREST,
        GL_LINEAR_MIPMAP_NEAREST, GL_NEAREST_MIPMAP_LINEAR, GL_LINEAR_MIPMAP_LINEAR};
    static const unsigned char level_colour[7][3] = {
        {230, 30, 30}, {250, 150, 20}, {240, 230, 30}, {40, 200, 60},
        {40, 220, 230}, {40, 70, 240}, {220, 40, 220}};
    static unsigned char picture[128 * 128 * 3];
    static unsigned char level[64 * 64 * 3];
    GLuint tex[2];
    int i, size, lv;

    lecture_open(6 * CELL_W, 2 * CELL_H);

    glGenTextures(2, tex);
    /* The picture with a pyramid built by GLU. */
    make_test_picture(picture, 128, 128);
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGB, 128, 128, GL_RGB, GL_UNSIGNED_BYTE, picture);
    /* The coloured pyramid by hand: 64x64, 32x32, ..., 1x1. */
    glBindTexture(GL_TEXTURE_2D, tex[1]);
    for (lv = 0, size = 64; size >= 1; lv++, size /= 2) {
        for (i = 0; i < size * size; i++)
            memcpy(level + 3 * i, level_colour[lv], 3);
        glTexImage2D(GL_TEXTURE_2D, lv, GL_RGB, size, size, 0, GL_RGB, GL_UNSIGNED_BYTE, level);
    }
    for (i = 0; i < 2; i++) {
        glBindTexture(GL_TEXTURE_2D, tex[i]);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    }
    glTexEnvf(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_2D);

    glClearColor(0.15f, 0.15f, 0.15f, 1);
    glClear(GL_COLOR_BUFFER_BIT);

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(40, (double)CELL_W / CELL_H, 0.5, 50);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0, 2.0, 2.6,  0, 0, -2,  0, 1, 0);

    for (i = 0; i < 2; i++) {       /* row: 0 = picture (top), 1 = coloured levels */
        int col;
        glBindTexture(GL_TEXTURE_2D, tex[i]);
        for (col = 0; col < 6; col++) {
            glViewport(col * CELL_W, (1 - i) * CELL_H, CELL_W, CELL_H);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, (GLint)min_filter[col]);
            draw_plane();
        }
    }

    return lecture_close(argc, argv, "min_filters");
}
