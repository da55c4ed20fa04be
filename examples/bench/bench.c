/*
 * bench.c -- the synthetic scenes of `softgl bench`.
 *
 *   bench SCENE FRAMES WIDTH HEIGHT PARAM OUT.ppm
 *
 * Renders FRAMES frames of SCENE into an off-screen OSMesa context of WIDTH x HEIGHT,
 * timing each frame with clock_gettime around the draw and glFinish, and prints
 *   frame MS          one line per frame
 *   memset MS BYTES   (fill and clear scenes) memset of the bytes the frame writes
 * then writes the last frame as a binary PPM (top row first). PARAM is the triangle
 * count (tris, mesh_list), the texture size (upload), the number of full-screen layers
 * (fill_*, tex_persp; at least 1) or the font texture's format (text: 0 INTENSITY,
 * 1 LUMINANCE, 2 ALPHA, 3 LUMINANCE_ALPHA, 4 RGBA; ignored by chess, chess_list, queens
 * and perdraw).
 * The tx_* scenes (issue 15's texturing states, below) take PARAM as: layers (tx_dot3),
 * slices (tx_volume), the wrap mode (tx_wrap: 0 CLAMP, 1 CLAMP_TO_BORDER,
 * 2 MIRRORED_REPEAT), triangles (tx_tris), the format (tx_fill: 0 LUMINANCE,
 * 1 INTENSITY); the rest ignore it. mj and mj_noshadow (MuJoCo's offscreen frame, below)
 * take PARAM = shadow map size * 10 + multisamples, and write the RGB bytes they read back.
 *
 * With BENCH_PASSES=1 the mj scenes also print "pass NAME MS" lines: each of MuJoCo's
 * passes waited for with glFinish (a frame changed by the waits: for attribution only).
 *
 * With BENCH_SAMPLES=N in the environment (N > 0) every scene but mj draws into a
 * framebuffer object of N-sample colour and depth-stencil renderbuffers instead, and each
 * timed frame ends with the glBlitFramebuffer that resolves it into the OSMesa buffer (as
 * MuJoCo's offscreen renderer does): the cost of multisampling, scene by scene.
 *
 * The same binary runs on softgl and on Mesa: the harness switches LD_LIBRARY_PATH.
 * Every input is made with integer arithmetic, and the harness recomputes some scenes
 * in f64 from the spec's formulas (see src/tools/bench.rs), so keep the two in step.
 */
#define GL_GLEXT_PROTOTYPES
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/glu.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

static int W, H;
static unsigned char *pixels; /* RGBA, bottom row first: the OSMesa buffer */
static int layers = 1;        /* full-screen quads a frame in the fill scenes (PARAM) */

static double now_ms(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
}

/* The test texture, level 0 of size s x s, RGB: a red/green gradient under an 8-texel
 * checker in blue. */
static void texture_level0(unsigned char *rgb, int s)
{
    int i, j;
    for (j = 0; j < s; j++)
        for (i = 0; i < s; i++) {
            unsigned char *p = rgb + 3 * ((size_t)j * s + i);
            p[0] = (unsigned char)(i * 255 / (s - 1));
            p[1] = (unsigned char)(j * 255 / (s - 1));
            p[2] = (((i >> 3) ^ (j >> 3)) & 1) ? 220 : 40;
        }
}

/* Level n+1 from level n (size s): the 2x2 box, rounded. */
static void texture_halve(const unsigned char *src, int s, unsigned char *dst)
{
    int h = s / 2, i, j, c;
    for (j = 0; j < h; j++)
        for (i = 0; i < h; i++)
            for (c = 0; c < 3; c++) {
                int a = src[3 * ((size_t)(2 * j) * s + 2 * i) + c];
                int b = src[3 * ((size_t)(2 * j) * s + 2 * i + 1) + c];
                int d = src[3 * ((size_t)(2 * j + 1) * s + 2 * i) + c];
                int e = src[3 * ((size_t)(2 * j + 1) * s + 2 * i + 1) + c];
                dst[3 * ((size_t)j * h + i) + c] = (unsigned char)((a + b + d + e + 2) >> 2);
            }
}

/* Bind a texture of size s with REPEAT wrapping; mipmapped (every level given, made by
 * texture_halve) with LINEAR_MIPMAP_LINEAR when mip, else one level, LINEAR. */
static void make_texture(int s, int mip)
{
    unsigned char *a = malloc((size_t)s * s * 3), *b = malloc((size_t)s * s * 3);
    int level = 0;
    GLuint tex;
    texture_level0(a, s);
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER,
                    mip ? GL_LINEAR_MIPMAP_LINEAR : GL_LINEAR);
    for (;;) {
        unsigned char *t;
        glTexImage2D(GL_TEXTURE_2D, level, GL_RGB8, s, s, 0, GL_RGB, GL_UNSIGNED_BYTE, a);
        if (!mip || s == 1)
            break;
        texture_halve(a, s, b);
        t = a, a = b, b = t;
        s /= 2;
        level++;
    }
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_2D);
    free(a);
    free(b);
}

/* Window-space projection: one unit a pixel, origin bottom-left. */
static void ortho(void)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, W, 0, H, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

/* The smooth colour of layer k at window (x, y): linear in x and y, so both triangles
 * of the quad share one plane; channels rotate with k. */
static void smooth_vertex(int k, double x, double y, double alpha)
{
    double c[3];
    c[0] = x / W;
    c[1] = y / H;
    c[2] = 1.0 - 0.5 * (x / W + y / H);
    glColor4d(c[k % 3], c[(k + 1) % 3], c[(k + 2) % 3], alpha);
    glVertex2d(x, y);
}

static void smooth_quad(int k, double alpha)
{
    glBegin(GL_QUADS);
    smooth_vertex(k, 0, 0, alpha);
    smooth_vertex(k, W, 0, alpha);
    smooth_vertex(k, W, H, alpha);
    smooth_vertex(k, 0, H, alpha);
    glEnd();
}

/* A screen-filling quad with s running s0..s1 left to right, t t0..t1 bottom to top. */
static void textured_quad(double s0, double s1, double t0, double t1)
{
    glBegin(GL_QUADS);
    glTexCoord2d(s0, t0);
    glVertex2d(0, 0);
    glTexCoord2d(s1, t0);
    glVertex2d(W, 0);
    glTexCoord2d(s1, t1);
    glVertex2d(W, H);
    glTexCoord2d(s0, t1);
    glVertex2d(0, H);
    glEnd();
}

/* The tilted ground plane y = -1 + 1.15 (-z - 1) in eye space, seen through
 * glFrustum(-0.5, 0.5, -0.5, 0.5, 0.5, 100): it fills the whole (square) view, its
 * edges all outside, eye depth 1 at the bottom to 14.3 at the top. s = (x + 20) / 40 * 16,
 * t = (-z - 0.8) / 15.2 * 24. */
static void plane_view(void)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.5, 0.5, -0.5, 0.5, 0.5, 100);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

static void plane_vertex(double x, double z)
{
    glTexCoord2d((x + 20) / 40 * 16, (-z - 0.8) / 15.2 * 24);
    glVertex3d(x, -1 + 1.15 * (-z - 1), z);
}

static void plane_quad(void)
{
    glBegin(GL_QUADS);
    plane_vertex(-20, -0.8);
    plane_vertex(20, -0.8);
    plane_vertex(20, -16);
    plane_vertex(-20, -16);
    glEnd();
}

static void light_setup(void)
{
    static const GLfloat dir[] = {0.3f, 0.5f, 1.0f, 0.0f};
    static const GLfloat dir2[] = {-0.6f, -0.2f, 0.5f, 0.0f};
    static const GLfloat white[] = {1, 1, 1, 1}, blue[] = {0.2f, 0.3f, 0.8f, 1};
    static const GLfloat diffuse[] = {0.8f, 0.6f, 0.3f, 1}, spec[] = {0.6f, 0.6f, 0.6f, 1};
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
    glLightfv(GL_LIGHT0, GL_POSITION, dir);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
    glLightfv(GL_LIGHT0, GL_SPECULAR, white);
    glLightfv(GL_LIGHT1, GL_POSITION, dir2);
    glLightfv(GL_LIGHT1, GL_DIFFUSE, blue);
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, diffuse);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, spec);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 24);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_NORMALIZE);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(40, (double)W / H, 1, 20);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0, -2.2, 3.2, 0, 0, 0, 0, 0, 1);
}

/* --- tris: about n small triangles of a wavy height field from vertex arrays --- */
static GLfloat *tri_pos, *tri_nrm;
static GLuint *tri_idx;
static int tri_count;

static void tris_setup(int n)
{
    int g = (int)sqrt(n / 2.0), i, j, k = 0;
    if (g < 2)
        g = 2;
    tri_pos = malloc(sizeof(GLfloat) * 3 * (g + 1) * (g + 1));
    tri_nrm = malloc(sizeof(GLfloat) * 3 * (g + 1) * (g + 1));
    tri_idx = malloc(sizeof(GLuint) * 6 * g * g);
    for (j = 0; j <= g; j++)
        for (i = 0; i <= g; i++) {
            double x = 3.0 * i / g - 1.5, y = 3.0 * j / g - 1.5;
            double z = 0.15 * sin(5 * x) * cos(4 * y);
            double dx = 0.75 * cos(5 * x) * cos(4 * y), dy = -0.6 * sin(5 * x) * sin(4 * y);
            GLfloat *p = tri_pos + 3 * (j * (g + 1) + i), *q = tri_nrm + 3 * (j * (g + 1) + i);
            p[0] = (GLfloat)x, p[1] = (GLfloat)y, p[2] = (GLfloat)z;
            q[0] = (GLfloat)-dx, q[1] = (GLfloat)-dy, q[2] = 1;
        }
    for (j = 0; j < g; j++)
        for (i = 0; i < g; i++) {
            GLuint a = j * (g + 1) + i, b = a + 1, c = a + g + 1, d = c + 1;
            tri_idx[k++] = a, tri_idx[k++] = b, tri_idx[k++] = d;
            tri_idx[k++] = a, tri_idx[k++] = d, tri_idx[k++] = c;
        }
    tri_count = k;
    light_setup();
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, tri_pos);
    glNormalPointer(GL_FLOAT, 0, tri_nrm);
}

/* --- mesh_list: a torus of about n triangles in a display list --- */
static GLuint mesh_list;

static void mesh_setup(int n)
{
    int rings = (int)sqrt(n / 4.0), sides, i, j;
    if (rings < 3)
        rings = 3;
    sides = 2 * rings > 3 ? n / (2 * rings) : 3;
    light_setup();
    mesh_list = glGenLists(1);
    glNewList(mesh_list, GL_COMPILE);
    for (i = 0; i < rings; i++) {
        glBegin(GL_QUAD_STRIP);
        for (j = 0; j <= sides; j++) {
            int r;
            for (r = 1; r >= 0; r--) {
                double u = 2 * M_PI * (i + r) / rings, v = 2 * M_PI * j / sides;
                double cx = cos(u), cy = sin(u);
                glNormal3d(cos(v) * cx, cos(v) * cy, sin(v));
                glVertex3d((1 + 0.4 * cos(v)) * cx, (1 + 0.4 * cos(v)) * cy, 0.4 * sin(v));
            }
        }
        glEnd();
    }
    glEndList();
}

/* --- chess, chess_list: a board of many small lit glBegin/glEnd batches --- */
/* The shape of xscreensaver's endgame and queens: 64 textured squares and 32 pieces, each
 * piece PIECE_RINGS quad-strip rings of its own glBegin/glEnd, with glColor, glMaterial,
 * glBindTexture, glPushMatrix/glTranslate/glPopMatrix and glEnable/glDisable between the
 * batches: 64 + 32 * 17 = 608 batches a frame. chess_list draws the same from display
 * lists (one a square, one a piece), as MuJoCo and the hacks do. */
#define PIECE_RINGS 17
#define PIECE_SIDES 10
static GLuint chess_tex[2], square_list, piece_list;

static double piece_radius(int r)
{
    /* a lathe profile: base, waist, head */
    double t = (double)r / PIECE_RINGS;
    return 0.34 - 0.18 * t + 0.12 * sin(t * 9.0) * (1 - t) + (t > 0.8 ? 0.1 : 0);
}

static void piece_ring(int r)
{
    int j, k;
    glBegin(GL_QUAD_STRIP);
    for (j = 0; j <= PIECE_SIDES; j++) {
        double a = 2 * M_PI * j / PIECE_SIDES;
        for (k = 1; k >= 0; k--) {
            double rad = piece_radius(r + k), z = 0.06 * (r + k);
            glNormal3d(cos(a), sin(a), 0.3);
            glVertex3d(rad * cos(a), rad * sin(a), z);
        }
    }
    glEnd();
}

static void square(void)
{
    glBegin(GL_QUADS);
    glNormal3f(0, 0, 1);
    glTexCoord2f(0, 0);
    glVertex3f(-0.5f, -0.5f, 0);
    glTexCoord2f(1, 0);
    glVertex3f(0.5f, -0.5f, 0);
    glTexCoord2f(1, 1);
    glVertex3f(0.5f, 0.5f, 0);
    glTexCoord2f(0, 1);
    glVertex3f(-0.5f, 0.5f, 0);
    glEnd();
}

static void chess_setup(int lists)
{
    unsigned char img[32 * 32 * 3];
    int t, i, j;
    light_setup();
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45, (double)W / H, 1, 40);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0, -9, 9, 0, 0, 0, 0, 0, 1);
    glGenTextures(2, chess_tex);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    for (t = 0; t < 2; t++) {
        for (j = 0; j < 32; j++)
            for (i = 0; i < 32; i++) {
                unsigned char *p = img + 3 * (j * 32 + i);
                int v = (t ? 200 : 70) + ((i * 7 + j * 13 + (i ^ j) * 3) & 31);
                p[0] = (unsigned char)v, p[1] = (unsigned char)(v - 20),
                p[2] = (unsigned char)(v - 50);
            }
        glBindTexture(GL_TEXTURE_2D, chess_tex[t]);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 32, 32, 0, GL_RGB, GL_UNSIGNED_BYTE, img);
    }
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glEnable(GL_COLOR_MATERIAL);
    glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
    if (lists) {
        square_list = glGenLists(2);
        piece_list = square_list + 1;
        glNewList(square_list, GL_COMPILE);
        square();
        glEndList();
        glNewList(piece_list, GL_COMPILE);
        for (i = 0; i < PIECE_RINGS; i++)
            piece_ring(i);
        glEndList();
    }
}

