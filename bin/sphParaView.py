"""sphParaView.py: open a sphSedimentFoam case in ParaView, ready to look at.

Loads into the running ParaView (GUI or pvpython) the case's particles
(VTK/sphCloud.vtp.series, a time series) coloured by alpha.sediment, or by
|U| for a water-only case, its wall particles (VTK/walls.vtp, grey) and, if
the case has time folders, the case itself through ParaView's OpenFOAM
reader (the mesh fields of sphMeshFields: alpha.sediment, U.water, ...;
or a twoPhaseEulerFoam case's fields) in a second view beside it.

Interactive use, from the case folder (Debian 12's ParaView needs its
Python modules on PYTHONPATH: etc/installParaView unpacks them):

    export PYTHONPATH=$SPH_PROJECT_DIR/ThirdParty/python3-paraview/usr/lib/python3/dist-packages
    paraview --script=$SPH_PROJECT_DIR/bin/sphParaView.py

or, in a running ParaView, View > Python Shell > Run Script.  The case is
the current folder, or the folder named by the environment variable
SPH_CASE.  Press Play to step through the write times.
"""
import os

from paraview import simple as pv

case = os.path.abspath(os.environ.get("SPH_CASE", os.getcwd()))
series = os.path.join(case, "VTK", "sphCloud.vtp.series")
if not os.path.exists(series):
    raise RuntimeError("sphParaView.py: no %s (run the case first, or set SPH_CASE)" % series)

# Particles, coloured by the sediment fraction or the speed
particleView = pv.GetActiveViewOrCreate("RenderView")
cloud = pv.OpenDataFile(series)
pv.RenameSource("sphCloud", cloud)
cloud.UpdatePipeline()
display = pv.Show(cloud, particleView)
display.SetRepresentationType("Points")
display.RenderPointsAsSpheres = 1
display.PointSize = 3
if "alpha.sediment" in cloud.PointData.keys():
    pv.ColorBy(display, ("POINTS", "alpha.sediment"))
    lut = pv.GetColorTransferFunction("alpha.sediment")
    lut.ApplyPreset("Inferno (matplotlib)", True)
    lut.InvertTransferFunction()
    lut.RescaleTransferFunction(0.0, 0.6)
else:
    pv.ColorBy(display, ("POINTS", "U", "Magnitude"))
    pv.GetColorTransferFunction("U").ApplyPreset("Viridis (matplotlib)", True)
display.SetScalarBarVisibility(particleView, True)

walls = os.path.join(case, "VTK", "walls.vtp")
if os.path.exists(walls):
    wallSource = pv.XMLPolyDataReader(FileName=[walls])
    pv.RenameSource("walls", wallSource)
    wd = pv.Show(wallSource, particleView)
    wd.SetRepresentationType("Points")
    wd.ColorArrayName = ["POINTS", ""]
    wd.AmbientColor = wd.DiffuseColor = [0.6, 0.6, 0.6]

particleView.InteractionMode = "2D"
pv.ResetCamera(particleView)

# The mesh fields, through ParaView's OpenFOAM reader (needs a .foam file)
timeFolders = [d for d in os.listdir(case)
               if d.replace(".", "", 1).isdigit() and os.path.isdir(os.path.join(case, d))]
if len(timeFolders) > 1:
    foamFile = os.path.join(case, os.path.basename(case) + ".foam")
    if not os.path.exists(foamFile):
        open(foamFile, "w").close()
    mesh = pv.OpenFOAMReader(FileName=foamFile)
    pv.RenameSource("meshFields", mesh)
    mesh.MeshRegions = ["internalMesh"]
    mesh.UpdatePipeline()
    layout = pv.GetLayout(particleView)
    meshView = pv.CreateView("RenderView")
    pv.AssignViewToLayout(view=meshView, layout=layout, hint=0)
    md = pv.Show(mesh, meshView)
    names = mesh.CellData.keys()
    field = "alpha.sediment" if "alpha.sediment" in names else ("alpha.water" if "alpha.water" in names else None)
    if field:
        pv.ColorBy(md, ("CELLS", field))
        md.SetScalarBarVisibility(meshView, True)
    meshView.InteractionMode = "2D"
    pv.ResetCamera(meshView)
    pv.AddCameraLink(particleView, meshView, "particlesAndMesh")

# One colour scale for both views: 0 to a packing limit
if "alpha.sediment" in cloud.PointData.keys():
    pv.GetColorTransferFunction("alpha.sediment").RescaleTransferFunction(0.0, 0.6)
    pv.GetColorTransferFunction("alpha.sediment").AutomaticRescaleRangeMode = "Never"

animation = pv.GetAnimationScene()
animation.UpdateAnimationUsingDataTimeSteps()
pv.SetActiveView(particleView)
pv.Render()
