/*
 * capped_clip.c -- a clipping plane with a stencil-buffer cap.
 *
 * A lit torus (quad strips) is cut open by a user clip plane; through the cut one
 * sees its inside, lit with two-sided lighting (red back material). The cut face is
 * then capped the classic way:
 *   1. draw the clipped torus again into the stencil buffer only, depth test off,
 *      with glStencilOp(..., GL_INVERT): where the plane passes through the solid,
 *      an odd number of surfaces lie in front of it, so the stencil is 1 there;
 *   2. draw a big quad lying in the plane where the stencil is not 0.
 * The same is done for a second torus turned another way, with its own plane.
 */
#include "lecture.h"
#include <math.h>

#define RINGS 24
#define SIDES 16

static void torus(float r, float R)
{
    int i, j;
    for (i = 0; i < RINGS; i++) {
        double a0 = 2 * M_PI * i / RINGS, a1 = 2 * M_PI * (i + 1) / RINGS;
        glBegin(GL_QUAD_STRIP);
        for (j = 0; j <= SIDES; j++) {
            double b = 2 * M_PI * j / SIDES;
            float cb = (float)cos(b), sb = (float)sin(b);
            glNormal3f((float)cos(a0) * cb, (float)sin(a0) * cb, sb);
            glVertex3f((float)cos(a0) * (R + r * cb), (float)sin(a0) * (R + r * cb), r * sb);
            glNormal3f((float)cos(a1) * cb, (float)sin(a1) * cb, sb);
            glVertex3f((float)cos(a1) * (R + r * cb), (float)sin(a1) * (R + r * cb), r * sb);
        }
        glEnd();
    }
}

/* The torus cut by `plane` (object coordinates), then its cap in `cap_color`. */
static void capped_torus(const GLdouble plane[4], const GLfloat cap_color[4])
{
    glClipPlane(GL_CLIP_PLANE0, plane);
    glEnable(GL_CLIP_PLANE0);
    glEnable(GL_LIGHTING);
    torus(0.35f, 0.8f);

    glClear(GL_STENCIL_BUFFER_BIT);
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_ALWAYS, 0, 1);
    glStencilOp(GL_KEEP, GL_KEEP, GL_INVERT);
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glDisable(GL_DEPTH_TEST);
    torus(0.35f, 0.8f);
    glEnable(GL_DEPTH_TEST);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDisable(GL_CLIP_PLANE0);

    /* The cap: a quad in the plane a x + b y + c z + d = 0, here with b = 0. */
    glStencilFunc(GL_NOTEQUAL, 0, 1);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    glDisable(GL_LIGHTING);
    glColor4fv(cap_color);
    glBegin(GL_QUADS);
    {
        double a = plane[0], c = plane[2], d = plane[3];
        float z0 = (float)((-d - a * -2.0) / c), z1 = (float)((-d - a * 2.0) / c);
        glVertex3f(-2, -2, z0);
        glVertex3f(2, -2, z1);
        glVertex3f(2, 2, z1);
        glVertex3f(-2, 2, z0);
    }
    glEnd();
    glDisable(GL_STENCIL_TEST);
}

int main(int argc, char **argv)
{
    static const GLfloat position[] = {1, 2, 3, 0}, white[] = {1, 1, 1, 1};
    static const GLfloat front[] = {0.3f, 0.6f, 0.9f, 1}, back[] = {0.9f, 0.2f, 0.2f, 1};
    static const GLfloat cap1[] = {1, 0.85f, 0.3f, 1}, cap2[] = {0.4f, 1, 0.5f, 1};
    static const GLdouble plane1[4] = {-0.6, 0, -1, 0.15}, plane2[4] = {-0.5, 0, -1, 0.1};

    lecture_open(384, 192);
    glClearColor(0.1f, 0.1f, 0.12f, 1);
    glClearStencil(0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, position);
    glLightfv(GL_LIGHT0, GL_SPECULAR, white);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, front);
    glMaterialfv(GL_BACK, GL_AMBIENT_AND_DIFFUSE, back);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, white);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 40);

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.8, 0.8, -0.4, 0.4, 1, 10);
    glMatrixMode(GL_MODELVIEW);

    glLoadIdentity();
    glTranslatef(-1.3f, 0, -3.6f);
    glRotatef(-62, 1, 0, 0);
    glRotatef(20, 0, 0, 1);
    capped_torus(plane1, cap1);

    glLoadIdentity();
    glTranslatef(1.3f, 0, -3.6f);
    glRotatef(-35, 1, 0, 0);
    glRotatef(-40, 0, 1, 0);
    capped_torus(plane2, cap2);
    return lecture_close(argc, argv, "capped_clip");
}
