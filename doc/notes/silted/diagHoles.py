#!/usr/bin/python3
import os, sys
import numpy as np
from scipy.spatial import cKDTree
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "bin"))
import sphParticleSeries  # the project's reader of VTK/sphCloud.vtp.series
case = sys.argv[1]; dp = float(sys.argv[2]) if len(sys.argv) > 2 else 0.0125
series = sphParticleSeries.entries(case)
def read(path):
    x, d = sphParticleSeries.read(path); d["x"] = x
    return d
d0 = read(series[0][1]); bedIds = set(d0["id"][d0["alpha.sediment"] > 0])
for t, path in series[:9]:
    d = read(path)
    X = d["x"][:, :2]; a = d["alpha.sediment"]
    isBed = np.array([i in bedIds for i in d["id"]])
    tree = cKDTree(X)
    # clear-water particles (never bed) whose 4 nearest neighbours are mostly bed particles
    nn = tree.query(X, 5)[1][:, 1:]
    intr = (~isBed) & (isBed[nn].sum(1) >= 3) & (X[:, 0] < 1.7)
    # nearest-neighbour distance of bed particles (holes: > 1.3 dp)
    dist = tree.query(X, 2)[0][:, 1]
    s = isBed & (X[:, 0] > 1.2) & (X[:, 0] < 1.7)
    print("t %.2f water particles inside the bed %d; bed x in (1.2,1.7): nn-distance mean %.2f dp, >1.3 dp: %d of %d; alpha range %.3f-%.3f" % (
        t, intr.sum(), dist[s].mean()/dp, (dist[s] > 1.3*dp).sum(), s.sum(), a[s].min(), a[s].max()))
