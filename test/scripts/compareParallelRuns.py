#!/usr/bin/python3
"""Compare a parallel sphSedimentFoam run with the serial run of the same case
(used by test/scripts/parallelMatchesSerial).

Usage: compareParallelRuns.py SERIAL PARALLEL DP [--restart]

Checks, printing every measured difference:
- the sphFront and sphBalances series of postProcessing/: same times, same
  particle counts, values within the tolerances below;
- the particles of the last write: the processors' vtp files together hold
  as many particles as the serial run, each id once, the same total mass;
  the reconstructed view (VTK/<cloud>_<index>.pvtp) reads as all of them;
- the mesh fields of the last write (reconstructPar) match the serial ones.
With --restart PARALLEL is a restarted run compared with the uninterrupted
parallel run SERIAL (its series start at the restart time).

Tolerances.  The parallel run evaluates the same sums as the serial one in
another order (neighbour lists, particle storage), so the two differ by
round-off (1e-16 relative) amplified by the flow over the run.  A wrong
halo, a lost or duplicated particle or a wrong reduction changes the front
by O(dp) and the balances by O(1/N) (one particle in N, here >= 1e-4):
- front positions: |difference| <= 1e-3 dp;
- balance columns: |difference| <= 1e-6 of the column's largest magnitude;
- conserved amounts (waterMass, sedimentVolume, sedimentMass) and the total
  particle mass: relative difference <= 1e-12;
- mesh fields: |difference| <= 1e-6 of the field's largest magnitude;
- the exact restart states of the last write (x, U in double precision):
  each serial particle has its parallel counterpart (nearest position, one
  to one) within 1e-8 dp, velocities within 1e-8 of the largest speed.
  Measured: 1e-11 dp and 2e-12 (dam break), 0 (collapse).  With a halo of
  one support + dp instead of two supports + dp (wall pressure and eddy or
  sediment viscosity of a neighbour are sums over its own neighbours) the
  dam break differs by 3e-4 dp, 7e-5 in U: caught.
"""
import glob
import json
import math
import os
import re
import sys

import numpy as np
import vtk
from vtk.util.numpy_support import vtk_to_numpy

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import sphState  # noqa: E402

failures = []


def check(ok, message):
    print(("ok    " if ok else "FAIL  ") + message)
    if not ok:
        failures.append(message)


def read_dat(path):
    rows = []
    header = None
    with open(path) as f:
        for line in f:
            if line.startswith("#"):
                header = line[1:].split()
                continue
            if line.strip():
                rows.append([float(v) if v != "nan" else math.nan
                             for v in line.split()])
    return header, rows


def series_file(case, name, start):
    files = sorted(glob.glob(os.path.join(case, "postProcessing", name, start, "*.dat")))
    return files[0] if files else None


def compare_series(serial, parallel, name, dp, start_serial, start_parallel,
                   kind):
    fs = series_file(serial, name, start_serial)
    fp = series_file(parallel, name, start_parallel)
    if not fs or not fp:
        check(False, f"{name}: series missing ({fs}, {fp})")
        return
    header, rs = read_dat(fs)
    _, rp = read_dat(fp)
    # Rows of the serial series at the parallel series' times
    by_time = {round(r[0], 9): r for r in rs}
    matched = [(by_time.get(round(r[0], 9)), r) for r in rp]
    missing = sum(1 for s, _ in matched if s is None)
    check(missing == 0 and len(rp) > 0,
          f"{name}: {len(rp)} rows, each at a time of the reference ({missing} not)")
    matched = [(s, p) for s, p in matched if s is not None]
    ncol = len(rp[0])
    for c in range(1, ncol):
        col = header[c] if header and c < len(header) else str(c)
        diffs = [abs(s[c] - p[c]) for s, p in matched
                 if not (math.isnan(s[c]) and math.isnan(p[c]))]
        nan_mismatch = sum(1 for s, p in matched if math.isnan(s[c]) != math.isnan(p[c]))
        worst = max(diffs) if diffs else 0.0
        scale = max((abs(s[c]) for s, _ in matched if not math.isnan(s[c])), default=0.0)
        if kind == "front":
            if c == 1:
                tol, what = 1e-3 * dp, "1e-3 dp"
            else:
                tol, what = 0, "exact (particle count)"
        else:
            conserved = col in ("waterMass", "sedimentVolume", "sedimentMass")
            rel = 1e-12 if conserved else 1e-6
            tol, what = rel * scale, f"{rel:g} of max |value| {scale:.3g}"
        check(worst <= tol and nan_mismatch == 0,
              f"{name} column {col}: max |difference| {worst:.3g} <= {what}")


