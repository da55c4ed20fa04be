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
 * count (tris, mesh_list), the texture size (upload) or the number of full-screen layers
 * (fill_*, tex_persp; at least 1).
 *
 * The same binary runs on softgl and on Mesa: the harness switches LD_LIBRARY_PATH.
 * Every input is made with integer arithmetic, and the harness recomputes some scenes
 * in f64 from the spec's formulas (see src/tools/bench.rs), so keep the two in step.
 */
#include <GL/osmesa.h>
#include <GL/gl.h>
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
    int frames, i, status = 0;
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
    setup(scene);
    for (i = 0; i < frames; i++) {
        double t0 = now_ms();
        frame(scene);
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
