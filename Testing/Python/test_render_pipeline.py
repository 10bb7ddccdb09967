"""A VTK pipeline script renders toon highlights to PNG (/usr/bin/python3 or pvpython).

reader -> cluster filter -> projector filter -> vtkToonPolyDataMapper -> PNG, then checks
the PNG: right size, the toon tones, and white pattern pixels where the clusters are.
"""

import os
import sys
import tempfile

import vtkmodules.vtkRenderingOpenGL2  # noqa: F401 (the OpenGL backend)
from vtkmodules.vtkIOImage import vtkPNGReader, vtkPNGWriter
from vtkmodules.vtkRenderingCore import (vtkActor, vtkLight, vtkRenderWindow, vtkRenderer,
                                         vtkWindowToImageFilter)

from toonhighlights import (vtkHighlightClusterFilter, vtkHighlightProjectorFilter,
                            vtkToonMeshReader, vtkToonPolyDataMapper)


def check(condition, message):
    if not condition:
        print("FAILED:", message)
        sys.exit(1)


reader = vtkToonMeshReader()
reader.SetFileName(os.path.join(os.environ["TOONHIGHLIGHTS_MESH_DIR"], "bunny00.off"))

renderer = vtkRenderer()
renderer.SetBackground(0.16, 0.18, 0.25)
window = vtkRenderWindow()
window.SetOffScreenRendering(1)
window.SetMultiSamples(0)
window.SetSize(300, 240)
window.AddRenderer(renderer)
light = vtkLight()
light.SetPosition(-1.0, 1.0, 2.0)
renderer.AddLight(light)

actor = vtkActor()
actor.GetProperty().SetAmbientColor(0.3, 0.6, 0.9)
actor.GetProperty().SetDiffuseColor(0.3, 0.6, 0.9)
actor.GetProperty().SetSpecular(0.5)
actor.GetProperty().SetSpecularPower(15.0)
clusters = vtkHighlightClusterFilter()
clusters.SetInputConnection(reader.GetOutputPort())
clusters.SetRenderer(renderer)
clusters.SetProp3D(actor)
clusters.SetSpecularThreshold(0.85)
projectors = vtkHighlightProjectorFilter()
projectors.SetInputConnection(clusters.GetOutputPort())
projectors.SetPatternScale(1.5)
mapper = vtkToonPolyDataMapper()
mapper.SetInputConnection(projectors.GetOutputPort())
mapper.SetPattern("sparkle")
check(mapper.GetPatternLoaded(), "the built-in sparkle pattern loads")
actor.SetMapper(mapper)
renderer.AddActor(actor)
reader.Update()
renderer.ResetCamera()
window.Render()

png = os.path.join(tempfile.mkdtemp(), "bunny.png")
grab = vtkWindowToImageFilter()
grab.SetInput(window)
writer = vtkPNGWriter()
writer.SetInputConnection(grab.GetOutputPort())
writer.SetFileName(png)
writer.Write()

image = vtkPNGReader()
image.SetFileName(png)
image.Update()
check(image.GetOutput().GetDimensions()[:2] == (300, 240), "PNG is 300x240")
scalars = image.GetOutput().GetPointData().GetScalars()
white = 0
tones = set()
for i in range(scalars.GetNumberOfTuples()):
    r, g, b = scalars.GetTuple3(i)[:3]
    if r > 235 and g > 235 and b > 235:
        white += 1
    elif abs(r - 41) > 2 or abs(g - 46) > 2:
        tones.add((r, g, b))
check(clusters.GetNumberOfClusters() > 0, "the bunny has highlights")
check(white > 20, "pattern pixels present (%d)" % white)
check(len(tones) >= 3, "toon tones present")
print("ok: %d clusters, %d pattern pixels" % (clusters.GetNumberOfClusters(), white))