def read_vtp(path):
    reader = vtk.vtkXMLPolyDataReader() if path.endswith(".vtp") \
        else vtk.vtkXMLPPolyDataReader()
    reader.SetFileName(path)
    reader.Update()
    out = reader.GetOutput()
    pd = out.GetPointData()
    return (out.GetNumberOfPoints(),
            vtk_to_numpy(pd.GetArray("id")),
            vtk_to_numpy(pd.GetArray("mass")))


def last_series_file(series):
    with open(series) as f:
        files = json.load(f)["files"]
    return os.path.join(os.path.dirname(series), files[-1]["name"])


def compare_particles(serial, parallel):
    last_serial = last_series_file(os.path.join(serial, "VTK", "sphCloud.vtp.series"))
    n_s, _, mass_s = read_vtp(last_serial)
    index = os.path.basename(last_serial)
    pieces = sorted(glob.glob(os.path.join(parallel, "processor*", "VTK", index)))
    ids = []
    n_p = 0
    mass_p = 0.0
    for piece in pieces:
        n, i, m = read_vtp(piece)
        n_p += n
        ids.extend(int(v) for v in i)
        mass_p += float(m.astype("float64").sum())
        print(f"      {os.path.relpath(piece, parallel)}: {n} particles")
    check(len(pieces) >= 2, f"particles: {len(pieces)} processor files of {index}")
    check(n_p == n_s, f"particles: {n_p} over the processors = {n_s} serial")
    check(len(set(ids)) == len(ids), f"particles: {len(ids)} ids, each once")
    ms = float(mass_s.astype("float64").sum())
    # The files store float32: the sums agree to float32 round-off
    check(abs(mass_p - ms) <= 1e-6 * ms,
          f"particles: total mass {mass_p:.9g} = {ms:.9g} serial (float32 files)")
    pvtp = os.path.join(parallel, "VTK", index.replace(".vtp", ".pvtp"))
    n_v, _, _ = read_vtp(pvtp)
    check(n_v == n_s, f"reconstructed view {os.path.relpath(pvtp, parallel)}: {n_v} particles")


def lagrangian_count(case, time):
    path = os.path.join(case, time, "lagrangian", "sphCloud", "positions")
    if not os.path.isfile(path):
        return None
    text = open(path, "rb").read()
    m = re.search(rb"\n(\d+)\s*\(", text[text.index(b"// * * *"):])
    return int(m.group(1))


def ensight_count(case):
    path = os.path.join(case, "EnSight", "sphCloud.case")
    if not os.path.isfile(path):
        return None
    reader = vtk.vtkGenericEnSightReader()
    reader.SetCaseFileName(path)
    reader.UpdateInformation()
    times = reader.GetTimeSets().GetItem(0)
    reader.SetTimeValue(times.GetValue(times.GetNumberOfTuples() - 1))
    reader.Update()
    out = reader.GetOutput()
    return max(out.GetBlock(b).GetNumberOfPoints() for b in range(out.GetNumberOfBlocks())
               if out.GetBlock(b) and out.GetBlock(b).IsA("vtkPolyData"))


def compare_other_formats(serial, parallel, time):
    n_s = lagrangian_count(serial, time)
    if n_s is not None:
        n_p = lagrangian_count(parallel, time)
        check(n_p == n_s, f"lagrangian {time} (reconstructPar): {n_p} particles = {n_s} serial")
    n_s = ensight_count(serial)
    if n_s is not None:
        n_p = ensight_count(parallel)
        check(n_p == n_s, f"EnSight (one case, master): {n_p} particles at the last time = {n_s} serial")


def fluid_state(case, time):
    s = sphState.state(case, time)
    n = int(s["nFluid"])
    return (sphState.field(case, time, "x")[:n], sphState.field(case, time, "U")[:n],
            sphState.field(case, time, "mass")[:n])


def fluid_states(case, time):
    """The fluid particles' state of a serial case, or of all processors"""
    procs = sorted(glob.glob(os.path.join(case, "processor*")))
    parts = [fluid_state(p, time) for p in procs] if procs else [fluid_state(case, time)]
    return (np.vstack([p[0] for p in parts]), np.vstack([p[1] for p in parts]),
            np.concatenate([p[2] for p in parts]))


