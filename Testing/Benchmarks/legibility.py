"""Pattern legibility on real meshes, still and along an orbit: the share of pattern pixels in
blobs whose solidity (area / convex-hull area) stays near the pattern's own.

Each frame is rendered with VTK (the toon mapper, offscreen) with grey tones, a magenta
highlight colour and no keyline, so a pixel is a pattern pixel when it is magenta (R and B
above G by 0.35). The pattern pixels are split into 4-connected blobs by VTK's
label propagation; a blob's convex hull is taken over its pixels' corners. A whole
star has its own solidity (that of the pattern image's alpha mask, measured the same way); a
star cut by the highlight mask into a blob of the highlight's outline is nearly convex (0.7 to
1). A blob is legible when its solidity is within TOLERANCE of the pattern's own and it has at
least MIN_PIXELS pixels.

usage: legibility.py MESH_DIR [OUT.json] [--frames N] [--size S] [--meshes a,b,c] [--check]
Prints a table (mesh x fit mode: legible share still / over the orbit, blobs per frame).
Runs with /usr/bin/python3 after `source scripts/env.sh`; the scene is toon-render's defaults
(one camera light from -1,1,2, VTK's vtkProperty, OBB up vectors, tracking on).
"""

import argparse
import json
import os
import sys
import time

import numpy
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401
from vtkmodules.vtkIOImage import vtkPNGReader
from vtkmodules.vtkRenderingCore import (vtkActor, vtkLight, vtkRenderer, vtkRenderWindow,
                                         vtkWindowToImageFilter)
from vtkmodules.util.numpy_support import vtk_to_numpy

from toonhighlights import (vtkHighlightClusterFilter, vtkHighlightProjectorFilter,
                            vtkToonMeshReader, vtkToonPolyDataMapper, vtkToonShading)

TOLERANCE = 0.15
MIN_PIXELS = 12
# (name, PatternFit, ClipPatternToHighlight): the paper's, the fits, and the default last.
MODES = [("cover-clip (paper)", 0, True), ("cover", 0, False), ("contain-clip", 1, True),
         ("contain (default)", 1, False), ("screen 32 px", 2, False),
         ("contain + split 4", 1, False)]
# The modes' extra projector settings.
MODE_OPTIONS = {"contain + split 4": dict(SplitElongated=True, MaximumSplit=4)}


def hull_area(points):
    """Area of the convex hull of integer points (Andrew's monotone chain)."""
    points = sorted(set(points))
    if len(points) < 3:
        return 0.0

    def cross(o, a, b):
        return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])

    lower, upper = [], []
    for p in points:
        while len(lower) >= 2 and cross(lower[-2], lower[-1], p) <= 0:
            lower.pop()
        lower.append(p)
    for p in reversed(points):
        while len(upper) >= 2 and cross(upper[-2], upper[-1], p) <= 0:
            upper.pop()
        upper.append(p)
    hull = lower[:-1] + upper[:-1]
    return 0.5 * abs(sum(hull[i][0] * hull[i - 1][1] - hull[i - 1][0] * hull[i][1]
                         for i in range(len(hull))))


def labels_of(mask):
    """4-connected component labels of a boolean mask (0: background), by propagating the
    smallest pixel index across neighbours until nothing changes (numpy only: Debian's VTK
    has no vtkImageConnectivityFilter)."""
    rows, cols = mask.shape
    big = rows * cols + 1
    labels = numpy.where(mask, numpy.arange(1, rows * cols + 1).reshape(rows, cols), big)
    while True:
        lowest = labels.copy()
        lowest[1:, :] = numpy.minimum(lowest[1:, :], labels[:-1, :])
        lowest[:-1, :] = numpy.minimum(lowest[:-1, :], labels[1:, :])
        lowest[:, 1:] = numpy.minimum(lowest[:, 1:], labels[:, :-1])
        lowest[:, :-1] = numpy.minimum(lowest[:, :-1], labels[:, 1:])
        lowest = numpy.where(mask, lowest, big)
        if numpy.array_equal(lowest, labels):
            break
        labels = lowest
    return numpy.where(mask, labels, 0)


