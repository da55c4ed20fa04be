/*
 * vbo.c -- vertex buffer objects and an occlusion query.
 *
 * A terrain-like grid lives in a buffer object as interleaved GL_C4UB_V3F vertices,
 * its triangles' indices in an element array buffer. It is drawn three times:
 * as loaded, after glMapBuffer has recoloured it in place, and after glBufferSubData
 * has lifted part of it (a display list compiled before keeps the old vertices). Then a wall is drawn in front of one of two small boxes,
 * and an occlusion query on each box's outline (drawn with colour and depth writes
 * off) decides what to draw there: a green marker for a box that would be seen, a
 * red one for a hidden box.
 */
#define GL_GLEXT_PROTOTYPES
#include "lecture.h"
#include <math.h>

#define N 9
#define NV (N * N)
#define NI ((N - 1) * (N - 1) * 6)

struct vertex { GLubyte c[4]; GLfloat v[3]; };

static struct vertex mesh[NV];
static GLushort indices[NI];

static void make_mesh(void)
{
    int i, j, n = 0;
    for (j = 0; j < N; j++)
        for (i = 0; i < N; i++) {
            struct vertex *p = &mesh[j * N + i];
            float x = i / (float)(N - 1), y = j / (float)(N - 1);
            float h = 0.5f + 0.5f * sinf(5.0f * x) * cosf(4.0f * y);
            p->v[0] = -1.0f + 2.0f * x;
            p->v[1] = -1.0f + 2.0f * y;
            p->v[2] = 0.4f * h;
            p->c[0] = (GLubyte)(255 * h);
            p->c[1] = (GLubyte)(80 + 120 * y);
            p->c[2] = (GLubyte)(255 * (1.0f - h));
            p->c[3] = 255;
        }
    for (j = 0; j < N - 1; j++)
        for (i = 0; i < N - 1; i++) {
            GLushort a = (GLushort)(j * N + i);
            indices[n++] = a; indices[n++] = a + 1; indices[n++] = a + N + 1;
            indices[n++] = a; indices[n++] = a + N + 1; indices[n++] = a + N;
        }
}

static void view(int x, int y, int w, int h)
{
    glViewport(x, y, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.6, 0.6, -0.6, 0.6, 1.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -3.0f);
    glRotatef(-55.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(20.0f, 0.0f, 0.0f, 1.0f);
}

/* A box's outline from a buffer of its own, as GL_V3F. */
static void box(GLuint buf)
{
    glBindBuffer(GL_ARRAY_BUFFER, buf);
    glInterleavedArrays(GL_V3F, 0, NULL);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
    glDrawArrays(GL_QUADS, 0, 24);
}

/* Is anything of the box in front of what is drawn already? */
static GLuint samples_of(GLuint query, GLuint buf)
{
    GLuint n = 0;
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glDepthMask(GL_FALSE);
    glBeginQuery(GL_SAMPLES_PASSED, query);
    box(buf);
    glEndQuery(GL_SAMPLES_PASSED);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDepthMask(GL_TRUE);
    glGetQueryObjectuiv(query, GL_QUERY_RESULT, &n);
    return n;
}

static void make_box(GLuint buf, float cx, float cy, float s)
{
    static const float f[6][4][3] = {
        {{-1,-1, 1},{ 1,-1, 1},{ 1, 1, 1},{-1, 1, 1}}, {{-1,-1,-1},{-1, 1,-1},{ 1, 1,-1},{ 1,-1,-1}},
        {{-1,-1,-1},{ 1,-1,-1},{ 1,-1, 1},{-1,-1, 1}}, {{-1, 1,-1},{-1, 1, 1},{ 1, 1, 1},{ 1, 1,-1}},
        {{-1,-1,-1},{-1,-1, 1},{-1, 1, 1},{-1, 1,-1}}, {{ 1,-1,-1},{ 1, 1,-1},{ 1, 1, 1},{ 1,-1, 1}},
    };
    GLfloat v[24][3];
    int i, k;
    for (i = 0; i < 24; i++)
        for (k = 0; k < 3; k++)
            v[i][k] = f[i / 4][i % 4][k] * s + (k == 0 ? cx : k == 1 ? cy : 0.0f);
    glBindBuffer(GL_ARRAY_BUFFER, buf);
    glBufferData(GL_ARRAY_BUFFER, sizeof v, v, GL_STATIC_DRAW);
}

static void marker(float x, float y, int seen)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 256, 0, 256, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glDisable(GL_DEPTH_TEST);
    if (seen)
        glColor3ub(40, 220, 60);
    else
        glColor3ub(230, 30, 30);
    glRectf(x - 10, y - 10, x + 10, y + 10);
    glEnable(GL_DEPTH_TEST);
}

