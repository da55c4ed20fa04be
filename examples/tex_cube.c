/*
 * tex_cube.c -- cube-map lookups: which face a direction selects and where on it.
 *
 * Each face is an 8 x 8 image in its own blue level, red growing with the face's s
 * and green with its t, a white texel at (s, t) = (0, 0) and a black one at (1, 0),
 * so a face drawn turned or mirrored is obvious. Spec table 3.20: the major axis picks
 * the face, and s = (sc/|ma| + 1)/2, t = (tc/|ma| + 1)/2 with sc, tc per face.
 *
 *   rows 0-5: one row per face (+X -X +Y -Y +Z -Z), nine flat cells each: the face
 *     read at the directions with minor components in {-0.8, 0.03, 0.8}^2, NEAREST;
 *   row 6: the lecture's direction (-0.2, 0.5, -0.84), which selects -Z, and
 *     directions near edges and corners of the cube (just either side of them);
 *   row 7: quads whose directions run across a face edge or a corner, LINEAR with
 *     CLAMP_TO_EDGE: the seams, and one with the directions scaled by -3 and by q.
 */
#include "lecture.h"

#ifndef GL_TEXTURE_CUBE_MAP
#define GL_TEXTURE_CUBE_MAP 0x8513
#define GL_TEXTURE_CUBE_MAP_POSITIVE_X 0x8515
#endif

#define CELL 16
#define W (9 * CELL)
#define H (8 * CELL + 16)

static void cell(int col, int row, float x, float y, float z)
{
    float x0 = (float)(col * CELL), y0 = (float)(H - (row + 1) * CELL);
    glTexCoord3f(x, y, z);
    glRectf(x0 + 1, y0 + 1, x0 + CELL - 1, y0 + CELL - 1);
}

int main(int argc, char **argv)
{
    static const float minor[3] = {-0.8f, 0.03f, 0.8f};
    /* near edges and corners: the larger component wins by 1% */
    static const float near[9][3] = {
        {-0.2f, 0.5f, -0.84f}, {1.0f, 0.99f, 0.2f}, {0.99f, 1.0f, 0.2f},
        {-1.0f, 0.3f, 0.99f}, {-0.99f, 0.3f, 1.0f}, {0.5f, -1.0f, -0.99f},
        {0.5f, -0.99f, -1.0f}, {1.0f, 0.99f, 0.98f}, {-0.98f, -0.99f, -1.0f},
    };
    unsigned char img[8 * 8 * 3];
    GLuint tex;
    int f, i, j, x, y;

    lecture_open(W, H);
    glClearColor(0.3f, 0.3f, 0.3f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, W, 0, H, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);

    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_CUBE_MAP, tex);
    for (f = 0; f < 6; f++) {
        for (y = 0; y < 8; y++)
            for (x = 0; x < 8; x++) {
                unsigned char *p = img + 3 * (y * 8 + x);
                p[0] = (unsigned char)(30 + x * 30);
                p[1] = (unsigned char)(30 + y * 30);
                p[2] = (unsigned char)(f * 45);
                if (y == 0 && (x == 0 || x == 7))
                    p[0] = p[1] = p[2] = x == 0 ? 255 : 0;
            }
        glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + f, 0, GL_RGB, 8, 8, 0, GL_RGB,
                     GL_UNSIGNED_BYTE, img);
    }
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_CUBE_MAP);

    for (f = 0; f < 6; f++) {
        int axis = f / 2;
        float sign = (f & 1) ? -1.0f : 1.0f;
        for (j = 0; j < 3; j++)
            for (i = 0; i < 3; i++) {
                float d[3];
                d[axis] = sign;
                d[(axis + 1) % 3] = minor[i];
                d[(axis + 2) % 3] = minor[j];
                cell(3 * j + i, f, d[0], d[1], d[2]);
            }
    }
    for (i = 0; i < 9; i++)
        cell(i, 6, near[i][0], near[i][1], near[i][2]);

    /* the seams: directions interpolated across an edge or a corner, LINEAR */
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    {
        /* four corners' directions per quad */
        static const float quads[4][4][4] = {
            {{0.6f, -0.5f, 1, 1}, {1, -0.5f, 0.6f, 1}, {1, 0.5f, 0.6f, 1}, {0.6f, 0.5f, 1, 1}},
            {{-0.5f, 0.6f, 1, 1}, {0.5f, 0.6f, 1, 1}, {0.5f, 1, 0.6f, 1}, {-0.5f, 1, 0.6f, 1}},
            {{0.7f, 0.7f, 1, 1}, {1, 0.7f, 0.7f, 1}, {1, 1, 0.7f, 1}, {0.7f, 1, 1, 1}},
            /* (-3 x, y, z) with q = -3: the same directions as the first quad after the
             * divide by q would turn them -- implementations differ on q for cube maps,
             * so q stays positive here and only the scale changes */
            {{1.8f, -1.5f, 3, 3}, {3, -1.5f, 1.8f, 3}, {3, 1.5f, 1.8f, 3}, {1.8f, 1.5f, 3, 3}},
        };
        int q, v;
        for (q = 0; q < 4; q++) {
            float x0 = (float)(q * 36 + 2), y0 = 2;
            static const float corner[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
            glBegin(GL_QUADS);
            for (v = 0; v < 4; v++) {
                glTexCoord4fv(quads[q][v]);
                glVertex2f(x0 + 32 * corner[v][0], y0 + 28 * corner[v][1]);
            }
            glEnd();
        }
    }
    glDisable(GL_TEXTURE_CUBE_MAP);
    glDeleteTextures(1, &tex);
    return lecture_close(argc, argv, "tex_cube");
}
