/* Logs the GL calls Mesa's GLU makes: links libGLU, defines the gl* it calls. */
#include <stdio.h>
#include <stdint.h>
#include <string.h>
#include <GL/gl.h>
#include <GL/glu.h>
static unsigned fb(float f){unsigned u;memcpy(&u,&f,4);return u;}
void glBegin(GLenum m){printf("B %u\n",m);}
void glEnd(void){printf("E\n");}
void glVertex3f(GLfloat x,GLfloat y,GLfloat z){printf("V %08x %08x %08x\n",fb(x),fb(y),fb(z));}
void glNormal3f(GLfloat x,GLfloat y,GLfloat z){printf("N %08x %08x %08x\n",fb(x),fb(y),fb(z));}
void glTexCoord2f(GLfloat x,GLfloat y){printf("T %08x %08x\n",fb(x),fb(y));}
void glNormal3fv(const GLfloat*v){glNormal3f(v[0],v[1],v[2]);}
void glVertex3fv(const GLfloat*v){glVertex3f(v[0],v[1],v[2]);}
void glVertex2f(GLfloat x,GLfloat y){printf("V2 %08x %08x\n",fb(x),fb(y));}
void glPolygonMode(GLenum a,GLenum b){}
static const char*names[]={"sphere","cylinder","disk","partial"};
int main(void){
  GLenum styles[]={GLU_FILL,GLU_LINE,GLU_SILHOUETTE,GLU_POINT};
  GLenum norms[]={GLU_NONE,GLU_FLAT,GLU_SMOOTH};
  GLenum ors[]={GLU_OUTSIDE,GLU_INSIDE};
  for(int s=0;s<4;s++)for(int n=0;n<3;n++)for(int o=0;o<2;o++)for(int t=0;t<2;t++){
    GLUquadric*q=gluNewQuadric();
    gluQuadricDrawStyle(q,styles[s]);gluQuadricNormals(q,norms[n]);
    gluQuadricOrientation(q,ors[o]);gluQuadricTexture(q,t);
    printf("# sphere %d %d %d %d\n",s,n,o,t); gluSphere(q,1.5,7,5);
    printf("# cylinder %d %d %d %d\n",s,n,o,t); gluCylinder(q,1.0,0.4,2.0,6,3);
    printf("# cone %d %d %d %d\n",s,n,o,t); gluCylinder(q,1.0,0.0,2.0,5,2);
    printf("# disk %d %d %d %d\n",s,n,o,t); gluDisk(q,0.3,1.2,6,2);
    printf("# disk0 %d %d %d %d\n",s,n,o,t); gluDisk(q,0.0,1.2,5,3);
    printf("# partial %d %d %d %d\n",s,n,o,t); gluPartialDisk(q,0.5,1.0,5,2,30.0,100.0);
    printf("# partialfull %d %d %d %d\n",s,n,o,t); gluPartialDisk(q,0.0,1.0,4,2,10.0,360.0);
    printf("# partialneg %d %d %d %d\n",s,n,o,t); gluPartialDisk(q,0.2,1.0,4,1,45.0,-400.0);
    gluDeleteQuadric(q);
  }
  return 0;
}
