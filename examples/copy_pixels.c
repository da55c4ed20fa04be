/*
 * copy_pixels.c -- moving pixels around inside the framebuffer.
 *
 * glCopyPixels reads a rectangle of the framebuffer as glReadPixels would and writes
 * it at the raster position as glDrawPixels would: the pixel zoom and the pixel
 * transfer apply on the way, and it works for colour, depth and stencil alike.
 * The source, bottom left, is a little scene of shaded triangles. Then:
 *   bottom right: copies of it zoomed 2x, mirrored (zoom -1, 1) and upside down
 *   top left:     a copy through the pixel transfer (red scaled to 0, blue biased)
 *                 and a trail: the same strip copied onto itself, shifted, 8 times
 *                 (source and destination overlap)
 *   top right:    depth and stencil copied: a depth-tested quad cut by a copied
 *                 depth image, and a fill through a copied stencil disc
 */
#define GL_GLEXT_PROTOTYPES /* glWindowPos (OpenGL 1.4) is declared in glext.h */
#include "lecture.h"

static void scene(void)
{
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0); glVertex2f(8, 8);
    glColor3f(0, 1, 0); glVertex2f(56, 12);
    glColor3f(0, 0, 1); glVertex2f(30, 58);
    glColor3f(1, 1, 0); glVertex2f(40, 30);
    glColor3f(1, 0, 1); glVertex2f(62, 50);
    glColor3f(0, 1, 1); glVertex2f(50, 62);
    glEnd();
}

int main(int argc, char **argv)
{
    int i, x, y;
    static unsigned char disc[32 * 32], disc2[32 * 32];
    static float ramp[32 * 32];

    lecture_open(256, 256);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 256, 0, 256, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClearColor(0.1f, 0.1f, 0.12f, 1);
    glClearStencil(0);
    glClearDepth(1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    glReadBuffer(GL_FRONT);

    /* The source: a 64 x 64 scene at the origin. */
    scene();

    /* Zoomed, mirrored and flipped copies. */
    glWindowPos2i(128, 0);
    glPixelZoom(2, 2);
    glCopyPixels(0, 0, 64, 64, GL_COLOR);
    glWindowPos2i(64 + 63, 64);
    glPixelZoom(-1, 1);
    glCopyPixels(0, 0, 64, 64, GL_COLOR);
    glWindowPos2i(0, 127);
    glPixelZoom(1, -1);
    glCopyPixels(0, 0, 64, 64, GL_COLOR);
    glPixelZoom(1, 1);

    /* Through the pixel transfer. */
    glPixelTransferf(GL_RED_SCALE, 0);
    glPixelTransferf(GL_BLUE_BIAS, 0.3f);
    glWindowPos2i(64, 128);
    glCopyPixels(0, 0, 64, 64, GL_COLOR);
    glPixelTransferf(GL_RED_SCALE, 1);
    glPixelTransferf(GL_BLUE_BIAS, 0);

    /* A trail: a 40-pixel strip copied 6 pixels up and right onto itself, 8 times.
     * Each copy reads its whole source before writing. */
    glWindowPos2i(0, 128);
    glCopyPixels(0, 0, 40, 40, GL_COLOR);
    for (i = 1; i <= 8; i++) {
        glWindowPos2i(6 * i, 128 + 6 * i);
        glCopyPixels(6 * (i - 1), 128 + 6 * (i - 1), 40, 40, GL_COLOR);
    }

    /* Depth: a ramp image (depth grows to the right) drawn at (160, 200), copied to
     * (192, 160); then quads at depth 0.5 fail where the ramp is nearer. */
    for (y = 0; y < 32; y++)
        for (x = 0; x < 32; x++)
            ramp[y * 32 + x] = x / 31.0f;
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_ALWAYS);
    glColor3f(0.2f, 0.2f, 0.6f);
    glWindowPos2i(160, 200);
    glDrawPixels(32, 32, GL_DEPTH_COMPONENT, GL_FLOAT, ramp);
    glColor3f(0.2f, 0.6f, 0.2f);
    glWindowPos2i(200, 150);
    glPixelZoom(1.5f, 1);
    glCopyPixels(160, 200, 32, 32, GL_DEPTH);
    glPixelZoom(1, 1);
    glDepthFunc(GL_LESS);
    glColor3f(1.0f, 0.8f, 0.2f);
    glRecti(150, 196, 250, 236);
    glRecti(190, 140, 256, 190);
    glDisable(GL_DEPTH_TEST);

    /* Stencil: discs of 1 and of 2 drawn into the stencil buffer, then copied so
     * that they overlap; the second copy writes bit 1 only (glStencilMask). */
    for (y = 0; y < 32; y++)
        for (x = 0; x < 32; x++) {
            int dx = x - 16, dy = y - 16;
            disc[y * 32 + x] = dx * dx + dy * dy < 14 * 14 ? 1 : 0;
            disc2[y * 32 + x] = (unsigned char)(2 * disc[y * 32 + x] + 1);
        }
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glWindowPos2i(130, 230);
    glDrawPixels(32, 32, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, disc);
    glWindowPos2i(164, 230);
    glDrawPixels(32, 32, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, disc2);
    glWindowPos2i(140, 140);
    glCopyPixels(130, 230, 32, 32, GL_STENCIL);
    glStencilMask(0x02);
    glWindowPos2i(150, 150);
    glCopyPixels(164, 230, 32, 32, GL_STENCIL);
    glStencilMask(0xff);
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_EQUAL, 1, 0xff);
    glColor3f(0.9f, 0.9f, 0.9f);
    glRecti(128, 128, 256, 256);
    glStencilFunc(GL_EQUAL, 2, 0xff);
    glColor3f(0.9f, 0.2f, 0.4f);
    glRecti(128, 128, 256, 256);
    glStencilFunc(GL_EQUAL, 3, 0xff);
    glColor3f(0.2f, 0.9f, 0.9f);
    glRecti(128, 128, 256, 256);
    glDisable(GL_STENCIL_TEST);

    return lecture_close(argc, argv, "copy_pixels");
}
