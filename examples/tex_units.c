/*
 * tex_units.c -- four texture units at once, GL_COMBINE, texture borders and depth
 * textures.
 *
 *   top band: four units with four targets at once -- unit 0 a 1D ramp, unit 1 a 2D
 *     checker, unit 2 a 3D texture, unit 3 a cube map -- each with its own texture
 *     matrix, coordinates from client arrays (glClientActiveTexture +
 *     glTexCoordPointer) for units 0 and 1, texgen for units 2 (OBJECT_LINEAR) and
 *     3 (NORMAL_MAP), environments REPLACE, MODULATE, ADD, MODULATE;
 *   combine band: unit 2 runs GL_COMBINE with every RGB function (each cell's left
 *     half) and alpha function (right half, shown as grey by unit 3), every operand,
 *     every source (TEXTURE, TEXTURE0..3, CONSTANT, PRIMARY_COLOR, PREVIOUS),
 *     RGB_SCALE and ALPHA_SCALE 1, 2, 4;
 *   border band: an 8 x 8 texture with a one-texel border (border width 1) under
 *     CLAMP, CLAMP_TO_BORDER, CLAMP_TO_EDGE and REPEAT, NEAREST and LINEAR, in 2D and
 *     1D;
 *   depth band: DEPTH_COMPONENT16/24/32 textures with COMPARE_R_TO_TEXTURE, every
 *     COMPARE_FUNC (columns), DEPTH_TEXTURE_MODE LUMINANCE, INTENSITY, ALPHA (rows),
 *     LINEAR filtering (left half: filtered comparisons) and NEAREST (right half);
 *     drawn white over blue with alpha blending so alpha shows; last row: a depth
 *     texture made by glCopyTexImage2D from the depth buffer.
 */
#include "lecture.h"
#include <math.h>

#ifndef GL_TEXTURE0
#define GL_TEXTURE0 0x84C0
#endif
#ifndef GL_TEXTURE_CUBE_MAP
#define GL_TEXTURE_CUBE_MAP 0x8513
#define GL_TEXTURE_CUBE_MAP_POSITIVE_X 0x8515
#define GL_NORMAL_MAP 0x8511
#define GL_REFLECTION_MAP 0x8512
#endif
#ifndef GL_TEXTURE_3D
#define GL_TEXTURE_3D 0x806F
#endif
#ifndef GL_COMBINE
#define GL_COMBINE 0x8570
#define GL_COMBINE_RGB 0x8571
#define GL_COMBINE_ALPHA 0x8572
#define GL_RGB_SCALE 0x8573
#define GL_ADD_SIGNED 0x8574
#define GL_INTERPOLATE 0x8575
#define GL_CONSTANT 0x8576
#define GL_PRIMARY_COLOR 0x8577
#define GL_PREVIOUS 0x8578
#define GL_SOURCE0_RGB 0x8580
#define GL_SOURCE0_ALPHA 0x8588
#define GL_OPERAND0_RGB 0x8590
#define GL_OPERAND0_ALPHA 0x8598
#define GL_SUBTRACT 0x84E7
#define GL_DOT3_RGB 0x86AE
#define GL_DOT3_RGBA 0x86AF
#endif
#ifndef GL_DEPTH_TEXTURE_MODE
#define GL_DEPTH_TEXTURE_MODE 0x884B
#define GL_TEXTURE_COMPARE_MODE 0x884C
#define GL_TEXTURE_COMPARE_FUNC 0x884D
#define GL_COMPARE_R_TO_TEXTURE 0x884E
#endif
#ifndef GL_DEPTH_COMPONENT16
#define GL_DEPTH_COMPONENT16 0x81A5
#define GL_DEPTH_COMPONENT24 0x81A6
#define GL_DEPTH_COMPONENT32 0x81A7
#endif

#define W 256
#define H 320

