"""Highlight clusters on a mesh distributed over MPI ranks are the whole mesh's.

usage: mpiexec -np N pvbatch --symmetric test_distributed_clusters.py MESH_DIR

Every rank reads the whole mesh, keeps its own piece (the cells whose centres fall in its
slab along a tilted axis, optionally with one ring of ghost cells around them; with three
or more ranks the last one gets no cells; and ParaView's own partition: RedistributeDataSet
of rank 0's mesh, then ExtractSurface) and runs vtkHighlightClusterFilter on it with
the global controller. The oracle is the same filter on the whole mesh with no
controller, on every rank: the global cluster table (counts, lights, peaks exactly;
centres and mean normals to rounding), each piece's cluster ids and member lists, the
normals at the seams, and exactly one rank holding each peak. With global point ids the
cluster order is the whole mesh's; without, the same clusters in another order. Then the
projectors in every up-vector mode, and along a camera orbit the track ids and ages and
the coherent projectors and fades, frame after frame. Every search mode: Randomized with
global ids samples what one rank samples (the same clusters); without, each cluster it
finds must be a whole cluster of the mesh. The hard cases must come up: a
rank with points but no highlight, a highlight a rank holds only in its ghost cells.
"""

import os
import sys

import numpy as np
from vtkmodules.numpy_interface import dataset_adapter as dsa
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkIdTypeArray, vtkIntArray, vtkPoints
from vtkmodules.vtkCommonDataModel import (vtkCellArray, vtkDataSetAttributes,
                                           vtkMultiBlockDataSet, vtkPolyData)
from vtkmodules.vtkParallelCore import vtkCommunicator, vtkMultiProcessController
from vtkmodules.vtkRenderingCore import vtkCamera

import toonhighlights.ToonHighlightsFilters as toon

CONTROLLER = vtkMultiProcessController.GetGlobalController()
RANK = CONTROLLER.GetLocalProcessId()
RANKS = CONTROLLER.GetNumberOfProcesses()
FAILURES = []


def check(condition, message):
    if not condition:
        print(f"rank {RANK}: FAIL {message}", flush=True)
        FAILURES.append(message)


def all_ranks_sum(value):
    send = vtkIntArray()
    send.InsertNextValue(int(value))
    received = vtkIntArray()
    CONTROLLER.AllReduce(send, received, vtkCommunicator.SUM_OP)
    return received.GetValue(0)


def read(path):
    reader = toon.vtkToonMeshReader()
    reader.SetFileName(path)
    reader.Update()
    return reader.GetOutput()


def cells_of(mesh):
    polys = mesh.GetPolys()
    offsets = vtk_to_numpy(polys.GetOffsetsArray()).astype(np.int64)
    connectivity = vtk_to_numpy(polys.GetConnectivityArray()).astype(np.int64)
    return offsets, connectivity


