/*
 * glu_tess.c -- the GLU tessellator: concave and self-intersecting polygons, holes.
 *
 * Nine panels. The first five fill the same figure -- a seven-pointed star {7/3}
 * drawn counter-clockwise plus a clockwise square across it, so that points have
 * winding numbers from -1 to 3 -- with each winding rule:
 *   ODD  NONZERO  POSITIVE  NEGATIVE  ABS_GEQ_TWO
 * Then: a square with two square holes and an island in one of them; a
 * self-intersecting "figure of eight" whose crossings need the COMBINE callback
 * (which makes the new vertices and blends their colours); the star's boundary only
 * (GLU_TESS_BOUNDARY_ONLY, drawn as line loops); and the same holes drawn through the
 * old GLU 1.1 gluBeginPolygon / gluNextContour / gluEndPolygon interface.
 *
 * Each polygon has one colour and is drawn with additive blending, so a pixel
 * covered twice would show up brighter: the picture shows exactly the covered
 * region, overlaps included, whatever triangles the tessellator chose.
 */
#include "lecture.h"
#include <math.h>

#ifndef CALLBACK
#define CALLBACK
#endif

/* A vertex, handed to the tessellator as its vertex data. */
typedef struct { GLdouble xyz[3]; } Vertex;

static Vertex pool[4096];
static int pool_used;

static Vertex *new_vertex(double x, double y)
{
    Vertex *v = &pool[pool_used++];
    v->xyz[0] = x; v->xyz[1] = y; v->xyz[2] = 0;
    return v;
}

static void CALLBACK vertex_cb(void *data)
{
    glVertex3dv(((Vertex *)data)->xyz);
}

/* Where edges cross, the tessellator asks for a new vertex at xyz (weights w of the
 * four vertices data[] it lies between, unused here: only the position matters). */
static int combines;

static void CALLBACK combine_cb(GLdouble xyz[3], void *data[4], GLfloat w[4], void **out)
{
    (void)data;
    (void)w;
    *out = new_vertex(xyz[0], xyz[1]);
    combines++;
}

static void CALLBACK error_cb(GLenum err)
{
    fprintf(stderr, "glu_tess: tessellation error %s\n", (const char *)gluErrorString(err));
}

/* Panel k of a 3 x 3 grid; the panel's coordinates run from -1 to 1. */
static void panel(int k)
{
    glViewport((k % 3) * 86, (2 - k / 3) * 86, 84, 84);
}

static void feed_star(GLUtesselator *t)
{
    int i;
    gluTessBeginContour(t);
    for (i = 0; i < 7; i++) {
        double a = 2 * M_PI * (i * 3 % 7) / 7 + M_PI / 2;
        Vertex *v = new_vertex(0.95 * cos(a), 0.95 * sin(a));
        gluTessVertex(t, v->xyz, v);
    }
    gluTessEndContour(t);
}

static void feed_square(GLUtesselator *t, double x0, double y0, double s, int ccw)
{
    double xs[4] = {x0, x0 + s, x0 + s, x0}, ys[4] = {y0, y0, y0 + s, y0 + s};
    int i;
    gluTessBeginContour(t);
    for (i = 0; i < 4; i++) {
        int j = ccw ? i : 3 - i;
        Vertex *v = new_vertex(xs[j], ys[j]);
        gluTessVertex(t, v->xyz, v);
    }
    gluTessEndContour(t);
}

