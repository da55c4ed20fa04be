/* diff_player: replays a trace (one GL or GLU call a line) into a 64x64 OSMesa RGBA
 * context with depth, stencil and accumulation buffers, and prints, a line per call,
 * what the call returned or wrote and glGetError after it; at the end it writes the
 * colour buffer as PPM. Compiled against Mesa's OSMesa and GLU; the same binary runs on
 * softgl through a folder of its names on LD_LIBRARY_PATH (src/tools/diff).
 *
 * A line is `glName ARG...` or `gluName ARG...` (see scripts/gen_diff_calls.py for the
 * argument forms); `#` starts a comment. GLU calls take the player's one quadric and
 * tessellator: gluQuadricDrawStyle/Normals/Orientation/Texture, gluSphere, gluCylinder,
 * gluDisk, gluPartialDisk; gluTessPolygon WINDING BOUNDARY_ONLY NX NY NZ [x,y,z,...]
 * [...] (a contour an array) draws through glBegin/glVertex/glEnd with a combine
 * callback; gluBuild1DMipmaps/gluBuild2DMipmaps, gluPerspective, gluLookAt,
 * gluOrtho2D.
 *
 * DIFF_NEUTRAL=ID,ID... turns on workarounds for known Mesa deviations
 * (c_tests/mesa_deviations.txt): each replays the trace in a way the spec says draws
 * the same, or that leaves out the one stage Mesa gets wrong, so that a difference
 * that goes away with it is that deviation.
 *
 * usage: diff_player TRACE OUT.ppm */
#define GL_GLEXT_PROTOTYPES
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/glu.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define W 64
#define H 64
#define MAXTOK 4096

struct enum_name { const char *name; unsigned value; };
struct call { const char *name; void (*fn)(void); };

enum kind { K_F, K_D, K_I, K_UI, K_S, K_US, K_B, K_UB, K_RAW };

static char *tok[MAXTOK];
static int ntok, lineno;
static const char *cmd;

static void fail(const char *what) {
    fprintf(stderr, "line %d: %s: %s\n", lineno, cmd ? cmd : "", what);
    exit(2);
}

static void need(int n) {
    if (ntok - 1 < n) fail("too few arguments");
}

static const struct enum_name GLU_ENUMS[] = {
    {"GLU_FILL", GLU_FILL}, {"GLU_LINE", GLU_LINE}, {"GLU_POINT", GLU_POINT},
    {"GLU_SILHOUETTE", GLU_SILHOUETTE}, {"GLU_SMOOTH", GLU_SMOOTH}, {"GLU_FLAT", GLU_FLAT},
    {"GLU_NONE", GLU_NONE}, {"GLU_OUTSIDE", GLU_OUTSIDE}, {"GLU_INSIDE", GLU_INSIDE},
    {"GLU_TESS_WINDING_ODD", GLU_TESS_WINDING_ODD},
    {"GLU_TESS_WINDING_NONZERO", GLU_TESS_WINDING_NONZERO},
    {"GLU_TESS_WINDING_POSITIVE", GLU_TESS_WINDING_POSITIVE},
    {"GLU_TESS_WINDING_NEGATIVE", GLU_TESS_WINDING_NEGATIVE},
    {"GLU_TESS_WINDING_ABS_GEQ_TWO", GLU_TESS_WINDING_ABS_GEQ_TWO},
};

static const struct enum_name *ENUM_TABLE;
static size_t ENUM_COUNT;

static int by_name(const void *k, const void *e) {
    return strcmp((const char *)k, ((const struct enum_name *)e)->name);
}

/* An enum name, or names joined by |, as a number; 0 when it is not one. */
static int enum_value(const char *t, long long *v) {
    if (strncmp(t, "GL", 2) != 0) return 0;
    *v = 0;
    char name[128];
    while (*t) {
        size_t n = strcspn(t, "|");
        if (n >= sizeof name) fail("enum name too long");
        memcpy(name, t, n);
        name[n] = 0;
        const struct enum_name *e = bsearch(name, ENUM_TABLE, ENUM_COUNT, sizeof *e, by_name);
        if (!e) {
            e = NULL;
            for (size_t i = 0; i < sizeof GLU_ENUMS / sizeof *GLU_ENUMS; i++)
                if (!strcmp(GLU_ENUMS[i].name, name)) e = &GLU_ENUMS[i];
        }
        if (!e) fail("unknown enum name");
        *v |= e->value;
        t += n + (t[n] == '|');
    }
    return 1;
}

static long long to_int(const char *t) {
    long long v;
    if (enum_value(t, &v)) return v;
    if (!strcmp(t, "true")) return 1;
    if (!strcmp(t, "false")) return 0;
    char *end;
    long long i = strtoll(t, &end, 0);
    if (*end == 0 && end != t) return i;
    double d = strtod(t, &end);
    if (end == t) fail("not a number");
    if (d != d) return 0;
    if (d >= 9.2e18) return INT64_MAX;
    if (d <= -9.2e18) return INT64_MIN;
    return (long long)d;
}

static double to_float(const char *t) {
    long long v;
    if (enum_value(t, &v)) return (double)v;
    char *end;
    double d = strtod(t, &end);
    if (end == t) fail("not a number");
    return d;
}

static long long I(int i) { return to_int(tok[i + 1]); }
static double F(int i) { return to_float(tok[i + 1]); }

static size_t kind_size(enum kind k) {
    switch (k) {
    case K_F: return 4;
    case K_D: return 8;
    case K_I: case K_UI: return 4;
    case K_S: case K_US: return 2;
    default: return 1;
    }
}

static uint64_t rng_state;
static unsigned rnd(void) {
    rng_state ^= rng_state >> 12;
    rng_state ^= rng_state << 25;
    rng_state ^= rng_state >> 27;
    return (unsigned)((rng_state * 0x2545F4914F6CDD1Dull) >> 32);
}

/* Data for a `const T *` argument. Never freed: vertex arrays keep pointers. */
static void *P(int i, enum kind k) {
    const char *t = tok[i + 1];
    if (!strcmp(t, "NULL")) return NULL;
    if (!strncmp(t, "off:", 4)) return (void *)(uintptr_t)strtoull(t + 4, NULL, 0);
    if (!strncmp(t, "@img:", 5)) {
        /* W x H x D texels of C bytes, rows packed to 4 bytes (padded to 8 in the
         * allocation, so any unpack alignment stays inside): 2x2 checks of two
         * colours of the seed's, the alpha a gradient. */
        int w, h, d, c;
        unsigned seed;
        if (sscanf(t + 5, "%d:%d:%d:%d:%u", &w, &h, &d, &c, &seed) != 5 || w < 0 || h < 0 ||
            d < 0 || c < 1 || c > 8 || w > 4096 || h > 4096 || d > 256)
            fail("bad @img");
        size_t row4 = ((size_t)w * c + 3) / 4 * 4, row8 = ((size_t)w * c + 7) / 8 * 8;
        size_t n = row8 * h * (d ? d : 1) + 64;
        unsigned char *b = malloc(n);
        if (!b) fail("out of memory");
        rng_state = seed * 2654435761u + 1;
        unsigned char ca[8], cb[8];
        for (int j = 0; j < 8; j++) ca[j] = rnd(), cb[j] = rnd();
        for (size_t o = 0; o < n; o++) {
            size_t r = o / row4, x = (o % row4) / c, j = (o % row4) % c;
            int odd = ((x >> 1) ^ (r >> 1)) & 1;
            unsigned char v = odd ? ca[j] : cb[j];
            if (c == 4 && j == 3) v = (unsigned char)(255 - (x * 255 / (w ? w : 1)) / 2);
            b[o] = v;
        }
        return b;
    }
    if (!strncmp(t, "@bytes:", 7)) {
        size_t n;
        unsigned seed;
        if (sscanf(t + 7, "%zu:%u", &n, &seed) != 2 || n > (1u << 24)) fail("bad @bytes");
        unsigned char *b = malloc(n + 64);
        if (!b) fail("out of memory");
        rng_state = seed * 2654435761u + 7;
        for (size_t o = 0; o < n + 64; o++) b[o] = rnd();
        return b;
    }
    /* An inline array, its element type named for void pointers. */
    static const struct { const char *p; enum kind k; } pre[] = {
        {"f[", K_F}, {"d[", K_D}, {"i[", K_I}, {"ui[", K_UI}, {"s[", K_S},
        {"us[", K_US}, {"b[", K_B}, {"ub[", K_UB}};
    for (size_t j = 0; j < sizeof pre / sizeof *pre; j++)
        if (!strncmp(t, pre[j].p, strlen(pre[j].p))) {
            k = pre[j].k;
            t += strlen(pre[j].p) - 1;
        }
    if (t[0] != '[') fail("expected an array");
    if (k == K_RAW) k = K_UB;
    size_t cap = 16, n = 0, es = kind_size(k);
    unsigned char *b = calloc(cap + 16, es);
    const char *p = t + 1;
    char item[128];
    while (*p && *p != ']') {
        size_t m = strcspn(p, ",]");
        if (m >= sizeof item) fail("array item too long");
        memcpy(item, p, m);
        item[m] = 0;
        p += m + (p[m] == ',');
        if (n == cap) {
            cap *= 2;
            b = realloc(b, (cap + 16) * es);
            memset(b + n * es, 0, (cap + 16 - n) * es);
        }
        void *e = b + n * es;
        switch (k) {
        case K_F: *(GLfloat *)e = (GLfloat)to_float(item); break;
        case K_D: *(GLdouble *)e = to_float(item); break;
        case K_I: *(GLint *)e = (GLint)to_int(item); break;
        case K_UI: *(GLuint *)e = (GLuint)to_int(item); break;
        case K_S: *(GLshort *)e = (GLshort)to_int(item); break;
        case K_US: *(GLushort *)e = (GLushort)to_int(item); break;
        case K_B: *(GLbyte *)e = (GLbyte)to_int(item); break;
        default: *(GLubyte *)e = (GLubyte)to_int(item); break;
        }
        n++;
    }
    return b;
}

