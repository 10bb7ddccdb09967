"""The shortest honest ToonHighlights pipeline: reader -> clusters -> projectors -> mapper -> PNG.

usage: render_mesh.py [MESH] [OUT.png]   (default: the bunny of libcgal-demo, toon.png)
Runs with /usr/bin/python3 or pvpython after `source scripts/env.sh`.
"""

import os
import sys

import vtkmodules.vtkRenderingOpenGL2  # noqa: F401  (registers the OpenGL backend)
from vtkmodules.vtkIOImage import vtkPNGWriter
from vtkmodules.vtkRenderingCore import (vtkActor, vtkLight, vtkRenderer, vtkRenderWindow,
                                         vtkWindowToImageFilter)

from toonhighlights import (vtkHighlightClusterFilter, vtkHighlightProjectorFilter,
                            vtkToonMeshReader, vtkToonPolyDataMapper)

mesh = sys.argv[1] if len(sys.argv) > 1 else os.path.join(
    os.environ.get("TOONHIGHLIGHTS_MESH_DIR", "build/Data/data/meshes"), "bunny00.off")
out = sys.argv[2] if len(sys.argv) > 2 else "toon.png"

# Any mesh VTK can read; vtkToonMeshReader also reads OFF.
reader = vtkToonMeshReader()
reader.SetFileName(mesh)
reader.Update()
if reader.GetErrorMessage():
    sys.exit("render_mesh.py: " + reader.GetErrorMessage())

renderer = vtkRenderer()
renderer.SetBackground(0.16, 0.18, 0.25)
light = vtkLight()                      # one key light from the upper left, in front
light.SetPosition(-1.0, 1.0, 2.0)
light.SetFocalPoint(0.0, 0.0, 0.0)
renderer.AddLight(light)

# The look is VTK's: the actor's property is the material of Eq. (1), the renderer's
# lights and camera are the view. The filter and the mapper both read them.
actor = vtkActor()
actor.GetProperty().SetAmbientColor(0.95, 0.45, 0.2)
actor.GetProperty().SetDiffuseColor(0.95, 0.45, 0.2)
actor.GetProperty().SetSpecular(0.5)
actor.GetProperty().SetSpecularPower(20.0)

# 1. Eq. (1) per vertex for this view and material; the specular vertices become clusters.
clusters = vtkHighlightClusterFilter()
clusters.SetInputConnection(reader.GetOutputPort())
clusters.SetRenderer(renderer)
clusters.SetProp3D(actor)
clusters.SetSpecularThreshold(0.88)

# 2. One texture projector per cluster.
projectors = vtkHighlightProjectorFilter()
projectors.SetInputConnection(clusters.GetOutputPort())
projectors.SetUpVectorModeToMinRectangle()
projectors.SetPatternScale(1.5)

# 3. Toon tones, and the pattern projected on each highlight.
mapper = vtkToonPolyDataMapper()
mapper.SetInputConnection(projectors.GetOutputPort())
mapper.SetPattern("star")

actor.SetMapper(mapper)
renderer.AddActor(actor)
renderer.ResetCamera()

window = vtkRenderWindow()
window.SetOffScreenRendering(1)
window.SetSize(600, 600)
window.AddRenderer(renderer)
window.Render()

grab = vtkWindowToImageFilter()
grab.SetInput(window)
writer = vtkPNGWriter()
writer.SetInputConnection(grab.GetOutputPort())
writer.SetFileName(out)
writer.Write()
print("%s: %d highlight clusters, wrote %s" % (mesh, clusters.GetNumberOfClusters(), out))