static void nearest(GLenum target)
{
    glTexParameteri(target, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(target, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
}

/* An RGBA 4 x 4 2D texture on the active unit, texel (i, j) from the seed. */
static GLuint rgba_4x4(int seed)
{
    unsigned char p[4 * 4 * 4];
    GLuint t;
    int i;
    for (i = 0; i < 64; i++)
        p[i] = (unsigned char)((i * (37 + seed * 16) + seed * 71 + 20) % 236 + 10);
    glGenTextures(1, &t);
    glBindTexture(GL_TEXTURE_2D, t);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, p);
    nearest(GL_TEXTURE_2D);
    return t;
}

static void unit(int u)
{
    glActiveTexture(GL_TEXTURE0 + u);
}

/* ---- the top band: four units, four targets ---- */
static void four_targets(void)
{
    static unsigned char ramp[16 * 3], checker[8 * 8 * 3], vol[8 * 8 * 8 * 3], face[8 * 8 * 3];
    static const unsigned char a[3] = {250, 250, 250}, b[3] = {90, 90, 160};
    GLfloat verts[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    GLfloat tc0[4] = {0.011f, 1.011f, 1.011f, 0.011f};
    GLfloat tc1[4][2] = {{0.013f, 0.021f}, {2.013f, 0.021f}, {2.013f, 2.021f}, {0.013f, 2.021f}}; /* off the texel edges */
    GLfloat normals[4][3] = {{-0.6f, -0.5f, 0.62f}, {0.7f, -0.4f, 0.59f}, {0.5f, 0.6f, 0.62f}, {-0.4f, 0.7f, -0.59f}};
    GLuint tex[4];
    int i, x, y, z, k;

    for (i = 0; i < 16; i++) {
        ramp[3 * i] = (unsigned char)(i * 16);
        ramp[3 * i + 1] = (unsigned char)(255 - i * 12);
        ramp[3 * i + 2] = (unsigned char)(60 + (i % 4) * 50);
    }
    make_checker(checker, 8, 8, 2, a, b);
    for (z = 0; z < 8; z++)
        for (y = 0; y < 8; y++)
            for (x = 0; x < 8; x++) {
                unsigned char *p = vol + 3 * ((z * 8 + y) * 8 + x);
                p[0] = (unsigned char)(x * 20);
                p[1] = (unsigned char)(y * 20);
                p[2] = (unsigned char)(z * 30);
            }
    glGenTextures(4, tex);

    unit(0);
    glBindTexture(GL_TEXTURE_1D, tex[0]);
    glTexImage1D(GL_TEXTURE_1D, 0, GL_RGB, 16, 0, GL_RGB, GL_UNSIGNED_BYTE, ramp);
    nearest(GL_TEXTURE_1D);
    glEnable(GL_TEXTURE_1D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);

    unit(1);
    glBindTexture(GL_TEXTURE_2D, tex[1]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 8, 8, 0, GL_RGB, GL_UNSIGNED_BYTE, checker);
    nearest(GL_TEXTURE_2D);
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);

    unit(2);
    glBindTexture(GL_TEXTURE_3D, tex[2]);
    glTexImage3D(GL_TEXTURE_3D, 0, GL_RGB, 8, 8, 8, 0, GL_RGB, GL_UNSIGNED_BYTE, vol);
    nearest(GL_TEXTURE_3D);
    glEnable(GL_TEXTURE_3D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_ADD);
    {
        static const GLfloat ps[4] = {0.8f, 0.1f, 0, 0.05f}, pt[4] = {0, 0.7f, 0.2f, 0.1f}, pr[4] = {0.3f, 0.3f, 0, 0.2f};
        glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
        glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
        glTexGeni(GL_R, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
        glTexGenfv(GL_S, GL_OBJECT_PLANE, ps);
        glTexGenfv(GL_T, GL_OBJECT_PLANE, pt);
        glTexGenfv(GL_R, GL_OBJECT_PLANE, pr);
        glEnable(GL_TEXTURE_GEN_S);
        glEnable(GL_TEXTURE_GEN_T);
        glEnable(GL_TEXTURE_GEN_R);
    }

    unit(3);
    glBindTexture(GL_TEXTURE_CUBE_MAP, tex[3]);
    for (k = 0; k < 6; k++) {
        for (i = 0; i < 64; i++) {
            face[3 * i] = (unsigned char)(k * 40 + 40);
            face[3 * i + 1] = (unsigned char)(((i % 8) / 4 + (i / 32)) % 2 ? 230 : 120);
            face[3 * i + 2] = (unsigned char)(250 - k * 35);
        }
        glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + k, 0, GL_RGB, 8, 8, 0, GL_RGB, GL_UNSIGNED_BYTE, face);
    }
    nearest(GL_TEXTURE_CUBE_MAP);
    glEnable(GL_TEXTURE_CUBE_MAP);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_NORMAL_MAP);
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_NORMAL_MAP);
    glTexGeni(GL_R, GL_TEXTURE_GEN_MODE, GL_NORMAL_MAP);
    glEnable(GL_TEXTURE_GEN_S);
    glEnable(GL_TEXTURE_GEN_T);
    glEnable(GL_TEXTURE_GEN_R);

    /* coordinate arrays for units 0 and 1 */
    glEnableClientState(GL_VERTEX_ARRAY);
    glVertexPointer(2, GL_FLOAT, 0, verts);
    glEnableClientState(GL_NORMAL_ARRAY);
    glNormalPointer(GL_FLOAT, 0, normals);
    glClientActiveTexture(GL_TEXTURE0);
    glEnableClientState(GL_TEXTURE_COORD_ARRAY);
    glTexCoordPointer(1, GL_FLOAT, 0, tc0);
    glClientActiveTexture(GL_TEXTURE0 + 1);
    glEnableClientState(GL_TEXTURE_COORD_ARRAY);
    glTexCoordPointer(2, GL_FLOAT, 0, tc1);

    glColor3f(0.9f, 0.8f, 0.7f);
    for (i = 0; i < 4; i++) {
        int u;
        /* each copy turns a different unit's texture matrix */
        for (u = 0; u < 4; u++) {
            unit(u);
            glMatrixMode(GL_TEXTURE);
            glLoadIdentity();
            if (u == i) {
                glTranslatef(0.5f, 0.5f, 0.5f);
                glRotatef(30.0f + 15.0f * (float)i, 0, 0, 1);
                glScalef(1.5f, 0.75f, 1.0f);
                glTranslatef(-0.5f, -0.5f, -0.5f);
            }
        }
        glMatrixMode(GL_MODELVIEW);
        glPushMatrix();
        glTranslatef(4.0f + 64.0f * (float)i, (float)(H - 60), 0);
        glScalef(56, 56, 1);
        glDrawArrays(GL_QUADS, 0, 4);
        glPopMatrix();
    }
    for (i = 0; i < 4; i++) {
        unit(i);
        glMatrixMode(GL_TEXTURE);
        glLoadIdentity();
        glDisable(GL_TEXTURE_GEN_S);
        glDisable(GL_TEXTURE_GEN_T);
        glDisable(GL_TEXTURE_GEN_R);
        glDisable(GL_TEXTURE_1D);
        glDisable(GL_TEXTURE_2D);
        glDisable(GL_TEXTURE_3D);
        glDisable(GL_TEXTURE_CUBE_MAP);
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    }
    glMatrixMode(GL_MODELVIEW);
    glDisableClientState(GL_TEXTURE_COORD_ARRAY);
    glClientActiveTexture(GL_TEXTURE0);
    glDisableClientState(GL_TEXTURE_COORD_ARRAY);
    glDisableClientState(GL_NORMAL_ARRAY);
    glDisableClientState(GL_VERTEX_ARRAY);
    unit(0);
}