/* The buffer a command writes, and what is printed of it. */
static union { unsigned char b[1 << 16]; double align; } outbuf;
static char line_out[1 << 16];
static size_t out_len;

static void say(const char *fmt, ...) __attribute__((format(printf, 1, 2)));
#include <stdarg.h>
static void say(const char *fmt, ...) {
    va_list ap;
    va_start(ap, fmt);
    int n = vsnprintf(line_out + out_len, sizeof line_out - out_len, fmt, ap);
    va_end(ap);
    if (n > 0) out_len += (size_t)n < sizeof line_out - out_len ? (size_t)n : 0;
}

static void sayf(double v) {
    if (v != v) say(" nan");
    else if (isinf(v)) say(v > 0 ? " inf" : " -inf");
    else say(" %.6g", v == 0 ? 0.0 : v);
}

static void *OUT(enum kind k) {
    (void)k;
    memset(outbuf.b, 0xAB, sizeof outbuf.b);
    return outbuf.b;
}

/* Typed values up to the first one left as the fill (at most 32); bytes and raw data
 * as a hash of the whole buffer. */
static void print_out(enum kind k) {
    say(" out");
    if (k == K_UB || k == K_RAW || k == K_B) {
        uint64_t h = 1469598103934665603ull;
        for (size_t i = 0; i < sizeof outbuf.b; i++) h = (h ^ outbuf.b[i]) * 1099511628211ull;
        say(" #%016llx", (unsigned long long)h);
        return;
    }
    size_t es = kind_size(k);
    static const unsigned char fill[8] = {0xAB, 0xAB, 0xAB, 0xAB, 0xAB, 0xAB, 0xAB, 0xAB};
    for (int i = 0; i < 32; i++) {
        const unsigned char *e = outbuf.b + i * es;
        if (!memcmp(e, fill, es)) break;
        switch (k) {
        case K_F: sayf(*(const GLfloat *)e); break;
        case K_D: sayf(*(const GLdouble *)e); break;
        case K_I: say(" %d", *(const GLint *)e); break;
        case K_UI: say(" %u", *(const GLuint *)e); break;
        case K_S: say(" %d", *(const GLshort *)e); break;
        case K_US: say(" %u", *(const GLushort *)e); break;
        default: break;
        }
    }
}

static void print_ret_i(long long v) { say(" ret %lld", v); }
static void print_ret_f(double v) __attribute__((unused));
static void print_ret_f(double v) { say(" ret"); sayf(v); }

#include "diff_calls.h"

/* ---- by hand: buffers GL keeps ---- */

static GLfloat *feedback;
static GLuint *selection;
static GLint buffer_size;
static int feedback_values;         /* per vertex, of the feedback buffer's type */
static int feedback_given, select_given; /* a valid glFeedbackBuffer / glSelectBuffer */
static int neutral_on(const char *id);

static void w_glFeedbackBuffer(void) {
    need(3);
    GLint n = (GLint)I(0), mode;
    GLenum type = (GLenum)I(1);
    glGetIntegerv(GL_RENDER_MODE, &mode);
    buffer_size = n > 0 && n < (1 << 20) ? n : 0;
    feedback = calloc((size_t)buffer_size + 1, sizeof *feedback);
    glFeedbackBuffer((GLsizei)n, type, n > 0 && n < (1 << 20) ? feedback : NULL);
    static const GLenum types[5] = {GL_2D, GL_3D, GL_3D_COLOR, GL_3D_COLOR_TEXTURE,
                                    GL_4D_COLOR_TEXTURE};
    static const int values[5] = {2, 3, 7, 11, 12};
    for (int i = 0; i < 5; i++)
        if (type == types[i] && n > 0 && mode != GL_FEEDBACK)
            feedback_values = values[i], feedback_given = 1;
}

static void w_glSelectBuffer(void) {
    need(2);
    GLint n = (GLint)I(0), mode;
    glGetIntegerv(GL_RENDER_MODE, &mode);
    buffer_size = n > 0 && n < (1 << 20) ? n : 0;
    selection = calloc((size_t)buffer_size + 1, sizeof *selection);
    glSelectBuffer((GLsizei)n, n > 0 && n < (1 << 20) ? selection : NULL);
    if (n > 0 && mode != GL_SELECT) select_given = 1;
}

/* The mode left decides what the returned count counts: print those values. With the
 * feedback_line_reset workaround a LINE_RESET_TOKEN prints as a LINE_TOKEN (the
 * buffer walked token by token, so that no vertex value is taken for one). */
/* clip_edges: the line items of a feedback array that run along one boundary of the
 * clip volume (both ends on the same viewport edge or depth range end) left out: edges
 * clipping makes (2.12), which Mesa does not return. Returns the array's new length. */
static GLint drop_clip_edges(GLint n) {
    GLint vp[4];
    GLfloat dr[2];
    glGetIntegerv(GL_VIEWPORT, vp);
    glGetFloatv(GL_DEPTH_RANGE, dr);
    int size = feedback_values;
    GLint o = 0;
    for (GLint i = 0; i < n;) {
        int t = (int)feedback[i], len;
        if (t == GL_LINE_TOKEN || t == GL_LINE_RESET_TOKEN) len = 1 + 2 * size;
        else if (t == GL_POLYGON_TOKEN && i + 1 < n) len = 2 + (int)feedback[i + 1] * size;
        else if (t == GL_PASS_THROUGH_TOKEN) len = 2;
        else len = 1 + size;
        if (i + len > n) len = n - i;
        int along = 0;
        if ((t == GL_LINE_TOKEN || t == GL_LINE_RESET_TOKEN) && len == 1 + 2 * size) {
            const GLfloat *a = feedback + i + 1, *b = a + size;
            double edges[3][2] = {{vp[0], vp[0] + vp[2]}, {vp[1], vp[1] + vp[3]}, {dr[0], dr[1]}};
            for (int c = 0; c < (size >= 3 ? 3 : 2); c++)
                for (int e = 0; e < 2; e++)
                    if (fabs(a[c] - edges[c][e]) < 1e-3 && fabs(b[c] - edges[c][e]) < 1e-3) along = 1;
        }
        if (!along) memmove(feedback + o, feedback + i, (size_t)len * sizeof *feedback), o += len;
        i += len;
    }
    return o;
}

