#!/usr/bin/python3
"""wedgeHistory.py CASE: the submerged wedge's history from its .vtp series.

Every 0.2 s (and the last time): the angle of the face (least-squares line
through the column tops between 20 % and 80 % of the highest, columns of
width dp, particles with alpha.sediment >= 0.25: the slope test's
definition), the highest column top, the toe (end of the last column), the
histogram of alpha.sediment over the sediment particles (alpha > 0.01) and
the largest |U.sediment| of the particles with alpha >= 0.5.
"""
import json, math, os, re, sys
import numpy as np
import vtk
from vtk.util.numpy_support import vtk_to_numpy

case = sys.argv[1]
dp = float(re.search(r"^dp\s+([0-9.eE+-]+);", open(os.path.join(case, "constant/sphProperties")).read(), re.M).group(1))
bins = [0.01, 0.1, 0.25, 0.4, 0.5, 0.53, 0.55, 0.56, 0.6001]
files = json.load(open(os.path.join(case, "VTK/sphCloud.vtp.series")))["files"]


def faceAngle(x, alpha):
    top = {}
    for (px, py), a in zip(x[:, :2], alpha):
        if a >= 0.25:
            c = int(math.floor(px/dp))
            top[c] = max(top.get(c, -1.0), py + 0.5*dp)
    hMax = max(top.values())
    pts = np.array([((c + 0.5)*dp, h) for c, h in top.items() if 0.2*hMax <= h <= 0.8*hMax])
    angle = math.degrees(math.atan(-np.polyfit(pts[:, 0], pts[:, 1], 1)[0])) if len(pts) > 1 else float("nan")
    return angle, hMax, (max(top) + 1)*dp


print("# t [s]  angle [deg]  hMax [m]  toe [m]  max|Us| bed [m/s]  alpha histogram " + " ".join(f"{b:g}" for b in bins))
last = None
for f in files:
    t = f["time"]
    if not (abs(t/0.2 - round(t/0.2)) < 1e-6 or f is files[-1]) or t == last:
        continue
    last = t
    reader = vtk.vtkXMLPolyDataReader()
    reader.SetFileName(os.path.join(case, "VTK", f["name"]))
    reader.Update()
    data = reader.GetOutput()
    x = vtk_to_numpy(data.GetPoints().GetData())
    alpha = vtk_to_numpy(data.GetPointData().GetArray("alpha.sediment"))
    Us = vtk_to_numpy(data.GetPointData().GetArray("U.sediment"))
    angle, hMax, toe = faceAngle(x, alpha)
    hist = np.histogram(alpha[alpha > 0.01], bins=bins)[0]
    bed = alpha >= 0.5
    print(f"{t:6.2f}  {angle:6.1f}  {hMax:.4f}  {toe:.4f}  {np.linalg.norm(Us[bed], axis=1).max():.3f}  " + " ".join(str(n) for n in hist))
