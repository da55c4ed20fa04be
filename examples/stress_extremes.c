/*
 * stress_extremes.c -- clipping and precision extremes whose result the spec defines
 * (issue 7, part 2), compared with Mesa. Each 32 x 32 cell is its own viewport:
 *
 * top row, left to right:
 *   1 depth range reversed (1, 0): of a red quad at z 0 and a green one at z_ndc -0.9
 *     drawn after it, with GL_LESS, red stays (the green one's depth is 0.95)
 *   2 depth range degenerate (0.5, 0.5) with GL_LEQUAL: every depth ties, so the last
 *     of three overlapping quads wins where it covers
 *   3 a 1 x 1 viewport in the cell's middle: a triangle of +-1e30 hits one pixel
 *   4 a triangle spanning the whole guard band (vertices 4e6 pixels away)
 *   5 a triangle with one vertex at w = -1: clipped in homogeneous space (spec 2.12)
 *   6 one vertex at w = 1e-6: it lies a million cell widths away
 *   7 smooth colours on a quad whose corners are 1e5 cells away (clipped colours)
 *   8 the largest viewport (GL_MAX_VIEWPORT_DIMS), a quad over its middle sixteenth
 * bottom row: a 16 x 16 texture with texture coordinates near +1e4 (left four) and
 *   -1e4 (right four): GL_REPEAT and GL_MIRRORED_REPEAT, NEAREST and LINEAR. Mesa
 *   interpolates them in f32, which still has sub-texel precision there (at 1e6 it
 *   has not: tests/stress.rs holds softgl to 1/16 texel against f64 up to 1e8).
 */
#include "lecture.h"

#define CELL 32

static void cell(int col, int row)
{
    glViewport(col * CELL, row * CELL, CELL, CELL);
    glScissor(col * CELL, row * CELL, CELL, CELL);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, CELL, 0, CELL, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glDepthRange(0, 1);
    glDisable(GL_DEPTH_TEST);
}

static void quad(float x0, float y0, float x1, float y1, float z)
{
    glBegin(GL_QUADS);
    glVertex3f(x0, y0, z);
    glVertex3f(x1, y0, z);
    glVertex3f(x1, y1, z);
    glVertex3f(x0, y1, z);
    glEnd();
}

int main(int argc, char **argv)
{
    static unsigned char picture[16 * 16 * 3];
    GLint maxvp[2];
    GLuint tex;
    int i;

    lecture_open(8 * CELL, 2 * CELL);
    glClearColor(0.1f, 0.1f, 0.2f, 1);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_SCISSOR_TEST);

    /* 1: reversed depth range */
    cell(0, 1);
    glDepthRange(1, 0);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glColor3f(1, 0, 0);
    quad(2, 2, 30, 30, 0);
    glColor3f(0, 1, 0);
    quad(8, 8, 24, 24, 0.9f); /* z_ndc = -0.9: window depth 0.95 */
    glColor3f(0, 0, 1);
    quad(12, 12, 20, 20, -0.9f); /* window depth 0.05: passes */

    /* 2: degenerate depth range */
    cell(1, 1);
    glDepthRange(0.5, 0.5);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LEQUAL);
    glColor3f(1, 1, 0);
    quad(2, 2, 24, 24, -0.9f);
    glColor3f(0, 1, 1);
    quad(8, 8, 30, 30, 0.9f);
    glColor3f(1, 0, 1);
    quad(4, 14, 28, 18, 0);
    glDepthFunc(GL_LESS);

    /* 3: a 1 x 1 viewport */
    cell(2, 1);
    glColor3f(0.3f, 0.3f, 0.3f);
    quad(0, 0, CELL, CELL, 0);
    glViewport(2 * CELL + 16, CELL + 16, 1, 1);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glColor3f(1, 1, 1);
    glBegin(GL_TRIANGLES);
    glVertex2f(-1e30f, -1e30f);
    glVertex2f(1e30f, -1e30f);
    glVertex2f(0, 1e30f);
    glEnd();

    /* 4: the whole guard band */
    cell(3, 1);
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0.5f, 0);
    glVertex2f(-4e6f, -4e6f);
    glVertex2f(4e6f, -4e6f);
    glVertex2f(16, 4e6f);
    glEnd();

    /* 5: a vertex behind the eye (w = -1) */
    cell(4, 1);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0);
    glVertex4f(-0.8f, -0.8f, 0, 1);
    glColor3f(0, 1, 0);
    glVertex4f(0.8f, -0.6f, 0, 1);
    glColor3f(0, 0, 1);
    glVertex4f(0.2f, 0.5f, 0, -1);
    glEnd();

    /* 6: a vertex at w = 1e-6 */
    cell(5, 1);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glBegin(GL_TRIANGLES);
    glColor3f(1, 1, 0);
    glVertex4f(-0.9f, -0.9f, 0, 1);
    glColor3f(0, 1, 1);
    glVertex4f(-0.2f, -0.9f, 0, 1);
    glColor3f(1, 0, 1);
    glVertex4f(1e-6f, 0.5e-6f, 0, 1e-6f);
    glEnd();

    /* 7: smooth colours from corners 1e5 cells away */
    cell(6, 1);
    glBegin(GL_QUADS);
    glColor3f(1, 0, 0);
    glVertex2f(-3.2e6f, -3.2e6f);
    glColor3f(0, 1, 0);
    glVertex2f(3.2e6f, -3.2e6f);
    glColor3f(0, 0, 1);
    glVertex2f(3.2e6f, 3.2e6f);
    glColor3f(1, 1, 1);
    glVertex2f(-3.2e6f, 3.2e6f);
    glEnd();

    /* 8: the largest viewport, centred on the cell */
    cell(7, 1);
    glGetIntegerv(GL_MAX_VIEWPORT_DIMS, maxvp);
    glViewport(7 * CELL + 16 - maxvp[0] / 2, CELL + 16 - maxvp[1] / 2, maxvp[0], maxvp[1]);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glColor3f(0.5f, 1, 0.5f);
    /* +-0.001 of the half-width is +-8 pixels at 16384 */
    glRectf(-0.001f, -0.001f, 0.001f, 0.001f);

    /* bottom row: texture coordinates far from 0 */
    make_test_picture(picture, 16, 16);
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 16, 16, 0, GL_RGB, GL_UNSIGNED_BYTE, picture);
    glTexEnvf(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_2D);
    for (i = 0; i < 8; i++) {
        GLenum wrap = i & 1 ? GL_MIRRORED_REPEAT : GL_REPEAT;
        GLenum filter = i & 2 ? GL_LINEAR : GL_NEAREST;
        /* spans chosen so that no pixel centre falls on a texel edge (a tie that
         * rounding, not the spec, decides) */
        float s0 = i & 4 ? -10000.3f : 10000.3f, t0 = 9999.55f;
        float span = 1.37f;
        cell(i, 0);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, wrap);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, wrap);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filter);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, filter);
        glBegin(GL_QUADS);
        glTexCoord2f(s0, t0);
        glVertex2f(1, 1);
        glTexCoord2f(s0 + span, t0);
        glVertex2f(31, 1);
        glTexCoord2f(s0 + span, t0 + 1.21f);
        glVertex2f(31, 31);
        glTexCoord2f(s0, t0 + 1.21f);
        glVertex2f(1, 31);
        glEnd();
    }
    glDisable(GL_TEXTURE_2D);
    return lecture_close(argc, argv, "stress_extremes");
}
