/*
 * vertex_arrays.c -- one mesh, nine ways of handing it to OpenGL from arrays.
 *
 * A wavy 5 x 5 grid of vertices (16 quads, 32 triangles) with a colour per vertex is
 * drawn in nine tiles of the window, each with another vertex-array command:
 *
 *   top row     glDrawArrays (float colours)   glDrawElements, GLubyte indices
 *               (unsigned byte colours)        glDrawElements, GLushort indices
 *                                              (unsigned short colours)
 *   middle row  glDrawElements, GLuint indices (double colours)
 *               glDrawRangeElements (signed byte colours)
 *               glMultiDrawArrays + glMultiDrawElements, one strip per row
 *               (unsigned int colours)
 *   bottom row  glArrayElement inside glBegin/glEnd (short colours)
 *               glInterleavedArrays GL_C4UB_V3F
 *               glInterleavedArrays GL_C3F_V3F with a stride of our own
 *
 * All nine tiles should look the same.
 */
#define GL_GLEXT_PROTOTYPES
#include "lecture.h"
#include <math.h>

#define N 5                 /* vertices per side */
#define NV (N * N)          /* vertices */
#define NI ((N - 1) * (N - 1) * 6) /* indices: two triangles per quad */

static GLfloat pos[NV][3];
static GLfloat col_f[NV][3];
static GLubyte col_ub[NV][4];
static GLushort col_us[NV][3];
static GLdouble col_d[NV][3];
static GLbyte col_b[NV][3];
static GLuint col_ui[NV][3];
static GLshort col_s[NV][3];

static GLubyte idx_ub[NI];
static GLushort idx_us[NI];
static GLuint idx_ui[NI];

/* The triangles unrolled, for glDrawArrays. */
static GLfloat flat_pos[NI][3];
static GLfloat flat_col[NI][3];

/* One strip per row of quads, for glMultiDrawArrays / glMultiDrawElements. */
static GLfloat strip_pos[N - 1][2 * N][3];
static GLubyte strip_col[N - 1][2 * N][4];
static GLushort strip_idx[N - 1][2 * N];

struct c4ub_v3f { GLubyte c[4]; GLfloat v[3]; };
struct c3f_v3f_padded { GLfloat c[3]; GLfloat v[3]; GLfloat pad; };
static struct c4ub_v3f inter_ub[NV];
static struct c3f_v3f_padded inter_f[NV];

static void make_mesh(void)
{
    int i, j, k, n = 0;
    for (j = 0; j < N; j++)
        for (i = 0; i < N; i++) {
            int v = j * N + i;
            float r = i / (float)(N - 1), g = j / (float)(N - 1), b = 1.0f - 0.5f * (r + g);
            pos[v][0] = -0.9f + 1.8f * r + 0.08f * sinf(3.0f * g);
            pos[v][1] = -0.9f + 1.8f * g + 0.08f * cosf(2.0f * r);
            pos[v][2] = 0.0f;
            col_f[v][0] = r; col_f[v][1] = g; col_f[v][2] = b;
            for (k = 0; k < 3; k++) {
                float c = col_f[v][k];
                col_ub[v][k] = (GLubyte)(c * 255.0f + 0.5f);
                col_us[v][k] = (GLushort)(c * 65535.0f + 0.5f);
                col_d[v][k] = c;
                col_b[v][k] = (GLbyte)(c * 127.0f + 0.5f);
                col_ui[v][k] = (GLuint)(c * 4294967295.0 + 0.5);
                col_s[v][k] = (GLshort)(c * 32767.0f + 0.5f);
                inter_ub[v].c[k] = col_ub[v][k];
                inter_f[v].c[k] = c;
                inter_ub[v].v[k] = pos[v][k];
                inter_f[v].v[k] = pos[v][k];
            }
            col_ub[v][3] = 255;
            inter_ub[v].c[3] = 255;
            inter_f[v].pad = -1.0f;
        }
    for (j = 0; j < N - 1; j++)
        for (i = 0; i < N - 1; i++) {
            int a = j * N + i, quad[6];
            quad[0] = a; quad[1] = a + 1; quad[2] = a + N + 1;
            quad[3] = a; quad[4] = a + N + 1; quad[5] = a + N;
            for (k = 0; k < 6; k++, n++) {
                idx_ub[n] = (GLubyte)quad[k];
                idx_us[n] = (GLushort)quad[k];
                idx_ui[n] = (GLuint)quad[k];
                memcpy(flat_pos[n], pos[quad[k]], sizeof flat_pos[n]);
                memcpy(flat_col[n], col_f[quad[k]], sizeof flat_col[n]);
            }
        }
    for (j = 0; j < N - 1; j++)
        for (i = 0; i < N; i++)
            for (k = 0; k < 2; k++) {
                int v = (j + 1 - k) * N + i; /* top then bottom: counter-clockwise */
                memcpy(strip_pos[j][2 * i + k], pos[v], sizeof pos[v]);
                memcpy(strip_col[j][2 * i + k], col_ub[v], sizeof col_ub[v]);
                strip_idx[j][2 * i + k] = (GLushort)v;
            }
}

