#!/usr/bin/python3
"""What leaves the reservoir of the silted dam break (or its rigid-step
diagnostic) through the gate section x = XG, at every written time.

Particles are followed by id from t = 0 (an SPH particle moves with the
water; the grains drift between particles, so sediment is counted by its
alpha^s wherever it is).  Groups at t = 0, x < XG:
  bed    -- particles holding sediment (alpha^s > 0.3): the silted bed
  clear  -- the clear water above it (alpha^s < 0.05)
Columns (per metre of flume width, 2D):
  t, V_clear_out, V_bed_out (volume of the particles of each group now at
  x > XG), Vs_out (sediment volume at x > XG, whichever particle holds it),
  M_out (horizontal momentum of the reservoir's particles now downstream,
  water + sediment), Qs (sediment flux through x = XG now: the sediment's
  horizontal momentum per volume, sum alpha^s u^s_x V / dp over the
  particles within dp/2 of XG), Qw (water flux likewise, (1 - alpha^s) u^f_x),
  uBed (mean u^s_x of the bed particles (alpha^s > 0.3) within XG - 0.25 <
  x < XG: the bed behind the gate sliding as a sheet), uBed10 (the same
  within 0.10 m of the gate), Ps/P0 (mean P^s of those within 0.10 m over
  its mean at the first written time after 0), pBed (their mean water pressure).
Particle volume: mass/rho0 (the reference volume; the compression of the
water changes it by < 1 %).

Usage: gateFlux.py CASE [XG] [DP]"""
import os, sys
import numpy as np
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "bin"))
import sphParticleSeries  # noqa: E402

case = sys.argv[1]
xg = float(sys.argv[2]) if len(sys.argv) > 2 else 1.52
dp = float(sys.argv[3]) if len(sys.argv) > 3 else 0.0125
rhoS, rho0 = 2500.0, 1000.0
ent = sphParticleSeries.entries(case)
x0, d0 = sphParticleSeries.read(ent[0][1])
a0 = d0["alpha.sediment"]
ids0 = d0["id"]
up = x0[:, 0] < xg
bedIds = set(ids0[up & (a0 > 0.3)])
clearIds = set(ids0[up & (a0 < 0.05)])
ps0 = None
print("# t V_clear_out V_bed_out Vs_out M_out Qs Qw uBed uBed10 Ps/P0 pBed")
for t, path in ent:
    x, d = sphParticleSeries.read(path)
    a, ids = d["alpha.sediment"], d["id"]
    V = d["mass"]/rho0
    out = x[:, 0] > xg
    isBed = np.array([i in bedIds for i in ids])
    isClear = np.array([i in clearIds for i in ids])
    us, uf = d["U.sediment"][:, 0], d["U.water"][:, 0]
    rhoF = d["rho"]
    res = isBed | isClear
    M = np.sum(((a*rhoS*us + (1 - a)*rhoF*uf)*V)[out & res])
    strip = abs(x[:, 0] - xg) < dp/2
    Qs = np.sum((a*us*V)[strip])/dp
    Qw = np.sum(((1 - a)*uf*V)[strip])/dp
    behind = (x[:, 0] < xg) & (x[:, 0] > xg - 0.25) & (a > 0.3)
    near = (x[:, 0] < xg) & (x[:, 0] > xg - 0.10) & (a > 0.3)
    ps = np.mean(d["p.sediment"][near]) if near.any() else np.nan
    if ps0 is None and ps > 0:
        ps0 = ps      # P^s is written from the first step on (0 at t = 0)
    print("%.3f %.5f %.5f %.5f %8.3f %+.5f %+.5f %+.4f %+.4f %.3f %7.1f" % (
        t, np.sum(V[out & isClear]), np.sum(V[out & isBed]), np.sum((a*V)[out]), M, Qs, Qw,
        np.mean(us[behind]) if behind.any() else np.nan,
        np.mean(us[near]) if near.any() else np.nan, ps/ps0 if ps0 else np.nan,
        np.mean(d["p"][near]) if near.any() else np.nan))
