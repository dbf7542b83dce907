"""sphParticleSeries: read the particle output of a case with VTK's reader.

sphSedimentFoam writes each cloud as VTK/<cloud>.vtp.series (ParaView's
series file: the written times and their .vtp files).  Used by the bin/
post-processing scripts and the study scripts of doc/notes/:

    entries(case, cloud="sphCloud")  [(time, absolute .vtp path)], in time order
    read(path)                       (points (N, 3), {array name: numpy array}),
                                     float arrays as float64
    nearest(case, t, cloud)          read() of the entry nearest to time t
"""
import json
import os


def seriesFile(case, cloud="sphCloud"):
    return os.path.join(case, "VTK", cloud + ".vtp.series")


def entries(case, cloud="sphCloud", path=None):
    """[(time, .vtp path)] of the series; path: a series file other than
    VTK/<cloud>.vtp.series (relative to case)."""
    series = os.path.join(case, path) if path else seriesFile(case, cloud)
    with open(series) as f:
        files = json.load(f)["files"]
    base = os.path.dirname(series)
    return [(float(e["time"]), os.path.join(base, e["name"])) for e in files]


def read(path):
    """Points and point arrays of one .vtp file (empty arrays if no points)."""
    # imported here: entries() serves scripts run by ParaView's python too
    import numpy as np
    from vtk import vtkXMLPolyDataReader
    from vtk.util.numpy_support import vtk_to_numpy
    r = vtkXMLPolyDataReader()
    r.SetFileName(path)
    r.Update()
    out = r.GetOutput()
    if out.GetNumberOfPoints() == 0:
        return np.zeros((0, 3)), {}
    points = vtk_to_numpy(out.GetPoints().GetData()).astype(float)
    pd = out.GetPointData()
    arrays = {}
    for i in range(pd.GetNumberOfArrays()):
        a = vtk_to_numpy(pd.GetArray(i))
        arrays[pd.GetArrayName(i)] = a.astype(float) if a.dtype.kind == "f" else a
    return points, arrays


def nearest(case, t, cloud="sphCloud"):
    """read() of the written time nearest to t."""
    return read(min(entries(case, cloud), key=lambda e: abs(e[0] - t))[1])
