/*
 * texture_demo.c -- the texture-mapping lecture's scenes as one interactive GLUT
 * program, the demo a lecturer shows: pick a scene, then flip filters, wrap modes,
 * texture environment modes and texture coordinate generation and watch the picture.
 *
 * Scenes:  1 the lecture's textured quad (orthographic, a triangle strip)
 *          2 the test picture on a plane in perspective
 *          3 a MIP-mapped tiled floor (checkerboard to the horizon)
 *          4 a textured, lit cube
 *          5 a sphere-mapped teapot (GL_SPHERE_MAP texgen)
 * Keys are listed by print_keys() below and on screen ('h').
 *
 * Usage: texture_demo [--keys STRING] [--time SECONDS]
 *   --keys STRING  replay STRING through the keyboard callback, one key per frame from
 *                  the second frame on ('.' is a frame with no key);
 *   --time SECONDS start the animation clock at SECONDS.
 * With either, time advances 1/30 s per frame instead of by the wall clock, so every
 * run draws the same frames (for tests: softgl run --frames N --dump DIR).
 *
 * Build: cc texture_demo.c -o texture_demo -lglut -lGLU -lGL -lm
 */
#include <GL/freeglut.h>
#include <GL/glu.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#ifndef GL_CLAMP_TO_EDGE
#define GL_CLAMP_TO_EDGE 0x812F
#endif
#ifndef GL_MIRRORED_REPEAT
#define GL_MIRRORED_REPEAT 0x8370
#endif
#ifndef GL_ADD
#define GL_ADD 0x0104
#endif

/* The lecture's test picture and checkerboard (lecture.h without its OSMesa half). */
static unsigned lecture_seed = 12345u;
static int lecture_noise(int amplitude)
{
    lecture_seed = lecture_seed * 1103515245u + 12345u;
    return (int)((lecture_seed >> 16) % (unsigned)(2 * amplitude + 1)) - amplitude;
}
static unsigned char clamp255(int v) { return (unsigned char)(v < 0 ? 0 : v > 255 ? 255 : v); }

/* The test picture as RGBA: the rings are half transparent, so DECAL and BLEND show
 * what alpha does. Same picture as examples/lecture.h's make_test_picture. */
static void make_test_picture(unsigned char *rgba, int w, int h)
{
    int x, y, cell = w / 16 > 2 ? w / 16 : 2, stripe = w / 64 > 1 ? w / 64 : 1;
    lecture_seed = 12345u;
    for (y = 0; y < h; y++)
        for (x = 0; x < w; x++) {
            unsigned char *p = rgba + 4 * ((size_t)y * w + x);
            int r = 255 * x / (w - 1), g = 255 * y / (h - 1), b = 160, a = 255;
            int left = x < w / 2, bottom = y < h / 2;
            if (left && bottom) {
                int on = ((x / cell) + (y / cell)) & 1;
                r = g = b = on ? 240 : 20;
            } else if (!left && bottom) {
                if (((x + y) / stripe) % 3 == 0) {
                    r = 250; g = 250; b = 40;
                }
            } else if (!left && !bottom) {
                int dx = 2 * x - (3 * w) / 2, dy = 2 * y - (3 * h) / 2;
                int d2 = (dx * dx + dy * dy) * 64 / (w * w / 16 + 1);
                if ((d2 / 16) % 2 == 0) {
                    r = 30; g = 60; b = 220; a = 96;
                }
            } else {
                int u = (x * 8) / (w / 2), v = ((y - h / 2) * 8) / (h / 2);
                int bar = (u >= 2 && u <= 3 && v >= 1 && v <= 6) || (u >= 2 && u <= 6 && v == 6) ||
                          (u >= 2 && u <= 5 && v == 4);
                if (bar) {
                    r = 200; g = 20; b = 200;
                }
            }
            if (x == 0) { r = 255; g = 0; b = 0; }
            else if (x == w - 1) { r = 0; g = 0; b = 255; }
            else if (y == 0) { r = 0; g = 200; b = 0; }
            else if (y == h - 1) { r = 255; g = 230; b = 0; }
            else {
                int n = lecture_noise(6);
                r += n; g += n; b += n;
            }
            p[0] = clamp255(r); p[1] = clamp255(g); p[2] = clamp255(b); p[3] = (unsigned char)a;
        }
}

