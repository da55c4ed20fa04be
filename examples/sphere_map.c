/*
 * sphere_map.c -- texture coordinates for a sphere from polar coordinates.
 *
 * A point on a sphere with centre c and radius R is
 *   x = x_c + R cos(phi) sin(theta),  y = y_c + R sin(phi) sin(theta),  z = z_c + R cos(phi)
 * and back again (the lecture's formulas)
 *   phi   = arccos((z - z_c) / R)            in [0, pi]
 *   theta = atan2(y - y_c, x - x_c)          in [-pi, pi]
 *   u     = phi / (2 pi),   v = (pi - theta) / pi
 * We tessellate the sphere into quads and compute (u, v) for every vertex from
 * its position alone, as one would for a mesh read from a file. Two places need
 * care: where theta jumps from pi to -pi (v from 0 to 2) and at the poles (theta
 * is undefined there); see fix_up() below. GL_REPEAT wraps v in [0, 2].
 */
#include "lecture.h"
#include <math.h>

#ifndef M_PI /* not in strict ISO C */
#define M_PI 3.14159265358979323846
#endif

#define STACKS 18
#define SLICES 36

static const double C[3] = {0.25, -0.5, 0.1}; /* the centre c */
static const double R = 1.5;                  /* the radius */

/* The lecture's formula: texture coordinates of a point p on the sphere. */
static void sphere_uv(const double p[3], double uv[2])
{
    double phi = acos((p[2] - C[2]) / R);
    double theta = atan2(p[1] - C[1], p[0] - C[0]);
    uv[0] = phi / (2 * M_PI);
    uv[1] = (M_PI - theta) / M_PI;
}

/* One quad's corners: across the seam some v are near 0 and others near 2, so we
 * lift the small ones by 2 (the same texel, under GL_REPEAT). At a pole theta
 * means nothing; the pole corner takes the mean v of the other corners. */
static void fix_up(double uv[4][2], const int pole[4])
{
    double lo = 9, hi = -9, sum = 0;
    int i, n = 0;
    for (i = 0; i < 4; i++) {
        if (pole[i])
            continue;
        lo = uv[i][1] < lo ? uv[i][1] : lo;
        hi = uv[i][1] > hi ? uv[i][1] : hi;
    }
    for (i = 0; i < 4; i++) {
        if (pole[i])
            continue;
        if (hi - lo > 1 && uv[i][1] < 1)
            uv[i][1] += 2;
        sum += uv[i][1];
        n++;
    }
    for (i = 0; i < 4; i++)
        if (pole[i])
            uv[i][1] = sum / n;
}

static void sphere_point(int stack, int slice, double p[3])
{
    double phi = M_PI * stack / STACKS, theta = 2 * M_PI * slice / SLICES - M_PI;
    p[0] = C[0] + R * cos(theta) * sin(phi);
    p[1] = C[1] + R * sin(theta) * sin(phi);
    p[2] = C[2] + R * cos(phi);
}

int main(int argc, char **argv)
{
    static unsigned char picture[128 * 128 * 3];
    GLuint tex;
    int i, j, k;

    lecture_open(256, 256);
    make_test_picture(picture, 128, 128);
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 128, 128, 0, GL_RGB, GL_UNSIGNED_BYTE, picture);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
    glTexEnvf(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_2D);

    glClearColor(0.05f, 0.05f, 0.15f, 1);
    glClearDepth(1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(40, 1, 1, 20);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(C[0] + 5, C[1] - 1.5, C[2] + 2,  C[0], C[1], C[2],  0, 0, 1); /* z is up */
    glTranslated(C[0], C[1], C[2]); /* turn the sphere about its own centre */
    glRotatef(35, 0, 0, 1);
    glRotatef(-25, 1, 0, 0);
    glTranslated(-C[0], -C[1], -C[2]);

    glBegin(GL_TRIANGLES); /* each quad as two triangles, split the same way everywhere */
    for (i = 0; i < STACKS; i++) {
        for (j = 0; j < SLICES; j++) {
            static const int di[4] = {0, 1, 1, 0}, dj[4] = {0, 0, 1, 1};
            static const int corner[6] = {0, 1, 2, 0, 2, 3};
            double p[4][3], uv[4][2];
            int pole[4];
            for (k = 0; k < 4; k++) {
                int stack = i + di[k];
                sphere_point(stack, j + dj[k], p[k]);
                sphere_uv(p[k], uv[k]);
                pole[k] = stack == 0 || stack == STACKS;
            }
            fix_up(uv, pole);
            for (k = 0; k < 6; k++) {
                glTexCoord2d(uv[corner[k]][0], uv[corner[k]][1]);
                glVertex3dv(p[corner[k]]);
            }
        }
    }
    glEnd();

    return lecture_close(argc, argv, "sphere_map");
}