static void w_glRenderMode(void) {
    need(1);
    GLint mode;
    glGetIntegerv(GL_RENDER_MODE, &mode);
    GLint n = glRenderMode((GLenum)I(0));
    if (neutral_on("clip_edges") && mode == GL_FEEDBACK && feedback && n > 0 && n <= buffer_size)
        n = drop_clip_edges(n);
    say(" ret %d", n);
    if (n > 0 && n <= buffer_size) {
        say(" out");
        int reset = neutral_on("feedback_line_reset") && mode == GL_FEEDBACK;
        GLint next_token = 0;
        for (GLint i = 0; i < n; i++) {
            if (mode == GL_FEEDBACK && feedback) {
                GLfloat v = feedback[i];
                if (reset && i == next_token) {
                    int t = (int)v, vertices = 1, extra = 0;
                    if (t == GL_LINE_RESET_TOKEN) v = GL_LINE_TOKEN;
                    if (t == GL_LINE_TOKEN || t == GL_LINE_RESET_TOKEN) vertices = 2;
                    else if (t == GL_POLYGON_TOKEN && i + 1 < n)
                        vertices = (int)feedback[i + 1], extra = 1;
                    else if (t == GL_PASS_THROUGH_TOKEN) vertices = 0, extra = 1;
                    next_token = i + 1 + extra + vertices * feedback_values;
                }
                sayf(v);
            } else if (mode == GL_SELECT && selection)
                say(" %u", selection[i]);
        }
    }
}

/* ---- GLU ---- */

static GLUquadric *quadric;
static GLUtesselator *tess;

static void w_gluQuadricDrawStyle(void) { need(1); gluQuadricDrawStyle(quadric, (GLenum)I(0)); }
static void w_gluQuadricNormals(void) { need(1); gluQuadricNormals(quadric, (GLenum)I(0)); }
static void w_gluQuadricOrientation(void) { need(1); gluQuadricOrientation(quadric, (GLenum)I(0)); }
static void w_gluQuadricTexture(void) { need(1); gluQuadricTexture(quadric, (GLboolean)I(0)); }
static void w_gluSphere(void) { need(3); gluSphere(quadric, F(0), (GLint)I(1), (GLint)I(2)); }
static void w_gluCylinder(void) {
    need(5);
    gluCylinder(quadric, F(0), F(1), F(2), (GLint)I(3), (GLint)I(4));
}
static void w_gluDisk(void) { need(4); gluDisk(quadric, F(0), F(1), (GLint)I(2), (GLint)I(3)); }
static void w_gluPartialDisk(void) {
    need(6);
    gluPartialDisk(quadric, F(0), F(1), (GLint)I(2), (GLint)I(3), F(4), F(5));
}
static void w_gluPerspective(void) { need(4); gluPerspective(F(0), F(1), F(2), F(3)); }
static void w_gluOrtho2D(void) { need(4); gluOrtho2D(F(0), F(1), F(2), F(3)); }
static void w_gluLookAt(void) {
    need(9);
    gluLookAt(F(0), F(1), F(2), F(3), F(4), F(5), F(6), F(7), F(8));
}
static void w_gluBuild1DMipmaps(void) {
    need(6);
    say(" ret %d", gluBuild1DMipmaps((GLenum)I(0), (GLint)I(1), (GLint)I(2), (GLenum)I(3),
                                     (GLenum)I(4), P(5, K_RAW)));
}
static void w_gluBuild2DMipmaps(void) {
    need(7);
    say(" ret %d", gluBuild2DMipmaps((GLenum)I(0), (GLint)I(1), (GLint)I(2), (GLint)I(3),
                                     (GLenum)I(4), (GLenum)I(5), P(6, K_RAW)));
}

static void GLAPIENTRY tess_begin(GLenum m) { glBegin(m); }
static void GLAPIENTRY tess_vertex(void *v) { glVertex3dv(v); }
static void GLAPIENTRY tess_end(void) { glEnd(); }
static void GLAPIENTRY tess_combine(GLdouble c[3], void *d[4], GLfloat w[4], void **out) {
    (void)d, (void)w;
    GLdouble *v = malloc(3 * sizeof *v);
    memcpy(v, c, 3 * sizeof *v);
    *out = v;
}
static int tess_errors;
static void GLAPIENTRY tess_error(GLenum e) { tess_errors++, say(" tess_error %u", e); }

static int neutral_on(const char *id);

static void w_gluTessPolygon(void) {
    need(5);
    long long rule = I(0);
    /* tess_winding_value: leave out a winding rule that is none (Mesa's GLU falls
     * through to GLU_TESS_BOUNDARY_ONLY, which the next call sets anyway). */
    if (!neutral_on("tess_winding_value") ||
        (rule >= GLU_TESS_WINDING_ODD && rule <= GLU_TESS_WINDING_ABS_GEQ_TWO))
        gluTessProperty(tess, GLU_TESS_WINDING_RULE, (GLdouble)rule);
    gluTessProperty(tess, GLU_TESS_BOUNDARY_ONLY, (GLdouble)I(1));
    gluTessNormal(tess, F(2), F(3), F(4));
    gluTessBeginPolygon(tess, NULL);
    for (int c = 5; c < ntok - 1; c++) {
        GLdouble *v = P(c, K_D);
        size_t n = 0;
        for (const char *p = tok[c + 1]; *p; p++) n += *p == ',';
        n = (n + 1) / 3;
        gluTessBeginContour(tess);
        for (size_t i = 0; i < n; i++) gluTessVertex(tess, v + 3 * i, v + 3 * i);
        gluTessEndContour(tess);
    }
    gluTessEndPolygon(tess);
}

static const struct call GLU_CALLS[] = {
    {"gluBuild1DMipmaps", w_gluBuild1DMipmaps}, {"gluBuild2DMipmaps", w_gluBuild2DMipmaps},
    {"gluCylinder", w_gluCylinder}, {"gluDisk", w_gluDisk}, {"gluLookAt", w_gluLookAt},
    {"gluOrtho2D", w_gluOrtho2D}, {"gluPartialDisk", w_gluPartialDisk},
    {"gluPerspective", w_gluPerspective}, {"gluQuadricDrawStyle", w_gluQuadricDrawStyle},
    {"gluQuadricNormals", w_gluQuadricNormals},
    {"gluQuadricOrientation", w_gluQuadricOrientation},
    {"gluQuadricTexture", w_gluQuadricTexture}, {"gluSphere", w_gluSphere},
    {"gluTessPolygon", w_gluTessPolygon}, {"glFeedbackBuffer", w_glFeedbackBuffer},
    {"glRenderMode", w_glRenderMode}, {"glSelectBuffer", w_glSelectBuffer},
};

static int by_call(const void *k, const void *e) {
    return strcmp((const char *)k, ((const struct call *)e)->name);
}

/* ---- workarounds for known Mesa deviations (DIFF_NEUTRAL) ---- */

static char neutral[1024];
static int neutral_on(const char *id) {
    size_t n = strlen(id);
    for (const char *p = neutral; (p = strstr(p, id)); p += n)
        if ((p == neutral || p[-1] == ',') && (p[n] == 0 || p[n] == ','))
            return 1;
    return 0;
}

static int list_depth;                   /* compiling a display list */
static int list_begin;                   /* between glBegin and glEnd, compiling */

/* Calls that set a current vertex attribute. */
static int attribute(const char *name) {
    static const char *const a[] = {"glColor", "glSecondaryColor", "glNormal", "glTexCoord",
                                    "glMultiTexCoord", "glFogCoord", "glEdgeFlag", "glMaterial",
                                    "glIndex"};
    for (size_t i = 0; i < sizeof a / sizeof *a; i++)
        if (!strncmp(name, a[i], strlen(a[i]))) return 1;
    return 0;
}