def blobs(mask):
    """(pixel count, solidity) of each 4-connected blob of a boolean mask (rows, cols)."""
    labels = labels_of(mask)
    ys, xs = numpy.nonzero(labels)
    if len(xs) == 0:
        return []
    order = numpy.argsort(labels[ys, xs], kind="stable")
    ys, xs = ys[order], xs[order]
    values = labels[ys, xs]
    starts = numpy.flatnonzero(numpy.r_[True, values[1:] != values[:-1]])
    found = []
    for begin, end in zip(starts, list(starts[1:]) + [len(values)]):
        corners = [(x + dx, y + dy) for x, y in zip(xs[begin:end].tolist(), ys[begin:end].tolist())
                   for dx in (0, 1) for dy in (0, 1)]
        found.append((int(end - begin), (end - begin) / max(hull_area(corners), 1.0)))
    return found


def own_solidity(pattern):
    """The solidity of the pattern image's alpha mask (alpha > 0.5)."""
    reader = vtkPNGReader()
    reader.SetFileName(os.path.join(vtkToonShading.GetBuiltInPatternDirectory(), pattern + ".png"))
    reader.Update()
    image = reader.GetOutput()
    cols, rows, _ = image.GetDimensions()
    rgba = vtk_to_numpy(image.GetPointData().GetScalars()).reshape(rows, cols, -1)
    found = blobs(rgba[:, :, -1] > 127)
    area = sum(a for a, _ in found)
    return sum(a * s for a, s in found) / max(area, 1)


def pattern_mask(window):
    grab = vtkWindowToImageFilter()
    grab.SetInput(window)
    grab.ReadFrontBufferOff()
    grab.Update()
    image = grab.GetOutput()
    cols, rows, _ = image.GetDimensions()
    rgb = vtk_to_numpy(image.GetPointData().GetScalars()).reshape(rows, cols, -1)[:, :, :3]
    rgb = rgb.astype(float) / 255.0
    return (rgb[:, :, 0] - rgb[:, :, 1] > 0.35) & (rgb[:, :, 2] - rgb[:, :, 1] > 0.35)


def measure(mesh, fit, clip, frames, size, own, pattern, save=None, floor=None, facing=None,
            spacing=None, options=None, support=None):
    reader = vtkToonMeshReader()
    reader.SetFileName(mesh)
    reader.Update()
    if reader.GetErrorMessage():
        sys.exit("legibility.py: " + reader.GetErrorMessage())
    renderer = vtkRenderer()
    renderer.SetBackground(0, 0, 0)
    light = vtkLight()
    light.SetLightTypeToCameraLight()
    light.SetPosition(-1.0, 1.0, 2.0)
    renderer.AddLight(light)
    actor = vtkActor()
    actor.GetProperty().SetColor(0.6, 0.6, 0.6)
    clusters = vtkHighlightClusterFilter()
    clusters.SetInputConnection(reader.GetOutputPort())
    clusters.SetRenderer(renderer)
    clusters.SetProp3D(actor)
    projectors = vtkHighlightProjectorFilter()
    projectors.SetInputConnection(clusters.GetOutputPort())
    projectors.SetPatternFit(fit)
    projectors.SetClipPatternToHighlight(clip)
    if floor is not None:
        projectors.SetMinimumPatternSize(floor)
    if facing is not None:
        projectors.SetViewFacing(facing)
    if spacing is not None:
        projectors.SetPatternSpacing(spacing)
    if support is not None:
        projectors.SetMinimumPatternSupport(support)
    for name, value in (options or {}).items():
        getattr(projectors, "Set" + name)(value)
    mapper = vtkToonPolyDataMapper()
    mapper.SetInputConnection(projectors.GetOutputPort())
    mapper.SetPattern(pattern)
    shading = mapper.GetShading()
    shading.SetAutomaticHighlightColor(False)
    shading.SetHighlightColor(1.0, 0.0, 1.0)
    actor.SetMapper(mapper)
    renderer.AddActor(actor)
    window = vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.SetSize(size, size)
    window.AddRenderer(renderer)
    renderer.ResetCamera()
    # ResetCamera ran the pipeline for the camera before it: start the tracks afresh, so
    # the still is a first execution and the orbit's coherence starts from it.
    clusters.ResetTracking()
    projectors.ResetCoherence()
    still = None
    legible = total = blob_count = 0
    seconds = 0.0
    for frame in range(frames):
        if frame > 0:
            renderer.GetActiveCamera().Azimuth(360.0 / frames)
            renderer.ResetCameraClippingRange()
        start = time.perf_counter()
        window.Render()
        seconds += time.perf_counter() - start
        if save:
            from vtkmodules.vtkIOImage import vtkPNGWriter
            grab = vtkWindowToImageFilter()
            grab.SetInput(window)
            grab.ReadFrontBufferOff()
            writer = vtkPNGWriter()
            writer.SetInputConnection(grab.GetOutputPort())
            writer.SetFileName(f"{save}-{frame:03d}.png")
            writer.Write()
        found = blobs(pattern_mask(window))
        good = sum(a for a, s in found if a >= MIN_PIXELS and abs(s - own) <= TOLERANCE)
        pixels = sum(a for a, _ in found)
        if frame == 0:
            still = good / pixels if pixels else None
        legible += good
        total += pixels
        blob_count += len(found)
    return {"still": still, "orbit": legible / total if total else None,
            "blobs_per_frame": blob_count / frames, "pattern_pixels_per_frame": total / frames,
            "render_ms_per_frame": 1000.0 * seconds / frames}


