/*
 * perspective.c -- perspective foreshortening of a textured ground plane.
 *
 * A long checkered floor seen by a camera standing on it. Far squares come out
 * smaller, and the checker lines stay straight: OpenGL interpolates texture
 * coordinates "perspective correct" -- it interpolates s/w, t/w and 1/w in screen
 * space and divides per pixel (the lecture's formula with the barycentric
 * alpha, beta, gamma). Each half of the floor is ONE big quad, so any screen-space
 * (affine) interpolation would bend the lines badly.
 * Left half: GL_NEAREST; right half: GL_LINEAR (no MIP-maps, so the far end aliases).
 */
#include "lecture.h"

int main(int argc, char **argv)
{
    static const unsigned char dark[3] = {40, 40, 110}, light[3] = {235, 225, 190};
    static unsigned char checker[64 * 64 * 3];
    GLuint tex[2];
    int i;

    lecture_open(256, 256);
    make_checker(checker, 64, 64, 8, dark, light); /* 8 x 8 squares per texture */
    checker[0] = 255; checker[1] = checker[2] = 0; /* a red texel marks the corner */

    /* Two texture objects with the same picture, one per filter. */
    glGenTextures(2, tex);
    for (i = 0; i < 2; i++) {
        GLint filter = i == 0 ? GL_NEAREST : GL_LINEAR;
        glBindTexture(GL_TEXTURE_2D, tex[i]);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 64, 64, 0, GL_RGB, GL_UNSIGNED_BYTE, checker);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, filter);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filter);
    }
    glTexEnvf(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_2D);

    glClearColor(0.55f, 0.7f, 0.95f, 1); /* sky */
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(50, 1, 0.5, 100);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0.3, 1.2, 3,   /* eye: a little above the floor */
              0, 0, -8,      /* looking down the floor */
              0, 1, 0);      /* up */

    /* The floor: y = 0, x from -4 to 4, z from 2 (behind us) to -30.
     * Texture coordinates: one repeat of the texture per 2 units. */
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    glBegin(GL_QUADS);
        glTexCoord2f(0, 0);  glVertex3f(-4, 0, 2);
        glTexCoord2f(2, 0);  glVertex3f( 0, 0, 2);
        glTexCoord2f(2, 16); glVertex3f( 0, 0, -30);
        glTexCoord2f(0, 16); glVertex3f(-4, 0, -30);
    glEnd();
    glBindTexture(GL_TEXTURE_2D, tex[1]);
    glBegin(GL_QUADS);
        glTexCoord2f(2, 0);  glVertex3f(0, 0, 2);
        glTexCoord2f(4, 0);  glVertex3f(4, 0, 2);
        glTexCoord2f(4, 16); glVertex3f(4, 0, -30);
        glTexCoord2f(2, 16); glVertex3f(0, 0, -30);
    glEnd();

    return lecture_close(argc, argv, "perspective");
}