static void dispatch(void);
static char **held[256];
static int held_n[256], nheld;

static void hold(void) {
    if (nheld == 256) fail("too many held calls");
    held[nheld] = malloc(ntok * sizeof *held[nheld]);
    for (int i = 0; i < ntok; i++) held[nheld][i] = strdup(tok[i]);
    held_n[nheld++] = ntok;
}

static void replay_held(void) {
    char *saved_tok[64];
    int saved_n = ntok < 64 ? ntok : 64;
    const char *saved_cmd = cmd;
    memcpy(saved_tok, tok, saved_n * sizeof *tok);
    for (int h = 0; h < nheld; h++) {
        ntok = held_n[h];
        for (int i = 0; i < ntok && i < MAXTOK; i++) tok[i] = held[h][i];
        cmd = tok[0];
        dispatch();
    }
    nheld = 0;
    ntok = saved_n;
    memcpy(tok, saved_tok, saved_n * sizeof *tok);
    cmd = saved_cmd;
}
/* list_current_attributes: the attribute calls of a glBegin/glEnd compiled into a
 * list, given again (compiled too) after its glEnd: after the glEnd the current values
 * are those the last of them set anyway (2.7, 5.4). */
static char **copied[256];
static int copied_n[256], ncopied, copying;
static void copy_call(void) {
    if (ncopied == 256) return;
    copied[ncopied] = malloc(ntok * sizeof *copied[ncopied]);
    for (int i = 0; i < ntok; i++) copied[ncopied][i] = strdup(tok[i]);
    copied_n[ncopied++] = ntok;
}
static void replay_copied(void) {
    char *saved_tok[64];
    int saved_n = ntok < 64 ? ntok : 64;
    const char *saved_cmd = cmd;
    memcpy(saved_tok, tok, saved_n * sizeof *tok);
    for (int h = 0; h < ncopied; h++) {
        ntok = copied_n[h];
        for (int i = 0; i < ntok && i < MAXTOK; i++) tok[i] = copied[h][i];
        cmd = tok[0];
        dispatch();
    }
    ncopied = 0;
    ntok = saved_n;
    memcpy(tok, saved_tok, saved_n * sizeof *tok);
    cmd = saved_cmd;
}
/* list_attribute_growth: the kinds of attribute a list being compiled has set so far
 * (glColor, glNormal, glMultiTexCoord GL_TEXTURE1...), and whether its glBegin/glEnd
 * has had a vertex. */
static char grown_kinds[32][40];
static int ngrown, list_vertices;
static void attribute_kind(const char *name, char *kind, size_t n) {
    size_t k = strcspn(name, "0123456789");
    if (!strncmp(name, "glTexCoord", 10)) snprintf(kind, n, "glMultiTexCoord GL_TEXTURE0");
    else if (!strncmp(name, "glMultiTexCoord", 15) && ntok > 1)
        snprintf(kind, n, "glMultiTexCoord %s", tok[1]);
    else snprintf(kind, n, "%.*s", (int)k, name);
}
static int kind_seen(const char *name, int add) {
    char kind[40];
    attribute_kind(name, kind, sizeof kind);
    for (int i = 0; i < ngrown; i++)
        if (!strcmp(grown_kinds[i], kind)) return 1;
    if (add && ngrown < 32) snprintf(grown_kinds[ngrown++], sizeof kind, "%s", kind);
    return 0;
}
/* select_polygon_mode: in selection mode the polygon mode FILL, the application's
 * modes put back around every call that may set, save, restore or read them (selection
 * is "based on the polygon itself, regardless of the setting of PolygonMode", 5.2). */
static GLint app_polygon_mode[2];
static int select_filled, select_restored;
static int touches_polygon_mode(const char *name) {
    return !strcmp(name, "glPolygonMode") || !strcmp(name, "glPushAttrib") ||
           !strcmp(name, "glPopAttrib") || !strncmp(name, "glCallList", 10) ||
           !strcmp(name, "glRenderMode") || !strncmp(name, "glGet", 5) ||
           !strcmp(name, "glNewList") || !strcmp(name, "glEndList");
}
static void select_fill(void) {
    GLint mode;
    glGetIntegerv(GL_RENDER_MODE, &mode);
    if (mode != GL_SELECT) return;
    glGetIntegerv(GL_POLYGON_MODE, app_polygon_mode);
    glPolygonMode(GL_FRONT, GL_FILL);
    glPolygonMode(GL_BACK, GL_FILL);
    glGetError();
    select_filled = 1;
}
static void select_unfill(void) {
    glPolygonMode(GL_FRONT, (GLenum)app_polygon_mode[0]);
    glPolygonMode(GL_BACK, (GLenum)app_polygon_mode[1]);
    select_filled = 0;
}
/* list_short_quad_strip: a glBegin(GL_QUAD_STRIP)/glEnd compiled into a list is held
 * until its glEnd and, with fewer than four vertices (no quad, 2.6.1), compiled
 * without its glBegin, vertices and glEnd (its attribute calls kept: they still set the
 * current values, 2.7). */
static char **strip[512];
static int strip_n[512], nstrip, stripping, strip_vertices;
static void strip_hold(void) {
    if (nstrip == 512) fail("too long a quad strip");
    strip[nstrip] = malloc(ntok * sizeof *strip[nstrip]);
    for (int i = 0; i < ntok; i++) strip[nstrip][i] = strdup(tok[i]);
    strip_n[nstrip++] = ntok;
}
static void strip_replay(int whole) {
    char *saved_tok[64];
    int saved_n = ntok < 64 ? ntok : 64;
    const char *saved_cmd = cmd;
    memcpy(saved_tok, tok, saved_n * sizeof *tok);
    for (int h = 0; h < nstrip; h++) {
        ntok = strip_n[h];
        for (int i = 0; i < ntok && i < MAXTOK; i++) tok[i] = strip[h][i];
        cmd = tok[0];
        if (whole || attribute(cmd)) dispatch();
    }
    nstrip = 0;
    ntok = saved_n;
    memcpy(tok, saved_tok, saved_n * sizeof *tok);
    cmd = saved_cmd;
}
static GLboolean pushed_lights[16][8];   /* GL_LIGHTn at each glPushAttrib(ENABLE_BIT) */
static GLbitfield pushed_bits[16];
static int attrib_depth;
static GLboolean saved[16];

/* Set the current colour again, by way of another so that it is a change. */
static void recolor(void) {
    GLfloat c[4];
    glGetFloatv(GL_CURRENT_COLOR, c);
    glColor4f(1 - c[0], 1 - c[1], 1 - c[2], 1 - c[3]);
    GLfloat flushed[4]; /* a query makes the other colour current before the next */
    glGetFloatv(GL_CURRENT_COLOR, flushed);
    glColor4fv(c);
}

static GLuint executed_list; /* a GL_COMPILE_AND_EXECUTE list compiled as GL_COMPILE */

/* Calls that make fragments (or a list that may). */
static int draws(const char *name) {
    static const char *const d[] = {"glBegin", "glRect", "glDraw", "glMultiDraw", "glCallList",
                                    "glBitmap", "glCopyPixels", "glEvalMesh", "gluSphere",
                                    "gluCylinder", "gluDisk", "gluPartialDisk", "gluTessPolygon"};
    for (size_t i = 0; i < sizeof d / sizeof *d; i++)
        if (!strncmp(name, d[i], strlen(d[i]))) return 1;
    return 0;
}

/* Per unit, the texture targets below the highest enabled one, disabled for a draw. */
static const GLenum TARGETS[4] = {GL_TEXTURE_CUBE_MAP, GL_TEXTURE_3D, GL_TEXTURE_2D, GL_TEXTURE_1D};
static int lowered[4]; /* bit k: TARGETS[k] was disabled */
static int lowered_any;

