#!/usr/bin/python3
"""Wave fronts of application II against time: the runs of
doc/notes/dilatantII.md (their measures.dat) with the tutorial's default
and rigid-step series (tutorials/sediment/siltedDamBreak/results/
diagnostics/fronts.csv) and the experiment's three points.

Usage: plotFronts.py OUT.png LABEL=RUNDIR..."""
import csv, os, sys
import numpy as np
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

here = os.path.dirname(os.path.abspath(__file__))
ref = os.path.join(here, "..", "..", "..", "tutorials", "sediment", "siltedDamBreak",
                   "results", "diagnostics", "fronts.csv")
fig, ax = plt.subplots(figsize=(7, 4.5))
rows = [r for r in csv.reader(l for l in open(ref) if not l.startswith("#"))][1:]
for name in ("silted (default)", "sediment replaced by a rigid step (0.18 m of water over 0.12 m)"):
    sel = [r for r in rows if r[0] == name]
    ax.plot([float(r[3]) for r in sel], [float(r[4]) for r in sel], "--", label="tutorial: " + name)
for arg in sys.argv[2:]:
    label, d = arg.split("=", 1)
    m = np.loadtxt(os.path.join(d, "postProcessing", "sphSedimentMeasure", "measures.dat"))
    ax.plot(m[:, 0], m[:, 1], label=label)
ax.plot([0.6, 0.8, 1.0], [2.25, 2.6, 2.85], "ko", label="experiment (Vosoughi et al. 2020)")
ax.set_xlabel("t [s]"); ax.set_ylabel("wave front x [m]"); ax.set_xlim(0.3, 1.0); ax.set_ylim(1.8, 3.4)
ax.grid(alpha=0.3); ax.legend(fontsize=8)
fig.tight_layout(); fig.savefig(sys.argv[1], dpi=110)
