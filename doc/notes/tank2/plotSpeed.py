#!/usr/bin/python3
"""plotSpeed.py (doc/notes/tank/plotSpeed.py with room for the legend) OUT.png LABEL=RUN ...: largest particle speed / sqrt(gH) against
time from each run's results.csv (sphHydrostaticCheck), times counted from
the end of the settling for the settled runs (their results.csv already
is), with the 1 % goal."""
import sys, csv
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
out = sys.argv[1]
fig, ax = plt.subplots(figsize=(7, 4))
styles = ["C0--", "C1--", "C0-", "C1-", "C2-.", "C3:"]
for k, arg in enumerate(sys.argv[2:]):
    label, run = arg.split("=", 1)
    rows = [r for r in csv.reader(l for l in open(run + "/results.csv") if not l.startswith("#"))][1:]
    t = [float(r[0]) for r in rows]
    s = [100 * float(r[3]) for r in rows]
    ax.plot(t, s, styles[k % len(styles)], lw=1.2, label="%s (max %.2f %%)" % (label, max(s[1:])))
ax.axhline(1, color="k", lw=0.8, ls=":", label="goal 1 %")
ax.set_xlabel("t [s]")
ax.set_ylabel(r"max $|u|/\sqrt{gH}$ [%]")
ax.set_ylim(0, 2.1)
ax.grid(alpha=0.3)
ax.legend(fontsize=7, loc="upper right", ncol=2)
ax.set_title("hydrostatic tank: largest particle speed at the written times")
fig.tight_layout()
fig.savefig(out, dpi=120)
print("wrote", out)
