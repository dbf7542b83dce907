#!/usr/bin/env python3
"""Linear acoustic modes of the mixture as mixtureCloud writes it
(doc/notes/steplimit.md section 1).

One Fourier mode of the SPH operators on a uniform lattice: the pressure
gradient sum_b V_b (P_a + P_b) gradW and the continuity/flux divergences
both have the symbol i*sigma (the same sigma: same kernel, same pair
sums), so the state y = (rho', alpha', u^f, u^s) evolves by
    (1 - alpha) rho'_t - rho alpha'_t = -(1 - alpha) rho i sigma u^f
    alpha'_t  = -alpha i sigma u^s
    u^f_t = -(c0^2/rho) i sigma rho'               - cf (u^f - u^s)
    u^s_t = -(c0^2/rho^s) i sigma rho' - (K/(alpha rho^s)) i sigma alpha'
                                                   + cs (u^f - u^s)
with K = dP^s/dalpha^s, cf = beta/((1-alpha) rho), cs = beta/(alpha rho^s).
Prints
 1. the frozen (beta = 0) and locked (beta -> inf) wave speeds against
    c0 + c_s, sqrt(c0^2 + c_s^2), max(c0, c_s) over a range of states;
 2. the growth per step of the code's leapfrog (predictor, evaluation,
    kick; drag backward Euler in both updates) for the bed state, as a
    function of omega = c_bound sigma dt for each candidate bound and drag
    rates from 0 to stiff, against water alone at the same omega.
Usage: python3 modes.py
"""
import numpy as np

def frozen2(c0, cs, alpha, r):
    """Largest eigenvalue c^2 of the drag-free system; r = rho^f/rho^s."""
    T = c0**2*(1 + r*alpha/(1 - alpha)) + cs**2
    D = c0**2*cs**2
    return 0.5*T + np.sqrt(0.25*T*T - D)

def locked2(c0, cs, alpha, r):
    """c^2 of the system with u^f = u^s (infinite drag)."""
    rhom = alpha + (1 - alpha)*r          # in units of rho^s
    return (c0**2*r/(1 - alpha) + cs**2*alpha)/rhom

def rates(y, c0, K, alpha, rho, rhoS):
    """Explicit rates of (rho', alpha', uf, us) for sigma = 1 (drag not
    included: taken implicitly by the velocity update)."""
    drho, dal, uf, us = y
    a_t = -alpha*1j*us
    rho_t = (-(1 - alpha)*rho*1j*uf + rho*a_t)/(1 - alpha)
    af = -(c0**2/rho)*1j*drho
    as_ = -(c0**2/rhoS)*1j*drho - (K/(alpha*rhoS))*1j*dal
    return np.array([rho_t, a_t, af, as_])

def update(y, r, dt, cf, cs):
    """advanceFields: f + dt r, velocities through the implicit drag."""
    out = y + dt*r
    Af, As = y[2] + dt*r[2], y[3] + dt*r[3]
    p, q = dt*cf, dt*cs
    det = 1 + p + q
    out[2] = (Af*(1 + q) + As*p)/det
    out[3] = (As*(1 + p) + Af*q)/det
    return out

def growth(dt, c0, K, alpha, rho, rhoS, beta):
    """Spectral radius of leapfrog's step map on (y^n, r^n)."""
    cf = beta/((1 - alpha)*rho)
    cs = beta/(alpha*rhoS)
    M = np.zeros((8, 8), complex)
    for j in range(8):
        e = np.zeros(8, complex); e[j] = 1
        y, r = e[:4], e[4:]
        yp = update(y, r, dt, cf, cs)
        r1 = rates(yp, c0, K, alpha, rho, rhoS)
        y1 = update(y, 0.5*(r + r1), dt, cf, cs)
        M[:4, j] = y1; M[4:, j] = r1
    return max(abs(np.linalg.eigvals(M)))

