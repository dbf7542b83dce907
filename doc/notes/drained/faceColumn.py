#!/usr/bin/python3
"""Means over the bed particles (alpha^s >= 0.3) of application II's gate
face column (x in (X - DP, X)) in the lower half of the bed (y < H/2) at
time T: water pressure p, contact pressure P^s, excess pore pressure p_e
(porePressureExcess.sediment; 0 without), effective P^s - p_e, total
p + P^s, and u^s_x.

Usage: faceColumn.py CASE T [X 1.52] [DP 0.0125] [H 0.12]"""
import os, sys
import numpy as np
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "bin"))
import sphParticleSeries  # noqa: E402

case, t = sys.argv[1], float(sys.argv[2])
X = float(sys.argv[3]) if len(sys.argv) > 3 else 1.52
DP = float(sys.argv[4]) if len(sys.argv) > 4 else 0.0125
H = float(sys.argv[5]) if len(sys.argv) > 5 else 0.12
path = [p for tp, p in sphParticleSeries.entries(case) if abs(tp - t) < 1e-6][0]
x, d = sphParticleSeries.read(path)
a = d["alpha.sediment"]
pe = d.get("porePressureExcess.sediment", np.zeros_like(a))
for label, x0, x1 in (("face column", X - DP, X), ("0.1 m behind", X - 0.1 - DP, X - 0.1)):
    m = (x[:, 0] > x0) & (x[:, 0] < x1) & (x[:, 1] < 0.5*H) & (a >= 0.3)
    p, Ps = d["p"][m], d["p.sediment"][m]
    print("%s t %.3g: n %d  p %.0f  P^s %.0f  p_e %.0f  P^s-p_e %.0f  p+P^s %.0f Pa  u^s_x %.3f m/s"
          % (label, t, m.sum(), p.mean(), Ps.mean(), pe[m].mean(), (Ps - pe[m]).mean(),
             (p + Ps).mean(), d["U.sediment"][m, 0].mean()))
