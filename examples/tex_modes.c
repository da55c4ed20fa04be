/*
 * tex_modes.c -- how the texel is applied: the texture environment modes.
 *
 * A grid of cells. Rows, top to bottom, are the modes
 *   GL_REPLACE, GL_MODULATE, GL_DECAL, GL_BLEND, GL_ADD
 * and columns, left to right, the base formats of the texture
 *   GL_RGB, GL_RGBA, GL_LUMINANCE, GL_LUMINANCE_ALPHA, GL_ALPHA, GL_INTENSITY.
 * Every cell is the same smooth-shaded quad, with a colour (and an alpha) per
 * corner, textured with our picture (its alpha a bright disc fading outwards).
 * GL_BLEND mixes the fragment colour with the environment colour, by the texel.
 * GL_DECAL is defined for RGB and RGBA textures only; those cells stay empty.
 * Blending is off: alpha only shows where a mode turns it into colour (DECAL).
 */
#include "lecture.h"

#define CELL 64
#define TEX 32

int main(int argc, char **argv)
{
    static const GLenum mode[5] = {GL_REPLACE, GL_MODULATE, GL_DECAL, GL_BLEND, GL_ADD};
    static const GLenum base[6] = {GL_RGB, GL_RGBA, GL_LUMINANCE,
                                   GL_LUMINANCE_ALPHA, GL_ALPHA, GL_INTENSITY};
    static const GLfloat env_colour[4] = {0.1f, 0.8f, 0.5f, 0.6f};
    static unsigned char rgb[TEX * TEX * 3], rgba[TEX * TEX * 4];
    static unsigned char lum[TEX * TEX], lum_alpha[TEX * TEX * 2], alpha[TEX * TEX];
    GLuint tex[6];
    int i, row, col;

    lecture_open(6 * CELL, 5 * CELL);

    /* One picture in every layout glTexImage2D needs. */
    make_test_picture(rgb, TEX, TEX);
    for (i = 0; i < TEX * TEX; i++) {
        int x = i % TEX - TEX / 2, y = i / TEX - TEX / 2;
        int a = 255 - (x * x + y * y) * 255 / (TEX * TEX / 4); /* a disc */
        int l = (rgb[3 * i] * 77 + rgb[3 * i + 1] * 150 + rgb[3 * i + 2] * 29) >> 8;
        a = a < 0 ? 0 : a;
        memcpy(rgba + 4 * i, rgb + 3 * i, 3);
        rgba[4 * i + 3] = (unsigned char)a;
        lum[i] = (unsigned char)l;
        lum_alpha[2 * i] = (unsigned char)l;
        lum_alpha[2 * i + 1] = (unsigned char)a;
        alpha[i] = (unsigned char)a;
    }

    glGenTextures(6, tex);
    for (i = 0; i < 6; i++) {
        glBindTexture(GL_TEXTURE_2D, tex[i]);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    }
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, TEX, TEX, 0, GL_RGB, GL_UNSIGNED_BYTE, rgb);
    glBindTexture(GL_TEXTURE_2D, tex[1]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, TEX, TEX, 0, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
    glBindTexture(GL_TEXTURE_2D, tex[2]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE, TEX, TEX, 0, GL_LUMINANCE, GL_UNSIGNED_BYTE, lum);
    glBindTexture(GL_TEXTURE_2D, tex[3]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE_ALPHA, TEX, TEX, 0, GL_LUMINANCE_ALPHA,
                 GL_UNSIGNED_BYTE, lum_alpha);
    glBindTexture(GL_TEXTURE_2D, tex[4]);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1); /* one byte per texel: rows are not padded */
    glTexImage2D(GL_TEXTURE_2D, 0, GL_ALPHA, TEX, TEX, 0, GL_ALPHA, GL_UNSIGNED_BYTE, alpha);
    glBindTexture(GL_TEXTURE_2D, tex[5]);
    /* An intensity texture takes luminance data: I goes to R, G, B and A. */
    glTexImage2D(GL_TEXTURE_2D, 0, GL_INTENSITY, TEX, TEX, 0, GL_LUMINANCE, GL_UNSIGNED_BYTE, lum);

    glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, env_colour);
    glEnable(GL_TEXTURE_2D);
    glShadeModel(GL_SMOOTH);
    glDisable(GL_BLEND);

    glClearColor(0.3f, 0.3f, 0.3f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 1, 0, 1, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    for (row = 0; row < 5; row++) {
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, (GLint)mode[row]);
        for (col = 0; col < 6; col++) {
            if (mode[row] == GL_DECAL && base[col] != GL_RGB && base[col] != GL_RGBA)
                continue; /* undefined in the specification */
            glViewport(col * CELL, (4 - row) * CELL, CELL, CELL);
            glBindTexture(GL_TEXTURE_2D, tex[col]);
            /* The corner colours change linearly across the quad (top right =
             * bottom right + top left - bottom left), so however OpenGL cuts the
             * polygon into triangles, the colours come out the same. */
            glBegin(GL_POLYGON);
                glColor4f(1.0f, 0.1f, 0.2f, 1.0f); glTexCoord2f(0, 0); glVertex2f(0.06f, 0.06f);
                glColor4f(0.2f, 0.5f, 0.3f, 0.6f); glTexCoord2f(1, 0); glVertex2f(0.94f, 0.06f);
                glColor4f(0.1f, 0.9f, 1.0f, 0.1f); glTexCoord2f(1, 1); glVertex2f(0.94f, 0.94f);
                glColor4f(0.9f, 0.5f, 0.9f, 0.5f); glTexCoord2f(0, 1); glVertex2f(0.06f, 0.94f);
            glEnd();
        }
    }

    return lecture_close(argc, argv, "tex_modes");
}