/* ---- the combine band ---- */
static void combine_cell(int n, float y_top)
{
    float x = (float)((n % 32) * 8), y = y_top - (float)((n / 32 + 1) * 4);
    int half;
    for (half = 0; half < 2; half++) {
        unit(3);
        glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND0_RGB, half ? GL_SRC_ALPHA : GL_SRC_COLOR);
        glBegin(GL_QUADS);
        glMultiTexCoord2f(GL_TEXTURE0, 0, 0); glMultiTexCoord2f(GL_TEXTURE1, 1, 0);
        glMultiTexCoord2f(GL_TEXTURE2, 0, 1); glMultiTexCoord2f(GL_TEXTURE3, 0, 0);
        glVertex2f(x + 4 * half, y);
        glMultiTexCoord2f(GL_TEXTURE0, 1, 0); glMultiTexCoord2f(GL_TEXTURE1, 1, 1);
        glMultiTexCoord2f(GL_TEXTURE2, 0, 0); glMultiTexCoord2f(GL_TEXTURE3, 1, 0);
        glVertex2f(x + 4 * half + 4, y);
        glMultiTexCoord2f(GL_TEXTURE0, 1, 1); glMultiTexCoord2f(GL_TEXTURE1, 0, 1);
        glMultiTexCoord2f(GL_TEXTURE2, 1, 0); glMultiTexCoord2f(GL_TEXTURE3, 1, 1);
        glVertex2f(x + 4 * half + 4, y + 4);
        glMultiTexCoord2f(GL_TEXTURE0, 0, 1); glMultiTexCoord2f(GL_TEXTURE1, 0, 0);
        glMultiTexCoord2f(GL_TEXTURE2, 1, 1); glMultiTexCoord2f(GL_TEXTURE3, 0, 1);
        glVertex2f(x + 4 * half, y + 4);
        glEnd();
    }
}

