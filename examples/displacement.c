/*
 * displacement.c -- displacement mapping: the texture moves the geometry.
 *
 * Bump mapping only fakes relief in the shading; displacement mapping moves the
 * surface itself. A height map is uploaded as a LUMINANCE texture, mipmapped with
 * gluBuild2DMipmaps, and read back with glGetTexImage at level 2 (a smoothed 16x16
 * version, as a renderer would pick a coarser level for a coarser mesh). Each vertex
 * of a 32x32 grid is displaced along the normal (here: up) by the bilinearly sampled
 * height, and the surface is coloured by height through an OBJECT_LINEAR-generated
 * coordinate into a 1D colour ramp. The flat version of the same grid, with the
 * height map simply pasted on as a texture, is drawn beside it.
 */
#include "lecture.h"
#include <math.h>

#define H 64

static unsigned char level2[16 * 16];

static float sample(float u, float v) /* bilinear on level 2, clamped */
{
    float x = u * 16 - 0.5f, y = v * 16 - 0.5f;
    int x0 = (int)floorf(x), y0 = (int)floorf(y);
    float fx = x - x0, fy = y - y0, r = 0;
    int i, j;
    for (j = 0; j < 2; j++)
        for (i = 0; i < 2; i++) {
            int xi = x0 + i < 0 ? 0 : x0 + i > 15 ? 15 : x0 + i;
            int yi = y0 + j < 0 ? 0 : y0 + j > 15 ? 15 : y0 + j;
            r += (i ? fx : 1 - fx) * (j ? fy : 1 - fy) * level2[yi * 16 + xi];
        }
    return r / 255;
}

int main(int argc, char **argv)
{
    static unsigned char heights[H * H], ramp[8 * 3];
    static const unsigned char ramp_cols[8][3] = {{20, 40, 140}, {30, 90, 200}, {210, 200, 120}, {60, 150, 50},
                                                  {40, 110, 40}, {120, 100, 80}, {200, 200, 200}, {255, 255, 255}};
    static const GLfloat plane[4] = {0, 1.6f, 0, 0.05f};
    GLuint tex[2];
    int x, y, i, j;

    lecture_open(256, 160);
    for (y = 0; y < H; y++)
        for (x = 0; x < H; x++) {
            float fx = (x - 24) / 14.0f, fy = (y - 36) / 12.0f, gx = (x - 46) / 8.0f, gy = (y - 18) / 8.0f;
            float h = 0.8f * expf(-(fx * fx + fy * fy)) + 0.5f * expf(-(gx * gx + gy * gy));
            heights[y * H + x] = clamp255((int)(255 * h + 10 * sinf(x * 0.7f) * sinf(y * 0.5f)));
        }
    memcpy(ramp, ramp_cols, sizeof ramp);

    glGenTextures(2, tex);
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    gluBuild2DMipmaps(GL_TEXTURE_2D, GL_LUMINANCE, H, H, GL_LUMINANCE, GL_UNSIGNED_BYTE, heights);
    glGetTexImage(GL_TEXTURE_2D, 2, GL_LUMINANCE, GL_UNSIGNED_BYTE, level2);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);

    glBindTexture(GL_TEXTURE_1D, tex[1]);
    glTexImage1D(GL_TEXTURE_1D, 0, GL_RGB, 8, 0, GL_RGB, GL_UNSIGNED_BYTE, ramp);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);

    glClearColor(0.08f, 0.08f, 0.1f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);

    /* Left: the flat grid with the height map pasted on. */
    glViewport(0, 0, 128, 160);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(40, 128.0 / 160, 0.5, 10);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0, 1.6, 2.2, 0, 0.1, 0, 0, 1, 0);
    glEnable(GL_TEXTURE_2D);
    glBegin(GL_QUADS);
    glTexCoord2f(0, 0); glVertex3f(-0.8f, 0, 0.8f);
    glTexCoord2f(1, 0); glVertex3f(0.8f, 0, 0.8f);
    glTexCoord2f(1, 1); glVertex3f(0.8f, 0, -0.8f);
    glTexCoord2f(0, 1); glVertex3f(-0.8f, 0, -0.8f);
    glEnd();
    glDisable(GL_TEXTURE_2D);

    /* Right: the displaced grid, coloured by height. */
    glViewport(128, 0, 128, 160);
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
    glTexGenfv(GL_S, GL_OBJECT_PLANE, plane);
    glEnable(GL_TEXTURE_GEN_S);
    glEnable(GL_TEXTURE_1D);
    for (j = 0; j < 32; j++) {
        glBegin(GL_TRIANGLE_STRIP);
        for (i = 0; i <= 32; i++) {
            int k;
            for (k = 1; k >= 0; k--) {
                float u = i / 32.0f, v = (j + k) / 32.0f;
                glVertex3f(-0.8f + 1.6f * u, 0.5f * sample(u, v), 0.8f - 1.6f * v);
            }
        }
        glEnd();
    }
    glDisable(GL_TEXTURE_1D);
    glDisable(GL_TEXTURE_GEN_S);
    return lecture_close(argc, argv, "displacement");
}