static void chess_frame(int lists)
{
    static const GLfloat spec_hi[] = {0.9f, 0.9f, 0.9f, 1}, spec_lo[] = {0.2f, 0.2f, 0.2f, 1};
    int i, j, r;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_TEXTURE_2D);
    for (j = 0; j < 8; j++)
        for (i = 0; i < 8; i++) {
            int dark = (i + j) & 1;
            glBindTexture(GL_TEXTURE_2D, chess_tex[dark]);
            glColor3f(dark ? 0.5f : 1.0f, dark ? 0.45f : 0.95f, dark ? 0.4f : 0.85f);
            glPushMatrix();
            glTranslatef(i - 3.5f, j - 3.5f, 0);
            if (lists)
                glCallList(square_list);
            else
                square();
            glPopMatrix();
        }
    glDisable(GL_TEXTURE_2D);
    for (j = 0; j < 4; j++)
        for (i = 0; i < 8; i++) {
            int white = j < 2;
            glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, white ? spec_hi : spec_lo);
            glColor3f(white ? 0.9f : 0.25f, white ? 0.85f : 0.2f, white ? 0.75f : 0.2f);
            glPushMatrix();
            glTranslatef(i - 3.5f, (j < 2 ? j : j + 4) - 3.5f, 0);
            if (lists)
                glCallList(piece_list);
            else
                for (r = 0; r < PIECE_RINGS; r++)
                    piece_ring(r);
            glPopMatrix();
        }
}

/* --- queens: xscreensaver-gl's queens, call for call in shape (its apitrace) ---
 * A lathe piece of one-quad glBegin(GL_QUADS)/glEnd blocks, a normal a vertex, in one
 * display list (906 blocks, 3276 vertices in the hack; QUEEN_RINGS x QUEEN_SIDES here);
 * each frame: the board's squares into the stencil buffer, the pieces mirrored where the
 * stencil is set, the board blended over them, then the pieces: each piece its own
 * glTranslatef and glColor3fv around glCallList, lit by one directional light with
 * COLOR_MATERIAL, specular and back-face culling.
 * perdraw: the per-state-change pattern of HUDs and games: per object a glPushMatrix,
 * glTranslatef, glPushAttrib/glPopAttrib around an enable, a blend or depth change, a
 * glBindTexture between two textures, a glMaterialfv, and a one-quad lit batch. */
#define QUEEN_RINGS 24
#define QUEEN_SIDES 24
static GLuint queen_list;

static void queen_point(int r, int j, double *p, double *n)
{
    double t = (double)r / QUEEN_RINGS, a = 2 * M_PI * j / QUEEN_SIDES;
    double rad = 0.42 - 0.3 * t + 0.08 * sin(t * 11.0) + (t > 0.85 ? 0.12 : 0);
    p[0] = rad * cos(a), p[1] = 1.6 * t, p[2] = rad * sin(a);
    n[0] = cos(a), n[1] = 0.35, n[2] = sin(a);
}

static void queens_setup(void)
{
    static const GLfloat amb[] = {0.3f, 0.3f, 0.3f, 1}, dif[] = {0.8f, 0.8f, 0.8f, 1};
    static const GLfloat spec[] = {0.4f, 0.4f, 0.4f, 1};
    int r, j, k;
    glColorMaterial(GL_FRONT, GL_DIFFUSE);
    glEnable(GL_COLOR_MATERIAL);
    glLightfv(GL_LIGHT0, GL_AMBIENT, amb);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, dif);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 60);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, spec);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45, (double)W / H, 2, 30);
    glMatrixMode(GL_MODELVIEW);
    queen_list = glGenLists(1);
    glNewList(queen_list, GL_COMPILE);
    for (r = 0; r < QUEEN_RINGS; r++)
        for (j = 0; j < QUEEN_SIDES; j++) {
            static const int corner[4][2] = {{1, 1}, {0, 1}, {0, 0}, {1, 0}};
            glBegin(GL_QUADS);
            for (k = 0; k < 4; k++) {
                double p[3], n[3];
                queen_point(r + corner[k][0], j + corner[k][1], p, n);
                glNormal3d(n[0], n[1], n[2]);
                glVertex3d(p[0], p[1], p[2]);
            }
            glEnd();
        }
    glEndList();
}

static void queens_board(float alpha)
{
    int i, j;
    glBegin(GL_QUADS);
    for (i = 0; i < 8; i++)
        for (j = 0; j < 8; j++) {
            int dark = (i + j) & 1;
            if (alpha < 1)
                glColor4f(dark ? 0.43f : 0.8f, dark ? 0.54f : 0.8f, dark ? 0.76f : 0.8f, alpha);
            glNormal3f(0, 1, 0);
            glVertex3f(i, 0, j + 1);
            glVertex3f(i + 1, 0, j + 1);
            glVertex3f(i + 1, 0, j);
            glVertex3f(i, 0, j);
        }
    glEnd();
}

static void queens_pieces(void)
{
    static const GLfloat colour[2][3] = {{0.43f, 0.54f, 0.76f}, {0.8f, 0.8f, 0.8f}};
    int i;
    for (i = 0; i < 8; i++) {
        glPushMatrix();
        glTranslatef(i + 0.5f, 0, ((i * 3) & 7) + 0.5f);
        glColor3fv(colour[i & 1]);
        glCallList(queen_list);
        glPopMatrix();
    }
}

static void queens_frame(void)
{
    static const GLfloat pos[] = {3.96f, 6, 9.71f, 0};
    static int frame;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    glLoadIdentity();
    glTranslatef(0, 0, -12);
    glRotatef(30, 1, 0, 0);
    glRotatef(0.4f * frame++, 0, 1, 0);
    glTranslatef(-4, 0, -4);
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_ALWAYS, 1, 1);
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glDisable(GL_CULL_FACE);
    glDisable(GL_DEPTH_TEST);
    queens_board(1);
    glEnable(GL_DEPTH_TEST);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glStencilFunc(GL_EQUAL, 1, 1);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    glPushMatrix();
    glScalef(1, -1, 1);
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    queens_pieces();
    glPopMatrix();
    glDisable(GL_STENCIL_TEST);
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    glEnable(GL_BLEND);
    queens_board(0.7f);
    glDisable(GL_BLEND);
    queens_pieces();
}

#define PERDRAW_OBJECTS 400
static GLuint perdraw_tex[2];

static void perdraw_setup(void)
{
    unsigned char img[8 * 8 * 3];
    int t, i;
    light_setup();
    glEnable(GL_COLOR_MATERIAL);
    glGenTextures(2, perdraw_tex);
    for (t = 0; t < 2; t++) {
        for (i = 0; i < 64; i++) {
            img[3 * i] = (unsigned char)(t ? 200 : 40 + 3 * i);
            img[3 * i + 1] = (unsigned char)(90 + (i & 7) * 20);
            img[3 * i + 2] = (unsigned char)(t ? 60 + 2 * i : 220);
        }
        glBindTexture(GL_TEXTURE_2D, perdraw_tex[t]);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 8, 8, 0, GL_RGB, GL_UNSIGNED_BYTE, img);
    }
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glEnable(GL_TEXTURE_2D);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
}

static void perdraw_frame(void)
{
    static const GLfloat spec[2][4] = {{0.9f, 0.9f, 0.9f, 1}, {0.1f, 0.1f, 0.1f, 1}};
    int k;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    for (k = 0; k < PERDRAW_OBJECTS; k++) {
        float x = (k % 20) / 10.0f - 0.95f, y = (k / 20) / 10.0f - 0.95f;
        glPushMatrix();
        glTranslatef(x, y, 0.05f * (k % 3));
        glBindTexture(GL_TEXTURE_2D, perdraw_tex[k & 1]);
        glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, spec[(k >> 1) & 1]);
        glPushAttrib(GL_ENABLE_BIT | GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        if (k % 3 == 0) {
            glEnable(GL_BLEND);
            glDepthMask(GL_FALSE);
        }
        if (k % 5 == 0)
            glDisable(GL_LIGHTING);
        glColor4f(0.3f + 0.002f * k, 0.9f - 0.002f * k, 0.5f, 0.75f);
        glBegin(GL_QUADS);
        glNormal3f(0, 0, 1);
        glTexCoord2f(0, 0);
        glVertex3f(0, 0, 0);
        glTexCoord2f(1, 0);
        glVertex3f(0.09f, 0, 0);
        glTexCoord2f(1, 1);
        glVertex3f(0.09f, 0.09f, 0);
        glTexCoord2f(0, 1);
        glVertex3f(0, 0.09f, 0);
        glEnd();
        glPopAttrib();
        glPopMatrix();
    }
}

/* --- text_*: an fps-overlay-style text pass, as xscreensaver's texfont draws it --- */
/* A 128x128 font texture of 16x16 glyphs (8 wide, 16 high cells) in the PARAM's format
 * (0 INTENSITY, 1 LUMINANCE, 2 ALPHA, 3 LUMINANCE_ALPHA, 4 RGBA), LINEAR filtered; each
 * frame a lit-looking smooth background, a blended dark box, then 40 glyph quads, each
 * its own glBegin/glEnd, MODULATE with the text colour, blended. */
static const GLenum text_formats[5] = {GL_INTENSITY, GL_LUMINANCE, GL_ALPHA,
                                       GL_LUMINANCE_ALPHA, GL_RGBA};

static void text_setup(int fmt)
{
    static unsigned char texels[128 * 128 * 4];
    GLenum external = GL_LUMINANCE;
    int comps = 1, i, j, c;
    GLuint tex;
    if (fmt < 0 || fmt > 4) {
        fprintf(stderr, "bench: text format %d is not 0..4\n", fmt);
        exit(2);
    }
    if (fmt == 2)
        external = GL_ALPHA;
    else if (fmt == 3)
        external = GL_LUMINANCE_ALPHA, comps = 2;
    else if (fmt == 4)
        external = GL_RGBA, comps = 4;
    for (j = 0; j < 128; j++)
        for (i = 0; i < 128; i++) {
            /* glyph g at cell (i / 8, j / 16): strokes from bits of a hash of g */
            int g = (j / 16) * 16 + i / 8, x = i % 8, y = j % 16;
            unsigned h = (unsigned)g * 2654435761u;
            int on = x > 0 && x < 7 && y > 1 && y < 14 &&
                     ((h >> ((x + 3 * (y / 3)) & 31)) & 1);
            unsigned char v = (unsigned char)(on ? 255 : (x + y) % 5 == 0 ? 60 : 0);
            for (c = 0; c < comps; c++)
                texels[comps * (j * 128 + i) + c] = c == 3 || comps == 2 && c == 1
                                                        ? (unsigned char)(on ? 255 : v / 2)
                                                        : v;
        }
    ortho();
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glTexImage2D(GL_TEXTURE_2D, 0, text_formats[fmt], 128, 128, 0, external,
                 GL_UNSIGNED_BYTE, texels);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
}

static void text_frame(void)
{
    int k;
    glClear(GL_COLOR_BUFFER_BIT);
    smooth_quad(1, 1);
    glEnable(GL_BLEND);
    glColor4f(0, 0, 0, 0.5f);
    glRectf(8, (GLfloat)H - 8 - 3 * 36, 8 + 40 / 3 * 24 + 16, (GLfloat)H - 8);
    glEnable(GL_TEXTURE_2D);
    glColor4f(1, 1, 0.3f, 1);
    for (k = 0; k < 40; k++) {
        /* 40 glyphs in three lines, 1.5x magnified (24x36 pixels a cell, 12x24 texels) */
        int g = 33 + (k * 37) % 90, col = k % 14, row = k / 14;
        double s0 = (g % 16) / 16.0, t0 = (g / 16) / 8.0, s1 = s0 + 1 / 16.0, t1 = t0 + 1 / 8.0;
        double x0 = 16 + col * 24.0, y1 = H - 16 - row * 36.0, x1 = x0 + 24, y0 = y1 - 36;
        glBegin(GL_QUADS);
        glTexCoord2d(s0, t1);
        glVertex2d(x0, y0);
        glTexCoord2d(s1, t1);
        glVertex2d(x1, y0);
        glTexCoord2d(s1, t0);
        glVertex2d(x1, y1);
        glTexCoord2d(s0, t0);
        glVertex2d(x0, y1);
        glEnd();
    }
    glDisable(GL_TEXTURE_2D);
    glDisable(GL_BLEND);
}

/* ===================================================================================
 * The texturing scenes (issue 15): one a texturing state, written as the texture-mapping
 * lecture's applications use them (bump, environment and shadow mapping, displacement,
 * volumes, multitexture, wrap modes, mipmapped floors, text). Steady frames: every frame
 * draws the same picture. Scene names start with tx_ in src/tools/bench.rs.
 * =================================================================================== */

/* Upload an s x s image of `comps` bytes a texel with every mipmap level when mip (each
 * level the rounded 2x2 box of the one before, as texture_halve), else level 0 only. */
static void upload_levels(GLenum target, GLenum internal, GLenum format, int comps, int sw,
                          int sh, const unsigned char *texels, int mip)
{
    unsigned char *a = malloc((size_t)sw * sh * comps), *b = malloc((size_t)sw * sh * comps);
    int level = 0, i, j, c;
    memcpy(a, texels, (size_t)sw * sh * comps);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    for (;;) {
        unsigned char *t;
        int hw = sw > 1 ? sw / 2 : 1, hh = sh > 1 ? sh / 2 : 1;
        glTexImage2D(target, level, internal, sw, sh, 0, format, GL_UNSIGNED_BYTE, a);
        if (!mip || (sw == 1 && sh == 1))
            break;
        for (j = 0; j < hh; j++)
            for (i = 0; i < hw; i++)
                for (c = 0; c < comps; c++) {
                    int x0 = 2 * i % sw, x1 = (2 * i + 1) % sw, y0 = 2 * j % sh,
                        y1 = (2 * j + 1) % sh;
                    int sum = a[comps * ((size_t)y0 * sw + x0) + c] +
                              a[comps * ((size_t)y0 * sw + x1) + c] +
                              a[comps * ((size_t)y1 * sw + x0) + c] +
                              a[comps * ((size_t)y1 * sw + x1) + c];
                    b[comps * ((size_t)j * hw + i) + c] = (unsigned char)((sum + 2) >> 2);
                }
        t = a, a = b, b = t;
        sw = hw, sh = hh;
        level++;
    }
    free(a);
    free(b);
}

static GLuint new_texture(GLenum target, GLenum wrap, GLenum mag, GLenum min)
{
    GLuint tex;
    glGenTextures(1, &tex);
    glBindTexture(target, tex);
    glTexParameteri(target, GL_TEXTURE_WRAP_S, wrap);
    glTexParameteri(target, GL_TEXTURE_WRAP_T, wrap);
    glTexParameteri(target, GL_TEXTURE_WRAP_R, wrap);
    glTexParameteri(target, GL_TEXTURE_MAG_FILTER, mag);
    glTexParameteri(target, GL_TEXTURE_MIN_FILTER, min);
    return tex;
}

