"""An orbit animation that prints, frame by frame, the recall of the paper's Randomized search
against Exhaustive, with and without frame coherence, and renders the coherent one with
tracked clusters and temporally coherent projectors (on by default; "no-tracking" as the
fourth argument places every frame's projectors afresh, as the paper does).

usage: orbit.py [MESH] [FRAMES] [OUT_DIR] [no-tracking]
       (default: the elephant, 36 frames, orbit-frames)
"""

import os
import sys

import vtkmodules.vtkRenderingOpenGL2  # noqa: F401
from vtkmodules.vtkIOImage import vtkPNGWriter
from vtkmodules.vtkRenderingCore import (vtkActor, vtkLight, vtkRenderer, vtkRenderWindow,
                                         vtkWindowToImageFilter)

from toonhighlights import (vtkHighlightClusterFilter, vtkHighlightProjectorFilter,
                            vtkToonMeshReader, vtkToonPolyDataMapper)

mesh = sys.argv[1] if len(sys.argv) > 1 else os.path.join(
    os.environ.get("TOONHIGHLIGHTS_MESH_DIR", "build/Data/data/meshes"), "elephant.off")
frames = int(sys.argv[2]) if len(sys.argv) > 2 else 36
out_dir = sys.argv[3] if len(sys.argv) > 3 else "orbit-frames"
tracking = not (len(sys.argv) > 4 and sys.argv[4] == "no-tracking")
os.makedirs(out_dir, exist_ok=True)

reader = vtkToonMeshReader()
reader.SetFileName(mesh)
reader.Update()
if reader.GetErrorMessage():
    sys.exit("orbit.py: " + reader.GetErrorMessage())

renderer = vtkRenderer()
renderer.SetBackground(0.16, 0.18, 0.25)
camera = renderer.GetActiveCamera()
light = vtkLight()
light.SetLightTypeToCameraLight()       # moves with the camera
light.SetPosition(-1.0, 1.0, 2.0)
renderer.AddLight(light)
actor = vtkActor()                      # its property is the material of Eq. (1)
actor.GetProperty().SetAmbientColor(0.95, 0.45, 0.2)
actor.GetProperty().SetDiffuseColor(0.95, 0.45, 0.2)
actor.GetProperty().SetSpecular(0.5)
actor.GetProperty().SetSpecularPower(15.0)


def make_filter(mode, coherence):
    f = vtkHighlightClusterFilter()
    f.SetInputConnection(reader.GetOutputPort())
    f.SetRenderer(renderer)
    f.SetProp3D(actor)
    f.SetSpecularThreshold(0.85)
    f.SetSearchMode(mode)
    f.SetSampleFraction(0.02)
    f.SetFrameCoherence(coherence)
    return f


exhaustive = make_filter(vtkHighlightClusterFilter.Exhaustive, False)
coherent = make_filter(vtkHighlightClusterFilter.Randomized, True)
cold = make_filter(vtkHighlightClusterFilter.Randomized, False)


def specular_ids(f):
    ids = f.GetOutput().GetPointData().GetArray("HighlightClusterId")
    return {p for p in range(ids.GetNumberOfTuples()) if ids.GetValue(p) >= 0}


coherent.SetTrackClusters(tracking)     # HighlightTrackId / HighlightTrackAge per cluster
projectors = vtkHighlightProjectorFilter()
projectors.SetInputConnection(coherent.GetOutputPort())
projectors.SetTemporalCoherence(tracking)  # smooth up vectors, fades in and out
mapper = vtkToonPolyDataMapper()
mapper.SetInputConnection(projectors.GetOutputPort())
mapper.SetPattern("sparkle")
actor.SetMapper(mapper)
renderer.AddActor(actor)
renderer.ResetCamera()
window = vtkRenderWindow()
window.SetOffScreenRendering(1)
window.SetSize(320, 320)
window.AddRenderer(renderer)
grab = vtkWindowToImageFilter()
grab.SetInput(window)
writer = vtkPNGWriter()
writer.SetInputConnection(grab.GetOutputPort())

print("%5s %10s %18s %18s %11s" % ("frame", "clusters", "recall coherent", "recall cold",
                                   "new tracks"))
totals = [0.0, 0.0]
for frame in range(frames):
    camera.Azimuth(360.0 / frames)
    exhaustive.Update()
    coherent.Update()
    cold.Update()
    truth = specular_ids(exhaustive)
    recalls = [len(specular_ids(f) & truth) / len(truth) if truth else 1.0 for f in (coherent, cold)]
    totals = [t + r / frames for t, r in zip(totals, recalls)]
    renderer.ResetCameraClippingRange()
    projectors.Update()
    ages = coherent.GetOutput().GetFieldData().GetArray("HighlightTrackAge")
    new = sum(1 for c in range(ages.GetNumberOfTuples()) if ages.GetValue(c) == 0) if ages else "-"
    print("%5d %10d %18.3f %18.3f %11s" % (frame, exhaustive.GetNumberOfClusters(), recalls[0],
                                           recalls[1], new))
    window.Render()
    grab.Modified()
    writer.SetFileName(os.path.join(out_dir, "frame-%04d.png" % frame))
    writer.Write()
print("mean vertex recall: coherent %.3f, without coherence %.3f (sample fraction 0.02)"
      % (totals[0], totals[1]))