def compare_states(serial, parallel, time, dp):
    xs, us, ms = fluid_states(serial, time)
    xp, up, mp = fluid_states(parallel, time)
    check(len(xp) == len(xs), f"state {time}: {len(xp)} fluid particles = {len(xs)} serial")
    if len(xp) != len(xs):
        return
    d2 = ((xs[:, None, :] - xp[None, :, :])**2).sum(-1)
    match = d2.argmin(1)
    check(len(set(match.tolist())) == len(xs), f"state {time}: nearest counterparts one to one")
    dx = float(np.sqrt(d2[np.arange(len(xs)), match]).max())
    du = float(np.abs(us - up[match]).max())
    umax = float(np.abs(us).max())
    check(dx <= 1e-8 * dp, f"state {time}: max |x difference| {dx:.3g} m = {dx / dp:.3g} dp <= 1e-8 dp")
    check(du <= 1e-8 * umax, f"state {time}: max |U difference| {du:.3g} <= 1e-8 of {umax:.3g}")
    dm = abs(float(mp.sum()) - float(ms.sum())) / float(ms.sum())
    check(dm <= 1e-12, f"state {time}: total mass relative difference {dm:.3g} <= 1e-12")


def read_internal_field(path):
    text = open(path).read()
    m = re.search(r"internalField\s+nonuniform\s+List<(\w+)>\s*(\d+)\s*\((.*?)\)\s*;",
                  text, re.S)
    if not m:
        m2 = re.search(r"internalField\s+uniform\s+([^;]+);", text)
        return None if not m2 else [m2.group(1)]
    body = m.group(3)
    if m.group(1) == "scalar":
        return [float(v) for v in body.split()]
    return [tuple(float(c) for c in v.split())
            for v in re.findall(r"\(([^()]*)\)", body)]


def compare_mesh_fields(serial, parallel, time):
    for name in ("alpha.water", "alpha.sediment", "U.water", "p"):
        fs = os.path.join(serial, time, name)
        fp = os.path.join(parallel, time, name)
        if not os.path.isfile(fs):
            continue
        a = read_internal_field(fs)
        b = read_internal_field(fp) if os.path.isfile(fp) else None
        if b is None or len(a) != len(b):
            check(False, f"mesh field {time}/{name}: reconstructed field missing or sized differently")
            continue
        if isinstance(a[0], tuple):
            diff = max(max(abs(x - y) for x, y in zip(u, v)) for u, v in zip(a, b))
            scale = max(max(abs(x) for x in u) for u in a)
        elif isinstance(a[0], str):
            diff, scale = (0.0 if a == b else 1.0), 1.0
        else:
            diff = max(abs(x - y) for x, y in zip(a, b))
            scale = max(abs(x) for x in a)
        check(diff <= 1e-6 * max(scale, 1e-300),
              f"mesh field {time}/{name}: max |difference| {diff:.3g} <= 1e-6 of {scale:.3g}")


def main():
    args = sys.argv[1:]
    restart = "--restart" in args
    args = [a for a in args if a != "--restart"]
    serial, parallel, dp = args[0], args[1], float(args[2])

    for name in sorted(os.listdir(os.path.join(parallel, "postProcessing"))):
        # A restarted run's series start at the restart time
        starts = sorted(os.listdir(os.path.join(parallel, "postProcessing", name)),
                        key=float)
        start_p = starts[-1] if restart else "0"
        sf = series_file(parallel, name, start_p)
        if not sf:
            continue
        kind = "front" if os.path.basename(sf) == "sphFront.dat" else \
            "balances" if os.path.basename(sf) == "sphBalances.dat" else None
        if kind:
            compare_series(serial, parallel, name, dp, "0", start_p, kind)

    if restart:
        times = [d for d in os.listdir(os.path.join(parallel, "processor0"))
                 if re.fullmatch(r"[0-9.e-]+", d)]
        compare_states(serial, parallel, max(times, key=float), dp)
    else:
        compare_particles(serial, parallel)
        times = [d for d in os.listdir(parallel) if re.fullmatch(r"[0-9.e-]+", d)]
        last = max(times, key=float)
        if last != "0":
            compare_mesh_fields(serial, parallel, last)
            compare_states(serial, parallel, last, dp)
            compare_other_formats(serial, parallel, last)

    print(f"{len(failures)} check(s) failed")
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