static float combine_band(float y_top)
{
    static const GLenum rgb_funcs[8] = {GL_REPLACE, GL_MODULATE, GL_ADD, GL_ADD_SIGNED,
                                        GL_INTERPOLATE, GL_SUBTRACT, GL_DOT3_RGB, GL_DOT3_RGBA};
    static const GLenum alpha_funcs[6] = {GL_REPLACE, GL_MODULATE, GL_ADD, GL_ADD_SIGNED,
                                          GL_INTERPOLATE, GL_SUBTRACT};
    static const GLenum sources[8] = {GL_TEXTURE, GL_TEXTURE0, GL_TEXTURE0 + 1, GL_TEXTURE0 + 2,
                                      GL_TEXTURE0 + 3, GL_CONSTANT, GL_PRIMARY_COLOR, GL_PREVIOUS};
    static const GLenum rgb_ops[4] = {GL_SRC_COLOR, GL_ONE_MINUS_SRC_COLOR, GL_SRC_ALPHA,
                                      GL_ONE_MINUS_SRC_ALPHA};
    static const GLenum alpha_ops[2] = {GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA};
    static const GLfloat scales[3] = {1, 2, 4};
    static const GLfloat constant[4] = {0.3f, 0.55f, 0.8f, 0.35f};
    GLuint tex[4];
    int u, f, o, s, i, n = 0;

    for (u = 0; u < 4; u++) {
        unit(u);
        tex[u] = rgba_4x4(u);
        glEnable(GL_TEXTURE_2D);
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE);
        glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, constant);
    }
    /* unit 0: MODULATE texture and primary (the default combine); unit 1: ADD_SIGNED
     * of texture and previous; unit 3 shows unit 2's result: RGB or alpha as grey */
    unit(1);
    glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_ADD_SIGNED);
    unit(3);
    glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_REPLACE);
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_RGB, GL_PREVIOUS);
    glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, GL_REPLACE);
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_ALPHA, GL_PREVIOUS);

    for (f = 0; f < 8; f++)
        for (o = 0; o < 4; o++)
            for (s = 0; s < 4; s++, n++) {
                unit(2);
                glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, rgb_funcs[f]);
                glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, GL_MODULATE);
                glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, scales[(f + o + s) % 3]);
                glTexEnvf(GL_TEXTURE_ENV, GL_ALPHA_SCALE, 1);
                for (i = 0; i < 3; i++) {
                    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_RGB + i, sources[(s * 3 + i + f) % 8]);
                    glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND0_RGB + i, rgb_ops[(o + i) % 4]);
                    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_ALPHA + i, sources[(s * 5 + i + 2 * f + 1) % 8]);
                    glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND0_ALPHA + i, alpha_ops[(o + i) % 2]);
                }
                glColor4f(0.2f + 0.1f * (float)s, 0.9f - 0.2f * (float)o, 0.5f, 0.3f + 0.15f * (float)f / 2);
                combine_cell(n, y_top);
            }
    for (f = 0; f < 6; f++)
        for (o = 0; o < 2; o++)
            for (s = 0; s < 8; s++, n++) {
                unit(2);
                glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_MODULATE);
                glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, 1);
                glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, alpha_funcs[f]);
                glTexEnvf(GL_TEXTURE_ENV, GL_ALPHA_SCALE, scales[(f + o + s) % 3]);
                for (i = 0; i < 3; i++) {
                    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_RGB + i, sources[(s + 2 * i) % 8]);
                    glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND0_RGB + i, rgb_ops[(o + s + i) % 4]);
                    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_ALPHA + i, sources[(s + i) % 8]);
                    glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND0_ALPHA + i, alpha_ops[(o + i) % 2]);
                }
                glColor4f(0.7f, 0.4f + 0.05f * (float)s, 0.25f, 0.2f + 0.1f * (float)f);
                combine_cell(n, y_top);
            }
    for (u = 3; u >= 0; u--) {
        unit(u);
        glDisable(GL_TEXTURE_2D);
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
        glDeleteTextures(1, &tex[u]);
    }
    return y_top - (float)((n + 31) / 32 * 4);
}

