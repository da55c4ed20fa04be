/*
 * gl2_names.c -- a program built against Mesa's libGL that references GL 2.0 names, as
 * Debian's xscreensaver-gl hacks do: linked with -Wl,-z,now, so the loader must find
 * every one of them at start-up, though the program calls them only where the context
 * offers GL 2.0.
 *
 * On a context below 2.0 (softgl's 1.5) it calls a few anyway, with pointers nobody may
 * read: each must return its null value (0, GL_FALSE) and record GL_INVALID_OPERATION,
 * and stay out of the version and GL_EXTENSIONS. Without a current context a stub does
 * nothing. glXGetProcAddress gives the same functions the loader bound.
 * Prints "OK" and exits 0 when all holds; "GL 2.0 context: stubs not called" and 0 on a
 * context that offers 2.0 (Mesa).
 */
#define GL_GLEXT_PROTOTYPES
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/glx.h>
#include <X11/Xlib.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

static int failures;

static void check(int ok, const char *what)
{
    printf("%-64s %s\n", what, ok ? "ok" : "FAILED");
    if (!ok)
        failures++;
}

/* A pointer that faults if anything reads or writes it. */
#define POISON ((void *)(uintptr_t)0x10)

/* Every GL 2.0 name the program references; the loader binds them all at start. */
static void (*const referenced[])(void) = {
    (void (*)(void))glCreateShader,        (void (*)(void))glShaderSource,
    (void (*)(void))glCompileShader,       (void (*)(void))glGetShaderiv,
    (void (*)(void))glGetShaderInfoLog,    (void (*)(void))glCreateProgram,
    (void (*)(void))glAttachShader,        (void (*)(void))glLinkProgram,
    (void (*)(void))glGetProgramiv,        (void (*)(void))glGetProgramInfoLog,
    (void (*)(void))glUseProgram,          (void (*)(void))glDeleteShader,
    (void (*)(void))glDeleteProgram,       (void (*)(void))glGetUniformLocation,
    (void (*)(void))glGetAttribLocation,   (void (*)(void))glUniform1i,
    (void (*)(void))glUniform1f,           (void (*)(void))glUniform4fv,
    (void (*)(void))glUniformMatrix4fv,    (void (*)(void))glEnableVertexAttribArray,
    (void (*)(void))glDisableVertexAttribArray, (void (*)(void))glVertexAttribPointer,
    (void (*)(void))glIsShader,            (void (*)(void))glIsProgram,
};

int main(void)
{
    Display *dpy = XOpenDisplay(NULL);
    int attrs[] = {GLX_RGBA, GLX_DOUBLEBUFFER, GLX_RED_SIZE, 1, None};
    XVisualInfo *vi;
    GLXContext ctx;
    Window win;
    XSetWindowAttributes swa;
    const char *version, *ext;
    unsigned i;

    if (!dpy) {
        printf("no display\n");
        return 2;
    }
    for (i = 0; i < sizeof referenced / sizeof referenced[0]; i++)
        if (!referenced[i])
            failures++;
    check(failures == 0, "every referenced GL 2.0 name is bound");

    /* No context yet: the stub does nothing and returns its null value. */
    check(glCreateShader(GL_VERTEX_SHADER) == 0, "glCreateShader without a context: 0");
    glUniform4fv(0, 1, POISON);

    vi = glXChooseVisual(dpy, DefaultScreen(dpy), attrs);
    if (!vi) {
        printf("no visual\n");
        return 2;
    }
    swa.colormap = XCreateColormap(dpy, RootWindow(dpy, vi->screen), vi->visual, AllocNone);
    swa.border_pixel = 0;
    win = XCreateWindow(dpy, RootWindow(dpy, vi->screen), 0, 0, 64, 64, 0, vi->depth,
                        InputOutput, vi->visual, CWColormap | CWBorderPixel, &swa);
    ctx = glXCreateContext(dpy, vi, NULL, True);
    if (!ctx || !glXMakeCurrent(dpy, win, ctx)) {
        printf("no context\n");
        return 2;
    }
    version = (const char *)glGetString(GL_VERSION);
    ext = (const char *)glGetString(GL_EXTENSIONS);
    printf("GL_VERSION %s\n", version ? version : "(null)");
    if (version && version[0] >= '2') {
        printf("GL 2.0 context: stubs not called\n");
        return failures ? 1 : 0;
    }
    check(glGetError() == GL_NO_ERROR, "a new context has no error");

    /* The program reaches the names as the xscreensaver hacks do, by direct calls. */
    check(glCreateShader(GL_VERTEX_SHADER) == 0, "glCreateShader returns 0");
    check(glGetError() == GL_INVALID_OPERATION, "... and records GL_INVALID_OPERATION");
    check(glGetError() == GL_NO_ERROR, "... once");
    glShaderSource(1, 4, POISON, POISON);
    check(glGetError() == GL_INVALID_OPERATION, "glShaderSource with poison pointers");
    glGetShaderiv(1, GL_COMPILE_STATUS, POISON);
    check(glGetError() == GL_INVALID_OPERATION, "glGetShaderiv leaves its pointer alone");
    check(glIsProgram(1) == GL_FALSE, "glIsProgram returns GL_FALSE");
    check(glGetUniformLocation(1, POISON) == 0, "glGetUniformLocation returns 0");
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 4, GL_FLOAT, GL_FALSE, 0, POISON);
    glUniform4fv(0, 1, POISON);
    check(glGetError() == GL_INVALID_OPERATION, "glEnableVertexAttribArray, glUniform4fv");
    check(glGetError() == GL_NO_ERROR, "the first error is kept, the rest dropped");

    /* glXGetProcAddress finds the functions the loader bound; names outside the
     * registry stay unknown. */
    check(glXGetProcAddress((const GLubyte *)"glCreateShader") == (void (*)(void))glCreateShader,
          "glXGetProcAddress(glCreateShader) is the bound stub");
    check(glXGetProcAddress((const GLubyte *)"glUniform4fv") == (void (*)(void))glUniform4fv,
          "glXGetProcAddress(glUniform4fv) is the bound stub");
    check(glXGetProcAddress((const GLubyte *)"glNoSuchCommand") == NULL,
          "glXGetProcAddress(glNoSuchCommand) is NULL");

    /* Nothing of GL 2.0 is claimed. */
    check(version && version[0] == '1', "GL_VERSION stays 1.x");
    check(ext && !strstr(ext, "GL_ARB_shader_objects") && !strstr(ext, "GL_ARB_vertex_shader"),
          "GL_EXTENSIONS names no shader extension");

    /* The context still draws. */
    glClearColor(0, 1, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    {
        unsigned char px[4] = {0};
        glReadPixels(1, 1, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
        check(px[1] == 255 && px[0] == 0, "the context still clears and reads back");
    }
    glXSwapBuffers(dpy, win);
    check(glGetError() == GL_NO_ERROR, "no error after");

    glXMakeCurrent(dpy, None, NULL);
    glXDestroyContext(dpy, ctx);
    XCloseDisplay(dpy);
    printf(failures ? "FAILED\n" : "OK\n");
    return failures ? 1 : 0;
}
