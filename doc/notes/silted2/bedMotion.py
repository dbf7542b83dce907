#!/usr/bin/python3
"""How far behind the gate the silted bed moves: at each given time, the
mean u^s_x of the bed particles (alpha^s > 0.3) in 0.05 m wide columns
from XG - 0.6 m to XG, and the furthest-back column moving faster than
0.01 m/s.

Usage: bedMotion.py CASE [XG] TIME..."""
import os, sys
import numpy as np
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "bin"))
import sphParticleSeries  # noqa: E402

case, xg = sys.argv[1], float(sys.argv[2])
edges = np.arange(xg - 0.6, xg + 1e-9, 0.05)
print("# t | mean u^s_x [m/s] of the bed in columns centred at x =", " ".join("%.3f" % (e + 0.025) for e in edges[:-1]), "| moving (> 0.01 m/s) from x =")
for t in map(float, sys.argv[3:]):
    x, d = sphParticleSeries.nearest(case, t)
    a, us = d["alpha.sediment"], d["U.sediment"][:, 0]
    row, first = [], None
    for lo in edges[:-1]:
        sel = (x[:, 0] >= lo) & (x[:, 0] < lo + 0.05) & (a > 0.3)
        u = us[sel].mean() if sel.any() else np.nan
        row.append(u)
        if first is None and u > 0.01:
            first = lo
    print("%.2f | %s | %s" % (t, " ".join("%+.3f" % u for u in row), "%.2f" % first if first is not None else "-"))
