#!/usr/bin/python3
"""The balance of D p_e/Dt = -M |D| tan(psi) + div(c_v grad p_e) in
application II's bed at time T, estimated from the written particle fields
(doc/notes/drained/runCase.sh's dense dilatant setting): for the face
column (x in (X - DP, X)) and 0.1 m behind it, lower half of the bed, the
means of |D| (sqrt(2 D:D) of the deviatoric SPH gradient of u^s over the
skeleton neighbours, cubic spline, h = 1.2 dp), tan(psi) = K (alpha^s -
alphaC/(1 + b I)) (I of the effective stress), the drained modulus
M_d = alpha^s P_c'(e) at the drained P^s, the source -M_d |D| tan(psi),
and the quasi-steady suction that a source of that strength holds against
drainage to a face DP away, |D| tan(psi) DP^2/(k/eta) (independent of M).

With RATIO (swellingRatio) also the modulus of the critical-state rule at
the effective stress, M_s = alpha^s P_c'(P_c^-1(sigma'))/RATIO (the swelling
line: sigma' below sigma'_c), its source, and the drainage rate a suction
p_e would have over the bed's depth L = 0.12 m, c_v p_e pi^2/(4 L^2).

Usage: sourceBalance.py CASE T [X 1.52] [DP 0.0125] [RATIO]"""
import os, sys
import numpy as np
from scipy.spatial import cKDTree
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "bin"))
import sphParticleSeries  # noqa: E402

case, t = sys.argv[1], float(sys.argv[2])
X = float(sys.argv[3]) if len(sys.argv) > 3 else 1.52
DP = float(sys.argv[4]) if len(sys.argv) > 4 else 0.0125
ratio = float(sys.argv[5]) if len(sys.argv) > 5 else 0
H = 0.12
rhoS, d, mu = 2500.0, 3e-4, 1e-3
K, alphaC, b, maxTan = 4.09, 0.585, 0.31, 0.5
Fr, eta, p, aMin, aMax, cStar = 1000.0, 2.0, 5.0, 0.5, 0.64, 10.0
h = 1.2*DP

def Pc(a):
    x = np.maximum(a - aMin, 0)
    return Fr*x**eta/np.maximum(aMax - a, 0.01)**p

def dPc(a):
    x = np.maximum(a - aMin, 1e-300)
    return Pc(a)*(eta/x + p/np.maximum(aMax - a, 0.01))

# the stiffness limit: modulus <= rhoS c*^2 (the law continued linearly)
def modulusAtPressure(P):
    lo, hi = np.full_like(P, aMin), np.full_like(P, aMax - 0.01)
    for _ in range(60):
        mid = 0.5*(lo + hi)
        big = Pc(mid) > P
        hi = np.where(big, mid, hi); lo = np.where(big, lo, mid)
    return np.minimum(dPc(hi), rhoS*cStar**2)

def gradW(r, q):
    s = 10/(7*np.pi*h*h)
    g = np.where(q < 1, s*(-3*q + 2.25*q*q), np.where(q < 2, -0.75*s*(2 - q)**2, 0))
    return g/h

path = [pp for tp, pp in sphParticleSeries.entries(case) if abs(tp - t) < 1e-6][0]
x, f = sphParticleSeries.read(path)
a, us, Ps = f["alpha.sediment"], f["U.sediment"], f["p.sediment"]
pe = f.get("porePressureExcess.sediment", np.zeros_like(a))
V = f["mass"]/f["rho"]   # mixture particle volume (approximately dp^2)
xy = x[:, :2]
tree = cKDTree(xy)
for label, x0, x1 in (("face column", X - DP, X), ("0.1 m behind", X - 0.1 - DP, X - 0.1)):
    m = np.where((xy[:, 0] > x0) & (xy[:, 0] < x1) & (xy[:, 1] < 0.5*H) & (a >= 0.3))[0]
    D, tp, src, hold, Md, Ms, srcS, drainS = [], [], [], [], [], [], [], []
    for i in m:
        G = np.zeros((2, 2))
        for j in tree.query_ball_point(xy[i], 2*h):
            if j == i or a[j] < aMin:
                continue
            r = xy[i] - xy[j]; rr = np.linalg.norm(r); q = rr/h
            gw = gradW(r, q)*r/rr
            G += DP*DP*np.outer(gw, us[j, :2] - us[i, :2])
        S = 0.5*(G + G.T); S -= 0.5*np.trace(S)*np.eye(2)
        magD = np.sqrt(2*np.sum(S*S))
        sig = max(Ps[i] - pe[i], 1e-9)
        I = magD*d/np.sqrt(sig/rhoS)
        tpsi = np.clip(K*(a[i] - alphaC/(1 + b*I)), -maxTan, maxTan)
        M = a[i]*modulusAtPressure(np.array([Ps[i]]))[0]
        beta0 = 150*a[i]**2*mu/((1 - a[i])*d*d)
        kEta = (1 - a[i])**2/beta0
        D.append(magD); tp.append(tpsi); Md.append(M)
        src.append(-M*magD*tpsi)
        hold.append(-magD*tpsi*DP*DP/kEta)
        if ratio > 0:
            MS = a[i]*modulusAtPressure(np.array([sig]))[0]/ratio
            Ms.append(MS); srcS.append(-MS*magD*tpsi)
            drainS.append(MS*kEta*pe[i]*np.pi**2/(4*0.12**2))
    print("%s t %.3g: n %d  |D| %.4f 1/s  tan(psi) %.3f  M_d %.3g Pa  source %.3g Pa/s  quasi-steady suction %.0f Pa  (p_e %.0f, P^s %.0f)"
          % (label, t, len(m), np.mean(D), np.mean(tp), np.mean(Md), np.mean(src), np.mean(hold), pe[m].mean(), Ps[m].mean()))
    if ratio > 0:
        print("    swelling line: M_s %.3g Pa  source %.3g Pa/s  c_v %.3g m2/s  drainage of p_e over L 0.12 m %.3g Pa/s"
              % (np.mean(Ms), np.mean(srcS), np.mean(Ms)*kEta, np.mean(drainS)))