/* ---- the border band ---- */
static float border_band(float y_top)
{
    static const GLenum wraps[4] = {GL_CLAMP, GL_CLAMP_TO_BORDER, GL_CLAMP_TO_EDGE, GL_REPEAT};
    static const GLfloat border_colour[4] = {1, 0, 1, 1};
    unsigned char img[10 * 10 * 3];
    GLuint t[2];
    int x, y, i;
    for (y = 0; y < 10; y++)
        for (x = 0; x < 10; x++) {
            unsigned char *p = img + 3 * (y * 10 + x);
            int edge = x == 0 || y == 0 || x == 9 || y == 9;
            p[0] = edge ? 255 : (unsigned char)(x * 25);
            p[1] = edge ? 200 : (unsigned char)(y * 25);
            p[2] = edge ? 0 : (unsigned char)(((x + y) & 1) ? 200 : 80);
        }
    glGenTextures(2, t);
    glBindTexture(GL_TEXTURE_2D, t[0]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 10, 10, 1, GL_RGB, GL_UNSIGNED_BYTE, img);
    glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, border_colour);
    glBindTexture(GL_TEXTURE_1D, t[1]);
    glTexImage1D(GL_TEXTURE_1D, 0, GL_RGB, 10, 1, GL_RGB, GL_UNSIGNED_BYTE, img + 3 * 10 * 4);
    glTexParameterfv(GL_TEXTURE_1D, GL_TEXTURE_BORDER_COLOR, border_colour);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    for (i = 0; i < 8; i++) {
        float x0 = (float)(i * 32 + 1), y0 = y_top - 31;
        GLenum filter = i < 4 ? GL_NEAREST : GL_LINEAR;
        glBindTexture(GL_TEXTURE_2D, t[0]);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, wraps[i % 4]);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, wraps[i % 4]);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filter);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, filter);
        glEnable(GL_TEXTURE_2D);
        glBegin(GL_QUADS);
        glTexCoord2f(-0.37f, -0.37f); glVertex2f(x0, y0);
        glTexCoord2f(1.37f, -0.37f); glVertex2f(x0 + 30, y0);
        glTexCoord2f(1.37f, 1.37f); glVertex2f(x0 + 30, y0 + 30);
        glTexCoord2f(-0.37f, 1.37f); glVertex2f(x0, y0 + 30);
        glEnd();
        glDisable(GL_TEXTURE_2D);
        glBindTexture(GL_TEXTURE_1D, t[1]);
        glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_WRAP_S, wraps[i % 4]);
        glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, filter);
        glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MAG_FILTER, filter);
        glEnable(GL_TEXTURE_1D);
        glBegin(GL_QUADS);
        glTexCoord1f(-0.37f); glVertex2f(x0, y0 - 9);
        glTexCoord1f(1.37f); glVertex2f(x0 + 30, y0 - 9);
        glTexCoord1f(1.37f); glVertex2f(x0 + 30, y0 - 1);
        glTexCoord1f(-0.37f); glVertex2f(x0, y0 - 1);
        glEnd();
        glDisable(GL_TEXTURE_1D);
    }
    glDeleteTextures(2, t);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    return y_top - 42;
}

/* ---- the depth band ---- */
static void depth_cell(float x0, float y0, float size)
{
    glBegin(GL_QUADS);
    glTexCoord3f(0.02f, 0.02f, 0.05f); glVertex2f(x0, y0);
    glTexCoord3f(1.02f, 0.02f, 0.05f); glVertex2f(x0 + size, y0);
    glTexCoord3f(1.02f, 1.02f, 0.95f); glVertex2f(x0 + size, y0 + size);
    glTexCoord3f(0.02f, 1.02f, 0.95f); glVertex2f(x0, y0 + size);
    glEnd();
}

