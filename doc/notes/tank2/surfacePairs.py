#!/usr/bin/python3
"""surfacePairs.py DP CASE:T ...: the particle pairs closer than 0.8 dp (the
cubic spline's gradient peaks at 2h/3 = 0.8 dp for h = 1.2 dp: closer pairs
repel less the closer they are) in the top 4 rows (y > H - 4 dp, H = 0.1 m)
and below, the median nearest-neighbour distance, and the pairs' depth below
the top particle and angle from the horizontal."""
import os, sys
import numpy as np
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "bin"))
import sphParticleSeries  # the project's reader of VTK/sphCloud.vtp.series
dp = float(sys.argv[1]); H = 0.1
for arg in sys.argv[2:]:
    case, T = arg.rsplit(":", 1)
    x = sphParticleSeries.nearest(case, float(T))[0][:, :2]
    d = np.linalg.norm(x[:, None, :] - x[None, :, :], axis=2); np.fill_diagonal(d, 1)
    nn = d.min(1)/dp; j = d.argmin(1)
    top = x[:, 1] > H - 4*dp
    pairs = [(a, j[a]) for a in range(len(x)) if nn[a] < 0.8 and a < j[a]]
    yTop = x[:, 1].max()
    depth = sorted((yTop - 0.5*(x[a, 1] + x[b, 1]))/dp for a, b in pairs)
    flat = sum(1 for a, b in pairs
               if abs(x[a, 1] - x[b, 1]) < np.tan(np.radians(15))*abs(x[a, 0] - x[b, 0]))
    print("%s t=%s: top 4 rows: %d/%d particles with a neighbour < 0.8 dp (closest %.2f dp, median nn %.2f);"
          " below: %d (closest %.2f, median %.2f); %d pairs, %d within 1 dp of the top particle, %d within 15 deg of horizontal"
          % (case, T, (nn[top] < 0.8).sum(), top.sum(), nn[top].min(), np.median(nn[top]),
             (nn[~top] < 0.8).sum(), nn[~top].min(), np.median(nn[~top]),
             len(pairs), sum(1 for z in depth if z < 1), flat))
