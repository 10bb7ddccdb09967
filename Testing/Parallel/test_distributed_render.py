"""The Toon Highlights representation on ParaView's MPI engine draws the one-rank picture.

usage: [mpiexec -np N] pvbatch test_distributed_render.py PLUGIN MESH_DIR OUTPUT_DIR
           write RANKS | render NAME | server NAME RANKS | compare

write:   splits a sphere and the elephant into RANKS pieces (slabs across the view, so
         the highlight facing the camera straddles a seam) as ParaView's partitioned
         polydata files (.pvtp, ASCII pieces: Debian 12's expat reads those);
render:  shows each file with Toon Highlights (its defaults: tracked highlights, smoothed
         projectors) and a headlight, 400 x 400, and writes
         NAME-<mesh>.png, plus NAME-<mesh>-ranks.png coloured by process id;
server:  (pvpython) starts `mpiexec -np RANKS pvserver`, connects to it and renders as
         `render` does, on the server (IceT compositing there);
compare: the pictures of "parallel" and "server" against those of "serial" (the oracle:
         one rank reading the whole mesh), and the pattern on both sides of the seam.
"""

import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "Plugin"))
from checks import check, finish, image_error, pixels  # noqa: E402

MESHES = ("sphere", "elephant")
SIZE = 400


def mesh_of(name, mesh_dir):
    import toonhighlights.ToonHighlightsFilters as toon
    if name == "sphere":
        source = toon.vtkToonSphereSource()
        source.SetSubdivisionLevels(5)
    else:
        source = toon.vtkToonMeshReader()
        source.SetFileName(os.path.join(mesh_dir, name + ".off"))
    source.Update()
    mesh = source.GetOutput()
    mesh.GetPointData().SetNormals(None)
    return mesh


def write(mesh_dir, output_dir, ranks):
    from vtkmodules.numpy_interface import dataset_adapter as dsa
    from vtkmodules.util.numpy_support import vtk_to_numpy
    for name in MESHES:
        mesh = mesh_of(name, mesh_dir)
        points = np.asarray(dsa.WrapDataObject(mesh).Points, dtype=np.float32)
        polys = mesh.GetPolys()
        offsets = vtk_to_numpy(polys.GetOffsetsArray()).astype(np.int64)
        connectivity = vtk_to_numpy(polys.GetConnectivityArray()).astype(np.int64)
        sizes = np.diff(offsets)
        centres = np.add.reduceat(points[connectivity], offsets[:-1]) / sizes[:, None]
        # Slabs along x (the view looks down -z): every seam runs through the picture.
        bounds = np.quantile(centres[:, 0], np.linspace(0, 1, ranks + 1)[1:-1])
        owner = np.searchsorted(bounds, centres[:, 0])
        # The pieces, and the whole mesh as one piece (the one-rank oracle reads that: one
        # rank reading every piece would hold the seams' points twice).
        for part, count in ((name, ranks), (name + "-whole", 1)):
            write_pieces(output_dir, part, points, offsets, connectivity,
                         owner if count > 1 else np.zeros_like(owner), count)


