/*
 * mipmap.c -- texturing without and with MIP-maps.
 *
 * The same receding plane twice. Left: GL_LINEAR minification from the full
 * picture only -- far away many texels fall in one pixel and the picture
 * breaks up into noise (aliasing). Right: GL_LINEAR_MIPMAP_LINEAR with a
 * pyramid made by gluBuild2DMipmaps -- far away OpenGL reads from smaller,
 * pre-filtered versions of the picture and blends the two nearest levels.
 */
#include "lecture.h"

static void draw_plane(void)
{
    glBegin(GL_QUAD_STRIP); /* the plane as a strip of 8 quads, near to far */
    for (int i = 0; i <= 8; i++) {
        float z = 1.0f - 5.0f * (float)i;       /* 1 .. -39 */
        float t = 0.5f * 5.0f * (float)i;       /* one picture per 2 units */
        glTexCoord2f(0, t); glVertex3f(-3, 0, z);
        glTexCoord2f(3, t); glVertex3f( 3, 0, z);
    }
    glEnd();
}

int main(int argc, char **argv)
{
    static unsigned char picture[256 * 256 * 3];
    GLuint tex[2];

    lecture_open(512, 256);
    make_test_picture(picture, 256, 256);

    glGenTextures(2, tex);
    /* Without MIP-maps: only level 0. */
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 256, 256, 0, GL_RGB, GL_UNSIGNED_BYTE, picture);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    /* With MIP-maps: gluBuild2DMipmaps makes every level from 256 x 256 to 1 x 1. */
    glBindTexture(GL_TEXTURE_2D, tex[1]);
    gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGB, 256, 256, GL_RGB, GL_UNSIGNED_BYTE, picture);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);

    glTexEnvf(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_2D);
    glClearColor(0.1f, 0.1f, 0.1f, 1);
    glClear(GL_COLOR_BUFFER_BIT);

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45, 1, 0.5, 100);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0, 1.5, 3,  0, 0, -10,  0, 1, 0);

    glViewport(0, 0, 256, 256);   /* left: without */
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    draw_plane();
    glViewport(256, 0, 256, 256); /* right: with */
    glBindTexture(GL_TEXTURE_2D, tex[1]);
    draw_plane();

    return lecture_close(argc, argv, "mipmap");
}
