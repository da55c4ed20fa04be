/*
 * fog_row.c -- the Red Book's fog.c without the teapots: a row of lit objects going
 * away from the eye, in three bands, one per fog equation:
 *   top:    GL_LINEAR from 2 to 14
 *   middle: GL_EXP with density 0.18
 *   bottom: GL_EXP2 with density 0.12
 * Each band holds five boxes and five spheres alternating, from 4 to 15 units away,
 * under a perspective projection (the fog coordinate is the eye distance, Mesa's
 * and the spec's approximation: |z| of the eye-space vertex). Below the last band a
 * floor quad strip takes its fog from explicit fog coordinates (GL_FOG_COORD_SRC =
 * GL_FOG_COORD), rising from 0 in front to 16 at the back.
 */
#define GL_GLEXT_PROTOTYPES /* glFogCoordf is OpenGL 1.4 */
#include "lecture.h"
#include <math.h>

static void sphere(float r)
{
    int i, j;
    for (i = 0; i < 10; i++) {
        double a0 = M_PI * (i / 10.0 - 0.5), a1 = M_PI * ((i + 1) / 10.0 - 0.5);
        glBegin(GL_TRIANGLE_STRIP);
        for (j = 0; j <= 20; j++) {
            double b = 2 * M_PI * j / 20;
            glNormal3d(cos(a1) * cos(b), sin(a1), -cos(a1) * sin(b));
            glVertex3d(r * cos(a1) * cos(b), r * sin(a1), -r * cos(a1) * sin(b));
            glNormal3d(cos(a0) * cos(b), sin(a0), -cos(a0) * sin(b));
            glVertex3d(r * cos(a0) * cos(b), r * sin(a0), -r * cos(a0) * sin(b));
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

static void row(void)
{
    static const GLfloat red[] = {0.9f, 0.3f, 0.2f, 1}, gold[] = {0.9f, 0.8f, 0.3f, 1};
    int i;
    for (i = 0; i < 10; i++) {
        glPushMatrix();
        glTranslatef(-1.45f + 0.62f * i, 0, -4.0f - 1.2f * i);
        glRotatef(25.0f + 9 * i, 1, 1, 0);
        glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, i % 2 ? gold : red);
        if (i % 2)
            sphere(0.36f);
        else
            cube(0.3f);
        glPopMatrix();
    }
}

int main(int argc, char **argv)
{
    static const GLfloat fog_color[] = {0.5f, 0.55f, 0.6f, 1}, position[] = {0.3f, 1, 1, 0};
    static const GLenum modes[3] = {GL_LINEAR, GL_EXP, GL_EXP2};
    int band, i;

    lecture_open(320, 300);
    glClearColor(0.5f, 0.55f, 0.6f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, position);
    glEnable(GL_FOG);
    glFogfv(GL_FOG_COLOR, fog_color);
    glHint(GL_FOG_HINT, GL_NICEST);
    glFogf(GL_FOG_START, 2);
    glFogf(GL_FOG_END, 14);

    for (band = 0; band < 3; band++) {
        glViewport(0, 300 - 80 * (band + 1), 320, 80);
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        glFrustum(-0.6, 0.6, -0.15, 0.15, 1, 30);
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        glFogi(GL_FOG_MODE, (GLint)modes[band]);
        glFogf(GL_FOG_DENSITY, band == 1 ? 0.18f : 0.12f);
        row();
    }

    /* The floor: fog from explicit coordinates. */
    glViewport(0, 0, 320, 60);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.6, 0.6, -0.2, 0.05, 1, 30);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glDisable(GL_LIGHTING);
    glFogi(GL_FOG_MODE, GL_LINEAR);
    glFogi(GL_FOG_COORD_SRC, GL_FOG_COORD);
    glBegin(GL_QUAD_STRIP);
    for (i = 0; i <= 16; i++) {
        glColor3f(i % 2 ? 0.9f : 0.2f, 0.3f, i % 2 ? 0.2f : 0.8f);
        glFogCoordf((float)i);
        glVertex3f(-3, -1, -1.5f - i);
        glVertex3f(3, -1, -1.5f - i);
    }
    glEnd();
    return lecture_close(argc, argv, "fog_row");
}