if __name__ == "__main__":
    r = 1000/2500.
    print("1. wave speeds / c0 (c0 = 1); r = rho^f/rho^s = %.2f" % r)
    print("alpha  c_s | frozen  locked | c0+c_s  sqrt(c0^2+c_s^2)  max")
    worst = 0
    for alpha in [0.01, 0.1, 0.3, 0.5, 0.55, 0.58, 0.6]:
        for cs in [0, 0.1, 0.3, 0.475, 1, 3, 40]:
            fz, lk = np.sqrt(frozen2(1, cs, alpha, r)), np.sqrt(locked2(1, cs, alpha, r))
            worst = max(worst, lk/fz)
            if cs in (0, 0.475, 3) or alpha in (0.55,):
                print("%.2f %5.3f | %6.3f %6.3f | %6.3f %6.3f %6.3f"
                      % (alpha, cs, fz, lk, 1 + cs, np.sqrt(1 + cs**2), max(1, cs)))
    print("largest locked/frozen over the grid: %.4f (<= 1: sub-characteristic)" % worst)
    # a dense grid for the sub-characteristic check
    A, C, R = np.meshgrid(np.linspace(1e-3, 0.65, 131), np.linspace(0, 50, 501),
                          np.linspace(0.3, 1.0, 8))
    print("dense grid: max locked/frozen = %.6f" % np.max(np.sqrt(locked2(1, C, A, R)/frozen2(1, C, A, R))))

    print("\n2. leapfrog growth per step, the side-by-side's bed: alpha 0.55,"
          " c0 9.9, c_s 4.7 m/s")
    c0, csv, alpha, rho, rhoS = 9.9, 4.7, 0.55, 1000., 2500.
    K = rhoS*csv**2
    bounds = {"c0+c_s": c0 + csv, "frozen": np.sqrt(frozen2(c0, csv, alpha, rho/rhoS)),
              "sqrt(c0^2+c_s^2)": np.hypot(c0, csv), "max": max(c0, csv)}
    print("speeds: " + ", ".join("%s %.3f" % kv for kv in bounds.items()))
    for omega in [0.2, 0.4, 0.6]:
        gw = growth(omega/c0, c0, 0, 1e-9, rho, rhoS, 0)   # water alone (alpha -> 0)
        print("omega %.1f  water alone: |mu|-1 = %.2e" % (omega, gw - 1))
        for name, c in bounds.items():
            dt = omega/c
            g = [growth(dt, c0, K, alpha, rho, rhoS, b) - 1 for b in [0, 1e3, 1e4, 1e5, 1e6, 1e8]]
            print("   %-17s dt c0 sigma %.3f: |mu|-1 at beta 0,1e3,1e4,1e5,1e6,1e8: %s"
                  % (name, dt*c0, " ".join("%.2e" % x for x in g)))

    print("\n3. over states: the largest ratio (growth - 1)/(water's - 1) at"
          " the same omega = c sigma dt, c the frozen bound, drag 0..stiff")
    worst = {}
    for omega in [0.2, 0.4]:
        gw = growth(omega/c0, c0, 0, 1e-9, rho, rhoS, 0) - 1
        for alpha in [0.05, 0.3, 0.5, 0.55, 0.6]:
            for csr in [0, 0.2, 0.475, 1, 3]:
                K = rhoS*(csr*c0)**2
                c = np.sqrt(frozen2(c0, csr*c0, alpha, rho/rhoS))
                for beta in [0, 1e2, 1e3, 1e4, 1e5, 1e6, 1e8]:
                    g = growth(omega/c, c0, K, alpha, rho, rhoS, beta) - 1
                    key = omega
                    if g/gw > worst.get(key, (-1e9,))[0]:
                        worst[key] = (g/gw, alpha, csr, beta)
    for omega, w in worst.items():
        print("omega %.1f: worst ratio %.4f at alpha %.2f, c_s/c0 %.3f, beta %g" % ((omega,) + w))