static void depth_band(float y_top)
{
    static const GLint formats[3] = {GL_DEPTH_COMPONENT16, GL_DEPTH_COMPONENT24, GL_DEPTH_COMPONENT32};
    static const GLenum modes[3] = {GL_LUMINANCE, GL_INTENSITY, GL_ALPHA};
    static const GLenum funcs[8] = {GL_NEVER, GL_LESS, GL_EQUAL, GL_LEQUAL, GL_GREATER,
                                    GL_NOTEQUAL, GL_GEQUAL, GL_ALWAYS};
    GLfloat depth[8 * 8];
    GLuint t;
    int x, y, fm, m, f, half;
    for (y = 0; y < 8; y++)
        for (x = 0; x < 8; x++) /* a slope with a bump; x = 3 exactly 0.5 for EQUAL */
            depth[y * 8 + x] = x == 3 ? 0.5f : 0.1f + 0.09f * (float)x + 0.02f * (float)((x * y) % 5);
    glGenTextures(1, &t);
    glBindTexture(GL_TEXTURE_2D, t);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_R_TO_TEXTURE);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glColor4f(1, 1, 1, 1);
    for (fm = 0; fm < 3; fm++) {
        glTexImage2D(GL_TEXTURE_2D, 0, formats[fm], 8, 8, 0, GL_DEPTH_COMPONENT, GL_FLOAT, depth);
        for (m = 0; m < 3; m++) {
            glTexParameteri(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, modes[m]);
            for (half = 0; half < 2; half++) {
                GLenum filter = half ? GL_NEAREST : GL_LINEAR;
                glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filter);
                glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, filter);
                for (f = 0; f < 8; f++) {
                    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, funcs[f]);
                    glEnable(GL_TEXTURE_2D);
                    depth_cell((float)(half * 128 + f * 16), y_top - (float)((fm * 3 + m + 1) * 16), 16);
                    glDisable(GL_TEXTURE_2D);
                }
            }
        }
    }

    /* a depth texture copied from the depth buffer: a tilted plane drawn there first */
    glDisable(GL_BLEND);
    glEnable(GL_DEPTH_TEST);
    glClear(GL_DEPTH_BUFFER_BIT);
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glBegin(GL_QUADS);
    glVertex3f(0, 0, 0.6f); glVertex3f(64, 0, -0.4f); glVertex3f(64, 64, -0.8f); glVertex3f(0, 64, 0.2f); /* planar */
    glEnd();
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDisable(GL_DEPTH_TEST);
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT24, 0, 0, 64, 64, 0);
    glEnable(GL_BLEND);
    for (m = 0; m < 3; m++)
        for (f = 0; f < 2; f++) {
            glTexParameteri(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, modes[m]);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, f ? GL_GEQUAL : GL_LESS);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
            glEnable(GL_TEXTURE_2D);
            depth_cell((float)((m * 2 + f) * 32 + 2), y_top - 178, 28);
            glDisable(GL_TEXTURE_2D);
        }
    /* a fresh object copied into, sampled without comparison: the depth values
     * themselves as INTENSITY and as ALPHA */
    glDeleteTextures(1, &t);
    glGenTextures(1, &t);
    glBindTexture(GL_TEXTURE_2D, t);
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, 0, 0, 64, 64, 0);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    for (m = 1; m < 3; m++) {
        glTexParameteri(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, modes[m]);
        glEnable(GL_TEXTURE_2D);
        depth_cell((float)((5 + m) * 32 + 2), y_top - 178, 28);
        glDisable(GL_TEXTURE_2D);
    }
    glDisable(GL_BLEND);
    glDeleteTextures(1, &t);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
}

int main(int argc, char **argv)
{
    float y;
    lecture_open(W, H);
    glClearColor(0.1f, 0.15f, 0.5f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, W, 0, H, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);

    four_targets();
    y = combine_band((float)(H - 64));
    y = border_band(y - 2);
    depth_band(y);
    return lecture_close(argc, argv, "tex_units");
}
