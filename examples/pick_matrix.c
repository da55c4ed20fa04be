/*
 * pick_matrix.c -- picking with a pick matrix, the Red Book way, drawn into a picture.
 *
 * Six overlapping shapes (quads, a triangle fan, a quad strip) are named with
 * glLoadName, two of them inside a glPushName'd group. For three "mouse clicks" the
 * scene is drawn in GL_SELECT mode through gluPickMatrix (a translate and scale
 * that blows a 6x6-pixel window around the cursor up to the whole viewport, applied
 * before the projection). The hit records are then drawn:
 *   - the scene, every shape a hit hit outlined in white,
 *   - under each click, one bar per hit, as long as its name stack is deep, shaded
 *     by its nearest depth,
 *   - in the top-right corner, the scene seen through the first click's pick
 *     matrix: the 6x6 pixels around the click, magnified.
 */
#include "lecture.h"

#define W 320
#define H 240

static void shape(int i, GLenum mode)
{
    static const float col[6][3] = {{0.9f, 0.3f, 0.3f}, {0.3f, 0.8f, 0.3f}, {0.3f, 0.4f, 0.9f},
                                    {0.9f, 0.8f, 0.2f}, {0.8f, 0.3f, 0.8f}, {0.2f, 0.8f, 0.8f}};
    float x = -0.6937f + 0.28f * i, y = i % 2 ? 0.1529f : -0.1471f, z = -0.1f * i;
    int k;
    glColor3fv(col[i]);
    if (mode == GL_LINE)
        glColor3f(1, 1, 1);
    switch (i % 3) {
    case 0:
        glBegin(mode == GL_LINE ? GL_LINE_LOOP : GL_QUADS);
        glVertex3f(x - 0.25f, y - 0.25f, z);
        glVertex3f(x + 0.25f, y - 0.25f, z);
        glVertex3f(x + 0.25f, y + 0.25f, z);
        glVertex3f(x - 0.25f, y + 0.25f, z);
        glEnd();
        break;
    case 1: {
        static const float c8[9][2] = {{1, 0}, {0.7071f, 0.7071f}, {0, 1}, {-0.7071f, 0.7071f}, {-1, 0},
                                       {-0.7071f, -0.7071f}, {0, -1}, {0.7071f, -0.7071f}, {1, 0}};
        glBegin(mode == GL_LINE ? GL_LINE_STRIP : GL_TRIANGLE_FAN);
        if (mode != GL_LINE)
            glVertex3f(x, y, z);
        for (k = 0; k < 9; k++)
            glVertex3f(x + 0.27f * c8[k][0], y + 0.27f * c8[k][1], z);
        glEnd();
        break;
    }
    default:
        glBegin(mode == GL_LINE ? GL_LINE_LOOP : GL_QUAD_STRIP);
        glVertex3f(x - 0.2f, y - 0.3f, z + 0.05f);
        glVertex3f(x + 0.2f, y - 0.3f, z - 0.05f);
        if (mode == GL_LINE) {
            glVertex3f(x + 0.2f, y + 0.3f, z - 0.05f);
            glVertex3f(x - 0.2f, y + 0.3f, z + 0.05f);
        } else {
            glVertex3f(x - 0.2f, y + 0.3f, z + 0.05f);
            glVertex3f(x + 0.2f, y + 0.3f, z - 0.05f);
        }
        glEnd();
    }
}

static void scene(GLenum mode)
{
    int i;
    glInitNames();
    glPushName(0);
    for (i = 0; i < 6; i++) {
        if (i == 4)
            glPushName(40); /* shapes 4 and 5 live in group 40 */
        glLoadName(i);
        shape(i, mode);
    }
}

static void projection(void)
{
    glOrtho(-1.2, 1.2, -0.9, 0.9, -2, 2);
}

int main(int argc, char **argv)
{
    static const double clicks[3][2] = {{96, 120}, {150, 100}, {290, 30}};
    GLuint buf[256];
    GLint vp[4], hits;
    int hit_by[6] = {0};
    int c, h, i;

    lecture_open(W, H);
    glGetIntegerv(GL_VIEWPORT, vp);
    glClearColor(0.12f, 0.12f, 0.12f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LEQUAL);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    projection();
    scene(GL_FILL);

    for (c = 0; c < 3; c++) {
        GLuint *p = buf;
        glSelectBuffer(256, buf);
        glRenderMode(GL_SELECT);
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        gluPickMatrix(clicks[c][0], clicks[c][1], 6, 6, vp);
        projection();
        scene(GL_FILL);
        hits = glRenderMode(GL_RENDER);
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        glOrtho(0, W, 0, H, -1, 1);
        glDisable(GL_DEPTH_TEST);
        for (h = 0; h < hits && h < 8; h++) {
            GLuint names = p[0];
            float zmin = (float)p[1] / 4294967295.0f;
            GLuint last = p[2 + names];
            if (last < 6)
                hit_by[last] = 1;
            glColor3f(1.0f - zmin, 0.5f, zmin);
            glRectf((float)clicks[c][0] - 12, (float)clicks[c][1] - 14 - 6 * h,
                    (float)clicks[c][0] - 12 + 10 * names, (float)clicks[c][1] - 10 - 6 * h);
            p += 3 + names;
        }
        glColor3f(1, 1, 1);
        glBegin(GL_POINTS);
        glVertex2d(clicks[c][0], clicks[c][1]);
        glEnd();
        glEnable(GL_DEPTH_TEST);
    }

    /* Outline what was hit. */
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    projection();
    glDisable(GL_DEPTH_TEST);
    for (i = 0; i < 6; i++)
        if (hit_by[i])
            shape(i, GL_LINE);

    /* The first click's pick matrix, drawn into the top-right corner. */
    glEnable(GL_SCISSOR_TEST);
    glScissor(W - 80, H - 80, 80, 80);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glViewport(W - 80, H - 80, 80, 80);
    glLoadIdentity();
    gluPickMatrix(clicks[0][0], clicks[0][1], 6, 6, vp);
    projection();
    glEnable(GL_DEPTH_TEST);
    scene(GL_FILL);
    glDisable(GL_SCISSOR_TEST);
    return lecture_close(argc, argv, "pick_matrix");
}
