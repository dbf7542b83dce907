#!/usr/bin/python3
"""lattice.py: the Couette test's expected factors (doc/notes/crest.md 2.1): the
stress of the pairs across a plane of a square lattice (dp 4 mm, cubic spline,
h 1.2 dp, eta^2 0.01 h^2) in a uniform shear u = (y, 0): Morris's form over
rho nu (0.981) and the artificial viscosity's (alpha 0.05, c0 10) over rho nu
(118.5), i.e. 0.40 of alpha h c0/8."""
import numpy as np
dp=0.004; h=1.2*dp; eta2=0.01*h*h; norm=10/(7*np.pi*h*h); rho=1000.; nu=1e-6; g=1.0; c0=10.; al=0.05
def F(r):
    q=r/h; dw=np.where(q<1,-3*q+2.25*q*q,np.where(q<2,-0.75*(2-q)**2,0)); return norm*dw/(h*r)
m=rho*dp*dp
# a: rows below plane y=0 at y=-(j+0.5)dp, x=0 ; b: rows above at y=(k+0.5)dp, x = i dp
tauM=0; tauA=0
for j in range(4):
  ya=-(j+0.5)*dp
  for k in range(4):
    yb=(k+0.5)*dp
    for i in range(-5,6):
      rx=0-i*dp; ry=ya-yb; r2=rx*rx+ry*ry; r=np.sqrt(r2)
      if r>=2*h: continue
      Fr=F(r)
      uab=g*(ya-yb)  # x comp
      # Morris accel on a (x): mB 4 nu r2 F uab/((2rho)(r2+eta2))
      tauM+= m*m*4*nu*r2*Fr*uab/(2*rho*(r2+eta2))/dp   # per column length dp
      ur=uab*rx
      if ur<0:
        Pi=-al*c0*h*ur/(r2+eta2)/rho
        tauA+= -m*m*Pi*Fr*rx/dp
print("Morris factor", tauM/(rho*nu*g), "artificial/(rho nu g)", tauA/(rho*nu*g), "nu_art_eff/(alpha h c0/8)", tauA/rho/g/(al*h*c0/8))
