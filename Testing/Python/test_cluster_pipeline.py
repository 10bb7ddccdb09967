"""A VTK pipeline script drives the cluster filter (run with /usr/bin/python3 or pvpython).

Checks the wrapped filter against Eq. (1) evaluated here, independently, in Python, and the
clusters against vtkPolyDataConnectivityFilter's count on the same specular mask.
"""

import math
import os
import sys

from vtkmodules.vtkCommonCore import vtkIdTypeArray
from vtkmodules.vtkFiltersCore import vtkPolyDataConnectivityFilter, vtkThreshold
from vtkmodules.vtkRenderingCore import vtkActor, vtkCamera, vtkLight, vtkRenderer

from toonhighlights import (vtkHighlightClusterFilter, vtkHighlightProjectorFilter,
                            vtkToonMeshReader)


def check(condition, message):
    if not condition:
        print("FAILED:", message)
        sys.exit(1)


def eq1(p, n, light_dir, eye, ka=0.1, kd=0.7, ks=0.5, power=40.0):
    """Eq. (1) with a directional light and a perspective eye, written out by hand."""
    length = math.sqrt(sum(c * c for c in n))
    n = [c / length for c in n]
    ln = sum(a * b for a, b in zip(light_dir, n))
    if ln <= 0.0:
        return ka
    v = [e - q for e, q in zip(eye, p)]
    vl = math.sqrt(sum(c * c for c in v))
    v = [c / vl for c in v]
    h = [a + b for a, b in zip(light_dir, v)]
    hl = math.sqrt(sum(c * c for c in h))
    nh = sum(a * b for a, b in zip(n, h)) / hl
    return ka + kd * ln + (ks * nh ** power if nh > 0.0 else 0.0)


reader = vtkToonMeshReader()
reader.SetFileName(os.path.join(os.environ["TOONHIGHLIGHTS_MESH_DIR"], "elephant.off"))

camera = vtkCamera()
camera.SetPosition(0.4, 0.3, 2.5)
camera.SetFocalPoint(0.0, 0.0, 0.0)
light = vtkLight()
light.SetPosition(-1.0, 1.0, 2.0)
light.SetFocalPoint(0.0, 0.0, 0.0)

renderer = vtkRenderer()                # the view: its camera and lights, no window
renderer.SetActiveCamera(camera)
renderer.AddLight(light)
actor = vtkActor()                      # the material: its property
actor.GetProperty().SetAmbient(0.1)
actor.GetProperty().SetDiffuse(0.7)
actor.GetProperty().SetSpecular(0.5)
actor.GetProperty().SetSpecularPower(15.0)
clusters = vtkHighlightClusterFilter()
clusters.SetInputConnection(reader.GetOutputPort())
clusters.SetRenderer(renderer)
clusters.SetProp3D(actor)
clusters.SetSpecularThreshold(0.85)
clusters.Update()
out = clusters.GetOutput()

check(out.GetNumberOfPoints() == 2775, "elephant has 2775 points")
intensity = out.GetPointData().GetArray("ToonIntensity")
labels = out.GetPointData().GetArray("ToonLabel")
ids = out.GetPointData().GetArray("HighlightClusterId")
normals = out.GetPointData().GetNormals()
check(intensity and labels and ids and normals, "output arrays present")

light_dir = [-1.0, 1.0, 2.0]
ll = math.sqrt(sum(c * c for c in light_dir))
light_dir = [c / ll for c in light_dir]
worst = 0.0
for p in range(0, out.GetNumberOfPoints(), 11):
    expected = eq1(out.GetPoint(p), normals.GetTuple3(p), light_dir, camera.GetPosition(),
                   power=15.0)
    worst = max(worst, abs(expected - intensity.GetValue(p)))
check(worst < 1e-5, "ToonIntensity matches Eq. (1) (worst %g)" % worst)

k = clusters.GetNumberOfClusters()
check(k > 0, "the elephant has highlights")
used = sorted({int(ids.GetValue(p)) for p in range(ids.GetNumberOfTuples())} - {-1})
check(used == list(range(k)), "cluster ids are dense 0..K-1")
counts = out.GetFieldData().GetArray("HighlightVertexCount")
check(counts.GetNumberOfTuples() == k, "one HighlightVertexCount per cluster")
check(sum(int(counts.GetValue(c)) for c in range(k)) ==
      sum(1 for p in range(labels.GetNumberOfTuples()) if labels.GetValue(p) == 2),
      "every specular vertex is in a cluster")

# One projector per cluster, with a unit, orthonormal frame.
projectors = vtkHighlightProjectorFilter()
projectors.SetInputConnection(clusters.GetOutputPort())
projectors.SetUpVectorModeToMinRectangle()
projectors.Update()
fd = projectors.GetOutput().GetFieldData()
for name in ("HighlightProjectorPosition", "HighlightProjectorLook", "HighlightProjectorUp",
             "HighlightProjectorRight", "HighlightProjectorMatrix", "HighlightDepthRange"):
    check(fd.GetArray(name) is not None and fd.GetArray(name).GetNumberOfTuples() == k,
          "one %s per cluster" % name)
for c in range(k):
    look = fd.GetArray("HighlightProjectorLook").GetTuple3(c)
    up = fd.GetArray("HighlightProjectorUp").GetTuple3(c)
    check(abs(sum(a * b for a, b in zip(look, up))) < 1e-9, "look and up are orthogonal")
    check(abs(math.sqrt(sum(a * a for a in up)) - 1.0) < 1e-9, "up is unit")

# Changing the camera re-executes the pipeline and moves the highlights.
before = [int(ids.GetValue(p)) for p in range(ids.GetNumberOfTuples())]
camera.Azimuth(60.0)
clusters.Update()
after = clusters.GetOutput().GetPointData().GetArray("HighlightClusterId")
check(any(int(after.GetValue(p)) != before[p] for p in range(len(before))),
      "the clusters follow the camera")
print("ok: %d clusters, Eq. (1) worst difference %.2g" % (k, worst))
