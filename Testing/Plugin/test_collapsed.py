"""The Toon Highlights representation on meshes no float grid resolves, in pvbatch: a 200 x 200
sphere scaled by 1e-3 and moved to (1e4, 1e4, 1e4) in float32 (39,602 points on 7 positions,
which made the exact search allocate more than 4 GB and jet fitting crash) and the elephant at
scales 1e-9 .. 1e9 and offsets up to 1e12, switched through every search and up-vector mode;
each render must finish and give finite projectors.

usage: pvbatch test_collapsed.py PLUGIN MESH_DIR OUTPUT_DIR
"""

import math
import os
import sys

from paraview.simple import CreateView, Delete, LoadPlugin, Render, ResetCamera, Show
from vtkmodules.vtkCommonTransforms import vtkTransform
from vtkmodules.vtkFiltersGeneral import vtkTransformPolyDataFilter
from vtkmodules.vtkFiltersSources import vtkSphereSource
from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from checks import check, finish  # noqa: E402

plugin, mesh_dir, out_dir = sys.argv[1:4]
LoadPlugin(plugin, remote=False, ns=globals())  # defines the plugin's proxies here
import toonhighlights.ToonHighlightsParaView  # noqa: E402,F401  (the representation's class)
from toonhighlights import vtkToonMeshReader  # noqa: E402

SEARCH = ["Exhaustive", "Randomized", "Exact"]
UP = ["OBB", "PCA", "Min Rectangle", "Curvature"]


def moved(source, scale, offset, name):
    """`source`'s output scaled then moved, in float32, written as VTP (read back through
    the plugin's reader, as a user's file would be)."""
    transform = vtkTransform()
    transform.Translate(offset, offset, offset)
    transform.Scale(scale, scale, scale)
    mover = vtkTransformPolyDataFilter()
    mover.SetInputConnection(source.GetOutputPort())
    mover.SetTransform(transform)
    mover.SetOutputPointsPrecision(1)  # vtkAlgorithm::SINGLE_PRECISION
    path = os.path.join(out_dir, f"collapsed-{name}.vtp")
    writer = vtkXMLPolyDataWriter()
    writer.SetInputConnection(mover.GetOutputPort())
    writer.SetFileName(path)
    writer.Write()
    return path


def finite_table(representation):
    data = representation.GetProjectorFilter().GetOutputDataObject(0)
    if data.IsA("vtkMultiBlockDataSet"):
        data = data.GetBlock(0)
    table = data.GetFieldData()
    for name in ("HighlightProjectorUp", "HighlightProjectorMatrix"):
        array = table.GetArray(name)
        if array is None:
            continue
        for t in range(array.GetNumberOfTuples()):
            if not all(math.isfinite(v) for v in array.GetTuple(t)):
                return False
    return True


sphere = vtkSphereSource()
sphere.SetThetaResolution(200)
sphere.SetPhiResolution(200)
elephant = vtkToonMeshReader()
elephant.SetFileName(os.path.join(mesh_dir, "elephant.off"))
cases = [(sphere, 1e-3, 1e4, "sphere-1e-3-at-1e4")]
for scale, offset in [(1e-9, 0.0), (1e-3, 1e4), (1.0, 1e12), (1e9, 1e9)]:
    cases.append((elephant, scale, offset, f"elephant-{scale:g}-at-{offset:g}"))

view = CreateView("RenderView")
view.ViewSize = [160, 160]
view.OrientationAxesVisibility = 0
for source, scale, offset, name in cases:
    reader = globals()["ToonXMLPolyDataReader"](FileName=moved(source, scale, offset, name))
    display = Show(reader, view)
    display.SetRepresentationType("Toon Highlights")
    ResetCamera(view)
    representation = display.GetClientSideObject().GetActiveRepresentation()
    rendered = 0
    finite = True
    for search in SEARCH:
        display.ToonSearchMode = search
        for up in UP:
            display.ToonUpVectorMode = up
            Render(view)
            rendered += 1
            finite = finite and finite_table(representation)
    check(rendered == len(SEARCH) * len(UP), f"{name}: rendered in all {rendered} modes")
    check(finite, f"{name}: every projector finite")
    check(reader.GetDataInformation().GetNumberOfPoints() > 0, f"{name}: the mesh was read")
    Delete(display)
    Delete(reader)
finish()
