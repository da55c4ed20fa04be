/* Logs what Mesa's libGLU uploads for gluBuild1DMipmaps / gluBuild*MipmapLevels:
 * links libGLU and defines the gl* entry points it calls. */
#include <stdio.h>
#include <stdint.h>
#include <string.h>
#include <GL/gl.h>
#include <GL/glu.h>
static int unpack_align = 4;
static uint64_t fnv(const unsigned char *p, size_t n){uint64_t h=0xcbf29ce484222325ull;for(size_t i=0;i<n;i++){h^=p[i];h*=0x100000001b3ull;}return h;}
static size_t bpp(GLenum f, GLenum t){int c = f==GL_RGBA||f==GL_BGRA?4:f==GL_RGB||f==GL_BGR?3:f==GL_LUMINANCE_ALPHA?2:1;
  int s = t==GL_UNSIGNED_BYTE||t==GL_BYTE?1:t==GL_UNSIGNED_SHORT||t==GL_SHORT?2:t==GL_FLOAT||t==GL_INT||t==GL_UNSIGNED_INT?4:0;
  if(t==GL_UNSIGNED_SHORT_5_6_5||t==GL_UNSIGNED_SHORT_4_4_4_4||t==GL_UNSIGNED_SHORT_5_5_5_1) return 2;
  if(t==GL_UNSIGNED_INT_8_8_8_8||t==GL_UNSIGNED_INT_10_10_10_2) return 4;
  return (size_t)c*s;}
static size_t row(size_t w, GLenum f, GLenum t){size_t r=w*bpp(f,t); size_t a=unpack_align; return (r+a-1)/a*a;}
void glTexImage1D(GLenum tg, GLint l, GLint ifmt, GLsizei w, GLint b, GLenum f, GLenum t, const void *p){
  if (tg==GL_PROXY_TEXTURE_1D) return;
  size_t n=w*bpp(f,t); printf("1D %d %d %u %u %016llx\n", l, w, f, t, (unsigned long long)fnv(p,n));}
void glTexImage2D(GLenum tg, GLint l, GLint ifmt, GLsizei w, GLsizei h, GLint b, GLenum f, GLenum t, const void *p){
  if (tg==GL_PROXY_TEXTURE_2D) return;
  size_t r=row(w,f,t), n=w*bpp(f,t); uint64_t hh=0; for(int y=0;y<h;y++) hh = hh*31 + fnv((const unsigned char*)p+y*r, n);
  printf("2D %d %d %d %u %u %016llx\n", l, w, h, f, t, (unsigned long long)hh);}
void glGetTexLevelParameteriv(GLenum t, GLint l, GLenum p, GLint *v){*v=1;}
void glPixelStorei(GLenum p, GLint v){ if(p==GL_UNPACK_ALIGNMENT) unpack_align=v; }
void glGetIntegerv(GLenum p, GLint *v){ switch(p){case GL_UNPACK_ALIGNMENT: case GL_PACK_ALIGNMENT: *v=4; break; case GL_MAX_TEXTURE_SIZE: *v=2048; break; default: *v=0;} }
const GLubyte *glGetString(GLenum n){return (const GLubyte*)"1.4";}
int main(void){
  static unsigned char img[65536]; for(int i=0;i<65536;i++) img[i]=(unsigned char)(i*37+11);
  struct {GLenum f,t;} ft[] = {{GL_RGB,GL_UNSIGNED_BYTE},{GL_RGBA,GL_UNSIGNED_BYTE},{GL_LUMINANCE,GL_UNSIGNED_SHORT},{GL_BGRA,GL_UNSIGNED_BYTE},{GL_RGB,GL_UNSIGNED_SHORT_5_6_5},{GL_RGBA,GL_FLOAT}};
  int widths[] = {1, 5, 8, 13, 64};
  for (int k=0;k<6;k++) for (int i=0;i<5;i++){
    printf("# b1 %d %d\n", k, widths[i]);
    int r = gluBuild1DMipmaps(GL_TEXTURE_1D, GL_RGBA, widths[i], ft[k].f, ft[k].t, img);
    printf("= %d\n", r);
  }
  for (int k=0;k<6;k++){
    printf("# l1 %d\n", k);
    printf("= %d\n", gluBuild1DMipmapLevels(GL_TEXTURE_1D, GL_RGBA, 16, ft[k].f, ft[k].t, 2, 3, 5, img));
    printf("# l2 %d\n", k);
    printf("= %d\n", gluBuild2DMipmapLevels(GL_TEXTURE_2D, GL_RGBA, 16, 4, ft[k].f, ft[k].t, 1, 2, 4, img));
  }
  printf("# bad\n");
  printf("= %d\n", gluBuild1DMipmapLevels(GL_TEXTURE_1D, GL_RGBA, 12, GL_RGB, GL_UNSIGNED_BYTE, 0, 0, 0, img));
  printf("= %d\n", gluBuild1DMipmapLevels(GL_TEXTURE_1D, GL_RGBA, 16, GL_RGB, GL_UNSIGNED_BYTE, 0, 1, 5, img));
  printf("= %d\n", gluBuild2DMipmapLevels(GL_TEXTURE_2D, GL_RGBA, 16, 16, GL_RGB, GL_UNSIGNED_BYTE, 2, 1, 3, img));
  printf("= %d\n", gluBuild1DMipmaps(GL_TEXTURE_1D, GL_RGBA, 0, GL_RGB, GL_UNSIGNED_BYTE, img));
  printf("= %d\n", gluBuild1DMipmaps(GL_TEXTURE_1D, GL_RGBA, 4, GL_RGBA, GL_UNSIGNED_SHORT_5_6_5, img));
  return 0;
}
