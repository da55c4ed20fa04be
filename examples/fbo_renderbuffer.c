/*
 * fbo_renderbuffer.c -- draw into renderbuffers (GL_EXT_framebuffer_object with
 * GL_EXT_packed_depth_stencil) and read the picture back.
 *
 *   1. a framebuffer object with an RGBA8 colour renderbuffer and one DEPTH24_STENCIL8
 *      renderbuffer attached at both the depth and the stencil attachment points,
 *   2. a stencil mask (a disc of triangles writes 1), then a depth-tested scene drawn
 *      only where the stencil is 1, then a different colour where it is 0,
 *   3. glReadPixels brings the colour back to client memory and glDrawPixels shows
 *      it twice in the window: as read, and mirrored with a negative zoom.
 * The EXT names are used here, as programs of that era did.
 */
#define GL_GLEXT_PROTOTYPES
#include <math.h>
#include "lecture.h"

#define W 120
#define H 120

static void disc(float cx, float cy, float r)
{
    int i;
    glBegin(GL_TRIANGLE_FAN);
    glVertex2f(cx, cy);
    for (i = 0; i <= 48; i++) {
        float a = (float)i / 48 * 6.2831853f;
        glVertex2f(cx + r * cosf(a), cy + r * sinf(a));
    }
    glEnd();
}

int main(int argc, char **argv)
{
    GLuint fbo, rb[2];
    GLenum status;
    static unsigned char pixels[W * H * 4];

    lecture_open(256, 160);
    glClearColor(0.15f, 0.15f, 0.2f, 1);
    glClear(GL_COLOR_BUFFER_BIT);

    glGenFramebuffersEXT(1, &fbo);
    glBindFramebufferEXT(GL_FRAMEBUFFER_EXT, fbo);
    glGenRenderbuffersEXT(2, rb);
    glBindRenderbufferEXT(GL_RENDERBUFFER_EXT, rb[0]);
    glRenderbufferStorageEXT(GL_RENDERBUFFER_EXT, GL_RGBA8, W, H);
    glBindRenderbufferEXT(GL_RENDERBUFFER_EXT, rb[1]);
    glRenderbufferStorageEXT(GL_RENDERBUFFER_EXT, GL_DEPTH24_STENCIL8_EXT, W, H);
    glFramebufferRenderbufferEXT(GL_FRAMEBUFFER_EXT, GL_COLOR_ATTACHMENT0_EXT,
                                 GL_RENDERBUFFER_EXT, rb[0]);
    glFramebufferRenderbufferEXT(GL_FRAMEBUFFER_EXT, GL_DEPTH_ATTACHMENT_EXT,
                                 GL_RENDERBUFFER_EXT, rb[1]);
    glFramebufferRenderbufferEXT(GL_FRAMEBUFFER_EXT, GL_STENCIL_ATTACHMENT_EXT,
                                 GL_RENDERBUFFER_EXT, rb[1]);
    status = glCheckFramebufferStatusEXT(GL_FRAMEBUFFER_EXT);
    if (status != GL_FRAMEBUFFER_COMPLETE_EXT) {
        fprintf(stderr, "framebuffer incomplete: 0x%04x\n", status);
        return 1;
    }

    glViewport(0, 0, W, H);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, W, 0, H, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClearColor(1, 1, 1, 1);
    glClearStencil(0);
    glClearDepth(1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);

    /* 2. the stencil mask: 1 inside the disc, no colour written */
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_ALWAYS, 1, 0xff);
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    disc(W / 2.0f, H / 2.0f, 45);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);

    /* inside: two overlapping depth-tested bars */
    glStencilFunc(GL_EQUAL, 1, 0xff);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    glEnable(GL_DEPTH_TEST);
    glBegin(GL_QUADS);
    glColor3f(0.9f, 0.2f, 0.1f);
    glVertex3f(10, 40, -0.5f);
    glVertex3f(110, 40, 0.5f);
    glVertex3f(110, 70, 0.5f);
    glVertex3f(10, 70, -0.5f);
    glColor3f(0.1f, 0.4f, 0.9f);
    glVertex3f(50, 5, 0.0f);
    glVertex3f(75, 5, 0.0f);
    glVertex3f(75, 115, 0.0f);
    glVertex3f(50, 115, 0.0f);
    glEnd();
    glDisable(GL_DEPTH_TEST);

    /* outside: stripes */
    glStencilFunc(GL_NOTEQUAL, 1, 0xff);
    glColor3f(0.2f, 0.7f, 0.3f);
    glBegin(GL_QUADS);
    {
        int x;
        for (x = 0; x < W; x += 12) {
            glVertex2i(x, 0);
            glVertex2i(x + 6, 0);
            glVertex2i(x + 6, H);
            glVertex2i(x, H);
        }
    }
    glEnd();
    glDisable(GL_STENCIL_TEST);

    /* 3. read back, show in the window */
    glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
    glBindFramebufferEXT(GL_FRAMEBUFFER_EXT, 0);
    glViewport(0, 0, 256, 160);
    glWindowPos2i(8, 20);
    glDrawPixels(W, H, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
    glWindowPos2i(128 + W, 20);
    glPixelZoom(-1, 1);
    glDrawPixels(W, H, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
    glPixelZoom(1, 1);

    glDeleteRenderbuffersEXT(2, rb);
    glDeleteFramebuffersEXT(1, &fbo);
    return lecture_close(argc, argv, "fbo_renderbuffer");
}
