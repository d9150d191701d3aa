import numpy as np
R=100.0; L=R*np.pi/4; E=1e7; G=E/2
EA=E; GA=G; GJ=G/6; EI=E/12
P=np.array([0,0,600.0])
def skew(v): return np.array([[0,-v[2],v[1]],[v[2],0,-v[0]],[-v[1],v[0],0]])
k=np.array([0,0,-1/R])
def expm(w):
    th=np.linalg.norm(w)
    if th<1e-14: return np.eye(3)+skew(w)
    K=skew(w/th); return np.eye(3)+np.sin(th)*K+(1-np.cos(th))*K@K
def integrate(xL,n=4000):
    h=L/n; x=np.zeros(3); T=np.eye(3)
    def rhs(x,T):
        Fa=P; Ma=np.cross(xL-x,P)
        FB=T.T@Fa; MB=T.T@Ma
        g=np.array([FB[0]/EA,FB[1]/GA,FB[2]/GA]); kap=np.array([MB[0]/GJ,MB[1]/EI,MB[2]/EI])
        return T@(np.array([1,0,0])+g), k+kap
    for i in range(n):
        # RK4 with Lie-group style (Crouch-Grossman like midpoint): use RK4 on x and exp for T (2nd order ok, but use small h)
        dx1,K1=rhs(x,T)
        Tm=T@expm(K1*h/2); xm=x+dx1*h/2
        dx2,K2=rhs(xm,Tm)
        Tm2=T@expm(K2*h/2); xm2=x+dx2*h/2
        dx3,K3=rhs(xm2,Tm2)
        Te=T@expm(K3*h); xe=x+dx3*h
        dx4,K4=rhs(xe,Te)
        x=x+h*(dx1+2*dx2+2*dx3+dx4)/6
        T=T@expm(h*(K1+2*K2+2*K3+K4)/6)
    return x
x0L=np.array([R*np.sin(np.pi/4),-R*(1-np.cos(np.pi/4)),0])
for n in [1000,2000]:
  xL=x0L.copy()
  for it in range(60):
    xn=integrate(xL,n)
    if np.linalg.norm(xn-xL)<1e-10: break
    xL=0.5*xL+0.5*xn
  print(n,it,xn-x0L)
