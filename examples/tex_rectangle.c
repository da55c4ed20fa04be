/*
 * tex_rectangle.c -- a rectangle texture (GL_ARB_texture_rectangle).
 *
 * A 96x40 picture, neither side a power of two, is a GL_TEXTURE_RECTANGLE_ARB
 * texture: its coordinates count texels, s in [0, 96] and t in [0, 40], not
 * [0, 1]. The same texture is drawn four times:
 *   top left      NEAREST, magnified 2x: each texel a 2x2 block;
 *   top right     LINEAR, coordinates running past the edges with
 *                 CLAMP_TO_BORDER (a blue border) in s and CLAMP in t;
 *   bottom left   coordinates from the texture matrix (a rotation about the
 *                 picture's centre, in texels);
 *   bottom right  coordinates from object-linear texgen: one texel per pixel
 *                 wherever the quad lies, modulated by a colour gradient.
 */
#include "lecture.h"

#define TW 96
#define TH 40

static void quad(float x0, float y0, float x1, float y1,
                 float s0, float t0, float s1, float t1)
{
    glBegin(GL_QUADS);
    glTexCoord2f(s0, t0); glVertex2f(x0, y0);
    glTexCoord2f(s1, t0); glVertex2f(x1, y0);
    glTexCoord2f(s1, t1); glVertex2f(x1, y1);
    glTexCoord2f(s0, t1); glVertex2f(x0, y1);
    glEnd();
}

int main(int argc, char **argv)
{
    static unsigned char picture[TW * TH * 3];
    static const GLfloat blue[4] = {0.1f, 0.2f, 0.9f, 1.0f};
    static const GLfloat s_plane[4] = {1.0f, 0.0f, 0.0f, -130.0f};
    static const GLfloat t_plane[4] = {0.0f, 1.0f, 0.0f, -8.0f};
    GLuint tex;
    GLint max_size = 0;

    lecture_open(256, 128);
    glGetIntegerv(GL_MAX_RECTANGLE_TEXTURE_SIZE_ARB, &max_size);
    if (max_size < TW) {
        fprintf(stderr, "tex_rectangle: no rectangle textures\n");
        return 1;
    }

    make_test_picture(picture, TW, TH);
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_RECTANGLE_ARB, tex);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_RECTANGLE_ARB, 0, GL_RGB8, TW, TH, 0, GL_RGB,
                 GL_UNSIGNED_BYTE, picture);
    glTexParameterfv(GL_TEXTURE_RECTANGLE_ARB, GL_TEXTURE_BORDER_COLOR, blue);
    glEnable(GL_TEXTURE_RECTANGLE_ARB);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);

    glClearColor(0.9f, 0.9f, 0.85f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 256, 0, 128, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    /* Top left: NEAREST, 2x magnified: a 48x20 texel window per 96x40 pixels. */
    glTexParameteri(GL_TEXTURE_RECTANGLE_ARB, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_RECTANGLE_ARB, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    quad(8, 72, 120, 120, 24, 10, 80, 34);

    /* Top right: LINEAR, s from -16 to 112 (border beyond the picture),
     * t from -8 to 48 (CLAMP: half-border blend at the very edge). */
    glTexParameteri(GL_TEXTURE_RECTANGLE_ARB, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_RECTANGLE_ARB, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_RECTANGLE_ARB, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_BORDER);
    glTexParameteri(GL_TEXTURE_RECTANGLE_ARB, GL_TEXTURE_WRAP_T, GL_CLAMP);
    quad(136, 72, 248, 120, -16, -8, 112, 48);

    /* Bottom left: the texture matrix turns the picture by 20 degrees about
     * its centre (CLAMP_TO_EDGE smears the edge texels outwards). */
    glTexParameteri(GL_TEXTURE_RECTANGLE_ARB, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_RECTANGLE_ARB, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    glTranslatef(TW / 2.0f, TH / 2.0f, 0);
    glRotatef(20, 0, 0, 1);
    glTranslatef(-TW / 2.0f, -TH / 2.0f, 0);
    quad(8, 8, 120, 56, 0, 0, TW, TH);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);

    /* Bottom right: texgen, s = x - 130 and t = y - 8 in texels, so the picture
     * appears at its own size; a colour gradient MODULATEs it. */
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
    glTexGenfv(GL_S, GL_OBJECT_PLANE, s_plane);
    glTexGenfv(GL_T, GL_OBJECT_PLANE, t_plane);
    glEnable(GL_TEXTURE_GEN_S);
    glEnable(GL_TEXTURE_GEN_T);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glBegin(GL_QUADS);
    glColor3f(1, 1, 1); glVertex2f(136, 8);
    glColor3f(1, 0.6f, 0.3f); glVertex2f(248, 8);
    glColor3f(0.4f, 1, 0.6f); glVertex2f(248, 56);
    glColor3f(1, 1, 1); glVertex2f(136, 56);
    glEnd();
    glDisable(GL_TEXTURE_GEN_S);
    glDisable(GL_TEXTURE_GEN_T);
    glFlush();

    return lecture_close(argc, argv, "tex_rectangle");
}
