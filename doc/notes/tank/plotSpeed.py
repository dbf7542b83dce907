#!/usr/bin/python3
"""plotSpeed.py [-ymax Y] OUT.png LABEL=RUN ...: largest particle speed /
sqrt(gH) against time from each run's results.csv (sphHydrostaticCheck),
times counted from the end of the settling for the settled runs (their
results.csv already is), with the 1 % goal; -ymax fixes the axis and puts
the legend in two columns at the top right (the tank tutorial's picture:
plotSpeed.py -ymax 2.1 ...)."""
import sys, csv
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
args = sys.argv[1:]
ymax = None
if args[0] == "-ymax":
    ymax = float(args[1]); args = args[2:]
out = args[0]
fig, ax = plt.subplots(figsize=(7, 4))
styles = ["C0--", "C1--", "C0-", "C1-", "C2-.", "C3:"]
for k, arg in enumerate(args[1:]):
    label, run = arg.split("=", 1)
    rows = [r for r in csv.reader(l for l in open(run + "/results.csv") if not l.startswith("#"))][1:]
    t = [float(r[0]) for r in rows]
    s = [100 * float(r[3]) for r in rows]
    ax.plot(t, s, styles[k % len(styles)], lw=1.2, label="%s (max %.2f %%)" % (label, max(s[1:])))
ax.axhline(1, color="k", lw=0.8, ls=":", label="goal 1 %")
ax.set_xlabel("t [s]")
ax.set_ylabel(r"max $|u|/\sqrt{gH}$ [%]")
ax.set_ylim(0, ymax)
ax.grid(alpha=0.3)
if ymax is None:
    ax.legend(fontsize=8)
else:
    ax.legend(fontsize=7, loc="upper right", ncol=2)
ax.set_title("hydrostatic tank: largest particle speed at the written times")
fig.tight_layout()
fig.savefig(out, dpi=120)
print("wrote", out)