/* Bricks, s x s RGB: 4 courses of 2 bricks, mortar lines, a speckle. */
static void bricks(unsigned char *rgb, int s)
{
    int i, j, bh = s / 4, bw = s / 2;
    for (j = 0; j < s; j++)
        for (i = 0; i < s; i++) {
            unsigned char *p = rgb + 3 * ((size_t)j * s + i);
            int row = j / bh, x = (i + (row & 1) * bw / 2) % bw, y = j % bh;
            int mortar = x < s / 64 + 1 || y < s / 64 + 1;
            int n = (i * 37 + j * 91 + (i * j) % 17) % 23;
            if (mortar)
                p[0] = (unsigned char)(170 + n), p[1] = (unsigned char)(165 + n),
                p[2] = (unsigned char)(150 + n);
            else
                p[0] = (unsigned char)(150 + 2 * n + 8 * (row % 3)),
                p[1] = (unsigned char)(60 + n), p[2] = (unsigned char)(40 + n);
        }
}

static void perspective_view(double fovy, double zn, double zf)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(fovy, (double)W / H, zn, zf);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

static void one_light(const GLfloat *pos, GLfloat amb)
{
    const GLfloat white[] = {1, 1, 1, 1}, spec[] = {0.5f, 0.5f, 0.5f, 1};
    const GLfloat ambient[] = {amb, amb, amb, 1};
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
    glLightfv(GL_LIGHT0, GL_SPECULAR, white);
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, white);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, spec);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 32);
    glEnable(GL_NORMALIZE);
    glEnable(GL_DEPTH_TEST);
}

/* A torus about the z axis (ring radius R, tube r) with normals, as quad strips. */
static void torus(double R, double r, int rings, int sides)
{
    int i, j, k;
    for (i = 0; i < rings; i++) {
        glBegin(GL_QUAD_STRIP);
        for (j = 0; j <= sides; j++)
            for (k = 1; k >= 0; k--) {
                double u = 2 * M_PI * (i + k) / rings, v = 2 * M_PI * j / sides;
                glNormal3d(cos(v) * cos(u), cos(v) * sin(u), sin(v));
                glVertex3d((R + r * cos(v)) * cos(u), (R + r * cos(v)) * sin(u), r * sin(v));
            }
        glEnd();
    }
}

/* --- tx_dot3: DOT3 bump mapping with GL_COMBINE ------------------------------------
 * A brick wall facing the viewer (orthographic), a 16 x 12 grid of quads. Unit 0: a
 * 256^2 normal map (tangent-space normals, n/2 + 1/2 in RGB), COMBINE_RGB DOT3_RGB of the
 * texture and the primary colour, which carries the per-vertex light vector towards a
 * point light in front of the wall (the classic DOT3 setup). Unit 1: the bricks,
 * MODULATE. PARAM layers a frame. */
static void dot3_setup(void)
{
    int s = 256, i, j;
    unsigned char *nm = malloc((size_t)s * s * 3), *rgb = malloc((size_t)s * s * 3);
    for (j = 0; j < s; j++)
        for (i = 0; i < s; i++) {
            /* height: rounded bricks (as the base texture's courses) and a ripple */
            int bh = s / 4, bw = s / 2, row = j / bh, x = (i + (row & 1) * bw / 2) % bw;
            double dx = sin(M_PI * x / bw) , dy = sin(M_PI * (j % bh) / bh);
            double gx = M_PI / bw * cos(M_PI * x / bw) * dy * 6 + 0.3 * cos(i * 0.4);
            double gy = M_PI / bh * cos(M_PI * (j % bh) / bh) * dx * 6 + 0.3 * sin(j * 0.3);
            double l = sqrt(gx * gx + gy * gy + 1);
            unsigned char *p = nm + 3 * ((size_t)j * s + i);
            p[0] = (unsigned char)(127.5 + 127 * (-gx / l));
            p[1] = (unsigned char)(127.5 + 127 * (-gy / l));
            p[2] = (unsigned char)(127.5 + 127 * (1 / l));
        }
    bricks(rgb, s);
    ortho();
    glActiveTexture(GL_TEXTURE0);
    new_texture(GL_TEXTURE_2D, GL_REPEAT, GL_LINEAR, GL_LINEAR_MIPMAP_LINEAR);
    upload_levels(GL_TEXTURE_2D, GL_RGB8, GL_RGB, 3, s, s, nm, 1);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE);
    glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_DOT3_RGB);
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_RGB, GL_TEXTURE);
    glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND0_RGB, GL_SRC_COLOR);
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE1_RGB, GL_PRIMARY_COLOR);
    glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND1_RGB, GL_SRC_COLOR);
    glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, GL_REPLACE);
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_ALPHA, GL_PRIMARY_COLOR);
    glEnable(GL_TEXTURE_2D);
    glActiveTexture(GL_TEXTURE1);
    new_texture(GL_TEXTURE_2D, GL_REPEAT, GL_LINEAR, GL_LINEAR_MIPMAP_LINEAR);
    upload_levels(GL_TEXTURE_2D, GL_RGB8, GL_RGB, 3, s, s, rgb, 1);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glEnable(GL_TEXTURE_2D);
    glActiveTexture(GL_TEXTURE0);
    free(nm);
    free(rgb);
}

static void dot3_vertex(double x, double y)
{
    /* the light at (0.3 W, 0.65 H, 0.4 W) above the wall, in window units */
    double lx = 0.3 * W - x, ly = 0.65 * H - y, lz = 0.4 * W;
    double l = sqrt(lx * lx + ly * ly + lz * lz);
    double s = x / W * 4, t = y / W * 4; /* 4 texture repeats across the width */
    glColor3d(0.5 + 0.5 * lx / l, 0.5 + 0.5 * ly / l, 0.5 + 0.5 * lz / l);
    glMultiTexCoord2d(GL_TEXTURE0, s, t);
    glMultiTexCoord2d(GL_TEXTURE1, s, t);
    glVertex2d(x, y);
}

static void dot3_frame(void)
{
    int i, j, k, gx = 16, gy = 12;
    for (k = 0; k < layers; k++) {
        glBegin(GL_QUADS);
        for (j = 0; j < gy; j++)
            for (i = 0; i < gx; i++) {
                double x0 = (double)W * i / gx, x1 = (double)W * (i + 1) / gx;
                double y0 = (double)H * j / gy, y1 = (double)H * (j + 1) / gy;
                dot3_vertex(x0, y0);
                dot3_vertex(x1, y0);
                dot3_vertex(x1, y1);
                dot3_vertex(x0, y1);
            }
        glEnd();
    }
}

/* --- tx_cubemap: cube-map environment mapping --------------------------------------
 * A lit sphere (gluSphere, 96 x 64) inside a lit torus, both GL_REFLECTION_MAP on S, T, R
 * into a 6 x 256^2 cube map of a sky over a checkered ground, LINEAR, MODULATE with the
 * lighting. */
static GLuint cube_list;

static void cube_face_dir(int f, double u, double v, double d[3])
{
    switch (f) {
    case 0: d[0] = 1, d[1] = -v, d[2] = -u; break;
    case 1: d[0] = -1, d[1] = -v, d[2] = u; break;
    case 2: d[0] = u, d[1] = 1, d[2] = v; break;
    case 3: d[0] = u, d[1] = -1, d[2] = -v; break;
    case 4: d[0] = u, d[1] = -v, d[2] = 1; break;
    default: d[0] = -u, d[1] = -v, d[2] = -1; break;
    }
}

static void cubemap_setup(void)
{
    int s = 256, f, i, j;
    unsigned char *img = malloc((size_t)s * s * 3);
    GLUquadric *q = gluNewQuadric();
    const GLfloat light[] = {0.4f, -0.6f, 1.0f, 0.0f};
    new_texture(GL_TEXTURE_CUBE_MAP, GL_CLAMP_TO_EDGE, GL_LINEAR, GL_LINEAR);
    for (f = 0; f < 6; f++) {
        for (j = 0; j < s; j++)
            for (i = 0; i < s; i++) {
                double d[3], l, c[3];
                unsigned char *p = img + 3 * ((size_t)j * s + i);
                cube_face_dir(f, 2 * (i + 0.5) / s - 1, 2 * (j + 0.5) / s - 1, d);
                l = sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
                d[0] /= l, d[1] /= l, d[2] /= l;
                if (d[2] > 0) {
                    double sun = pow(fmax(0, d[0] * 0.5 + d[1] * 0.3 + d[2] * 0.81), 40);
                    c[0] = 0.75 - 0.6 * d[2] + sun, c[1] = 0.8 - 0.45 * d[2] + sun;
                    c[2] = 0.95 - 0.1 * d[2] + sun;
                } else {
                    int cx = (int)floor(d[0] / -d[2] * 2 + 100), cy = (int)floor(d[1] / -d[2] * 2 + 100);
                    double k = ((cx ^ cy) & 1) ? 0.55 : 0.25, fade = fmin(1, -d[2] * 4);
                    c[0] = (0.7 * k + 0.1) * fade + 0.6 * (1 - fade);
                    c[1] = (0.6 * k + 0.1) * fade + 0.6 * (1 - fade);
                    c[2] = (0.4 * k + 0.1) * fade + 0.65 * (1 - fade);
                }
                p[0] = (unsigned char)(255 * fmin(1, c[0]));
                p[1] = (unsigned char)(255 * fmin(1, c[1]));
                p[2] = (unsigned char)(255 * fmin(1, c[2]));
            }
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
        glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + f, 0, GL_RGB8, s, s, 0, GL_RGB,
                     GL_UNSIGNED_BYTE, img);
    }
    free(img);
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_REFLECTION_MAP);
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_REFLECTION_MAP);
    glTexGeni(GL_R, GL_TEXTURE_GEN_MODE, GL_REFLECTION_MAP);
    glEnable(GL_TEXTURE_GEN_S);
    glEnable(GL_TEXTURE_GEN_T);
    glEnable(GL_TEXTURE_GEN_R);
    glEnable(GL_TEXTURE_CUBE_MAP);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    perspective_view(40, 1, 20);
    gluLookAt(0, -4.6, 2.2, 0, 0, 0, 0, 0, 1);
    one_light(light, 0.35f);
    gluQuadricNormals(q, GLU_SMOOTH);
    cube_list = glGenLists(1);
    glNewList(cube_list, GL_COMPILE);
    gluSphere(q, 1.1, 96, 64);
    torus(1.75, 0.32, 64, 24);
    glEndList();
    gluDeleteQuadric(q);
}

/* --- tx_shadow: shadow mapping with a depth texture and R-to-texture compare ---------
 * A ground plane, a torus and three spheres under a point light. Each frame: the depth
 * pass from the light into a 512^2 corner of the depth buffer (colour writes off,
 * polygon offset), glCopyTexSubImage2D into a DEPTH_COMPONENT24 texture, then the eye
 * pass: lit, eye-linear texgen on S, T, R, Q (planes set under the camera's view, so the
 * coordinates are world positions), the light's bias x projection x view on the texture
 * matrix, COMPARE_R_TO_TEXTURE with LEQUAL, LINEAR, DEPTH_TEXTURE_MODE LUMINANCE,
 * MODULATE. */
#define SHADOW_SIZE 512
static GLuint shadow_tex, shadow_list;
static const GLfloat shadow_light[4] = {3.0f, -2.0f, 6.0f, 1.0f};

static void shadow_setup(void)
{
    GLUquadric *q = gluNewQuadric();
    int k;
    shadow_tex = new_texture(GL_TEXTURE_2D, GL_CLAMP_TO_EDGE, GL_LINEAR, GL_LINEAR);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT24, SHADOW_SIZE, SHADOW_SIZE, 0,
                 GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, NULL);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_R_TO_TEXTURE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
    glTexParameteri(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, GL_LUMINANCE);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    gluQuadricNormals(q, GLU_SMOOTH);
    shadow_list = glGenLists(1);
    glNewList(shadow_list, GL_COMPILE);
    glNormal3f(0, 0, 1);
    glBegin(GL_QUADS);
    glVertex3f(-5, -5, 0);
    glVertex3f(5, -5, 0);
    glVertex3f(5, 5, 0);
    glVertex3f(-5, 5, 0);
    glEnd();
    glPushMatrix();
    glTranslatef(0, 0, 0.9f);
    glRotatef(30, 1, 0, 0);
    torus(1.0, 0.3, 48, 20);
    glPopMatrix();
    for (k = 0; k < 3; k++) {
        glPushMatrix();
        glTranslated(2.2 * cos(2 * M_PI * k / 3 + 0.4), 2.2 * sin(2 * M_PI * k / 3 + 0.4),
                     0.5);
        gluSphere(q, 0.5, 32, 24);
        glPopMatrix();
    }
    glEndList();
    gluDeleteQuadric(q);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_NORMALIZE);
}

static void shadow_light_view(void)
{
    gluPerspective(60, 1, 3, 14);
    gluLookAt(shadow_light[0], shadow_light[1], shadow_light[2], 0, 0, 0.5, 0, 0, 1);
}

static void shadow_frame(void)
{
    static const GLfloat sx[] = {1, 0, 0, 0}, sy[] = {0, 1, 0, 0}, sz[] = {0, 0, 1, 0},
                         sw[] = {0, 0, 0, 1};
    /* the light's pass */
    glViewport(0, 0, SHADOW_SIZE, SHADOW_SIZE);
    glClear(GL_DEPTH_BUFFER_BIT);
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glDisable(GL_LIGHTING);
    glDisable(GL_TEXTURE_2D);
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(2, 4);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    shadow_light_view();
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glCallList(shadow_list);
    glBindTexture(GL_TEXTURE_2D, shadow_tex);
    glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 0, 0, SHADOW_SIZE, SHADOW_SIZE);
    glDisable(GL_POLYGON_OFFSET_FILL);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    /* the eye's pass */
    glViewport(0, 0, W, H);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45, (double)W / H, 1, 30);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(-1.5, -7.5, 5.0, 0, 0, 0.5, 0, 0, 1);
    one_light(shadow_light, 0.2f);
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);
    glTexGeni(GL_R, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);
    glTexGeni(GL_Q, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);
    glTexGenfv(GL_S, GL_EYE_PLANE, sx);
    glTexGenfv(GL_T, GL_EYE_PLANE, sy);
    glTexGenfv(GL_R, GL_EYE_PLANE, sz);
    glTexGenfv(GL_Q, GL_EYE_PLANE, sw);
    glEnable(GL_TEXTURE_GEN_S);
    glEnable(GL_TEXTURE_GEN_T);
    glEnable(GL_TEXTURE_GEN_R);
    glEnable(GL_TEXTURE_GEN_Q);
    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    glTranslatef(0.5f, 0.5f, 0.5f);
    glScalef(0.5f, 0.5f, 0.5f);
    shadow_light_view();
    glMatrixMode(GL_MODELVIEW);
    glEnable(GL_TEXTURE_2D);
    glCallList(shadow_list);
    glDisable(GL_TEXTURE_GEN_S);
    glDisable(GL_TEXTURE_GEN_T);
    glDisable(GL_TEXTURE_GEN_R);
    glDisable(GL_TEXTURE_GEN_Q);
    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
}