def piece_of(mesh, ghost_ring, with_global_ids, input_normals):
    """This rank's piece: the owned cells, plus a ring of ghost cells when asked."""
    points = dsa.WrapDataObject(mesh).Points
    offsets, connectivity = cells_of(mesh)
    sizes = np.diff(offsets)
    centres = np.add.reduceat(points[connectivity], offsets[:-1]) / sizes[:, None]
    # Slabs along a tilted axis, so the seams cut the highlights at an angle.
    depth = centres @ np.array([0.83, 0.47, 0.31])
    used = RANKS - 1 if RANKS >= 3 else RANKS  # with three ranks the last one is empty
    bounds = np.quantile(depth, np.linspace(0.0, 1.0, used + 1)[1:-1])
    owner = np.searchsorted(bounds, depth)
    owned = owner == RANK
    cell_of = np.repeat(np.arange(len(sizes)), sizes)
    keep = owned.copy()
    if ghost_ring:
        near = np.zeros(len(points), bool)
        near[connectivity[owned[cell_of]]] = True
        touching = np.zeros(len(sizes), bool)
        np.logical_or.at(touching, cell_of, near[connectivity])
        keep |= touching
    kept = np.flatnonzero(keep)
    kept_corners = np.concatenate([connectivity[offsets[c]:offsets[c + 1]] for c in kept]) \
        if len(kept) else np.zeros(0, np.int64)
    global_ids = np.unique(kept_corners)
    # A local numbering that does not follow the global one.
    global_ids = global_ids[np.random.default_rng(RANK).permutation(len(global_ids))]
    local_of = np.full(len(points), -1, np.int64)
    local_of[global_ids] = np.arange(len(global_ids))

    piece = vtkPolyData()
    vtk_points = vtkPoints()
    vtk_points.SetDataTypeToDouble()
    vtk_points.SetData(numpy_to_vtk(np.ascontiguousarray(points[global_ids]), deep=True))
    piece.SetPoints(vtk_points)
    new_offsets = np.concatenate([[0], np.cumsum(sizes[kept])]).astype(np.int64)
    cells = vtkCellArray()
    cells.SetData(numpy_to_vtk(new_offsets, deep=True, array_type=16),
                  numpy_to_vtk(local_of[kept_corners], deep=True, array_type=16))
    piece.SetPolys(cells)
    if with_global_ids:
        ids = numpy_to_vtk(global_ids, deep=True, array_type=16)
        ids.SetName("GlobalIds")
        piece.GetPointData().SetGlobalIds(ids)
    if input_normals is not None:
        normals = numpy_to_vtk(np.ascontiguousarray(input_normals[global_ids]), deep=True)
        normals.SetName("Normals")
        piece.GetPointData().SetNormals(normals)
    owned_points = np.zeros(len(global_ids), bool)
    for c in np.flatnonzero(owned):
        owned_points[local_of[connectivity[offsets[c]:offsets[c + 1]]]] = True
    if ghost_ring:
        cell_ghosts = np.where(owned[kept], 0, vtkDataSetAttributes.DUPLICATECELL)
        array = numpy_to_vtk(cell_ghosts.astype(np.uint8), deep=True)
        array.SetName(vtkDataSetAttributes.GhostArrayName())
        piece.GetCellData().AddArray(array)
        point_ghosts = np.where(owned_points, 0, vtkDataSetAttributes.DUPLICATEPOINT)
        array = numpy_to_vtk(point_ghosts.astype(np.uint8), deep=True)
        array.SetName(vtkDataSetAttributes.GhostArrayName())
        piece.GetPointData().AddArray(array)
    return piece, global_ids, owned_points


def redistribute(mesh, with_global_ids):
    """ParaView's RedistributeDataSet (its defaults) of the whole mesh from rank 0, then
    ExtractSurface: this rank's piece, and each of its points' index in the whole mesh.
    (On Debian 12 its transfers need libToonExpatFix preloaded: Plugin/ExpatFix.)"""
    from paraview import simple

    source = vtkPolyData()
    if RANK == 0:
        source.DeepCopy(mesh)
        n = mesh.GetNumberOfPoints()
        index = numpy_to_vtk(np.arange(n, dtype=np.int64), deep=True, array_type=16)
        index.SetName("WholeIndex")
        source.GetPointData().AddArray(index)
        if with_global_ids:
            ids = numpy_to_vtk(np.arange(n, dtype=np.int64), deep=True, array_type=16)
            ids.SetName("GlobalIds")
            source.GetPointData().SetGlobalIds(ids)
    producer = simple.PVTrivialProducer()
    producer.GetClientSideObject().SetOutput(source)
    redistributed = simple.RedistributeDataSet(Input=producer)
    surface = simple.ExtractSurface(Input=redistributed)
    surface.UpdatePipeline()
    piece = vtkPolyData()
    piece.DeepCopy(surface.GetClientSideObject().GetOutputDataObject(0))
    for proxy in (surface, redistributed, producer):
        simple.Delete(proxy)
    whole_index = np.zeros(0, np.int64)
    if piece.GetNumberOfPoints():
        whole_index = vtk_to_numpy(piece.GetPointData().GetArray("WholeIndex")).astype(np.int64)
    piece.GetPointData().RemoveArray("WholeIndex")
    if with_global_ids:
        piece.GetPointData().SetActiveGlobalIds("GlobalIds")
    check(piece.GetNumberOfCells() > 0, "RedistributeDataSet gave this rank a piece")
    check(all_ranks_sum(piece.GetNumberOfCells()) == mesh.GetNumberOfCells(),
          "RedistributeDataSet: every cell on one rank")
    check(with_global_ids == (piece.GetPointData().GetGlobalIds() is not None),
          "the global ids came through")
    return piece, whole_index


