/*
 * select_feedback.c -- picking with the selection buffer, and feedback.
 *
 * Prints nothing: the picture shows what came back, so comparing pictures compares
 * the hit records and the feedback values.
 *
 *   Selection. A scene of 16 named quads (names: row, column), four of them tilted so
 *   that their depth varies across them, is drawn in selection mode once per pick box,
 *   with a pick matrix built by hand (what gluPickMatrix does). The top right shows one
 *   column per pick: for every hit record a thin bar from its minimum to its maximum
 *   depth (height 0..120 for depth 0..1), coloured by its names; under it, a square
 *   whose grey level is the number of records glRenderMode returned (red for -1, the
 *   overflow of a deliberately small array).
 *
 *   Feedback. A small scene (triangles, a quad, one triangle facing away and culled,
 *   one cut by the viewport's right edge, a line strip, a line loop, points, pass-through
 *   markers) goes through feedback in GL_3D_COLOR; the program then draws the
 *   primitives it read back, at the window positions and in the colours that feedback
 *   returned (bottom left), and a strip of squares, one per token, coloured by token
 *   type (bottom right). A perspective triangle with a texture matrix goes through
 *   GL_4D_COLOR_TEXTURE and is drawn back with colour (s, t, w / 4).
 */
#include "lecture.h"

#define W 256
#define H 256

static void pick_matrix(double x, double y, double w, double h, const GLint vp[4])
{
    glTranslated((vp[2] - 2.0 * (x - vp[0])) / w, (vp[3] - 2.0 * (y - vp[1])) / h, 0.0);
    glScaled(vp[2] / w, vp[3] / h, 1.0);
}

/* The selection scene, in the left half of the window's top (0..128 x 128..256). */
static void named_quads(void)
{
    int r, c;
    glInitNames();
    for (r = 0; r < 4; r++) {
        glPushName((GLuint)r);
        glPushName(0);
        for (c = 0; c < 4; c++) {
            float x = 4.0f + 31.0f * c, y = 132.0f + 31.0f * r;
            /* Window depths stay inside (0, 1): Mesa 22 turns a depth of exactly 1
             * into 0 in hit records (its float-to-unsigned conversion overflows). */
            float z = -0.65f + 0.09f * (float)(r * 4 + c);
            glLoadName((GLuint)c);
            glBegin(GL_QUADS);
            if ((r + c) % 3 == 0) {
                /* Tilted: depth runs from z - 0.3 to z + 0.3 across the quad. */
                glVertex3f(x, y, z - 0.3f);
                glVertex3f(x + 26.0f, y, z + 0.3f);
                glVertex3f(x + 26.0f, y + 26.0f, z + 0.3f);
                glVertex3f(x, y + 26.0f, z - 0.3f);
            } else {
                glVertex3f(x, y, z);
                glVertex3f(x + 26.0f, y, z);
                glVertex3f(x + 26.0f, y + 26.0f, z);
                glVertex3f(x, y + 26.0f, z);
            }
            glEnd();
        }
        glPopName();
        glPopName();
    }
}

static void name_color(GLuint r, GLuint c)
{
    glColor3f(0.25f + 0.25f * (float)r, 0.25f + 0.25f * (float)c, 1.0f - 0.2f * (float)(r + c) / 2.0f);
}

