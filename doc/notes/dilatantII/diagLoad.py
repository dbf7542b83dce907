#!/usr/bin/python3
"""Who carries the grains' weight in a mixture run, at every written time:
over the bed particles (alpha.sediment >= 0.3), the mean of P^s against
its overburden (the submerged weight of the sediment above in the same
column of width dp, plus half the particle's own: alpha (rho^s - rho^f) g
dp per particle), and the mean excess pore pressure p - rho^f g (h - y)
(h the fluid's top) against the same overburden.  A liquefied skeleton has
P^s/overburden -> 0 and excess/overburden -> 1.

Usage: diagLoad.py CASE DP [X0 X1]   (the bed particles with X0 < x < X1
only; rho^s 2500, rho^f 1000)"""
import os, sys
import numpy as np
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "bin"))
import sphParticleSeries  # noqa: E402  (the project's reader of VTK/sphCloud.vtp.series)

case, dp = sys.argv[1], float(sys.argv[2])
rhoS, rhoF = 2500.0, 1000.0
x0, x1 = (float(v) for v in sys.argv[3:5]) if len(sys.argv) > 4 else (-1e30, 1e30)
g = 9.81
print("# t nBed sum(Ps)/sum(overburden) sum(excess)/sum(overburden) fracPs0")
for time, path in sphParticleSeries.entries(case):
    x, d = sphParticleSeries.read(path)
    d["x"] = x
    x, a = d["x"], d["alpha.sediment"]
    top = x[:, 1].max() + 0.5*dp
    bed = np.where((a >= 0.3) & (x[:, 0] > x0) & (x[:, 0] < x1))[0]
    if len(bed) == 0:
        continue
    sed = np.where(a > 0)[0]
    col = np.floor(x[sed, 0]/dp).astype(int)
    w = a[sed]*(rhoS - rhoF)*g*dp
    over = np.zeros(len(bed))
    for k, i in enumerate(bed):
        same = col == int(np.floor(x[i, 0]/dp))
        above = same & (x[sed, 1] > x[i, 1] + 1e-9)
        over[k] = w[above].sum() + 0.5*a[i]*(rhoS - rhoF)*g*dp
    Ps = d["p.sediment"][bed]
    excess = d["p"][bed] - rhoF*g*(top - x[bed, 1])
    print("%.3f %d %.3f %.3f %.3f" % (time, len(bed), Ps.sum()/over.sum(),
          excess.sum()/over.sum(), (Ps <= 0).mean()))
