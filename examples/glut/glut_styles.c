/*
 * glut_styles.c -- the ways GLUT programs are commonly written, in one program, to see
 * that softgl serves them all: two windows (a double-buffered 3D view and a
 * single-buffered one drawn with glFlush), a pop-up menu on the right button, idle
 * animation, a timer, reshape, GLUT's solid and wire shapes (teapot, torus, sphere,
 * cone, dodecahedron), bitmap and stroke fonts.
 *
 * Keys (in either window): s next shape (the menu's entries too), w wire/solid,
 * r resize the view, p pause, q/Esc quit.
 * Usage: glut_styles [--keys STRING] [--time SECONDS]: as texture_demo, a key per frame
 * of the view window and time stepping 1/30 s a frame, so runs are repeatable.
 *
 * Build: cc glut_styles.c -o glut_styles -lglut -lGLU -lGL -lm
 */
#include <GL/freeglut.h>
#include <GL/glu.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int view_win, info_win, shape, wire, paused, frame, fixed_time, ticks;
static int view_w = 240, view_h = 180;
static double time_base, anim_time;
static const char *keys = "";
static const char *shape_names[] = {"teapot", "torus", "sphere", "cone", "dodecahedron"};

static void menu(int entry);

static void keyboard(unsigned char key, int x, int y)
{
    (void)x;
    (void)y;
    switch (key) {
    case 's': menu(1 + (shape + 1) % 5); break;
    case 'w': menu(10); break;
    case 'r': menu(11); break;
    case 'p': paused = !paused; break;
    case 'q': case 27: exit(0);
    default: break;
    }
}

/* The pop-up menu: 1-5 a shape, 10 wire/solid, 11 resize, 12 quit. */
static void menu(int entry)
{
    if (entry >= 1 && entry <= 5)
        shape = entry - 1;
    else if (entry == 10)
        wire = !wire;
    else if (entry == 11) {
        glutSetWindow(view_win);
        glutReshapeWindow(view_w == 240 ? 200 : 240, view_h == 180 ? 150 : 180);
    } else if (entry == 12)
        exit(0);
    glutSetWindow(info_win);
    glutPostRedisplay();
    glutSetWindow(view_win);
    glutPostRedisplay();
}

static void reshape(int w, int h)
{
    view_w = w;
    view_h = h > 0 ? h : 1;
    glViewport(0, 0, view_w, view_h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(40.0, (double)view_w / view_h, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
}

static void stroke(const char *s)
{
    while (*s)
        glutStrokeCharacter(GLUT_STROKE_ROMAN, *s++);
}

static void display_view(void)
{
    static const GLfloat light[4] = {1, 1, 1, 0}, red[4] = {0.8f, 0.25f, 0.2f, 1},
                         white[4] = {1, 1, 1, 1};
    if (fixed_time) {
        if (frame >= 1 && (size_t)(frame - 1) < strlen(keys) && keys[frame - 1] != '.')
            keyboard((unsigned char)keys[frame - 1], 0, 0);
        if (!paused)
            anim_time = time_base + frame / 30.0;
    } else if (!paused) {
        anim_time = time_base + glutGet(GLUT_ELAPSED_TIME) / 1000.0;
    }
    glClearColor(0.1f, 0.1f, 0.2f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_NORMALIZE);
    glLoadIdentity();
    glLightfv(GL_LIGHT0, GL_POSITION, light);
    glTranslatef(0, 0.2f, -6);
    glRotatef(25, 1, 0, 0);
    glRotatef((float)(anim_time * 45.0), 0, 1, 0);
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, red);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, white);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 40);
    switch (shape) {
    case 0: if (wire) glutWireTeapot(1.1); else glutSolidTeapot(1.1); break;
    case 1: if (wire) glutWireTorus(0.4, 1.1, 16, 32); else glutSolidTorus(0.4, 1.1, 16, 32); break;
    case 2: if (wire) glutWireSphere(1.2, 24, 16); else glutSolidSphere(1.2, 24, 16); break;
    case 3:
        glRotatef(-90, 1, 0, 0);
        if (wire) glutWireCone(1.0, 2.0, 24, 8); else glutSolidCone(1.0, 2.0, 24, 8);
        break;
    default: if (wire) glutWireDodecahedron(); else glutSolidDodecahedron(); break;
    }
    /* The shape's name in the stroke font, on the floor in front of it. */
    glDisable(GL_LIGHTING);
    glLoadIdentity();
    glTranslatef(-1.6f, -1.7f, -6);
    glScalef(0.006f, 0.006f, 0.006f);
    glColor3f(0.4f, 1.0f, 0.6f);
    glLineWidth(2);
    stroke(shape_names[shape]);
    glLineWidth(1);
    glutSwapBuffers();
    frame++;
    glutSetWindow(info_win);
    glutPostRedisplay();
    glutSetWindow(view_win);
}

