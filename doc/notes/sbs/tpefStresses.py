#!/usr/bin/python3
"""tpefStresses.py: how much of twoPhaseEulerFoam's granular stress is kinetic theory.

Reads a twoPhaseEulerFoam case's alpha.sediment, Theta.sediment and
nut.sediment at its write times and splits the sediment's normal stress
and viscosity into
  - the frictional part (JohnsonJackson, the compaction law):
        P_f  = Fr (alpha - alphaMinFriction)^eta / max(alphaMax - alpha, alphaDeltaMin)^p
        nu_f = 0.5 [s] (P_f/rho_s) sin(phi)
  - the kinetic-theory part (Lun pressure, SinclairJackson g0):
        P_k  = rho_s alpha (1 + 2 (1 + e) alpha g0) Theta,
        g0   = 1/(1 - (alpha/alphaMax)^(1/3))
        nu_k = nut - nu_f (nut = kinetic + frictional, kineticTheoryModel)
with the coefficients of the tutorial (defaults below, as in its
turbulenceProperties.sediment).  Prints, per time, over the cells with
sediment (alpha > 0.01), in the dense column (alpha >= alphaMinFriction)
and in the dilute region (0.01 < alpha < alphaMinFriction, where the
frictional stress is 0): the sediment-volume-weighted mean of P_k,
P_f, nu_k, nu_f, and max Theta.

Usage: tpefStresses.py CASE [-e 0.8] [-phi 28.5] [-alphaMax 0.6]
"""
import argparse
import os
import sys

import numpy as np

sys.dont_write_bytecode = True
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "bin"))
from sphFoamFields import cellGeometry, readInternalField, timeFolders  # noqa: E402


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("case")
    ap.add_argument("-e", type=float, default=0.8)
    ap.add_argument("-phi", type=float, default=28.5)
    ap.add_argument("-alphaMax", type=float, default=0.6)
    ap.add_argument("-alphaMinFriction", type=float, default=0.5)
    ap.add_argument("-Fr", type=float, default=0.05)
    ap.add_argument("-eta", type=float, default=2)
    ap.add_argument("-p", type=float, default=5)
    ap.add_argument("-alphaDeltaMin", type=float, default=0.05)
    ap.add_argument("-rho", type=float, default=2500)
    a = ap.parse_args()

    C, V = cellGeometry(a.case)
    n = len(V)
    print("time region nCells Vsed[m3] meanPk[Pa] meanPf[Pa] meanNuK[m2/s] meanNuF[m2/s] maxTheta[m2/s2]")
    for t, name in timeFolders(a.case):
        if t == 0:
            continue
        d = os.path.join(a.case, name)
        if not os.path.exists(os.path.join(d, "Theta.sediment")):
            continue
        al = np.clip(readInternalField(os.path.join(d, "alpha.sediment"), n), 0, None)
        th = readInternalField(os.path.join(d, "Theta.sediment"), n)
        nut = readInternalField(os.path.join(d, "nut.sediment"), n)
        pf = np.where(al > a.alphaMinFriction,
                      a.Fr*np.maximum(al - a.alphaMinFriction, 0)**a.eta
                      / np.maximum(a.alphaMax - al, a.alphaDeltaMin)**a.p, 0.0)
        nuf = 0.5*pf/a.rho*np.sin(np.radians(a.phi))
        g0 = 1.0/(1.0 - np.minimum(al/a.alphaMax, 1 - 1e-6)**(1.0/3.0))
        pk = a.rho*al*(1 + 2*(1 + a.e)*al*g0)*th
        nuk = nut - nuf
        regions = {
            "all": al > 0.01,
            "dense": al >= a.alphaMinFriction,
            "dilute": (al > 0.01) & (al < a.alphaMinFriction),
        }
        for r, m in regions.items():
            w = (al*V)[m]
            if w.sum() <= 0:
                print("%g %s 0" % (t, r))
                continue
            mean = lambda f: float((f[m]*w).sum()/w.sum())  # noqa: E731
            print("%g %s %d %.4g %.4g %.4g %.4g %.4g %.4g"
                  % (t, r, m.sum(), w.sum(), mean(pk), mean(pf), mean(nuk), mean(nuf),
                     float(th[m].max())))


if __name__ == "__main__":
    main()
