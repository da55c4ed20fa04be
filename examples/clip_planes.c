/*
 * clip_planes.c -- user clip planes cut points, lines and polygons.
 *
 * glClipPlane takes a plane in object coordinates; the GL transforms it by the
 * inverse of the modelview current at that moment and keeps it in eye coordinates,
 * where a vertex is kept when (p1 p2 p3 p4) . (xe ye ze we) >= 0.
 *   left:   a lit sphere with its front cap and its top cut off by two planes
 *           (GL_CLIP_PLANE0 and 1) given in the sphere's own rotated frame, so the
 *           cuts turn with the sphere; the inside shows through the hole, lit with
 *           the back material by two-sided lighting,
 *   middle: a fan of coloured lines cut by a slanted plane: each line ends exactly
 *           on it, its colour interpolated to the cut,
 *   right:  a grid of points, only those on the kept side of a plane through the
 *           grid's centre are drawn; then a large quad cut by three planes at once
 *           into a triangle-ish hexagon.
 */
#include <math.h>
#include "lecture.h"

#define PI 3.14159265358979

static void sphere(int stacks, int slices)
{
    int i, j, k;
    for (i = 0; i < stacks; i++) {
        glBegin(GL_TRIANGLE_STRIP);
        for (j = 0; j <= slices; j++) {
            double p = 2 * PI * j / slices;
            for (k = 0; k < 2; k++) { /* lower stack first: counter-clockwise from outside */
                double t = PI * (i + 1 - k) / stacks;
                float x = (float)(sin(t) * cos(p)), y = (float)cos(t), z = (float)(sin(t) * sin(p));
                glNormal3f(x, y, z);
                glVertex3f(x, y, z);
            }
        }
        glEnd();
    }
}

int main(int argc, char **argv)
{
    static const float gold[4] = {0.9f, 0.7f, 0.2f, 1}, inner[4] = {0.3f, 0.3f, 0.8f, 1};
    static const float white[4] = {1, 1, 1, 1}, sun[4] = {-0.5f, 0.8f, 1, 0};
    static const double cut0[4] = {0, 0, -1, 0.4}, cut1[4] = {0, -1, 0, 0.6};
    static const double slant[4] = {-1, -0.6, 0, 0.2};
    static const double half_plane[4] = {1, -1, 0, 0};
    static const double tri[3][4] = {{0, 1, 0, 0.5}, {-1, -0.6, 0, 0.6}, {1, -0.6, 0, 0.6}};
    int i, j;

    lecture_open(384, 192);
    glClearColor(0.1f, 0.1f, 0.1f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1.2, 1.2, -0.6, 0.6, 2, 10);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0, 0, -4);

    /* Left: the cut sphere. */
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, sun);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, gold);
    glMaterialfv(GL_BACK, GL_AMBIENT_AND_DIFFUSE, inner);
    glMaterialfv(GL_FRONT, GL_SPECULAR, white);
    glMaterialf(GL_FRONT, GL_SHININESS, 40);
    glPushMatrix();
    glTranslatef(-1.5f, 0, 0);
    glRotatef(30, 0, 1, 0);
    glRotatef(-20, 1, 0, 0);
    glClipPlane(GL_CLIP_PLANE0, cut0);
    glClipPlane(GL_CLIP_PLANE1, cut1);
    glEnable(GL_CLIP_PLANE0);
    glEnable(GL_CLIP_PLANE1);
    glScalef(0.8f, 0.8f, 0.8f);
    glEnable(GL_RESCALE_NORMAL);
    sphere(24, 32);
    glPopMatrix();
    glDisable(GL_CLIP_PLANE0);
    glDisable(GL_CLIP_PLANE1);
    glDisable(GL_LIGHTING);

    /* Middle: lines cut by a slanted plane. */
    glPushMatrix();
    glTranslatef(0.0137f, 0.0093f, 0); /* keep the fan's centre off pixel edges */
    glClipPlane(GL_CLIP_PLANE2, slant);
    glEnable(GL_CLIP_PLANE2);
    glBegin(GL_LINES);
    for (i = 0; i < 24; i++) {
        double a = 2 * PI * i / 24;
        glColor3f(1, 1, 1);
        glVertex3f(0, 0, 0);
        glColor3f((float)(0.5 + 0.5 * cos(a)), (float)(0.5 + 0.5 * sin(a)), 0.2f);
        glVertex3f((float)(0.9 * cos(a)), (float)(0.9 * sin(a)), 0);
    }
    glEnd();
    glDisable(GL_CLIP_PLANE2);
    glPopMatrix();

    /* Right: points on one side of a diagonal plane, then a quad cut three ways. */
    glPushMatrix();
    glTranslatef(1.6f, 0, 0);
    glClipPlane(GL_CLIP_PLANE3, half_plane);
    glEnable(GL_CLIP_PLANE3);
    glBegin(GL_POINTS);
    for (i = 0; i < 20; i++)
        for (j = 0; j < 20; j++) {
            glColor3f(0.2f + 0.04f * i, 0.9f - 0.04f * j, 0.9f);
            glVertex3f(-0.9377f + 0.1f * i, -0.9411f + 0.1f * j, 0.1f);
        }
    glEnd();
    glDisable(GL_CLIP_PLANE3);
    for (i = 0; i < 3; i++) {
        glClipPlane(GL_CLIP_PLANE0 + i, tri[i]);
        glEnable(GL_CLIP_PLANE0 + i);
    }
    glBegin(GL_QUADS);
    glColor3f(1, 0.3f, 0.3f);
    glVertex3f(-0.7f, -0.7f, 0);
    glColor3f(0.3f, 1, 0.3f);
    glVertex3f(0.7f, -0.7f, 0);
    glColor3f(0.3f, 0.3f, 1);
    glVertex3f(0.7f, 0.7f, 0);
    glColor3f(1, 1, 0.3f);
    glVertex3f(-0.7f, 0.7f, 0);
    glEnd();
    for (i = 0; i < 3; i++)
        glDisable(GL_CLIP_PLANE0 + i);
    glPopMatrix();

    return lecture_close(argc, argv, "clip_planes");
}
