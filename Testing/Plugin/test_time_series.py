"""A time series in ParaView with the Toon Highlights representation: each time step is a
refit of the filters' mesh state (same cells, new points), not a rebuild, and the labels
follow the deforming mesh; a series of a mesh that does not move (a field changing over
it, coloured by that field) keeps the state as it is at every step.

usage: pvbatch test_time_series.py PLUGIN MESH OUTPUT_DIR

Writes four VTP files of MESH deformed by a travelling wave (a file series ParaView's own
XML reader reads as four time steps), shows them with the stock defaults and Toon
Highlights, and steps the view through the times.
"""

import math
import os
import sys

import numpy as np
from paraview import servermanager
from paraview.simple import (ColorBy, CreateView, LoadPlugin, OpenDataFile, Render, Show,
                             XMLPolyDataReader)
from vtkmodules.numpy_interface import dataset_adapter as dsa
from vtkmodules.vtkCommonDataModel import vtkPolyData
from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from checks import check, finish  # noqa: E402

STEPS = 4


def write_series(mesh, output_dir):
    """The mesh's points moved along their distance from the centre, one file per step."""
    base = dsa.WrapDataObject(mesh).Points
    center = 0.5 * (base.min(axis=0) + base.max(axis=0))
    size = float(np.ptp(base[:, 1]))
    files = []
    for step in range(STEPS):
        scale = 1.0 + 0.05 * np.sin(0.9 * step + 7.0 * (base[:, 1] - center[1]) / size)
        moved = vtkPolyData()
        moved.DeepCopy(mesh)
        moved.GetPointData().SetNormals(None)
        dsa.WrapDataObject(moved).Points[:] = center + scale[:, None] * (base - center)
        moved.GetPoints().Modified()
        name = os.path.join(output_dir, "series_%d.vtp" % step)
        writer = vtkXMLPolyDataWriter()
        writer.SetFileName(name)
        writer.SetInputData(moved)
        writer.SetDataModeToAscii()  # ParaView 5.11's own reader and Debian 12's expat
        check(writer.Write() == 1, "wrote " + name)
        files.append(name)
    return files


def write_fixed_series(mesh, output_dir):
    """The mesh as it is at every step, with a point field "Pressure" of that step."""
    base = dsa.WrapDataObject(mesh).Points
    size = float(np.ptp(base[:, 1]))
    files = []
    for step in range(STEPS):
        fixed = vtkPolyData()
        fixed.DeepCopy(mesh)
        fixed.GetPointData().SetNormals(None)
        pressure = np.sin(0.9 * step + 7.0 * base[:, 1] / size)
        dsa.WrapDataObject(fixed).PointData.append(pressure, "Pressure")
        name = os.path.join(output_dir, "fixed_%d.vtp" % step)
        writer = vtkXMLPolyDataWriter()
        writer.SetFileName(name)
        writer.SetInputData(fixed)
        writer.SetDataModeToAscii()
        check(writer.Write() == 1, "wrote " + name)
        files.append(name)
    return files


def check_fixed_mesh(mesh, output_dir):
    """Each step of the fixed mesh's series is kept: no build, no refit."""
    series = XMLPolyDataReader(FileName=write_fixed_series(mesh, output_dir))
    times = list(series.TimestepValues)
    view = CreateView("RenderView")
    view.ViewSize = [300, 300]
    display = Show(series, view)
    display.SetRepresentationType("Toon Highlights")
    ColorBy(display, ("POINTS", "Pressure"))
    view.ViewTime = times[0]
    view.ResetCamera()
    Render(view)
    clusters = display.GetClientSideObject().GetActiveRepresentation().GetClusterFilter()
    builds, refits = clusters.GetMeshBuildCount(), clusters.GetMeshRefitCount()
    kept = clusters.GetMeshKeptCount()
    for t in times[1:]:
        view.ViewTime = t
        Render(view)
    print("fixed mesh: builds", clusters.GetMeshBuildCount(), "refits",
          clusters.GetMeshRefitCount(), "kept", clusters.GetMeshKeptCount())
    check(clusters.GetMeshBuildCount() == builds and clusters.GetMeshRefitCount() == refits,
          "no step of the fixed mesh rebuilt or refitted the mesh state")
    check(clusters.GetMeshKeptCount() - kept >= STEPS - 1,
          f"each step of the fixed mesh kept it ({clusters.GetMeshKeptCount() - kept} did)")
    scalars = dsa.WrapDataObject(clusters.GetOutputDataObject(0)).PointData["Pressure"]
    arrays = getattr(scalars, "Arrays", [scalars])
    check(any(a is not None and len(a) == mesh.GetNumberOfPoints() for a in arrays),
          "the step's field reaches the representation")


def main():
    plugin, mesh_file, output_dir = sys.argv[1:4]
    LoadPlugin(plugin, remote=False, ns=globals())
    import toonhighlights.ToonHighlightsParaView  # noqa: F401  (wraps the representation)

    mesh = servermanager.Fetch(OpenDataFile(mesh_file))
    # ParaView's own reader: a list of files is a file series, one time step each.
    series = XMLPolyDataReader(FileName=write_series(mesh, output_dir))
    times = list(series.TimestepValues)
    check(len(times) == STEPS, f"ParaView reads {STEPS} time steps ({len(times)})")
    view = CreateView("RenderView")
    view.ViewSize = [300, 300]
    display = Show(series, view)
    display.SetRepresentationType("Toon Highlights")
    view.ViewTime = times[0]
    view.ResetCamera()
    Render(view)
    representation = display.GetClientSideObject().GetActiveRepresentation()
    clusters = representation.GetClusterFilter()
    builds = clusters.GetMeshBuildCount()
    check(builds >= 1, "the first time step built the mesh state")
    labels = []
    for t in times[1:]:
        view.ViewTime = t
        Render(view)
        output = clusters.GetOutputDataObject(0)
        intensity = dsa.WrapDataObject(output).PointData["ToonIntensity"]
        arrays = getattr(intensity, "Arrays", [intensity])
        labels.append(float(sum(np.sum(a) for a in arrays)))
        print("time", t, "builds", clusters.GetMeshBuildCount(), "refits",
              clusters.GetMeshRefitCount(), output.GetClassName(), labels[-1])
    check(clusters.GetMeshBuildCount() == builds,
          f"no time step rebuilt the mesh state ({clusters.GetMeshBuildCount() - builds} did)")
    check(clusters.GetMeshRefitCount() >= STEPS - 1,
          f"each time step refitted it ({clusters.GetMeshRefitCount()} refits)")
    check(labels[0] != labels[-1], "the intensities follow the deforming mesh")
    check_fixed_mesh(mesh, output_dir)
    finish()


if __name__ == "__main__":
    main()
