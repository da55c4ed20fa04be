/*
 * fbo_multisample.c -- a multisample renderbuffer (glRenderbufferStorageMultisample)
 * resolved with glBlitFramebuffer.
 *
 *   1. a framebuffer object whose colour renderbuffer has 4 samples a pixel (or as
 *      many as GL_MAX_SAMPLES allows: Mesa's softpipe has none, and then the picture
 *      comes out aliased),
 *   2. a fan of thin triangles drawn into it (their edges are where samples matter),
 *   3. a blit of the same size into a single-sample framebuffer object resolves it,
 *   4. a second blit enlarges the resolved picture 2x with NEAREST into the window,
 *      so each pixel of the edges shows as a 2x2 block.
 */
#define GL_GLEXT_PROTOTYPES
#include <math.h>
#include "lecture.h"

#define S 128

static GLuint make_fbo(int samples, GLuint *rb)
{
    GLuint fbo;
    glGenRenderbuffers(1, rb);
    glBindRenderbuffer(GL_RENDERBUFFER, *rb);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_RGBA8, S, S);
    glGenFramebuffers(1, &fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, *rb);
    return fbo;
}

int main(int argc, char **argv)
{
    GLuint ms, ms_rb, single, single_rb;
    GLint samples = 0, max_samples = 0;
    int i;

    lecture_open(2 * S, 2 * S);

    single = make_fbo(0, &single_rb);
    glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
    ms = make_fbo(max_samples < 4 ? max_samples : 4, &ms_rb);
    glGetRenderbufferParameteriv(GL_RENDERBUFFER, GL_RENDERBUFFER_SAMPLES, &samples);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
        fprintf(stderr, "framebuffer incomplete (samples %d)\n", samples);
        return 1;
    }

    glViewport(0, 0, S, S);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1, 1, -1, 1, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClearColor(0.95f, 0.95f, 0.9f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_TRIANGLES);
    for (i = 0; i < 12; i++) {
        float a0 = i * 0.5236f, a1 = a0 + 0.2f;
        glColor3f(0.5f + 0.4f * cosf(a0), 0.3f, 0.5f + 0.4f * sinf(a0));
        glVertex2f(0.05f * cosf(a0 + 1.5f), 0.05f * sinf(a0 + 1.5f));
        glVertex2f(0.95f * cosf(a0), 0.95f * sinf(a0));
        glVertex2f(0.95f * cosf(a1), 0.95f * sinf(a1));
    }
    glEnd();

    /* 3. resolve: same rectangle, single-sample destination */
    glBindFramebuffer(GL_READ_FRAMEBUFFER, ms);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, single);
    glBlitFramebuffer(0, 0, S, S, 0, 0, S, S, GL_COLOR_BUFFER_BIT, GL_NEAREST);

    /* 4. enlarge into the window */
    glBindFramebuffer(GL_READ_FRAMEBUFFER, single);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
    glBlitFramebuffer(0, 0, S, S, 0, 0, 2 * S, 2 * S, GL_COLOR_BUFFER_BIT, GL_NEAREST);

    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glDeleteFramebuffers(1, &ms);
    glDeleteFramebuffers(1, &single);
    glDeleteRenderbuffers(1, &ms_rb);
    glDeleteRenderbuffers(1, &single_rb);
    return lecture_close(argc, argv, "fbo_multisample");
}
