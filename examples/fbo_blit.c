/*
 * fbo_blit.c -- glBlitFramebuffer (GL_ARB_framebuffer_object): copy a rectangle from
 * the read framebuffer to the draw framebuffer, scaling and flipping on the way.
 *
 * A 64x64 picture is drawn into a renderbuffer, then blitted into the window four
 * times: 1:1, enlarged 3x with NEAREST (blocky), enlarged with LINEAR (smooth), and
 * upside down and mirrored (the destination corners given in reverse order).
 */
#define GL_GLEXT_PROTOTYPES
#include "lecture.h"

#define S 64

int main(int argc, char **argv)
{
    GLuint fbo, rb;
    int i;

    lecture_open(320, 256);
    glClearColor(0.1f, 0.1f, 0.12f, 1);
    glClear(GL_COLOR_BUFFER_BIT);

    glGenRenderbuffers(1, &rb);
    glBindRenderbuffer(GL_RENDERBUFFER, rb);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, S, S);
    glGenFramebuffers(1, &fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, rb);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
        return 1;

    /* the picture: a checker corner, a shaded triangle, a diagonal line */
    glViewport(0, 0, S, S);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, S, 0, S, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClearColor(0.9f, 0.9f, 0.8f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_QUADS);
    for (i = 0; i < 16; i++) {
        int x = (i % 4) * 6, y = (i / 4) * 6;
        if ((i + i / 4) % 2)
            glColor3f(0.1f, 0.1f, 0.1f);
        else
            glColor3f(0.9f, 0.5f, 0.1f);
        glVertex2i(x, y);
        glVertex2i(x + 6, y);
        glVertex2i(x + 6, y + 6);
        glVertex2i(x, y + 6);
    }
    glEnd();
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0);
    glVertex2f(30, 8);
    glColor3f(0, 1, 0);
    glVertex2f(60, 30);
    glColor3f(0, 0, 1);
    glVertex2f(36, 60);
    glEnd();
    glColor3f(0.2f, 0.2f, 0.8f);
    glBegin(GL_LINES);
    glVertex2f(2, 62);
    glVertex2f(28, 30);
    glEnd();

    /* read from the object, draw into the window */
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
    glBlitFramebuffer(0, 0, S, S, 8, 184, 8 + S, 184 + S, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glBlitFramebuffer(0, 0, S, S, 8, 8, 8 + 2 * S + S / 2, 8 + 2 * S + S / 2,
                      GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glBlitFramebuffer(8, 8, 40, 40, 176, 8, 176 + 136, 8 + 136, GL_COLOR_BUFFER_BIT,
                      GL_LINEAR);
    glBlitFramebuffer(0, 0, S, S, 176 + 2 * S, 248, 176, 152, GL_COLOR_BUFFER_BIT,
                      GL_NEAREST);

    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glDeleteFramebuffers(1, &fbo);
    glDeleteRenderbuffers(1, &rb);
    return lecture_close(argc, argv, "fbo_blit");
}