/* --- tx_volume: direct volume rendering with 3D-texture slices ----------------------
 * A 128^3 RGBA volume (three soft blobs in a faint shell, classified into colour and
 * opacity), LINEAR, CLAMP_TO_EDGE; PARAM view-aligned slices back to front, blended
 * SRC_ALPHA / ONE_MINUS_SRC_ALPHA, the texture matrix scaling the volume to the view and
 * turning it. */
#define VOL 128

static void volume_setup(void)
{
    unsigned char *v = malloc((size_t)VOL * VOL * VOL * 4);
    static const double blob[3][4] = {
        {0.35, 0.4, 0.45, 0.14}, {0.65, 0.55, 0.4, 0.18}, {0.5, 0.6, 0.68, 0.11}};
    int i, j, k, b;
    for (k = 0; k < VOL; k++)
        for (j = 0; j < VOL; j++)
            for (i = 0; i < VOL; i++) {
                double x = (i + 0.5) / VOL, y = (j + 0.5) / VOL, z = (k + 0.5) / VOL, d = 0;
                double r = sqrt((x - 0.5) * (x - 0.5) + (y - 0.5) * (y - 0.5) +
                                (z - 0.5) * (z - 0.5));
                unsigned char *p = v + 4 * (((size_t)k * VOL + j) * VOL + i);
                for (b = 0; b < 3; b++) {
                    double dx = x - blob[b][0], dy = y - blob[b][1], dz = z - blob[b][2];
                    d += exp(-(dx * dx + dy * dy + dz * dz) / (blob[b][3] * blob[b][3]));
                }
                d += 0.35 * exp(-(r - 0.42) * (r - 0.42) / 0.0008);
                if (r > 0.48)
                    d = 0;
                d = fmin(1, d);
                p[0] = (unsigned char)(255 * fmin(1, 0.3 + 0.9 * d));
                p[1] = (unsigned char)(255 * fmin(1, 1.2 * d * d));
                p[2] = (unsigned char)(255 * (0.8 - 0.6 * d));
                p[3] = (unsigned char)(255 * 0.09 * d);
            }
    new_texture(GL_TEXTURE_3D, GL_CLAMP_TO_EDGE, GL_LINEAR, GL_LINEAR);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA8, VOL, VOL, VOL, 0, GL_RGBA, GL_UNSIGNED_BYTE, v);
    free(v);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_3D);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-0.9, 0.9, -0.9, 0.9, -2, 2);
    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    glTranslatef(0.5f, 0.5f, 0.5f);
    glScalef(0.6f, 0.6f, 0.6f); /* the data (a ball of radius 0.48) fills the view */
    glRotatef(35, 0.4f, 1, 0.2f);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

static void volume_frame(void)
{
    int k;
    const double e = 0.87; /* the slices: the view, and the ball of data in depth */
    glClearColor(0.05f, 0.05f, 0.1f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_QUADS);
    for (k = 0; k < layers; k++) {
        double z = -e + 2 * e * (k + 0.5) / layers; /* far to near */
        glTexCoord3d(-e, -e, z);
        glVertex3d(-e, -e, z);
        glTexCoord3d(e, -e, z);
        glVertex3d(e, -e, z);
        glTexCoord3d(e, e, z);
        glVertex3d(e, e, z);
        glTexCoord3d(-e, e, z);
        glVertex3d(-e, e, z);
    }
    glEnd();
}

/* --- tx_wrap_*: CLAMP, CLAMP_TO_BORDER, MIRRORED_REPEAT (PARAM 0, 1, 2) ------------
 * The test texture at 64^2 (texture_level0), LINEAR, a border colour, on a screen-filling
 * quad with s from -1.487 to 2.513 and t from -1.243 to 1.757 (4x magnified; the offsets
 * keep samples off texel centres and off rounding ties), REPLACE. */
static const GLenum wrap_modes[3] = {GL_CLAMP, GL_CLAMP_TO_BORDER, GL_MIRRORED_REPEAT};

static void wrap_setup(int m)
{
    /* off the 8-bit grid, so that half border, half texel never ties */
    static const GLfloat border[] = {0.81f, 0.21f, 0.61f, 1};
    unsigned char *rgb = malloc(64 * 64 * 3);
    if (m < 0 || m > 2) {
        fprintf(stderr, "bench: wrap mode %d is not 0..2\n", m);
        exit(2);
    }
    texture_level0(rgb, 64);
    ortho();
    new_texture(GL_TEXTURE_2D, wrap_modes[m], GL_LINEAR, GL_LINEAR);
    glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, border);
    upload_levels(GL_TEXTURE_2D, GL_RGB8, GL_RGB, 3, 64, 64, rgb, 0);
    free(rgb);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_2D);
}

/* --- tx_multitex: a room, base texture x lightmap ----------------------------------
 * Inside an 8 x 8 x 3 room: floor, ceiling and four walls, unit 0 the bricks (256^2,
 * LINEAR_MIPMAP_LINEAR, REPEAT, one repeat a metre), unit 1 a 64^2 RGB lightmap (two
 * warm pools of light, LINEAR, CLAMP_TO_EDGE) over each surface, both MODULATE. */
static GLuint room_list;

static void room_quad(const double o[3], const double u[3], const double v[3], double su,
                      double sv)
{
    int i, j, n = 4;
    glBegin(GL_QUADS);
    for (j = 0; j < n; j++)
        for (i = 0; i < n; i++) {
            int c;
            for (c = 0; c < 4; c++) {
                double a = (double)(i + (c == 1 || c == 2)) / n,
                       b = (double)(j + (c >= 2)) / n;
                glMultiTexCoord2d(GL_TEXTURE0, a * su, b * sv);
                glMultiTexCoord2d(GL_TEXTURE1, a, b);
                glVertex3d(o[0] + a * u[0] + b * v[0], o[1] + a * u[1] + b * v[1],
                           o[2] + a * u[2] + b * v[2]);
            }
        }
    glEnd();
}

static void multitex_setup(void)
{
    int s = 256, i, j;
    unsigned char *rgb = malloc((size_t)s * s * 3), lm[64 * 64 * 3];
    static const double surf[6][3][3] = {
        {{-4, -4, -1.5}, {8, 0, 0}, {0, 8, 0}}, /* floor */
        {{-4, 4, 1.5}, {8, 0, 0}, {0, -8, 0}},  /* ceiling */
        {{-4, 4, -1.5}, {8, 0, 0}, {0, 0, 3}},  /* far wall */
        {{-4, -4, -1.5}, {0, 8, 0}, {0, 0, 3}}, /* left */
        {{4, 4, -1.5}, {0, -8, 0}, {0, 0, 3}},  /* right */
        {{4, -4, -1.5}, {-8, 0, 0}, {0, 0, 3}}, /* behind */
    };
    for (j = 0; j < 64; j++)
        for (i = 0; i < 64; i++) {
            double x = (i + 0.5) / 64, y = (j + 0.5) / 64;
            double a = exp(-((x - 0.3) * (x - 0.3) + (y - 0.6) * (y - 0.6)) / 0.03);
            double b = exp(-((x - 0.75) * (x - 0.75) + (y - 0.35) * (y - 0.35)) / 0.05);
            double l = 0.18 + 0.9 * a + 0.7 * b;
            lm[3 * (j * 64 + i)] = (unsigned char)(255 * fmin(1, l));
            lm[3 * (j * 64 + i) + 1] = (unsigned char)(255 * fmin(1, 0.9 * l));
            lm[3 * (j * 64 + i) + 2] = (unsigned char)(255 * fmin(1, 0.7 * l + 0.05));
        }
    bricks(rgb, s);
    glActiveTexture(GL_TEXTURE0);
    new_texture(GL_TEXTURE_2D, GL_REPEAT, GL_LINEAR, GL_LINEAR_MIPMAP_LINEAR);
    upload_levels(GL_TEXTURE_2D, GL_RGB8, GL_RGB, 3, s, s, rgb, 1);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glEnable(GL_TEXTURE_2D);
    glActiveTexture(GL_TEXTURE1);
    new_texture(GL_TEXTURE_2D, GL_CLAMP_TO_EDGE, GL_LINEAR, GL_LINEAR);
    upload_levels(GL_TEXTURE_2D, GL_RGB8, GL_RGB, 3, 64, 64, lm, 0);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glEnable(GL_TEXTURE_2D);
    glActiveTexture(GL_TEXTURE0);
    free(rgb);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_CULL_FACE);
    perspective_view(75, 0.1, 20);
    gluLookAt(-0.6, -3.2, 0.1, 0.5, 4, -0.3, 0, 0, 1);
    room_list = glGenLists(1);
    glNewList(room_list, GL_COMPILE);
    glColor3f(1, 1, 1);
    for (i = 0; i < 6; i++) {
        double len_u = sqrt(surf[i][1][0] * surf[i][1][0] + surf[i][1][1] * surf[i][1][1] +
                            surf[i][1][2] * surf[i][1][2]);
        double len_v = sqrt(surf[i][2][0] * surf[i][2][0] + surf[i][2][1] * surf[i][2][1] +
                            surf[i][2][2] * surf[i][2][2]);
        room_quad(surf[i][0], surf[i][1], surf[i][2], len_u, len_v);
    }
    glEndList();
}

/* --- tx_tris_200k: about 200k small lit, textured triangles ------------------------
 * tris' height field with texture coordinates, the test texture (256^2,
 * LINEAR_MIPMAP_LINEAR) MODULATE with the lighting, from vertex arrays. */
static GLfloat *tri_tc;

static void tris_tex_setup(int n)
{
    int g = (int)sqrt(n / 2.0), i, j;
    tris_setup(n);
    if (g < 2)
        g = 2;
    tri_tc = malloc(sizeof(GLfloat) * 2 * (g + 1) * (g + 1));
    for (j = 0; j <= g; j++)
        for (i = 0; i <= g; i++) {
            tri_tc[2 * (j * (g + 1) + i)] = (GLfloat)(3.0 * i / g);
            tri_tc[2 * (j * (g + 1) + i) + 1] = (GLfloat)(3.0 * j / g);
        }
    glEnableClientState(GL_TEXTURE_COORD_ARRAY);
    glTexCoordPointer(2, GL_FLOAT, 0, tri_tc);
    make_texture(256, 1);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
}

/* --- tx_floor: a game floor, trilinear mipmaps in perspective ----------------------
 * A 32 x 32 grid of quads, 100 m on a side, seen from eye height 1.7 m looking slightly
 * down (60 degrees): floor tiles (512^2, two repeats a... one repeat 2 m,
 * LINEAR_MIPMAP_LINEAR, REPEAT), MODULATE with vertex colours darkening into the
 * distance, depth tested; the sky is the clear colour. */
static GLuint floor_list;

static void floor_setup(void)
{
    int s = 512, i, j, n = 32;
    unsigned char *rgb = malloc((size_t)s * s * 3);
    for (j = 0; j < s; j++)
        for (i = 0; i < s; i++) {
            unsigned char *p = rgb + 3 * ((size_t)j * s + i);
            int tile = ((i / 128) + (j / 128)) & 1, grout = i % 128 < 4 || j % 128 < 4;
            int n2 = (i * 131 + j * 71 + ((i >> 2) * (j >> 2)) % 29) % 41;
            int v = grout ? 60 + n2 / 2 : (tile ? 180 : 120) + n2;
            p[0] = (unsigned char)v, p[1] = (unsigned char)(v * 9 / 10),
            p[2] = (unsigned char)(v * 7 / 10 + (tile ? 0 : 30));
        }
    new_texture(GL_TEXTURE_2D, GL_REPEAT, GL_LINEAR, GL_LINEAR_MIPMAP_LINEAR);
    upload_levels(GL_TEXTURE_2D, GL_RGB8, GL_RGB, 3, s, s, rgb, 1);
    free(rgb);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glEnable(GL_TEXTURE_2D);
    glEnable(GL_DEPTH_TEST);
    glClearColor(0.45f, 0.6f, 0.85f, 1);
    perspective_view(60, 0.1, 200);
    gluLookAt(0, -48, 1.7, 0, 0, -2, 0, 0, 1);
    floor_list = glGenLists(1);
    glNewList(floor_list, GL_COMPILE);
    glBegin(GL_QUADS);
    for (j = 0; j < n; j++)
        for (i = 0; i < n; i++) {
            int c;
            for (c = 0; c < 4; c++) {
                int a = i + (c == 1 || c == 2), b = j + (c >= 2);
                double x = -50 + 100.0 * a / n, y = -50 + 100.0 * b / n;
                double d = 1 - 0.6 * (y + 50) / 100;
                glColor3d(d, d, d * 0.95 + 0.05);
                glTexCoord2d(x / 2, y / 2);
                glVertex3d(x, y, 0);
            }
        }
    glEnd();
    glEndList();
}

/* --- tx_displace: a displacement-mapped mesh ---------------------------------------
 * A 256^2 LUMINANCE height map is made a texture, read back on the CPU with
 * glGetTexImage and turned into a 255^2-quad mesh (130k triangles: vertex heights from
 * the texels, normals from their differences), drawn lit from vertex arrays with a
 * 256^2 colour texture by height (LINEAR_MIPMAP_LINEAR) MODULATE. */
#define DISP 256
static GLfloat *disp_pos, *disp_nrm, *disp_tc;
static GLuint *disp_idx;
static int disp_count;

