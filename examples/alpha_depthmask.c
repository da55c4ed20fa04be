/*
 * alpha_depthmask.c -- the Red Book's alpha3D: translucent objects among opaque ones.
 *
 * Opaque objects are drawn first with the depth buffer on as usual. The translucent
 * ones are then drawn blended (GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA) with
 * glDepthMask(GL_FALSE): they are still hidden behind opaque objects, but do not hide
 * each other, so every one of them shows whatever order they are drawn in.
 *   left:   a lit opaque sphere inside and behind two translucent lit boxes,
 *           depth mask off (both boxes show through each other);
 *   right:  the same with the depth mask left on: the first box drawn blocks the
 *           second where they overlap;
 *   bottom: a strip of translucent quads of rising alpha over a checkerboard.
 */
#include "lecture.h"
#include <math.h>

static void sphere(float r)
{
    int i, j;
    for (i = 0; i < 12; i++) {
        double a0 = M_PI * (i / 12.0 - 0.5), a1 = M_PI * ((i + 1) / 12.0 - 0.5);
        glBegin(GL_QUAD_STRIP);
        for (j = 0; j <= 24; j++) {
            double b = 2 * M_PI * j / 24;
            glNormal3d(cos(a1) * cos(b), sin(a1), cos(a1) * sin(b));
            glVertex3d(r * cos(a1) * cos(b), r * sin(a1), r * cos(a1) * sin(b));
            glNormal3d(cos(a0) * cos(b), sin(a0), cos(a0) * sin(b));
            glVertex3d(r * cos(a0) * cos(b), r * sin(a0), r * cos(a0) * sin(b));
        }
        glEnd();
    }
}

static void cube(float s)
{
    static const float n[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    static const int f[6][4] = {{1, 3, 7, 5}, {4, 6, 2, 0}, {2, 6, 7, 3}, {4, 0, 1, 5}, {0, 2, 3, 1}, {5, 7, 6, 4}};
    int i, k;
    glBegin(GL_QUADS);
    for (i = 0; i < 6; i++) {
        glNormal3fv(n[i]);
        for (k = 0; k < 4; k++) {
            int v = f[i][k];
            glVertex3f(v & 1 ? s : -s, v & 2 ? s : -s, v & 4 ? s : -s);
        }
    }
    glEnd();
}

static void group(float x, GLboolean mask_translucent)
{
    static const GLfloat solid[] = {0.8f, 0.7f, 0.2f, 1};
    static const GLfloat glass1[] = {0.2f, 0.5f, 1.0f, 0.45f}, glass2[] = {1.0f, 0.3f, 0.3f, 0.5f};
    glPushMatrix();
    glTranslatef(x, 0.5f, -8);
    glPushMatrix();
    glTranslatef(0.2f, 0, -0.6f);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, solid);
    sphere(0.7f);
    glPopMatrix();

    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glDepthMask(mask_translucent);
    glPushMatrix();
    glTranslatef(-0.35f, 0.2f, 0.4f);
    glRotatef(30, 1, 1, 0);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, glass1);
    cube(0.55f);
    glPopMatrix();
    glPushMatrix();
    glTranslatef(0.45f, -0.25f, -0.1f);
    glRotatef(-20, 0, 1, 1);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, glass2);
    cube(0.5f);
    glPopMatrix();
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);
    glPopMatrix();
}

int main(int argc, char **argv)
{
    static const GLfloat position[] = {0.5f, 1, 1, 0}, spec[] = {0.7f, 0.7f, 0.7f, 1};
    int i, j;

    lecture_open(320, 240);
    glClearColor(0.1f, 0.1f, 0.1f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    /* Bottom: translucent quads over a checkerboard, in window coordinates. */
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 320, 0, 240, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    for (j = 0; j < 3; j++)
        for (i = 0; i < 32; i++) {
            float g = ((i + j) & 1) ? 0.85f : 0.25f;
            glColor3f(g, g, g);
            glRectf(10.0f * i, 10.0f * j, 10.0f * i + 10, 10.0f * j + 10);
        }
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    for (i = 0; i < 8; i++) {
        glColor4f(0.2f, 0.6f, 1.0f, (i + 1) / 8.0f);
        glRectf(5 + 39.0f * i, 4, 5 + 39.0f * i + 34, 26);
    }
    glDisable(GL_BLEND);

    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, position);
    glMaterialfv(GL_FRONT, GL_SPECULAR, spec);
    glMaterialf(GL_FRONT, GL_SHININESS, 40);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.6667, 0.6667, -0.4, 0.6, 2, 20);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    group(-1.3f, GL_FALSE);
    group(1.3f, GL_TRUE);
    return lecture_close(argc, argv, "alpha_depthmask");
}
