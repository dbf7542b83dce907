#!/usr/bin/python3
"""Application I's toe (the furthest particle with alpha^s >= 0.3, + dp/2)
and the mean excess pore pressure p_e and P^s of the bed particles at the
written times of a run.  Usage: toe.py CASE DP [T...]"""
import os, sys
import numpy as np
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "bin"))
import sphParticleSeries  # noqa: E402
case, dp = sys.argv[1], float(sys.argv[2])
want = [float(v) for v in sys.argv[3:]]
for tp, path in sphParticleSeries.entries(case):
    if want and not any(abs(tp - w) < 1e-6 for w in want):
        continue
    x, d = sphParticleSeries.read(path)
    a = d["alpha.sediment"]
    m = a >= 0.3
    pe = d.get("porePressureExcess.sediment", np.zeros_like(a))
    print("t %.3f toe %.4f m  bed: P^s %.1f  p_e %.1f  P^s-p_e %.1f Pa (mean)" % (
        tp, x[m, 0].max() + 0.5*dp, d["p.sediment"][m].mean(), pe[m].mean(), (d["p.sediment"][m] - pe[m]).mean()))
