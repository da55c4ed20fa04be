/*
 * clamping.c -- what happens outside [0,1]: the five wrap modes.
 *
 * Every cell shows the same quad with texture coordinates from -1 to 2, so the
 * picture itself sits in the middle ninth. Columns, left to right:
 *   GL_CLAMP, GL_CLAMP_TO_EDGE, GL_CLAMP_TO_BORDER, GL_MIRRORED_REPEAT, GL_REPEAT
 * Top row: GL_NEAREST filtering; bottom row: GL_LINEAR. The border colour is a
 * light purple. GL_CLAMP with GL_LINEAR mixes the border colour into the edge
 * texels; GL_CLAMP_TO_EDGE never does; GL_CLAMP_TO_BORDER shows only the border.
 */
#include "lecture.h"

#define CELL 96

int main(int argc, char **argv)
{
    static const GLenum wrap[5] = {GL_CLAMP, GL_CLAMP_TO_EDGE, GL_CLAMP_TO_BORDER,
                                   GL_MIRRORED_REPEAT, GL_REPEAT};
    static const GLenum filter[2] = {GL_NEAREST, GL_LINEAR};
    static const GLfloat border[4] = {0.8f, 0.6f, 1.0f, 1.0f};
    static unsigned char picture[16 * 16 * 3];
    GLuint tex;
    int col, row;

    lecture_open(5 * CELL, 2 * CELL);
    make_test_picture(picture, 16, 16); /* small, so texels are big on screen */

    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 16, 16, 0, GL_RGB, GL_UNSIGNED_BYTE, picture);
    glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, border);
    glTexEnvf(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_2D);

    glClearColor(0, 0, 0, 1); /* black lines between the cells */
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_SCISSOR_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 1, 0, 1, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    for (row = 0; row < 2; row++) {
        for (col = 0; col < 5; col++) {
            int x = col * CELL, y = (1 - row) * CELL; /* row 0 at the top */
            glViewport(x, y, CELL, CELL);
            glScissor(x + 1, y + 1, CELL - 2, CELL - 2); /* a grey cell background */
            glClearColor(0.35f, 0.35f, 0.35f, 1);
            glClear(GL_COLOR_BUFFER_BIT);

            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, (GLint)wrap[col]);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, (GLint)wrap[col]);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, (GLint)filter[row]);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, (GLint)filter[row]);

            glBegin(GL_QUADS);
                glTexCoord2f(-1, -1); glVertex2f(0.05f, 0.05f);
                glTexCoord2f( 2, -1); glVertex2f(0.95f, 0.05f);
                glTexCoord2f( 2,  2); glVertex2f(0.95f, 0.95f);
                glTexCoord2f(-1,  2); glVertex2f(0.05f, 0.95f);
            glEnd();
        }
    }
    glDisable(GL_SCISSOR_TEST);

    return lecture_close(argc, argv, "clamping");
}
