/*
 * points_lines.c -- how points and lines become pixels.
 *
 * Six rows, bottom to top:
 *   1. square points of sizes 1..8 (glPointSize), at pixel centres and off them
 *   2. round, antialiased points (GL_POINT_SMOOTH): coverage goes to alpha and
 *      blending softens the rim
 *   3. point sizes that shrink with the distance from the eye
 *      (glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION)), clamped by
 *      GL_POINT_SIZE_MIN / GL_POINT_SIZE_MAX
 *   4. fans of lines of widths 1..6 (glLineWidth): x-major lines widen in y,
 *      y-major ones in x
 *   5. stippled lines (glLineStipple): patterns, repeat factors, a strip whose
 *      pattern runs on around its corners, a wide stippled line
 *   6. antialiased lines (GL_LINE_SMOOTH) of widths 1, 2 and 3.5
 */
#define GL_GLEXT_PROTOTYPES
#include "lecture.h"
#include <math.h>

static void fan_of_lines(float cx, float cy, float r, int n)
{
    int i;
    glBegin(GL_LINES);
    for (i = 0; i < n; i++) {
        float a = 0.2f + 3.14159265f * i / n;
        glColor3f(1.0f, 0.5f + 0.5f * cosf(a), 0.5f + 0.5f * sinf(a));
        glVertex2f(cx, cy);
        glVertex2f(cx + r * cosf(a), cy + r * sinf(a));
    }
    glEnd();
}

int main(int argc, char **argv)
{
    static const GLushort patterns[4] = { 0x00ff, 0x0f0f, 0x3333, 0x1c47 };
    float atten[3] = { 0.0f, 0.0f, 0.02f };
    int i;

    lecture_open(256, 256);
    glClearColor(0.1f, 0.1f, 0.15f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 256, 0, 256, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    /* 1. square points; the second of each pair sits off the pixel centre */
    for (i = 1; i <= 8; i++) {
        glPointSize((float)i);
        glBegin(GL_POINTS);
        glColor3f(1, 1, 0.3f);
        glVertex2f(16.0f + 28 * (i - 1) + 0.5f, 14.5f);
        glColor3f(0.3f, 1, 1);
        glVertex2f(16.0f + 28 * (i - 1) + 0.3f, 30.8f);
        glEnd();
    }

    /* 2. smooth points of sizes 1..8 and 12, blended */
    glEnable(GL_POINT_SMOOTH);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    for (i = 1; i <= 8; i++) {
        glPointSize(i + 0.5f);
        glBegin(GL_POINTS);
        glColor3f(1, 0.6f, 0.2f);
        glVertex2f(16.0f + 28 * (i - 1) + 0.25f, 52.6f);
        glEnd();
    }
    glDisable(GL_POINT_SMOOTH);
    glDisable(GL_BLEND);

    /* 3. attenuated points along a row that recedes from the eye */
    glMatrixMode(GL_PROJECTION);
    glPushMatrix();
    glLoadIdentity();
    glFrustum(-1, 1, -1, 1, 1, 100);
    glMatrixMode(GL_MODELVIEW);
    glViewport(0, 64, 256, 40);
    glPointSize(24);
    glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, atten);
    glPointParameterf(GL_POINT_SIZE_MIN, 2);
    glPointParameterf(GL_POINT_SIZE_MAX, 14);
    glBegin(GL_POINTS);
    for (i = 0; i < 12; i++) {
        float z = -1.5f - 1.6f * i;
        glColor3f(0.4f + 0.05f * i, 1 - 0.06f * i, 0.5f);
        glVertex3f((-0.9f + 0.15f * i) * -z, 0, z);
    }
    glEnd();
    atten[0] = 1;
    atten[2] = 0;
    glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, atten);
    glPointParameterf(GL_POINT_SIZE_MIN, 0);
    glPointParameterf(GL_POINT_SIZE_MAX, 255);
    glPointSize(1);
    glMatrixMode(GL_PROJECTION);
    glPopMatrix();
    glMatrixMode(GL_MODELVIEW);
    glViewport(0, 0, 256, 256);

    /* 4. widths 1..6 */
    for (i = 1; i <= 6; i++) {
        glLineWidth((float)i);
        fan_of_lines(8.0f + 41 * (i - 1) + 0.3f, 108.4f, 34, 5);
    }
    glLineWidth(1);

    /* 5. stipple */
    glEnable(GL_LINE_STIPPLE);
    glColor3f(0.9f, 0.9f, 0.9f);
    for (i = 0; i < 4; i++) {
        glLineStipple(1 + i, patterns[i]);
        glBegin(GL_LINES);
        glVertex2f(8.5f, 150.5f + 5 * i);
        glVertex2f(120.5f, 150.5f + 5 * i);
        glEnd();
    }
    glLineStipple(2, 0x33ff);
    glColor3f(1, 0.4f, 0.4f);
    glBegin(GL_LINE_LOOP);
    glVertex2f(135.5f, 148.5f);
    glVertex2f(195.5f, 152.5f);
    glVertex2f(190.5f, 172.5f);
    glVertex2f(140.5f, 168.5f);
    glEnd();
    glLineStipple(3, 0x0f3f);
    glLineWidth(3);
    glColor3f(0.4f, 0.6f, 1);
    glBegin(GL_LINE_STRIP);
    glVertex2f(205.5f, 148.5f);
    glVertex2f(248.5f, 160.5f);
    glVertex2f(210.5f, 174.5f);
    glEnd();
    glLineWidth(1);
    glDisable(GL_LINE_STIPPLE);

    /* 6. smooth lines */
    glEnable(GL_LINE_SMOOTH);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    {
        static const float widths[3] = { 1.0f, 2.0f, 3.5f };
        for (i = 0; i < 3; i++) {
            glLineWidth(widths[i]);
            fan_of_lines(12.0f + 84 * i, 190.0f, 70, 7);
        }
    }
    glLineWidth(1);
    glDisable(GL_LINE_SMOOTH);
    glDisable(GL_BLEND);

    return lecture_close(argc, argv, "points_lines");
}