def write_pieces(output_dir, name, points, offsets, connectivity, owner, ranks):
    """Piece r: the cells `owner` gives rank r, as NAME_r.vtp, and their index NAME.pvtp."""
    from vtkmodules.util.numpy_support import numpy_to_vtk
    from vtkmodules.vtkCommonCore import vtkPoints
    from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
    from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter
    sizes = np.diff(offsets)
    sources = []
    for rank in range(ranks):
        cells = np.flatnonzero(owner == rank)
        corners = np.concatenate([connectivity[offsets[c]:offsets[c + 1]] for c in cells])
        ids = np.unique(corners)
        local = np.full(len(points), -1, np.int64)
        local[ids] = np.arange(len(ids))
        piece = vtkPolyData()
        vtk_points = vtkPoints()
        vtk_points.SetData(numpy_to_vtk(np.ascontiguousarray(points[ids]), deep=True))
        piece.SetPoints(vtk_points)
        cell_array = vtkCellArray()
        cell_array.SetData(
            numpy_to_vtk(np.concatenate([[0], np.cumsum(sizes[cells])]), deep=True,
                         array_type=16),
            numpy_to_vtk(local[corners], deep=True, array_type=16))
        piece.SetPolys(cell_array)
        global_ids = numpy_to_vtk(ids, deep=True, array_type=16)
        global_ids.SetName("GlobalIds")
        piece.GetPointData().SetGlobalIds(global_ids)
        source = f"{name}_{rank}.vtp"
        writer = vtkXMLPolyDataWriter()
        writer.SetFileName(os.path.join(output_dir, source))
        writer.SetInputData(piece)
        writer.SetDataModeToAscii()
        check(writer.Write() == 1, "wrote " + source)
        sources.append(source)
    pieces = "\n".join(f'    <Piece Source="{s}"/>' for s in sources)
    with open(os.path.join(output_dir, name + ".pvtp"), "w") as index:
        index.write(f"""<?xml version="1.0"?>
<VTKFile type="PPolyData" version="0.1" byte_order="LittleEndian" header_type="UInt64">
  <PPolyData GhostLevel="0">
    <PPointData GlobalIds="GlobalIds">
      <PDataArray type="Int64" Name="GlobalIds"/>
    </PPointData>
    <PPoints>
      <PDataArray type="Float32" NumberOfComponents="3"/>
    </PPoints>
{pieces}
  </PPolyData>
</VTKFile>
""")


def serve(plugin, output_dir, name, ranks):
    """Renders as `render` does, on `ranks` pvserver processes."""
    import subprocess
    from paraview.simple import Connect, Disconnect, GetSettingsProxy, LoadPlugin
    from test_client_server import free_port, wait_for_server
    port = free_port()
    log_file = os.path.join(output_dir, f"{name}-pvserver.log")
    with open(log_file, "w") as log:
        server = subprocess.Popen(
            ["mpiexec", "--allow-run-as-root", "--oversubscribe", "-np", str(ranks), "pvserver",
             f"--server-port={port}", "--force-offscreen-rendering"],
            stdout=log, stderr=subprocess.STDOUT,
            # pvpython is an MPI singleton: its Open MPI variables would confuse mpiexec.
            env={k: v for k, v in os.environ.items() if not k.startswith(("OMPI_", "PMIX_"))})
    try:
        check(wait_for_server(server, log_file), f"{ranks} pvserver ranks accept a connection")
        Connect("127.0.0.1", port)
        LoadPlugin(plugin, remote=True, ns=globals())
        GetSettingsProxy("RenderViewSettings").RemoteRenderThreshold = 0.0  # on the server
        render(plugin, output_dir, name)
        Disconnect()
    finally:
        if server.poll() is None:
            server.terminate()
            server.wait(timeout=30)


def render(plugin, output_dir, name):
    from paraview.simple import (AddLight, ColorBy, CreateView, Hide, LoadPlugin,
                                 ProcessIdScalars, Render, SaveScreenshot, Show,
                                 XMLPartitionedPolydataReader)
    LoadPlugin(plugin, remote=False, ns=globals())
    from toonhighlights.paraview import settle
    for mesh in MESHES:
        whole = "-whole" if name == "serial" else ""
        reader = XMLPartitionedPolydataReader(
            FileName=[os.path.join(output_dir, mesh + whole + ".pvtp")])
        view = CreateView("RenderView")
        view.ViewSize = [SIZE, SIZE]
        view.OrientationAxesVisibility = 0
        view.Background = [0.16, 0.18, 0.25]
        view.UseLight = 0  # a headlight alone: the highlight faces the camera, on a seam
        AddLight(view=view).Coords = "Headlight"
        display = Show(reader, view)
        display.SetRepresentationType("Toon Highlights")
        display.DiffuseColor = [0.95, 0.45, 0.2]
        display.ToonPattern = "Star"
        view.CameraPosition = [0.0, 0.0, 1.0]
        view.CameraFocalPoint = [0.0, 0.0, 0.0]
        view.CameraViewUp = [0.0, 1.0, 0.0]
        view.ResetCamera()
        Render(view)
        SaveScreenshot(os.path.join(output_dir, f"{name}-{mesh}.png"), view)
        # The camera turned as a user turns it: the root sees each move before the other
        # ranks do (a filter executing on the root alone hung here once).
        for _ in range(4):
            view.GetActiveCamera().Azimuth(3.0)
            Render(view)
        SaveScreenshot(os.path.join(output_dir, f"{name}-{mesh}-turned.png"), view)
        # Properties changed between renders, as a user changes them: the filters execute
        # on every rank in the next render (executing on the root alone in the bounds pass
        # before it, they hung here once). Settled, so that every pattern is whole.
        display.ToonBrightThreshold = 0.4
        Render(view)
        display.ToonShowHighlights = 0
        Render(view)
        display.ToonShowHighlights = 1
        view.GetActiveCamera().Azimuth(3.0)
        Render(view)
        settle(view)
        SaveScreenshot(os.path.join(output_dir, f"{name}-{mesh}-changed.png"), view)
        ranks = Show(ProcessIdScalars(Input=reader), view)
        ColorBy(ranks, ("POINTS", "ProcessId"))
        Hide(reader, view)
        Render(view)
        SaveScreenshot(os.path.join(output_dir, f"{name}-{mesh}-ranks.png"), view)