static void lower_targets(void) {
    GLint active;
    glGetIntegerv(GL_ACTIVE_TEXTURE, &active);
    for (int u = 0; u < 4; u++) {
        glActiveTexture(GL_TEXTURE0 + u);
        int seen = 0;
        lowered[u] = 0;
        for (int k = 0; k < 4; k++)
            if (glIsEnabled(TARGETS[k])) {
                if (seen) {
                    glDisable(TARGETS[k]);
                    lowered[u] |= 1 << k;
                    lowered_any = 1;
                }
                seen = 1;
            }
    }
    glActiveTexture(active);
}

static void raise_targets(void) {
    GLint active;
    glGetIntegerv(GL_ACTIVE_TEXTURE, &active);
    for (int u = 0; u < 4; u++) {
        glActiveTexture(GL_TEXTURE0 + u);
        for (int k = 0; k < 4; k++)
            if (lowered[u] >> k & 1) glEnable(TARGETS[k]);
        lowered[u] = 0;
    }
    glActiveTexture(active);
    lowered_any = 0;
}

/* A number token (or array of them) with every finite value beyond ±1e6 made ±1e6. */
static char *tame(const char *t) {
    char *out = malloc(strlen(t) * 2 + 64), *o = out;
    const char *p = t;
    while (*p) {
        char *end;
        double d = strtod(p, &end);
        if (end != p && (*p == '-' || *p == '.' || (*p >= '0' && *p <= '9'))) {
            if (isfinite(d) && fabs(d) > 1e6) o += sprintf(o, "%s", d > 0 ? "1e6" : "-1e6");
            else o += sprintf(o, "%.*s", (int)(end - p), p);
            p = end;
        } else
            *o++ = *p++;
    }
    *o = 0;
    return out;
}

/* non_numbers (not a deviation: the classifier's check that a difference comes from
 * NaN or infinite input alone, whose results 2.1.1 leaves unspecified): every NaN or
 * infinity in a call's arguments, alone or in an array, as 0. */
static char *numbers_only(const char *t) {
    static const char *const words[] = {"-infinity", "infinity", "-nan", "+inf", "-inf", "nan", "inf"};
    char *out = malloc(strlen(t) + 2), *o = out;
    const char *p = t;
    while (*p) {
        int at_start = p == t || p[-1] == '[' || p[-1] == ',';
        size_t n = 0;
        for (size_t w = 0; at_start && !n && w < sizeof words / sizeof *words; w++) {
            size_t k = strlen(words[w]);
            if (!strncasecmp(p, words[w], k) && (p[k] == 0 || p[k] == ',' || p[k] == ']')) n = k;
        }
        if (n) *o++ = '0', p += n;
        else *o++ = *p++;
    }
    *o = 0;
    return out;
}

static double raster_shift[2]; /* the raster position moved off a pixel-centre tie */

static GLfloat saved_texmat[16];
static GLboolean saved_gen[4];
static int texture_stage_is_off;
static void texture_stage_off(int off) {
    static const GLenum gen[4] = {GL_TEXTURE_GEN_S, GL_TEXTURE_GEN_T, GL_TEXTURE_GEN_R,
                                  GL_TEXTURE_GEN_Q};
    if (off == texture_stage_is_off) return;
    GLint active, mode;
    glGetIntegerv(GL_ACTIVE_TEXTURE, &active);
    glGetIntegerv(GL_MATRIX_MODE, &mode);
    glActiveTexture(GL_TEXTURE0);
    glMatrixMode(GL_TEXTURE);
    if (off) {
        glGetFloatv(GL_TEXTURE_MATRIX, saved_texmat);
        glLoadIdentity();
        for (int i = 0; i < 4; i++) saved_gen[i] = glIsEnabled(gen[i]), glDisable(gen[i]);
    } else {
        glLoadMatrixf(saved_texmat);
        for (int i = 0; i < 4; i++)
            if (saved_gen[i]) glEnable(gen[i]);
    }
    glMatrixMode(mode);
    glActiveTexture(active);
    texture_stage_is_off = off;
}

static GLfloat cur_color[4], cur_normal[3], cur_tex[4];
static int eval_block, attr_in_block, eval_seen;
static void save_current(void) {
    GLint active;
    glGetIntegerv(GL_ACTIVE_TEXTURE, &active);
    glActiveTexture(GL_TEXTURE0);
    glGetFloatv(GL_CURRENT_COLOR, cur_color);
    glGetFloatv(GL_CURRENT_NORMAL, cur_normal);
    glGetFloatv(GL_CURRENT_TEXTURE_COORDS, cur_tex);
    glActiveTexture(active);
    eval_seen = 0;
}
static void restore_current(void) {
    glColor4fv(cur_color);
    glNormal3fv(cur_normal);
    glMultiTexCoord4fv(GL_TEXTURE0, cur_tex);
}

/* loop_attribute_growth: the current values of every vertex attribute, taken before a
 * glBegin(GL_LINE_LOOP) and given again right after it, so that every attribute a vertex
 * of the loop may set is in Mesa's vertex from the first vertex on (setting a current
 * value to what it is changes nothing, 2.7). */
static GLfloat up_color[4], up_secondary[4], up_normal[3], up_tex[8][4], up_fog;
static GLint up_units, up_color_material;
static int up_pending;
static void upfront_save(void) {
    GLint active;
    glGetIntegerv(GL_ACTIVE_TEXTURE, &active);
    glGetIntegerv(GL_MAX_TEXTURE_UNITS, &up_units);
    if (up_units > 8) up_units = 8;
    for (int u = 0; u < up_units; u++) {
        glActiveTexture(GL_TEXTURE0 + u);
        glGetFloatv(GL_CURRENT_TEXTURE_COORDS, up_tex[u]);
    }
    glActiveTexture(active);
    glGetFloatv(GL_CURRENT_COLOR, up_color);
    glGetFloatv(GL_CURRENT_SECONDARY_COLOR, up_secondary);
    glGetFloatv(GL_CURRENT_NORMAL, up_normal);
    glGetFloatv(GL_CURRENT_FOG_COORD, &up_fog);
    /* With COLOR_MATERIAL a glColor would also set Mesa's material (color_material). */
    up_color_material = glIsEnabled(GL_COLOR_MATERIAL);
    glGetError();
    up_pending = 1;
}
static void upfront_give(void) {
    up_pending = 0;
    if (!up_color_material) glColor4fv(up_color);
    glSecondaryColor3fv(up_secondary);
    glNormal3fv(up_normal);
    for (int u = 0; u < up_units; u++) glMultiTexCoord4fv(GL_TEXTURE0 + u, up_tex[u]);
    glFogCoordf(up_fog);
}

/* feedback_flat_shading: in feedback mode the shade model SMOOTH, the trace's own one
 * kept aside (its glShadeModel calls there left out, a FLAT one a list or glPopAttrib
 * sets taken aside too) and put back when feedback ends. */
static GLint flat_kept = GL_SMOOTH;
static int flat_in_feedback, flat_inside; /* (no glGet between glBegin and glEnd) */
static void flat_aside(void) {
    GLint m;
    glGetIntegerv(GL_SHADE_MODEL, &m);
    if (m == GL_FLAT) flat_kept = GL_FLAT, glShadeModel(GL_SMOOTH);
}

/* copy_pixels_texture, bitmap_texture: every unit's texturing off for one call. */
static void restore(GLenum cap, GLboolean on);
static void textures_off(void) {
    GLint active;
    glGetIntegerv(GL_ACTIVE_TEXTURE, &active);
    for (int u = 0; u < 4; u++) {
        glActiveTexture(GL_TEXTURE0 + u);
        saved[2 + u] = glIsEnabled(GL_TEXTURE_2D) | glIsEnabled(GL_TEXTURE_1D) << 1 |
                       glIsEnabled(GL_TEXTURE_3D) << 2 | glIsEnabled(GL_TEXTURE_CUBE_MAP) << 3;
        glDisable(GL_TEXTURE_1D), glDisable(GL_TEXTURE_2D), glDisable(GL_TEXTURE_3D);
        glDisable(GL_TEXTURE_CUBE_MAP);
    }
    glActiveTexture(active);
}
static void textures_back(void) {
    GLint active;
    glGetIntegerv(GL_ACTIVE_TEXTURE, &active);
    for (int u = 0; u < 4; u++) {
        glActiveTexture(GL_TEXTURE0 + u);
        restore(GL_TEXTURE_2D, saved[2 + u] & 1), restore(GL_TEXTURE_1D, saved[2 + u] >> 1 & 1);
        restore(GL_TEXTURE_3D, saved[2 + u] >> 2 & 1);
        restore(GL_TEXTURE_CUBE_MAP, saved[2 + u] >> 3 & 1);
    }
    glActiveTexture(active);
}

