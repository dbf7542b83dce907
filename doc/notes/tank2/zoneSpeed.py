#!/usr/bin/python3
"""zoneSpeed.py CASE T0 T1 [DP] [-all]: the largest particle speed in % of
sqrt(gH) (H = 0.1 m) between the written times T0 and T1 in four zones: the
floor rows (y < 2.4 dp, the wall's support), the side-wall columns below the
top 4 rows, the top 4 rows, the rest; -all also prints every time's fastest
particle."""
import os, sys, math
import numpy as np
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "bin"))
import sphParticleSeries  # the project's reader of VTK/sphCloud.vtp.series
case, t0, t1 = sys.argv[1], float(sys.argv[2]), float(sys.argv[3])
dp = float(sys.argv[4]) if len(sys.argv) > 4 and sys.argv[4] != "-all" else 0.0025
H = L = 0.1; scale = 100/math.sqrt(9.81*H)
zones = ["floor rows", "side walls", "top 4 rows", "rest"]; best = {z: (0, 0, None) for z in zones}
for t, path in sphParticleSeries.entries(case):
    if t < t0 - 1e-9 or t > t1 + 1e-9: continue
    x, a = sphParticleSeries.read(path); x = x[:, :2]; sp = scale*np.linalg.norm(a["U"], axis=1)
    fl = x[:, 1] < 2.4*dp; tp = x[:, 1] > H - 4*dp
    sd = ((x[:, 0] < 2.4*dp) | (x[:, 0] > L - 2.4*dp)) & ~fl & ~tp
    for z, m in zip(zones, (fl, sd, tp, ~(fl | sd | tp))):
        i = np.where(m)[0][np.argmax(sp[m])]
        if sp[i] > best[z][0]: best[z] = (sp[i], t, x[i])
    if "-all" in sys.argv:
        i = np.argmax(sp); print("%.2f %.3f %% at (%.4f %.4f)" % (t, sp[i], x[i, 0], x[i, 1]))
for z in zones:
    s, t, p = best[z]; print("  %-10s max %.3f %% at %.2f s (%.4f %.4f)" % (z, s, t, p[0], p[1]))
