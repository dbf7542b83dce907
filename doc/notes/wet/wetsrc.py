#!/usr/bin/python3
"""wetsrc.py (run in a case folder): for each dam particle the neighbour of
the largest head/r^2 at the written time before it wets (free water, a
water-origin particle carrying sediment, or a wetted dam particle), the
distance r/dp and head of the free-water ones, and the water-origin
particles with >= 3 unsaturated dam particles within 1.5 dp (doc/notes/wet.md)."""
import os, sys, re, numpy as np
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "bin"))
import sphParticleSeries as ps
from scipy.spatial import cKDTree
E = ps.entries(".")
x0, a0 = ps.read(E[0][1])
dam = set(int(i) for i in a0["id"][(a0["alpha.sediment"] > 0) & (a0["wetting.sediment"] < 1)])
g = np.array([0.196161, -9.80804]); up = -g/np.linalg.norm(g)
K, n = 1.83e-3, 0.45
prev = None; done = set(); stats = {}; RR = []
intr = []
for (t, f) in E:
    x, a = ps.read(f)
    ids = a["id"].astype(int); w = a["wetting.sediment"]; al = a["alpha.sediment"]
    # water-origin particles with >= 4 dam-origin neighbours within 1.5 dp
    tree = cKDTree(x[:, :2])
    isdam = np.array([i in dam for i in ids])
    cnt = 0; cntClose = 0
    for k in np.where(~isdam)[0]:
        nb = tree.query_ball_point(x[k, :2], 0.015)
        nd = sum(1 for b in nb if isdam[b] and w[b] < 1)
        if nd >= 3: cnt += 1
        d, j = None, None
    intr.append((t, cnt))
    if prev is not None:
        xp, ap, idsp = prev
        idxp = {i: k for k, i in enumerate(idsp)}
        treep = cKDTree(xp[:, :2])
        for k in np.where(isdam & (w >= 1))[0]:
            i = ids[k]
            if i in done: continue
            done.add(i)
            kp = idxp[i]; best = (0, None, 0, 0)
            for b in treep.query_ball_point(xp[kp, :2], 0.024):
                if b == kp or ap["wetting.sediment"][b] < 1: continue
                r = np.linalg.norm(xp[kp,:2]-xp[b,:2])
                head = ap["p"][b]/9810 - up @ (xp[kp,:2]-xp[b,:2])
                if head <= 0: continue
                rate = head/r  # L unknown: rank by head/r
                rate = head/r/r
                if rate > best[0]: best = (rate, b, r, head)
            b = best[1]
            if b is None: key = "none"
            else:
                origin = "dam" if idsp[b] in dam else ("water a<0.05" if ap["alpha.sediment"][b] < 0.05 else "water a>=0.05")
                key = origin
            stats[key] = stats.get(key, 0) + 1
            if b is not None: RR.append((best[2]/0.01, best[3], key))
    prev = (x, a, ids)
print("wetting source (largest head/r neighbour at the previous write):", stats)
print("water-origin particles with >= 3 unsaturated dam particles within 1.5 dp:")
print(" ".join("%.2f:%d" % p for p in intr[::4]))
RR = np.array([(r, h) for r, h, k in RR if k.startswith("water")])
print("water-source events: r/dp quartiles", np.percentile(RR[:,0], [10, 25, 50, 75, 90]).round(2), " share r < 0.8 dp: %.2f" % np.mean(RR[:,0] < 0.8))
print("  head [m] quartiles", np.percentile(RR[:,1], [10, 25, 50, 75, 90]).round(3))