static void displace_setup(void)
{
    unsigned char *hm = malloc(DISP * DISP), *back = malloc(DISP * DISP),
                  *col = malloc(DISP * DISP * 3);
    const GLfloat light[] = {-0.5f, -0.3f, 0.8f, 0.0f};
    int i, j, k = 0;
    GLuint tex;
    for (j = 0; j < DISP; j++)
        for (i = 0; i < DISP; i++) {
            double x = (double)i / DISP, y = (double)j / DISP;
            double h = 0.5 + 0.22 * sin(6.3 * x + 1) * cos(5.1 * y) +
                       0.12 * sin(17 * x + 9 * y) + 0.05 * cos(41 * x - 29 * y);
            hm[j * DISP + i] = (unsigned char)(255 * fmin(1, fmax(0, h)));
        }
    tex = new_texture(GL_TEXTURE_2D, GL_REPEAT, GL_NEAREST, GL_NEAREST);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE8, DISP, DISP, 0, GL_LUMINANCE,
                 GL_UNSIGNED_BYTE, hm);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_LUMINANCE, GL_UNSIGNED_BYTE, back);
    glDeleteTextures(1, &tex);
    disp_pos = malloc(sizeof(GLfloat) * 3 * DISP * DISP);
    disp_nrm = malloc(sizeof(GLfloat) * 3 * DISP * DISP);
    disp_tc = malloc(sizeof(GLfloat) * 2 * DISP * DISP);
    disp_idx = malloc(sizeof(GLuint) * 6 * (DISP - 1) * (DISP - 1));
    for (j = 0; j < DISP; j++)
        for (i = 0; i < DISP; i++) {
            int n = j * DISP + i, il = i ? i - 1 : i, ir = i < DISP - 1 ? i + 1 : i,
                jd = j ? j - 1 : j, ju = j < DISP - 1 ? j + 1 : j;
            double hz = 0.6 / 255, step = 4.0 / (DISP - 1);
            double dx = (back[j * DISP + ir] - back[j * DISP + il]) * hz / ((ir - il) * step);
            double dy = (back[ju * DISP + i] - back[jd * DISP + i]) * hz / ((ju - jd) * step);
            int v = back[n];
            disp_pos[3 * n] = (GLfloat)(-2 + i * step);
            disp_pos[3 * n + 1] = (GLfloat)(-2 + j * step);
            disp_pos[3 * n + 2] = (GLfloat)(back[n] * hz);
            disp_nrm[3 * n] = (GLfloat)-dx, disp_nrm[3 * n + 1] = (GLfloat)-dy;
            disp_nrm[3 * n + 2] = 1;
            disp_tc[2 * n] = (GLfloat)i / (DISP - 1), disp_tc[2 * n + 1] = (GLfloat)j / (DISP - 1);
            /* colour by height: water, grass, rock, snow */
            col[3 * n] = (unsigned char)(v < 90 ? 40 : v < 150 ? 70 + v / 4 : v < 200 ? 130 : 240);
            col[3 * n + 1] = (unsigned char)(v < 90 ? 80 : v < 150 ? 110 + v / 3 : v < 200 ? 115 : 240);
            col[3 * n + 2] = (unsigned char)(v < 90 ? 160 : v < 150 ? 40 : v < 200 ? 100 : 250);
        }
    for (j = 0; j < DISP - 1; j++)
        for (i = 0; i < DISP - 1; i++) {
            GLuint a = j * DISP + i, b = a + 1, c = a + DISP, d = c + 1;
            disp_idx[k++] = a, disp_idx[k++] = b, disp_idx[k++] = d;
            disp_idx[k++] = a, disp_idx[k++] = d, disp_idx[k++] = c;
        }
    disp_count = k;
    new_texture(GL_TEXTURE_2D, GL_CLAMP_TO_EDGE, GL_LINEAR, GL_LINEAR_MIPMAP_LINEAR);
    upload_levels(GL_TEXTURE_2D, GL_RGB8, GL_RGB, 3, DISP, DISP, col, 1);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glEnable(GL_TEXTURE_2D);
    free(hm);
    free(back);
    free(col);
    perspective_view(45, 0.5, 20);
    gluLookAt(0, -4.4, 3.4, 0, 0, 0.1, 0, 0, 1);
    one_light(light, 0.25f);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glEnableClientState(GL_TEXTURE_COORD_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, disp_pos);
    glNormalPointer(GL_FLOAT, 0, disp_nrm);
    glTexCoordPointer(2, GL_FLOAT, 0, disp_tc);
}

/* --- tx_sphere: a lit, textured gluSphere --------------------------------------------
 * gluSphere (64 x 48, gluQuadricTexture) with a 512 x 256 planet texture (latitude bands
 * and continents, LINEAR_MIPMAP_LINEAR), MODULATE with the lighting. */
static GLuint sphere_list;

static void sphere_setup(void)
{
    int sw = 512, sh = 256, i, j;
    unsigned char *rgb = malloc((size_t)sw * sh * 3);
    const GLfloat light[] = {0.6f, -0.7f, 0.5f, 0.0f};
    GLUquadric *q = gluNewQuadric();
    for (j = 0; j < sh; j++)
        for (i = 0; i < sw; i++) {
            double lon = 2 * M_PI * i / sw, lat = M_PI * j / sh - M_PI / 2;
            double land = sin(3 * lon) * cos(2 * lat) + 0.6 * sin(7 * lon + 2 * lat) +
                          0.3 * cos(13 * lon - 5 * lat);
            unsigned char *p = rgb + 3 * ((size_t)j * sw + i);
            int ice = fabs(lat) > 1.25;
            if (ice)
                p[0] = 235, p[1] = 240, p[2] = 250;
            else if (land > 0.35)
                p[0] = (unsigned char)(90 + 60 * land), p[1] = (unsigned char)(120 + 30 * land),
                p[2] = 50;
            else
                p[0] = 20, p[1] = (unsigned char)(60 + 40 * (land + 1)), p[2] = 150;
        }
    new_texture(GL_TEXTURE_2D, GL_REPEAT, GL_LINEAR, GL_LINEAR_MIPMAP_LINEAR);
    upload_levels(GL_TEXTURE_2D, GL_RGB8, GL_RGB, 3, sw, sh, rgb, 1);
    free(rgb);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glEnable(GL_TEXTURE_2D);
    perspective_view(40, 1, 20);
    gluLookAt(0, -3.6, 0.8, 0, 0, 0, 0, 0, 1);
    one_light(light, 0.2f);
    gluQuadricNormals(q, GLU_SMOOTH);
    gluQuadricTexture(q, GL_TRUE);
    sphere_list = glGenLists(1);
    glNewList(sphere_list, GL_COMPILE);
    glPushMatrix();
    glRotatef(23, 0, 1, 0);
    gluSphere(q, 1.15, 64, 48);
    glPopMatrix();
    glEndList();
    gluDeleteQuadric(q);
}

/* --- tx_fill_luminance, tx_fill_intensity: 1024 x 768 bilinear fill ------------------
 * A screen-filling quad of a 256^2 one-channel texture (PARAM 0 LUMINANCE, 1 INTENSITY:
 * the red ramp of texture_level0 times its checker, in integers), 4x magnified, LINEAR,
 * REPEAT, MODULATE with a constant colour: the fps overlay's background, whole screen. */
static const GLfloat lum_colour[4] = {0.9f, 0.75f, 0.55f, 1};

static void lum_setup(int fmt)
{
    int s = 256, i, j;
    unsigned char *l = malloc((size_t)s * s);
    if (fmt < 0 || fmt > 1) {
        fprintf(stderr, "bench: fill format %d is not 0..1\n", fmt);
        exit(2);
    }
    for (j = 0; j < s; j++)
        for (i = 0; i < s; i++)
            l[j * s + i] = (unsigned char)((i * 255 / (s - 1)) *
                                               ((((i >> 3) ^ (j >> 3)) & 1) ? 220 : 90) / 255 +
                                           j % 7);
    ortho();
    new_texture(GL_TEXTURE_2D, GL_REPEAT, GL_LINEAR, GL_LINEAR);
    upload_levels(GL_TEXTURE_2D, fmt ? GL_INTENSITY8 : GL_LUMINANCE8,
                  GL_LUMINANCE, 1, s, s, l, 0);
    free(l);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glEnable(GL_TEXTURE_2D);
}

/* --- tx_text_alpha: a screen of GL_ALPHA text ----------------------------------------
 * A 256^2 ALPHA font (16 x 16 glyphs of 16 x 16 texels), 64 x 32 glyph quads of 16 x 24
 * pixels over a smooth background, one glBegin/glEnd a line, each line its own colour,
 * LINEAR, MODULATE, blended SRC_ALPHA / ONE_MINUS_SRC_ALPHA. */
static void text_alpha_setup(void)
{
    static unsigned char a[256 * 256];
    int i, j;
    for (j = 0; j < 256; j++)
        for (i = 0; i < 256; i++) {
            int g = (j / 16) * 16 + i / 16, x = i % 16, y = j % 16;
            unsigned h = (unsigned)g * 2654435761u;
            int on = x > 1 && x < 14 && y > 1 && y < 14 &&
                     ((h >> (((x / 2) + 3 * (y / 3)) & 31)) & 1);
            a[j * 256 + i] = (unsigned char)(on ? 255 : 0);
        }
    ortho();
    new_texture(GL_TEXTURE_2D, GL_CLAMP_TO_EDGE, GL_LINEAR, GL_LINEAR);
    upload_levels(GL_TEXTURE_2D, GL_ALPHA8, GL_ALPHA, 1, 256, 256, a, 0);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
}

static void text_alpha_frame(void)
{
    int row, col, rows = H / 24, cols = W / 16;
    glDisable(GL_TEXTURE_2D);
    glDisable(GL_BLEND);
    smooth_quad(2, 1);
    glEnable(GL_TEXTURE_2D);
    glEnable(GL_BLEND);
    for (row = 0; row < rows; row++) {
        glColor4f(0.6f + 0.4f * (row % 3 == 0), 0.6f + 0.4f * (row % 3 == 1),
                  0.6f + 0.4f * (row % 3 == 2), 1);
        glBegin(GL_QUADS);
        for (col = 0; col < cols; col++) {
            int g = (row * 31 + col * 7) % 256;
            double s0 = (g % 16) / 16.0, t0 = (g / 16) / 16.0, s1 = s0 + 1 / 16.0,
                   t1 = t0 + 1 / 16.0;
            double x0 = col * 16.0, y1 = H - row * 24.0, x1 = x0 + 16, y0 = y1 - 24;
            glTexCoord2d(s0, t1);
            glVertex2d(x0, y0);
            glTexCoord2d(s1, t1);
            glVertex2d(x1, y0);
            glTexCoord2d(s1, t0);
            glVertex2d(x1, y1);
            glTexCoord2d(s0, t0);
            glVertex2d(x0, y1);
        }
        glEnd();
    }
}

/* --- mj, mj_noshadow: MuJoCo's offscreen frame, call for call -----------------------
 * MuJoCo's classic renderer (mjr_render, then mjr_readPixels, as mujoco.Renderer.render
 * runs them with MUJOCO_GL=osmesa) drawing c_tests/mujoco_scene.py's scene from the
 * camera of scripts/mujoco_frames.py. The call stream was taken from apitrace dumps of
 * MuJoCo 4.2 on softgl (through its EGL; the OSMesa frame is the same) and on Mesa: the
 * path of a GL without ARB_clip_control (reverse depth by a z-flip in the projection,
 * GEQUAL, depth cleared to 0; polygon offset -16, -512), which is the one MuJoCo takes
 * on softgl. PARAM = shadow size * 10 + samples (offsamples, 0 to 9).
 *
 * Setup: the OSMesa buffer is GL_FLOAT RGBA (as mujoco.osmesa makes it); the offscreen
 * framebuffer object of RGBA8 + DEPTH24_STENCIL8 renderbuffers, multisampled when
 * samples > 0, then a single-sampled one to resolve into; the shadow framebuffer object
 * (a shadowsize^2 DEPTH24_STENCIL8 texture on unit 1 as its depth attachment, NEAREST,
 * COMPARE_REF_TO_TEXTURE with GEQUAL, INTENSITY, eye-linear texgen, draw and read
 * buffers NONE); the 256^2 RGB checker of the floor, LINEAR_MIPMAP_LINEAR, REPEAT,
 * glGenerateMipmap; display lists compiled from glBegin/glEnd the way MuJoCo builds its
 * built-in shapes at its default quality (28 slices, 16 stacks, 4 quads a box side):
 * the floor (a 3 x 3 plane: 30 x 30 quads of 0.2 and a ring of zero-width padding
 * quads, 1024 quads), the sphere (56 pole triangles and 392 quads), the capsule's open
 * cylinder (448 quads) and two half spheres (28 triangles + 196 quads each), the box
 * (96 quads).
 *
 * A frame (about 520 GL calls): OSMesaMakeCurrent; the lights and the fixed state
 * MuJoCo sets each frame; a scissored clear; the reflection (the floor marked in the
 * stencil with colour writes off, then the five bodies mirrored through z = 0 with a
 * clip plane, CW front faces, where the stencil is 1, coloured reflectance x rgba); the
 * regular pass (the floor blended ONE, ONE over the reflection, textured, the headlight
 * on; then the bodies); with shadows, the depth pass of all six geoms from the spot
 * light into the shadow framebuffer object (glDrawBuffer(GL_NONE), colour writes off,
 * culling off, flat, polygon offset, viewport inset by one texel) and the shadowed pass:
 * every geom again, lit by the spot light alone, blended ONE, ONE, alpha test GEQUAL
 * 0.99 on the shadow compare (unit 1, eye planes bias x light projection x light view);
 * without shadows the spot light lights the regular pass. Then the (empty) transparent
 * and label passes, the resolve glBlitFramebuffer when multisampled, and glReadPixels
 * of RGB bytes into the client's buffer, which ends the timed frame (no glFinish, as in
 * MuJoCo). Each geom's draw is MuJoCo's: emission, glColor4fv (colour material),
 * shininess, specular, push, translate, rotate by glMultMatrixf, scale, glCallList, pop;
 * the floor binds its texture around it. */
enum { MJ_PLANE, MJ_BOX, MJ_SPHERE, MJ_CAPSULE };
enum { MJ_NORMAL, MJ_REFLECT, MJ_SHADOWCAST, MJ_SHADOWMAP };

struct mj_geom {
    int type;
    GLfloat pos[3], size[3], rgba[4], shininess, specular;
    GLfloat mat[16]; /* the geom's frame, column-major, no translation */
};

#define MJ_ID {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}
static const struct mj_geom mj_geoms[6] = {
    {MJ_PLANE, {0, 0, 0}, {3, 3, 0.1f}, {1, 1, 1, 1}, 0.5f, 0.5f, MJ_ID},
    {MJ_BOX, {0, 0, 0.3f}, {0.3f, 0.3f, 0.3f}, {0.2f, 0.6f, 0.9f, 1}, 0.5f, 0.5f,
     {0.8660254f, 0.5f, 0, 0, -0.5f, 0.8660254f, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}},
    {MJ_BOX, {0.9f, 0.5f, 0.15f}, {0.15f, 0.25f, 0.15f}, {0.9f, 0.8f, 0.2f, 1}, 0.5f, 0.5f,
     MJ_ID},
    {MJ_SPHERE, {-0.8f, 0.3f, 0.35f}, {0.35f, 0.35f, 0.35f}, {0.8f, 0.3f, 0.2f, 1}, 0.6f,
     0.8f, MJ_ID},
    {MJ_SPHERE, {0.5f, -0.7f, 0.2f}, {0.2f, 0.2f, 0.2f}, {0.3f, 0.9f, 0.4f, 1}, 0.5f, 0.5f,
     MJ_ID},
    /* fromto (-0.6, -0.9, 0.12) (0, -1.2, 0.12), radius 0.12: half length 0.3354 */
    {MJ_CAPSULE, {-0.3f, -1.05f, 0.12f}, {0.12f, 0.12f, 0.3354102f}, {0.7f, 0.4f, 0.9f, 1},
     0.5f, 0.5f,
     {0.2f, 0.4f, 0.8944272f, 0, 0.4f, 0.8f, -0.4472136f, 0, -0.8944272f, 0.4472136f, 0, 0,
      0, 0, 0, 1}},
};
#define MJ_REFLECTANCE 0.2f /* the floor's */
#define MJ_EXTENT 2.3778719262151 /* the model's extent: near 0.01, far 50 of it */

