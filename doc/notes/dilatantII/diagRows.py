#!/usr/bin/python3
"""The particles of a mixture run in a box at one written time, sorted by
x: position, alpha^s, structural packing alpha_0 (packing.sediment), P^s
(p.sediment), water pressure p and sediment velocity.

Usage: diagRows.py CASE TIME X0 X1 Y0 Y1 [alphaMin]
(alphaMin: only particles with alpha.sediment above it; default -1, all)."""
import os, sys
import numpy as np
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "bin"))
import sphParticleSeries  # noqa: E402  (the project's reader of VTK/sphCloud.vtp.series)

case, t = sys.argv[1], float(sys.argv[2])
x0, x1, y0, y1 = (float(v) for v in sys.argv[3:7])
alphaMin = float(sys.argv[7]) if len(sys.argv) > 7 else -1
path = [p for tp, p in sphParticleSeries.entries(case) if abs(tp - t) < 1e-6][0]
x, d = sphParticleSeries.read(path)
d["x"] = x
a, x = d["alpha.sediment"], d["x"]
a0 = d.get("packing.sediment", np.zeros_like(a))
m = np.where((x[:, 0] > x0) & (x[:, 0] < x1) & (x[:, 1] > y0) & (x[:, 1] < y1) & (a > alphaMin))[0]
m = m[np.lexsort((x[m, 1], x[m, 0]))]
print("# x y alpha^s alpha_0 P^s[Pa] p[Pa] Us_x Us_y [m/s]")
for i in m:
    print("%.4f %.4f %.4f %.4f %8.1f %8.1f %+.4f %+.4f" % (x[i, 0], x[i, 1], a[i], a0[i],
          d["p.sediment"][i], d["p"][i], d["U.sediment"][i, 0], d["U.sediment"][i, 1]))