static void make_checker(unsigned char *rgba, int w, int h, int cell)
{
    int x, y;
    for (y = 0; y < h; y++)
        for (x = 0; x < w; x++) {
            unsigned char *p = rgba + 4 * ((size_t)y * w + x);
            int on = ((x / cell) + (y / cell)) & 1;
            p[0] = on ? 230 : 40; p[1] = on ? 230 : 90; p[2] = on ? 230 : 40; p[3] = 255;
        }
}

/* A reflection picture for the sphere map: sky above, ground below, a sun. */
static void make_sphere_map(unsigned char *rgba, int n)
{
    int x, y;
    for (y = 0; y < n; y++)
        for (x = 0; x < n; x++) {
            unsigned char *p = rgba + 4 * ((size_t)y * n + x);
            int dx = x - n * 2 / 3, dy = y - n * 2 / 3;
            if (dx * dx + dy * dy < n * n / 100) {
                p[0] = 255; p[1] = 250; p[2] = 200;
            } else if (y > n / 2) {
                p[0] = (unsigned char)(60 + 100 * (n - y) / n); p[1] = 120; p[2] = 230;
            } else {
                int on = ((x / (n / 16)) + (y / (n / 16))) & 1;
                p[0] = on ? 150 : 90; p[1] = on ? 110 : 70; p[2] = 40;
            }
            p[3] = 255;
        }
}

/* ---- the demo's state ---- */

static const GLenum min_filters[] = {GL_NEAREST, GL_LINEAR, GL_NEAREST_MIPMAP_NEAREST,
                                     GL_LINEAR_MIPMAP_NEAREST, GL_NEAREST_MIPMAP_LINEAR,
                                     GL_LINEAR_MIPMAP_LINEAR};
static const char *min_names[] = {"NEAREST", "LINEAR", "NEAREST_MIPMAP_NEAREST",
                                  "LINEAR_MIPMAP_NEAREST", "NEAREST_MIPMAP_LINEAR",
                                  "LINEAR_MIPMAP_LINEAR"};
static const GLenum wraps[] = {GL_REPEAT, GL_CLAMP, GL_CLAMP_TO_EDGE, GL_MIRRORED_REPEAT};
static const char *wrap_names[] = {"REPEAT", "CLAMP", "CLAMP_TO_EDGE", "MIRRORED_REPEAT"};
static const GLenum envs[] = {GL_MODULATE, GL_REPLACE, GL_DECAL, GL_BLEND, GL_ADD};
static const char *env_names[] = {"MODULATE", "REPLACE", "DECAL", "BLEND", "ADD"};
static const char *scene_names[] = {"", "1 textured quad", "2 plane in perspective",
                                    "3 MIP-mapped floor", "4 textured cube",
                                    "5 sphere-mapped teapot"};

static int scene = 1, min_i = 5, mag_linear = 1, wrap_i = 0, env_i = 0, tiles = 1;
static int lighting = 1, texmat = 0, help = 1, paused = 0, texturing = 1;
static float distance = 0;
static GLuint tex_picture, tex_checker, tex_sphere;
static int win_w = 320, win_h = 240;

/* Time: the wall clock, or a fixed step per frame when replaying. */
static int fixed_time;
static double time_base, anim_time;
static const char *keys = "";
static int frame;

static void print_keys(void)
{
    printf("texture_demo keys:\n"
           "  1-5    scene: quad, plane, MIP-mapped floor, cube, sphere-mapped teapot\n"
           "  f      minification filter (NEAREST, LINEAR, the four MIPMAP modes)\n"
           "  g      magnification filter NEAREST / LINEAR\n"
           "  w      wrap mode (REPEAT, CLAMP, CLAMP_TO_EDGE, MIRRORED_REPEAT)\n"
           "  e      texture environment (MODULATE, REPLACE, DECAL, BLEND, ADD)\n"
           "  t      tiling: texture coordinates 0..1, 2, 4, 8\n"
           "  x      rotate the texture matrix on/off\n"
           "  l      lighting on/off    T  texturing on/off\n"
           "  + -    nearer / farther   space  pause the animation\n"
           "  h      help text on/off   q, Esc  quit\n");
    fflush(stdout);
}