def cluster(mesh, camera, mode, controller, smoothing=0, by_position=False):
    filt = toon.vtkHighlightClusterFilter()
    filt.SetController(controller)
    filt.SetCamera(camera)
    filt.SetSearchMode(mode)
    filt.SetNormalSmoothing(smoothing)
    filt.SetSampleByPosition(by_position)
    filt.SetInputData(mesh)
    filt.Update()
    return filt.GetOutput()


def field(output, name):
    array = output.GetFieldData().GetArray(name)
    return vtk_to_numpy(array) if array is not None and array.GetNumberOfTuples() else \
        np.zeros((0,))


def cases(whole, piece, global_ids, owned_points):
    """The hard cases this piece saw: points but no highlight of its own while the mesh has
    some, and highlights it holds only as ghost points (their owner has them)."""
    members = field(piece, "HighlightMemberIds")
    k = len(field(whole, "HighlightVertexCount"))
    lonely = int(len(global_ids) > 0 and len(members) == 0 and k > 0)
    ghost_only = 0
    if len(global_ids) and not owned_points.all():
        ids = dsa.WrapDataObject(whole).PointData["HighlightClusterId"]
        ghost = set(global_ids[~owned_points].tolist())
        owned = set(global_ids[owned_points].tolist())
        for c in range(k):
            points = set(np.flatnonzero(ids == c).tolist())
            ghost_only += int(points <= ghost and not points & owned)
    return lonely, ghost_only


def spanning(k, cluster_ids):
    """How many clusters have points on two ranks or more."""
    here = vtkIntArray()
    for c in range(k):
        here.InsertNextValue(1 if np.any(cluster_ids == c) else 0)
    ranks = vtkIntArray()
    CONTROLLER.AllReduce(here, ranks, vtkCommunicator.SUM_OP)
    return sum(1 for c in range(k) if ranks.GetValue(c) >= 2)


def compare(name, whole, piece, global_ids, owned_points, with_global_ids, extent):
    label = f"{name}: "
    k = whole.GetFieldData().GetArray("HighlightVertexCount").GetNumberOfTuples()
    kp = piece.GetFieldData().GetArray("HighlightVertexCount").GetNumberOfTuples()
    check(k == kp, label + f"{kp} clusters, the whole mesh has {k}")
    check(k > 0, label + "the view has highlights")
    if k != kp or k == 0:
        return spanning(0, np.zeros(0))
    counts = field(whole, "HighlightVertexCount")
    centres = field(whole, "HighlightCenter").reshape(-1, 3)
    order = np.arange(k)
    piece_centres = field(piece, "HighlightCenter").reshape(-1, 3)
    if not with_global_ids:
        # Match each distributed cluster to the whole mesh's by its centre.
        order = np.array([int(np.argmin(np.linalg.norm(centres - c, axis=1)))
                          for c in piece_centres])
        check(len(set(order.tolist())) == k, label + "clusters matched one to one")
    check(np.array_equal(field(piece, "HighlightVertexCount"), counts[order]),
          label + "vertex counts")
    check(np.array_equal(field(piece, "HighlightLightIndex"),
                         field(whole, "HighlightLightIndex")[order]), label + "lights")
    # Normals summed in another order may differ in their last bit at the seams.
    check(np.allclose(field(piece, "HighlightPeakIntensity"),
                      field(whole, "HighlightPeakIntensity")[order], rtol=1e-12, atol=0),
          label + "peaks")
    check(np.allclose(piece_centres, centres[order], rtol=0, atol=1e-12 * extent),
          label + "centres")
    check(np.allclose(field(piece, "HighlightMeanNormal").reshape(-1, 3),
                      field(whole, "HighlightMeanNormal").reshape(-1, 3)[order],
                      rtol=0, atol=1e-12), label + "mean normals")
    peaks = field(piece, "HighlightPeakPointId").astype(np.int64)
    holders = vtkIntArray()
    for c in range(k):
        holders.InsertNextValue(1 if peaks[c] >= 0 else 0)
    total = vtkIntArray()
    CONTROLLER.AllReduce(holders, total, vtkCommunicator.SUM_OP)
    check(all(total.GetValue(c) == 1 for c in range(k)), label + "one rank holds each peak")
    whole_peaks = field(whole, "HighlightPeakPointId").astype(np.int64)[order]
    held = peaks >= 0
    if with_global_ids:
        check(np.array_equal(global_ids[peaks[held]], whole_peaks[held]), label + "peak points")
    else:  # ties (welded duplicates) may go to another point of the same intensity
        intensity = dsa.WrapDataObject(whole).PointData["ToonIntensity"]
        check(np.array_equal(intensity[global_ids[peaks[held]]], intensity[whole_peaks[held]]),
              label + "peak points")

    if len(global_ids) == 0:
        return spanning(k, np.zeros(0))  # an empty piece: the table alone
    # Per point: the whole mesh's cluster (renumbered) at every point this piece owns.
    inverse = np.empty(k, np.int64)
    inverse[order] = np.arange(k)
    whole_ids = dsa.WrapDataObject(whole).PointData["HighlightClusterId"][global_ids]
    expected = np.where(whole_ids >= 0, inverse[np.maximum(whole_ids, 0)], -1)
    got = dsa.WrapDataObject(piece).PointData["HighlightClusterId"]
    check(np.array_equal(got[owned_points], expected[owned_points]), label + "cluster ids")
    check(np.all(got[~owned_points] == -1), label + "ghost-only points in no cluster")
    members = field(piece, "HighlightMemberIds").astype(np.int64)
    member_offsets = np.append(field(piece, "HighlightMemberOffset").astype(np.int64),
                               len(members))
    lists_ok = True
    for c in range(k):
        listed = members[member_offsets[c]:member_offsets[c + 1]]
        lists_ok &= np.array_equal(listed, np.flatnonzero(got == c))
    check(lists_ok, label + "member lists")
    whole_normals = dsa.WrapDataObject(whole).PointData["Normals"]
    piece_normals = dsa.WrapDataObject(piece).PointData["Normals"]
    check(np.allclose(piece_normals[owned_points], whole_normals[global_ids][owned_points],
                      rtol=0, atol=1e-6), label + "normals at the seams")
    return spanning(k, got)


