/*
 * bump_dot3.c -- bump mapping with GL_DOT3_RGB (texture_env_combine, GL 1.3).
 *
 * A normal map is computed from a height field (raised discs and a groove) and stored
 * as RGB = N * 0.5 + 0.5. Per vertex, the direction to a point light, in the surface's
 * tangent space, is put in the primary colour the same way. Unit 0 computes N . L with
 * GL_DOT3_RGB; unit 1 multiplies that by the surface's own picture (GL_MODULATE).
 * Two quads: the left lit from the upper left, the right from the lower right, so the
 * bumps visibly turn inside out.
 */
#include "lecture.h"
#include <math.h>

#define S 64

static float height(int x, int y)
{
    float h = 0;
    int i;
    static const int cx[3] = {18, 44, 30}, cy[3] = {20, 22, 46};
    for (i = 0; i < 3; i++) {
        float dx = (float)(x - cx[i]), dy = (float)(y - cy[i]);
        float d = sqrtf(dx * dx + dy * dy);
        if (d < 10)
            h += 4.0f * cosf(d / 10 * 1.5707963f);
    }
    if (y > 6 && y < 10)
        h -= 2.0f; /* a groove */
    return h;
}

static void quad(float x0, float lx, float ly)
{
    int i;
    static const float cs[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    glBegin(GL_QUADS);
    for (i = 0; i < 4; i++) {
        float px = x0 + cs[i][0] * 110, py = 20 + cs[i][1] * 110;
        /* Light at (lx, ly, 60) in window space; the quad's tangent space is the window's. */
        float vx = lx - px, vy = ly - py, vz = 60, n = sqrtf(vx * vx + vy * vy + vz * vz);
        glColor3f(vx / n * 0.5f + 0.5f, vy / n * 0.5f + 0.5f, vz / n * 0.5f + 0.5f);
        glMultiTexCoord2f(GL_TEXTURE0, cs[i][0], cs[i][1]);
        glMultiTexCoord2f(GL_TEXTURE1, cs[i][0], cs[i][1]);
        glVertex2f(px, py);
    }
    glEnd();
}

int main(int argc, char **argv)
{
    static unsigned char normals[S * S * 3], picture[S * S * 3];
    GLuint tex[2];
    int x, y;

    lecture_open(256, 160);
    for (y = 0; y < S; y++)
        for (x = 0; x < S; x++) {
            float dx = height((x + 1) % S, y) - height((x + S - 1) % S, y);
            float dy = height(x, (y + 1) % S) - height(x, (y + S - 1) % S);
            float nx = -dx, ny = -dy, nz = 2, n = sqrtf(nx * nx + ny * ny + nz * nz);
            unsigned char *p = normals + 3 * (y * S + x);
            p[0] = (unsigned char)(127.5f + 127.5f * nx / n);
            p[1] = (unsigned char)(127.5f + 127.5f * ny / n);
            p[2] = (unsigned char)(127.5f + 127.5f * nz / n);
        }
    make_test_picture(picture, S, S);

    glGenTextures(2, tex);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, S, S, 0, GL_RGB, GL_UNSIGNED_BYTE, normals);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE);
    glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_DOT3_RGB);
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_RGB, GL_TEXTURE);
    glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND0_RGB, GL_SRC_COLOR);
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE1_RGB, GL_PRIMARY_COLOR);
    glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND1_RGB, GL_SRC_COLOR);

    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_2D, tex[1]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, S, S, 0, GL_RGB, GL_UNSIGNED_BYTE, picture);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);

    glClearColor(0.1f, 0.1f, 0.1f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluOrtho2D(0, 256, 0, 160);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    quad(12, 0, 160);
    quad(134, 256, 0);
    return lecture_close(argc, argv, "bump_dot3");
}
