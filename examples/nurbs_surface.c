/*
 * nurbs_surface.c -- GLU NURBS: a lit bicubic surface, the same surface trimmed,
 * a rational curve, and a surface captured through the GLU_NURBS_TESSELLATOR
 * callbacks.
 *
 * Four panels:
 *   top left      the Red Book "hill": a 4 x 4 bicubic B-spline surface (one Bezier
 *                 patch), GLU_FILL, lit with normals from GL_AUTO_NORMAL, sampled
 *                 with GLU_PATH_LENGTH at a 25 pixel tolerance;
 *   top right     the same surface trimmed: a counter-clockwise boundary loop and a
 *                 clockwise hole made of a NURBS curve and a piecewise linear curve;
 *   bottom left   a full circle as a rational quadratic NURBS curve (GL_MAP1_VERTEX_4,
 *                 nine control points, weights 1 and 1/sqrt 2) and its control polygon;
 *   bottom right  a surface with a GL_MAP2_COLOR_4 map, tessellated in
 *                 GLU_NURBS_TESSELLATOR mode with GLU_DOMAIN_DISTANCE steps; the
 *                 callbacks replay the primitives into the GL (unlit, smooth colours).
 */
#include "lecture.h"
#include <math.h>

#ifndef CALLBACK
#define CALLBACK
#endif

static GLfloat ctlpoints[4][4][3];

static void init_surface(void)
{
    int u, v;
    for (u = 0; u < 4; u++) {
        for (v = 0; v < 4; v++) {
            ctlpoints[u][v][0] = 2.0f * ((GLfloat)u - 1.5f);
            ctlpoints[u][v][1] = 2.0f * ((GLfloat)v - 1.5f);
            if ((u == 1 || u == 2) && (v == 1 || v == 2))
                ctlpoints[u][v][2] = 3.0f;
            else
                ctlpoints[u][v][2] = -3.0f;
        }
    }
}

static int errors;

static void CALLBACK error_cb(GLenum code)
{
    fprintf(stderr, "nurbs_surface: %s\n", (const char *)gluErrorString(code));
    errors++;
}

static void CALLBACK begin_cb(GLenum mode) { glBegin(mode); }
static void CALLBACK vertex_cb(GLfloat *v) { glVertex3fv(v); }
static void CALLBACK color_cb(GLfloat *c) { glColor4fv(c); }
static void CALLBACK end_cb(void) { glEnd(); }

static GLfloat knots[8] = {0, 0, 0, 0, 1, 1, 1, 1};

static void hill(GLUnurbs *nurb, int trimmed)
{
    GLfloat edge[5][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0, 0}};
    GLfloat curve[4][2] = {{0.25f, 0.5f}, {0.25f, 0.75f}, {0.75f, 0.75f}, {0.75f, 0.5f}};
    GLfloat pwl[3][2] = {{0.75f, 0.5f}, {0.5f, 0.25f}, {0.25f, 0.5f}};

    glPushMatrix();
    glRotatef(330.0f, 1, 0, 0);
    glScalef(0.5f, 0.5f, 0.5f);
    gluBeginSurface(nurb);
    gluNurbsSurface(nurb, 8, knots, 8, knots, 4 * 3, 3, &ctlpoints[0][0][0], 4, 4,
                    GL_MAP2_VERTEX_3);
    if (trimmed) {
        gluBeginTrim(nurb);
        gluPwlCurve(nurb, 5, &edge[0][0], 2, GLU_MAP1_TRIM_2);
        gluEndTrim(nurb);
        gluBeginTrim(nurb);
        gluNurbsCurve(nurb, 8, knots, 2, &curve[0][0], 4, GLU_MAP1_TRIM_2);
        gluPwlCurve(nurb, 3, &pwl[0][0], 2, GLU_MAP1_TRIM_2);
        gluEndTrim(nurb);
    }
    gluEndSurface(nurb);
    glPopMatrix();
}

