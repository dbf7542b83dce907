"""Read one written time of a tank run's particle series (VTK/sphCloud.vtp.series)."""
import json, os
import numpy as np, vtk
from vtk.util.numpy_support import vtk_to_numpy


def times(case):
    s = json.load(open(os.path.join(case, "VTK", "sphCloud.vtp.series")))
    return [(f["time"], os.path.join(case, "VTK", f["name"])) for f in s["files"]]


def read(path):
    """Positions (x, y) and a dict of the point arrays."""
    r = vtk.vtkXMLPolyDataReader(); r.SetFileName(path); r.Update()
    o = r.GetOutput(); pd = o.GetPointData()
    a = {pd.GetArrayName(i): vtk_to_numpy(pd.GetArray(i)) for i in range(pd.GetNumberOfArrays())}
    return vtk_to_numpy(o.GetPoints().GetData())[:, :2], a


def nearest(case, T):
    return read(min(times(case), key=lambda f: abs(f[0] - T))[1])