static OSMesaContext osmesa_ctx;
static GLfloat *mj_buffer;     /* the OSMesa buffer, float RGBA */
static unsigned char *mj_rgb;  /* glReadPixels' destination, RGB bytes */
static int mj_shadows, mj_shadow_size, mj_samples;
static GLuint mj_off_fbo, mj_resolve_fbo, mj_shadow_fbo, mj_shadow_tex, mj_floor_tex;
static GLuint mj_plane_list, mj_sphere_list, mj_top_list, mj_bottom_list, mj_cyl_list,
    mj_box_list;
static GLfloat mj_cam_view[16], mj_cam_proj[16], mj_light_view[16];
static double mj_head[3]; /* the headlight's direction: towards the camera */
static const GLfloat mj_light_pos[4] = {1.5f, -1.5f, 3, 1};
static GLfloat mj_light_dir[3];

/* A look-at modelview (column-major) from eye along fwd (unit) with up. */
static void mj_look(const double eye[3], const double f[3], const double up[3], GLfloat *m)
{
    double r[3] = {f[1] * up[2] - f[2] * up[1], f[2] * up[0] - f[0] * up[2],
                   f[0] * up[1] - f[1] * up[0]};
    double l = sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]), u[3];
    int i;
    for (i = 0; i < 3; i++)
        r[i] /= l;
    u[0] = r[1] * f[2] - r[2] * f[1];
    u[1] = r[2] * f[0] - r[0] * f[2];
    u[2] = r[0] * f[1] - r[1] * f[0];
    for (i = 0; i < 3; i++) {
        m[4 * i] = (GLfloat)r[i];
        m[4 * i + 1] = (GLfloat)u[i];
        m[4 * i + 2] = (GLfloat)-f[i];
        m[4 * i + 3] = 0;
    }
    m[12] = (GLfloat) - (r[0] * eye[0] + r[1] * eye[1] + r[2] * eye[2]);
    m[13] = (GLfloat) - (u[0] * eye[0] + u[1] * eye[1] + u[2] * eye[2]);
    m[14] = (GLfloat)(f[0] * eye[0] + f[1] * eye[1] + f[2] * eye[2]);
    m[15] = 1;
}

/* c = a b, column-major 4 x 4. */
static void mj_mul(const GLfloat *a, const GLfloat *b, GLfloat *c)
{
    int i, j, k;
    for (i = 0; i < 4; i++)
        for (j = 0; j < 4; j++) {
            GLfloat s = 0;
            for (k = 0; k < 4; k++)
                s += a[4 * k + i] * b[4 * j + k];
            c[4 * j + i] = s;
        }
}

/* A vertex of the unit sphere centred at (0, 0, zc), at azimuth az and elevation el. */
static void mj_sphere_vertex(double az, double el, double zc)
{
    GLfloat n[3], p[3];
    n[0] = (GLfloat)(cos(az) * cos(el));
    n[1] = (GLfloat)(sin(az) * cos(el));
    n[2] = (GLfloat)sin(el);
    p[0] = n[0];
    p[1] = n[1];
    p[2] = n[2] + (GLfloat)zc;
    glTexCoord2f((GLfloat)(az / (2 * M_PI)), (GLfloat)(0.5 - el / M_PI));
    glNormal3fv(n);
    glVertex3fv(p);
}

#define MJ_SLICES 28
#define MJ_STACKS 16

/* The hemisphere towards pole sign (+1 up, -1 down) of the sphere centred at zc, rows
 * rows of elevation from the equator: the row at the pole as triangles (caps), the
 * others as quads; counter-clockwise seen from outside. */
static void mj_dome(int sign, int rows, double zc, int caps)
{
    int i, j, k;
    for (i = caps ? rows - 1 : 0; i < (caps ? rows : rows - 1); i++) {
        double e0 = sign * M_PI / 2 * i / rows, e1 = sign * M_PI / 2 * (i + 1) / rows;
        for (j = 0; j < MJ_SLICES; j++) {
            double a0 = 2 * M_PI * j / MJ_SLICES, a1 = 2 * M_PI * (j + 1) / MJ_SLICES;
            double az[4] = {a0, a1, a1, a0}, el[4] = {e0, e0, e1, e1};
            int n = caps ? 3 : 4;
            if (caps)
                az[2] = (a0 + a1) / 2;
            for (k = 0; k < n; k++) {
                int v = sign > 0 ? k : n - 1 - k;
                mj_sphere_vertex(az[v], el[v], zc);
            }
        }
    }
}

static void mj_shapes(void)
{
    int i, j, x, y;
    double g[33], half = 0.1, pad;
    int cells = (int)floor(3 / half);
    cells -= cells % 2;
    pad = 3 - cells * half;
    if (pad < 0)
        pad = 0;
    /* the floor: grid lines 0.2 apart, padded to the edges; u, v over [0, 1] */
    g[0] = -3;
    for (i = 1; i <= cells + 1; i++)
        g[i] = -3 + pad + (i - 1) * 2 * half;
    g[cells + 2] = 3;
    mj_plane_list = glGenLists(6);
    glNewList(mj_plane_list, GL_COMPILE);
    glBegin(GL_QUADS);
    glNormal3d(0, 0, 1);
    for (x = 0; x < cells + 2; x++)
        for (y = 0; y < cells + 2; y++) {
            static const int cx[4] = {0, 1, 1, 0}, cy[4] = {0, 0, 1, 1};
            for (i = 0; i < 4; i++) {
                double px = g[x + cx[i]], py = g[y + cy[i]];
                glTexCoord2d((px + 3) / 6, 1 - (py + 3) / 6);
                glVertex3d(px, py, 0);
            }
        }
    glEnd();
    glEndList();
    /* the sphere: both poles' triangles, then the quads */
    mj_sphere_list = mj_plane_list + 1;
    glNewList(mj_sphere_list, GL_COMPILE);
    glBegin(GL_TRIANGLES);
    mj_dome(-1, MJ_STACKS / 2, 0, 1);
    mj_dome(1, MJ_STACKS / 2, 0, 1);
    glEnd();
    glBegin(GL_QUADS);
    mj_dome(-1, MJ_STACKS / 2, 0, 0);
    mj_dome(1, MJ_STACKS / 2, 0, 0);
    glEnd();
    glEndList();
    /* the capsule's ends: half spheres centred at z = +1 and z = -1 */
    mj_top_list = mj_plane_list + 2;
    mj_bottom_list = mj_plane_list + 3;
    for (i = 0; i < 2; i++) {
        int s = i ? -1 : 1;
        glNewList(i ? mj_bottom_list : mj_top_list, GL_COMPILE);
        glBegin(GL_TRIANGLES);
        mj_dome(s, MJ_STACKS / 2, s, 1);
        glEnd();
        glBegin(GL_QUADS);
        mj_dome(s, MJ_STACKS / 2, s, 0);
        glEnd();
        glEndList();
    }
    /* the open cylinder, radius 1, z from -1 to 1 */
    mj_cyl_list = mj_plane_list + 4;
    glNewList(mj_cyl_list, GL_COMPILE);
    glBegin(GL_QUADS);
    for (i = 0; i < MJ_STACKS; i++)
        for (j = 0; j < MJ_SLICES; j++) {
            static const int da[4] = {0, 1, 1, 0}, dh[4] = {0, 0, 1, 1};
            int k;
            for (k = 0; k < 4; k++) {
                double az = 2 * M_PI * (j + da[k]) / MJ_SLICES;
                double h = 2.0 * (i + dh[k]) / MJ_STACKS - 1;
                GLfloat n[3] = {(GLfloat)cos(az), (GLfloat)sin(az), 0};
                GLfloat p[3] = {n[0], n[1], (GLfloat)h};
                glTexCoord2f((GLfloat)(j + da[k]) / MJ_SLICES, (GLfloat)((1 - h) / 2));
                glNormal3fv(n);
                glVertex3fv(p);
            }
        }
    glEnd();
    glEndList();
    /* the box: each of the six sides 4 x 4 quads, a glNormal3f before each */
    mj_box_list = mj_plane_list + 5;
    glNewList(mj_box_list, GL_COMPILE);
    glBegin(GL_QUADS);
    for (x = 0; x < 4; x++)
        for (y = 0; y < 4; y++) {
            int axis, s, k;
            for (axis = 2; axis >= 0; axis--)
                for (s = 1; s >= -1; s -= 2) {
                    /* (a, b) run over the side's other two axes in cyclic order, so
                     * that a x b is the outward normal on the + side */
                    int ia = (axis + 1) % 3, ib = (axis + 2) % 3;
                    GLfloat n[3] = {0, 0, 0};
                    n[axis] = (GLfloat)s;
                    glNormal3f(n[0], n[1], n[2]);
                    for (k = 0; k < 4; k++) {
                        static const int ca[4] = {0, 1, 1, 0}, cb[4] = {0, 0, 1, 1};
                        int v = s > 0 ? k : 3 - k;
                        GLfloat p[3];
                        p[axis] = (GLfloat)s;
                        p[ia] = 0.5f * (x + ca[v]) - 1;
                        p[ib] = 0.5f * (y + cb[v]) - 1;
                        glTexCoord2d((x + ca[v]) / 4.0, 1 - (y + cb[v]) / 4.0);
                        glVertex3f(p[0], p[1], p[2]);
                    }
                }
        }
    glEnd();
    glEndList();
}

/* The floor's texture: MuJoCo's builtin checker, 2 x 2 squares of rgb1 / rgb2 with a
 * one-texel edge mark, 256^2 RGB. */
static void mj_checker(unsigned char *rgb)
{
    int i, j;
    for (j = 0; j < 256; j++)
        for (i = 0; i < 256; i++) {
            unsigned char *p = rgb + 3 * (j * 256 + i);
            int edge = i == 0 || j == 0 || i == 255 || j == 255;
            int first = (i < 128) == (j < 128);
            p[0] = edge ? 25 : first ? 51 : 204;
            p[1] = edge ? 25 : first ? 76 : 204;
            p[2] = edge ? 25 : first ? 102 : 178;
        }
}

static GLuint mj_renderbuffer(int samples, GLenum format)
{
    GLuint rb;
    glGenRenderbuffers(1, &rb);
    glBindRenderbuffer(GL_RENDERBUFFER, rb);
    if (samples)
        glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, format, W, H);
    else
        glRenderbufferStorage(GL_RENDERBUFFER, format, W, H);
    return rb;
}

static void mj_framebuffer(GLuint *fbo, int samples)
{
    glGenFramebuffers(1, fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, *fbo);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER,
                              mj_renderbuffer(samples, GL_RGBA8));
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER,
                              mj_renderbuffer(samples, GL_DEPTH24_STENCIL8));
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
        fprintf(stderr, "bench: mj framebuffer incomplete\n");
        exit(1);
    }
}

static void mj_setup(int with_shadows, int param)
{
    static const GLfloat fog[4] = {0, 0, 0, 1}, sx[4] = {1, 0, 0, 0}, sy[4] = {0, 1, 0, 0};
    static const double lookat[3] = {0.0, -0.1, 0.3}, zaxis[3] = {0, 0, 1};
    double az = 120 * M_PI / 180, el = -28 * M_PI / 180;
    double f[3], eye[3], d[3], pos[3], up[3], l;
    GLint max_samples;
    unsigned char *rgb = malloc(256 * 256 * 3);
    int i;

    mj_shadows = with_shadows;
    mj_shadow_size = param / 10;
    mj_samples = param % 10;
    if (mj_shadow_size < 4) {
        fprintf(stderr, "bench: mj needs PARAM = shadow size * 10 + samples\n");
        exit(2);
    }
    /* the camera: lookat, distance 3.6, azimuth 120, elevation -28 */
    f[0] = cos(el) * cos(az);
    f[1] = cos(el) * sin(az);
    f[2] = sin(el);
    for (i = 0; i < 3; i++) {
        eye[i] = lookat[i] - 3.6 * f[i];
        mj_head[i] = -f[i];
    }
    mj_look(eye, f, zaxis, mj_cam_view);
    /* the spot light: from (1.5, -1.5, 3) along (-0.4, 0.4, -1), its up x cross d */
    l = sqrt(0.16 + 0.16 + 1);
    d[0] = -0.4 / l, d[1] = 0.4 / l, d[2] = -1 / l;
    for (i = 0; i < 3; i++) {
        mj_light_dir[i] = (GLfloat)d[i];
        pos[i] = mj_light_pos[i];
    }
    l = sqrt(d[1] * d[1] + d[2] * d[2]);
    up[0] = 0, up[1] = -d[2] / l, up[2] = d[1] / l;
    mj_look(pos, d, up, mj_light_view);

    /* mujoco.osmesa's context: a float RGBA buffer */
    mj_buffer = calloc((size_t)W * H * 4, sizeof(GLfloat));
    mj_rgb = malloc((size_t)W * H * 3);
    if (!mj_buffer || !mj_rgb || !OSMesaMakeCurrent(osmesa_ctx, mj_buffer, GL_FLOAT, W, H)) {
        fprintf(stderr, "bench: no float OSMesa buffer\n");
        exit(1);
    }
    /* mjr_makeContext */
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glFogi(GL_FOG_MODE, GL_LINEAR);
    glFogf(GL_FOG_START, (GLfloat)(3 * MJ_EXTENT));
    glFogf(GL_FOG_END, (GLfloat)(10 * MJ_EXTENT));
    glFogfv(GL_FOG_COLOR, fog);
    glFogi(GL_FOG_COORD_SRC, GL_FRAGMENT_DEPTH);
    glHint(GL_FOG_HINT, GL_NICEST);
    glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
    if (mj_samples > max_samples)
        mj_samples = max_samples;
    mj_framebuffer(&mj_off_fbo, mj_samples);
    if (mj_samples)
        mj_framebuffer(&mj_resolve_fbo, 0);
    /* the shadow map */
    glGenFramebuffers(1, &mj_shadow_fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, mj_shadow_fbo);
    glGenTextures(1, &mj_shadow_tex);
    glActiveTexture(GL_TEXTURE1);
    glEnable(GL_TEXTURE_2D);
    glBindTexture(GL_TEXTURE_2D, mj_shadow_tex);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH24_STENCIL8, mj_shadow_size, mj_shadow_size, 0,
                 GL_DEPTH_STENCIL, GL_UNSIGNED_INT_24_8, NULL);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_R_TO_TEXTURE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_GEQUAL);
    glTexParameteri(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, GL_INTENSITY);
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);
    glTexGeni(GL_R, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);
    glTexGeni(GL_Q, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, mj_shadow_tex,
                           0);
    glDrawBuffer(GL_NONE);
    glReadBuffer(GL_NONE);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
        fprintf(stderr, "bench: mj shadow framebuffer incomplete\n");
        exit(1);
    }
    glDisable(GL_TEXTURE_2D);
    /* the floor's texture */
    glGenTextures(1, &mj_floor_tex);
    glActiveTexture(GL_TEXTURE0);
    glEnable(GL_TEXTURE_2D);
    glBindTexture(GL_TEXTURE_2D, mj_floor_tex);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
    glTexGenfv(GL_S, GL_OBJECT_PLANE, sx);
    glTexGenfv(GL_T, GL_OBJECT_PLANE, sy);
    mj_checker(rgb);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 256, 256, 0, GL_RGB, GL_UNSIGNED_BYTE, rgb);
    glGenerateMipmap(GL_TEXTURE_2D);
    glDisable(GL_TEXTURE_2D);
    free(rgb);
    mj_shapes();
    /* mjr_setBuffer(mjFB_OFFSCREEN) */
    glBindFramebuffer(GL_FRAMEBUFFER, mj_off_fbo);
    glReadBuffer(GL_COLOR_ATTACHMENT0);
    glDrawBuffer(GL_COLOR_ATTACHMENT0);
}

