#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glu.h>
#include <stdio.h>
#include <stdlib.h>
static void pattern(unsigned char *p, int n) { for (int i = 0; i < n; i++) p[i] = (unsigned char)((i * 37 + 11) % 256); }
static void dump(const char *name, const unsigned char *p, int n) {
  printf("%s: ", name); for (int i = 0; i < n; i++) printf("%d,", p[i]); printf("\n");
}
static void scale(const char *name, GLenum fmt, int comps, int wi, int hi, int wo, int ho) {
  unsigned char in[4096], out[4096];
  pattern(in, sizeof in);
  for (int i = 0; i < 4096; i++) out[i] = 0xEE;
  int r = gluScaleImage(fmt, wi, hi, GL_UNSIGNED_BYTE, in, wo, ho, GL_UNSIGNED_BYTE, out);
  int row = wo * comps; int padded = (row + 3) / 4 * 4;
  printf("# %s ret %d\n", name, r);
  dump(name, out, padded * (ho - 1) + row);
}
static void mip(const char *name, GLenum fmt, int comps, int w, int h) {
  unsigned char in[8192];
  pattern(in, sizeof in);
  GLuint t; glGenTextures(1, &t); glBindTexture(GL_TEXTURE_2D, t);
  int r = gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGBA, w, h, fmt, GL_UNSIGNED_BYTE, in);
  printf("# %s ret %d err %x\n", name, r, glGetError());
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  for (int l = 0; l < 16; l++) {
    GLint lw, lh; glGetTexLevelParameteriv(GL_TEXTURE_2D, l, GL_TEXTURE_WIDTH, &lw);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, l, GL_TEXTURE_HEIGHT, &lh);
    if (lw == 0) break;
    unsigned char out[65536];
    glGetTexImage(GL_TEXTURE_2D, l, GL_RGBA, GL_UNSIGNED_BYTE, out);
    char nm[64]; sprintf(nm, "%s_L%d_%dx%d", name, l, lw, lh);
    dump(nm, out, lw * lh * 4);
  }
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
}
int main() {
  OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
  static unsigned char buf[64*64*4];
  OSMesaMakeCurrent(c, buf, GL_UNSIGNED_BYTE, 64, 64);
  scale("s_rgb_5x3_8x4", GL_RGB, 3, 5, 3, 8, 4);
  scale("s_rgb_7x5_3x2", GL_RGB, 3, 7, 5, 3, 2);
  scale("s_rgba_4x4_2x2", GL_RGBA, 4, 4, 4, 2, 2);
  scale("s_la_3x3_5x2", GL_LUMINANCE_ALPHA, 2, 3, 3, 5, 2);
  scale("s_l_9x1_4x3", GL_LUMINANCE, 1, 9, 1, 4, 3);
  mip("m_rgba_5x3", GL_RGBA, 4, 5, 3);
  mip("m_rgba_8x2", GL_RGBA, 4, 8, 2);
  mip("m_rgb_6x6", GL_RGB, 3, 6, 6);
  mip("m_rgba_3x7", GL_RGBA, 4, 3, 7);
  mip("m_l_13x10", GL_LUMINANCE, 1, 13, 10);
  printf("# err strings: [%s] [%s] [%s]\n", gluErrorString(GLU_INVALID_ENUM), gluErrorString(GL_OUT_OF_MEMORY), gluErrorString(100151));
  printf("# version [%s] ext [%s]\n", gluGetString(GLU_VERSION), gluGetString(GLU_EXTENSIONS));
  return 0;
}
