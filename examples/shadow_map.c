/*
 * shadow_map.c -- shadow mapping with a depth texture (OpenGL 1.4's ARB_shadow and
 * ARB_depth_texture).
 *
 *   1. render the scene's depth as the light sees it (back faces only, which keeps
 *      the lit surfaces free of self-shadowing "acne") and copy the depth buffer into
 *      a GL_DEPTH_COMPONENT texture with glCopyTexImage2D,
 *   2. draw the scene from the camera in an ambient colour,
 *   3. add the lit colour where the light sees the surface: EYE_LINEAR texture
 *      coordinates (planes given under the camera's view matrix, so they yield world
 *      coordinates) go through a texture matrix into the light's clip space, and
 *      GL_COMPARE_R_TO_TEXTURE compares r with the stored depth; LINEAR filtering
 *      blends four comparisons at the shadow's edge.
 */
#include "lecture.h"

static void box(float x, float y, float z, float sx, float sy, float sz)
{
    static const float n[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    int f;
    glPushMatrix();
    glTranslatef(x, y, z);
    glScalef(sx, sy, sz);
    glBegin(GL_QUADS);
    for (f = 0; f < 6; f++) {
        /* Two axes spanning the face, ordered so the face winds counter-clockwise. */
        float a[3] = {n[f][1], n[f][2], n[f][0]}, b[3];
        b[0] = n[f][1] * a[2] - n[f][2] * a[1];
        b[1] = n[f][2] * a[0] - n[f][0] * a[2];
        b[2] = n[f][0] * a[1] - n[f][1] * a[0];
        glVertex3f(n[f][0] - a[0] - b[0], n[f][1] - a[1] - b[1], n[f][2] - a[2] - b[2]);
        glVertex3f(n[f][0] + a[0] - b[0], n[f][1] + a[1] - b[1], n[f][2] + a[2] - b[2]);
        glVertex3f(n[f][0] + a[0] + b[0], n[f][1] + a[1] + b[1], n[f][2] + a[2] + b[2]);
        glVertex3f(n[f][0] - a[0] + b[0], n[f][1] - a[1] + b[1], n[f][2] - a[2] + b[2]);
    }
    glEnd();
    glPopMatrix();
}

static void scene(float k)
{
    glColor3f(0.7f * k, 0.7f * k, 0.75f * k);
    box(0, -0.1f, 0, 3, 0.1f, 3); /* the floor: a flat box */
    glColor3f(0.9f * k, 0.4f * k, 0.2f * k);
    box(-0.6f, 0.5f, 0.2f, 0.4f, 0.5f, 0.4f);
    glColor3f(0.2f * k, 0.5f * k, 0.9f * k);
    box(0.8f, 0.3f, -0.5f, 0.3f, 0.3f, 0.3f);
}

static void light_view(void)
{
    gluPerspective(50, 1, 2, 12);
    gluLookAt(2.5, 5, 2, 0, 0, 0, 0, 1, 0);
}

static void camera_view(void)
{
    gluLookAt(0, 3.5, 5.5, 0, 0.2f, 0, 0, 1, 0);
}

int main(int argc, char **argv)
{
    static const GLfloat sp[4] = {1, 0, 0, 0}, tp[4] = {0, 1, 0, 0}, rp[4] = {0, 0, 1, 0}, qp[4] = {0, 0, 0, 1};
    GLuint shadow;

    lecture_open(256, 256);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_CULL_FACE);

    /* 1: depth from the light. */
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    light_view();
    glClear(GL_DEPTH_BUFFER_BIT);
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glCullFace(GL_FRONT);
    scene(1);
    glCullFace(GL_BACK);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glGenTextures(1, &shadow);
    glBindTexture(GL_TEXTURE_2D, shadow);
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, 0, 0, 256, 256, 0);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_R_TO_TEXTURE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
    glTexParameteri(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, GL_LUMINANCE);

    /* 2: the camera's view in ambient light. */
    glClearColor(0.1f, 0.1f, 0.12f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45, 1, 1, 20);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    camera_view();
    scene(0.35f);

    /* 3: the lit part, where the shadow map says the light reaches. */
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);
    glTexGeni(GL_R, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);
    glTexGeni(GL_Q, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);
    glTexGenfv(GL_S, GL_EYE_PLANE, sp); /* under the view matrix: world coordinates */
    glTexGenfv(GL_T, GL_EYE_PLANE, tp);
    glTexGenfv(GL_R, GL_EYE_PLANE, rp);
    glTexGenfv(GL_Q, GL_EYE_PLANE, qp);
    glEnable(GL_TEXTURE_GEN_S);
    glEnable(GL_TEXTURE_GEN_T);
    glEnable(GL_TEXTURE_GEN_R);
    glEnable(GL_TEXTURE_GEN_Q);
    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    glTranslatef(0.5f, 0.5f, 0.5f);
    glScalef(0.5f, 0.5f, 0.5f);
    light_view();
    glMatrixMode(GL_MODELVIEW);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glEnable(GL_TEXTURE_2D);
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE);
    glDepthFunc(GL_LEQUAL);
    scene(0.65f);

    return lecture_close(argc, argv, "shadow_map");
}
