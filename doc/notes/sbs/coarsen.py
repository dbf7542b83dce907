#!/usr/bin/python3
"""coarsen.py: average a field of a fine structured 2D blockMesh case onto the 5 mm mesh.

For the mesh study of the reference (doc/notes/sbs.md): twoPhaseEulerFoam on
2.5 mm cells (200 x 40), its alpha.sediment averaged over each 2 x 2 block
onto the tutorial's 5 mm mesh (100 x 20; one block, cell = i + nx j), written
into a copy of a 5 mm case (TEMPLATE: its time folders' field files give the
header and boundary), so that sphCompareFields and bin/sphSideBySide compare
it with the other runs.

Usage: coarsen.py FINE TEMPLATE OUT [-field alpha.sediment] [-nx 100 -ny 20 -r 2]
"""
import argparse
import os
import re
import shutil
import sys

import numpy as np

sys.dont_write_bytecode = True
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "bin"))
from sphFoamFields import readInternalField, timeFolders  # noqa: E402


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("fine")
    ap.add_argument("template")
    ap.add_argument("out")
    ap.add_argument("-field", default="alpha.sediment")
    ap.add_argument("-nx", type=int, default=100)
    ap.add_argument("-ny", type=int, default=20)
    ap.add_argument("-r", type=int, default=2)
    a = ap.parse_args()
    nx, ny, r = a.nx, a.ny, a.r
    if os.path.exists(a.out):
        shutil.rmtree(a.out)
    os.makedirs(a.out)
    for d in ("constant", "system"):
        shutil.copytree(os.path.join(a.template, d), os.path.join(a.out, d))
    tmpl = dict((t, n) for t, n in timeFolders(a.template))
    for t, name in timeFolders(a.fine):
        src = os.path.join(a.fine, name, a.field)
        if not os.path.exists(src) or t not in tmpl:
            continue
        f = readInternalField(src, nx*r*ny*r).reshape(ny*r, nx*r)
        c = f.reshape(ny, r, nx, r).mean(axis=(1, 3)).ravel()
        text = open(os.path.join(a.template, tmpl[t], a.field)).read()
        body = "internalField   nonuniform List<scalar> \n%d\n(\n%s\n)\n;" % (
            len(c), "\n".join("%.8g" % v for v in c))
        text = re.sub(r"internalField\s+(uniform\s+[^;]+|nonuniform\s+List<scalar>\s*\d+\s*\([^)]*\))\s*;",
                      lambda m: body, text, count=1, flags=re.S)
        os.makedirs(os.path.join(a.out, tmpl[t]), exist_ok=True)
        open(os.path.join(a.out, tmpl[t], a.field), "w").write(text)
        print("t = %g: %s -> %d cells, sum alpha V ratio %.6f" % (t, name, len(c), c.sum()/f.sum()*r*r))


if __name__ == "__main__":
    main()