/* The floor's texture on unit 0 (texrepeat 4 on the texture matrix), on and off. */
static void mj_floor_texture(int on)
{
    glActiveTexture(GL_TEXTURE0);
    if (on) {
        glEnable(GL_TEXTURE_2D);
        glBindTexture(GL_TEXTURE_2D, mj_floor_tex);
    } else {
        glDisable(GL_TEXTURE_2D);
    }
    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    if (on)
        glScalef(4, 4, 1);
    glMatrixMode(GL_MODELVIEW);
}

/* One geom as MuJoCo's renderGeom draws it in a pass. */
static void mj_draw(const struct mj_geom *g, int mode)
{
    static const GLfloat emission[4] = {0, 0, 0, 1};
    GLfloat rgba[4], spec[4];
    int textured = g->type == MJ_PLANE && mode != MJ_SHADOWCAST, i;
    if (textured)
        mj_floor_texture(1);
    if (g->type == MJ_SPHERE && mode != MJ_SHADOWCAST) {
        /* the sphere's texture state switched off (it has none) */
        glActiveTexture(GL_TEXTURE0);
        glDisable(GL_TEXTURE_CUBE_MAP);
        glDisable(GL_TEXTURE_GEN_S);
        glDisable(GL_TEXTURE_GEN_T);
        glDisable(GL_TEXTURE_GEN_R);
    }
    for (i = 0; i < 4; i++)
        rgba[i] = mode == MJ_REFLECT && i < 3 ? g->rgba[i] * MJ_REFLECTANCE : g->rgba[i];
    spec[0] = spec[1] = spec[2] = g->specular;
    spec[3] = 1;
    glMaterialfv(GL_FRONT_AND_BACK, GL_EMISSION, emission);
    glColor4fv(rgba);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, g->shininess * 128);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, spec);
    glPushMatrix();
    glTranslatef(g->pos[0], g->pos[1], g->pos[2]);
    glMultMatrixf(g->mat);
    switch (g->type) {
    case MJ_PLANE:
        glCallList(mj_plane_list);
        break;
    case MJ_BOX:
        glScalef(g->size[0], g->size[1], g->size[2]);
        glCallList(mj_box_list);
        break;
    case MJ_SPHERE:
        glScalef(g->size[0], g->size[1], g->size[2]);
        glCallList(mj_sphere_list);
        break;
    case MJ_CAPSULE: {
        /* the cylinder scaled to the half length, the ends to the radius */
        GLfloat r = g->size[0], h = g->size[2];
        glScalef(r, r, h);
        glCallList(mj_cyl_list);
        glScalef(1, 1, r / h);
        glTranslatef(0, 0, (h - r) / r);
        glCallList(mj_top_list);
        glTranslatef(0, 0, 2 * (r - h) / r);
        glCallList(mj_bottom_list);
        break;
    }
    }
    glPopMatrix();
    if (textured)
        mj_floor_texture(0);
}

/* glLightfv(POSITION) (and the spot's direction) under the current modelview. */
static void mj_place_lights(int enable_spot)
{
    GLfloat head[4] = {(GLfloat)mj_head[0], (GLfloat)mj_head[1], (GLfloat)mj_head[2], 0};
    glLightfv(GL_LIGHT0, GL_POSITION, head);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT1, GL_SPOT_DIRECTION, mj_light_dir);
    glLightfv(GL_LIGHT1, GL_POSITION, mj_light_pos);
    if (enable_spot)
        glEnable(GL_LIGHT1);
}

/* The transparent pass with no transparent geoms: its state changes only. */
static void mj_transparent_pass(void)
{
    glDepthMask(GL_FALSE);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);
    glDisable(GL_LIGHT0);
    glDisable(GL_LIGHT1);
}

/* BENCH_PASSES=1 in the environment: wait for each pass of the frame with glFinish and
 * print "pass NAME MS" for it ("sync" is a glFinish right after one: on softgl glFinish
 * also writes the window buffer into the OSMesa buffer, which MuJoCo's frame does not
 * pay). The syncs change the frame, so the harness never sets it; it attributes a
 * frame's time to MuJoCo's passes. */
static int mj_passes = -1;
static double mj_pass_t;

static void mj_pass(const char *name)
{
    if (mj_passes < 0)
        mj_passes = getenv("BENCH_PASSES") && atoi(getenv("BENCH_PASSES")) > 0;
    if (!mj_passes)
        return;
    if (name) {
        glFinish();
        printf("pass %s %.4f\n", name, now_ms() - mj_pass_t);
    }
    mj_pass_t = now_ms();
}

static void mj_frame(void)
{
    static const GLfloat model_ambient[4] = {0, 0, 0, 1}, white[4] = {1, 1, 1, 1},
                         black[4] = {0, 0, 0, 0}, fog[4] = {0, 0, 0, 1};
    /* the lights' colours as MuJoCo passes them (three floats, and what follows) */
    static const GLfloat amb0[4] = {0.15f, 0.15f, 0.15f, 0.3f}, dif0[4] = {0.3f, 0.3f, 0.3f, 0},
                         spe0[4] = {0, 0, 0, 0}, amb1[4] = {0, 0, 0, 0.8f},
                         dif1[4] = {0.8f, 0.8f, 0.8f, 0.3f}, spe1[4] = {0.3f, 0.3f, 0.3f, 0};
    static const GLdouble clip[4] = {-0.0, -0.0, -1, 0};
    static const GLfloat mirror[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, -1, 0, 0, 0, 0, 1};
    static const GLfloat bias[16] = {0.5f, 0, 0, 0, 0, 0.5f, 0, 0, 0, 0, 0.5f, 0,
                                     0.5f, 0.5f, 0.5f, 1};
    double znear = 0.01 * MJ_EXTENT, zfar = 50 * MJ_EXTENT;
    double hh = znear * tan(22.5 * M_PI / 180), hw = hh * W / H;
    GLfloat proj[16], view[16], lview[16], lpv[16], tex[16];
    GLint max_lights;
    int i, k;

    /* mujoco.Renderer.render: the context made current */
    mj_pass(NULL);
    OSMesaMakeCurrent(osmesa_ctx, mj_buffer, GL_FLOAT, W, H);
    mj_pass("makecurrent");
    /* mjr_render: initLights */
    glGetIntegerv(GL_MAX_LIGHTS, &max_lights);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, model_ambient);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 0);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, 1);
    for (i = 0; i < 2; i++) {
        GLenum l = GL_LIGHT0 + i;
        glLightfv(l, GL_AMBIENT, i ? amb1 : amb0);
        glLightfv(l, GL_DIFFUSE, i ? dif1 : dif0);
        glLightfv(l, GL_SPECULAR, i ? spe1 : spe0);
        glLightf(l, GL_SPOT_EXPONENT, i ? 2 : 0);
        glLightf(l, GL_SPOT_CUTOFF, i ? 60 : 180);
        glLightf(l, GL_CONSTANT_ATTENUATION, 1);
        glLightf(l, GL_LINEAR_ATTENUATION, 0);
        glLightf(l, GL_QUADRATIC_ATTENUATION, 0);
    }
    for (i = 0; i < max_lights && i < 8; i++)
        glDisable(GL_LIGHT0 + i);
    /* initGL3 */
    glEnable(GL_MULTISAMPLE);
    glEnable(GL_LIGHTING);
    glDisable(GL_FOG);
    glDisable(GL_BLEND);
    glEnable(GL_NORMALIZE);
    glEnable(GL_DEPTH_TEST);
    glDepthMask(GL_TRUE);
    glEnable(GL_CULL_FACE);
    glShadeModel(GL_SMOOTH);
    glDepthFunc(GL_GEQUAL);
    glDepthRange(0, 1);
    glAlphaFunc(GL_GEQUAL, 0.99f);
    glClearColor(0, 0, 0, 0);
    glClearDepth(0);
    glClearStencil(0);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glLineWidth(1);
    glFrontFace(GL_CCW);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, white);
    glEnable(GL_COLOR_MATERIAL);
    glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
    glViewport(0, 0, W, H);
    glScissor(0, 0, W, H);
    glEnable(GL_SCISSOR_TEST);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
    /* setView: reverse depth by a z flip */
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glScalef(1, 1, -1);
    glFrustum(-hw, hw, -hh, hh, znear, zfar);
    glGetFloatv(GL_PROJECTION_MATRIX, mj_cam_proj);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glMultMatrixf(mj_cam_view);
    glGetFloatv(GL_MODELVIEW_MATRIX, view);
    mj_pass("init_clear");

    /* reflection: the floor into the stencil */
    glDisable(GL_DEPTH_TEST);
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glEnable(GL_STENCIL_TEST);
    glClear(GL_STENCIL_BUFFER_BIT);
    glStencilFunc(GL_ALWAYS, 1, 0xFF);
    glStencilOp(GL_REPLACE, GL_REPLACE, GL_REPLACE);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    mj_draw(&mj_geoms[0], MJ_NORMAL);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    /* the mirrored scene where the stencil is 1 */
    glEnable(GL_DEPTH_TEST);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glStencilFunc(GL_EQUAL, 1, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    glEnable(GL_CLIP_PLANE0);
    glClipPlane(GL_CLIP_PLANE0, clip);
    glFrontFace(GL_CW);
    glPushMatrix();
    glMultMatrixf(mirror);
    mj_place_lights(1);
    for (k = 1; k < 6; k++)
        mj_draw(&mj_geoms[k], MJ_REFLECT);
    mj_transparent_pass();
    glDisable(GL_STENCIL_TEST);
    glDisable(GL_CLIP_PLANE0);
    glPopMatrix();
    glFrontFace(GL_CCW);
    mj_pass("reflection");

    /* the regular pass: the floor blended over its reflection, then the bodies */
    mj_place_lights(!mj_shadows);
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE);
    mj_draw(&mj_geoms[0], MJ_NORMAL);
    glDisable(GL_BLEND);
    for (k = 1; k < 6; k++)
        mj_draw(&mj_geoms[k], MJ_NORMAL);
    glDisable(GL_LIGHT0);
    glDisable(GL_LIGHT1);
    mj_pass("regular");

    glFogfv(GL_FOG_COLOR, black);
    if (mj_shadows) {
        GLboolean cull;
        double t = znear * tan(36 * M_PI / 180); /* 2 x cutoff x shadowscale = 72 deg */
        /* the depth pass from the light */
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        glScalef(1, 1, -1);
        glFrustum(-t, t, -t, t, znear, zfar);
        glGetFloatv(GL_PROJECTION_MATRIX, proj);
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        glMultMatrixf(mj_light_view);
        glGetFloatv(GL_MODELVIEW_MATRIX, lview);
        glBindFramebuffer(GL_FRAMEBUFFER, mj_shadow_fbo);
        glDrawBuffer(GL_NONE);
        glClear(GL_DEPTH_BUFFER_BIT);
        glViewport(1, 1, mj_shadow_size - 2, mj_shadow_size - 2);
        glShadeModel(GL_FLAT);
        glDisable(GL_LIGHTING);
        glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
        cull = glIsEnabled(GL_CULL_FACE);
        glDisable(GL_CULL_FACE);
        glEnable(GL_POLYGON_OFFSET_FILL);
        glPolygonOffset(-16, -512);
        for (k = 0; k < 6; k++)
            mj_draw(&mj_geoms[k], MJ_SHADOWCAST);
        mj_pass("shadow_depth");
        glBindFramebuffer(GL_FRAMEBUFFER, mj_off_fbo);
        glDrawBuffer(GL_COLOR_ATTACHMENT0);
        glViewport(0, 0, W, H);
        if (cull)
            glEnable(GL_CULL_FACE);
        glDisable(GL_POLYGON_OFFSET_FILL);
        glShadeModel(GL_SMOOTH);
        glEnable(GL_LIGHTING);
        glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
        glMatrixMode(GL_PROJECTION);
        glLoadMatrixf(mj_cam_proj);
        glMatrixMode(GL_MODELVIEW);
        glLoadMatrixf(view);
        /* the shadowed pass: eye planes bias x light projection x light view */
        mj_mul(proj, lview, lpv);
        mj_mul(bias, lpv, tex);
        glActiveTexture(GL_TEXTURE1);
        glEnable(GL_TEXTURE_2D);
        glEnable(GL_TEXTURE_GEN_S);
        glEnable(GL_TEXTURE_GEN_T);
        glEnable(GL_TEXTURE_GEN_R);
        glEnable(GL_TEXTURE_GEN_Q);
        glBindTexture(GL_TEXTURE_2D, mj_shadow_tex);
        for (i = 0; i < 4; i++) {
            GLfloat row[4] = {tex[i], tex[4 + i], tex[8 + i], tex[12 + i]};
            glTexGenfv(GL_S + i, GL_EYE_PLANE, row);
        }
        glEnable(GL_ALPHA_TEST);
        glEnable(GL_BLEND);
        glBlendFunc(GL_ONE, GL_ONE);
        glEnable(GL_LIGHT1);
        for (k = 0; k < 6; k++)
            mj_draw(&mj_geoms[k], MJ_SHADOWMAP);
        glDisable(GL_LIGHT1);
        glDisable(GL_BLEND);
        glDisable(GL_ALPHA_TEST);
        glActiveTexture(GL_TEXTURE1);
        glDisable(GL_TEXTURE_2D);
        glDisable(GL_TEXTURE_GEN_S);
        glDisable(GL_TEXTURE_GEN_T);
        glDisable(GL_TEXTURE_GEN_R);
        glDisable(GL_TEXTURE_GEN_Q);
        glActiveTexture(GL_TEXTURE0);
        mj_pass("shadowed");
    }
    glFogfv(GL_FOG_COLOR, fog);
    /* the skybox pass (no skybox texture), the transparent and the label passes */
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
    mj_transparent_pass();
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_LIGHTING);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    /* mjr_restoreBuffer */
    glBindFramebuffer(GL_FRAMEBUFFER, mj_off_fbo);
    glReadBuffer(GL_COLOR_ATTACHMENT0);
    glDrawBuffer(GL_COLOR_ATTACHMENT0);
    /* mjr_readPixels: resolve, read RGB, restore */
    glBindFramebuffer(GL_READ_FRAMEBUFFER, mj_off_fbo);
    glReadBuffer(GL_COLOR_ATTACHMENT0);
    mj_pass("rest");
    if (mj_samples) {
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, mj_resolve_fbo);
        glDrawBuffer(GL_COLOR_ATTACHMENT0);
        glBlitFramebuffer(0, 0, W, H, 0, 0, W, H, GL_COLOR_BUFFER_BIT, GL_NEAREST);
        glBindFramebuffer(GL_READ_FRAMEBUFFER, mj_resolve_fbo);
        glReadBuffer(GL_COLOR_ATTACHMENT0);
        mj_pass("resolve");
    }
    glReadPixels(0, 0, W, H, GL_RGB, GL_UNSIGNED_BYTE, mj_rgb);
    glBindFramebuffer(GL_FRAMEBUFFER, mj_off_fbo);
    glReadBuffer(GL_COLOR_ATTACHMENT0);
    glDrawBuffer(GL_COLOR_ATTACHMENT0);
    mj_pass("readpixels");
    mj_pass("sync");
}

