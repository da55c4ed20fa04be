#include <stdio.h>
#include <string.h>
static unsigned long long B(double d){unsigned long long u;memcpy(&u,&d,8);return u;}
#include <GL/glu.h>
int main(void){
  double model[16]={0.9,0.1,-0.3,0, -0.2,1.1,0.25,0, 0.35,-0.15,0.8,0, 1.5,-2.25,-7.0,1};
  double proj[16]={1.2,0,0,0, 0,1.6,0,0, 0.1,-0.05,-1.02,-1, 0,0,-0.202,0};
  int vp[4]={10,20,300,200};
  double pts[4][3]={{0,0,0},{1,2,3},{-0.5,0.25,1.5},{3.3,-1.1,0.7}};
  for(int i=0;i<4;i++){double x,y,z;int r=gluProject(pts[i][0],pts[i][1],pts[i][2],model,proj,vp,&x,&y,&z);
    printf("P %d %016llx %016llx %016llx\n",r,B(x),B(y),B(z));}
  double wins[3][3]={{100,120,0.5},{10,20,0},{299.5,0.25,0.999}};
  for(int i=0;i<3;i++){double x,y,z,w;int r=gluUnProject(wins[i][0],wins[i][1],wins[i][2],model,proj,vp,&x,&y,&z);
    printf("U %d %016llx %016llx %016llx\n",r,B(x),B(y),B(z));
    r=gluUnProject4(wins[i][0],wins[i][1],wins[i][2],0.75,model,proj,vp,0.1,0.9,&x,&y,&z,&w);
    printf("U4 %d %016llx %016llx %016llx %016llx\n",r,B(x),B(y),B(z),B(w));}
  double sing[16]={0};double x=7,y=7,z=7;
  printf("S %d\n",gluUnProject(1,2,3,sing,proj,vp,&x,&y,&z));
  return 0;
}