int main(int argc, char **argv)
{
    GLuint bufs[4], query[2];
    GLuint seen[2];
    struct vertex *mapped;
    GLuint list;
    int i;

    lecture_open(256, 256);
    make_mesh();
    glClearColor(0.9f, 0.9f, 0.85f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);

    /* The mesh into buffer objects: vertices and indices. */
    glGenBuffers(4, bufs);
    glBindBuffer(GL_ARRAY_BUFFER, bufs[0]);
    glBufferData(GL_ARRAY_BUFFER, sizeof mesh, mesh, GL_STATIC_DRAW);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, bufs[1]);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, sizeof indices, indices, GL_STATIC_DRAW);

    /* 1: as loaded. With a buffer bound, the "pointer" is an offset into it. */
    view(0, 128, 128, 128);
    glInterleavedArrays(GL_C4UB_V3F, 0, (const GLvoid *)0);
    glDrawElements(GL_TRIANGLES, NI, GL_UNSIGNED_SHORT, (const GLvoid *)0);

    /* 2: recoloured through a mapping of the store. */
    mapped = glMapBuffer(GL_ARRAY_BUFFER, GL_READ_WRITE);
    if (mapped) {
        for (i = 0; i < NV; i++) {
            GLubyte r = mapped[i].c[0];
            mapped[i].c[0] = mapped[i].c[2];
            mapped[i].c[2] = r;
        }
    }
    glUnmapBuffer(GL_ARRAY_BUFFER);
    view(128, 128, 128, 128);
    glDrawElements(GL_TRIANGLES, NI, GL_UNSIGNED_SHORT, (const GLvoid *)0);

    /* 3: the first half of the triangles compiled into a display list, which keeps
     * the vertices as they are now; then the lower rows lifted with glBufferSubData
     * and the second half of the triangles drawn, from an offset into the element
     * buffer; then the list called: its rows are not lifted. */
    list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glDrawRangeElements(GL_TRIANGLES, 0, NV - 1, NI / 2, GL_UNSIGNED_SHORT, (const GLvoid *)0);
    glEndList();
    for (i = 0; i < 3 * N; i++)
        mesh[i].v[2] += 0.3f;
    glBufferSubData(GL_ARRAY_BUFFER, 0, 3 * N * sizeof mesh[0], mesh);
    view(0, 0, 128, 128);
    glDrawElements(GL_TRIANGLES, NI / 2, GL_UNSIGNED_SHORT,
                   (const GLvoid *)(NI / 2 * sizeof indices[0]));
    view(0, 0, 128, 128);
    glTranslatef(0.0f, 0.0f, -0.2f);
    glCallList(list);

    /* 4: a wall hides one of two boxes; the queries say which to mark. */
    make_box(bufs[2], -0.4f, 0.0f, 0.15f);
    make_box(bufs[3], 0.45f, 0.0f, 0.15f);
    glViewport(128, 0, 128, 128);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1, 1, -1, 1, -2, 2);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glRotatef(25.0f, 1.0f, 1.0f, 0.0f);
    glDisableClientState(GL_COLOR_ARRAY);
    glColor3ub(120, 120, 140);
    glBegin(GL_QUADS); /* the wall, in front of the left box */
    glVertex3f(-0.9f, -0.6f, 0.8f);
    glVertex3f(0.05f, -0.6f, 0.8f);
    glVertex3f(0.05f, 0.6f, 0.8f);
    glVertex3f(-0.9f, 0.6f, 0.8f);
    glEnd();
    glGenQueries(2, query);
    seen[0] = samples_of(query[0], bufs[2]);
    seen[1] = samples_of(query[1], bufs[3]);
    for (i = 0; i < 2; i++) {
        if (seen[i]) {
            glColor3ub(200, 170, 40);
            box(bufs[2 + i]);
        }
    }
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    glDisableClientState(GL_VERTEX_ARRAY);
    marker(150, 20, seen[0] > 0);
    marker(234, 20, seen[1] > 0);

    glDeleteQueries(2, query);
    glDeleteBuffers(4, bufs);
    glFlush();
    return lecture_close(argc, argv, "vbo");
}
