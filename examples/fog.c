/*
 * fog.c -- the three fog equations and the fog coordinate, in perspective.
 *
 * Four views of the same scene, a checkered floor running away from the camera with
 * a row of posts on it, each in its own viewport:
 *   top left     GL_LINEAR from 2 to 14 units: posts past 14 vanish in the fog colour,
 *   top right    GL_EXP, density 0.15,
 *   bottom left  GL_EXP2, density 0.12: clear near the camera, thick further away,
 *   bottom right GL_FOG_COORDINATE as the source: each vertex carries its own fog
 *                coordinate (glFogCoordf), here growing with height, so the fog
 *                lies on the ground and the posts' tops stand out of it.
 * The fog coordinate (eye distance or glFogCoord) is interpolated perspective-
 * correctly and f is evaluated per fragment, so the floor's fog has no seams at the
 * quads' diagonals. GL_FOG_HINT is GL_NICEST.
 */
#define GL_GLEXT_PROTOTYPES /* glFogCoordf is OpenGL 1.4 */
#include "lecture.h"

#ifndef GL_FOG_COORDINATE_SOURCE
#define GL_FOG_COORDINATE_SOURCE 0x8450
#define GL_FOG_COORDINATE 0x8451
#define GL_FRAGMENT_DEPTH 0x8452
#endif

static int fog_coords; /* the bottom-right view: per-vertex fog coordinates */

static void vertex(float x, float y, float z)
{
    if (fog_coords)
        glFogCoordf(y < 0.01f ? 6.0f : 6.0f - 4.0f * y);
    glVertex3f(x, y, z);
}

static void scene(void)
{
    int i, j;
    /* The floor: 2 x 2 unit squares from z = 2 to z = -30, in two colours. */
    glBegin(GL_QUADS);
    for (i = 0; i < 16; i++) {
        for (j = -3; j < 3; j++) {
            float z0 = 2.0f - 2 * i, z1 = z0 - 2, x0 = 2.0f * j, x1 = x0 + 2;
            if ((i + j) & 1)
                glColor3f(0.9f, 0.85f, 0.7f);
            else
                glColor3f(0.3f, 0.35f, 0.6f);
            vertex(x0, 0, z0);
            vertex(x1, 0, z0);
            vertex(x1, 0, z1);
            vertex(x0, 0, z1);
        }
    }
    glEnd();
    /* Posts, alternating sides, every four units. */
    for (i = 0; i < 8; i++) {
        float x = (i & 1) ? 1.5f : -1.5f, z = -1.0f - 4 * i;
        glColor3f(0.8f, 0.2f, 0.1f);
        glBegin(GL_QUAD_STRIP);
        vertex(x - 0.2f, 0, z + 0.2f);
        vertex(x - 0.2f, 1.5f, z + 0.2f);
        vertex(x + 0.2f, 0, z + 0.2f);
        vertex(x + 0.2f, 1.5f, z + 0.2f);
        glColor3f(0.5f, 0.1f, 0.05f);
        vertex(x + 0.2f, 0, z - 0.2f);
        vertex(x + 0.2f, 1.5f, z - 0.2f);
        glEnd();
    }
}

static void view(int x, int y, int w, int h)
{
    glViewport(x, y, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45, (double)w / h, 0.5, 60);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0, 1.6, 4, 0, 0.6, -10, 0, 1, 0);
    scene();
}

int main(int argc, char **argv)
{
    static const float fog_colour[4] = {0.71f, 0.75f, 0.8f, 1};

    lecture_open(320, 240);
    glClearColor(0.71f, 0.75f, 0.8f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_FOG);
    glFogfv(GL_FOG_COLOR, fog_colour);
    glHint(GL_FOG_HINT, GL_NICEST);

    glFogi(GL_FOG_MODE, GL_LINEAR);
    glFogf(GL_FOG_START, 2);
    glFogf(GL_FOG_END, 14);
    view(0, 120, 160, 120);

    glFogi(GL_FOG_MODE, GL_EXP);
    glFogf(GL_FOG_DENSITY, 0.15f);
    view(160, 120, 160, 120);

    glFogi(GL_FOG_MODE, GL_EXP2);
    glFogf(GL_FOG_DENSITY, 0.12f);
    view(0, 0, 160, 120);

    glFogi(GL_FOG_MODE, GL_LINEAR);
    glFogf(GL_FOG_START, 0);
    glFogf(GL_FOG_END, 8);
    glFogi(GL_FOG_COORDINATE_SOURCE, GL_FOG_COORDINATE);
    fog_coords = 1;
    view(160, 0, 160, 120);

    return lecture_close(argc, argv, "fog");
}
