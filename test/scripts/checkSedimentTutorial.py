#!/usr/bin/python3
"""Checks a finished short run of a sediment tutorial (test/scripts/
sedimentTutorialsShort): it completed, stayed bounded and conserved.

  - the solver log ends with End and reports no removed particle;
  - every written .vtp (VTK's reader) has the seeded particle count, finite
    fields, alpha.sediment within [0, alphaMax] and every particle inside
    the mesh's bounding box (no particle through a wall);
  - the restart state of each written time is complete and finite
    (sphState.py), its alpha.sediment within [0, alphaMax];
  - sediment volume: the sum of the particles' s in the last state is within
    0.1 % of the volume the solver reports after seeding, and so is the
    volume the solver reports clipped (alpha^s kept within [0, alphaMax]);
  - water mass: the sum of m^f is the same in every written state (relative
    1e-12; the conservative form keeps each particle's m^f).
Also runs bin/sphSedimentMeasure on the case (the tutorials' own post-
processing) and checks that its balances agree with the state.

Usage: checkSedimentTutorial.py CASE ALPHAMAX
Not executable on purpose: test/scripts/sedimentTutorialsShort calls it.
"""
import json, os, re, subprocess, sys
import numpy as np
import vtk
from vtk.util.numpy_support import vtk_to_numpy

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import sphState  # noqa: E402

case, alphaMax = sys.argv[1], float(sys.argv[2])
failures = []


def check(cond, what):
    print(("ok   " if cond else "FAIL ") + what)
    if not cond:
        failures.append(what)


log = open(os.path.join(case, "log.sphSedimentFoam")).read()
check(re.search(r"^End\s*$", log, re.M) is not None, "solver log ends with End")
m = re.search(r"fluid particles\s+(\d+) \(removed (\d+)\)", log)
check(m is not None and m.group(2) == "0", "no particle removed (%s)" % (m.group(0) if m else "?"))
nSeeded = int(m.group(1)) if m else -1
m = re.search(r"sediment \S+: volume (\S+) in (\d+) particles", log)
V0 = float(m.group(1)) if m else float("nan")
check(m is not None, "initial sediment volume %g reported" % V0)

# Mesh bounding box from the blockMesh vertices (macros expanded by foamDictionary)
expanded = subprocess.run(["foamDictionary", "-expand", os.path.join(case, "system", "blockMeshDict")],
                          capture_output=True, text=True).stdout
verts = np.array([[float(v) for v in p.split()] for p in
                  re.findall(r"\(\s*([-0-9.eE+]+ [-0-9.eE+]+ [-0-9.eE+]+)\s*\)",
                             re.search(r"^vertices\s+\((.*)\);", expanded, re.M).group(1))])
lo, hi = verts.min(axis=0), verts.max(axis=0)

series = json.load(open(os.path.join(case, "VTK", "sphCloud.vtp.series")))["files"]
check(len(series) >= 3, "%d times written" % len(series))
for f in series:
    r = vtk.vtkXMLPolyDataReader()
    r.SetFileName(os.path.join(case, "VTK", f["name"]))
    r.Update()
    d = r.GetOutput()
    pd = d.GetPointData()
    x = vtk_to_numpy(d.GetPoints().GetData()).astype(float)
    a = vtk_to_numpy(pd.GetArray("alpha.sediment")).astype(float)
    finite = all(np.isfinite(vtk_to_numpy(pd.GetArray(i))).all() for i in range(pd.GetNumberOfArrays()))
    check(len(x) == nSeeded and finite, "t = %g: %d particles, all fields finite" % (f["time"], len(x)))
    check(a.min() >= 0 and a.max() <= alphaMax,
          "t = %g: alpha.sediment in [%.4g, %.4g] within [0, %g]" % (f["time"], a.min(), a.max(), alphaMax))
    inside = ((x[:, :2] >= lo[:2]) & (x[:, :2] <= hi[:2])).all()
    check(inside, "t = %g: every particle inside the walls [%s, %s]" % (f["time"], lo[:2], hi[:2]))

times = sorted((d for d in os.listdir(case) if re.match(r"^[0-9.eE+-]+$", d) and d != "0"
                and os.path.isdir(sphState.folder(case, d))), key=float)
check(len(times) >= 2, "states written at %s" % times)
masses = []
for tm in times:
    s = sphState.state(case, tm)
    n = int(s["nFluid"])
    a = sphState.field(case, tm, "alpha.sediment")[:n]
    sv = sphState.field(case, tm, "sedimentVolume")[:n]
    mf = sphState.field(case, tm, "waterMass")[:n]
    check(np.isfinite(a).all() and a.min() >= 0 and a.max() <= alphaMax,
          "state %s: alpha.sediment finite, within [0, %g]" % (tm, alphaMax))
    clipped = float(s.get("clippedVolume", "0"))
    check(abs(clipped) < 1e-3 * V0, "state %s: clipped volume %.3g (rel. %.1e)" % (tm, clipped, clipped / V0))
    masses.append(mf.sum())
    last = sv.sum()
# The conservative form moves sediment by antisymmetric pair fluxes (exact
# to round-off); only the clipping of alpha^s to [0, alphaMax] changes the
# total, and the solver reports that volume. Measured on siltedDamBreak at
# dp 0.03 m in 0.1 s: +5.8e-4 before commit 666d360 (sediment shear rate
# from the grain skeleton only), +1.0e-8 after it (clipped volume 2e-16);
# the bound below is the 0.1 % a sediment budget of a tutorial may be off.
check(abs(last / V0 - 1) < 1e-3, "sediment volume %.10g at the end, %.10g after seeding (rel. %.1e)"
      % (last, V0, last / V0 - 1))
drift = max(abs(mm / masses[0] - 1) for mm in masses)
check(drift < 1e-12, "water mass %.12g, drift over the written states %.1e" % (masses[0], drift))

out = subprocess.run([os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "bin",
                      "sphSedimentMeasure"), "-case", case], capture_output=True, text=True)
check(out.returncode == 0, "sphSedimentMeasure runs: " + (out.stdout + out.stderr).strip()[-200:])
if out.returncode == 0:
    meas = np.loadtxt(os.path.join(case, "postProcessing", "sphSedimentMeasure", "measures.dat"), ndmin=2)
    check(np.isfinite(meas[-1, 1:5]).all() and abs(meas[-1, 9] / last - 1) < 1e-7,
          "sphSedimentMeasure: fronts and crest finite, sediment volume equals the state's")

print("%d failures" % len(failures))
sys.exit(1 if failures else 0)