def jittered(path, sigma, seed=1):
    """The mesh with its normals turned by about `sigma` radians at random (a noisy scan)."""
    from vtkmodules.vtkFiltersCore import vtkPolyDataNormals
    from vtkmodules.util.numpy_support import numpy_to_vtk as to_vtk
    reader = vtkToonMeshReader()
    reader.SetFileName(path)
    normals = vtkPolyDataNormals()
    normals.SetInputConnection(reader.GetOutputPort())
    normals.SplittingOff()
    normals.Update()
    mesh = normals.GetOutput()
    n = vtk_to_numpy(mesh.GetPointData().GetNormals()).astype(float)
    n += numpy.random.default_rng(seed).normal(0.0, sigma, n.shape)
    n /= numpy.linalg.norm(n, axis=1, keepdims=True)
    array = to_vtk(n.astype(numpy.float32), deep=1)
    array.SetName("Normals")
    mesh.GetPointData().SetNormals(array)
    return mesh


def apply_options(clusters, projectors, options, mesh):
    """Sets `options` ("clusters.Name" on the cluster filter, else on the projector filter;
    a value "N%" is N percent of the mesh's bounding-box diagonal)."""
    diagonal = mesh.GetLength()
    for name, value in options.items():
        if isinstance(value, str) and value.endswith("%"):
            value = float(value[:-1]) / 100.0 * diagonal
        target = clusters if name.startswith("clusters.") else projectors
        getattr(target, "Set" + name.split(".")[-1])(value)


def filter_view(mesh, size, options):
    """The two filters on `mesh` under toon-render's camera light, in an offscreen window of
    `size` pixels (the pixel size the filters read), with `options`, after a first
    execution. The window draws one empty frame first: the projector filter does not count
    executions before a view's first frame as frames (with no frame, an orbit would never
    advance its coherence)."""
    renderer = vtkRenderer()
    light = vtkLight()
    light.SetLightTypeToCameraLight()
    light.SetPosition(-1.0, 1.0, 2.0)
    renderer.AddLight(light)
    window = vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.SetSize(size, size)
    window.AddRenderer(renderer)
    actor = vtkActor()
    clusters = vtkHighlightClusterFilter()
    clusters.SetInputData(mesh)
    clusters.SetRenderer(renderer)
    clusters.SetProp3D(actor)
    projectors = vtkHighlightProjectorFilter()
    projectors.SetInputConnection(clusters.GetOutputPort())
    apply_options(clusters, projectors, options, mesh)
    renderer.ResetCamera(mesh.GetBounds())
    window.Render()
    projectors.Update()
    return renderer, window, clusters, projectors


