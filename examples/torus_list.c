/*
 * torus_list.c -- the Red Book's display-listed torus, lit.
 *
 * A torus of quad strips is compiled once into a display list (GL_COMPILE_AND_EXECUTE
 * draws the first copy while compiling); three more lists hold a material and a
 * transform each, and glCallLists with a list base draws the row of tori through
 * them. The first torus and the bottom row's first two are flat shaded (the quad
 * strips' provoking vertex chooses each quad's colour), the others smooth; the
 * bottom row is drawn from a nested list that calls the torus list under a rotation.
 */
#include "lecture.h"
#include <math.h>

static void torus(int numc, int numt)
{
    int i, j, k;
    for (i = 0; i < numc; i++) {
        glBegin(GL_QUAD_STRIP);
        for (j = 0; j <= numt; j++) {
            for (k = 1; k >= 0; k--) {
                double s = (i + k) % numc + 0.5, t = j % numt;
                double cs = cos(s * 2 * M_PI / numc), ct = cos(t * 2 * M_PI / numt);
                double ss = sin(s * 2 * M_PI / numc), st = sin(t * 2 * M_PI / numt);
                glNormal3f((float)(cs * ct), (float)(cs * st), (float)ss);
                glVertex3f((float)((1 + 0.3 * cs) * ct), (float)((1 + 0.3 * cs) * st), (float)(0.3 * ss));
            }
        }
        glEnd();
    }
}

int main(int argc, char **argv)
{
    static const GLfloat position[] = {-1, 2, 4, 0};
    static const GLfloat mats[3][4] = {{0.9f, 0.4f, 0.2f, 1}, {0.3f, 0.8f, 0.4f, 1}, {0.4f, 0.5f, 1, 1}};
    static const GLfloat spec[] = {0.8f, 0.8f, 0.8f, 1};
    static const GLubyte names[3] = {0, 1, 2};
    GLuint torus_list, base, tilted;
    int i;

    lecture_open(384, 256);
    glClearColor(0.05f, 0.05f, 0.1f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_NORMALIZE);
    glLightfv(GL_LIGHT0, GL_POSITION, position);
    glMaterialfv(GL_FRONT, GL_SPECULAR, spec);
    glMaterialf(GL_FRONT, GL_SHININESS, 25);

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1.5, 1.5, -1, 1, 2, 20);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0, 0, -8);

    /* Compiled while the first (top-left) torus is drawn. */
    torus_list = glGenLists(1);
    glPushMatrix();
    glTranslatef(-3.2f, 1.4f, 0);
    glRotatef(-50, 1, 0, 0);
    glScalef(0.9f, 0.9f, 0.9f);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, mats[2]);
    glShadeModel(GL_FLAT);
    glNewList(torus_list, GL_COMPILE_AND_EXECUTE);
    torus(8, 25);
    glEndList();
    glPopMatrix();

    /* Three lists: a material, a move to the right, the torus. */
    base = glGenLists(3);
    for (i = 0; i < 3; i++) {
        glNewList(base + i, GL_COMPILE);
        glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, mats[i]);
        glTranslatef(2.1f, 0, 0);
        glPushMatrix();
        glRotatef(-50.0f + 20.0f * i, 1, 0, 0);
        glRotatef(15.0f * i, 0, 1, 0);
        glScalef(0.9f, 0.9f, 0.9f);
        glCallList(torus_list);
        glPopMatrix();
        glEndList();
    }
    /* The top row, flat then smooth. */
    glPushMatrix();
    glTranslatef(-3.2f, 1.4f, 0);
    glListBase(base);
    glShadeModel(GL_SMOOTH);
    glCallLists(3, GL_UNSIGNED_BYTE, names);
    glPopMatrix();

    /* A nested list: the bottom row, tilted the other way, flat then smooth. */
    tilted = glGenLists(1);
    glNewList(tilted, GL_COMPILE);
    glPushMatrix();
    glRotatef(70, 0, 1, 0);
    glRotatef(30, 1, 0, 0);
    glScalef(0.9f, 0.9f, 0.9f);
    glCallList(torus_list);
    glPopMatrix();
    glEndList();
    for (i = 0; i < 4; i++) {
        glPushMatrix();
        glTranslatef(-3.2f + 2.1f * i, -1.4f, 0);
        glShadeModel(i < 2 ? GL_FLAT : GL_SMOOTH);
        glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, mats[i % 3]);
        glCallList(tilted);
        glPopMatrix();
    }
    glListBase(0);
    return lecture_close(argc, argv, "torus_list");
}