static void bitmap(int x, int y, void *font, const char *s)
{
    glRasterPos2i(x, y);
    while (*s)
        glutBitmapCharacter(font, *s++);
}

/* The single-buffered window: 2D, bitmap fonts, a wire cube; shown by glFlush. */
static void display_info(void)
{
    char line[64];
    int w = glutGet(GLUT_WINDOW_WIDTH), h = glutGet(GLUT_WINDOW_HEIGHT);
    glViewport(0, 0, w, h);
    glClearColor(0.95f, 0.95f, 0.85f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, w, 0, h, -50, 50); /* room in depth for the cube */
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glColor3f(0.1f, 0.1f, 0.4f);
    snprintf(line, sizeof line, "frame %d", frame);
    bitmap(8, h - 20, GLUT_BITMAP_HELVETICA_12, line);
    snprintf(line, sizeof line, "%s %s", wire ? "wire" : "solid", shape_names[shape]);
    bitmap(8, h - 36, GLUT_BITMAP_TIMES_ROMAN_10, line);
    snprintf(line, sizeof line, "view %dx%d", view_w, view_h);
    bitmap(8, h - 50, GLUT_BITMAP_9_BY_15, line);
    glTranslatef(w - 30.0f, 30.0f, 0);
    glRotatef((float)(anim_time * 90.0), 0.3f, 0.5f, 1);
    glColor3f(0.8f, 0.2f, 0.1f);
    glutWireCube(30.0);
    glFlush();
}

static void idle(void)
{
    if (fixed_time || !paused) {
        glutSetWindow(view_win);
        glutPostRedisplay();
    }
}

/* Once a second (wall clock): how many frames. Does not touch the pictures. */
static void tick(int value)
{
    (void)value;
    ticks++;
    if (!fixed_time && ticks % 5 == 0)
        printf("%d frames in %d s\n", frame, ticks);
    glutTimerFunc(1000, tick, 0);
}

int main(int argc, char **argv)
{
    int i, shapes;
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
    printf("glut_styles keys: s shape, w wire/solid, r resize, p pause, q quit;"
           " right button: menu\n");
    fflush(stdout);
    glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH);
    glutInitWindowSize(view_w, view_h);
    glutInitWindowPosition(0, 0);
    view_win = glutCreateWindow("glut styles: view");
    glutDisplayFunc(display_view);
    glutReshapeFunc(reshape);
    glutKeyboardFunc(keyboard);
    shapes = glutCreateMenu(menu);
    for (i = 0; i < 5; i++)
        glutAddMenuEntry(shape_names[i], i + 1);
    glutCreateMenu(menu);
    glutAddSubMenu("shape", shapes);
    glutAddMenuEntry("wire / solid", 10);
    glutAddMenuEntry("resize", 11);
    glutAddMenuEntry("quit", 12);
    glutAttachMenu(GLUT_RIGHT_BUTTON);

    glutInitDisplayMode(GLUT_RGB | GLUT_SINGLE);
    glutInitWindowSize(160, 120);
    glutInitWindowPosition(300, 0);
    info_win = glutCreateWindow("glut styles: info");
    glutDisplayFunc(display_info);
    glutKeyboardFunc(keyboard);

    glutSetWindow(view_win);
    glutIdleFunc(idle);
    glutTimerFunc(1000, tick, 0);
    glutMainLoop();
    return 0;
}
