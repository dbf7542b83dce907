#!/usr/bin/python3
"""The bed's top near application II's gate at the written times: the
highest bed particle (alpha^s >= 0.3) in x bins of width DP from X - 0.1
to X + 0.1 m (the sill the reservoir drains over; the rigid step's top is
0.12 m), and the sediment volume downstream of the gate (x > X).

Usage: sillHeight.py CASE [TIMES 0.1,0.2,0.4,0.6,1] [X 1.52] [DP 0.0125]"""
import os, sys
import numpy as np
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "bin"))
import sphParticleSeries  # noqa: E402

case = sys.argv[1]
times = [float(t) for t in (sys.argv[2] if len(sys.argv) > 2 else "0.1,0.2,0.4,0.6,1").split(",")]
X = float(sys.argv[3]) if len(sys.argv) > 3 else 1.52
DP = float(sys.argv[4]) if len(sys.argv) > 4 else 0.0125
edges = X + DP*np.arange(-8, 9)
print("# t  | bed top [m] in x bins from %.4f to %.4f (width %g) | sediment downstream [m2]" % (edges[0], edges[-1], DP))
for t in times:
    x, d = sphParticleSeries.nearest(case, t)
    a = d["alpha.sediment"]
    top = []
    for x0, x1 in zip(edges[:-1], edges[1:]):
        m = (x[:, 0] >= x0) & (x[:, 0] < x1) & (a >= 0.3)
        top.append(x[m, 1].max() if m.any() else 0)
    down = (a*(d["mass"]/d["rho"]))[x[:, 0] > X].sum()
    print("%.2f | %s | %.5f" % (t, " ".join("%.3f" % v for v in top), down))
