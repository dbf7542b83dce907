#!/usr/bin/python3
"""The state of the grain skeleton of a mixture run with a dilatancy, at
every written time: over the bed particles (alpha.sediment >= 0.3), the
means of alpha^s, of the structural packing alpha_0 (packing.sediment)
and of P^s (p.sediment), the fractions with P^s = 0, with alpha^s below
alphaMinFriction, with alpha_0 > alpha^s (the contact network open: the
elastic part below the law's onset), and the quasi-static dilatancy
K (alpha^s - alphaC) (tan(psi) at I -> 0), mean and lowest.

Usage: diagPacking.py CASE [alphaMinFriction K alphaC]
(defaults 0.5, 4.09, 0.585: tutorials/sediment/dilatantCollapse)."""
import os, sys
import numpy as np
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "bin"))
import sphParticleSeries  # noqa: E402  (the project's reader of VTK/sphCloud.vtp.series)

case = sys.argv[1]
aMF, K, aC = (float(v) for v in (sys.argv[2:5] if len(sys.argv) > 4 else (0.5, 4.09, 0.585)))
print("# t nBed meanAlpha meanPacking meanPs[Pa] fracPs0 fracBelowOnset"
      " fracOpen meanTanPsi0 minTanPsi0 meanGap(alpha0-alpha|open)")
for time, path in sphParticleSeries.entries(case):
    x, d = sphParticleSeries.read(path)
    d["x"] = x
    a = d["alpha.sediment"]
    bed = a >= 0.3
    if not bed.any():
        continue
    a = a[bed]
    a0 = d["packing.sediment"][bed] if "packing.sediment" in d else np.full_like(a, aMF)
    Ps = d["p.sediment"][bed]
    t0 = K*(a - aC)
    opened = a0 > a
    gap = (a0 - a)[opened].mean() if opened.any() else 0
    print("%.3f %d %.4f %.4f %.2f %.3f %.3f %.3f %.3f %.3f %.4f" % (
        time, bed.sum(), a.mean(), a0.mean(), Ps.mean(), (Ps <= 0).mean(),
        (a < aMF).mean(), opened.mean(), t0.mean(), t0.min(), gap))
