/*
 * depth_of_field.c -- the Red Book's accumulation-buffer depth of field.
 *
 * Five lit boxes stand at different depths. The scene is drawn eight times, each
 * time through a perspective whose eye is moved a little in x and y (the 8-sample
 * jitter table scaled to an aperture) while the frustum is sheared so that the
 * plane at the focus distance stays put; each rendering is added with
 * glAccum(GL_ACCUM, 1/8) and the sum returned with glAccum(GL_RETURN, 1).
 * The box at the focus distance stays sharp, nearer and farther ones blur.
 */
#include "lecture.h"
#include <math.h>

static const float jitter8[8][2] = {
    {-0.334818f, 0.435331f}, {0.286438f, -0.393495f}, {0.459462f, 0.141540f},
    {-0.414498f, -0.192829f}, {-0.183790f, 0.082102f}, {-0.079263f, -0.317383f},
    {0.102254f, 0.299133f}, {0.164216f, -0.054399f},
};

/* glFrustum with the eye moved by (eyedx, eyedy) and the image kept fixed at
 * distance `focus` (the Red Book's accFrustum without pixel jitter). */
static void acc_perspective(double fovy, double aspect, double znear, double zfar,
                            double eyedx, double eyedy, double focus)
{
    double top = znear * tan(fovy * M_PI / 360.0), right = top * aspect;
    double dx = -eyedx * znear / focus, dy = -eyedy * znear / focus;
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-right + dx, right + dx, -top + dy, top + dy, znear, zfar);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef((float)-eyedx, (float)-eyedy, 0);
}

/* A unit cube as six quads with face normals. */
static void cube(void)
{
    static const float n[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    static const int f[6][4] = {{1, 5, 7, 3}, {4, 0, 2, 6}, {2, 3, 7, 6}, {4, 5, 1, 0}, {0, 1, 3, 2}, {5, 4, 6, 7}};
    int i, k;
    glBegin(GL_QUADS);
    for (i = 0; i < 6; i++) {
        glNormal3fv(n[i]);
        for (k = 0; k < 4; k++) {
            int v = f[i][k];
            glVertex3f(v & 1 ? 0.5f : -0.5f, v & 2 ? 0.5f : -0.5f, v & 4 ? -0.5f : 0.5f);
        }
    }
    glEnd();
}

static void box(float x, float y, float z, const GLfloat *color)
{
    glPushMatrix();
    glTranslatef(x, y, z);
    glRotatef(30, 1, 0, 0);
    glRotatef(40, 0, 1, 0);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, color);
    cube();
    glPopMatrix();
}

static void scene(void)
{
    static const GLfloat c[5][4] = {
        {0.9f, 0.3f, 0.2f, 1}, {0.9f, 0.8f, 0.2f, 1}, {0.3f, 0.9f, 0.3f, 1},
        {0.2f, 0.5f, 0.9f, 1}, {0.8f, 0.3f, 0.9f, 1},
    };
    int i;
    for (i = 0; i < 5; i++)
        box(-2.2f + 1.1f * i, -0.3f + 0.15f * i, -3.0f - 1.5f * i, c[i]);
}

int main(int argc, char **argv)
{
    static const GLfloat position[] = {0, 3, 3, 0}, white[] = {1, 1, 1, 1};
    static const GLfloat spec[] = {0.6f, 0.6f, 0.6f, 1};
    int j;

    lecture_w = 320;
    lecture_h = 240;
    lecture_ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 16, NULL);
    lecture_pixels = calloc((size_t)lecture_w * lecture_h, 4);
    if (!lecture_ctx || !lecture_pixels ||
        !OSMesaMakeCurrent(lecture_ctx, lecture_pixels, GL_UNSIGNED_BYTE, lecture_w, lecture_h)) {
        fprintf(stderr, "no context with an accumulation buffer\n");
        return 1;
    }
    glViewport(0, 0, lecture_w, lecture_h);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, position);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
    glMaterialfv(GL_FRONT, GL_SPECULAR, spec);
    glMaterialf(GL_FRONT, GL_SHININESS, 30);
    glClearColor(0.15f, 0.15f, 0.2f, 1);
    glClearAccum(0, 0, 0, 0);
    glClear(GL_ACCUM_BUFFER_BIT);
    for (j = 0; j < 8; j++) {
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        /* Focus on the middle box, 6 units away; aperture 0.25. */
        acc_perspective(45.0, (double)lecture_w / lecture_h, 1.0, 20.0,
                        0.25 * jitter8[j][0], 0.25 * jitter8[j][1], 6.0);
        scene();
        glAccum(GL_ACCUM, 0.125f);
    }
    glAccum(GL_RETURN, 1.0f);
    return lecture_close(argc, argv, "depth_of_field");
}
