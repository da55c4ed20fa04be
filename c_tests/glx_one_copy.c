/*
 * glx_one_copy.c -- one softgl behind libOSMesa.so.8, libGL.so.1 and libGLU.so.1.
 *
 * Linked with -lOSMesa only (softgl's name folder first on the library path), then
 * reaching GLX the way piglit's waffle and GLFW do, by dlopen("libGL.so.1"). Every
 * route must give the same function: the linked OSMesa symbols, dlsym of the GL and
 * GLU sonames, glXGetProcAddressARB and OSMesaGetProcAddress; and a context made
 * current through OSMesa must be the one GL calls through libGL.so.1 see (a clear
 * colour set through one name is read back through the other). /proc/self/maps
 * must show one file matching argv[1] (default "softgl"). Every further argument names
 * a function softgl exports: glXGetProcAddressARB must return it, as dlsym does.
 * Exits 0 only if all holds.
 */
#define _GNU_SOURCE
#include <GL/osmesa.h>
#include <dlfcn.h>
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef void (*Proc)(void);
typedef Proc (*GetProc)(const unsigned char *);
typedef void (*ClearColor)(float, float, float, float);
typedef void (*GetFloatv)(unsigned int, float *);

static int failures;

static void same(const char *what, void *a, void *b)
{
    int ok = a != NULL && a == b;
    printf("%-52s %p %p %s\n", what, a, b, ok ? "same" : "DIFFERENT");
    if (!ok)
        failures++;
}

static int mapped_copies(const char *needle)
{
    char seen[8][PATH_MAX], line[PATH_MAX + 256];
    int n = 0, i;
    FILE *maps = fopen("/proc/self/maps", "r");
    if (!maps)
        return -1;
    while (fgets(line, sizeof line, maps)) {
        char *path = strchr(line, '/'), real[PATH_MAX];
        if (!path)
            continue;
        path[strcspn(path, "\n")] = 0;
        if (!realpath(path, real))
            snprintf(real, sizeof real, "%s", path);
        if (!strstr(real, needle))
            continue;
        for (i = 0; i < n && strcmp(seen[i], real) != 0; i++)
            ;
        if (i == n && n < 8)
            snprintf(seen[n++], PATH_MAX, "%s", real);
    }
    fclose(maps);
    return n;
}

int main(int argc, char **argv)
{
    const char *needle = argc > 1 ? argv[1] : "softgl";
    void *gl = dlopen("libGL.so.1", RTLD_NOW | RTLD_LOCAL);
    void *glu = dlopen("libGLU.so.1", RTLD_NOW | RTLD_LOCAL);
    GetProc get = gl ? (GetProc)dlsym(gl, "glXGetProcAddressARB") : NULL;
    OSMesaContext c;
    unsigned char buf[4 * 4 * 4];
    float cc[4] = {0};
    int copies;

    if (!gl || !glu || !get) {
        printf("dlopen: %s\n", dlerror());
        return 1;
    }
    same("OSMesaCreateContext: linked / dlsym(libGL.so.1)", (void *)OSMesaCreateContext,
         dlsym(gl, "OSMesaCreateContext"));
    same("glXGetProcAddressARB(OSMesaMakeCurrent) / linked", (void *)get((const unsigned char *)"OSMesaMakeCurrent"),
         (void *)OSMesaMakeCurrent);
    same("glXSwapBuffers: dlsym(libGL.so.1) / OSMesaGetProcAddress", dlsym(gl, "glXSwapBuffers"),
         (void *)OSMesaGetProcAddress("glXSwapBuffers"));
    same("glXCreateContext: dlsym(libGL.so.1) / glXGetProcAddressARB", dlsym(gl, "glXCreateContext"),
         (void *)get((const unsigned char *)"glXCreateContext"));
    same("gluPerspective: dlsym(libGLU.so.1) / glXGetProcAddressARB", dlsym(glu, "gluPerspective"),
         (void *)get((const unsigned char *)"gluPerspective"));
    same("glEnable: dlsym(libGL.so.1) / OSMesaGetProcAddress", dlsym(gl, "glEnable"),
         (void *)OSMesaGetProcAddress("glEnable"));

    /* One state: a context made current through OSMesa is seen through libGL.so.1. */
    c = OSMesaCreateContext(OSMESA_RGBA, NULL);
    if (!c || !OSMesaMakeCurrent(c, buf, GL_UNSIGNED_BYTE, 4, 4)) {
        printf("OSMesa context failed\n");
        return 1;
    }
    ((ClearColor)dlsym(gl, "glClearColor"))(0.25f, 0.5f, 0.75f, 1.0f);
    ((GetFloatv)OSMesaGetProcAddress("glGetFloatv"))(GL_COLOR_CLEAR_VALUE, cc);
    printf("clear colour set through libGL.so.1, read through OSMesa: %g %g %g\n", cc[0], cc[1],
           cc[2]);
    if (cc[0] != 0.25f || cc[1] != 0.5f || cc[2] != 0.75f)
        failures++;
    OSMesaDestroyContext(c);

    {
        int i, found = 0;
        for (i = 2; i < argc; i++) {
            void *want = dlsym(gl, argv[i]);
            void *got = (void *)get((const unsigned char *)argv[i]);
            if (want && want == got)
                found++;
            else {
                printf("glXGetProcAddressARB(%s) = %p, dlsym %p\n", argv[i], got, want);
                failures++;
            }
        }
        if (argc > 2)
            printf("glXGetProcAddressARB returns all %d of %d exported functions asked for\n",
                   found, argc - 2);
    }

    copies = mapped_copies(needle);
    printf("files mapped matching \"%s\": %d (want 1)\n", needle, copies);
    if (copies != 1)
        failures++;
    printf("%s\n", failures ? "FAIL" : "OK");
    return failures ? 1 : 0;
}
