#!/usr/bin/python3
"""frontOf.py: deposit front of ONE case on its own mesh, as bin/sphSideBySide defines it.

x_f = the right edge of the last column of cells with h >= fraction*h0,
h(x) = (1/alpha0) sum_j alpha_j dy_j, alpha0 and h0 given (those of the
5 mm reference: 0.53 and 0.05 m), so that runs on other meshes (or other
particle sizes projected on the same mesh) are measured with the same
threshold in metres.  Prints time and x_f for each fraction.

Usage: frontOf.py CASE [-alpha0 0.53] [-h0 0.05] [-fractions 0.02 0.05 0.1 0.2]
"""
import argparse
import importlib.machinery
import importlib.util
import os
import sys

sys.dont_write_bytecode = True
binDir = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "bin")
sys.path.insert(0, binDir)
loader = importlib.machinery.SourceFileLoader("sbs", os.path.join(binDir, "sphSideBySide"))
spec = importlib.util.spec_from_loader("sbs", loader)
sbs = importlib.util.module_from_spec(spec)
loader.exec_module(sbs)
from sphFoamFields import cellGeometry, readInternalField, timeFolders  # noqa: E402


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("case")
    ap.add_argument("-field", default="alpha.sediment")
    ap.add_argument("-alpha0", type=float, default=0.53)
    ap.add_argument("-h0", type=float, default=0.05)
    ap.add_argument("-fractions", type=float, nargs="+", default=[0.02, 0.05, 0.1, 0.2])
    a = ap.parse_args()
    C, V = cellGeometry(a.case)
    mesh = sbs.ColumnMesh(C, V)
    print("time " + " ".join("front_%g" % f for f in a.fractions))
    for t, name in timeFolders(a.case):
        path = os.path.join(a.case, name, a.field)
        if not os.path.exists(path):
            continue
        h = mesh.height(readInternalField(path, len(V)), a.alpha0)
        print("%g " % t + " ".join("%.4f" % mesh.front(h, f*a.h0) for f in a.fractions))


if __name__ == "__main__":
    main()