static void set_params(GLuint tex)
{
    glBindTexture(GL_TEXTURE_2D, tex);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, (GLint)min_filters[min_i]);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, mag_linear ? GL_LINEAR : GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, (GLint)wraps[wrap_i]);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, (GLint)wraps[wrap_i]);
}

static void make_textures(void)
{
    static unsigned char pic[128 * 128 * 4], chk[64 * 64 * 4], sph[128 * 128 * 4];
    const GLfloat border[4] = {0.9f, 0.1f, 0.6f, 1.0f};
    make_test_picture(pic, 128, 128);
    make_checker(chk, 64, 64, 8);
    make_sphere_map(sph, 128);
    glGenTextures(1, &tex_picture);
    glBindTexture(GL_TEXTURE_2D, tex_picture);
    glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, border);
    gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGBA, 128, 128, GL_RGBA, GL_UNSIGNED_BYTE, pic);
    glGenTextures(1, &tex_checker);
    glBindTexture(GL_TEXTURE_2D, tex_checker);
    gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGBA, 64, 64, GL_RGBA, GL_UNSIGNED_BYTE, chk);
    glGenTextures(1, &tex_sphere);
    glBindTexture(GL_TEXTURE_2D, tex_sphere);
    gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGBA, 128, 128, GL_RGBA, GL_UNSIGNED_BYTE, sph);
}

static void text(int x, int y, const char *s)
{
    glRasterPos2i(x, y);
    while (*s)
        glutBitmapCharacter(GLUT_BITMAP_8_BY_13, *s++);
}

static void draw_help(void)
{
    char line[128];
    int y = win_h - 15;
    glPushAttrib(GL_ENABLE_BIT | GL_CURRENT_BIT | GL_TRANSFORM_BIT);
    glDisable(GL_TEXTURE_2D);
    glDisable(GL_LIGHTING);
    /* Or the text's colour would become the material's (and stay so after the pop:
     * materials are not in GL_ENABLE_BIT). */
    glDisable(GL_COLOR_MATERIAL);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_TEXTURE_GEN_S);
    glDisable(GL_TEXTURE_GEN_T);
    glMatrixMode(GL_PROJECTION);
    glPushMatrix();
    glLoadIdentity();
    gluOrtho2D(0, win_w, 0, win_h);
    glMatrixMode(GL_MODELVIEW);
    glPushMatrix();
    glLoadIdentity();
    glColor3f(1.0f, 1.0f, 0.3f);
    text(6, y, scene_names[scene]);
    snprintf(line, sizeof line, "f min %s", min_names[min_i]);
    text(6, y -= 14, line);
    snprintf(line, sizeof line, "g mag %s  w %s", mag_linear ? "LINEAR" : "NEAREST",
             wrap_names[wrap_i]);
    text(6, y -= 14, line);
    snprintf(line, sizeof line, "e env %s  t tiles %d", env_names[env_i], tiles);
    text(6, y -= 14, line);
    snprintf(line, sizeof line, "l light %s  x texmat %s", lighting ? "on" : "off",
             texmat ? "on" : "off");
    text(6, y -= 14, line);
    text(6, 6, "1-5 scene  h help  q quit");
    glPopMatrix();
    glMatrixMode(GL_PROJECTION);
    glPopMatrix();
    glPopAttrib();
}

static void texture_matrix(void)
{
    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    if (texmat) {
        glTranslatef(0.5f, 0.5f, 0);
        glRotatef((float)(anim_time * 20.0), 0, 0, 1);
        glTranslatef(-0.5f, -0.5f, 0);
    }
    glMatrixMode(GL_MODELVIEW);
}