/* Tile (tx, ty) of a 3 x 3 layout, counted from the top left. */
static void tile(int tx, int ty)
{
    glViewport(4 + tx * 84, 4 + (2 - ty) * 84, 80, 80);
}

int main(int argc, char **argv)
{
    int i, j;
    lecture_open(256, 256);
    make_mesh();
    glClearColor(0.15f, 0.15f, 0.15f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glRotatef(10.0f, 0.0f, 0.0f, 1.0f);

    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);

    /* 1: glDrawArrays over the unrolled triangles. */
    tile(0, 0);
    glVertexPointer(3, GL_FLOAT, 0, flat_pos);
    glColorPointer(3, GL_FLOAT, 0, flat_col);
    glDrawArrays(GL_TRIANGLES, 0, NI);

    /* 2-4: glDrawElements with each index type, colours of three more types. */
    glVertexPointer(3, GL_FLOAT, 0, pos);
    tile(1, 0);
    glColorPointer(4, GL_UNSIGNED_BYTE, 0, col_ub);
    glDrawElements(GL_TRIANGLES, NI, GL_UNSIGNED_BYTE, idx_ub);
    tile(2, 0);
    glColorPointer(3, GL_UNSIGNED_SHORT, 0, col_us);
    glDrawElements(GL_TRIANGLES, NI, GL_UNSIGNED_SHORT, idx_us);
    tile(0, 1);
    glColorPointer(3, GL_DOUBLE, 0, col_d);
    glDrawElements(GL_TRIANGLES, NI, GL_UNSIGNED_INT, idx_ui);

    /* 5: glDrawRangeElements, telling GL which vertices the indices use. */
    tile(1, 1);
    glColorPointer(3, GL_BYTE, 0, col_b);
    glDrawRangeElements(GL_TRIANGLES, 0, NV - 1, NI, GL_UNSIGNED_SHORT, idx_us);

    /* 6: one strip per row: rows 0-1 by glMultiDrawArrays over the strips' own
     * copies of the vertices, rows 2-3 by glMultiDrawElements over the shared ones. */
    tile(2, 1);
    {
        GLint first[2] = { 0, 2 * N };
        GLsizei count[2] = { 2 * N, 2 * N };
        const GLvoid *lists[2] = { strip_idx[2], strip_idx[3] };
        glVertexPointer(3, GL_FLOAT, 0, strip_pos);
        glColorPointer(4, GL_UNSIGNED_BYTE, 0, strip_col);
        glMultiDrawArrays(GL_TRIANGLE_STRIP, first, count, 2);
        glVertexPointer(3, GL_FLOAT, 0, pos);
        glColorPointer(3, GL_UNSIGNED_INT, 0, col_ui);
        glMultiDrawElements(GL_TRIANGLE_STRIP, count, GL_UNSIGNED_SHORT, lists, 2);
    }

    /* 7: glArrayElement, one call per vertex, inside glBegin/glEnd. */
    tile(0, 2);
    glColorPointer(3, GL_SHORT, 0, col_s);
    glBegin(GL_TRIANGLES);
    for (i = 0; i < NI; i++)
        glArrayElement(idx_us[i]);
    glEnd();

    /* 8-9: interleaved arrays; InterleavedArrays sets the pointers and enables. */
    tile(1, 2);
    glInterleavedArrays(GL_C4UB_V3F, 0, inter_ub);
    glDrawElements(GL_TRIANGLES, NI, GL_UNSIGNED_INT, idx_ui);
    tile(2, 2);
    glInterleavedArrays(GL_C3F_V3F, sizeof inter_f[0], inter_f);
    for (j = 0; j < N - 1; j++)
        glDrawElements(GL_TRIANGLES, 6 * (N - 1), GL_UNSIGNED_BYTE, idx_ub + j * 6 * (N - 1));

    glDisableClientState(GL_COLOR_ARRAY);
    glDisableClientState(GL_VERTEX_ARRAY);
    glFlush();
    return lecture_close(argc, argv, "vertex_arrays");
}
