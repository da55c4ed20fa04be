/*
 * texture_matrix.c -- moving the texture instead of the geometry.
 *
 * Texture coordinates go through their own matrix, selected with
 * glMatrixMode(GL_TEXTURE), before the texture is looked up. Four cells, all
 * the same quad with coordinates (0,0)..(1,1):
 *   top left:     translated by (0.25, 0.125)
 *   top right:    rotated by 30 degrees about the picture's centre
 *   bottom left:  scaled by 2 (coordinates 0..2: the picture 2 x 2 times, smaller)
 *   bottom right: a combination: scale, rotate and translate
 * The texture repeats, so coordinates outside [0,1] wrap around.
 */
#include "lecture.h"

static void draw_quad(void)
{
    glBegin(GL_TRIANGLE_FAN);
        glTexCoord2f(0, 0); glVertex2f(0.1f, 0.1f);
        glTexCoord2f(1, 0); glVertex2f(0.9f, 0.1f);
        glTexCoord2f(1, 1); glVertex2f(0.9f, 0.9f);
        glTexCoord2f(0, 1); glVertex2f(0.1f, 0.9f);
    glEnd();
}

int main(int argc, char **argv)
{
    static unsigned char picture[64 * 64 * 3];
    GLuint tex;
    int cell;

    lecture_open(256, 256);
    make_test_picture(picture, 64, 64);
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 64, 64, 0, GL_RGB, GL_UNSIGNED_BYTE, picture);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
    glTexEnvf(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_2D);

    glClearColor(0.9f, 0.9f, 0.85f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluOrtho2D(0, 1, 0, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    for (cell = 0; cell < 4; cell++) {
        glViewport((cell % 2) * 128, (1 - cell / 2) * 128, 128, 128);
        glMatrixMode(GL_TEXTURE);
        glPushMatrix();                 /* keep the identity for the next cell */
        switch (cell) {
        case 0:
            glTranslatef(0.25f, 0.125f, 0);
            break;
        case 1:                         /* read right to left: move the centre to */
            glTranslatef(0.5f, 0.5f, 0); /* the origin, rotate, and move it back */
            glRotatef(30, 0, 0, 1);
            glTranslatef(-0.5f, -0.5f, 0);
            break;
        case 2:
            glScalef(2, 2, 1);
            break;
        default:
            glTranslatef(0.5f, 0.5f, 0);
            glRotatef(-20, 0, 0, 1);
            glScalef(1.5f, 0.75f, 1);
            glTranslatef(-0.4f, -0.5f, 0);
            break;
        }
        glMatrixMode(GL_MODELVIEW);
        draw_quad();
        glMatrixMode(GL_TEXTURE);
        glPopMatrix();
        glMatrixMode(GL_MODELVIEW);
    }

    return lecture_close(argc, argv, "texture_matrix");
}