static void perspective(void)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(50.0, (double)win_w / win_h, 0.5, 100.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

static void light(void)
{
    const GLfloat pos[4] = {0.4f, 0.8f, 1.0f, 0.0f};
    const GLfloat white[4] = {1, 1, 1, 1}, ambient[4] = {0.25f, 0.25f, 0.25f, 1};
    if (!lighting) {
        glDisable(GL_LIGHTING);
        return;
    }
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
    glLightfv(GL_LIGHT0, GL_SPECULAR, white);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
    glEnable(GL_COLOR_MATERIAL);
    glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
}

/* Scene 1: the slide "Textured quad in OpenGL", on the lecture's 100x100 canvas. */
static void scene_quad(void)
{
    float s = (float)tiles;
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 100, 0, 100, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glDisable(GL_LIGHTING);
    glColor3f(0.9f, 0.7f, 0.5f);
    set_params(tex_picture);
    glBegin(GL_TRIANGLE_STRIP);
    glTexCoord2f(0, 0); glVertex2i(11, 31);
    glTexCoord2f(0, s); glVertex2i(37, 71);
    glTexCoord2f(s, 0); glVertex2i(91, 38);
    glTexCoord2f(s, s); glVertex2i(65, 71);
    glEnd();
}

/* Scene 2: the picture on a plane tilted away from the viewer. */
static void scene_plane(void)
{
    float s = (float)tiles;
    perspective();
    glTranslatef(0, -0.3f, -3.2f - distance);
    glRotatef(-60.0f + 10.0f * (float)sin(anim_time * 0.7), 1, 0, 0);
    glRotatef((float)(anim_time * 10.0), 0, 0, 1);
    light();
    glColor3f(1, 1, 1);
    glNormal3f(0, 0, 1);
    set_params(tex_picture);
    glBegin(GL_QUADS);
    glTexCoord2f(0, 0); glVertex3f(-1.5f, -1.5f, 0);
    glTexCoord2f(s, 0); glVertex3f(1.5f, -1.5f, 0);
    glTexCoord2f(s, s); glVertex3f(1.5f, 1.5f, 0);
    glTexCoord2f(0, s); glVertex3f(-1.5f, 1.5f, 0);
    glEnd();
}

/* Scene 3: a floor of 40 x 40 tiles to the horizon: minification at its worst. */
static void scene_floor(void)
{
    float s = 20.0f * (float)tiles;
    perspective();
    gluLookAt(0, 1.0 + distance * 0.3, 0, 0, 0.6, -6, 0, 1, 0);
    glTranslatef(0, 0, (float)fmod(anim_time * 0.5, 2.0));
    glDisable(GL_LIGHTING);
    glEnable(GL_FOG);
    {
        const GLfloat fog[4] = {0.55f, 0.6f, 0.7f, 1};
        glFogi(GL_FOG_MODE, GL_LINEAR);
        glFogf(GL_FOG_START, 10.0f);
        glFogf(GL_FOG_END, 60.0f);
        glFogfv(GL_FOG_COLOR, fog);
    }
    glColor3f(1, 1, 1);
    set_params(tex_checker);
    glBegin(GL_QUADS);
    glTexCoord2f(0, 0); glVertex3f(-40, 0, 2);
    glTexCoord2f(s, 0); glVertex3f(40, 0, 2);
    glTexCoord2f(s, s); glVertex3f(40, 0, -78);
    glTexCoord2f(0, s); glVertex3f(-40, 0, -78);
    glEnd();
    glDisable(GL_FOG);
}

static void face(const float n[3], const float a[3], const float b[3], const float c[3],
                 const float d[3], float s)
{
    glNormal3fv(n);
    glTexCoord2f(0, 0); glVertex3fv(a);
    glTexCoord2f(s, 0); glVertex3fv(b);
    glTexCoord2f(s, s); glVertex3fv(c);
    glTexCoord2f(0, s); glVertex3fv(d);
}

/* Scene 4: a spinning cube, the picture on every face. */
static void scene_cube(void)
{
    static const float v[8][3] = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
                                  {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1}};
    static const float n[6][3] = {{0, 0, 1}, {0, 0, -1}, {1, 0, 0},
                                  {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}};
    float s = (float)tiles;
    perspective();
    glTranslatef(0, 0, -5.0f - distance);
    glRotatef((float)(anim_time * 40.0), 0.3f, 1, 0.2f);
    glRotatef(25, 1, 0, 0);
    light();
    glColor3f(1.0f, 0.85f, 0.7f);
    set_params(tex_picture);
    glBegin(GL_QUADS);
    face(n[0], v[4], v[5], v[6], v[7], s);
    face(n[1], v[1], v[0], v[3], v[2], s);
    face(n[2], v[5], v[1], v[2], v[6], s);
    face(n[3], v[0], v[4], v[7], v[3], s);
    face(n[4], v[7], v[6], v[2], v[3], s);
    face(n[5], v[0], v[1], v[5], v[4], s);
    glEnd();
}

