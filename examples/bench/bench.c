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
 * 1 LUMINANCE, 2 ALPHA, 3 LUMINANCE_ALPHA, 4 RGBA; ignored by chess and chess_list).
 *
 * With BENCH_SAMPLES=N in the environment (N > 0) every scene draws into a framebuffer
 * object of N-sample colour and depth-stencil renderbuffers instead, and each timed
 * frame ends with the glBlitFramebuffer that resolves it into the OSMesa buffer (as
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
    } else if (!strcmp(scene, "text")) {
        text_setup(param);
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
    } else if (!strcmp(scene, "text")) {
        text_frame();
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

static int write_ppm(const char *path, const unsigned char *rgba)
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
            memcpy(row + 3 * x, rgba + 4 * ((size_t)y * W + x), 3);
        bad |= fwrite(row, 3, (size_t)W, f) != (size_t)W;
    }
    free(row);
    return (fclose(f) != 0) | bad;
}

int main(int argc, char **argv)
{
    OSMesaContext ctx;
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
    ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    pixels = calloc((size_t)W * H, 4);
    if (!ctx || !pixels || !OSMesaMakeCurrent(ctx, pixels, GL_UNSIGNED_BYTE, W, H)) {
        fprintf(stderr, "bench: no OSMesa context\n");
        return 1;
    }
    samples = getenv("BENCH_SAMPLES") ? atoi(getenv("BENCH_SAMPLES")) : 0;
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
    status |= write_ppm(argv[6], read_buf ? read_buf : pixels);
    OSMesaDestroyContext(ctx);
    return status;
}