def whole_clusters(name, exhaustive, piece, extent):
    """Each cluster Randomized finds is a whole cluster of the mesh, never the part in one
    piece."""
    counts = field(exhaustive, "HighlightVertexCount")
    centres = field(exhaustive, "HighlightCenter").reshape(-1, 3)
    found = field(piece, "HighlightCenter").reshape(-1, 3)
    check(len(found) > 0, f"{name}: clusters found")
    for c, centre in enumerate(found):
        match = int(np.argmin(np.linalg.norm(centres - centre, axis=1))) if len(centres) else -1
        check(match >= 0 and np.allclose(centre, centres[match], rtol=0, atol=1e-12 * extent)
              and field(piece, "HighlightVertexCount")[c] == counts[match],
              f"{name}: cluster {c} is a whole cluster of the mesh")


PROJECTOR_ARRAYS = ("HighlightProjectorPosition", "HighlightProjectorLook", "HighlightProjectorUp",
                    "HighlightProjectorMatrix", "HighlightDepthRange", "HighlightPatternOpacity",
                    "HighlightProjectorTrackId", "HighlightPatternId", "HighlightProjectorParent")


SHIFTED = []  # the patterns each projector filter moved to be held whole (SupportShift)


def project(clusters, mode, controller, split=False):
    filt = toon.vtkHighlightProjectorFilter()
    filt.SetController(controller)
    filt.SetUpVectorMode(mode)
    if split:  # long highlights get several patterns (SplitAspect 1.5: more of them split)
        filt.SetSplitElongated(True)
        filt.SetSplitAspect(1.5)
    filt.SetInputData(clusters)
    filt.Update()
    SHIFTED.append(filt.GetNumberOfShiftedPatterns())
    return filt.GetOutput()


def compare_projectors(name, whole, piece, global_ids, owned_points, extent):
    """The same projectors as on the whole mesh, and the same projector at every point."""
    label = f"{name}: "
    for array in PROJECTOR_ARRAYS:
        a, b = field(whole, array), field(piece, array)
        check(a.shape == b.shape and np.allclose(a, b, rtol=1e-9, atol=1e-9 * extent),
              label + array)
    if len(global_ids) == 0:
        return
    ids = dsa.WrapDataObject(piece).PointData["HighlightProjectorId"]
    expected = dsa.WrapDataObject(whole).PointData["HighlightProjectorId"][global_ids]
    check(np.array_equal(ids[owned_points], expected[owned_points]),
          label + "projector of every point (patterns continue across the seams)")


