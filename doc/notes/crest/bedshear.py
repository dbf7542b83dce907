#!/usr/bin/python3
"""bedshear.py CASE dp c0 [alpha] [t0] [t1]: the along-bed force the water
particles (alpha^s < 0.3) exert across the bed surface on the bed particles
(alpha^s >= 0.3) near the crest, per unit bed length [Pa], from the written
particle fields (doc/notes/crest.md).  Per pair, as mixtureCloud's water
terms (2D cubic spline, h = 1.2 dp, eta^2 = 0.01 h^2; the force on a's water
is m_a times the pair's viscous acceleration: dudt carries viscous/alpha^f,
the water mass is alpha^f m_a):
  artificial  -m_a m_b Pi_ab F r_ab, Pi = -alpha c0 h u.r/(r^2+eta^2)/rho_ab (u.r<0)
  Morris(nu)  m_a m_b 4 nu r^2 F u_ab/((rho_a+rho_b)(r^2+eta^2))
  Smagorinsky nu_t = (0.12 dp)^2 sqrt(2 D:D) of the water, Morris form, pair mean
  pressure    -m_a m_b (p_a+p_b)/(rho_a rho_b) F r_ab  (the SPH pair force)
Crest window: the bed particles within +-win of the crest's x (highest bed
particle over 0.3-0.7 m) with a water neighbour.  Also the overflow's depth h
and mean speed U above the window, the log-law and Manning bed shear stress
of that flow (k_s = 2.5 d, Manning-Strickler n = d^(1/6)/21.1), Shields'
numbers theta = tau/((rho_s - rho) g d) and the critical theta_c of Soulsby &
Whitehouse (1997)."""
import os, sys
import numpy as np
from scipy.spatial import cKDTree
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)),
                                "..", "..", "..", "bin"))
import sphParticleSeries as ps

case = sys.argv[1]
dp = float(sys.argv[2]); c0 = float(sys.argv[3])
alphaAV = float(sys.argv[4]) if len(sys.argv) > 4 else 0.05
t0 = float(sys.argv[5]) if len(sys.argv) > 5 else 0.5
t1 = float(sys.argv[6]) if len(sys.argv) > 6 else 3.0
win = float(os.environ.get("CREST_WINDOW", "0.05"))  # half-width [m]
h = 1.2*dp; eta2 = 0.01*h*h; norm = 10/(7*np.pi*h*h)
rhoW, rhoS, d, nu, g = 1000.0, 2500.0, 3e-4, 1e-6, 9.81
kappa, ks = 0.41, 2.5*d
Dstar = d*((rhoS/rhoW - 1)*g/nu**2)**(1/3)
thetaC = 0.30/(1 + 1.2*Dstar) + 0.055*(1 - np.exp(-0.020*Dstar))
tauC = thetaC*(rhoS - rhoW)*g*d
nMan = d**(1/6)/21.1

def F(r):
    q = r/h
    dw = np.where(q < 1, -3*q + 2.25*q*q, -0.75*(2 - q)**2)
    return norm*dw/(h*r)

print("# dp %g c0 %g alpha %g h %g; nu_art = alpha h c0/8 = %.3g m2/s (%.0f x nu)"
      % (dp, c0, alphaAV, h, alphaAV*h*c0/8, alphaAV*h*c0/8/nu))
print("# D* %.2f theta_c %.4f tau_c %.3f Pa; Manning n %.4f" % (Dstar, thetaC, tauC, nMan))
print("# t x_crest crest nBed | tau_art tau_lam tau_sgs tau_p [Pa] | h_o U nut_mean"
      " | tau_log tau_Man | theta_art theta_log | Ux_bed")