/* --- the scenes: setup once, then one frame (timed) --- */
static unsigned char *upload_rgb, *read_buf;
static int param;

static void setup(const char *scene)
{
    glClearColor(0.12f, 0.12f, 0.12f, 1);
    glClearDepth(1);
    if (!strcmp(scene, "clear")) {
        glClearColor(0.25f, 0.55f, 0.75f, 1);
    } else if (!strcmp(scene, "fill_flat") || !strcmp(scene, "fill_smooth")) {
        ortho();
        glShadeModel(strcmp(scene, "fill_flat") ? GL_SMOOTH : GL_FLAT);
    } else if (!strcmp(scene, "fill_bilinear")) {
        ortho();
        make_texture(256, 0);
    } else if (!strcmp(scene, "fill_trilinear")) {
        ortho();
        make_texture(1024, 1);
    } else if (!strcmp(scene, "fill_depth")) {
        ortho();
        glEnable(GL_DEPTH_TEST);
        glDepthFunc(GL_LESS);
    } else if (!strcmp(scene, "fill_blend")) {
        ortho();
        glEnable(GL_BLEND);
        glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    } else if (!strcmp(scene, "fill_fog")) {
        static const GLfloat fog[] = {0.6f, 0.7f, 0.9f, 1};
        plane_view();
        glEnable(GL_FOG);
        glFogi(GL_FOG_MODE, GL_LINEAR);
        glFogf(GL_FOG_START, 1);
        glFogf(GL_FOG_END, 15);
        glFogfv(GL_FOG_COLOR, fog);
    } else if (!strcmp(scene, "tex_persp")) {
        plane_view();
        make_texture(256, 1);
    } else if (!strcmp(scene, "tris")) {
        tris_setup(param);
    } else if (!strcmp(scene, "mesh_list")) {
        mesh_setup(param);
    } else if (!strcmp(scene, "chess") || !strcmp(scene, "chess_list")) {
        chess_setup(!strcmp(scene, "chess_list"));
    } else if (!strcmp(scene, "queens")) {
        queens_setup();
    } else if (!strcmp(scene, "perdraw")) {
        perdraw_setup();
    } else if (!strcmp(scene, "text")) {
        text_setup(param);
    } else if (!strcmp(scene, "tx_dot3")) {
        dot3_setup();
    } else if (!strcmp(scene, "tx_cubemap")) {
        cubemap_setup();
    } else if (!strcmp(scene, "tx_shadow")) {
        shadow_setup();
    } else if (!strcmp(scene, "tx_volume")) {
        volume_setup();
    } else if (!strcmp(scene, "tx_wrap")) {
        wrap_setup(param);
    } else if (!strcmp(scene, "tx_multitex")) {
        multitex_setup();
    } else if (!strcmp(scene, "tx_tris")) {
        tris_tex_setup(param);
    } else if (!strcmp(scene, "tx_floor")) {
        floor_setup();
    } else if (!strcmp(scene, "tx_displace")) {
        displace_setup();
    } else if (!strcmp(scene, "tx_sphere")) {
        sphere_setup();
    } else if (!strcmp(scene, "tx_fill")) {
        lum_setup(param);
    } else if (!strcmp(scene, "tx_text_alpha")) {
        text_alpha_setup();
    } else if (!strcmp(scene, "mj") || !strcmp(scene, "mj_noshadow")) {
        mj_setup(!strcmp(scene, "mj"), param);
    } else if (!strcmp(scene, "upload")) {
        upload_rgb = malloc((size_t)param * param * 3);
        texture_level0(upload_rgb, param);
        glBindTexture(GL_TEXTURE_2D, 1);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    } else if (!strcmp(scene, "readpixels")) {
        ortho();
        read_buf = malloc((size_t)W * H * 4);
        glClear(GL_COLOR_BUFFER_BIT);
        smooth_quad(0, 1);
        glFinish();
    } else {
        fprintf(stderr, "bench: unknown scene %s\n", scene);
        exit(2);
    }
}

static void frame(const char *scene)
{
    int k;
    if (!strcmp(scene, "clear")) {
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    } else if (!strcmp(scene, "fill_flat")) {
        /* no channel lands on a rounding tie (c * 255 = n + 0.5) */
        static const GLfloat c[4][3] = {{0.85f, 0.35f, 0.15f},
                                        {0.15f, 0.62f, 0.27f},
                                        {0.27f, 0.27f, 0.93f},
                                        {0.2f, 0.62f, 0.85f}};
        for (k = 0; k < layers; k++) {
            glColor3fv(c[k % 4]);
            glRectf(0, 0, (GLfloat)W, (GLfloat)H);
        }
    } else if (!strcmp(scene, "fill_smooth")) {
        for (k = 0; k < layers; k++)
            smooth_quad(k, 1);
    } else if (!strcmp(scene, "fill_bilinear")) {
        /* 256 texels over the width: magnified; offsets keep samples off texel centres */
        for (k = 0; k < layers; k++)
            textured_quad(0.1 + 0.01 * k, 0.1 + 0.01 * k + W / 1024.0,
                          0.2, 0.2 + H / 1024.0);
    } else if (!strcmp(scene, "fill_trilinear")) {
        /* 2.5 texels a pixel: level of detail log2(2.5) = 1.32 */
        for (k = 0; k < layers; k++)
            textured_quad(0.05 + 0.01 * k, 0.05 + 0.01 * k + 2.5 * W / 1024.0,
                          0.3, 0.3 + 2.5 * H / 1024.0);
    } else if (!strcmp(scene, "fill_depth")) {
        glClear(GL_DEPTH_BUFFER_BIT);
        for (k = 0; k < layers; k++) {
            /* tilted layers that cut through one another */
            double zl = -0.8 + 0.5 * k, zr = 0.7 - 0.45 * k;
            double c[3] = {0.3 + 0.2 * k, 0.9 - 0.2 * k, 0.5};
            glBegin(GL_QUADS);
            glColor3d(c[0], c[1], c[2]);
            glVertex3d(0, 0, -zl);
            glVertex3d(W, 0, -zr);
            glColor3d(c[2], c[0], c[1]);
            glVertex3d(W, H, -zr);
            glVertex3d(0, H, -zl);
            glEnd();
        }
    } else if (!strcmp(scene, "fill_blend")) {
        glClear(GL_COLOR_BUFFER_BIT);
        for (k = 0; k < layers; k++)
            smooth_quad(k, 0.5);
    } else if (!strcmp(scene, "fill_fog")) {
        glColor3f(0.9f, 0.5f, 0.2f);
        for (k = 0; k < layers; k++)
            plane_quad();
    } else if (!strcmp(scene, "tex_persp")) {
        for (k = 0; k < layers; k++)
            plane_quad();
    } else if (!strcmp(scene, "tris")) {
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glDrawElements(GL_TRIANGLES, tri_count, GL_UNSIGNED_INT, tri_idx);
    } else if (!strcmp(scene, "mesh_list")) {
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glCallList(mesh_list);
    } else if (!strcmp(scene, "chess") || !strcmp(scene, "chess_list")) {
        chess_frame(!strcmp(scene, "chess_list"));
    } else if (!strcmp(scene, "queens")) {
        queens_frame();
    } else if (!strcmp(scene, "perdraw")) {
        perdraw_frame();
    } else if (!strcmp(scene, "text")) {
        text_frame();
    } else if (!strcmp(scene, "tx_dot3")) {
        dot3_frame();
    } else if (!strcmp(scene, "tx_cubemap")) {
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glCallList(cube_list);
    } else if (!strcmp(scene, "tx_shadow")) {
        shadow_frame();
    } else if (!strcmp(scene, "tx_volume")) {
        volume_frame();
    } else if (!strcmp(scene, "tx_wrap")) {
        textured_quad(-1.487, 2.513, -1.243, 1.757);
    } else if (!strcmp(scene, "tx_multitex")) {
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glCallList(room_list);
    } else if (!strcmp(scene, "tx_tris")) {
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glDrawElements(GL_TRIANGLES, tri_count, GL_UNSIGNED_INT, tri_idx);
    } else if (!strcmp(scene, "tx_floor")) {
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glCallList(floor_list);
    } else if (!strcmp(scene, "tx_displace")) {
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glDrawElements(GL_TRIANGLES, disp_count, GL_UNSIGNED_INT, disp_idx);
    } else if (!strcmp(scene, "tx_sphere")) {
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glCallList(sphere_list);
    } else if (!strcmp(scene, "tx_fill")) {
        glColor4fv(lum_colour);
        textured_quad(0.1, 0.1 + W / 1024.0, 0.2, 0.2 + H / 1024.0);
    } else if (!strcmp(scene, "tx_text_alpha")) {
        text_alpha_frame();
    } else if (!strcmp(scene, "mj") || !strcmp(scene, "mj_noshadow")) {
        mj_frame();
        return; /* no glFinish: MuJoCo's frame ends with its glReadPixels */
    } else if (!strcmp(scene, "upload")) {
        gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGB8, param, param, GL_RGB, GL_UNSIGNED_BYTE,
                          upload_rgb);
    } else if (!strcmp(scene, "readpixels")) {
        glPixelStorei(GL_PACK_ALIGNMENT, 1);
        glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, read_buf);
    }
    glFinish();
}

/* What the timed part of a frame writes to memory, for the memset line. */
static size_t frame_bytes(const char *scene)
{
    if (!strcmp(scene, "clear"))
        return (size_t)W * H * 8; /* RGBA8 colour + 24/8 depth-stencil */
    if (!strcmp(scene, "fill_flat"))
        return (size_t)W * H * 4 * layers;
    return 0;
}

/* The upload scene's picture: the uploaded texture, minified on a tilted plane. */
static void upload_picture(void)
{
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_2D);
    plane_view();
    glClear(GL_COLOR_BUFFER_BIT);
    plane_quad();
    glFinish();
}

/* A binary PPM of W x H pixels of comps bytes (RGB first), bottom row first. */
static int write_ppm(const char *path, const unsigned char *px, int comps)
{
    FILE *f = fopen(path, "wb");
    unsigned char *row = malloc((size_t)W * 3);
    int y, x, bad = 0;
    if (!f || !row) {
        perror(path);
        return 1;
    }
    fprintf(f, "P6\n%d %d\n255\n", W, H);
    for (y = H - 1; y >= 0; y--) {
        for (x = 0; x < W; x++)
            memcpy(row + 3 * x, px + comps * ((size_t)y * W + x), 3);
        bad |= fwrite(row, 3, (size_t)W, f) != (size_t)W;
    }
    free(row);
    return (fclose(f) != 0) | bad;
}

int main(int argc, char **argv)
{
    const char *scene;
    int frames, i, status = 0, samples;
    GLuint ms_fbo = 0;
    GLenum err;
    size_t bytes;

    if (argc != 7) {
        fprintf(stderr, "usage: bench SCENE FRAMES WIDTH HEIGHT PARAM OUT.ppm\n");
        return 2;
    }
    scene = argv[1];
    frames = atoi(argv[2]);
    W = atoi(argv[3]);
    H = atoi(argv[4]);
    param = atoi(argv[5]);
    layers = param > 0 ? param : 1;
    if (frames < 1 || W < 1 || H < 1) {
        fprintf(stderr, "bench: bad frame count or size\n");
        return 2;
    }
    osmesa_ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    pixels = calloc((size_t)W * H, 4);
    if (!osmesa_ctx || !pixels ||
        !OSMesaMakeCurrent(osmesa_ctx, pixels, GL_UNSIGNED_BYTE, W, H)) {
        fprintf(stderr, "bench: no OSMesa context\n");
        return 1;
    }
    samples = getenv("BENCH_SAMPLES") ? atoi(getenv("BENCH_SAMPLES")) : 0;
    if (!strncmp(scene, "mj", 2))
        samples = 0; /* MuJoCo's frame has its own framebuffer objects */
    if (samples > 0) {
        GLuint rb[2];
        glGenFramebuffers(1, &ms_fbo);
        glBindFramebuffer(GL_FRAMEBUFFER, ms_fbo);
        glGenRenderbuffers(2, rb);
        glBindRenderbuffer(GL_RENDERBUFFER, rb[0]);
        glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_RGBA8, W, H);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, rb[0]);
        glBindRenderbuffer(GL_RENDERBUFFER, rb[1]);
        glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_DEPTH24_STENCIL8, W, H);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER,
                                  rb[1]);
        if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
            fprintf(stderr, "bench: the %d-sample framebuffer is incomplete\n", samples);
            return 1;
        }
    }
    setup(scene);
    for (i = 0; i < frames; i++) {
        double t0 = now_ms();
        frame(scene);
        if (samples > 0) {
            glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
            glBlitFramebuffer(0, 0, W, H, 0, 0, W, H, GL_COLOR_BUFFER_BIT, GL_NEAREST);
            glBindFramebuffer(GL_DRAW_FRAMEBUFFER, ms_fbo);
            glFinish();
        }
        printf("frame %.4f\n", now_ms() - t0);
    }
    bytes = frame_bytes(scene);
    if (bytes) {
        /* The same bytes through memset, as many times, in the same process. */
        unsigned char *buf = malloc(bytes);
        memset(buf, 1, bytes); /* fault the pages in first, as the GL buffers are */
        for (i = 0; i < frames; i++) {
            double t0 = now_ms();
            memset(buf, i & 0xff, bytes);
            printf("memset %.4f %zu %d\n", now_ms() - t0, bytes, buf[bytes / 2 + i]);
        }
        free(buf);
    }
    if (!strcmp(scene, "upload"))
        upload_picture();
    for (i = 0; i < 8 && (err = glGetError()) != GL_NO_ERROR; i++) {
        fprintf(stderr, "bench %s: glGetError() = 0x%04x\n", scene, (unsigned)err);
        status = 1;
    }
    if (mj_rgb)
        status |= write_ppm(argv[6], mj_rgb, 3);
    else
        status |= write_ppm(argv[6], read_buf ? read_buf : pixels, 4);
    OSMesaDestroyContext(osmesa_ctx);
    return status;
}
