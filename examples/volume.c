/*
 * volume.c -- direct volume rendering with a 3D texture.
 *
 * A 32^3 RGBA volume (a glowing shell around a dense core, and a ring through it, the
 * colours a transfer function of density) is drawn as 96 slices perpendicular to the
 * viewer, back to front, blended with GL_SRC_ALPHA / GL_ONE_MINUS_SRC_ALPHA. The slices
 * stay fixed; the texture matrix turns the volume inside them (texture coordinates
 * r = slice depth), so the view rotates without resorting the slices. Texels outside
 * the volume come from the border colour (CLAMP_TO_BORDER, transparent).
 */
#include "lecture.h"
#include <math.h>

#define N 32

int main(int argc, char **argv)
{
    static unsigned char vol[N * N * N * 4];
    static const GLfloat clear_border[4] = {0, 0, 0, 0};
    GLuint tex;
    int x, y, z, i;

    lecture_open(256, 256);
    for (z = 0; z < N; z++)
        for (y = 0; y < N; y++)
            for (x = 0; x < N; x++) {
                float fx = (x + 0.5f) / N - 0.5f, fy = (y + 0.5f) / N - 0.5f, fz = (z + 0.5f) / N - 0.5f;
                float r = sqrtf(fx * fx + fy * fy + fz * fz);
                float shell = expf(-powf((r - 0.38f) / 0.04f, 2));
                float core = r < 0.15f ? 1.0f : 0.0f;
                float ring_d = sqrtf(powf(sqrtf(fx * fx + fz * fz) - 0.25f, 2) + fy * fy);
                float ring = ring_d < 0.05f ? 1.0f : 0.0f;
                unsigned char *p = vol + 4 * ((size_t)(z * N + y) * N + x);
                /* transfer function: core yellow, ring cyan, shell faint blue */
                float rr = 0.2f * shell + 1.0f * core, gg = 0.3f * shell + 0.9f * core + 0.9f * ring,
                      bb = 0.9f * shell + 0.1f * core + 0.9f * ring;
                float a = 0.12f * shell + 0.5f * core + 0.35f * ring;
                p[0] = clamp255((int)(255 * rr));
                p[1] = clamp255((int)(255 * gg));
                p[2] = clamp255((int)(255 * bb));
                p[3] = clamp255((int)(255 * a));
            }

    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_3D, tex);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, N, N, N, 0, GL_RGBA, GL_UNSIGNED_BYTE, vol);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_BORDER);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_BORDER);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_WRAP_R, GL_CLAMP_TO_BORDER);
    glTexParameterfv(GL_TEXTURE_3D, GL_TEXTURE_BORDER_COLOR, clear_border);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_3D);

    glClearColor(0.02f, 0.02f, 0.05f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-0.75, 0.75, -0.75, 0.75, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    /* The volume turned 35 degrees about x and 25 about y, about its centre. */
    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    glTranslatef(0.5f, 0.5f, 0.5f);
    glRotatef(35, 1, 0, 0);
    glRotatef(25, 0, 1, 0);
    glTranslatef(-0.5f, -0.5f, -0.5f);
    glMatrixMode(GL_MODELVIEW);

    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    for (i = 0; i < 96; i++) { /* back (r = 0) to front (r = 1) */
        float r = -0.2f + 1.4f * (i + 0.5f) / 96;
        glBegin(GL_QUADS);
        glTexCoord3f(-0.2f, -0.2f, r); glVertex2f(-0.7f, -0.7f);
        glTexCoord3f(1.2f, -0.2f, r);  glVertex2f(0.7f, -0.7f);
        glTexCoord3f(1.2f, 1.2f, r);   glVertex2f(0.7f, 0.7f);
        glTexCoord3f(-0.2f, 1.2f, r);  glVertex2f(-0.7f, 0.7f);
        glEnd();
    }
    return lecture_close(argc, argv, "volume");
}
