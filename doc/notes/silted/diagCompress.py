#!/usr/bin/python3
"""P^s lost to the water's artificial compressibility: each bed particle's
alpha^s shift from the change of its water density since t = 0."""
import os, sys
import numpy as np
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "bin"))
import sphParticleSeries  # the project's reader of VTK/sphCloud.vtp.series
case = sys.argv[1]
series = sphParticleSeries.entries(case)
def read(path):
    x, d = sphParticleSeries.read(path); d["x"] = x
    return d
def law(a):
    a = np.asarray(a, float)
    # JohnsonJackson law, Fr 0.05, eta 2, p 5, alphaMax 0.6, alphaMinFriction 0.5;
    # continued linearly where dP/dalpha > rho^s c*^2 (c* 10 m/s)
    A = np.linspace(0.5, 0.59, 90001); P = 0.05*(A-0.5)**2/(0.6-A)**5
    M = np.gradient(P, A); k = np.argmax(M > 2500*100); aS = A[k]; PS = P[k]
    return np.where(a <= 0.5, 0, np.where(a < aS, 0.05*np.clip(a-0.5, 0, None)**2/(0.6-np.minimum(a, 0.599))**5, PS + 2500*100*(a-aS)))
d0 = read(series[0][1]); rho0 = dict(zip(d0["id"], d0["rho"]))
for t, path in series[1:13]:
    d = read(path)
    x = d["x"][:, 0]; a = d["alpha.sediment"]; rho = d["rho"]; ps = d["p.sediment"]
    q = rho/np.array([rho0[i] for i in d["id"]])          # water density / its t = 0 value
    ac = a/(a + (1 - a)*q)                                 # packing at the t = 0 water density
    bed = a >= 0.5
    for lo, hi in ((0, 1.0), (1.3, 1.52), (1.52, 3)):
        s = bed & (x >= lo) & (x < hi)
        if not s.any(): continue
        print("t %.2f x[%.2f,%.2f) n %4d: water density change %+.4f %% (mean), P^s now %6.1f, at the t=0 water density %6.1f (mean; law check %6.1f)" % (
            t, lo, hi, s.sum(), 100*(q[s]-1).mean(), ps[s].mean(), law(ac[s]).mean(), law(a[s]).mean()))
