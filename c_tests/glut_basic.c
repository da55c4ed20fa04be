/*
 * glut_basic.c -- a freeglut program on softgl's GLX: a double-buffered window with a
 * depth buffer, a few frames of a spinning quad, a resize, then a check of what the
 * window holds (glReadPixels) and an exit. Exits 0 when every frame drew as expected.
 */
#include <GL/freeglut.h>
#include <stdio.h>
#include <stdlib.h>

static int frames, failures, width = 80, height = 60;

static void reshape(int w, int h)
{
    width = w;
    height = h;
    glViewport(0, 0, w, h);
}

static void display(void)
{
    unsigned char px[4] = {0}, corner[4] = {0};
    glClearColor(0.0f, 0.0f, 0.5f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glRotatef(frames * 10.0f, 0, 0, 1);
    glColor3f(1, 1, 0);
    glBegin(GL_QUADS);
    glVertex2f(-0.5f, -0.5f);
    glVertex2f(0.5f, -0.5f);
    glVertex2f(0.5f, 0.5f);
    glVertex2f(-0.5f, 0.5f);
    glEnd();
    glReadPixels(width / 2, height / 2, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, corner);
    if (px[0] != 255 || px[1] != 255 || px[2] != 0 || corner[2] != 128 || corner[0] != 0) {
        printf("frame %d (%dx%d): centre %d %d %d, corner %d %d %d\n", frames, width, height,
               px[0], px[1], px[2], corner[0], corner[1], corner[2]);
        failures++;
    }
    glutSwapBuffers();
    frames++;
}

static void tick(int value)
{
    (void)value;
    if (frames == 3)
        glutReshapeWindow(120, 90);
    if (frames >= 6) {
        printf("%d frames, last %dx%d, %d failures\n", frames, width, height, failures);
        exit(failures || width != 120 || height != 90 ? 1 : 0);
    }
    glutPostRedisplay();
    glutTimerFunc(20, tick, 0);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH);
    glutInitWindowSize(width, height);
    glutCreateWindow("softgl glut_basic");
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutTimerFunc(20, tick, 0);
    glutMainLoop();
    return 1;
}
