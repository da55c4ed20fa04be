/*
 * bitmap_font.c -- the Red Book's bitmap font: one display list per character.
 *
 * A 5x7 font (digits, a few capitals and punctuation) is turned into display lists,
 * each one glBitmap that draws the glyph and moves the raster position on by its
 * width; glListBase and glCallLists with GL_UNSIGNED_BYTE strings then write text.
 * Lines are written in several colours (the raster colour is latched by
 * glRasterPos, so a glColor after it changes nothing until the next glRasterPos),
 * one word placed by glRasterPos under a rotated modelview (only the position is
 * transformed, the glyphs stay upright), one under glPixelZoom (which bitmaps
 * ignore), and one from a raster position outside the window: it is invalid, so
 * nothing of it is drawn.
 */
#include "lecture.h"

/* 5x7 glyphs, one byte a row (top row first), bit 4 the leftmost pixel. */
static const struct { char c; unsigned char rows[7]; } font[] = {
    {'0', {0x0e, 0x11, 0x13, 0x15, 0x19, 0x11, 0x0e}}, {'1', {0x04, 0x0c, 0x04, 0x04, 0x04, 0x04, 0x0e}},
    {'2', {0x0e, 0x11, 0x01, 0x02, 0x04, 0x08, 0x1f}}, {'3', {0x1f, 0x02, 0x04, 0x02, 0x01, 0x11, 0x0e}},
    {'4', {0x02, 0x06, 0x0a, 0x12, 0x1f, 0x02, 0x02}}, {'5', {0x1f, 0x10, 0x1e, 0x01, 0x01, 0x11, 0x0e}},
    {'A', {0x0e, 0x11, 0x11, 0x1f, 0x11, 0x11, 0x11}}, {'B', {0x1e, 0x11, 0x11, 0x1e, 0x11, 0x11, 0x1e}},
    {'E', {0x1f, 0x10, 0x10, 0x1e, 0x10, 0x10, 0x1f}}, {'G', {0x0e, 0x11, 0x10, 0x17, 0x11, 0x11, 0x0f}},
    {'L', {0x10, 0x10, 0x10, 0x10, 0x10, 0x10, 0x1f}}, {'O', {0x0e, 0x11, 0x11, 0x11, 0x11, 0x11, 0x0e}},
    {'P', {0x1e, 0x11, 0x11, 0x1e, 0x10, 0x10, 0x10}}, {'N', {0x11, 0x19, 0x15, 0x13, 0x11, 0x11, 0x11}},
    {'R', {0x1e, 0x11, 0x11, 0x1e, 0x14, 0x12, 0x11}}, {'S', {0x0f, 0x10, 0x10, 0x0e, 0x01, 0x01, 0x1e}},
    {'T', {0x1f, 0x04, 0x04, 0x04, 0x04, 0x04, 0x04}}, {'D', {0x1e, 0x11, 0x11, 0x11, 0x11, 0x11, 0x1e}},
    {'I', {0x0e, 0x04, 0x04, 0x04, 0x04, 0x04, 0x0e}}, {'M', {0x11, 0x1b, 0x15, 0x15, 0x11, 0x11, 0x11}},
    {'Z', {0x1f, 0x01, 0x02, 0x04, 0x08, 0x10, 0x1f}},
    {'.', {0x00, 0x00, 0x00, 0x00, 0x00, 0x0c, 0x0c}}, {'!', {0x04, 0x04, 0x04, 0x04, 0x04, 0x00, 0x04}},
};

static GLuint font_base;

static void make_font(void)
{
    /* Bitmaps are 8 bits wide per row (GL_UNPACK_ALIGNMENT 1), bottom row first. */
    unsigned int i;
    int r;
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    font_base = glGenLists(128);
    for (i = 0; i < sizeof font / sizeof font[0]; i++) {
        GLubyte bits[7];
        for (r = 0; r < 7; r++)
            bits[r] = (GLubyte)(font[i].rows[6 - r] << 3);
        glNewList(font_base + (GLuint)font[i].c, GL_COMPILE);
        glBitmap(8, 7, 0.0f, 0.0f, 6.0f, 0.0f, bits);
        glEndList();
    }
    {
        /* The space: an empty 1x1 bitmap that only moves on. */
        static const GLubyte blank = 0;
        glNewList(font_base + ' ', GL_COMPILE);
        glBitmap(1, 1, 0.0f, 0.0f, 6.0f, 0.0f, &blank);
        glEndList();
    }
}

static void print(const char *s)
{
    glPushAttrib(GL_LIST_BIT);
    glListBase(font_base);
    glCallLists((GLsizei)strlen(s), GL_UNSIGNED_BYTE, (const GLubyte *)s);
    glPopAttrib();
}

int main(int argc, char **argv)
{
    int i;
    lecture_open(192, 128);
    glClearColor(0.1f, 0.1f, 0.2f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    make_font();
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 192, 0, 128, -1, 1);
    glMatrixMode(GL_MODELVIEW);

    glColor3f(1, 1, 1);
    glRasterPos2i(8, 110);
    print("OPENGL 1.5 BITMAPS!");
    for (i = 0; i < 5; i++) {
        glColor3f(1.0f - 0.2f * i, 0.4f + 0.15f * i, 0.2f * i);
        glRasterPos2f(8.0f + 4 * i, 95.0f - 12 * i);
        glColor3f(0, 0, 0); /* too late: the raster colour is already latched */
        print("0123 ABDEG LNOPRST.");
    }
    /* The position turns with the modelview, the glyphs do not. */
    glPushMatrix();
    glTranslatef(150, 20, 0);
    glRotatef(60, 0, 0, 1);
    glColor3f(1, 0.6f, 0.2f);
    glRasterPos2i(30, 0);
    print("TOP");
    glPopMatrix();
    /* Zoom does not apply to bitmaps. */
    glPixelZoom(3, 3);
    glColor3f(0.3f, 1, 0.3f);
    glRasterPos2i(8, 8);
    print("ZOOMLESS 12");
    glPixelZoom(1, 1);
    /* An invalid raster position draws nothing, even after moving back in. */
    glColor3f(1, 0, 0);
    glRasterPos2i(-20, 20);
    print("NOTHING");
    return lecture_close(argc, argv, "bitmap_font");
}
