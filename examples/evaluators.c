/*
 * evaluators.c -- curves and surfaces from Bezier control points (glMap1, glMap2).
 *
 * Four cells, as in the Red Book's bezcurve, bezmesh and texturebezsurf:
 *   top left:     a cubic Bezier curve, evaluated point by point with glEvalCoord1f,
 *                 its colour from a colour map; the same curve again, lower, from a
 *                 grid with glEvalMesh1(GL_LINE); the control points as dots
 *   top right:    a bicubic patch as a wire mesh, glEvalMesh2(GL_LINE), coloured by
 *                 a MAP2_COLOR_4 map
 *   bottom left:  the patch filled, glEvalMesh2(GL_FILL), textured through a
 *                 MAP2_TEXTURE_COORD_2 map, depth tested, with automatic normals on
 *   bottom right: a rational patch (MAP2_VERTEX_4: a quarter cylinder) filled and
 *                 coloured by a map, with its grid points on top (GL_POINT)
 */
#include "lecture.h"

static const GLfloat curve[4][3] = {
    {-4.0f, -4.0f, 0.0f}, {-2.0f, 4.0f, 0.0f}, {2.0f, -4.0f, 0.0f}, {4.0f, 4.0f, 0.0f}};

static const GLfloat curve_colors[2][4] = {{1.0f, 0.2f, 0.1f, 1.0f}, {0.1f, 0.3f, 1.0f, 1.0f}};

/* The Red Book's bezsurf control points. */
static const GLfloat patch[4][4][3] = {
    {{-1.5f, -1.5f, 4.0f}, {-0.5f, -1.5f, 2.0f}, {0.5f, -1.5f, -1.0f}, {1.5f, -1.5f, 2.0f}},
    {{-1.5f, -0.5f, 1.0f}, {-0.5f, -0.5f, 3.0f}, {0.5f, -0.5f, 0.0f}, {1.5f, -0.5f, -1.0f}},
    {{-1.5f, 0.5f, 4.0f}, {-0.5f, 0.5f, 0.0f}, {0.5f, 0.5f, 3.0f}, {1.5f, 0.5f, 4.0f}},
    {{-1.5f, 1.5f, -2.0f}, {-0.5f, 1.5f, -2.0f}, {0.5f, 1.5f, 0.0f}, {1.5f, 1.5f, -1.0f}}};

/* Corner colours of a bilinear colour map (2 x 2 control points). */
static const GLfloat patch_colors[2][2][4] = {
    {{1.0f, 0.0f, 0.0f, 1.0f}, {0.0f, 1.0f, 0.0f, 1.0f}},
    {{0.0f, 0.0f, 1.0f, 1.0f}, {1.0f, 1.0f, 0.0f, 1.0f}}};

static const GLfloat tex_points[2][2][2] = {{{0.0f, 0.0f}, {0.0f, 1.0f}}, {{1.0f, 0.0f}, {1.0f, 1.0f}}};

/* A quarter cylinder: the circle's quarter as a rational quadratic in u (weights
 * 1, 1/sqrt2, 1), straight in v. Homogeneous (x w, y w, z w, w). */
static void make_cylinder(GLdouble pts[3][2][4])
{
    const double w[3] = {1.0, 0.70710678118654752, 1.0};
    const double xy[3][2] = {{1.0, 0.0}, {1.0, 1.0}, {0.0, 1.0}};
    int i, j;
    for (i = 0; i < 3; i++)
        for (j = 0; j < 2; j++) {
            pts[i][j][0] = (xy[i][0] * 2.0 - 1.0) * w[i];
            pts[i][j][1] = (j * 2.0 - 1.0) * w[i];
            pts[i][j][2] = (xy[i][1] * 2.0 - 1.0) * w[i];
            pts[i][j][3] = w[i];
        }
}