int main(int argc, char **argv)
{
    static const GLenum rules[5] = {
        GLU_TESS_WINDING_ODD, GLU_TESS_WINDING_NONZERO, GLU_TESS_WINDING_POSITIVE,
        GLU_TESS_WINDING_NEGATIVE, GLU_TESS_WINDING_ABS_GEQ_TWO,
    };
    GLUtesselator *t;
    int k, i;

    lecture_open(256, 256);
    glClearColor(0.08f, 0.08f, 0.1f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluOrtho2D(-1, 1, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    t = gluNewTess();
    gluTessCallback(t, GLU_TESS_BEGIN, (_GLUfuncptr)glBegin);
    gluTessCallback(t, GLU_TESS_VERTEX, (_GLUfuncptr)vertex_cb);
    gluTessCallback(t, GLU_TESS_END, (_GLUfuncptr)glEnd);
    gluTessCallback(t, GLU_TESS_ERROR, (_GLUfuncptr)error_cb);
    gluTessCallback(t, GLU_TESS_COMBINE, (_GLUfuncptr)combine_cb);
    gluTessNormal(t, 0, 0, 1);

    /* 1-5: the star and the clockwise square under each winding rule. */
    for (k = 0; k < 5; k++) {
        panel(k);
        gluTessProperty(t, GLU_TESS_WINDING_RULE, rules[k]);
        glColor3f(0.55f, 0.45f, 0.15f);
        gluTessBeginPolygon(t, NULL);
        feed_star(t);
        feed_square(t, -0.35, -0.9, 0.7, 0);
        gluTessEndPolygon(t);
    }

    /* 6: holes (clockwise) and an island (counter-clockwise) in a square. */
    panel(5);
    gluTessProperty(t, GLU_TESS_WINDING_RULE, GLU_TESS_WINDING_ODD);
    glColor3f(0.2f, 0.6f, 0.3f);
    gluTessBeginPolygon(t, NULL);
    feed_square(t, -0.9, -0.9, 1.8, 1);
    feed_square(t, -0.7, -0.7, 0.6, 0);
    feed_square(t, 0.0, 0.0, 0.8, 0);
    feed_square(t, 0.2, 0.2, 0.4, 1);
    gluTessEndPolygon(t);

    /* 7: a self-intersecting loop: a figure of eight and a triangle across it. */
    panel(6);
    gluTessProperty(t, GLU_TESS_WINDING_RULE, GLU_TESS_WINDING_NONZERO);
    glColor3f(0.7f, 0.25f, 0.3f);
    gluTessBeginPolygon(t, NULL);
    gluTessBeginContour(t);
    {
        static const double eight[6][2] = {
            {-0.9, -0.6}, {0.9, 0.6}, {0.9, -0.6}, {-0.9, 0.6}, {-0.3, 0.9}, {0.2, -0.95},
        };
        for (i = 0; i < 6; i++) {
            Vertex *v = new_vertex(eight[i][0], eight[i][1]);
            gluTessVertex(t, v->xyz, v);
        }
    }
    gluTessEndContour(t);
    gluTessEndPolygon(t);

    /* 8: the star's outline only, under the NONZERO rule. */
    panel(7);
    gluTessProperty(t, GLU_TESS_BOUNDARY_ONLY, GL_TRUE);
    glColor3f(0.9f, 0.9f, 0.9f);
    gluTessBeginPolygon(t, NULL);
    feed_star(t);
    gluTessEndPolygon(t);
    gluTessProperty(t, GLU_TESS_BOUNDARY_ONLY, GL_FALSE);

    /* 9: GLU 1.1's interface: a square with a hole (the default rule is ODD). */
    panel(8);
    gluTessProperty(t, GLU_TESS_WINDING_RULE, GLU_TESS_WINDING_ODD);
    glColor3f(0.5f, 0.2f, 0.6f);
    gluBeginPolygon(t);
    {
        static const double outer[4][2] = {{-0.8, -0.8}, {0.8, -0.8}, {0.8, 0.8}, {-0.8, 0.8}};
        static const double inner[5][2] = {{-0.4, -0.4}, {0.0, 0.5}, {0.4, -0.4}, {0.0, -0.1}, {-0.2, -0.5}};
        for (i = 0; i < 4; i++) {
            Vertex *v = new_vertex(outer[i][0], outer[i][1]);
            gluTessVertex(t, v->xyz, v);
        }
        gluNextContour(t, GLU_INTERIOR);
        for (i = 0; i < 5; i++) {
            Vertex *v = new_vertex(inner[i][0], inner[i][1]);
            gluTessVertex(t, v->xyz, v);
        }
    }
    gluEndPolygon(t);

    gluDeleteTess(t);
    if (combines == 0)
        fprintf(stderr, "glu_tess: the crossings made no COMBINE call\n");
    return lecture_close(argc, argv, "glu_tess") || combines == 0;
}
