/*
 * env_cube.c -- environment mapping with a cube map: a skybox and reflective objects.
 *
 * The environment is a cube map whose six faces are painted as a small world: a sky
 * gradient above, ground below, and four walls with coloured windows. It is drawn
 * twice:
 *   - as the skybox: a large cube around the eye whose texture coordinates are the
 *     directions of its own vertices (so each face shows the face of the map it faces),
 *   - as reflections: a cube and a sphere with GL_REFLECTION_MAP texture coordinate
 *     generation on s, t and r, so the map is looked up by the reflected view ray
 *     (spec 2.11.4). The texture matrix turns the reflection vectors from eye space
 *     back into world space, so the reflections agree with the skybox as the camera
 *     moves, the way every cube-map environment mapping program has to.
 */
#include "lecture.h"
#include <math.h>

#define F 32
#define PI 3.14159265358979f

static void paint_face(int f, unsigned char *img)
{
    int x, y;
    for (y = 0; y < F; y++)
        for (x = 0; x < F; x++) {
            unsigned char *p = img + 3 * (y * F + x);
            int r, g, b;
            if (f == 2) { /* +Y: sky, lighter towards the middle */
                int d = abs(x - F / 2) + abs(y - F / 2);
                r = 120 + 3 * (F - d); g = 160 + 2 * (F - d); b = 240;
            } else if (f == 3) { /* -Y: ground, a checker of grass */
                int on = ((x / 4) + (y / 4)) & 1;
                r = on ? 60 : 90; g = on ? 140 : 110; b = 40;
            } else { /* walls: a horizon, windows in the face's own colour */
                static const int wall[4][3] = {{220, 90, 70}, {70, 200, 220}, {0}, {0}};
                int k = f < 2 ? f : f - 2;
                int base[3] = {200, 190, 170};
                int win = (x % 8 >= 2 && x % 8 < 6 && y >= 10 && y < 22 && (y % 6) < 4);
                if (k == 2) { base[0] = 180; base[1] = 200; base[2] = 120; }
                if (k == 3) { base[0] = 150; base[1] = 140; base[2] = 200; }
                r = base[0]; g = base[1]; b = base[2];
                if (win) {
                    r = k < 2 ? wall[k][0] : 250; g = k < 2 ? wall[k][1] : 230; b = k < 2 ? wall[k][2] : 80;
                }
                if (y < 6) { r /= 2; g /= 2; b /= 2; } /* the foot of the walls */
            }
            p[0] = clamp255(r); p[1] = clamp255(g); p[2] = clamp255(b);
        }
}

static void cube(float s, int with_dirs)
{
    static const float n[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    int f, i;
    glBegin(GL_QUADS);
    for (f = 0; f < 6; f++) {
        float a[3] = {n[f][1], n[f][2], n[f][0]}, b[3];
        b[0] = n[f][1] * a[2] - n[f][2] * a[1];
        b[1] = n[f][2] * a[0] - n[f][0] * a[2];
        b[2] = n[f][0] * a[1] - n[f][1] * a[0];
        glNormal3fv(n[f]);
        for (i = 0; i < 4; i++) {
            float u = (i == 1 || i == 2) ? 1 : -1, v = i >= 2 ? 1 : -1, p[3];
            int k;
            for (k = 0; k < 3; k++)
                p[k] = n[f][k] + u * a[k] + v * b[k];
            if (with_dirs)
                glTexCoord3fv(p);
            glVertex3f(s * p[0], s * p[1], s * p[2]);
        }
    }
    glEnd();
}

static void sphere(float r)
{
    int i, j;
    for (i = 0; i < 16; i++) {
        float a0 = PI * i / 16 - PI / 2, a1 = PI * (i + 1) / 16 - PI / 2;
        glBegin(GL_TRIANGLE_STRIP);
        for (j = 0; j <= 32; j++) {
            float b = 2 * PI * j / 32;
            glNormal3f(cosf(a1) * cosf(b), sinf(a1), cosf(a1) * sinf(b));
            glVertex3f(r * cosf(a1) * cosf(b), r * sinf(a1), r * cosf(a1) * sinf(b));
            glNormal3f(cosf(a0) * cosf(b), sinf(a0), cosf(a0) * sinf(b));
            glVertex3f(r * cosf(a0) * cosf(b), r * sinf(a0), r * cosf(a0) * sinf(b));
        }
        glEnd();
    }
}

int main(int argc, char **argv)
{
    static unsigned char faces[6][F * F * 3];
    GLuint tex;
    GLfloat view[16];
    int f, i, j;

    lecture_open(256, 256);
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_CUBE_MAP, tex);
    for (f = 0; f < 6; f++) {
        paint_face(f, faces[f]);
        glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + f, 0, GL_RGB, F, F, 0, GL_RGB,
                     GL_UNSIGNED_BYTE, faces[f]);
    }
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_CUBE_MAP);

    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(70, 1, 0.1, 50);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glRotatef(12, 1, 0, 0);  /* looking a little down */
    glRotatef(-35, 0, 1, 0); /* and to the side */
    glGetFloatv(GL_MODELVIEW_MATRIX, view);

    /* The skybox: around the eye, no depth writes, directions as coordinates. */
    glDepthMask(GL_FALSE);
    cube(10, 1);
    glDepthMask(GL_TRUE);

    /* Reflections: eye-space reflection vectors, turned back into world space by the
     * transpose of the view's rotation (its inverse). */
    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    {
        GLfloat inv[16];
        for (i = 0; i < 4; i++)
            for (j = 0; j < 4; j++)
                inv[i * 4 + j] = (i < 3 && j < 3) ? view[j * 4 + i] : (i == j ? 1.0f : 0.0f);
        glLoadMatrixf(inv);
    }
    glMatrixMode(GL_MODELVIEW);
    for (i = 0; i < 3; i++) {
        glTexGeni(GL_S + i, GL_TEXTURE_GEN_MODE, GL_REFLECTION_MAP);
        glEnable(GL_TEXTURE_GEN_S + i);
    }
    glEnable(GL_DEPTH_TEST);
    /* The objects are placed in front of the eye (in eye coordinates). */
    glLoadIdentity();
    glPushMatrix();
    glTranslatef(-0.85f, -0.35f, -3.2f);
    glRotatef(30, 1, 1, 0);
    cube(0.55f, 0);
    glPopMatrix();
    glPushMatrix();
    glTranslatef(0.85f, -0.2f, -3.0f);
    sphere(0.65f);
    glPopMatrix();
    return lecture_close(argc, argv, "env_cube");
}
