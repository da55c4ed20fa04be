/*
 * one_copy.c -- proves that this process holds ONE softgl, however it reached it.
 *
 * softgl answers to the names libOSMesa.so.8, libGL.so.1 and libGLU.so.1. A
 * program may link one name, dlopen another and be LD_PRELOADed a third; if the
 * loader ever mapped two copies, each would have its own current context and its
 * own GL state, and a program would draw into nothing. We check that:
 *   1. /proc/self/maps shows exactly one mapped file whose real path contains
 *      the library's name (argv[1], default "softgl");
 *   2. glEnable found by the default symbol search, by OSMesaGetProcAddress and
 *      by dlopen("libGL.so.1") is one pointer; likewise gluPerspective through
 *      dlopen("libGLU.so.1") and OSMesaCreateContext through
 *      dlopen("libOSMesa.so.8").
 * Prints what it found; exits 0 only if all of it holds.
 */
#define _GNU_SOURCE
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glu.h>
#include <dlfcn.h>
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define MAX_FILES 16

static int failures;

/* Count distinct mapped files whose real path contains `needle`. */
static int count_mapped(const char *needle)
{
    char seen[MAX_FILES][PATH_MAX];
    char line[PATH_MAX + 256];
    int n = 0, i;
    FILE *maps = fopen("/proc/self/maps", "r");
    if (!maps) {
        perror("/proc/self/maps");
        return -1;
    }
    while (fgets(line, sizeof line, maps)) {
        char *path = strchr(line, '/'), real[PATH_MAX];
        if (!path)
            continue;
        path[strcspn(path, "\n")] = 0;
        if (!realpath(path, real))
            snprintf(real, sizeof real, "%s", path); /* e.g. "(deleted)" */
        if (!strstr(real, needle))
            continue;
        for (i = 0; i < n && strcmp(seen[i], real) != 0; i++)
            ;
        if (i == n && n < MAX_FILES) {
            snprintf(seen[n++], PATH_MAX, "%s", real);
            printf("mapped: %s\n", real);
        }
    }
    fclose(maps);
    return n;
}

/* `name` looked up in the library opened by soname `lib` must be `expect`. */
static void same(const char *name, void *expect, const char *via, void *got)
{
    int ok = expect != NULL && expect == got;
    printf("%-20s default %p, %-32s %p  %s\n", name, expect, via, got, ok ? "same" : "DIFFERENT");
    if (!ok)
        failures++;
}

static void *from_lib(const char *lib, const char *name)
{
    void *h = dlopen(lib, RTLD_NOW);
    if (!h) {
        printf("dlopen(%s) failed: %s\n", lib, dlerror());
        return NULL;
    }
    return dlsym(h, name);
}

int main(int argc, char **argv)
{
    const char *needle = argc > 1 ? argv[1] : "softgl";
    void *gl_enable = dlsym(RTLD_DEFAULT, "glEnable");
    int copies;

    /* Reference the three families directly too, so a linked build needs them all. */
    void (*volatile linked[3])(void) = {(void (*)(void))glEnable,
                                        (void (*)(void))gluPerspective,
                                        (void (*)(void))OSMesaCreateContext};
    (void)linked;

    same("glEnable", gl_enable, "OSMesaGetProcAddress",
         (void *)OSMesaGetProcAddress("glEnable"));
    same("glEnable", gl_enable, "dlopen(libGL.so.1)", from_lib("libGL.so.1", "glEnable"));
    same("gluPerspective", dlsym(RTLD_DEFAULT, "gluPerspective"), "dlopen(libGLU.so.1)",
         from_lib("libGLU.so.1", "gluPerspective"));
    same("OSMesaCreateContext", dlsym(RTLD_DEFAULT, "OSMesaCreateContext"),
         "dlopen(libOSMesa.so.8)", from_lib("libOSMesa.so.8", "OSMesaCreateContext"));

    copies = count_mapped(needle); /* after the dlopens: they must not add a copy */
    printf("files mapped matching \"%s\": %d (want 1)\n", needle, copies);
    if (copies != 1)
        failures++;

    printf("%s\n", failures ? "FAIL" : "OK");
    return failures ? 1 : 0;
}
