#!/usr/bin/python3
"""particleAlpha.py: the SPH side's own alpha^s, from the particles (restart state), not a mesh projection.

Reads <case>/<time>/uniform/sphState/sphCloud/{x,alpha.sediment,sedimentVolume}
(binary OpenFOAM fields, the first nFluid entries are the fluid particles)
and prints, per time: the sediment volume in particles with
alpha^s < alphaMinFriction (no frictional stress; % of all), and the front
of the particles with alpha^s >= 0.05 (largest x + dp/2).

Usage: particleAlpha.py CASE [-alphaMinFriction 0.5]
"""
import os
import re
import sys

import numpy as np


def readBinaryField(path, ncomp):
    raw = open(path, "rb").read()
    m = re.search(rb"\n(\d+)\n\(", raw[raw.index(b"// * *"):])
    start = raw.index(b"// * *") + m.end()
    n = int(m.group(1))
    return np.frombuffer(raw[start:start + 8*n*ncomp], dtype="<f8").reshape(n, ncomp) if ncomp > 1 \
        else np.frombuffer(raw[start:start + 8*n], dtype="<f8")


def main():
    case = sys.argv[1]
    amf = float(sys.argv[sys.argv.index("-alphaMinFriction") + 1]) if "-alphaMinFriction" in sys.argv else 0.5
    times = sorted((float(t), t) for t in os.listdir(case)
                   if re.match(r"^[0-9.e+-]+$", t) and os.path.isdir(os.path.join(case, t, "uniform", "sphState")))
    print("time sedVol[m2] frac_below_alphaMinFriction frontParticles[m] alpha_s(p10,p50,p90 of sediment particles)")
    for t, name in times:
        d = os.path.join(case, name, "uniform", "sphState", "sphCloud")
        st = open(os.path.join(d, "state")).read()
        nF = int(re.search(r"nFluid\s+(\d+);", st).group(1))
        dp = float(re.search(r"\bdp\s+([0-9.eE+-]+);", st).group(1))
        a = readBinaryField(os.path.join(d, "alpha.sediment"), 1)[:nF]
        s = readBinaryField(os.path.join(d, "sedimentVolume"), 1)[:nF]
        x = readBinaryField(os.path.join(d, "x"), 3)[:nF]
        sed = a > 0.05
        below = (a < amf) & (a > 0.01)
        print("%g %.4g %.3f %.4f %s" % (t, s.sum(), s[below].sum()/s.sum(), x[sed, 0].max() + dp/2,
                                        np.round(np.percentile(a[sed], [10, 50, 90]), 3)))


if __name__ == "__main__":
    main()
