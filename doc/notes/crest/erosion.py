#!/usr/bin/python3
"""erosion.py CASE [t0] [t1]: how the crest loses sediment between written
times (doc/notes/crest.md).  The particles move with the water (u^f); the
sediment moves relative to them by the conservative pairwise flux
(u^s - u^f).  For the bed particles (alpha^s >= 0.3) within +-win of the
crest's x at t, tracked by id to the next written time t':
  dS_flux  = sum (alpha^s V)(t') - (alpha^s V)(t) over the same particles:
             sediment the pairwise flux took out of (or into) them
  S_out    = alpha^s V of those that left the window or fell below 0.3 at t'
             by their own motion (with the water velocity)
and the mean along-bed u^f, u^s and the slip u^f - u^s of the window's top
bed particles (those with a water neighbour within 1.5 dp); volumes per
unit depth [m^2], rates per second."""
import os, sys
import numpy as np
from scipy.spatial import cKDTree
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)),
                                "..", "..", "..", "bin"))
import sphParticleSeries as ps
case = sys.argv[1]
t0 = float(sys.argv[2]) if len(sys.argv) > 2 else 1.0
t1 = float(sys.argv[3]) if len(sys.argv) > 3 else 3.0
win = float(os.environ.get("CREST_WINDOW", "0.05"))
E = [e for e in ps.entries(case) if t0 - 1e-9 <= e[0] <= t1 + 1e-9]
print("# t crest | S_win [mm2] dS_flux/dt dS_motion/dt [mm2/s] | top: n ux_f ux_s slip_x slip_y alpha Ps")
tot = np.zeros(3); n = 0
for (t, f), (tn, fn) in zip(E[:-1], E[1:]):
    x, a = ps.read(f); xn, an = ps.read(fn)
    X = x[:, :2]; al = a["alpha.sediment"]; V = a["mass"]/a["rho"]
    bed = al >= 0.3
    inDam = bed & (X[:, 0] > 0.3) & (X[:, 0] < 0.7)
    k = np.argmax(np.where(inDam, X[:, 1], -1)); xc, crest = X[k, 0], X[k, 1]
    sel = bed & (np.abs(X[:, 0] - xc) <= win)
    ids = a["id"].astype(int)
    pos = {int(i): j for j, i in enumerate(an["id"].astype(int))}
    J = np.array([pos[int(i)] for i in ids[sel]])
    S = (al*V)[sel]
    Vn = an["mass"]/an["rho"]
    Sn = (an["alpha.sediment"]*Vn)[J]
    dt = tn - t
    dflux = (Sn - S).sum()/dt
    left = (np.abs(xn[J, 0] - xc) > win) | (an["alpha.sediment"][J] < 0.3)
    dmotion = -Sn[left].sum()/dt
    wt = cKDTree(X[~bed])
    d, _ = wt.query(X[sel])
    dp = np.sqrt(np.median(V))
    top = d < 1.5*dp
    uf = a["U"][sel][top]; us = a["U.sediment"][sel][top]
    sl = uf - us
    print("%.1f %.4f | %7.1f %7.1f %7.1f | %2d %6.3f %6.3f %7.4f %7.4f %.3f %6.0f" % (
        t, crest, S.sum()*1e6, dflux*1e6, dmotion*1e6, top.sum(), uf[:, 0].mean(),
        us[:, 0].mean(), sl[:, 0].mean(), sl[:, 1].mean(), al[sel][top].mean(),
        a["p.sediment"][sel][top].mean()))
    tot += (S.sum(), dflux, dmotion); n += 1
print("# mean %.1f-%.1f s: S_win %.1f mm2, flux %.1f mm2/s, motion %.1f mm2/s"
      % (t0, t1, tot[0]/n*1e6, tot[1]/n*1e6, tot[2]/n*1e6))