def orbit(name, mesh, centre, extent, mode, frames=8):
    """Along a camera orbit, the distributed tracks, the coherent projectors and their fades
    are the whole mesh's on one rank, frame after frame (Randomized: with its frame
    coherence, the previous frame's clusters seeding the next)."""
    piece, global_ids, owned = piece_of(mesh, False, True, None)
    camera = vtkCamera()
    chains = []
    for data, controller in ((mesh, None), (piece, CONTROLLER)):
        clusters = toon.vtkHighlightClusterFilter()
        clusters.SetController(controller)
        clusters.SetCamera(camera)
        clusters.SetSearchMode(mode)
        clusters.SetInputData(data)
        projectors = toon.vtkHighlightProjectorFilter()
        projectors.SetController(controller)
        projectors.SetInputConnection(clusters.GetOutputPort())
        chains.append(projectors)
    tracked = 0
    for frame in range(frames):
        angle = np.radians(4.0 * frame)
        direction = np.array([0.47 * np.cos(angle) - 0.3 * np.sin(angle), -0.83,
                              0.47 * np.sin(angle) + 0.3 * np.cos(angle)])
        camera.SetFocalPoint(*centre)
        camera.SetPosition(*(centre + 3.0 * extent * direction))
        for chain in chains:
            chain.Update()
        whole, out = (chain.GetOutput() for chain in chains)
        label = f"{name} orbit mode {mode} frame {frame}: "
        check(np.array_equal(field(whole, "HighlightVertexCount"),
                             field(out, "HighlightVertexCount")), label + "vertex counts")
        for array in ("HighlightTrackId", "HighlightTrackAge"):
            check(np.array_equal(field(whole, array), field(out, array)), label + array)
        compare_projectors(label + "coherent", whole, out, global_ids, owned, extent)
        tracked += int(np.count_nonzero(field(out, "HighlightTrackAge") > 0))
    check(tracked > 0, f"{name} orbit: tracks persist")


def composite_leaves(meshes, views):
    """Composite input whose leaves each live on one rank (as ParaView's multiblock readers
    spread them), null on the others: every leaf's clusters and projectors are one rank's
    on that leaf, on every rank (the filters walk the leaves themselves, so no rank waits
    for another: the composite pipeline would run them only for the leaves a rank holds)."""
    names = list(meshes)
    blocks = vtkMultiBlockDataSet()
    blocks.SetNumberOfBlocks(len(names))
    for b, name in enumerate(names):
        if b % RANKS == RANK:
            blocks.SetBlock(b, meshes[name])
    camera = vtkCamera()
    camera.SetPosition(*(4.0 * np.array(views[0])))
    clusters = toon.vtkHighlightClusterFilter()
    clusters.SetController(CONTROLLER)
    clusters.SetCamera(camera)
    clusters.SetInputData(blocks)
    projectors = toon.vtkHighlightProjectorFilter()
    projectors.SetController(CONTROLLER)
    projectors.SetUpVectorMode(1)
    projectors.SetInputConnection(clusters.GetOutputPort())
    projectors.Update()
    out = projectors.GetOutputDataObject(0)
    held = 0
    for b, name in enumerate(names):
        leaf = out.GetBlock(b)
        alone = project(cluster(meshes[name], camera, 0, None), 1, None)
        # A rank without the leaf gets no points of it, and its tables all the same.
        here = b % RANKS == RANK
        check(leaf is not None and (leaf.GetNumberOfPoints() > 0) == here,
              f"composite: leaf {name} on rank {RANK}: its points where they are")
        held += int(here)
        if leaf is None:
            continue
        for array in ("HighlightVertexCount", "HighlightCenter") + PROJECTOR_ARRAYS:
            check(np.array_equal(field(alone, array), field(leaf, array)),
                  f"composite: leaf {name}: {array} as one rank's")
    check(all_ranks_sum(held) == len(names), "composite: every leaf clustered once")


