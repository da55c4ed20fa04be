/*
 * glu_project.c -- gluProject and gluUnProject: from object space to the window and
 * back.
 *
 * A tilted wire cube is drawn in perspective. Its eight corners are then projected
 * with gluProject (from the current modelview, projection and viewport, read back
 * with glGet) and marked in window coordinates with small squares drawn under an
 * orthographic projection: every marker sits exactly on a cube corner. Each window
 * point is unprojected again with gluUnProject, and the round trip is printed (it
 * must give the corner back). Finally the window points of a grid at depth 0.5 are
 * unprojected with gluUnProject4 and drawn as points in object space -- they land
 * on a plane between the near and far planes, shown in green.
 */
#include "lecture.h"
#include <math.h>

int main(int argc, char **argv)
{
    static const int edges[12][2] = {
        {0, 1}, {1, 3}, {3, 2}, {2, 0}, {4, 5}, {5, 7}, {7, 6}, {6, 4},
        {0, 4}, {1, 5}, {2, 6}, {3, 7},
    };
    GLdouble model[16], proj[16], corner[8][3], win[8][3];
    GLint viewport[4];
    double worst = 0;
    int i, j, status;

    lecture_open(256, 256);
    glClearColor(0.12f, 0.12f, 0.12f, 1);
    glClear(GL_COLOR_BUFFER_BIT);

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45, 1, 1, 10);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(2.5, 1.5, 4, 0, 0, 0, 0, 1, 0);
    glRotatef(20, 0, 1, 0);

    for (i = 0; i < 8; i++) {
        corner[i][0] = i & 1 ? 1 : -1;
        corner[i][1] = i & 2 ? 1 : -1;
        corner[i][2] = i & 4 ? 1 : -1;
    }
    glColor3f(0.9f, 0.9f, 0.9f);
    glBegin(GL_LINES);
    for (i = 0; i < 12; i++)
        for (j = 0; j < 2; j++)
            glVertex3dv(corner[edges[i][j]]);
    glEnd();

    glGetDoublev(GL_MODELVIEW_MATRIX, model);
    glGetDoublev(GL_PROJECTION_MATRIX, proj);
    glGetIntegerv(GL_VIEWPORT, viewport);

    /* Points at depth 0.5 on a grid of window positions, back in object space. */
    glColor3f(0.2f, 0.9f, 0.3f);
    glBegin(GL_POINTS);
    for (i = 0; i < 16; i++)
        for (j = 0; j < 16; j++) {
            GLdouble x, y, z, w;
            if (gluUnProject4(24 + i * 14, 24 + j * 14, 0.5, 1, model, proj, viewport, 0, 1,
                              &x, &y, &z, &w))
                glVertex4d(x, y, z, w);
        }
    glEnd();

    for (i = 0; i < 8; i++) {
        GLdouble back[3];
        if (!gluProject(corner[i][0], corner[i][1], corner[i][2], model, proj, viewport,
                        &win[i][0], &win[i][1], &win[i][2]) ||
            !gluUnProject(win[i][0], win[i][1], win[i][2], model, proj, viewport,
                          &back[0], &back[1], &back[2])) {
            fprintf(stderr, "glu_project: corner %d did not project\n", i);
            return 1;
        }
        for (j = 0; j < 3; j++)
            if (fabs(back[j] - corner[i][j]) > worst)
                worst = fabs(back[j] - corner[i][j]);
        printf("corner %d (%+.0f %+.0f %+.0f) -> window (%7.3f %7.3f %.5f)\n", i,
               corner[i][0], corner[i][1], corner[i][2], win[i][0], win[i][1], win[i][2]);
    }
    printf("largest round-trip error %.3g\n", worst);

    /* Markers in window coordinates. */
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluOrtho2D(0, viewport[2], 0, viewport[3]);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glColor3f(1.0f, 0.3f, 0.2f);
    for (i = 0; i < 8; i++) {
        float x = (float)floor(win[i][0]) + 0.5f, y = (float)floor(win[i][1]) + 0.5f;
        glBegin(GL_LINE_LOOP);
        glVertex2f(x - 3, y - 3);
        glVertex2f(x + 3, y - 3);
        glVertex2f(x + 3, y + 3);
        glVertex2f(x - 3, y + 3);
        glEnd();
    }
    /* A singular matrix gives GL_FALSE. */
    {
        GLdouble zero[16] = {0}, x, y, z;
        if (gluUnProject(1, 1, 0.5, zero, proj, viewport, &x, &y, &z) != GL_FALSE)
            fprintf(stderr, "glu_project: singular matrix not refused\n");
    }

    status = lecture_close(argc, argv, "glu_project");
    return status || worst > 1e-9;
}
