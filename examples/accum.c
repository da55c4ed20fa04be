/*
 * accum.c -- the accumulation buffer, the Red Book way.
 *
 * The accumulation buffer keeps colours at higher precision than the window and
 * can add up many renderings of a scene:
 *   left half:  full-scene antialiasing -- the scene drawn 8 times, each time moved
 *               by a sub-pixel jitter, glAccum(GL_ACCUM, 1/8) after each, then one
 *               glAccum(GL_RETURN, 1)
 *   right half: motion blur -- a spinning, moving bar; each frame the buffer is
 *               faded with glAccum(GL_MULT, 0.7) and the new frame added with
 *               glAccum(GL_ACCUM, 0.3), so older frames leave a fading trail
 *   bottom:     glAccum(GL_LOAD), GL_ADD and GL_RETURN with a value above 1 on
 *               a colour ramp, and a scissored glClear of the accumulation buffer
 * glScissor confines every accumulation operation to its half.
 */
#include "lecture.h"

/* The Red Book's 8-sample jitter table, in pixels. */
static const float jitter8[8][2] = {
    {0.5625f, 0.4375f}, {0.0625f, 0.9375f}, {0.3125f, 0.6875f}, {0.6875f, 0.8125f},
    {0.8125f, 0.1875f}, {0.9375f, 0.5625f}, {0.4375f, 0.0625f}, {0.1875f, 0.3125f},
};

static void scene(void)
{
    int i;
    glBegin(GL_TRIANGLES);
    glColor3f(1.0f, 0.8f, 0.2f);
    glVertex2f(10, 70);
    glVertex2f(118, 90);
    glVertex2f(30, 240);
    glColor3f(0.2f, 0.6f, 1.0f);
    glVertex2f(60, 100);
    glVertex2f(125, 250);
    glVertex2f(20, 200);
    glEnd();
    glColor3f(0.9f, 0.9f, 0.9f);
    glBegin(GL_TRIANGLE_FAN);
    glVertex2f(90, 170);
    /* A 12-gon from a table of cosines and sines: the same on every machine. */
    for (i = 0; i <= 12; i++) {
        static const float c[13] = {1, 0.8660254f, 0.5f, 0, -0.5f, -0.8660254f, -1,
                                    -0.8660254f, -0.5f, 0, 0.5f, 0.8660254f, 1};
        static const float s[13] = {0, 0.5f, 0.8660254f, 1, 0.8660254f, 0.5f, 0,
                                    -0.5f, -0.8660254f, -1, -0.8660254f, -0.5f, 0};
        glVertex2f(90 + 25 * c[i], 170 + 25 * s[i]);
    }
    glEnd();
}

static void ortho(float dx, float dy)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-dx, 256 - dx, -dy, 256 - dy, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

static void bar(int frame)
{
    /* A bar that moves right and turns 12 degrees a frame (angles of 0, 12, ...). */
    static const float c[8] = {1, 0.9781476f, 0.9135455f, 0.8090170f, 0.6691306f,
                               0.5f, 0.3090170f, 0.1045285f};
    static const float s[8] = {0, 0.2079117f, 0.4067366f, 0.5877853f, 0.7431448f,
                               0.8660254f, 0.9510565f, 0.9945219f};
    float cx = 150 + 10 * frame, cy = 170, hx = 30, hy = 6;
    float ux = hx * c[frame], uy = hx * s[frame], vx = -hy * s[frame], vy = hy * c[frame];
    glColor3f(1.0f, 0.3f, 0.3f);
    glBegin(GL_QUADS);
    glVertex2f(cx - ux - vx, cy - uy - vy);
    glVertex2f(cx + ux - vx, cy + uy - vy);
    glVertex2f(cx + ux + vx, cy + uy + vy);
    glVertex2f(cx - ux + vx, cy - uy + vy);
    glEnd();
}

int main(int argc, char **argv)
{
    int i;

    /* lecture_open, but with an accumulation buffer (16 bits a channel in Mesa). */
    lecture_w = lecture_h = 256;
    lecture_ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 16, NULL);
    lecture_pixels = calloc(256 * 256, 4);
    if (!lecture_ctx || !lecture_pixels ||
        !OSMesaMakeCurrent(lecture_ctx, lecture_pixels, GL_UNSIGNED_BYTE, 256, 256)) {
        fprintf(stderr, "accum: no context with an accumulation buffer\n");
        return 1;
    }

    glClearColor(0.05f, 0.05f, 0.1f, 1);
    glClearAccum(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT | GL_ACCUM_BUFFER_BIT);
    glEnable(GL_SCISSOR_TEST);

    /* Left: jittered antialiasing. */
    glScissor(0, 64, 128, 192);
    for (i = 0; i < 8; i++) {
        ortho(jitter8[i][0] - 0.5f, jitter8[i][1] - 0.5f);
        glClear(GL_COLOR_BUFFER_BIT);
        scene();
        glAccum(GL_ACCUM, 1.0f / 8);
    }
    glAccum(GL_RETURN, 1.0f);

    /* Right: motion blur. */
    ortho(0, 0);
    glScissor(128, 64, 128, 192);
    for (i = 0; i < 8; i++) {
        glClear(GL_COLOR_BUFFER_BIT);
        bar(i);
        glAccum(GL_MULT, 0.7f);
        glAccum(GL_ACCUM, 0.3f);
    }
    glAccum(GL_RETURN, 1.0f);

    /* Bottom: LOAD a ramp, ADD a constant, RETURN it brighter; clear one corner. */
    glScissor(0, 0, 256, 64);
    glBegin(GL_QUADS);
    glColor3f(0, 0, 0.2f);
    glVertex2f(0, 0);
    glColor3f(0.6f, 0.3f, 0.2f);
    glVertex2f(256, 0);
    glColor3f(0.6f, 0.6f, 0.2f);
    glVertex2f(256, 64);
    glColor3f(0, 0.3f, 0.2f);
    glVertex2f(0, 64);
    glEnd();
    glAccum(GL_LOAD, 1.0f);
    glScissor(128, 0, 128, 64);
    glAccum(GL_ADD, 0.1f);
    glScissor(0, 0, 256, 32);
    glAccum(GL_MULT, 0.5f);
    glScissor(200, 40, 40, 16);
    glClearAccum(0.5f, 0.0f, 0.5f, 1.0f);
    glClear(GL_ACCUM_BUFFER_BIT);
    glScissor(0, 0, 256, 64);
    glAccum(GL_RETURN, 1.5f);
    glDisable(GL_SCISSOR_TEST);

    return lecture_close(argc, argv, "accum");
}
