/*
 * stencil_reflection.c -- a planar mirror the classic way (Kilgard's "Improving
 * shadows and reflections via the stencil buffer").
 *
 *   1. draw the floor into the stencil buffer only (colour and depth writes off),
 *   2. draw the object mirrored in the floor plane, only where the stencil is set,
 *      with the front face flipped because the mirror reverses the winding,
 *   3. blend the floor over the reflection,
 *   4. draw the object itself, depth tested.
 * Also: a stencil counter drawn with GL_INCR_WRAP where two quads overlap, the depth
 * range squeezed for a far layer, and glDepthFunc(GL_EQUAL) redrawing a surface.
 */
#include "lecture.h"

/* A pyramid with a coloured face per side, base on y = 0. */
static void pyramid(void)
{
    static const float c[4][3] = {{1, 0.3f, 0.2f}, {0.2f, 0.9f, 0.3f}, {0.2f, 0.4f, 1}, {1, 0.9f, 0.2f}};
    static const float p[5][3] = {{-1, 0, -1}, {1, 0, -1}, {1, 0, 1}, {-1, 0, 1}, {0, 1.6f, 0}};
    int i;
    glBegin(GL_TRIANGLES);
    for (i = 0; i < 4; i++) {
        const float *a = p[(i + 1) % 4], *b = p[i];
        glColor3fv(c[i]);
        glVertex3fv(a);
        glVertex3fv(b);
        glColor3f(1, 1, 1);
        glVertex3fv(p[4]);
    }
    glEnd();
    glColor3f(0.5f, 0.5f, 0.5f); /* the base, facing down */
    glBegin(GL_QUADS);
    glVertex3fv(p[0]); glVertex3fv(p[1]); glVertex3fv(p[2]); glVertex3fv(p[3]);
    glEnd();
}

static void floor_quad(float alpha)
{
    glBegin(GL_QUADS);
    glColor4f(0.3f, 0.3f, 0.45f, alpha);
    glVertex3f(-2.5f, 0, 2.5f);
    glVertex3f(2.5f, 0, 2.5f);
    glColor4f(0.6f, 0.6f, 0.8f, alpha);
    glVertex3f(2.5f, 0, -2.5f);
    glVertex3f(-2.5f, 0, -2.5f);
    glEnd();
}

int main(int argc, char **argv)
{
    lecture_open(256, 256);
    glClearColor(0.05f, 0.05f, 0.1f, 1);
    glClearStencil(0);
    glClearDepth(1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45, 1, 1, 20);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0, 3, 7, 0, 0.4, 0, 0, 1, 0);
    glRotatef(30, 0, 1, 0);

    glEnable(GL_DEPTH_TEST);
    glEnable(GL_CULL_FACE);

    /* 1: the floor marks the stencil. */
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glDepthMask(GL_FALSE);
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_ALWAYS, 1, 0xff);
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    floor_quad(1);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDepthMask(GL_TRUE);

    /* 2: the reflection, inside the floor only. */
    glStencilFunc(GL_EQUAL, 1, 0xff);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    glPushMatrix();
    glScalef(1, -1, 1);
    glFrontFace(GL_CW);
    glTranslatef(0, 0.3f, 0);
    pyramid();
    glFrontFace(GL_CCW);
    glPopMatrix();
    glDisable(GL_STENCIL_TEST);

    /* 3: the floor blended over it. */
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    floor_quad(0.7f);
    glDisable(GL_BLEND);

    /* 4: the object. */
    glPushMatrix();
    glTranslatef(0, 0.3f, 0);
    pyramid();
    glPopMatrix();

    /* A depth-equal pass: redraw the pyramid's faces a little redder. */
    glDepthFunc(GL_EQUAL);
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE);
    glPushMatrix();
    glTranslatef(0, 0.3f, 0);
    glColor3f(0.15f, 0, 0);
    glDisable(GL_CULL_FACE);
    glColorMask(GL_TRUE, GL_FALSE, GL_FALSE, GL_FALSE);
    pyramid();
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glPopMatrix();
    glDisable(GL_BLEND);
    glDepthFunc(GL_LESS);

    /* Overlap counter in 2D: INCR_WRAP where quads overlap, shown by stencil value. */
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluOrtho2D(0, 256, 0, 256);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glDisable(GL_DEPTH_TEST);
    glClear(GL_STENCIL_BUFFER_BIT);
    glEnable(GL_STENCIL_TEST);
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glStencilFunc(GL_ALWAYS, 0, 0xff);
    glStencilOp(GL_INCR_WRAP, GL_INCR_WRAP, GL_INCR_WRAP);
    glRectf(8, 8, 48, 48);
    glRectf(28, 28, 68, 68);
    glRectf(18, 38, 58, 60);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    glStencilFunc(GL_EQUAL, 1, 0xff);
    glColor3f(0.2f, 0.6f, 0.2f);
    glRectf(0, 0, 80, 80);
    glStencilFunc(GL_EQUAL, 2, 0xff);
    glColor3f(0.8f, 0.8f, 0.2f);
    glRectf(0, 0, 80, 80);
    glStencilFunc(GL_LEQUAL, 3, 0xff); /* 3 <= stencil */
    glColor3f(1, 0.2f, 0.2f);
    glRectf(0, 0, 80, 80);
    glDisable(GL_STENCIL_TEST);

    return lecture_close(argc, argv, "stencil_reflection");
}