def compare(output_dir):
    for mesh in MESHES:
        serial = os.path.join(output_dir, f"serial-{mesh}.png")
        parallel = os.path.join(output_dir, f"parallel-{mesh}.png")
        for name in ("parallel", "server"):
            error = image_error(os.path.join(output_dir, f"{name}-{mesh}.png"), serial)
            check(error < 0.2, f"{mesh}: {name} picture against one rank's: {error:.3f}% of "
                               "pixels differ")
            error = image_error(os.path.join(output_dir, f"{name}-{mesh}-turned.png"),
                                os.path.join(output_dir, f"serial-{mesh}-turned.png"))
            check(error < 0.2, f"{mesh}: {name} after the camera turned, against one rank's: "
                               f"{error:.3f}% of pixels differ")
            error = image_error(os.path.join(output_dir, f"{name}-{mesh}-changed.png"),
                                os.path.join(output_dir, f"serial-{mesh}-changed.png"))
            check(error < 0.2, f"{mesh}: {name} after properties changed between renders, "
                               f"against one rank's: {error:.3f}% of pixels differ")
            ranks = pixels(os.path.join(output_dir, f"{name}-{mesh}-ranks.png"))
            both = np.any(ranks[..., 2] > ranks[..., 0] + 40) and \
                np.any(ranks[..., 0] > ranks[..., 2] + 40)
            check(bool(both), f"{mesh}: {name}: the mesh lies on two ranks")
        star = np.all(pixels(parallel) > 230, axis=-1)  # the pattern's white
        # ProcessIdScalars' colours: rank 0 blue, rank 1 red.
        ranks = pixels(os.path.join(output_dir, f"parallel-{mesh}-ranks.png"))
        blue = ranks[..., 2] > ranks[..., 0] + 40
        red = ranks[..., 0] > ranks[..., 2] + 40
        check(int(star.sum()) > 50, f"{mesh}: the pattern is drawn ({int(star.sum())} px)")
        # One star across the seam: pattern pixels on both ranks' pieces within a few
        # pixels of each other.
        near = np.zeros_like(star)
        for dy in range(-3, 4):
            for dx in range(-3, 4):
                near |= np.roll(np.roll(star & blue, dy, axis=0), dx, axis=1)
        across = int((near & star & red).sum())
        check(across > 10, f"{mesh}: a pattern crosses the seam ({across} px beside it)")
    finish()


def main():
    plugin, mesh_dir, output_dir, step = sys.argv[1:5]
    if step == "write":
        write(mesh_dir, output_dir, int(sys.argv[5]))
        finish()
    elif step == "render":
        render(plugin, output_dir, sys.argv[5])
    elif step == "server":
        serve(plugin, output_dir, sys.argv[5], int(sys.argv[6]))
        finish()
    else:
        compare(output_dir)


main()
