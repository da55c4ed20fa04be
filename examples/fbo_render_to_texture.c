/*
 * fbo_render_to_texture.c -- render to a texture through a framebuffer object
 * (GL_ARB_framebuffer_object), then use the texture.
 *
 *   1. make a 128x128 RGBA texture and a depth renderbuffer of the same size and attach
 *      them to a framebuffer object; glCheckFramebufferStatus says it is complete,
 *   2. draw a small depth-tested scene into it (two interpenetrating shaded quads on a
 *      background) with the texture's own viewport,
 *   3. go back to the window (binding does not change the viewport: set it back) and
 *      paste the texture on a quad seen in perspective, with LINEAR filtering,
 *   4. read the texture back with glGetTexImage and show its middle 64x64 texels
 *      unfiltered in the lower-left corner with glDrawPixels: the pixels really are
 *      in the texture.
 */
#define GL_GLEXT_PROTOTYPES
#include "lecture.h"

#define TEX 128

static void quad(float z0, float z1, float r, float g, float b)
{
    /* Colours linear across the quad, so either way of splitting it into two
     * triangles shades it the same. */
    glBegin(GL_QUADS);
    glColor3f(r * 0.8f, g * 0.8f, b * 0.8f);
    glVertex3f(-0.8f, -0.6f, z0);
    glColor3f(r * 0.4f, g * 0.4f, b * 0.4f);
    glVertex3f(0.8f, -0.6f, z1);
    glColor3f(r * 0.6f, g * 0.6f, b * 0.6f);
    glVertex3f(0.8f, 0.6f, z1);
    glColor3f(r, g, b);
    glVertex3f(-0.8f, 0.6f, z0);
    glEnd();
}

int main(int argc, char **argv)
{
    GLuint tex, depth, fbo;
    GLenum status;
    unsigned char *texels;

    lecture_open(256, 256);

    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, TEX, TEX, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);

    glGenRenderbuffers(1, &depth);
    glBindRenderbuffer(GL_RENDERBUFFER, depth);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, TEX, TEX);

    glGenFramebuffers(1, &fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, tex, 0);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth);
    status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE) {
        fprintf(stderr, "framebuffer incomplete: 0x%04x\n", status);
        return 1;
    }

    /* 2. the scene, into the texture */
    glViewport(0, 0, TEX, TEX);
    glClearColor(0.95f, 0.9f, 0.6f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1, 1, -1, 1, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    quad(-0.5f, 0.5f, 0.9f, 0.2f, 0.1f);
    glRotatef(90, 0, 0, 1);
    quad(0.5f, -0.5f, 0.1f, 0.3f, 0.9f);
    glLoadIdentity();
    glDisable(GL_DEPTH_TEST);
    glColor3f(0.1f, 0.6f, 0.2f); /* a frame, so the texture's edges show */
    glLineWidth(3);
    glBegin(GL_LINE_LOOP);
    glVertex2f(-0.95f, -0.95f);
    glVertex2f(0.95f, -0.95f);
    glVertex2f(0.95f, 0.95f);
    glVertex2f(-0.95f, 0.95f);
    glEnd();
    glLineWidth(1);

    /* 3. back to the window, and use the texture */
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glViewport(0, 0, 256, 256);
    glClearColor(0.2f, 0.2f, 0.25f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1, 1, -1, 1, 1.5, 10);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0, 0, -3.2f);
    glRotatef(-50, 1, 0, 0);
    glRotatef(20, 0, 0, 1);
    glEnable(GL_TEXTURE_2D);
    glBindTexture(GL_TEXTURE_2D, tex);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glBegin(GL_QUADS);
    glTexCoord2f(0, 0);
    glVertex2f(-1.2f, -1.2f);
    glTexCoord2f(1, 0);
    glVertex2f(1.2f, -1.2f);
    glTexCoord2f(1, 1);
    glVertex2f(1.2f, 1.2f);
    glTexCoord2f(0, 1);
    glVertex2f(-1.2f, 1.2f);
    glEnd();
    glDisable(GL_TEXTURE_2D);

    /* 4. the texels are there */
    texels = malloc(TEX * TEX * 4);
    if (!texels)
        return 1;
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, TEX);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, TEX / 4);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, TEX / 4);
    glWindowPos2i(4, 4);
    glDrawPixels(TEX / 2, TEX / 2, GL_RGBA, GL_UNSIGNED_BYTE, texels);
    free(texels);

    glDeleteFramebuffers(1, &fbo);
    glDeleteRenderbuffers(1, &depth);
    glDeleteTextures(1, &tex);
    return lecture_close(argc, argv, "fbo_render_to_texture");
}
