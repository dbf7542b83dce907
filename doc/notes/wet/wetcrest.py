#!/usr/bin/python3
"""wetcrest.py (run in a case folder): crest height (measures.dat) against
the wetting of the five highest bed particles, the dry count and the speed
of the dry and wetted dam particles (doc/notes/wet.md)."""
import os, sys, numpy as np
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "bin"))
import sphParticleSeries as ps
E = ps.entries(".")
x0, a0 = ps.read(E[0][1])
dam = set(int(i) for i in a0["id"][(a0["alpha.sediment"] > 0) & (a0["wetting.sediment"] < 1)])
M = {}
for l in open("postProcessing/sphSedimentMeasure/measures.dat"):
    if l.startswith("#"): continue
    v = l.split(); M[round(float(v[0]), 3)] = float(v[4])
print("# t crest | top-5 bed particles (alpha>=0.3, 0.3<x<0.7): wet count, dry count | dam dry total | dam particles moving > 1 cm/s | mean |U.sediment| of dry dam particles")
for (t, f) in E[::2]:
    x, a = ps.read(f)
    ids = a["id"].astype(int); w = a["wetting.sediment"]; al = a["alpha.sediment"]
    bed = np.where((al >= 0.3) & (x[:,0] > 0.3) & (x[:,0] < 0.7))[0]
    top = bed[np.argsort(-x[bed,1])[:5]]
    isdam = np.array([i in dam for i in ids])
    dry = isdam & (w < 1)
    us = np.linalg.norm(a["U.sediment"], axis=1)
    print("%.2f %.4f | top5 wet %d dry %d | dry %3d | moving %3d | dry |us| %.4f wet |us| %.4f" % (t, M.get(round(t,3), np.nan), np.sum(w[top] >= 1), np.sum(w[top] < 1), dry.sum(), np.sum(isdam & (us > 0.01)), us[dry].mean() if dry.any() else 0, us[isdam & (w>=1)].mean() if (isdam&(w>=1)).any() else 0))