static GLfloat clamp_color[2][4]; /* raster_color_clamp: the colours put back after */
static int clamped;

/* Before a call; returns 0 to leave the call out. */
static int before(const char *name) {
    if (neutral_on("non_numbers"))
        for (int i = 1; i < ntok; i++) tok[i] = numbers_only(tok[i]);
    if (neutral_on("feedback_flat_shading")) {
        if (!strcmp(name, "glBegin")) flat_inside = 1;
        if (!strcmp(name, "glEnd")) flat_inside = 0;
        if (flat_in_feedback && !strcmp(name, "glShadeModel") && ntok > 1 &&
            (I(0) == GL_FLAT || I(0) == GL_SMOOTH)) {
            flat_kept = (GLint)I(0);
            return 0;
        }
        if (!flat_in_feedback && !flat_inside && !strcmp(name, "glRenderMode") && ntok > 1 &&
            I(0) == GL_FEEDBACK && feedback_given) {
            GLint m;
            glGetIntegerv(GL_RENDER_MODE, &m);
            if (m != GL_FEEDBACK) flat_in_feedback = 1, flat_kept = GL_SMOOTH, flat_aside();
        }
    }
    if (!strcmp(name, "glNewList")) list_depth++;
    if (neutral_on("list_short_quad_strip") && list_depth > 0 && ntok > 3 &&
        !strcmp(tok[1], "GL_QUAD_STRIP")) {
        /* The same strip from arrays, compiled: left out (it draws nothing). */
        long long count = !strcmp(name, "glDrawArrays")          ? I(2)
                          : !strcmp(name, "glDrawElements")      ? I(1)
                          : !strcmp(name, "glDrawRangeElements") && ntok > 4 ? I(3)
                                                                 : 4;
        if (count >= 0 && count < 4) return 0;
    }
    if (neutral_on("list_short_quad_strip") && list_depth > 0) {
        if (!strcmp(name, "glBegin") && ntok > 1 && I(0) == GL_QUAD_STRIP)
            stripping = 1, nstrip = 0, strip_vertices = 0;
        if (stripping) {
            if (!strncmp(name, "glVertex", 8) || !strcmp(name, "glArrayElement"))
                strip_vertices++;
            strip_hold();
            if (!strcmp(name, "glEnd")) {
                stripping = 0;
                strip_replay(strip_vertices >= 4);
            }
            return 0;
        }
    }
    if (neutral_on("compile_and_execute") && !strcmp(name, "glNewList") && ntok > 2 &&
        I(1) == GL_COMPILE_AND_EXECUTE) {
        /* Compile, then call it at glEndList: what COMPILE_AND_EXECUTE means (5.4). */
        executed_list = (GLuint)I(0);
        glNewList(executed_list, GL_COMPILE);
        return 0;
    }
    if (!strcmp(name, "glEndList") && list_depth > 0) list_depth--;
    if ((neutral_on("list_trailing_attributes") && list_depth > 0) ||
        (neutral_on("loop_trailing_attributes") && list_depth == 0)) {
        /* (loop_trailing_attributes: the same outside lists.) */
        /* Compiling a list, attribute calls between glBegin and glEnd wait for the next
         * vertex, and those after the last one run after glEnd: the spec gives both the
         * same effect (2.7), and Mesa drops the trailing ones. */
        if (!strcmp(name, "glBegin")) list_begin = 1;
        else if (list_begin && attribute(name)) {
            hold();
            return 0;
        } else if (list_begin && strcmp(name, "glEnd") != 0)
            replay_held();
    }
    if (neutral_on("loop_attribute_growth") && list_depth == 0 && !strcmp(name, "glBegin") &&
        ntok > 1 && I(0) == GL_LINE_LOOP)
        upfront_save();
    if (neutral_on("list_current_attributes") && list_depth > 0) {
        if (!strcmp(name, "glBegin")) copying = 1, ncopied = 0;
        else if (copying && attribute(name)) copy_call();
    }
    if (neutral_on("list_attribute_growth")) {
        /* Leave out an attribute call that a list's glBegin/glEnd makes after a vertex
         * when the list has not set that attribute before: Mesa then drops the
         * primitive. */
        if (!strcmp(name, "glNewList")) ngrown = 0;
        if (!strcmp(name, "glBegin")) list_vertices = 0;
        if (list_depth > 0 && (!strncmp(name, "glVertex", 8) || !strcmp(name, "glArrayElement")))
            list_vertices++;
        if (list_depth > 0 && attribute(name) && !strstr(name, "Pointer") &&
            !kind_seen(name, list_vertices == 0))
            if (list_vertices > 0) return 0;
    }
    if (neutral_on("select_polygon_mode") && select_filled && touches_polygon_mode(name))
        select_unfill(), select_restored = 1;
    if (neutral_on("incomplete_target_fallback") && list_depth == 0 && draws(name) &&
        !lowered_any)
        /* Only the highest enabled target counts (3.8.15): the others off. */
        lower_targets();
    if (neutral_on("empty_texture_internal_format") && !strncmp(name, "glGetTexLevelParameter", 22) &&
        ntok > 3 && I(2) == GL_TEXTURE_INTERNAL_FORMAT) {
        /* Leave out the question for an image that does not exist. */
        GLint w = 0;
        glGetTexLevelParameteriv((GLenum)I(0), (GLint)I(1), GL_TEXTURE_WIDTH, &w);
        glGetError();
        if (w == 0) return 0;
    }
    if (neutral_on("list_vertex_size") && list_depth > 0 && !strncmp(name, "glVertex", 8) &&
        (name[8] == '2' || name[8] == '3')) {
        /* Every vertex of a list as glVertex4 (glVertex3(x, y, z) is glVertex4(x, y, z,
         * 1), 2.7), so the list's vertices never change size. */
        int n = name[8] - '0';
        double v[4] = {0, 0, 0, 1};
        if (strchr(name + 9, 'v')) {
            GLdouble *a = P(0, K_D);
            for (int i = 0; i < n; i++) v[i] = a[i];
        } else
            for (int i = 0; i < n && i < ntok - 1; i++) v[i] = F(i);
        glVertex4d(v[0], v[1], v[2], v[3]);
        return 0;
    }
    if (neutral_on("texcoord_size") &&
        (!strncmp(name, "glTexCoord", 10) || !strncmp(name, "glMultiTexCoord", 15))) {
        /* Every texture coordinate as four (glTexCoord2(s, t) is glTexCoord4(s, t, 0,
         * 1), 2.7), so none grows in size between glBegin and glEnd. */
        int multi = name[2] == 'M';
        const char *d = name + (multi ? 15 : 10);
        if (d[0] >= '1' && d[0] <= '3' && ntok > 1 + multi) {
            int n = d[0] - '0';
            double v[4] = {0, 0, 0, 1};
            if (strchr(d + 1, 'v')) {
                GLdouble *a = P(multi, K_D);
                if (!a) return 1;
                for (int i = 0; i < n; i++) v[i] = a[i];
            } else
                for (int i = 0; i < n && multi + i < ntok - 1; i++) v[i] = F(multi + i);
            glMultiTexCoord4d(multi ? (GLenum)I(0) : GL_TEXTURE0, v[0], v[1], v[2], v[3]);
            return 0;
        }
    }
    if (neutral_on("viewport_bounds") && !strcmp(name, "glViewport") && ntok > 4) {
        /* The origin within [-32768, 32767], where Mesa takes it. */
        long long x = I(0), y = I(1);
        glViewport((GLint)(x < -32768 ? -32768 : x > 32767 ? 32767 : x),
                   (GLint)(y < -32768 ? -32768 : y > 32767 ? 32767 : y), (GLsizei)I(2),
                   (GLsizei)I(3));
        return 0;
    }
    if (neutral_on("render_mode_without_buffer") && !strcmp(name, "glRenderMode") && ntok > 1 &&
        ((I(0) == GL_FEEDBACK && !feedback_given) || (I(0) == GL_SELECT && !select_given)))
        /* Leave out the call that must fail: Mesa changes the mode all the same. */
        return 0;
    if (neutral_on("eval_current_values")) {
        /* Evaluated values do not update the current ones (5.1): put back the values
         * from before an evaluator call (a Begin/End of evaluations only, which cannot
         * be queried inside). */
        if (!strcmp(name, "glBegin")) save_current(), eval_block = 1, attr_in_block = 0;
        else if (!strncmp(name, "glEvalMesh", 10)) save_current();
        else if (attribute(name)) attr_in_block = 1;
    }
    if (neutral_on("feedback_texture_matrix") && !strcmp(name, "glRenderMode") && ntok > 1) {
        /* Feedback with unit 0's texture matrix the identity and its texgen off, as
         * Mesa (wrongly) feeds back when that unit does not texture. */
        GLint mode;
        glGetIntegerv(GL_RENDER_MODE, &mode);
        if (I(0) == GL_FEEDBACK && mode != GL_FEEDBACK && feedback_given) texture_stage_off(1);
        else if (I(0) != GL_FEEDBACK && mode == GL_FEEDBACK) texture_stage_off(0);
    }
    if (neutral_on("combine_source_zero_one") && (!strcmp(name, "glTexEnvi") || !strcmp(name, "glTexEnvf")) &&
        ntok > 3) {
        /* GL_ZERO and GL_ONE as combiner sources (ATI_texture_env_combine3): left out. */
        long long p = I(1), v = I(2);
        if (((p >= GL_SOURCE0_RGB && p <= GL_SOURCE2_RGB) ||
             (p >= GL_SOURCE0_ALPHA && p <= GL_SOURCE2_ALPHA)) && (v == GL_ZERO || v == GL_ONE))
            return 0;
    }
    if (neutral_on("dst_alpha_saturate") && !strncmp(name, "glBlendFunc", 11)) {
        /* Leave out a destination factor of SRC_ALPHA_SATURATE. */
        for (int i = 2; i < ntok; i += 2)
            if (!strcmp(tok[i], "GL_SRC_ALPHA_SATURATE")) return 0;
    }
    if (neutral_on("huge_coordinates") &&
        (!strncmp(name, "glVertex", 8) || !strncmp(name, "glRect", 6) ||
         strstr(name, "Matrix") || !strncmp(name, "glScale", 7) || !strncmp(name, "glTranslate", 11)))
        for (int i = 1; i < ntok; i++) tok[i] = tame(tok[i]);
    if (neutral_on("pixel_rect_ties") && list_depth > 0 &&
        (!strcmp(name, "glDrawPixels") || !strcmp(name, "glCopyPixels") || !strcmp(name, "glBitmap"))) {
        /* Compiled, the raster position is not known yet: a 1/256 pixel shift down and
         * left, and back after, compiled around the call, so that a tie at the list's
         * execution goes the way both rules agree on (any other position as good as
         * never ends exactly 1/256 past a pixel centre). */
        static const GLubyte none[4];
        raster_shift[0] = raster_shift[1] = -1.0 / 256;
        glBitmap(0, 0, 0, 0, (GLfloat)raster_shift[0], (GLfloat)raster_shift[1], none);
    }
    if (neutral_on("pixel_rect_ties") && list_depth == 0 &&
        (!strcmp(name, "glDrawPixels") || !strcmp(name, "glCopyPixels") || !strcmp(name, "glBitmap"))) {
        /* A rectangle edge exactly on pixel centres: the raster position a quarter pixel
         * down, where the spec's rule and Mesa's rounding pick the same pixels. A
         * 0x0 bitmap moves it without changing the raster colour or coordinates. */
        GLfloat rp[4];
        GLint valid;
        glGetFloatv(GL_CURRENT_RASTER_POSITION, rp);
        glGetIntegerv(GL_CURRENT_RASTER_POSITION_VALID, &valid);
        double o[2] = {0, 0};
        if (!strcmp(name, "glBitmap") && ntok > 4) o[0] = F(2), o[1] = F(3);
        for (int k = 0; k < 2; k++) {
            double c = rp[k] - o[k];
            raster_shift[k] = valid && isfinite(c) && c - floor(c) == 0.5 ? -0.25 : 0;
        }
        if (raster_shift[0] != 0 || raster_shift[1] != 0)
            glBitmap(0, 0, 0, 0, (GLfloat)raster_shift[0], (GLfloat)raster_shift[1], NULL);
    }
    if (neutral_on("pop_attrib_lights") && !strcmp(name, "glPushAttrib") && attrib_depth < 16) {
        pushed_bits[attrib_depth] = (GLbitfield)I(0);
        for (int i = 0; i < 8; i++) pushed_lights[attrib_depth][i] = glIsEnabled(GL_LIGHT0 + i);
        glGetError();
    }
    if (neutral_on("raster_color_clamp") &&
        (!strncmp(name, "glRasterPos", 11) || !strncmp(name, "glWindowPos", 11))) {
        /* The current colours clamped to [0, 1] as 2.14.6 clamps them for the raster
         * position (not with COLOR_MATERIAL, where they are the material as well). */
        glGetFloatv(GL_CURRENT_COLOR, clamp_color[0]);
        glGetFloatv(GL_CURRENT_SECONDARY_COLOR, clamp_color[1]);
        clamped = !glIsEnabled(GL_COLOR_MATERIAL);
        if (clamped) {
            GLfloat c[2][4];
            for (int k = 0; k < 2; k++)
                for (int i = 0; i < 4; i++)
                    c[k][i] = clamp_color[k][i] < 0 ? 0 : clamp_color[k][i] > 1 ? 1 : clamp_color[k][i];
            glColor4fv(c[0]);
            glSecondaryColor3fv(c[1]);
        }
    }
    if (neutral_on("sphere_map_raster_pos") && !strncmp(name, "glRasterPos", 11)) {
        saved[0] = glIsEnabled(GL_NORMALIZE);
        glDisable(GL_NORMALIZE);
    }
    if (neutral_on("draw_pixels_fog") && !strcmp(name, "glDrawPixels")) {
        saved[1] = glIsEnabled(GL_FOG);
        glDisable(GL_FOG);
    }
    if ((neutral_on("copy_pixels_texture") && !strcmp(name, "glCopyPixels")) ||
        (neutral_on("bitmap_texture") && !strcmp(name, "glBitmap")))
        textures_off();
    if (neutral_on("bitmap_depth_test") && !strcmp(name, "glBitmap")) {
        saved[6] = glIsEnabled(GL_DEPTH_TEST);
        glDisable(GL_DEPTH_TEST);
    }
    if (neutral_on("bitmap_fog") && !strcmp(name, "glBitmap")) {
        saved[7] = glIsEnabled(GL_FOG);
        glDisable(GL_FOG);
    }
    return 1;
}

