#!/usr/bin/python3
"""tpefCurrent.py: where twoPhaseEulerFoam's dilute sediment is (column top or current).

Reads <case>/<t>/alpha.sediment (ascii, a structured NX x NY mesh of the
0.5 x 0.1 m tank) and prints per time: the share of the sediment in cells with
alpha < 0.5; of it, in cells above a dense (alpha >= 0.5) cell of the same column
(the settling column's top interface); the share at x > 0.13 m (and below 0.5
there), the mean alpha of its cells with alpha > 0.05, and the current's
thickness (height of the cells with alpha > 0.05, mean over 0.13 m .. front -
0.01 m) and front (last column at least 2.5 mm high).

Usage: doc/notes/dilute/tpefCurrent.py CASE NX NY
"""
import re
import sys

import numpy as np


def read(case, t, nx, ny):
    s = open("%s/%s/alpha.sediment" % (case, t)).read()
    i = s.index("internalField")
    m = re.search(r"\n(\d+)\n\(", s[i:])
    n = int(m.group(1))
    st = i + m.end()
    return np.array(s[st:].split(")")[0].split(), float)[:n].reshape(ny, nx)


def main():
    case, nx, ny = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
    dx = 0.5/nx
    xs = (np.arange(nx) + 0.5)*dx
    X = np.tile(xs, (ny, 1))
    for t in ["0.1", "0.3", "0.5", "1"]:
        try:
            a = read(case, t, nx, ny)
        except OSError:
            continue
        tot = a.sum()
        dil = a < 0.5
        above = np.zeros_like(a, bool)
        for j in range(1, ny):
            above[j] = np.any(a[:j] >= 0.5, axis=0)
        cur = X > 0.13
        h = ((a > 0.05)*dx).sum(axis=0)
        front = xs[h >= 0.0025].max() + dx/2 if (h >= 0.0025).any() else 0
        sel = (xs > 0.13) & (xs < front - 0.01)
        print("%s dilute %.3f; above dense %.3f; x>0.13 %.3f (alpha<0.5 %.3f), mean alpha %.3f; "
              "thickness %.4f m; front %.4f m"
              % (t, a[dil].sum()/tot, a[dil & above].sum()/tot, a[cur].sum()/tot, a[cur & dil].sum()/tot,
                 a[cur & (a > 0.05)].mean() if (cur & (a > 0.05)).any() else 0,
                 h[sel].mean() if sel.any() else 0, front))


if __name__ == "__main__":
    main()
