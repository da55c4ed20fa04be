/*
 * textured_quad.c -- the lecture's first texture program, line for line.
 *
 * A picture is pasted on a quad made of two triangles (a triangle strip). The
 * quad is not a rectangle on screen, so the picture is stretched and skewed:
 * texture coordinates are interpolated across each triangle.
 */
#include "lecture.h"

/* The slides load a photo ("rooster") from a file; we paint our own picture and
 * hand it to OpenGL with glTexImage2D. The texture object must be bound. */
static void LoadTexture(const char *name, GLuint id)
{
    static unsigned char picture[128 * 128 * 3];
    (void)name;
    (void)id; /* already bound by the caller */
    make_test_picture(picture, 128, 128);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 128, 128, 0, GL_RGB, GL_UNSIGNED_BYTE, picture);
}

int main(int argc, char **argv)
{
    GLuint i;
    lecture_open(256, 256);

    glGenTextures(1, &i);            // create 1 texture object
    glBindTexture(GL_TEXTURE_2D, i); // identify the texture we will use
    LoadTexture("rooster", i);       // load file into texture object
    glEnable(GL_TEXTURE_2D);         // enable texturing
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR); // magnification: linear interpolation
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR); // minification: linear interpolation
    glTexEnvf(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);      // texture mode "replace"
    glClearColor(1, 1, 1, 1);        // background colour: white
    glClear(GL_COLOR_BUFFER_BIT);    // clear the frame buffer
    glLoadIdentity();                // clear the (model-view) matrix
    glOrtho(0, 100, 0, 100, -1, 1);  // orthographic projection
    glColor3f(1, 1, 1);              // geometry colour: white
    glBegin(GL_TRIANGLE_STRIP);      // two triangles, together forming a quad
        glTexCoord2f(0, 0); glVertex2i(11, 31);
        glTexCoord2f(0, 1); glVertex2i(37, 71);
        glTexCoord2f(1, 0); glVertex2i(91, 38);
        glTexCoord2f(1, 1); glVertex2i(65, 71);
    glEnd();
    glFlush();                       // generate image into frame buffer

    return lecture_close(argc, argv, "textured_quad");
}
