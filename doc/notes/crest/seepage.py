#!/usr/bin/python3
"""seepage.py CASE dp [t0] [t1]: the water pressure gradient in the wetted
crest (doc/notes/crest.md).  For the saturated skeleton particles (alpha^s
>= 0.5, wetting 1) within +-win of the crest's x, the SPH gradient
G_a from sum_b V_b (p_b - p_a) grad_a W_ab over the fluid neighbours,
kernel-corrected (exact for a linear p; walls left out, none near the
crest; CREST_SATONLY=1: saturated neighbours only), its x component minus the
hydrostatic rho g_x (the 2 % slope: g_x = 0.196 m/s^2), i.e. the seepage
gradient that pushes the grains downstream, and that force per unit bed
area over the top two particle rows, 2 dp (-dp/dx - ... ) [Pa], beside the top
layer's frictional strength mus alpha^s (rho_s - rho) |g| dp/2 at half a
particle depth."""
import os, sys
import numpy as np
from scipy.spatial import cKDTree
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)),
                                "..", "..", "..", "bin"))
import sphParticleSeries as ps
case = sys.argv[1]; dp = float(sys.argv[2])
t0 = float(sys.argv[3]) if len(sys.argv) > 3 else 1.0
t1 = float(sys.argv[4]) if len(sys.argv) > 4 else 3.0
win = float(os.environ.get("CREST_WINDOW", "0.05"))
# CREST_SATONLY=1: the saturated neighbours only (water and wetted sand),
# without the held-water pressure of the unsaturated ones
satOnly = os.environ.get("CREST_SATONLY", "0") == "1"
h = 1.2*dp; norm = 10/(7*np.pi*h*h); gx = 0.196161; rho = 1000.0
def F(r):
    q = r/h
    dw = np.where(q < 1, -3*q + 2.25*q*q, -0.75*(2 - q)**2)
    return norm*dw/(h*r)
strength = 0.4663*0.55*1500*9.81*dp/2
print("# top-layer strength mus alpha (rho_s - rho) g dp/2 = %.1f Pa" % strength)
print("# t crest n | -dp/dx + rho g_x [Pa/m] (mean, top rows) | force over 2 dp [Pa]")
out = []
for t, f in ps.entries(case):
    if t < t0 - 1e-9 or t > t1 + 1e-9: continue
    x, a = ps.read(f)
    X = x[:, :2]; al = a["alpha.sediment"]; p = a["p"]; V = a["mass"]/a["rho"]
    bed = al >= 0.3
    inDam = bed & (X[:, 0] > 0.3) & (X[:, 0] < 0.7)
    k = np.argmax(np.where(inDam, X[:, 1], -1)); xc = X[k, 0]
    sat = (al >= 0.5) & (a["wetting.sediment"] >= 1) & (np.abs(X[:, 0] - xc) <= win)
    if not sat.any(): continue
    tree = cKDTree(X)
    wt = cKDTree(X[~bed]); d, _ = wt.query(X[sat])
    top = d < 2.5*dp        # the top two rows under the water
    idx = np.where(sat)[0][top]
    if not len(idx): continue
    wet = a["wetting.sediment"] >= 1
    Gx = []
    for i in idx:
        nb = [j for j in tree.query_ball_point(X[i], 2*h)
              if j != i and (wet[j] or not satOnly)]
        r = X[i] - X[nb]; rn = np.sqrt((r**2).sum(1))
        w = V[nb]*F(rn)
        # kernel-corrected gradient: exact for a linear p whatever the
        # neighbours (A = sum V F r r^T, -I for a full support)
        A = (w[:, None, None]*r[:, :, None]*r[:, None, :]).sum(0)
        g = ((w*(p[nb] - p[i]))[:, None]*r).sum(0)
        Gx.append(-np.linalg.solve(A, g)[0])
    Gx = np.array(Gx)
    drive = -Gx + rho*gx            # per unit volume, downstream positive
    out.append((t, drive.mean()))
    print("%.1f %.4f %2d | %8.0f | %6.1f" % (t, X[k, 1], len(idx), drive.mean(), drive.mean()*2*dp))
o = np.array(out)
print("# mean %.1f-%.1f s: %.0f Pa/m, over 2 dp %.1f Pa" % (t0, t1, o[:, 1].mean(), o[:, 1].mean()*2*dp))
