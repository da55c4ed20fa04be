/*
 * lit_spheres.c -- the lighting equation on six spheres.
 *
 * Each sphere is our own triangle strips with a unit normal per vertex (no GLU
 * quadrics). Top row, left to right:
 *   - a red plastic sphere under a white directional light (diffuse + a sharp
 *     specular highlight, shininess 60),
 *   - a green sphere lit by a positional light close to it, with linear and
 *     quadratic attenuation, seen by a local viewer,
 *   - a white sphere under a blue spotlight (cutoff 12 degrees, exponent 8) and a
 *     dim red fill light: the spot's disc is sharp-edged.
 * Bottom row:
 *   - GL_COLOR_MATERIAL: the diffuse colour follows glColor, changed per stack
 *     (a rainbow from pole to pole), with a yellow emission on top via glMaterial,
 *   - an egg: the sphere scaled (1.5, 0.8, 1) -- the modelview's non-uniform scale
 *     would shear the normals, GL_NORMALIZE makes them unit length again,
 *   - a small sphere scaled uniformly by 0.6 with GL_RESCALE_NORMAL, flat-shaded:
 *     every facet takes the colour lit at its last vertex.
 */
#include <math.h>
#include "lecture.h"

#define PI 3.14159265358979

/* A unit sphere from `stacks` strips of `slices` quads; `rainbow` sets a colour per
 * stack (for GL_COLOR_MATERIAL). */
static void sphere(int stacks, int slices, int rainbow)
{
    int i, j;
    for (i = 0; i < stacks; i++) {
        double t0 = PI * i / stacks, t1 = PI * (i + 1) / stacks;
        glBegin(GL_TRIANGLE_STRIP);
        for (j = 0; j <= slices; j++) {
            double p = 2 * PI * j / slices;
            int k;
            for (k = 0; k < 2; k++) {
                double t = k ? t0 : t1; /* lower stack first: counter-clockwise from outside */
                float x = (float)(sin(t) * cos(p)), y = (float)cos(t), z = (float)(sin(t) * sin(p));
                if (rainbow) {
                    double h = (double)(i + 1 - k) / stacks;
                    glColor3f((float)(0.5 + 0.5 * cos(2 * PI * h)),
                              (float)(0.5 + 0.5 * cos(2 * PI * (h - 1.0 / 3))),
                              (float)(0.5 + 0.5 * cos(2 * PI * (h - 2.0 / 3))));
                }
                glNormal3f(x, y, z);
                glVertex3f(x, y, z);
            }
        }
        glEnd();
    }
}

static void material(const float *ambient, const float *diffuse, const float *specular,
                     float shininess)
{
    static const float black[4] = {0, 0, 0, 1};
    glMaterialfv(GL_FRONT, GL_AMBIENT, ambient);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, diffuse);
    glMaterialfv(GL_FRONT, GL_SPECULAR, specular);
    glMaterialfv(GL_FRONT, GL_EMISSION, black);
    glMaterialf(GL_FRONT, GL_SHININESS, shininess);
}

static void only_light(int n)
{
    int i;
    for (i = 0; i < 8; i++) {
        if (i == n)
            glEnable(GL_LIGHT0 + i);
        else
            glDisable(GL_LIGHT0 + i);
    }
}

