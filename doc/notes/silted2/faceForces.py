#!/usr/bin/python3
"""Horizontal force balance of the silted bed behind the gate at one written
time: for the bed particles (alpha^s > 0.3) within L of the gate (x in
[XG - L, XG]), the sums over the block of
  Fp  = -sum V dp/dx       the water (pore) pressure gradient on the mixture
  FPs = -sum V dP^s/dx     the contact-pressure gradient
  W'  = sum alpha^s (rho^s - rho^f) g V   the block's submerged weight
  mu_s W'                  the largest base friction at mus 0.4663
  M du/dt-ish: the block's horizontal momentum sum (alpha^s rho^s u^s_x +
  (1 - alpha^s) rho^f u^f_x) V
per metre of flume width.  Gradients: SPH (cubic spline, h = 1.2 dp, 2D),
difference form sum_b V_b (f_b - f_a) gradW corrected to first order
(inverse of sum_b V_b gradW (x_b - x_a)), over the fluid particles (no
walls: the floor row is one-sided, which the correction handles).
Also the pressure p at the block's back (x in XG - L +- dp/2) and at the
face, against the hydrostatic pressure of the initial reservoir.

Usage: faceForces.py CASE TIME [DP] [XG]"""
import os, sys
import numpy as np
from scipy.spatial import cKDTree
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "bin"))
import sphParticleSeries  # noqa: E402

case, t = sys.argv[1], float(sys.argv[2])
dp = float(sys.argv[3]) if len(sys.argv) > 3 else 0.0125
xg = float(sys.argv[4]) if len(sys.argv) > 4 else 1.52
h = 1.2*dp
rhoS, g, mus = 2500.0, 9.81, 0.4663
path = min(sphParticleSeries.entries(case), key=lambda e: abs(e[0] - t))[1]
x, d = sphParticleSeries.read(path)
x = x[:, :2]
a, p, Ps, rhoF = d["alpha.sediment"], d["p"], d["p.sediment"], d["rho"]
V = d["mass"]/1000.0
us, uf = d["U.sediment"][:, 0], d["U.water"][:, 0]
tree = cKDTree(x)


def gradW(r):
    """dW/dr / r of the 2D cubic spline (support 2h)."""
    q = r/h
    s = 10.0/(7*np.pi*h*h)
    dw = np.where(q < 1, s*(-3*q + 2.25*q*q), np.where(q < 2, -0.75*s*(2 - q)**2, 0.0))/h
    return np.where(r > 1e-12, dw/np.maximum(r, 1e-12), 0.0)


def grad(f, i):
    nb = np.array(tree.query_ball_point(x[i], 2*h))
    nb = nb[nb != i]
    rab = x[i] - x[nb]
    F = gradW(np.hypot(rab[:, 0], rab[:, 1]))
    gw = (V[nb]*F)[:, None]*rab          # V_b gradW_ab
    L = -(gw[:, :, None]*rab[:, None, :]).sum(0)
    G = (gw*(f[nb] - f[i])[:, None]).sum(0)
    if np.linalg.det(L) > 0.1:
        G = np.linalg.solve(L.T, G)
    return G


print("# t = %g s (%s)" % (t, os.path.basename(path)))
print("# L[m] n Fp[N/m] FPs[N/m] W'[N/m] mus*W'[N/m] momentum[kg/s] mean_us_x[m/s]")
for L in (0.05, 0.10, 0.20, 0.30, 0.50):
    blk = np.where((x[:, 0] > xg - L) & (x[:, 0] < xg) & (a > 0.3))[0]
    Fp = -sum(V[i]*grad(p, i)[0] for i in blk)
    FPs = -sum(V[i]*grad(Ps, i)[0] for i in blk)
    W = np.sum(a[blk]*(rhoS - rhoF[blk])*g*V[blk])
    M = np.sum((a*rhoS*us + (1 - a)*rhoF*uf)[blk]*V[blk])
    print("%.2f %4d %8.2f %8.2f %8.2f %8.2f %8.3f %+.4f" % (L, len(blk), Fp, FPs, W, mus*W, M, np.mean(us[blk])))
# pressures in the bed's lower half (y < 0.06 m) against the initial hydrostatic
for xs in (xg - 0.5, xg - 0.3, xg - 0.2, xg - 0.1, xg - 0.05, xg - dp/2):
    sel = (abs(x[:, 0] - xs) < dp/2) & (x[:, 1] < 0.06) & (a > 0.3)
    if sel.any():
        ph = 1000*g*(0.30 - x[sel, 1])
        print("# x=%.3f: p %7.1f Pa, hydrostatic(0.30 m) %7.1f, P^s %6.1f, alpha %.4f, us_x %+.4f" % (
            xs, p[sel].mean(), ph.mean(), Ps[sel].mean(), a[sel].mean(), us[sel].mean()))