static void restore(GLenum cap, GLboolean on) { if (on) glEnable(cap); else glDisable(cap); }

static void after(const char *name) {
    if (clamped) {
        clamped = 0;
        glColor4fv(clamp_color[0]);
        glSecondaryColor3fv(clamp_color[1]);
    }
    if (neutral_on("feedback_flat_shading") && flat_in_feedback && !flat_inside &&
        (!strcmp(name, "glRenderMode") || !strncmp(name, "glCallList", 10) ||
         !strcmp(name, "glPopAttrib"))) {
        GLint m;
        glGetIntegerv(GL_RENDER_MODE, &m);
        if (m != GL_FEEDBACK) {
            flat_in_feedback = 0;
            glShadeModel((GLenum)flat_kept);
        } else
            flat_aside();
    }
    if (neutral_on("select_polygon_mode") && (select_restored || !strcmp(name, "glRenderMode"))) {
        select_restored = 0;
        select_fill();
    }
    if (copying && !strcmp(name, "glEnd")) {
        copying = 0;
        replay_copied();
    }
    if (up_pending && !strcmp(name, "glBegin")) upfront_give();
    if (neutral_on("eval_current_values")) {
        if (!strncmp(name, "glEvalCoord", 11) || !strncmp(name, "glEvalPoint", 11)) eval_seen = 1;
        if (!strncmp(name, "glEvalMesh", 10)) restore_current();
        if (!strcmp(name, "glEnd") && eval_block && eval_seen && !attr_in_block) restore_current();
        if (!strcmp(name, "glEnd")) eval_block = 0;
    }
    if (raster_shift[0] != 0 || raster_shift[1] != 0) {
        static const GLubyte none[4];
        glBitmap(0, 0, 0, 0, (GLfloat)-raster_shift[0], (GLfloat)-raster_shift[1], none);
        raster_shift[0] = raster_shift[1] = 0;
    }
    if (list_begin && !strcmp(name, "glEnd")) {
        list_begin = 0;
        replay_held();
    }
    if (lowered_any && strcmp(name, "glBegin") != 0) raise_targets();
    if (!strcmp(name, "glEndList") && executed_list) {
        glCallList(executed_list);
        executed_list = 0;
    }
    if (neutral_on("color_material") &&
        (!strcmp(name, "glEnable") || !strcmp(name, "glColorMaterial")) &&
        glIsEnabled(GL_COLOR_MATERIAL) && list_depth == 0)
        recolor();
    if (neutral_on("pop_attrib_lights") && !strcmp(name, "glPushAttrib") && attrib_depth < 16)
        attrib_depth++;
    if (neutral_on("pop_attrib_lights") && !strcmp(name, "glPopAttrib") && attrib_depth > 0) {
        attrib_depth--;
        if (pushed_bits[attrib_depth] & GL_ENABLE_BIT)
            for (int i = 0; i < 8; i++) restore(GL_LIGHT0 + i, pushed_lights[attrib_depth][i]);
    }
    if (neutral_on("sphere_map_raster_pos") && !strncmp(name, "glRasterPos", 11))
        restore(GL_NORMALIZE, saved[0]);
    if (neutral_on("draw_pixels_fog") && !strcmp(name, "glDrawPixels")) restore(GL_FOG, saved[1]);
    if ((neutral_on("copy_pixels_texture") && !strcmp(name, "glCopyPixels")) ||
        (neutral_on("bitmap_texture") && !strcmp(name, "glBitmap")))
        textures_back();
    if (neutral_on("bitmap_depth_test") && !strcmp(name, "glBitmap"))
        restore(GL_DEPTH_TEST, saved[6]);
    if (neutral_on("bitmap_fog") && !strcmp(name, "glBitmap")) restore(GL_FOG, saved[7]);
}

