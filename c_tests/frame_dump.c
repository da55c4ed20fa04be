/*
 * frame_dump.c -- an LD_PRELOAD shim that writes the frames a program presents on
 * Mesa's libGL, as `softgl run --dump` does on softgl, so the two can be compared.
 *
 * A frame is a glXSwapBuffers of a double-buffered drawable (the back buffer, read just
 * before the swap: what the swap shows), or a glFlush/glFinish while a single-buffered
 * drawable is current (its front buffer). Frames go to $FRAME_DUMP_DIR/frame-00001.ppm,
 * ...; with $FRAME_DUMP_FRAMES=N the process ends with status 0 after frame N (C stdio
 * flushed, then _exit, as softgl does).
 *
 * Build: cc -shared -fPIC -O1 frame_dump.c -o frame_dump.so -lGL -lX11 -ldl
 */
#define _GNU_SOURCE
#include <GL/gl.h>
#include <GL/glx.h>
#include <X11/Xlib.h>
#include <dlfcn.h>
#include <stdio.h>
#include <stdlib.h>
#include <unistd.h>

static int presented;

static void frame(Display *dpy, GLXDrawable d, GLenum buffer)
{
    const char *dir = getenv("FRAME_DUMP_DIR");
    const char *last = getenv("FRAME_DUMP_FRAMES");
    presented++;
    if (dir && *dir) {
        Window root;
        int x, y;
        unsigned w, h, bw, depth;
        GLint read_buffer;
        unsigned char *px;
        char path[4096];
        FILE *f;
        if (!XGetGeometry(dpy, d, &root, &x, &y, &w, &h, &bw, &depth))
            return;
        px = malloc((size_t)w * h * 3);
        glGetIntegerv(GL_READ_BUFFER, &read_buffer);
        glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT);
        glPixelStorei(GL_PACK_ALIGNMENT, 1);
        glPixelStorei(GL_PACK_ROW_LENGTH, 0);
        glPixelStorei(GL_PACK_SKIP_ROWS, 0);
        glPixelStorei(GL_PACK_SKIP_PIXELS, 0);
        glReadBuffer(buffer);
        glReadPixels(0, 0, (GLsizei)w, (GLsizei)h, GL_RGB, GL_UNSIGNED_BYTE, px);
        glReadBuffer((GLenum)read_buffer);
        glPopClientAttrib();
        snprintf(path, sizeof path, "%s/frame-%05d.ppm", dir, presented);
        f = fopen(path, "wb");
        if (f) {
            fprintf(f, "P6\n%u %u\n255\n", w, h);
            for (y = (int)h - 1; y >= 0; y--) /* GL's rows go up, PPM's down */
                fwrite(px + (size_t)y * w * 3, 3, w, f);
            fclose(f);
        }
        free(px);
    }
    if (last && presented >= atoi(last)) {
        fflush(NULL);
        _exit(0);
    }
}

static void *next(const char *name)
{
    return dlsym(RTLD_NEXT, name);
}

void glXSwapBuffers(Display *dpy, GLXDrawable d)
{
    static void (*real)(Display *, GLXDrawable);
    GLboolean dbl = GL_FALSE;
    if (!real)
        real = (void (*)(Display *, GLXDrawable))next("glXSwapBuffers");
    glGetBooleanv(GL_DOUBLEBUFFER, &dbl);
    if (dbl && glXGetCurrentDrawable() == d)
        frame(dpy, d, GL_BACK);
    real(dpy, d);
}

static void flushed(void)
{
    GLboolean dbl = GL_TRUE;
    GLXDrawable d = glXGetCurrentDrawable();
    if (!d)
        return;
    glGetBooleanv(GL_DOUBLEBUFFER, &dbl);
    if (!dbl)
        frame(glXGetCurrentDisplay(), d, GL_FRONT);
}

void glFlush(void)
{
    static void (*real)(void);
    if (!real)
        real = (void (*)(void))next("glFlush");
    real();
    flushed();
}

void glFinish(void)
{
    static void (*real)(void);
    if (!real)
        real = (void (*)(void))next("glFinish");
    real();
    flushed();
}