rows = []
for t, f in ps.entries(case):
    if t < t0 - 1e-9 or t > t1 + 1e-9: continue
    x, a = ps.read(f)
    X = x[:, :2]; al = a["alpha.sediment"]; U = a["U"][:, :2]
    m = a["mass"]; rho = a["rho"]; p = a["p"]; V = m/rho
    bed = al >= 0.3
    xb = X[bed]
    inDam = (xb[:, 0] > 0.3) & (xb[:, 0] < 0.7)
    if not inDam.any(): continue
    top = np.argmax(np.where(inDam, xb[:, 1], -1))
    xc, crest = xb[top, 0], xb[top, 1]
    tree = cKDTree(X)
    pairs = tree.query_pairs(2*h, output_type="ndarray")
    i, j = pairs[:, 0], pairs[:, 1]
    # orient every interface pair a = bed, b = water
    inter = bed[i] != bed[j]
    i, j = i[inter], j[inter]
    swap = ~bed[i]
    A = np.where(swap, j, i); B = np.where(swap, i, j)
    sel = np.abs(X[A, 0] - xc) <= win
    A, B = A[sel], B[sel]
    rab = X[A] - X[B]; r2 = (rab**2).sum(1); r = np.sqrt(r2)
    Fr = F(r)
    uab = U[A] - U[B]; ur = (uab*rab).sum(1)
    rhoAB = 0.5*(rho[A] + rho[B])
    Pi = np.where(ur < 0, -alphaAV*c0*h*ur/(r2 + eta2)/rhoAB, 0)
    fArt = (-m[A]*m[B]*Pi*Fr)[:, None]*rab
    kLam = m[A]*m[B]*4*r2*Fr/((rho[A] + rho[B])*(r2 + eta2))
    fLam = (kLam*nu)[:, None]*uab
    fP = (-m[A]*m[B]*(p[A] + p[B])/(rho[A]*rho[B])*Fr)[:, None]*rab
    # Smagorinsky of the water particles (velocity gradient from the fluid
    # neighbours only)
    water = ~bed
    Ii, Jj = pairs[:, 0], pairs[:, 1]
    rr = X[Ii] - X[Jj]; rn = np.sqrt((rr**2).sum(1)); FF = F(rn)
    G = np.zeros((len(X), 2, 2))
    du = U[Jj] - U[Ii]
    gW = FF[:, None]*rr
    np.add.at(G, Ii, V[Jj, None, None]*gW[:, :, None]*du[:, None, :])
    np.add.at(G, Jj, V[Ii, None, None]*(-gW)[:, :, None]*(-du)[:, None, :])
    D = 0.5*(G + G.transpose(0, 2, 1))
    S = np.sqrt(2*(D**2).sum((1, 2)))
    nut = (0.12*dp)**2*S
    nutAB = 0.5*(nut[A] + nut[B])
    fSgs = (kLam*nutAB)[:, None]*uab
    L = 2*win
    tauArt, tauLam, tauSgs, tauP = (-fArt[:, 0].sum()/L, -fLam[:, 0].sum()/L,
                                    -fSgs[:, 0].sum()/L, -fP[:, 0].sum()/L)
    # minus: f is the force on the bed particle a from b with the sign of
    # a's acceleration; the sums are the force ON the bed (positive: downstream)
    tauArt, tauLam, tauSgs, tauP = -tauArt, -tauLam, -tauSgs, -tauP
    # overflow above the window
    over = water & (np.abs(X[:, 0] - xc) <= win) & (X[:, 1] > crest)
    if over.sum() > 2:
        hO = X[over, 1].max() - crest + 0.5*dp
        Uo = U[over, 0].mean()
        nutO = nut[over].mean()
    else:
        hO, Uo, nutO = 0, 0, 0
    if hO > 0 and Uo > 0:
        ustar = kappa*Uo/np.log(11*hO/ks)
        tauLog = rhoW*ustar**2
        tauMan = rhoW*g*nMan**2*Uo**2/hO**(1/3)
    else:
        tauLog = tauMan = 0
    bw = bed & (np.abs(X[:, 0] - xc) <= win)
    uxBed = a["U.sediment"][bw, 0].mean()
    den = (rhoS - rhoW)*g*d
    rows.append((t, tauArt, tauLam, tauSgs, tauP, hO, Uo, tauLog, tauMan))
    print("%.1f %.3f %.4f %3d | %7.2f %6.3f %6.2f %8.2f | %.4f %.3f %.2e | %5.2f %5.2f | %6.1f %5.2f | %.4f"
          % (t, xc, crest, len(set(A)), tauArt, tauLam, tauSgs, tauP, hO, Uo, nutO,
             tauLog, tauMan, tauArt/den, tauLog/den, uxBed))
R = np.array(rows)
if len(R):
    for lo, hi in ((0.5, 1.0), (1.0, 3.0)):
        s = (R[:, 0] >= lo - 1e-9) & (R[:, 0] <= hi + 1e-9)
        if s.any():
            mm = R[s].mean(0)
            print("# mean %.1f-%.1f s: tau_art %.2f tau_lam %.4f tau_sgs %.2f tau_p %.2f"
                  " h_o %.4f U %.3f tau_log %.2f tau_Man %.2f; art/log %.1f art/sgs %.1f"
                  % (lo, hi, mm[1], mm[2], mm[3], mm[4], mm[5], mm[6], mm[7], mm[8],
                     mm[1]/mm[7] if mm[7] else np.nan, mm[1]/mm[3] if mm[3] else np.nan))
