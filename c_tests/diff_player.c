/* diff_player: plays an op script (one GL op a line) into a 64x64 OSMesa RGBA
 * buffer, prints glGetError after every op outside Begin/End, and writes the
 * image as PPM. tests/differential.rs runs it on softgl and on Mesa.
 * DIFF_STRIP_BORDER=1 uploads bordered textures without their border, as Mesa's
 * gallium drivers store them.
 * usage: diff_player SCRIPT OUT.ppm */
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define W 64
#define H 64

static GLubyte texels[64 * 64 * 4];

int main(int argc, char **argv) {
    if (argc != 3) {
        fprintf(stderr, "usage: %s SCRIPT OUT.ppm\n", argv[0]);
        return 2;
    }
    FILE *in = fopen(argv[1], "r");
    if (!in) { perror(argv[1]); return 2; }
    static GLubyte buf[W * H * 4];
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, W, H)) {
        fprintf(stderr, "no OSMesa context\n");
        return 2;
    }
    int strip = getenv("DIFF_STRIP_BORDER") != NULL;
    char line[512], op[32];
    int inside = 0, lineno = 0;
    while (fgets(line, sizeof line, in)) {
        double a[16] = {0};
        lineno++;
        if (sscanf(line, "%31s", op) != 1) continue;
        const char *rest = line + strlen(op) + (line[0] == ' ');
        {
            /* Numbers after the op: hex enums (0x...) or decimals. */
            const char *p = strstr(line, op) + strlen(op);
            for (int i = 0; i < 16; i++) {
                char *end;
                while (*p == ' ') p++;
                if (p[0] == '0' && p[1] == 'x') a[i] = (double)strtol(p, &end, 16);
                else a[i] = strtod(p, &end);
                if (end == p) break;
                p = end;
            }
        }
        (void)rest;
        GLenum e0 = (GLenum)a[0], e1 = (GLenum)a[1];
        if (!strcmp(op, "clear")) {
            glClearColor(a[0], a[1], a[2], a[3]);
            glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        } else if (!strcmp(op, "enable")) glEnable(e0);
        else if (!strcmp(op, "disable")) glDisable(e0);
        else if (!strcmp(op, "blend")) glBlendFunc(e0, e1);
        else if (!strcmp(op, "depthfunc")) glDepthFunc(e0);
        else if (!strcmp(op, "depthmask")) glDepthMask((GLboolean)a[0]);
        else if (!strcmp(op, "alphafunc")) glAlphaFunc(e0, a[1]);
        else if (!strcmp(op, "shade")) glShadeModel(e0);
        else if (!strcmp(op, "cullface")) glCullFace(e0);
        else if (!strcmp(op, "frontface")) glFrontFace(e0);
        else if (!strcmp(op, "polygonmode")) glPolygonMode(e0, e1);
        else if (!strcmp(op, "pointsize")) glPointSize(a[0]);
        else if (!strcmp(op, "linewidth")) glLineWidth(a[0]);
        else if (!strcmp(op, "color")) glColor4d(a[0], a[1], a[2], a[3]);
        else if (!strcmp(op, "texcoord")) glTexCoord2d(a[0], a[1]);
        else if (!strcmp(op, "vertex")) glVertex3d(a[0], a[1], a[2]);
        else if (!strcmp(op, "begin")) { glBegin(e0); inside = 1; }
        else if (!strcmp(op, "end")) { glEnd(); inside = 0; }
        else if (!strcmp(op, "matrixmode")) glMatrixMode(e0);
        else if (!strcmp(op, "identity")) glLoadIdentity();
        else if (!strcmp(op, "ortho")) glOrtho(a[0], a[1], a[2], a[3], a[4], a[5]);
        else if (!strcmp(op, "frustum")) glFrustum(a[0], a[1], a[2], a[3], a[4], a[5]);
        else if (!strcmp(op, "rotate")) glRotated(a[0], a[1], a[2], a[3]);
        else if (!strcmp(op, "translate")) glTranslated(a[0], a[1], a[2]);
        else if (!strcmp(op, "scale")) glScaled(a[0], a[1], a[2]);
        else if (!strcmp(op, "push")) glPushMatrix();
        else if (!strcmp(op, "pop")) glPopMatrix();
        else if (!strcmp(op, "texture")) {
            /* texture W H MIN MAG WRAP ENV SEED: a two-colour checker of 4x4 cells
             * from SEED, with mipmaps when MIN asks for them. */
            int w = (int)a[0], h = (int)a[1], seed = (int)a[6];
            if (w < 1 || w > 64 || h < 1 || h > 64) w = h = 8;
            int level = 0;
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, (GLint)a[2]);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, (GLint)a[3]);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, (GLint)a[4]);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, (GLint)a[4]);
            glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, (GLint)a[5]);
            for (;;) {
                for (int y = 0; y < h; y++)
                    for (int x = 0; x < w; x++) {
                        GLubyte *t = texels + 4 * (y * w + x);
                        int odd = ((x >> 2) ^ (y >> 2) ^ level) & 1;
                        t[0] = odd ? (seed * 37) & 255 : 255 - ((seed * 11) & 255);
                        t[1] = odd ? (seed * 91) & 255 : (level * 60) & 255;
                        t[2] = odd ? 40 : (seed * 53) & 255;
                        t[3] = odd ? 255 : 128;
                    }
                glTexImage2D(GL_TEXTURE_2D, level, GL_RGBA, w, h, 0, GL_RGBA,
                             GL_UNSIGNED_BYTE, texels);
                if (w == 1 && h == 1) break;
                w = w > 1 ? w / 2 : 1;
                h = h > 1 ? h / 2 : 1;
                level++;
            }
        } else if (!strcmp(op, "texborder")) {
            /* texborder W H MIN MAG WRAP ENV SEED R G B A: like texture, but every
             * level has a one-texel border (images of W+2 x H+2) of its own colour,
             * and the texture a border colour R G B A. With DIFF_STRIP_BORDER set
             * in the environment the border texels are left out. */
            int w = (int)a[0], h = (int)a[1], seed = (int)a[6];
            if (w < 1 || w > 32 || h < 1 || h > 32) w = h = 8;
            int level = 0;
            GLfloat bc[4] = {a[7], a[8], a[9], a[10]};
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, (GLint)a[2]);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, (GLint)a[3]);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, (GLint)a[4]);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, (GLint)a[4]);
            glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, bc);
            glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, (GLint)a[5]);
            for (;;) {
                int bw = w + 2, bh = h + 2;
                for (int y = 0; y < bh; y++)
                    for (int x = 0; x < bw; x++) {
                        GLubyte *t = texels + 4 * (y * bw + x);
                        int edge = x == 0 || y == 0 || x == bw - 1 || y == bh - 1;
                        int odd = (((x - 1) >> 1) ^ ((y - 1) >> 1) ^ level) & 1;
                        t[0] = edge ? (seed * 29 + 100) & 255 : odd ? (seed * 37) & 255 : 230;
                        t[1] = edge ? 255 - ((seed * 13) & 255) : odd ? 60 : (level * 60) & 255;
                        t[2] = edge ? 0 : odd ? 200 : (seed * 53) & 255;
                        t[3] = edge ? 200 : 255;
                    }
                if (strip) {
                    /* What Mesa's gallium drivers do (StripTextureBorder): the
                     * inner image, no border. */
                    glPixelStorei(GL_UNPACK_ROW_LENGTH, bw);
                    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 1);
                    glPixelStorei(GL_UNPACK_SKIP_ROWS, 1);
                    glTexImage2D(GL_TEXTURE_2D, level, GL_RGBA, w, h, 0, GL_RGBA,
                                 GL_UNSIGNED_BYTE, texels);
                    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
                    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
                    glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
                } else {
                    glTexImage2D(GL_TEXTURE_2D, level, GL_RGBA, bw, bh, 1, GL_RGBA,
                                 GL_UNSIGNED_BYTE, texels);
                }
                if (w == 1 && h == 1) break;
                w = w > 1 ? w / 2 : 1;
                h = h > 1 ? h / 2 : 1;
                level++;
            }
        } else if (!strcmp(op, "fog")) {
            GLfloat c[4] = {a[4], a[5], a[6], a[7]};
            glFogi(GL_FOG_MODE, (GLint)a[0]);
            glFogf(GL_FOG_DENSITY, a[1]);
            glFogf(GL_FOG_START, a[2]);
            glFogf(GL_FOG_END, a[3]);
            glFogfv(GL_FOG_COLOR, c);
        } else {
            fprintf(stderr, "line %d: unknown op %s\n", lineno, op);
            return 2;
        }
        if (!inside) printf("%d %s 0x%04x\n", lineno, op, glGetError());
    }
    glFinish();
    FILE *out = fopen(argv[2], "wb");
    if (!out) { perror(argv[2]); return 2; }
    fprintf(out, "P6\n%d %d\n255\n", W, H);
    for (int y = H - 1; y >= 0; y--)
        for (int x = 0; x < W; x++) fwrite(buf + 4 * (y * W + x), 1, 3, out);
    fclose(out);
    OSMesaDestroyContext(ctx);
    return 0;
}