/* Run the call in tok[] (no neutral hooks). */
static void dispatch(void) {
    const struct call *c = bsearch(cmd, CALLS, sizeof CALLS / sizeof *CALLS, sizeof *c, by_call);
    if (!c) {
        /* GLU and the by-hand calls, a short unsorted table. */
        for (size_t i = 0; i < sizeof GLU_CALLS / sizeof *GLU_CALLS; i++)
            if (!strcmp(GLU_CALLS[i].name, cmd)) c = &GLU_CALLS[i];
    }
    if (!c) fail("unknown command");
    c->fn();
}

/* The raster position's associated data (not its valid bit). */
static int raster_data(const char *t) {
    static const char *const r[] = {"GL_CURRENT_RASTER_POSITION", "GL_CURRENT_RASTER_COLOR",
                                    "GL_CURRENT_RASTER_TEXTURE_COORDS",
                                    "GL_CURRENT_RASTER_DISTANCE", "GL_CURRENT_RASTER_INDEX",
                                    "GL_CURRENT_RASTER_SECONDARY_COLOR"};
    for (size_t i = 0; i < sizeof r / sizeof *r; i++)
        if (!strcmp(t, r[i])) return 1;
    return 0;
}

int main(int argc, char **argv) {
    if (argc != 3) {
        fprintf(stderr, "usage: %s TRACE OUT.ppm\n", argv[0]);
        return 2;
    }
    ENUM_TABLE = ENUMS;
    ENUM_COUNT = sizeof ENUMS / sizeof *ENUMS;
    FILE *in = fopen(argv[1], "r");
    if (!in) { perror(argv[1]); return 2; }
    const char *nv = getenv("DIFF_NEUTRAL");
    snprintf(neutral, sizeof neutral, "%s", nv ? nv : "");
    static GLubyte buf[W * H * 4];
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 16, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, W, H)) {
        fprintf(stderr, "no OSMesa context\n");
        return 2;
    }
    quadric = gluNewQuadric();
    tess = gluNewTess();
    gluTessCallback(tess, GLU_TESS_BEGIN, (void (GLAPIENTRY *)(void))tess_begin);
    gluTessCallback(tess, GLU_TESS_VERTEX, (void (GLAPIENTRY *)(void))tess_vertex);
    gluTessCallback(tess, GLU_TESS_END, (void (GLAPIENTRY *)(void))tess_end);
    gluTessCallback(tess, GLU_TESS_COMBINE, (void (GLAPIENTRY *)(void))tess_combine);
    gluTessCallback(tess, GLU_TESS_ERROR, (void (GLAPIENTRY *)(void))tess_error);
    static char line[1 << 20];
    int inside = 0;
    setvbuf(stdout, NULL, _IOFBF, 1 << 16);
    while (fgets(line, sizeof line, in)) {
        lineno++;
        char *hash = strchr(line, '#');
        if (hash) *hash = 0;
        ntok = 0;
        for (char *t = strtok(line, " \t\r\n"); t && ntok < MAXTOK; t = strtok(NULL, " \t\r\n"))
            tok[ntok++] = t;
        if (!ntok) continue;
        cmd = tok[0];
        out_len = 0;
        say("%d %s", lineno, cmd);
        if (neutral[0] == 0 || before(cmd)) {
            dispatch();
            if (neutral[0]) after(cmd);
        }
        if (!inside && !strncmp(cmd, "glGet", 5) && ntok > 1 && raster_data(tok[1])) {
            /* With the raster position invalid its data are indeterminate (2.13). */
            GLint valid = 1;
            GLenum e = glGetError();
            glGetIntegerv(GL_CURRENT_RASTER_POSITION_VALID, &valid);
            char *o = strstr(line_out, " out");
            if (!valid && o) {
                out_len = (size_t)(o - line_out);
                line_out[out_len] = 0;
                say(" out indeterminate");
            }
            if (e != GL_NO_ERROR) {
                /* Put the call's error back for the report below. */
                say(" err 0x%04x", e);
                puts(line_out);
                continue;
            }
        }
        if (!strcmp(cmd, "glBegin")) inside = 1;
        if (!strcmp(cmd, "glEnd")) inside = 0;
        /* glGetError between glBegin and glEnd is itself an error: the one after glEnd
         * reports what happened inside. */
        if (!inside) say(" err 0x%04x", glGetError());
        puts(line_out);
    }
    glFinish();
    FILE *out = fopen(argv[2], "wb");
    if (!out) { perror(argv[2]); return 2; }
    fprintf(out, "P6\n%d %d\n255\n", W, H);
    for (int y = H - 1; y >= 0; y--)
        for (int x = 0; x < W; x++) fwrite(buf + 4 * (y * W + x), 1, 3, out);
    fclose(out);
    fflush(stdout);
    gluDeleteQuadric(quadric);
    gluDeleteTess(tess);
    OSMesaDestroyContext(ctx);
    return 0;
}
