/*
 * ladder.c -- the cost of each fragment-pipeline stage, one rung at a time.
 *
 *   ./ladder RUNG [PIXELS]
 *
 * Draws REPS full-screen quads (two triangles each, orthographic, so every w is 1)
 * into a SIZE x SIZE OSMesa buffer with the state of rung RUNG (0-7), each rung adding
 * one stage to the one before:
 *
 *   0 flat fill       1 + smooth colour     2 + depth test (LEQUAL, writes)
 *   3 + nearest texture (MODULATE)          4 + bilinear (LINEAR)
 *   5 + trilinear mipmap (LINEAR_MIPMAP_LINEAR, minified ~2.5x)
 *   6 + blending (SRC_ALPHA, ONE_MINUS_SRC_ALPHA)    7 + fog (LINEAR)
 *
 * PIXELS 0 scissors every pixel away (the same setup, texture upload and primitive
 * work, no fragments): scripts/ladder.sh subtracts that run's instruction count under
 * callgrind and divides by SIZE * SIZE * REPS to get instructions per pixel.
 * Prints a checksum of the image so runs can be compared.
 */
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <stdio.h>
#include <stdlib.h>

#define SIZE 256
#define REPS 4
#define TEX 256

int main(int argc, char **argv)
{
    int rung = argc > 1 ? atoi(argv[1]) : 7;
    int pixels = argc > 2 ? atoi(argv[2]) : 1;
    static unsigned char buf[SIZE * SIZE * 4];
    static unsigned char tex[TEX * TEX * 4];
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    unsigned long sum = 0;
    int i, x, y;

    if (!ctx || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, SIZE, SIZE)) {
        fprintf(stderr, "no context\n");
        return 1;
    }
    glClearColor(0.1f, 0.2f, 0.3f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 1, 0, 1, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    glShadeModel(rung >= 1 ? GL_SMOOTH : GL_FLAT);
    if (rung >= 2) {
        glEnable(GL_DEPTH_TEST);
        glDepthFunc(GL_LEQUAL);
    }
    if (rung >= 3) {
        GLuint t;
        for (y = 0; y < TEX; y++)
            for (x = 0; x < TEX; x++) {
                unsigned char *p = tex + 4 * (y * TEX + x);
                p[0] = (unsigned char)(x ^ y);
                p[1] = (unsigned char)(x * 3);
                p[2] = (unsigned char)(y * 5);
                p[3] = (unsigned char)(128 + (x & 127));
            }
        glGenTextures(1, &t);
        glBindTexture(GL_TEXTURE_2D, t);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
        if (rung >= 5)
            glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_TRUE);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, TEX, TEX, 0, GL_RGBA, GL_UNSIGNED_BYTE, tex);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, rung >= 4 ? GL_LINEAR : GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER,
                        rung >= 5 ? GL_LINEAR_MIPMAP_LINEAR : rung >= 4 ? GL_LINEAR : GL_NEAREST);
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
        glEnable(GL_TEXTURE_2D);
    }
    if (rung >= 6) {
        glEnable(GL_BLEND);
        glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    }
    if (rung >= 7) {
        static const GLfloat fog_color[4] = {0.5f, 0.5f, 0.6f, 1.0f};
        glEnable(GL_FOG);
        glFogi(GL_FOG_MODE, GL_LINEAR);
        glFogf(GL_FOG_START, 0.0f);
        glFogf(GL_FOG_END, 2.0f);
        glFogfv(GL_FOG_COLOR, fog_color);
    }
    if (!pixels) {
        glEnable(GL_SCISSOR_TEST);
        glScissor(0, 0, 0, 0);
    }

    for (i = 0; i < REPS; i++) {
        glBegin(GL_QUADS);
        glColor4f(1.0f, 0.8f, 0.6f, 0.9f);
        glTexCoord2f(0, 0);
        glVertex3f(0, 0, 0.5f);
        glColor4f(0.2f, 1.0f, 0.4f, 0.7f);
        glTexCoord2f(2.5f, 0);
        glVertex3f(1, 0, 0.25f);
        glColor4f(0.3f, 0.5f, 1.0f, 0.8f);
        glTexCoord2f(2.5f, 2.5f);
        glVertex3f(1, 1, -0.5f);
        glColor4f(0.9f, 0.9f, 0.1f, 0.6f);
        glTexCoord2f(0, 2.5f);
        glVertex3f(0, 1, 0.0f);
        glEnd();
    }
    glFinish();
    for (i = 0; i < SIZE * SIZE * 4; i++)
        sum = sum * 31 + buf[i];
    printf("rung %d pixels %d checksum %016lx\n", rung, pixels, sum);
    OSMesaDestroyContext(ctx);
    return 0;
}