CONTROLS = [("defaults", {}), ("split 4", dict(SplitElongated=True, MaximumSplit=4)),
            ("merge 5%", dict(MergeDistance="5%")), ("min area 30 px", dict(MinimumClusterArea=30.0)),
            ("smooth 4 rings", {"clusters.NormalSmoothing": 4}),
            ("rotate, scale, squash", dict(PatternRotation=20.0, PatternAxisScale=(1.2, 0.8),
                                           PatternSquash=0.2, PatternOffset=(0.1, 0.0))),
            ("max 5 patterns", dict(MaximumPatterns=5))]


def costs(path, size, frames):
    """Milliseconds per frame of the cluster and projector filters along an orbit (the
    first frame left out), with each control on its own."""
    reader = vtkToonMeshReader()
    reader.SetFileName(path)
    reader.Update()
    mesh = reader.GetOutput()
    rows = []
    for label, options in CONTROLS:
        renderer, window, clusters, projectors = filter_view(mesh, size, options)
        cluster_ms = projector_ms = 0.0
        for _ in range(frames):
            renderer.GetActiveCamera().Azimuth(360.0 / frames)
            start = time.perf_counter()
            clusters.Update()
            middle = time.perf_counter()
            projectors.Update()
            end = time.perf_counter()
            cluster_ms += 1000.0 * (middle - start)
            projector_ms += 1000.0 * (end - middle)
        rows.append({"control": label, "clusters_ms": cluster_ms / frames,
                     "projectors_ms": projector_ms / frames})
    return rows


