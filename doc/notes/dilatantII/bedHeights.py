#!/usr/bin/python3
"""Bed height h(x) of a run (sphSedimentMeasure's bedProfiles.dat) at the
columns nearest the given x, every 0.05 s up to tMax.

Usage: bedHeights.py CASE TMAX X..."""
import sys
import numpy as np

d = np.loadtxt(sys.argv[1] + "/postProcessing/sphSedimentMeasure/bedProfiles.dat")
tMax = float(sys.argv[2])
x = d[0, 1:]
rows = [r for r in d[1:] if r[0] <= tMax + 1e-9 and abs(r[0]*20 - round(r[0]*20)) < 1e-6]
print("# t", " ".join("%.3f" % r[0] for r in rows))
for xs in map(float, sys.argv[3:]):
    j = np.argmin(abs(x - xs))
    print("x=%.3f" % x[j], " ".join("%.3f" % r[1 + j] for r in rows))
