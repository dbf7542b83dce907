#!/usr/bin/python3
"""sphLayer.py: the SPH side's sediment beyond x = 0.13 m (the current) from its particles.

Reads <case>/<t>/uniform/sphState/sphCloud/{x,alpha.sediment,sedimentVolume,p.sediment}
(doc/notes/sbs/particleAlpha.py's reader) and prints per time: the share of the
sediment volume at x > 0.13 m and, of it, below alphaMinFriction; the share below
alphaMinFriction anywhere (0.01 < alpha^s < 0.5); the sediment-weighted mean P^s;
the particles' front (alpha^s > 0.05) and the layer beyond 0.13 m: its thickness
(particles per dp-wide column x dp, mean over 0.13 m .. front - 0.01 m) and mean
alpha^s.

Usage (from the repository's root): doc/notes/dilute/sphLayer.py CASE [-dp 0.0025]
"""
import os
import re
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "sbs"))
from particleAlpha import readBinaryField  # noqa: E402


def main():
    case = sys.argv[1]
    dp = float(sys.argv[sys.argv.index("-dp") + 1]) if "-dp" in sys.argv else 0.0025
    for t in ["0.1", "0.3", "0.5", "1"]:
        d = os.path.join(case, t, "uniform", "sphState", "sphCloud")
        if not os.path.isdir(d):
            continue
        st = open(os.path.join(d, "state")).read()
        nF = int(re.search(r"nFluid\s+(\d+);", st).group(1))
        a = readBinaryField(os.path.join(d, "alpha.sediment"), 1)[:nF]
        s = readBinaryField(os.path.join(d, "sedimentVolume"), 1)[:nF]
        P = readBinaryField(os.path.join(d, "p.sediment"), 1)[:nF]
        x = readBinaryField(os.path.join(d, "x"), 3)[:nF]
        tot = s.sum()
        cur = x[:, 0] > 0.13
        dil = (a < 0.5) & (a > 0.01)
        sel = a > 0.05
        front = x[sel, 0].max() + dp/2
        cols = np.arange(0.13, front - 0.01, dp)
        th = [(sel & (np.abs(x[:, 0] - c - dp/2) < dp/2)).sum()*dp for c in cols]
        layer = sel & cur
        print("%s x>0.13: %.3f (below 0.5 %.3f); below 0.5 anywhere %.3f; mean P^s %.1f Pa; "
              "front %.4f m; layer %.1f mm, mean alpha %.3f"
              % (t, s[cur].sum()/tot, s[cur & dil].sum()/tot, s[dil].sum()/tot, (P*s).sum()/tot,
                 front, 1e3*np.mean(th) if th else 0, a[layer].mean() if layer.any() else 0))


if __name__ == "__main__":
    main()
