#!/usr/bin/python3
"""The first instants of application II's gate face: at every written time
up to TMAX, the bed particles (alpha^s >= 0.3 at t = 0) of the face
column (x in (X - DP, X) at t = 0, followed by id) and of the column
behind it: mean displacement dx from t = 0, u^s_x, drained P^s, p_e, the
effective P^s - p_e, sigma'_c (preconsolidation.sediment, if written), and
the sediment volume of all bed particles now past the gate (x > X).

Usage: earlyFace.py CASE [TMAX 0.2] [X 1.52] [DP 0.0125]"""
import os, sys
import numpy as np
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "bin"))
import sphParticleSeries  # noqa: E402

case = sys.argv[1]
tmax = float(sys.argv[2]) if len(sys.argv) > 2 else 0.2
X = float(sys.argv[3]) if len(sys.argv) > 3 else 1.52
DP = float(sys.argv[4]) if len(sys.argv) > 4 else 0.0125
ent = sphParticleSeries.entries(case)
x0, d0 = sphParticleSeries.read(ent[0][1])
a0, ids0 = d0["alpha.sediment"], d0["id"]
bed = (a0 >= 0.3) & (x0[:, 0] < X)
cols = {"face": bed & (x0[:, 0] > X - DP), "behind": bed & (x0[:, 0] > X - 2*DP) & (x0[:, 0] <= X - DP)}
pos0 = dict(zip(ids0, x0[:, 0]))
bedIds = set(ids0[bed])
print("# t  column  n  dx[mm]  u^s_x[m/s]  P^s  p_e  P^s-p_e  sigma'_c [Pa]  | bed particles past the gate [m2]")
for t, path in ent:
    if t > tmax + 1e-9:
        break
    x, d = sphParticleSeries.read(path)
    ids = d["id"]
    idx = {i: k for k, i in enumerate(ids)}
    pe = d.get("porePressureExcess.sediment", np.zeros(len(ids)))
    pc = d.get("preconsolidation.sediment", None)
    past = sum(1 for i in bedIds if i in idx and x[idx[i], 0] > X)*DP*DP
    for name, m in cols.items():
        k = np.array([idx[i] for i in ids0[m] if i in idx])
        dx = np.array([x[idx[i], 0] - pos0[i] for i in ids0[m] if i in idx])
        Ps = d["p.sediment"][k]
        line = "%.3f %-6s %3d %7.2f %7.3f %7.0f %7.0f %7.0f" % (
            t, name, len(k), 1e3*dx.mean(), d["U.sediment"][k, 0].mean(),
            Ps.mean(), pe[k].mean(), (Ps - pe[k]).mean())
        line += " %7.0f" % pc[k].mean() if pc is not None else "       -"
        print(line + ("  | %.5f" % past if name == "face" else ""))