/* Scene 5: glutSolidTeapot mirroring the sphere map (texgen, lecture's reflection mapping). */
static void scene_teapot(void)
{
    perspective();
    glTranslatef(0, 0, -4.0f - distance);
    glRotatef(20, 1, 0, 0);
    glRotatef((float)(anim_time * 30.0), 0, 1, 0);
    light();
    glColor3f(1, 1, 1);
    set_params(tex_sphere);
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
    glEnable(GL_TEXTURE_GEN_S);
    glEnable(GL_TEXTURE_GEN_T);
    glFrontFace(GL_CW); /* the teapot's patches wind clockwise */
    glutSolidTeapot(1.2);
    glFrontFace(GL_CCW);
    glDisable(GL_TEXTURE_GEN_S);
    glDisable(GL_TEXTURE_GEN_T);
}

static void keyboard(unsigned char key, int x, int y);

static void display(void)
{
    static const GLfloat env_color[4] = {0.2f, 0.4f, 1.0f, 1.0f};
    if (fixed_time) {
        /* Frame k (from 0) shows key k-1 applied: a key per frame. */
        if (frame >= 1 && (size_t)(frame - 1) < strlen(keys) && keys[frame - 1] != '.')
            keyboard((unsigned char)keys[frame - 1], 0, 0);
        if (!paused)
            anim_time = time_base + frame / 30.0;
    } else if (!paused) {
        anim_time = time_base + glutGet(GLUT_ELAPSED_TIME) / 1000.0;
    }
    glClearColor(0.55f, 0.6f, 0.7f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_CULL_FACE);
    if (texturing)
        glEnable(GL_TEXTURE_2D);
    else
        glDisable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, (GLint)envs[env_i]);
    glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, env_color);
    texture_matrix();
    switch (scene) {
    case 1: scene_quad(); break;
    case 2: scene_plane(); break;
    case 3: scene_floor(); break;
    case 4: scene_cube(); break;
    default: scene_teapot(); break;
    }
    glDisable(GL_CULL_FACE);
    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    if (help)
        draw_help();
    glutSwapBuffers();
    frame++;
}

static void keyboard(unsigned char key, int x, int y)
{
    (void)x;
    (void)y;
    switch (key) {
    case '1': case '2': case '3': case '4': case '5': scene = key - '0'; break;
    case 'f': min_i = (min_i + 1) % 6; break;
    case 'g': mag_linear = !mag_linear; break;
    case 'w': wrap_i = (wrap_i + 1) % 4; break;
    case 'e': env_i = (env_i + 1) % 5; break;
    case 't': tiles = tiles >= 8 ? 1 : tiles * 2; break;
    case 'x': texmat = !texmat; break;
    case 'l': lighting = !lighting; break;
    case 'T': texturing = !texturing; break;
    case 'h': help = !help; break;
    case '+': distance -= 0.5f; break;
    case '-': distance += 0.5f; break;
    case ' ': paused = !paused; break;
    case 'q': case 27: exit(0);
    default: return;
    }
    glutPostRedisplay();
}

static void reshape(int w, int h)
{
    win_w = w;
    win_h = h > 0 ? h : 1;
    glViewport(0, 0, w, win_h);
}

static void idle(void)
{
    if (fixed_time || !paused)
        glutPostRedisplay();
}

int main(int argc, char **argv)
{
    int i;
    glutInit(&argc, argv);
    for (i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "--keys") && i + 1 < argc) {
            keys = argv[++i];
            fixed_time = 1;
        } else if (!strcmp(argv[i], "--time") && i + 1 < argc) {
            time_base = atof(argv[++i]);
            fixed_time = 1;
        } else {
            fprintf(stderr, "usage: %s [--keys STRING] [--time SECONDS]\n", argv[0]);
            return 2;
        }
    }
    glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH);
    glutInitWindowSize(win_w, win_h);
    glutInitWindowPosition(0, 0);
    glutCreateWindow("texture mapping -- 1-5 scenes, h help");
    make_textures();
    print_keys();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutKeyboardFunc(keyboard);
    glutIdleFunc(idle);
    glutMainLoop();
    return 0;
}
