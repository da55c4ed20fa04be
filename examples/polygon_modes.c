/*
 * polygon_modes.c -- drawing polygons as outlines, as dots, with holes.
 *
 * Four cells:
 *   bottom left:  hidden-line rendering of a spinning cube: the faces are drawn
 *                 first in the background colour, pushed back a little with
 *                 glPolygonOffset, then the edges on top with
 *                 glPolygonMode(GL_LINE) and the depth test
 *   bottom right: polygon stipple: a 32 x 32 pattern (glPolygonStipple) masks
 *                 quads by window position, like a screen door
 *   top left:     front faces filled, back faces outlined (glPolygonMode per
 *                 face); a hexagon made of triangles whose inner edges are
 *                 hidden with glEdgeFlag; culling removes a third shape
 *   top right:    glPolygonMode(GL_POINT): the vertices as big points
 */
#include "lecture.h"
#include <math.h>

static const float cube_v[8][3] = {
    {-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
    {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1},
};
static const int cube_f[6][4] = {
    {0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4},
    {2, 3, 7, 6}, {1, 2, 6, 5}, {0, 4, 7, 3},
};

static void cube(void)
{
    int f, k;
    glBegin(GL_QUADS);
    for (f = 0; f < 6; f++)
        for (k = 0; k < 4; k++)
            glVertex3fv(cube_v[cube_f[f][k]]);
    glEnd();
}

/* A hexagon of six triangles around its centre; only the rim is a boundary. */
static void hexagon(float cx, float cy, float r)
{
    int i;
    glBegin(GL_TRIANGLES);
    for (i = 0; i < 6; i++) {
        float a0 = 3.14159265f / 3 * i, a1 = 3.14159265f / 3 * (i + 1);
        glEdgeFlag(GL_FALSE);
        glVertex2f(cx, cy);
        glEdgeFlag(GL_TRUE);
        glVertex2f(cx + r * cosf(a0), cy + r * sinf(a0));
        glEdgeFlag(GL_FALSE);
        glVertex2f(cx + r * cosf(a1), cy + r * sinf(a1));
    }
    glEnd();
    glEdgeFlag(GL_TRUE);
}

static void quad(float x0, float y0, float x1, float y1)
{
    glBegin(GL_QUADS);
    glVertex2f(x0, y0);
    glVertex2f(x1, y0);
    glVertex2f(x1, y1);
    glVertex2f(x0, y1);
    glEnd();
}

int main(int argc, char **argv)
{
    static GLubyte stipple[128];
    int i;

    lecture_open(256, 256);
    glClearColor(0.95f, 0.95f, 0.9f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    /* bottom left: hidden lines */
    glViewport(0, 0, 128, 128);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(40, 1, 1, 20);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(3, 2.5, 4, 0, 0, 0, 0, 1, 0);
    glRotatef(20, 0, 1, 0);
    glEnable(GL_DEPTH_TEST);
    glColor3f(0.95f, 0.95f, 0.9f);
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(1, 1);
    cube();
    glTranslatef(0.6f, 0.9f, 0.4f);
    glScalef(0.5f, 0.5f, 0.5f);
    cube();
    glDisable(GL_POLYGON_OFFSET_FILL);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glColor3f(0.1f, 0.1f, 0.3f);
    cube();
    glLoadIdentity();
    gluLookAt(3, 2.5, 4, 0, 0, 0, 0, 1, 0);
    glRotatef(20, 0, 1, 0);
    cube();
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glDisable(GL_DEPTH_TEST);

    /* the other cells draw in window pixels */
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 256, 0, 256, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glViewport(0, 0, 256, 256);

    /* bottom right: stipple -- diagonal stripes and a dot in every 8 x 8 block */
    for (i = 0; i < 32; i++) {
        int b;
        for (b = 0; b < 4; b++) {
            int x0 = b * 8;
            GLubyte v = (GLubyte)(0xC0 >> (i % 8));
            v |= (GLubyte)((i % 8) == 0 ? 0x01 : 0);
            stipple[i * 4 + b] = (GLubyte)(x0 >= 0 ? v : 0);
        }
    }
    glPolygonStipple(stipple);
    glEnable(GL_POLYGON_STIPPLE);
    glColor3f(0.8f, 0.2f, 0.2f);
    quad(136, 8, 220, 92);
    glColor3f(0.2f, 0.3f, 0.8f);
    glBegin(GL_TRIANGLES);
    glVertex2f(170, 40);
    glVertex2f(250, 60);
    glVertex2f(190, 122);
    glEnd();
    glDisable(GL_POLYGON_STIPPLE);
    glColor3f(0, 0, 0);
    glBegin(GL_LINE_LOOP);   /* lines are never stippled by the polygon stipple */
    glVertex2f(136.5f, 8.5f);
    glVertex2f(219.5f, 8.5f);
    glVertex2f(219.5f, 91.5f);
    glVertex2f(136.5f, 91.5f);
    glEnd();

    /* top left: filled fronts, outlined backs, hidden inner edges, culling */
    glPolygonMode(GL_FRONT, GL_FILL);
    glPolygonMode(GL_BACK, GL_LINE);
    glColor3f(0.2f, 0.6f, 0.3f);
    quad(10.5f, 140.5f, 50.5f, 180.5f);           /* counter-clockwise: front */
    glBegin(GL_QUADS);                             /* clockwise: back */
    glVertex2f(60.5f, 140.5f);
    glVertex2f(60.5f, 180.5f);
    glVertex2f(100.5f, 180.5f);
    glVertex2f(100.5f, 140.5f);
    glEnd();
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glColor3f(0.6f, 0.2f, 0.6f);
    hexagon(40.3f, 218.6f, 26);
    glColor3f(0.3f, 0.3f, 0.3f);
    glBegin(GL_POLYGON);                           /* all edges, then one hidden */
    glVertex2f(80.5f, 196.5f);
    glVertex2f(118.5f, 200.5f);
    glEdgeFlag(GL_FALSE);
    glVertex2f(112.5f, 240.5f);
    glEdgeFlag(GL_TRUE);
    glVertex2f(78.5f, 236.5f);
    glEnd();
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    glColor3f(1, 0, 0);
    glBegin(GL_TRIANGLES);                         /* clockwise: culled */
    glVertex2f(10, 190);
    glVertex2f(30, 250);
    glVertex2f(60, 190);
    glEnd();
    glDisable(GL_CULL_FACE);

    /* top right: the vertices of a fan and a strip as points */
    glPolygonMode(GL_FRONT_AND_BACK, GL_POINT);
    glPointSize(5);
    glColor3f(0.9f, 0.5f, 0.1f);
    glBegin(GL_TRIANGLE_FAN);
    glVertex2f(190.2f, 190.7f);
    for (i = 0; i <= 8; i++)
        glVertex2f(190.2f + 50 * cosf(0.7f * i), 190.7f + 50 * sinf(0.7f * i));
    glEnd();
    glPointSize(3);
    glColor3f(0.1f, 0.4f, 0.8f);
    glBegin(GL_QUAD_STRIP);
    for (i = 0; i < 6; i++) {
        glVertex2f(140.5f + 20 * i, 140.5f);
        glVertex2f(140.5f + 20 * i, 156.5f + 2 * i);
    }
    glEnd();
    glPointSize(1);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);

    return lecture_close(argc, argv, "polygon_modes");
}
