/*
 * glu_quadrics.c -- GLU quadrics: spheres, cylinders, cones, disks, partial disks.
 *
 * Top row, textured (gluQuadricTexture) with a checkerboard, GLU_FILL: a sphere,
 * a cone-ish cylinder (base 1, top 0.4), a disk with a hole. Middle row: a partial
 * disk (a 250 degree fan), the same sphere drawn GLU_LINE, and the cylinder drawn
 * with GLU_INSIDE orientation (its texture seen from within, through the open end).
 * Bottom row, untextured, one colour each: GLU_SILHOUETTE disk, GLU_POINT sphere,
 * a GLU_LINE partial disk. A bad call (negative radius) goes to the GLU_ERROR
 * callback, which prints the message and draws nothing.
 */
#include "lecture.h"

#ifndef CALLBACK
#define CALLBACK
#endif

static int errors;

static void CALLBACK quadric_error(GLenum err)
{
    printf("glu_quadrics: GLU_ERROR callback: %s\n", (const char *)gluErrorString(err));
    errors++;
}

/* Cell (col, row) of a 3 x 3 grid, with a perspective view of the origin. */
static void cell(int col, int row)
{
    glViewport(col * 86, (2 - row) * 86, 84, 84);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(40, 1, 1, 20);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    /* Slightly off-centre, so that no line runs exactly between pixel centres. */
    gluLookAt(0.07, -4.2, 2.25, 0, 0, 0, 0, 0, 1);
}

int main(int argc, char **argv)
{
    static const unsigned char dark[3] = {30, 60, 140}, light[3] = {240, 200, 90};
    static unsigned char picture[64 * 64 * 3];
    GLUquadric *q;
    GLuint tex;

    lecture_open(256, 256);
    make_checker(picture, 64, 64, 8, dark, light);
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 64, 64, 0, GL_RGB, GL_UNSIGNED_BYTE, picture);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexEnvf(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);

    glClearColor(0.1f, 0.1f, 0.15f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);

    q = gluNewQuadric();
    gluQuadricCallback(q, GLU_ERROR, (_GLUfuncptr)quadric_error);
    gluQuadricNormals(q, GLU_SMOOTH);
    gluQuadricTexture(q, GL_TRUE);
    glEnable(GL_TEXTURE_2D);

    cell(0, 0);
    gluSphere(q, 1.2, 24, 16);
    cell(1, 0);
    glTranslatef(0, 0, -1);
    gluCylinder(q, 1.0, 0.4, 2.0, 20, 4);
    cell(2, 0);
    gluDisk(q, 0.4, 1.3, 20, 3);

    cell(0, 1);
    gluPartialDisk(q, 0.2, 1.3, 16, 2, 45, 250);
    cell(1, 1);
    gluQuadricDrawStyle(q, GLU_LINE);
    gluSphere(q, 1.2, 12, 8);
    cell(2, 1);
    gluQuadricDrawStyle(q, GLU_FILL);
    gluQuadricOrientation(q, GLU_INSIDE);
    glTranslatef(0, 0, -1);
    gluCylinder(q, 1.0, 1.0, 2.0, 20, 2);
    gluQuadricOrientation(q, GLU_OUTSIDE);

    glDisable(GL_TEXTURE_2D);
    gluQuadricTexture(q, GL_FALSE);
    cell(0, 2);
    glColor3f(1.0f, 0.8f, 0.2f);
    gluQuadricDrawStyle(q, GLU_SILHOUETTE);
    gluDisk(q, 0.5, 1.3, 12, 3);
    cell(1, 2);
    glColor3f(0.3f, 1.0f, 0.5f);
    gluQuadricDrawStyle(q, GLU_POINT);
    gluQuadricNormals(q, GLU_NONE);
    gluSphere(q, 1.2, 16, 10);
    cell(2, 2);
    glColor3f(0.5f, 0.7f, 1.0f);
    gluQuadricDrawStyle(q, GLU_LINE);
    gluPartialDisk(q, 0.3, 1.3, 10, 3, -30, 200);

    /* Bad input: reported through the callback, nothing drawn. */
    gluSphere(q, -1.0, 8, 8);
    gluQuadricDrawStyle(q, 12345);
    if (errors != 2)
        fprintf(stderr, "glu_quadrics: expected 2 GLU errors, got %d\n", errors);

    gluDeleteQuadric(q);
    return lecture_close(argc, argv, "glu_quadrics") || errors != 2;
}
