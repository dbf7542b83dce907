#!/usr/bin/python3
"""wetfront.py CASE [dp]: when and how the barrier dam's particles wet
(doc/notes/wet.md).  Reads CASE/VTK/sphCloud.vtp.series (bin/
sphParticleSeries.py): the dam = the sediment particles with
wetting.sediment < 1 at the first written time.  For each dam particle:

  t_wet   first written time with wetting.sediment >= 1
  source  at the written time before it: 'water' if a free-water particle
          (alpha.sediment 0) lies within 2h = 2.4 dp, else 'seepage' (only
          wetted sediment within reach); 'water' split by where that water
          is: 'overflow' (above the crest level y > 0.09 m or x > 0.525 m)
          or 'reservoir'
  region  of its start position: the face or crest nearest to it
  t_GA    Green-Ampt (no suction head) for the start position:
          upstream face / crest: horizontal-type front behind the
          reservoir's piezometric head, t = n d^2/(2 K (H - z)), d the
          distance to the face (or depth below the crest top), z = up.x;
          downstream face under a thin sheet: t = n d/K (unit gradient)
  K = alpha_f^3 rho g d_s^2/(150 alpha_s^2 mu) (Ergun, the drag law's
  branch at rest), n = alpha_f, both from the particle's start alpha^s.
Prints the table and the counts per written time."""
import os, sys
import numpy as np
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)),
                                "..", "..", "..", "bin"))
import sphParticleSeries as ps
from scipy.spatial import cKDTree

case = sys.argv[1]
dp = float(sys.argv[2]) if len(sys.argv) > 2 else 0.01
g = np.array([0.196161, -9.80804, 0.0])
up = -g/np.linalg.norm(g)
Hres = up @ np.array([0.4, 0.12, 0.0])           # reservoir's level
rhoW, mu, ds = 1000.0, 1e-3, 3e-4
E = ps.entries(case)
t0, f0 = E[0]
x0, a0 = ps.read(f0)
ids0 = a0["id"]
dam = (a0["alpha.sediment"] > 0) & (a0["wetting.sediment"] < 1)
damIds = ids0[dam]
X0 = dict(zip(ids0[dam], x0[dam]))
alpha0 = dict(zip(ids0[dam], a0["alpha.sediment"][dam]))

def tGA(i):
    x, y = X0[i][0], X0[i][1]
    aS = alpha0[i]; n = 1 - aS
    K = n**3*rhoW*9.81*ds**2/(150*aS**2*mu)
    z = up @ X0[i]
    head = max(Hres - z, 1e-6)
    # upstream face: through (0.4, 0) and (0.475, 0.1); inward normal
    t = np.array([0.075, 0.1]); t /= np.linalg.norm(t)
    nin = np.array([t[1], -t[0]])
    dUp = max((np.array([x, y]) - np.array([0.4, 0.0])) @ nin, 0) + dp/2
    dTop = max(0.1 - y, 0) + dp/2 if 0.475 <= x <= 0.525 else 1e9
    tUp = n*min(dUp, dTop)**2/(2*K*head)
    # downstream face: through (0.525, 0.1) and (0.6, 0)
    t2 = np.array([0.075, -0.1]); t2 /= np.linalg.norm(t2)
    nin2 = np.array([t2[1], -t2[0]])
    dDn = max((np.array([x, y]) - np.array([0.6, 0.0])) @ nin2, 0) + dp/2
    tDn = n*dDn/K
    if min(dUp, dTop) <= dDn:
        reg = "crest" if dTop < dUp else "upstream"
    else:
        reg = "downstream"
    return min(tUp, tDn), reg, (dUp if reg == "upstream" else dTop if reg == "crest" else dDn)

tWet, src = {}, {}
prev = None
counts = []
for (t, f) in E:
    x, a = ps.read(f)
    idx = {int(i): k for k, i in enumerate(a["id"])}
    w = a["wetting.sediment"]
    nDry = sum(1 for i in damIds if int(i) in idx and w[idx[int(i)]] < 1)
    counts.append((t, nDry))
    for i in damIds:
        i = int(i)
        if i in tWet or i not in idx: continue
        if w[idx[i]] >= 1:
            tWet[i] = t
            if prev is None:
                src[i] = "start"; continue
            xp, ap, idxp = prev
            if i not in idxp:
                src[i] = "?"; continue
            tree = cKDTree(xp[:, :2])
            nb = tree.query_ball_point(xp[idxp[i], :2], 2.4*dp)
            water = [b for b in nb if ap["alpha.sediment"][b] == 0]
            if water:
                over = any(xp[b, 1] > 0.09 or xp[b, 0] > 0.525 for b in water)
                src[i] = "overflow" if over else "reservoir"
            else:
                src[i] = "seepage"
    prev = (x, a, idx)

print("# dry (unsaturated) dam particles per written time")
for t, n in counts:
    print("%6.3f %4d" % (t, n))
print("# per particle: id x0 y0 region d t_GA t_wet source")
rows = []
for i in damIds:
    i = int(i)
    tg, reg, d = tGA(i)
    rows.append((i, X0[i][0], X0[i][1], reg, d, tg, tWet.get(i, np.inf), src.get(i, "dry")))
for r in sorted(rows, key=lambda r: r[6]):
    print("%5d %.4f %.4f %-10s %.4f %8.3f %8.3f %s" % r)
print("# summary by region and source: count, median t_wet/t_GA (wetted only)")
for reg in ("upstream", "crest", "downstream"):
    for s in ("reservoir", "overflow", "seepage", "dry"):
        sel = [r for r in rows if r[3] == reg and r[7] == s]
        if not sel: continue
        ratio = [r[6]/r[5] for r in sel if np.isfinite(r[6])]
        print("%-10s %-9s %4d  %s" % (reg, s, len(sel),
              ("%.3f" % np.median(ratio)) if ratio else "-"))
print("# expected (t_GA) vs measured dry count at times")
for T in (0.5, 1, 2, 3):
    exp = sum(1 for r in rows if r[5] > T)
    mea = sum(1 for r in rows if r[6] > T)
    print("%4.1f s: Green-Ampt %3d, run %3d" % (T, exp, mea))
