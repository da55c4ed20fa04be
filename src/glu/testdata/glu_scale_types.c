/* Runs Mesa's libGLU gluScaleImage for every GLU 1.3 type without a context: links
 * libGLU and defines the one GL call it makes (glGetIntegerv, the pixel store). */
#include <stdio.h>
#include <stdint.h>
#include <string.h>
#include <GL/gl.h>
#include <GL/glu.h>
void glGetIntegerv(GLenum p, GLint *v){ *v = (p==GL_PACK_ALIGNMENT||p==GL_UNPACK_ALIGNMENT) ? 4 : 0; }
static uint64_t fnv(const unsigned char *p, size_t n){uint64_t h=0xcbf29ce484222325ull;for(size_t i=0;i<n;i++){h^=p[i];h*=0x100000001b3ull;}return h;}
int main(void){
  static unsigned char in[8192], out[8192];
  GLenum types[] = {GL_UNSIGNED_BYTE, GL_BYTE, GL_UNSIGNED_SHORT, GL_SHORT, GL_UNSIGNED_INT, GL_INT, GL_FLOAT,
    GL_UNSIGNED_BYTE_3_3_2, GL_UNSIGNED_BYTE_2_3_3_REV, GL_UNSIGNED_SHORT_5_6_5, GL_UNSIGNED_SHORT_5_6_5_REV,
    GL_UNSIGNED_SHORT_4_4_4_4, GL_UNSIGNED_SHORT_4_4_4_4_REV, GL_UNSIGNED_SHORT_5_5_5_1, GL_UNSIGNED_SHORT_1_5_5_5_REV,
    GL_UNSIGNED_INT_8_8_8_8, GL_UNSIGNED_INT_8_8_8_8_REV, GL_UNSIGNED_INT_10_10_10_2, GL_UNSIGNED_INT_2_10_10_10_REV};
  GLenum formats[] = {GL_RGB, GL_BGR, GL_RGBA, GL_BGRA, GL_LUMINANCE_ALPHA, GL_ALPHA};
  for (int i=0;i<8192;i++) in[i]=(unsigned char)(i*37+11);
  /* Floats: values in [0, 1] so the conversions are defined. */
  for (int ti=0; ti<19; ti++) for (int fi=0; fi<6; fi++) {
    GLenum t = types[ti], f = formats[fi];
    if (t == GL_FLOAT) for (int i=0;i<2048;i++){ float v=(float)((i*37+11)%256)/255.0f; memcpy(in+4*i,&v,4);} 
    else for (int i=0;i<8192;i++) in[i]=(unsigned char)(i*37+11);
    memset(out, 0xEE, sizeof out);
    int r = gluScaleImage(f, 5, 3, t, in, 3, 4, t, out);
    printf("%u %u %d %016llx\n", f, t, r, (unsigned long long)fnv(out, 512));
  }
  return 0;
}