static void cell(int col, int row)
{
    glViewport(col * 128, row * 128, 128, 128);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-5.0, 5.0, -5.0, 5.0, -5.0, 5.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

int main(int argc, char **argv)
{
    static unsigned char picture[64 * 64 * 3];
    GLdouble cylinder[3][2][4];
    GLuint tex;
    int i;

    lecture_open(256, 256);
    glClearColor(0.1f, 0.1f, 0.12f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    /* Top left: the curve. */
    cell(0, 1);
    glMap1f(GL_MAP1_VERTEX_3, 0.0f, 1.0f, 3, 4, &curve[0][0]);
    glMap1f(GL_MAP1_COLOR_4, 0.0f, 1.0f, 4, 2, &curve_colors[0][0]);
    glEnable(GL_MAP1_VERTEX_3);
    glEnable(GL_MAP1_COLOR_4);
    glTranslatef(0.0f, 0.5f, 0.0f);
    glScalef(1.0f, 0.5f, 1.0f);
    glBegin(GL_LINE_STRIP);
    for (i = 0; i <= 30; i++)
        glEvalCoord1f((GLfloat)i / 30.0f);
    glEnd();
    glTranslatef(0.0f, -6.0f, 0.0f);
    glMapGrid1f(20, 0.0f, 1.0f);
    glEvalMesh1(GL_LINE, 0, 20);
    glDisable(GL_MAP1_COLOR_4);
    glColor3f(1.0f, 1.0f, 0.0f);
    glBegin(GL_POINTS);
    for (i = 0; i < 4; i++)
        glVertex3fv(&curve[i][0]);
    glEnd();

    /* Top right: the wire mesh. */
    cell(1, 1);
    glMap2f(GL_MAP2_VERTEX_3, 0.0f, 1.0f, 3, 4, 0.0f, 1.0f, 12, 4, &patch[0][0][0]);
    glMap2f(GL_MAP2_COLOR_4, 0.0f, 1.0f, 4, 2, 0.0f, 1.0f, 8, 2, &patch_colors[0][0][0]);
    glEnable(GL_MAP2_VERTEX_3);
    glEnable(GL_MAP2_COLOR_4);
    glMapGrid2f(8, 0.0f, 1.0f, 8, 0.0f, 1.0f);
    glRotatef(85.0f, 1.0f, 1.0f, 1.0f);
    glScalef(1.8f, 1.8f, 0.6f);
    glEvalMesh2(GL_LINE, 0, 8, 0, 8);

    /* Bottom left: the patch filled and textured. */
    cell(0, 0);
    make_test_picture(picture, 64, 64);
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 64, 64, 0, GL_RGB, GL_UNSIGNED_BYTE, picture);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexEnvf(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_2D);
    glMap2f(GL_MAP2_TEXTURE_COORD_2, 0.0f, 1.0f, 2, 2, 0.0f, 1.0f, 4, 2, &tex_points[0][0][0]);
    glEnable(GL_MAP2_TEXTURE_COORD_2);
    glDisable(GL_MAP2_COLOR_4);
    glEnable(GL_AUTO_NORMAL);
    glEnable(GL_DEPTH_TEST);
    glMapGrid2f(20, 0.0f, 1.0f, 20, 0.0f, 1.0f);
    glRotatef(85.0f, 1.0f, 1.0f, 1.0f);
    glScalef(1.8f, 1.8f, 0.6f);
    glEvalMesh2(GL_FILL, 0, 20, 0, 20);
    glDisable(GL_TEXTURE_2D);
    glDisable(GL_MAP2_TEXTURE_COORD_2);
    glDisable(GL_AUTO_NORMAL);

    /* Bottom right: the rational quarter cylinder, then its grid points. */
    cell(1, 0);
    make_cylinder(cylinder);
    glMap2d(GL_MAP2_VERTEX_4, 0.0, 1.0, 8, 3, 0.0, 1.0, 4, 2, &cylinder[0][0][0]);
    glDisable(GL_MAP2_VERTEX_3);
    glEnable(GL_MAP2_VERTEX_4);
    glEnable(GL_MAP2_COLOR_4);
    glMapGrid2d(12, 0.0, 1.0, 4, 0.0, 1.0);
    glRotatef(30.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(-20.0f, 0.0f, 1.0f, 0.0f);
    glScalef(3.0f, 3.0f, 3.0f);
    glEvalMesh2(GL_FILL, 0, 12, 0, 4);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_MAP2_COLOR_4);
    glColor3f(1.0f, 1.0f, 1.0f);
    glEvalMesh2(GL_POINT, 0, 12, 0, 4);

    return lecture_close(argc, argv, "evaluators");
}
