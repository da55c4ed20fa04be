/*
 * tiled_texture.c -- texture coordinates beyond 1 with GL_REPEAT.
 *
 * "Ignore the part before the decimal point": with GL_REPEAT only the fraction of
 * a texture coordinate counts, so coordinates running from 0 to 4 paste the
 * picture 4 x 4 times on one quad (the slide's glTexCoord2d(4, 4)).
 */
#include "lecture.h"

int main(int argc, char **argv)
{
    static unsigned char picture[64 * 64 * 3];
    GLuint tex;

    lecture_open(256, 256);
    make_test_picture(picture, 64, 64);

    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 64, 64, 0, GL_RGB, GL_UNSIGNED_BYTE, picture);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT); /* the default, */
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT); /* said out loud */
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_2D);

    glClearColor(0.2f, 0.2f, 0.2f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluOrtho2D(0, 256, 0, 256);     /* one unit is one pixel */
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(128, 128, 0);      /* turn the quad a little about the centre */
    glRotatef(12, 0, 0, 1);

    glBegin(GL_TRIANGLE_FAN);       /* a quad as a fan of two triangles */
        glTexCoord2d(0, 0); glVertex2f(-100, -100);
        glTexCoord2d(4, 0); glVertex2f( 100, -100);
        glTexCoord2d(4, 4); glVertex2f( 100,  100);
        glTexCoord2d(0, 4); glVertex2f(-100,  100);
    glEnd();

    return lecture_close(argc, argv, "tiled_texture");
}