static void window_projection(void)
{
    glViewport(0, 0, W, H);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    /* Window z in, window z out: near 0, far -1. */
    glOrtho(0.0, W, 0.0, H, 0.0, -1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

static void rect(float x0, float y0, float x1, float y1)
{
    glBegin(GL_QUADS);
    glVertex2f(x0, y0);
    glVertex2f(x1, y0);
    glVertex2f(x1, y1);
    glVertex2f(x0, y1);
    glEnd();
}

static void selection(void)
{
    /* Pick boxes: centre x, y and size; the last one with an array too small. */
    static const float picks[8][4] = {
        {17, 145, 4, 4},   {48, 176, 4, 4},  {66, 192, 40, 40}, {110, 240, 8, 8},
        {64, 192, 128, 128}, {33, 161, 6, 6}, {2, 130, 2, 2},   {64, 192, 128, 128}};
    static GLuint buf[512];
    GLint vp[4] = {0, 0, W, H};
    int p;

    for (p = 0; p < 8; p++) {
        GLint hits, i, n = p == 7 ? 30 : 512;
        GLuint *rec = buf;
        float x = 132.0f + 15.5f * p;

        glSelectBuffer(n, buf);
        glRenderMode(GL_SELECT);
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        pick_matrix(picks[p][0], picks[p][1], picks[p][2], picks[p][3], vp);
        glOrtho(0.0, W, 0.0, H, -1.0, 1.0);
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        named_quads();
        hits = glRenderMode(GL_RENDER);

        window_projection();
        for (i = 0; i < hits && i < 16; i++) {
            GLuint names = rec[0];
            float zmin = (float)rec[1] / 4294967295.0f, zmax = (float)rec[2] / 4294967295.0f;
            float bx = x + (float)(i % 8) * 1.75f + (i >= 8 ? 0.5f : 0.0f);
            if (names == 2)
                name_color(rec[3], rec[4]);
            else
                glColor3f(1.0f, 1.0f, 1.0f);
            rect(bx, 136.0f + 120.0f * zmin, bx + 1.5f, 137.0f + 120.0f * zmax);
            rec += 3 + names;
        }
        if (hits < 0)
            glColor3f(1.0f, 0.0f, 0.0f);
        else
            glColor3f(hits / 16.0f, hits / 16.0f, hits / 16.0f);
        rect(x, 128.0f, x + 14.0f, 134.0f);
    }
}

static void feedback_scene(void)
{
    glViewport(0, 0, 128, 128);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, 10.0, 0.0, 10.0, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_CULL_FACE);

    glPassThrough(1.0f);
    glBegin(GL_TRIANGLES);
    glColor3f(1.0f, 0.0f, 0.0f); glVertex3f(0.5f, 0.5f, 0.5f);
    glColor3f(0.0f, 1.0f, 0.0f); glVertex3f(4.5f, 0.5f, 0.0f);
    glColor3f(0.0f, 0.0f, 1.0f); glVertex3f(2.5f, 4.0f, -0.5f);
    /* Facing away: culled. */
    glColor3f(1.0f, 1.0f, 1.0f);
    glVertex3f(5.0f, 5.0f, 0.0f); glVertex3f(5.0f, 9.0f, 0.0f); glVertex3f(9.0f, 5.0f, 0.0f);
    /* Past the right edge: clipped. */
    glColor3f(1.0f, 0.8f, 0.2f); glVertex3f(6.0f, 0.5f, 0.0f);
    glColor3f(0.2f, 0.8f, 1.0f); glVertex3f(14.0f, 2.0f, 0.0f);
    glColor3f(0.8f, 0.2f, 1.0f); glVertex3f(6.0f, 4.0f, 0.0f);
    glEnd();
    glPassThrough(2.0f);
    glBegin(GL_QUADS);
    glColor3f(0.3f, 0.6f, 0.9f);
    glVertex2f(0.5f, 5.0f); glVertex2f(3.5f, 5.0f);
    glColor3f(0.9f, 0.6f, 0.3f);
    glVertex2f(3.5f, 8.0f); glVertex2f(0.5f, 8.0f);
    glEnd();
    glPassThrough(3.0f);
    glColor3f(1.0f, 1.0f, 0.0f);
    glBegin(GL_LINE_STRIP);
    glVertex2f(4.5f, 9.5f); glVertex2f(6.0f, 6.0f); glVertex2f(7.5f, 9.5f); glVertex2f(9.0f, 6.0f);
    glEnd();
    glColor3f(0.0f, 1.0f, 1.0f);
    glBegin(GL_LINE_LOOP);
    glVertex2f(4.2f, 4.5f); glVertex2f(9.5f, 4.5f); glVertex2f(9.5f, 5.5f);
    glEnd();
    glBegin(GL_POINTS);
    glColor3f(1.0f, 1.0f, 1.0f);
    glVertex2f(1.0f, 9.5f); glVertex2f(2.0f, 9.5f); glVertex2f(12.0f, 9.5f);
    glVertex2f(3.0f, 9.5f);
    glEnd();
    glDisable(GL_CULL_FACE);
}

/* One square per token along the bottom right, coloured by its type. */
static void token_square(int *slot, GLfloat token)
{
    float x = 132.0f + 6.0f * (float)(*slot % 20), y = 4.0f + 6.0f * (float)(*slot / 20);
    switch ((GLint)token) {
    case GL_POINT_TOKEN: glColor3f(1.0f, 1.0f, 1.0f); break;
    /* One colour for both line tokens: the spec resets the stipple counter at every
     * Begin and every GL_LINES segment, stippled or not, so softgl returns
     * LINE_RESET_TOKEN there; Mesa 22 never returns it, stippled or not. */
    case GL_LINE_TOKEN:
    case GL_LINE_RESET_TOKEN: glColor3f(1.0f, 1.0f, 0.0f); break;
    case GL_POLYGON_TOKEN: glColor3f(0.0f, 0.6f, 1.0f); break;
    case GL_PASS_THROUGH_TOKEN: glColor3f(1.0f, 0.0f, 1.0f); break;
    default: glColor3f(1.0f, 0.0f, 0.0f); break;
    }
    rect(x, y, x + 5.0f, y + 5.0f);
    (*slot)++;
}

static void feedback(void)
{
    static GLfloat fb[4096];
    GLint n, i = 0, slot = 0;

    glFeedbackBuffer(4096, GL_3D_COLOR, fb);
    glRenderMode(GL_FEEDBACK);
    feedback_scene();
    n = glRenderMode(GL_RENDER);

    window_projection();
    glEnable(GL_DEPTH_TEST);
    while (i < n) {
        GLfloat token = fb[i++];
        GLint k, count = 0;
        token_square(&slot, token);
        window_projection();
        switch ((GLint)token) {
        case GL_PASS_THROUGH_TOKEN:
            /* The marker's value as the height of a bar beside the strip. */
            glColor3f(1.0f, 0.0f, 1.0f);
            rect(250.0f, 4.0f, 252.0f, 4.0f + 10.0f * fb[i]);
            i++;
            continue;
        case GL_POINT_TOKEN: glBegin(GL_POINTS); count = 1; break;
        case GL_LINE_TOKEN:
        case GL_LINE_RESET_TOKEN: glBegin(GL_LINES); count = 2; break;
        case GL_POLYGON_TOKEN: glBegin(GL_POLYGON); count = (GLint)fb[i++]; break;
        default: i = n; continue;
        }
        for (k = 0; k < count && i + 7 <= n; k++, i += 7) {
            glColor4f(fb[i + 3], fb[i + 4], fb[i + 5], fb[i + 6]);
            glVertex3f(fb[i], fb[i + 1], fb[i + 2]);
        }
        glEnd();
    }
    glDisable(GL_DEPTH_TEST);
    /* The number of values as a bar. */
    glColor3f(0.5f, 1.0f, 0.5f);
    rect(132.0f, 100.0f, 132.0f + (float)n / 4.0f, 104.0f);
}

static void feedback_4d(void)
{
    static GLfloat fb[256];
    static const unsigned char white[3] = {255, 255, 255};
    GLuint tex;
    GLint n, i, k;

    /* A texture is bound and enabled while the triangle is fed back: the spec applies
     * the texture matrix to unit 0's coordinates whether texturing is on or not, Mesa
     * only when it is. */
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 1, 1, 0, GL_RGB, GL_UNSIGNED_BYTE, white);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glEnable(GL_TEXTURE_2D);
    glFeedbackBuffer(256, GL_4D_COLOR_TEXTURE, fb);
    glRenderMode(GL_FEEDBACK);
    glViewport(128, 28, 128, 64);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1.0, 1.0, -0.5, 0.5, 1.0, 5.0);
    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    glTranslatef(0.25f, 0.0f, 0.0f);
    glScalef(0.5f, 1.0f, 1.0f);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glColor3f(1.0f, 1.0f, 1.0f);
    glBegin(GL_TRIANGLES);
    glTexCoord2f(0.0f, 0.0f); glVertex3f(-1.5f, -0.9f, -1.5f);
    glTexCoord2f(1.5f, 0.0f); glVertex3f(1.5f, -0.9f, -1.5f);
    glTexCoord2f(0.5f, 1.0f); glVertex3f(0.0f, 1.0f, -4.0f);
    glEnd();
    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    n = glRenderMode(GL_RENDER);
    glDisable(GL_TEXTURE_2D);

    window_projection();
    i = 0;
    while (i < n && fb[i] == GL_POLYGON_TOKEN) {
        GLint count = (GLint)fb[i + 1];
        i += 2;
        glBegin(GL_POLYGON);
        for (k = 0; k < count && i + 12 <= n; k++, i += 12) {
            glColor3f(fb[i + 8], fb[i + 9], fb[i + 3] / 4.0f);
            glVertex2f(fb[i], fb[i + 1]);
        }
        glEnd();
    }
}

int main(int argc, char **argv)
{
    lecture_open(W, H);
    glClearColor(0.05f, 0.05f, 0.08f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    /* The selection scene itself, drawn for reference. */
    window_projection();
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, W, 0.0, H, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glColor3f(0.35f, 0.35f, 0.4f);
    named_quads();

    selection();
    feedback();
    feedback_4d();
    return lecture_close(argc, argv, "select_feedback");
}