int main(int argc, char **argv)
{
    static const float white[4] = {1, 1, 1, 1}, dim[4] = {0.1f, 0.1f, 0.1f, 1};
    static const float red[4] = {0.8f, 0.1f, 0.1f, 1}, green[4] = {0.2f, 0.8f, 0.3f, 1};
    static const float grey[4] = {0.9f, 0.9f, 0.9f, 1}, half[4] = {0.5f, 0.5f, 0.5f, 1};
    static const float blue[4] = {0.3f, 0.5f, 1, 1}, fill[4] = {0.35f, 0.05f, 0.05f, 1};
    static const float yellow[4] = {0.25f, 0.2f, 0, 1}, black[4] = {0, 0, 0, 1};
    float pos[4];

    lecture_open(384, 256);
    glClearColor(0.08f, 0.08f, 0.12f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1.5, 1.5, -1, 1, 2, 20);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0, 0, -6);

    /* Light 0: directional, from the upper left front; given in eye space. */
    pos[0] = -1; pos[1] = 1; pos[2] = 1; pos[3] = 0;
    glPushMatrix();
    glLoadIdentity();
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glPopMatrix();

    /* 1: red plastic, directional light. */
    only_light(0);
    material(dim, red, white, 60);
    glPushMatrix();
    glTranslatef(-2.6f, 1.3f, 0);
    sphere(24, 32, 0);
    glPopMatrix();

    /* 2: positional light right of the green sphere, attenuated; local viewer. */
    only_light(1);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE);
    glLightfv(GL_LIGHT1, GL_DIFFUSE, white);
    glLightfv(GL_LIGHT1, GL_SPECULAR, white);
    glLightf(GL_LIGHT1, GL_CONSTANT_ATTENUATION, 0.5f);
    glLightf(GL_LIGHT1, GL_LINEAR_ATTENUATION, 0.2f);
    glLightf(GL_LIGHT1, GL_QUADRATIC_ATTENUATION, 0.1f);
    pos[0] = 1.2f; pos[1] = 2.0f; pos[2] = 1.5f; pos[3] = 1; /* object space of this sphere */
    glPushMatrix();
    glTranslatef(0, 1.3f, 0);
    glLightfv(GL_LIGHT1, GL_POSITION, pos);
    material(dim, green, half, 20);
    sphere(24, 32, 0);
    glPopMatrix();
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_FALSE);

    /* 3: a spotlight from the front, aimed at the sphere, and a dim fill light. */
    only_light(2);
    glEnable(GL_LIGHT3);
    glLightfv(GL_LIGHT2, GL_DIFFUSE, blue);
    glLightfv(GL_LIGHT2, GL_SPECULAR, white);
    glLightf(GL_LIGHT2, GL_SPOT_CUTOFF, 12);
    glLightf(GL_LIGHT2, GL_SPOT_EXPONENT, 8);
    glLightfv(GL_LIGHT3, GL_DIFFUSE, fill);
    pos[0] = 1; pos[1] = -1; pos[2] = 0.5f; pos[3] = 0;
    glLightfv(GL_LIGHT3, GL_POSITION, pos);
    glPushMatrix();
    glTranslatef(2.6f, 1.3f, 0);
    {
        float spot_pos[4] = {0.4f, 0.5f, 3, 1}, spot_dir[3] = {-0.4f, -0.5f, -3};
        glLightfv(GL_LIGHT2, GL_POSITION, spot_pos);
        glLightfv(GL_LIGHT2, GL_SPOT_DIRECTION, spot_dir);
    }
    material(dim, grey, white, 40);
    sphere(32, 48, 0);
    glPopMatrix();
    glDisable(GL_LIGHT3);

    /* 4: colour material tracks glColor for the diffuse colour; emission by glMaterial. */
    only_light(0);
    material(dim, grey, half, 30);
    glMaterialfv(GL_FRONT, GL_EMISSION, yellow);
    glColorMaterial(GL_FRONT, GL_DIFFUSE);
    glEnable(GL_COLOR_MATERIAL);
    glPushMatrix();
    glTranslatef(-2.6f, -1.2f, 0);
    glRotatef(20, 0, 0, 1);
    sphere(16, 32, 1);
    glPopMatrix();
    glDisable(GL_COLOR_MATERIAL);
    glMaterialfv(GL_FRONT, GL_EMISSION, black);

    /* 5: a non-uniformly scaled sphere with GL_NORMALIZE. */
    glEnable(GL_NORMALIZE);
    material(dim, blue, white, 25);
    glPushMatrix();
    glTranslatef(0, -1.2f, 0);
    glRotatef(-30, 0, 0, 1);
    glScalef(1.5f, 0.8f, 1);
    sphere(24, 32, 0);
    glPopMatrix();
    glDisable(GL_NORMALIZE);

    /* 6: uniformly scaled with GL_RESCALE_NORMAL, flat shading. */
    glEnable(GL_RESCALE_NORMAL);
    glShadeModel(GL_FLAT);
    material(dim, red, white, 10);
    glPushMatrix();
    glTranslatef(2.6f, -1.2f, 0);
    glScalef(0.6f, 0.6f, 0.6f);
    glRotatef(30, 1, 0, 0);
    sphere(10, 16, 0);
    glPopMatrix();
    glShadeModel(GL_SMOOTH);
    glDisable(GL_RESCALE_NORMAL);

    return lecture_close(argc, argv, "lit_spheres");
}
