/*
 * materials.c -- the Red Book's grid of material spheres.
 *
 * Twelve spheres lit by one directional light, each with its own glMaterial:
 *   rows (top to bottom):  no ambient,  grey ambient,  coloured ambient
 *   columns (left to right): diffuse only, + low-shininess specular,
 *                            + high-shininess specular, + emission
 * The sphere is one display list of latitude triangle strips with unit normals;
 * the materials are set outside it, so the list is drawn twelve times unchanged.
 * A local viewer and a global ambient light of 0.1 complete the light model.
 */
#include "lecture.h"
#include <math.h>

#define SLICES 32
#define STACKS 16

/* A unit sphere as STACKS triangle strips from the south pole to the north pole. */
static void sphere(void)
{
    int i, j;
    for (i = 0; i < STACKS; i++) {
        double a0 = M_PI * ((double)i / STACKS - 0.5), a1 = M_PI * ((double)(i + 1) / STACKS - 0.5);
        glBegin(GL_TRIANGLE_STRIP);
        for (j = 0; j <= SLICES; j++) {
            double b = 2.0 * M_PI * j / SLICES;
            float x0 = (float)(cos(a0) * cos(b)), y0 = (float)(cos(a0) * sin(b)), z0 = (float)sin(a0);
            float x1 = (float)(cos(a1) * cos(b)), y1 = (float)(cos(a1) * sin(b)), z1 = (float)sin(a1);
            glNormal3f(x1, z1, y1);
            glVertex3f(x1, z1, y1);
            glNormal3f(x0, z0, y0);
            glVertex3f(x0, z0, y0);
        }
        glEnd();
    }
}

int main(int argc, char **argv)
{
    static const GLfloat no_mat[] = {0, 0, 0, 1};
    static const GLfloat mat_ambient[] = {0.7f, 0.7f, 0.7f, 1};
    static const GLfloat mat_ambient_color[] = {0.8f, 0.8f, 0.2f, 1};
    static const GLfloat mat_diffuse[] = {0.1f, 0.5f, 0.8f, 1};
    static const GLfloat mat_specular[] = {1, 1, 1, 1};
    static const GLfloat mat_emission[] = {0.3f, 0.2f, 0.2f, 0};
    static const GLfloat ambient[] = {0, 0, 0, 1}, diffuse[] = {1, 1, 1, 1};
    static const GLfloat position[] = {0, 3, 2, 0}, lmodel_ambient[] = {0.4f, 0.4f, 0.4f, 1};
    GLuint list;
    int row, col;

    lecture_open(384, 288);
    glClearColor(0, 0.1f, 0.1f, 0);
    glEnable(GL_DEPTH_TEST);
    glShadeModel(GL_SMOOTH);
    glLightfv(GL_LIGHT0, GL_AMBIENT, ambient);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, diffuse);
    glLightfv(GL_LIGHT0, GL_POSITION, position);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, lmodel_ambient);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);

    list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    sphere();
    glEndList();

    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-6.0, 6.0, -4.5, 4.5, -10.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    for (row = 0; row < 3; row++) {
        for (col = 0; col < 4; col++) {
            const GLfloat *amb = row == 0 ? no_mat : row == 1 ? mat_ambient : mat_ambient_color;
            glPushMatrix();
            glTranslatef(-4.5f + 3.0f * col, 3.0f - 3.0f * row, 0);
            glMaterialfv(GL_FRONT, GL_AMBIENT, amb);
            glMaterialfv(GL_FRONT, GL_DIFFUSE, mat_diffuse);
            glMaterialfv(GL_FRONT, GL_SPECULAR, col == 1 || col == 2 ? mat_specular : no_mat);
            glMaterialf(GL_FRONT, GL_SHININESS, col == 1 ? 5.0f : col == 2 ? 100.0f : 0.0f);
            glMaterialfv(GL_FRONT, GL_EMISSION, col == 3 ? mat_emission : no_mat);
            glScalef(1.2f, 1.2f, 1.2f);
            glCallList(list);
            glPopMatrix();
        }
    }
    return lecture_close(argc, argv, "materials");
}