static void circle(GLUnurbs *nurb)
{
    static GLfloat cknots[12] = {0, 0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 4};
    GLfloat ctl[9][4];
    const GLfloat xs[9] = {1, 1, 0, -1, -1, -1, 0, 1, 1};
    const GLfloat ys[9] = {0, 1, 1, 1, 0, -1, -1, -1, 0};
    int i;
    for (i = 0; i < 9; i++) {
        GLfloat w = (i % 2) ? (GLfloat)(1.0 / sqrt(2.0)) : 1.0f;
        ctl[i][0] = 0.8f * xs[i] * w;
        ctl[i][1] = 0.8f * ys[i] * w;
        ctl[i][2] = 0;
        ctl[i][3] = w;
    }
    glColor3f(0.4f, 0.4f, 0.4f);
    glBegin(GL_LINE_STRIP);
    for (i = 0; i < 9; i++)
        glVertex2f(0.8f * xs[i], 0.8f * ys[i]);
    glEnd();
    glColor3f(1.0f, 0.8f, 0.2f);
    gluBeginCurve(nurb);
    gluNurbsCurve(nurb, 12, cknots, 4, &ctl[0][0], 3, GL_MAP1_VERTEX_4);
    gluEndCurve(nurb);
}

static void captured(GLUnurbs *nurb)
{
    GLfloat flat[3][3][3], colors[3][3][4];
    GLfloat qk[6] = {0, 0, 0, 1, 1, 1};
    int u, v;
    for (u = 0; u < 3; u++) {
        for (v = 0; v < 3; v++) {
            flat[u][v][0] = 0.9f * (u - 1);
            flat[u][v][1] = 0.9f * (v - 1) + ((u == 1) ? 0.3f : 0.0f);
            flat[u][v][2] = 0;
            colors[u][v][0] = u * 0.5f;
            colors[u][v][1] = v * 0.5f;
            colors[u][v][2] = (u == 1 && v == 1) ? 1.0f : 0.2f;
            colors[u][v][3] = 1;
        }
    }
    gluNurbsProperty(nurb, GLU_NURBS_MODE, GLU_NURBS_TESSELLATOR);
    gluNurbsProperty(nurb, GLU_SAMPLING_METHOD, GLU_DOMAIN_DISTANCE);
    gluNurbsProperty(nurb, GLU_U_STEP, 12);
    gluNurbsProperty(nurb, GLU_V_STEP, 12);
    gluNurbsCallback(nurb, GLU_NURBS_BEGIN, (_GLUfuncptr)begin_cb);
    gluNurbsCallback(nurb, GLU_NURBS_VERTEX, (_GLUfuncptr)vertex_cb);
    gluNurbsCallback(nurb, GLU_NURBS_COLOR, (_GLUfuncptr)color_cb);
    gluNurbsCallback(nurb, GLU_NURBS_END, (_GLUfuncptr)end_cb);
    gluBeginSurface(nurb);
    gluNurbsSurface(nurb, 6, qk, 6, qk, 3 * 3, 3, &flat[0][0][0], 3, 3, GL_MAP2_VERTEX_3);
    gluNurbsSurface(nurb, 6, qk, 6, qk, 3 * 4, 4, &colors[0][0][0], 3, 3, GL_MAP2_COLOR_4);
    gluEndSurface(nurb);
}

int main(int argc, char **argv)
{
    GLfloat mat_diffuse[] = {0.7f, 0.7f, 0.7f, 1.0f};
    GLfloat mat_specular[] = {1.0f, 1.0f, 1.0f, 1.0f};
    GLfloat mat_shininess[] = {100.0f};
    GLUnurbs *nurb;

    lecture_open(256, 256);
    init_surface();
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, mat_diffuse);
    glMaterialfv(GL_FRONT, GL_SPECULAR, mat_specular);
    glMaterialfv(GL_FRONT, GL_SHININESS, mat_shininess);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_AUTO_NORMAL);
    glEnable(GL_NORMALIZE);

    nurb = gluNewNurbsRenderer();
    gluNurbsProperty(nurb, GLU_SAMPLING_TOLERANCE, 25.0f);
    gluNurbsProperty(nurb, GLU_DISPLAY_MODE, GLU_FILL);
    gluNurbsCallback(nurb, GLU_ERROR, (_GLUfuncptr)error_cb);

    /* Top row: the hill, whole and trimmed, lit, in perspective. */
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45.0, 1.0, 3.0, 8.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0, 0, -5);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glViewport(0, 128, 128, 128);
    hill(nurb, 0);
    glViewport(128, 128, 128, 128);
    hill(nurb, 1);
    glDisable(GL_LIGHTING);

    /* Bottom row: flat, orthographic. */
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1, 1, -1, 1, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glViewport(0, 0, 128, 128);
    gluNurbsProperty(nurb, GLU_SAMPLING_TOLERANCE, 4.0f);
    circle(nurb);
    glViewport(128, 0, 128, 128);
    captured(nurb);

    gluDeleteNurbsRenderer(nurb);
    return lecture_close(argc, argv, "nurbs_surface") || errors != 0;
}
