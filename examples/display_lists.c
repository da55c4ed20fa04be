/*
 * display_lists.c -- display lists the way old programs use them.
 *
 *   - a "font": ten lists, one per digit, drawn from rectangles; each list moves the
 *     pen on by itself, so glListBase + glCallLists draws a string of digits,
 *   - lists that call lists: a row of digits, and a block of rows built from it,
 *   - a texture image compiled into a list: the pixel-store modes in force when the
 *     list is compiled are the ones used, whatever they are when it is called,
 *   - GL_COMPILE_AND_EXECUTE, glPushAttrib/glPopAttrib and matrices inside lists,
 *   - a list deleted and then called (nothing happens), and redefining a list that
 *     another list calls (the caller sees the new contents).
 */
#include "lecture.h"

/* Seven-segment digits: bit i lights segment i (a b c d e f g). */
static const unsigned char segments[10] = {
    0x3f, 0x06, 0x5b, 0x4f, 0x66, 0x6d, 0x7d, 0x07, 0x7f, 0x6f,
};

static void segment(int s)
{
    switch (s) {
    case 0: glRectf(1, 12, 7, 13); break; /* a: top */
    case 1: glRectf(6, 7, 7, 13); break;  /* b: top right */
    case 2: glRectf(6, 1, 7, 7); break;   /* c: bottom right */
    case 3: glRectf(1, 1, 7, 2); break;   /* d: bottom */
    case 4: glRectf(1, 1, 2, 7); break;   /* e: bottom left */
    case 5: glRectf(1, 7, 2, 13); break;  /* f: top left */
    case 6: glRectf(1, 6.5f, 7, 7.5f); break; /* g: middle */
    }
}

int main(int argc, char **argv)
{
    static unsigned char picture[32 * 32 * 3];
    static unsigned char padded[40 * 36 * 3]; /* the picture inside a bigger image */
    GLuint font, row, block, texlist, tex, colour;
    int d, y;

    lecture_open(256, 256);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluOrtho2D(0, 256, 0, 256);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClearColor(0.1f, 0.1f, 0.15f, 1);
    glClear(GL_COLOR_BUFFER_BIT);

    /* The font: list font+'0'+d draws digit d and advances the pen 9 units. */
    font = glGenLists(128);
    for (d = 0; d < 10; d++) {
        int s;
        glNewList(font + '0' + d, GL_COMPILE);
        for (s = 0; s < 7; s++)
            if (segments[d] & (1 << s))
                segment(s);
        glTranslatef(9, 0, 0);
        glEndList();
    }

    /* A row of digits, each in its own colour, drawn through the font. */
    row = glGenLists(2);
    block = row + 1;
    glNewList(row, GL_COMPILE);
    glPushMatrix();
    glColor3f(1, 0.8f, 0.2f);
    glListBase(font);
    glCallLists(10, GL_UNSIGNED_BYTE, "0123456789");
    glPopMatrix();
    glEndList();

    /* A block: the row four times, each lower and in another colour (the colour
     * command in the row list wins for the digits, so the block sets a scale). */
    glNewList(block, GL_COMPILE);
    glPushMatrix();
    for (y = 0; y < 4; y++) {
        glPushMatrix();
        glTranslatef(0, -18.0f * y, 0);
        glScalef(1 + 0.25f * y, 1, 1);
        glCallList(row);
        glPopMatrix();
    }
    glPopMatrix();
    glEndList();

    glPushMatrix();
    glTranslatef(8, 230, 0);
    glCallList(block);
    glPopMatrix();

    /* Compile and execute: the string drawn now, and again from the list. */
    colour = glGenLists(1);
    glPushMatrix();
    glTranslatef(8, 140, 0);
    glNewList(colour, GL_COMPILE_AND_EXECUTE);
    glPushAttrib(GL_CURRENT_BIT);
    glColor3f(0.3f, 0.9f, 1.0f);
    glListBase(font);
    glCallLists(4, GL_UNSIGNED_BYTE, "2024");
    glPopAttrib();
    glEndList();
    glPopMatrix();
    glPushMatrix();
    glTranslatef(8, 120, 0);
    glCallList(colour);
    glPopMatrix();

    /* A texture compiled into a list with ROW_LENGTH and SKIP modes. */
    make_test_picture(picture, 32, 32);
    memset(padded, 0, sizeof padded);
    for (y = 0; y < 32; y++)
        memcpy(padded + ((size_t)(y + 3) * 40 + 5) * 3, picture + (size_t)y * 32 * 3, 32 * 3);
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    texlist = glGenLists(1);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 40);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 3);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 5);
    glNewList(texlist, GL_COMPILE);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 32, 32, 0, GL_RGB, GL_UNSIGNED_BYTE, padded);
    glEndList();
    /* Other modes now: the list must not use them. */
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glCallList(texlist);
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glBegin(GL_QUADS);
    glTexCoord2f(0, 0); glVertex2f(140, 8);
    glTexCoord2f(1, 0); glVertex2f(236, 8);
    glTexCoord2f(1, 1); glVertex2f(236, 104);
    glTexCoord2f(0, 1); glVertex2f(140, 104);
    glEnd();
    glDisable(GL_TEXTURE_2D);

    /* Redefine digit 8 as a plain block: the block list shows the new glyph. */
    glNewList(font + '8', GL_COMPILE);
    glRectf(1, 1, 7, 13);
    glTranslatef(9, 0, 0);
    glEndList();
    glPushMatrix();
    glTranslatef(8, 90, 0);
    glCallList(row);
    glPopMatrix();

    /* A deleted list draws nothing; calling a name that was never a list neither. */
    glDeleteLists(colour, 1);
    glPushMatrix();
    glTranslatef(8, 60, 0);
    glCallList(colour);
    glCallList(font + 'z');
    glPopMatrix();
    if (glIsList(colour))
        glClearColor(1, 0, 0, 1); /* would show as a wrong frame below */

    /* Digits with a 3-byte list index: offsets big-endian, added to the base. */
    {
        unsigned char idx[6] = {0, 0, '4', 0, 0, '2'};
        glPushMatrix();
        glTranslatef(8, 30, 0);
        glColor3f(0.6f, 1, 0.4f);
        glListBase(font);
        glCallLists(2, GL_3_BYTES, idx);
        glPopMatrix();
    }

    return lecture_close(argc, argv, "display_lists");
}
