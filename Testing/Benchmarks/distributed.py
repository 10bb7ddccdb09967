"""Scale-out benchmark: the cluster and projector filters on a sphere of POINTS points split
over the MPI ranks (slabs of longitude), one core per rank.

usage: [mpiexec -np N] pvbatch --symmetric distributed.py POINTS OUTPUT.json [FRAMES] [--check]

Times the first execution (set-up: graph, normals, patches, grids) and the frames of a
camera turning 0.5 degree a frame (Exact search, tracked clusters and smoothed
projectors as by default, MinRectangle up vectors), each as the
slowest rank's, and the bytes each rank sends to the others per frame and at set-up
(GetSentBytes: a rank's contribution to the all-gathers, which deliver it to every other
rank). The highlight faces the camera across a seam between two pieces. Appends one
record to OUTPUT.json (rank 0). --check (the smoke test): fails unless every frame found
the sphere's one highlight, joined across the seam.
"""

import json
import math
import os
import resource
import sys
import time

import numpy as np
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkDoubleArray, vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
from vtkmodules.vtkFiltersSources import vtkSphereSource
from vtkmodules.vtkParallelCore import vtkCommunicator, vtkMultiProcessController
from vtkmodules.vtkRenderingCore import vtkCamera

import toonhighlights.ToonHighlightsFilters as toon

CONTROLLER = vtkMultiProcessController.GetGlobalController()
RANK = CONTROLLER.GetLocalProcessId()
RANKS = CONTROLLER.GetNumberOfProcesses()


def reduce(value, op):
    send = vtkDoubleArray()
    send.InsertNextValue(float(value))
    received = vtkDoubleArray()
    CONTROLLER.AllReduce(send, received, op)
    return received.GetValue(0)


def timed(step):
    """The slowest rank's seconds for `step`."""
    CONTROLLER.Barrier()
    start = time.perf_counter()
    step()
    return reduce(time.perf_counter() - start, vtkCommunicator.MAX_OP)


def piece_of_sphere(points):
    """This rank's slab of longitudes of a whole sphere (the pieces' seams share their
    points' coordinates exactly, as a partitioned mesh's do; vtkSphereSource's own pieces
    compute their seams apart), with global point ids."""
    phi = int(math.sqrt(points / 2.0)) + 2
    sphere = vtkSphereSource()
    sphere.SetThetaResolution(2 * (phi - 2))
    sphere.SetPhiResolution(phi)
    sphere.Update()
    whole = sphere.GetOutput()
    xyz = vtk_to_numpy(whole.GetPoints().GetData())
    polys = whole.GetPolys()
    offsets = vtk_to_numpy(polys.GetOffsetsArray()).astype(np.int64)
    connectivity = vtk_to_numpy(polys.GetConnectivityArray()).astype(np.int64)
    triangles = connectivity.reshape(-1, 3)  # vtkSphereSource makes triangles
    assert len(offsets) == len(triangles) + 1
    centres = xyz[triangles].mean(axis=1)
    longitude = np.mod(np.arctan2(centres[:, 1], centres[:, 0]), 2.0 * np.pi)
    owner = np.minimum((longitude / (2.0 * np.pi) * RANKS).astype(np.int64), RANKS - 1)
    mine = triangles[owner == RANK]
    ids, local = np.unique(mine, return_inverse=True)
    piece = vtkPolyData()
    vtk_points = vtkPoints()
    vtk_points.SetData(numpy_to_vtk(np.ascontiguousarray(xyz[ids]), deep=True))
    piece.SetPoints(vtk_points)
    cells = vtkCellArray()
    cells.SetData(numpy_to_vtk(np.arange(0, 3 * len(mine) + 1, 3, dtype=np.int64), deep=True,
                               array_type=16),
                  numpy_to_vtk(local.astype(np.int64).ravel(), deep=True, array_type=16))
    piece.SetPolys(cells)
    global_ids = numpy_to_vtk(ids.astype(np.int64), deep=True, array_type=16)
    global_ids.SetName("GlobalIds")
    piece.GetPointData().SetGlobalIds(global_ids)
    return piece


def main():
    points, output = int(sys.argv[1]), sys.argv[2]
    frames = int(sys.argv[3]) if len(sys.argv) > 3 else 20
    verify = "--check" in sys.argv[4:]
    toon.vtkHighlightClusterFilter.SetAutomaticThreading(False)  # one core per rank
    mesh = piece_of_sphere(points)
    total = reduce(mesh.GetNumberOfPoints(), vtkCommunicator.SUM_OP)

    camera = vtkCamera()
    camera.SetFocalPoint(0.0, 0.0, 0.0)
    clusters = toon.vtkHighlightClusterFilter()
    clusters.SetCamera(camera)
    clusters.SetSearchModeToExact()
    clusters.SetInputData(mesh)
    projectors = toon.vtkHighlightProjectorFilter()
    projectors.SetUpVectorModeToMinRectangle()
    projectors.SetInputConnection(clusters.GetOutputPort())

    def look(azimuth):
        a = math.radians(azimuth)
        camera.SetPosition(3.0 * math.cos(a), 3.0 * math.sin(a), 0.9)

    look(0.0)  # the seam of longitude 0
    setup_clusters = timed(clusters.Update)
    setup_projectors = timed(projectors.Update)
    setup_bytes = reduce(clusters.GetSentBytes() + projectors.GetSentBytes(),
                         vtkCommunicator.MAX_OP)
    cluster_time = projector_time = sent = 0.0
    found = 0
    for frame in range(1, frames + 1):
        look(0.5 * frame - 0.25 * frames)
        cluster_time += timed(clusters.Update)
        projector_time += timed(projectors.Update)
        sent += reduce(clusters.GetSentBytes() + projectors.GetSentBytes(),
                       vtkCommunicator.MAX_OP)
        found += clusters.GetNumberOfClusters()
    peak = reduce(resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0,
                  vtkCommunicator.MAX_OP)
    if verify and found != frames:
        # pvbatch finalizes MPI when the script returns or raises (not on sys.exit).
        raise RuntimeError(f"{found} clusters in {frames} frames: the highlight is one cluster")
    if RANK != 0:
        return
    record = {
        "points": int(total), "ranks": RANKS, "frames": frames,
        "setup_clusters_s": setup_clusters, "setup_projectors_s": setup_projectors,
        "setup_bytes_per_rank": setup_bytes,
        "frame_clusters_ms": 1e3 * cluster_time / frames,
        "frame_projectors_ms": 1e3 * projector_time / frames,
        "bytes_per_frame_per_rank": sent / frames,
        "clusters_per_frame": found / frames,
        "peak_rss_mb_per_rank": peak,
    }
    records = []
    if os.path.exists(output):
        with open(output) as f:
            records = json.load(f)
    records = [r for r in records if (r["points"], r["ranks"]) != (record["points"], RANKS)]
    records.append(record)
    records.sort(key=lambda r: (r["points"], r["ranks"]))
    with open(output, "w") as f:
        json.dump(records, f, indent=1)
    print(json.dumps(record), flush=True)


main()
