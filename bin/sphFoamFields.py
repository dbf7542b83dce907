"""sphFoamFields: read OpenFOAM ASCII volField files and a case's time folders.

Used by bin/sphSideBySide (and usable on any case written with
`writeFormat ascii`): the internal field of a volScalarField or
volVectorField as a numpy array, the numeric time folders of a case, and the
cell centres and volumes of a case's mesh (from OpenFOAM's own
`postProcess -func writeCellCentres / writeCellVolumes`, run when missing).
"""
import os
import re
import subprocess

import numpy as np

_number = r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?"


def readInternalField(path, nCells=None):
    """Internal field of an ASCII volScalarField/volVectorField file.

    Returns an array of shape (nCells,) or (nCells, 3).  A `uniform` field
    needs nCells.
    """
    with open(path) as f:
        text = f.read()
    m = re.search(r"\binternalField\s+(nonuniform|uniform)\s+", text)
    if not m:
        raise ValueError("%s: no internalField" % path)
    rest = text[m.end():]
    if m.group(1) == "uniform":
        if nCells is None:
            raise ValueError("%s: uniform internalField needs the cell count" % path)
        if rest.startswith("("):
            v = [float(x) for x in re.match(r"\(([^)]*)\)", rest).group(1).split()]
            return np.tile(np.array(v), (nCells, 1))
        return np.full(nCells, float(re.match(_number, rest).group(0)))

    # nonuniform List<scalar|vector> N ( ... )
    lm = re.match(r"List<(\w+)>\s*(\d+)\s*\(", rest)
    if not lm:
        raise ValueError("%s: cannot read the nonuniform list (binary format?)" % path)
    kind, n = lm.group(1), int(lm.group(2))
    body = rest[lm.end():]
    end = body.find("\n)")
    if end < 0:
        end = body.rfind(")")
    body = body[:end]
    if kind == "scalar":
        values = np.array(body.split(), dtype=float)
        shape = (n,)
    elif kind == "vector":
        values = np.array(body.replace("(", " ").replace(")", " ").split(), dtype=float)
        shape = (n, 3)
    else:
        raise ValueError("%s: List<%s> not supported" % (path, kind))
    if values.size != np.prod(shape):
        raise ValueError("%s: expected %d %s values, read %d" % (path, n, kind, values.size))
    return values.reshape(shape)


def timeFolders(case):
    """Numeric time folder names of a case, sorted by value: [(t, name)]."""
    out = []
    for name in os.listdir(case):
        if not os.path.isdir(os.path.join(case, name)):
            continue
        try:
            out.append((float(name), name))
        except ValueError:
            pass
    return sorted(out)


def cellGeometry(case):
    """Cell centres (n, 3) and volumes (n,) of a case's mesh.

    Runs OpenFOAM's writeCellCentres and writeCellVolumes function objects
    on the first time folder if their output is missing there.
    """
    t0 = timeFolders(case)[0][1]
    cPath = os.path.join(case, t0, "C")
    vPath = os.path.join(case, t0, "V")
    for func, path in (("writeCellCentres", cPath), ("writeCellVolumes", vPath)):
        if not os.path.exists(path):
            subprocess.run(
                ["postProcess", "-case", case, "-func", func, "-time", t0],
                check=True, stdout=subprocess.DEVNULL, stderr=subprocess.STDOUT)
    return readInternalField(cPath), readInternalField(vPath)
