#!/usr/bin/python3
"""Wave front against time of run copies (measures.dat), with the
experiment's three points.

Usage: plotFronts.py OUT.png LABEL=CASE..."""
import sys
import numpy as np
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

out = sys.argv[1]
fig, ax = plt.subplots(figsize=(7, 4.5))
for arg in sys.argv[2:]:
    label, case = arg.split("=", 1)
    d = np.loadtxt(case + "/postProcessing/sphSedimentMeasure/measures.dat")
    ok = np.isfinite(d[:, 1])
    ax.plot(d[ok, 0], d[ok, 1], label=label, lw=1.5)
ax.plot([0.6, 0.8, 1.0], [2.25, 2.60, 2.85], "ks", label="experiment (Vosoughi et al. 2020)")
ax.set_xlabel("t [s]")
ax.set_ylabel("wave front x [m]")
ax.grid(alpha=0.3)
ax.legend(fontsize=7)
fig.tight_layout()
fig.savefig(out, dpi=110)
