#!/usr/bin/python3
"""drymotion.py CASE: how the barrier dam's dry (unsaturated) part moves
(doc/notes/wet3.md).  The dam = sediment particles with wetting < 1 at t=0.
Per written time up to 3 s: dry count; the dry particles' mean and 90th
percentile |u^s|, the dry body's centroid shift from t = 0 [mm], its mean
held-water pressure p and contact pressure P^s; the same speed for the
dry particles of the downstream half (x0 > 0.5 m); the dry particles'
mean u^s (rigid translation) against the rms of u^s about that mean
(deformation)."""
import os, sys
import numpy as np
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)),
                                "..", "..", "..", "bin"))
import sphParticleSeries as ps

case = sys.argv[1]
tmax = float(sys.argv[2]) if len(sys.argv) > 2 else 3.0
E = ps.entries(case)
x0, a0 = ps.read(E[0][1])
dam = (a0["alpha.sediment"] > 0) & (a0["wetting.sediment"] < 1)
X0 = {int(i): x0[k] for k, i in enumerate(a0["id"]) if dam[k]}
print("# t nDry |us|mean |us|p90 |us|mean_down dCentroid_x[mm] dCentroid_y[mm]"
      " p_mean[Pa] p_min Ps_mean[Pa] us_mean_x us_rms_dev")
for t, f in E:
    if t > tmax + 1e-9: break
    x, a = ps.read(f)
    ids = a["id"].astype(int)
    w = a["wetting.sediment"]
    sel = np.array([(int(i) in X0) and w[k] < 1 for k, i in enumerate(ids)])
    n = sel.sum()
    if n == 0:
        print("%.2f 0" % t); continue
    us = a["U.sediment"][sel]
    s = np.linalg.norm(us, axis=1)
    xs = x[sel]
    xs0 = np.array([X0[int(i)] for i in ids[sel]])
    down = xs0[:, 0] > 0.5
    dc = (xs - xs0).mean(axis=0)*1e3
    um = us.mean(axis=0)
    dev = np.sqrt(((us - um)**2).sum(axis=1).mean())
    print("%.2f %3d %.4f %.4f %.4f %6.2f %6.2f %7.0f %7.0f %6.0f %.4f %.4f" % (
        t, n, s.mean(), np.percentile(s, 90),
        s[down].mean() if down.any() else 0, dc[0], dc[1],
        a["p"][sel].mean(), a["p"][sel].min(), a["p.sediment"][sel].mean(),
        um[0], dev))