def abstraction(path, size):
    """Clusters, shown patterns and their mean size in pixels on the clean mesh and on the
    same mesh with jittered normals, with the abstraction controls off, the defaults, and
    the defaults with MinimumClusterSize 3 and MaximumPatterns 12."""
    rows = []
    settings = [("off", dict(PatternSpacing=0.0, MinimumPatternSize=0.0)), ("defaults", {}),
                ("min 3, max 12", dict(MinimumClusterSize=3, MaximumPatterns=12)),
                ("min area 30 px", dict(MinimumClusterArea=30.0)),
                ("smooth 2 rings", {"clusters.NormalSmoothing": 2}),
                ("smooth 4 rings", {"clusters.NormalSmoothing": 4}),
                ("smooth 4, merge", {"clusters.NormalSmoothing": 4, "MergeDistance": "5%"})]
    for surface, mesh in (("clean", jittered(path, 0.0)), ("jittered", jittered(path, 0.15))):
        for label, options in settings:
            renderer, window, clusters, projectors = filter_view(mesh, size, options)
            fd = projectors.GetOutput().GetFieldData()
            k = clusters.GetNumberOfClusters()
            opacity = [fd.GetArray("HighlightPatternOpacity").GetTuple1(c) for c in range(k)]
            extent = [fd.GetArray("HighlightProjectorExtent").GetTuple1(c) for c in range(k)]
            pixel = fd.GetArray("HighlightPixelSize")
            shown = [c for c in range(k) if opacity[c] > 0.0]
            sizes = [2.0 * extent[c] / pixel.GetTuple1(c) for c in shown]
            rows.append({"surface": surface, "controls": label, "clusters": k,
                         "patterns": len(shown),
                         "mean_pattern_pixels": sum(sizes) / len(sizes) if sizes else 0.0})
    return rows


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("mesh_dir")
    parser.add_argument("out", nargs="?")
    parser.add_argument("--frames", type=int, default=24)
    parser.add_argument("--size", type=int, default=400)
    parser.add_argument("--pattern", default="star")
    parser.add_argument("--meshes", default="elephant,bunny00,cow,knot1,fandisk")
    parser.add_argument("--floor", type=float, help="MinimumPatternSize (default: the filter's)")
    parser.add_argument("--facing", type=float, help="ViewFacing (default: the filter's)")
    parser.add_argument("--modes", help="comma-separated mode numbers (default: all)")
    parser.add_argument("--spacing", type=float, help="PatternSpacing (default: the filter's)")
    parser.add_argument("--support", type=float,
                        help="MinimumPatternSupport (default: the filter's)")
    parser.add_argument("--shift", type=float, help="SupportShift (default: the filter's)")
    parser.add_argument("--check", action="store_true",
                        help="fail unless the default keeps more whole patterns than the "
                             "paper's fit on every mesh's still (the smoke test)")
    parser.add_argument("--save", help="write every frame as SAVE/<mesh>-<mode>-<frame>.png")
    args = parser.parse_args()
    own = own_solidity(args.pattern)
    print(f"{args.pattern}: own solidity {own:.3f}; legible: within {TOLERANCE} of it, "
          f">= {MIN_PIXELS} pixels; {args.frames} frames of a {args.size}x{args.size} orbit")
    results = {"pattern": args.pattern, "own_solidity": own, "tolerance": TOLERANCE,
               "min_pixels": MIN_PIXELS, "frames": args.frames, "size": args.size, "meshes": {}}
    print(f"{'mesh':10} {'mode':20} {'still':>7} {'orbit':>7} {'blobs/frame':>12}")
    for name in args.meshes.split(","):
        path = os.path.join(args.mesh_dir, name + ".off")
        results["meshes"][name] = {}
        chosen = [MODES[int(m)] for m in args.modes.split(",")] if args.modes else MODES
        for mode, fit, clip in chosen:
            save = None
            if args.save:
                os.makedirs(args.save, exist_ok=True)
                save = os.path.join(args.save, f"{name}-{mode.split()[0]}")
            options = dict(MODE_OPTIONS.get(mode, {}))
            if args.shift is not None:
                options["SupportShift"] = args.shift
            r = measure(path, fit, clip, args.frames, args.size, own, args.pattern, save, args.floor,
                        args.facing, args.spacing, options, args.support)
            results["meshes"][name][mode] = r

            def share(v):
                return "-" if v is None else f"{100 * v:.0f}%"
            print(f"{name:10} {mode:20} {share(r['still']):>7} {share(r['orbit']):>7} "
                  f"{r['blobs_per_frame']:12.1f}", flush=True)
    name = args.meshes.split(",")[0]
    results["abstraction"] = {"mesh": name, "rows": abstraction(
        os.path.join(args.mesh_dir, name + ".off"), args.size)}
    print(f"abstraction on {name} (normals jittered by N(0, 0.15) per component):")
    print(f"{'surface':10} {'controls':15} {'clusters':>9} {'patterns':>9} {'px across':>10}")
    for row in results["abstraction"]["rows"]:
        print(f"{row['surface']:10} {row['controls']:15} {row['clusters']:9d} "
              f"{row['patterns']:9d} {row['mean_pattern_pixels']:10.1f}")
    results["costs"] = {"mesh": name, "rows": costs(
        os.path.join(args.mesh_dir, name + ".off"), args.size, max(args.frames, 12))}
    print(f"cost per frame on {name} (cluster and projector filters, ms):")
    for row in results["costs"]["rows"]:
        print(f"{row['control']:22} {row['clusters_ms']:8.2f} {row['projectors_ms']:8.2f}")
    if args.out:
        with open(args.out, "w") as f:
            json.dump(results, f, indent=1)
            f.write("\n")
    if args.check:
        for name, modes in results["meshes"].items():
            paper = modes.get(MODES[0][0], {}).get("still") or 0.0
            default = modes.get(MODES[3][0], {}).get("still") or 0.0
            if not default > paper:
                sys.exit(f"legibility.py: {name}: the default fit keeps {default:.0%} whole "
                         f"patterns, the paper's {paper:.0%}")
        print("check: the default fit is more legible than the paper's on every mesh")


if __name__ == "__main__":
    main()
