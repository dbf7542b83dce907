#!/usr/bin/python3
"""drylayer.py CASE [dp]: the dry dam particles split by their distance to
the nearest saturated particle (water or wetted sand): 'edge' within
1.5 dp, 'interior' beyond; mean |u^s| of each, mean held-water p, and the
mean over the interior of |u^s| at x0 < 0.5 / > 0.5 (doc/notes/wet3.md)."""
import os, sys
import numpy as np
from scipy.spatial import cKDTree
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)),
                                "..", "..", "..", "bin"))
import sphParticleSeries as ps
case = sys.argv[1]
dp = float(sys.argv[2]) if len(sys.argv) > 2 else 0.01
tmax = float(sys.argv[3]) if len(sys.argv) > 3 else 3.0
E = ps.entries(case)
x0, a0 = ps.read(E[0][1])
dam = (a0["alpha.sediment"] > 0) & (a0["wetting.sediment"] < 1)
X0 = {int(i): x0[k] for k, i in enumerate(a0["id"]) if dam[k]}
print("# t nEdge |us|edge nInt |us|int |us|int_up |us|int_down p_int Ps_int")
for t, f in E[1:]:
    if t > tmax + 1e-9: break
    x, a = ps.read(f)
    ids = a["id"].astype(int); w = a["wetting.sediment"]
    dry = np.array([(int(i) in X0) and w[k] < 1 for k, i in enumerate(ids)])
    if not dry.any(): break
    sat = ~dry
    tree = cKDTree(x[sat][:, :2])
    d, _ = tree.query(x[dry][:, :2])
    s = np.linalg.norm(a["U.sediment"][dry], axis=1)
    edge = d < 1.5*dp
    xs0 = np.array([X0[int(i)][0] for i in ids[dry]])
    inn = ~edge
    def m(v): return v.mean() if v.size else float("nan")
    print("%.2f %3d %.4f %3d %.4f %.4f %.4f %6.0f %6.0f" % (
        t, edge.sum(), m(s[edge]), inn.sum(), m(s[inn]),
        m(s[inn & (xs0 < 0.5)]), m(s[inn & (xs0 >= 0.5)]),
        m(a["p"][dry][inn]), m(a["p.sediment"][dry][inn])))