def one_rank_holds_all(name, mesh, views, extent):
    """Rank 0 holds the whole mesh; the others an empty vtkPolyData with no points object
    at all (what a rank without data may get): the whole mesh's clusters and projectors."""
    piece = mesh if RANK == 0 else vtkPolyData()
    camera = vtkCamera()
    camera.SetPosition(*(4.0 * extent * np.array(views[1])))
    whole = cluster(mesh, camera, toon.vtkHighlightClusterFilter.Exact, None)
    out = cluster(piece, camera, toon.vtkHighlightClusterFilter.Exact, CONTROLLER)
    for array in ("HighlightVertexCount", "HighlightCenter", "HighlightMeanNormal"):
        check(np.array_equal(field(whole, array), field(out, array)),
              f"{name} on rank 0 alone: {array}")
    compare_projectors(f"{name} on rank 0 alone", project(whole, 1, None),
                       project(out, 1, CONTROLLER),
                       np.arange(mesh.GetNumberOfPoints()) if RANK == 0 else np.zeros(0, int),
                       np.ones(mesh.GetNumberOfPoints() if RANK == 0 else 0, bool), extent)


def main():
    mesh_dir = sys.argv[1]
    sphere = toon.vtkToonSphereSource()
    sphere.SetSubdivisionLevels(5)
    sphere.Update()
    meshes = {"sphere": sphere.GetOutput()}
    for name in ("elephant", "cow", "knot1"):
        meshes[name] = read(os.path.join(mesh_dir, name + ".off"))
    for mesh in meshes.values():
        mesh.GetPointData().SetNormals(None)  # the filter computes them, across the seams
    # The last view looks across the seam of two pieces: the sphere's highlight straddles it.
    views = ([0.3, 0.2, 1.0], [-1.0, 0.4, 0.2], [0.47, -0.83, 0.0])
    lonely = ghost_only = splits = 0
    for name, mesh in meshes.items():
        crossing = redistributed_crossing = 0
        redistributed = {ids: redistribute(mesh, ids) for ids in (True, False)}
        bounds = np.array(mesh.GetBounds())
        centre = 0.5 * (bounds[0::2] + bounds[1::2])
        extent = float(np.max(bounds[1::2] - bounds[0::2]))
        for v, direction in enumerate(views):
            camera = vtkCamera()
            camera.SetFocalPoint(*centre)
            camera.SetPosition(*(centre + 3.0 * extent * np.array(direction)))
            exhaustive = cluster(mesh, camera, toon.vtkHighlightClusterFilter.Exhaustive, None)
            for mode in (toon.vtkHighlightClusterFilter.Exhaustive,
                         toon.vtkHighlightClusterFilter.Exact,
                         toon.vtkHighlightClusterFilter.Randomized):
                computed = cluster(mesh, camera, mode, None)
                # The same with the input's normals (then ghost-only points must stay out).
                normals = np.array(dsa.WrapDataObject(computed).PointData["Normals"])
                with_normals = vtkPolyData()
                with_normals.ShallowCopy(mesh)
                array = numpy_to_vtk(normals, deep=True)
                array.SetName("Normals")
                with_normals.GetPointData().SetNormals(array)
                given_whole = cluster(with_normals, camera, mode, None)
                by_position = {False: cluster(mesh, camera, mode, None, by_position=True),
                               True: cluster(with_normals, camera, mode, None,
                                             by_position=True)}
                for ghosts in (False, True):
                    for ids in (True, False):
                        for given, whole in ((None, computed), (normals, given_whole)):
                            piece, global_ids, owned = piece_of(mesh, ghosts, ids, given)
                            out = cluster(piece, camera, mode, CONTROLLER)
                            tag = (f"{name} view {v} mode {mode} ghosts {ghosts} "
                                   f"global ids {ids} input normals {given is not None}")
                            if mode == toon.vtkHighlightClusterFilter.Randomized and not ids:
                                # Without global ids the pieces sample by position: one
                                # rank's clusters with SampleByPosition.
                                whole_clusters(tag, exhaustive, out, extent)
                                whole = by_position[given is not None]
                            crossing += compare(tag, whole, out, global_ids, owned, ids,
                                                extent)
                            seen = cases(whole, out, global_ids, owned)
                            lonely += seen[0]
                            ghost_only += seen[1]
                # NormalSmoothing: its rounds reach across the seams.
                smoothed = cluster(mesh, camera, mode, None, smoothing=3)
                for ghosts in (False, True):
                    piece, global_ids, owned = piece_of(mesh, ghosts, True, None)
                    tag = f"{name} view {v} mode {mode} ghosts {ghosts} NormalSmoothing 3"
                    if mode == toon.vtkHighlightClusterFilter.Randomized:
                        continue  # (samples as above; the smoothing is the same code)
                    crossing += compare(tag, smoothed,
                                        cluster(piece, camera, mode, CONTROLLER, smoothing=3),
                                        global_ids, owned, True, extent)
                # ParaView's own partition: RedistributeDataSet, no ghost cells.
                for ids, (piece, whole_index) in redistributed.items():
                    out = cluster(piece, camera, mode, CONTROLLER)
                    tag = f"{name} redistributed view {v} mode {mode} global ids {ids}"
                    whole = computed
                    if mode == toon.vtkHighlightClusterFilter.Randomized and not ids:
                        whole_clusters(tag, exhaustive, out, extent)
                        whole = by_position[False]
                    redistributed_crossing += compare(tag, whole, out, whole_index,
                                                      np.ones(len(whole_index), bool), ids,
                                                      extent)
        one_rank_holds_all(name, mesh, views, extent)
        check(crossing > 0, f"{name}: a highlight crosses a seam")
        check(redistributed_crossing > 0,
              f"{name}: a highlight crosses a seam of RedistributeDataSet's pieces")
        for mode in (toon.vtkHighlightClusterFilter.Exact,
                     toon.vtkHighlightClusterFilter.Randomized):
            orbit(name, mesh, centre, extent, mode)
        # Projectors from the whole clusters, in every up-vector mode (Curvature's jet sees
        # the peak's neighbourhood from every piece, with ghost cells or without).
        camera = vtkCamera()
        camera.SetFocalPoint(*centre)
        camera.SetPosition(*(centre + 3.0 * extent * np.array(views[-1])))
        whole = cluster(mesh, camera, toon.vtkHighlightClusterFilter.Exhaustive, None)
        for ghosts in (False, True):
            piece, global_ids, owned = piece_of(mesh, ghosts, True, None)
            clusters = cluster(piece, camera, toon.vtkHighlightClusterFilter.Exhaustive,
                               CONTROLLER)
            for mode in (0, 1, 2, 3):
                compare_projectors(f"{name} projectors mode {mode} ghosts {ghosts}",
                                   project(whole, mode, None),
                                   project(clusters, mode, CONTROLLER), global_ids, owned,
                                   extent)
            # SplitElongated splits the whole cluster alike on every rank.
            whole_split = project(whole, 1, None, split=True)
            compare_projectors(f"{name} split projectors ghosts {ghosts}", whole_split,
                               project(clusters, 1, CONTROLLER, split=True), global_ids,
                               owned, extent)
            parents = field(whole_split, "HighlightProjectorParent")
            splits += int(np.count_nonzero(parents != np.arange(len(parents))))
        piece, whole_index = redistributed[True]
        clusters = cluster(piece, camera, toon.vtkHighlightClusterFilter.Exhaustive, CONTROLLER)
        for mode in (0, 1, 2, 3):
            compare_projectors(f"{name} redistributed projectors mode {mode}",
                               project(whole, mode, None), project(clusters, mode, CONTROLLER),
                               whole_index, np.ones(len(whole_index), bool), extent)
    composite_leaves(meshes, views)
    # The hard cases came up (their tables were checked above with the rest).
    check(splits > 0, "SplitElongated split a highlight")
    check(sum(SHIFTED) > 0, f"SupportShift moved a pattern ({sum(SHIFTED)} moves in "
          f"{len(SHIFTED)} executions)")
    check(all_ranks_sum(lonely) > 0, "a rank with points and no highlight of its own")
    check(all_ranks_sum(ghost_only) > 0, "a highlight that a rank holds only in ghost cells")
    failed = all_ranks_sum(len(FAILURES))
    if RANK == 0:
        print(f"{RANKS} ranks: {failed} failed check(s)" if failed else
              f"{RANKS} ranks: all checks passed", flush=True)
    # pvbatch finalizes MPI when the script returns (sys.exit would skip it); a script
    # that raises makes it exit non-zero.
    if failed:
        raise RuntimeError(f"{failed} failed check(s)")


main()
