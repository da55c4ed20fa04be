/*
 * hud_frames.c -- an OSMesa program that presents argv[1] frames (one glFinish each)
 * and exits with status 3, for the test of SOFTGL_HUD=fps: the HUD must report every
 * frame at exit and leave the program's output and exit status as they are.
 */
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <stdio.h>
#include <stdlib.h>

int main(int argc, char **argv)
{
    static unsigned char buf[64 * 64 * 4];
    int frames = argc > 1 ? atoi(argv[1]) : 30, i;
    OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, NULL);
    if (!c || !OSMesaMakeCurrent(c, buf, GL_UNSIGNED_BYTE, 64, 64)) {
        printf("no context\n");
        return 2;
    }
    for (i = 0; i < frames; i++) {
        glClearColor(i / (float)frames, 0, 0, 1);
        glClear(GL_COLOR_BUFFER_BIT);
        glBegin(GL_TRIANGLES);
        glVertex2f(-1, -1);
        glVertex2f(1, -1);
        glVertex2f(0, 1);
        glEnd();
        glFinish();
    }
    printf("drew %d frames\n", frames);
    OSMesaDestroyContext(c);
    return 3;
}
