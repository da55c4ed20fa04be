/*
 * two_sided.c -- two-sided lighting and the separate specular colour.
 *
 * Left: an open tube, cut lengthwise, tilted towards us so we see its outside and,
 * through the cut, its inside. With GL_LIGHT_MODEL_TWO_SIDE the back faces (the
 * inside) are lit with the back material and the reversed normal: orange outside,
 * teal inside. Facing is decided per triangle after clipping, so the side colours
 * switch exactly where the surface turns away from us.
 * Right: a checkered, textured sphere in GL_MODULATE mode. Top half of the image:
 * GL_SEPARATE_SPECULAR_COLOR -- the highlight is added after texturing and stays
 * white on the dark squares. Bottom half: GL_SINGLE_COLOR -- the highlight is part
 * of the colour the texture modulates, so the dark squares swallow it.
 */
#include <math.h>
#include "lecture.h"

#define PI 3.14159265358979

static void tube(void)
{
    int i, j;
    for (i = 0; i < 12; i++) {
        float y0 = -1.2f + 0.2f * i, y1 = y0 + 0.2f;
        glBegin(GL_TRIANGLE_STRIP);
        for (j = 0; j <= 40; j++) {
            /* 300 degrees of a circle: a 60 degree slit along its length */
            double a = PI / 3 + (5 * PI / 3) * j / 40;
            float x = (float)cos(a), z = (float)sin(a);
            glNormal3f(x, 0, z);
            glVertex3f(x, y0, z);
            glVertex3f(x, y1, z);
        }
        glEnd();
    }
}

static void sphere(int stacks, int slices)
{
    int i, j, k;
    for (i = 0; i < stacks; i++) {
        glBegin(GL_TRIANGLE_STRIP);
        for (j = 0; j <= slices; j++) {
            double p = 2 * PI * j / slices;
            for (k = 0; k < 2; k++) { /* lower stack first: counter-clockwise from outside */
                double t = PI * (i + 1 - k) / stacks;
                float x = (float)(sin(t) * cos(p)), y = (float)cos(t), z = (float)(sin(t) * sin(p));
                glTexCoord2f((float)j / slices * 4, (float)(i + 1 - k) / stacks * 2);
                glNormal3f(x, y, z);
                glVertex3f(x, y, z);
            }
        }
        glEnd();
    }
}

int main(int argc, char **argv)
{
    static const unsigned char dark[3] = {30, 30, 60}, light[3] = {230, 220, 160};
    static unsigned char checker[32 * 32 * 3];
    static const float orange[4] = {1, 0.5f, 0.1f, 1}, teal[4] = {0.1f, 0.7f, 0.7f, 1};
    static const float white[4] = {1, 1, 1, 1}, amb[4] = {0.15f, 0.15f, 0.15f, 1};
    static const float sun[4] = {0.5f, 0.8f, 1, 0}, lamp[4] = {0, 0, 2, 1};
    static const float lamp_colour[4] = {0.6f, 0.6f, 0.6f, 1};
    GLuint tex;

    lecture_open(320, 240);
    glClearColor(0.2f, 0.2f, 0.25f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(40, 320.0 / 240.0, 1, 20);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0, 0.3, 6, 0, 0, 0, 0, 1, 0);

    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
    glLightfv(GL_LIGHT0, GL_POSITION, sun);
    glLightfv(GL_LIGHT1, GL_POSITION, lamp);
    glLightfv(GL_LIGHT1, GL_DIFFUSE, lamp_colour);
    glLightfv(GL_LIGHT1, GL_SPECULAR, lamp_colour);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, amb);

    /* The tube: different materials front and back, two-sided lighting. */
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, orange);
    glMaterialfv(GL_BACK, GL_AMBIENT_AND_DIFFUSE, teal);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, white);
    glMaterialf(GL_FRONT, GL_SHININESS, 50);
    glMaterialf(GL_BACK, GL_SHININESS, 10);
    glPushMatrix();
    glTranslatef(-1.3f, 0, 0);
    glRotatef(35, 1, 0, 0);
    glRotatef(-60, 0, 1, 0);
    glRotatef(15, 0, 0, 1);
    tube();
    glPopMatrix();
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_FALSE);

    /* The textured sphere, twice: separate specular on top, single colour below. */
    make_checker(checker, 32, 32, 4, dark, light);
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 32, 32, 0, GL_RGB, GL_UNSIGNED_BYTE, checker);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glEnable(GL_TEXTURE_2D);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, white);
    glMaterialf(GL_FRONT, GL_SHININESS, 30);

    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
    glPushMatrix();
    glTranslatef(1.5f, 0.8f, 0);
    glScalef(0.75f, 0.75f, 0.75f);
    glEnable(GL_RESCALE_NORMAL);
    glRotatef(20, 1, 0, 0);
    sphere(16, 32);
    glPopMatrix();

    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SINGLE_COLOR);
    glPushMatrix();
    glTranslatef(1.5f, -0.9f, 0);
    glScalef(0.75f, 0.75f, 0.75f);
    glRotatef(20, 1, 0, 0);
    sphere(16, 32);
    glPopMatrix();

    return lecture_close(argc, argv, "two_sided");
}
