#!/usr/bin/python3
"""Turns the benchmarks' Google Benchmark JSON into docs/performance.md and PNG plots.

    /usr/bin/python3 scripts/bench_report.py JSON_DIR OUT_DIR [--elapsed SECONDS]

JSON_DIR holds bench-cluster-search.json, bench-accuracy.json, bench-projectors.json and
bench-render.json (any of them may be missing: its sections say so) and bench-machine.json
(written by scripts/bench). OUT_DIR receives performance.md and images/bench-*.png. The
plots are drawn with VTK's charts (vtkChartXY) offscreen, so this needs an X display
(xvfb-run) and ParaView's vtkmodules (/usr/bin/python3 or pvpython). Exits with 1 and a
one-line message when the input is unusable.
"""
import json
import math
import os
import sys

STAGES_FILE = "bench-cluster-search.json"
ACCURACY_FILE = "bench-accuracy.json"
PROJECTORS_FILE = "bench-projectors.json"
RENDER_FILE = "bench-render.json"
TEMPORAL_FILE = "bench-temporal.json"
TIMESTEPS_FILE = "bench-timesteps.json"
INTENSITY_FILE = "bench-intensity.json"
SETUP_FILE = "bench-setup.json"
PARAVIEW_FILE = "bench-paraview.json"
MACHINE_FILE = "bench-machine.json"
UNIT_MS = {"ns": 1e-6, "us": 1e-3, "ms": 1.0, "s": 1e3}


def fail(message):
    sys.stderr.write("bench_report: %s\n" % message)
    sys.exit(1)


class Result:
    """One benchmark: name parts, milliseconds per iteration, counters."""

    def __init__(self, entry):
        parts = [p for p in entry["name"].split("/")
                 if p not in ("manual_time", "real_time") and not p.startswith("iterations:")
                 and not p.startswith("min_time:")]
        self.threads = 1
        if parts and parts[-1].startswith("threads:"):
            self.threads = int(parts[-1].split(":")[1])
            parts = parts[:-1]
        self.parts = parts
        self.ms = float(entry["real_time"]) * UNIT_MS[entry.get("time_unit", "ns")]
        self.counters = {k: v for k, v in entry.items() if isinstance(v, (int, float))}

    def __getitem__(self, key):
        return self.counters.get(key, float("nan"))


def load(directory, name):
    path = os.path.join(directory, name)
    if not os.path.exists(path):
        return None, []
    try:
        with open(path) as f:
            data = json.load(f)
    except (OSError, ValueError) as error:
        fail("%s: not Google Benchmark JSON (%s)" % (path, error))
    if "benchmarks" not in data:
        fail("%s: no 'benchmarks' list" % path)
    results = [Result(b) for b in data["benchmarks"]
               if b.get("run_type", "iteration") == "iteration" and "error_occurred" not in b]
    return data.get("context", {}), results


def find(results, *parts, threads=None):
    for r in results:
        if tuple(r.parts[:len(parts)]) == parts and (threads is None or r.threads == threads):
            return r
    return None


def meshes_of(results, stage):
    """Mesh labels in run order (smallest first within a family)."""
    seen = []
    for r in results:
        if r.parts[0] == stage and len(r.parts) >= 3 and r.parts[2] not in seen:
            seen.append(r.parts[2])
    return seen


def fmt_ms(value):
    if value is None or (isinstance(value, float) and math.isnan(value)):
        return "—"
    if value >= 100:
        return "%.0f" % value
    if value >= 10:
        return "%.1f" % value
    if value >= 1:
        return "%.2f" % value
    return "%.3f" % value


def fmt_int(value):
    if value is None or (isinstance(value, float) and math.isnan(value)):
        return "—"
    return "{:,}".format(int(round(value)))


def fmt_ratio(a, b):
    if a is None or b is None or not b > 0:
        return "—"
    return "%.0f×" % (a / b) if a / b >= 10 else "%.1f×" % (a / b)


def ms(result):
    return result.ms if result else None


def table(header, rows, align=None):
    align = align or ["---:"] * len(header)
    lines = ["| " + " | ".join(header) + " |", "|" + "|".join(align) + "|"]
    lines += ["| " + " | ".join(str(c) for c in row) + " |" for row in rows]
    return "\n".join(lines) + "\n"


# ---------------------------------------------------------------------------------------------
# Plots with VTK's charts


def chart_png(path, title, x_title, y_title, series, log_x=False, log_y=False, y_range=None,
              legend="top-right", x_range=None):
    """series: list of (label, xs, ys, 'line'|'points', (r, g, b)). Writes a PNG; `legend`
    is the corner the legend goes in (where the data leaves room)."""
    from vtkmodules.vtkChartsCore import vtkAxis, vtkChart, vtkChartLegend, vtkChartXY
    from vtkmodules.vtkCommonCore import vtkFloatArray
    from vtkmodules.vtkCommonDataModel import vtkTable
    from vtkmodules.vtkIOImage import vtkPNGWriter
    from vtkmodules.vtkRenderingCore import vtkWindowToImageFilter
    from vtkmodules.vtkViewsContext2D import vtkContextView
    import vtkmodules.vtkRenderingContextOpenGL2  # noqa: F401  (the context device)
    import vtkmodules.vtkRenderingOpenGL2  # noqa: F401

    view = vtkContextView()
    view.GetRenderer().SetBackground(1.0, 1.0, 1.0)
    window = view.GetRenderWindow()
    window.SetOffScreenRendering(1)
    window.SetMultiSamples(0)
    window.SetSize(900, 560)
    chart = vtkChartXY()
    view.GetScene().AddItem(chart)
    chart.SetTitle(title)
    chart.GetTitleProperties().SetFontSize(16)
    chart.SetShowLegend(True)
    vertical, horizontal = legend.split("-")
    chart.GetLegend().SetVerticalAlignment(
        vtkChartLegend.TOP if vertical == "top" else vtkChartLegend.BOTTOM)
    chart.GetLegend().SetHorizontalAlignment(
        vtkChartLegend.LEFT if horizontal == "left" else vtkChartLegend.RIGHT)
    bottom = chart.GetAxis(vtkAxis.BOTTOM)
    left = chart.GetAxis(vtkAxis.LEFT)
    bottom.SetTitle(x_title)
    left.SetTitle(y_title)
    bottom.SetLogScale(log_x)
    left.SetLogScale(log_y)
    if y_range:
        left.SetBehavior(vtkAxis.FIXED)
        left.SetRange(*y_range)
    if x_range:
        bottom.SetBehavior(vtkAxis.FIXED)
        bottom.SetRange(*x_range)
    keep = []
    for label, xs, ys, kind, colour in series:
        points = [(x, y) for x, y in zip(xs, ys)
                  if x is not None and y is not None and not math.isnan(x) and not math.isnan(y)
                  and (not log_x or x > 0) and (not log_y or y > 0)]
        if not points:
            continue
        if len(points) < 2:
            kind = "points"  # a line needs two points
        data = vtkTable()
        for name in ("x", label):
            column = vtkFloatArray()
            column.SetName(name)
            data.AddColumn(column)
        data.SetNumberOfRows(len(points))
        for row, (x, y) in enumerate(points):
            data.SetValue(row, 0, x)
            data.SetValue(row, 1, y)
        plot = chart.AddPlot(vtkChart.LINE if kind == "line" else vtkChart.POINTS)
        plot.SetInputData(data, 0, 1)
        plot.SetColor(int(colour[0] * 255), int(colour[1] * 255), int(colour[2] * 255), 255)
        plot.SetWidth(2.0 if kind == "line" else 1.0)
        if kind == "line":
            plot.SetMarkerStyle(2)  # plus: the measured points stay visible on the line
        else:
            plot.SetMarkerSize(10.0)
        keep.append(data)
    window.Render()
    grab = vtkWindowToImageFilter()
    grab.SetInput(window)
    grab.ReadFrontBufferOff()
    grab.Update()
    writer = vtkPNGWriter()
    writer.SetFileName(path)
    writer.SetInputConnection(grab.GetOutputPort())
    writer.Write()
    if not os.path.exists(path):
        fail("could not write %s" % path)


COLOURS = [(0.12, 0.47, 0.71), (1.0, 0.5, 0.05), (0.17, 0.63, 0.17), (0.84, 0.15, 0.16),
           (0.58, 0.4, 0.74), (0.55, 0.34, 0.29), (0.89, 0.47, 0.76), (0.5, 0.5, 0.5),
           (0.74, 0.74, 0.13), (0.09, 0.75, 0.81)]


# ---------------------------------------------------------------------------------------------
# Sections


def family(label):
    return label.split(".")[0]


def stage_sections(results, images, out):
    md = []
    if not results:
        return "## Per-frame stages\n\nNo `%s` in this run.\n" % STAGES_FILE
    meshes = meshes_of(results, "Search")
    cores = max([r.threads for r in results] + [1])
    md.append("## Per-frame cost of each stage\n")
    md.append(
        "Milliseconds per frame, one core unless marked; the camera sweeps ±10° in 1° steps "
        "(the same views for every column). *Intensity* is Eq. (1) on every point (the "
        "Exhaustive pass alone); *Search* is the cluster filter's whole execution; "
        "*Projectors* the projector filter alone; *Frame* the whole per-frame update "
        "(clusters + projectors, MinRectangle up vectors unless marked). Randomized: 1% "
        "sample. *Shaded* is how many points Exact evaluated.\n")
    header = ["mesh", "points", "Intensity", "Intensity %dc" % cores, "Exhaustive",
              "Exhaustive %dc" % cores, "Rand 1%+coh", "Rand 1%", "Exact", "Exhaustive ÷ Exact",
              "shaded (Exact)", "clusters"]
    rows = []
    for mesh in meshes:
        exact = find(results, "Search", "Exact", mesh)
        exhaustive = find(results, "Search", "Exhaustive", mesh, threads=1)
        rows.append([mesh, fmt_int(exact["points"] if exact else None),
                     fmt_ms(ms(find(results, "Intensity", "all", mesh, threads=1))),
                     fmt_ms(ms(find(results, "Intensity", "all", mesh, threads=cores))),
                     fmt_ms(ms(exhaustive)),
                     fmt_ms(ms(find(results, "Search", "Exhaustive", mesh, threads=cores))),
                     fmt_ms(ms(find(results, "Search", "Randomized1%+coherence", mesh))),
                     fmt_ms(ms(find(results, "Search", "Randomized1%", mesh))),
                     fmt_ms(ms(exact)), fmt_ratio(ms(exhaustive), ms(exact)),
                     fmt_int(exact["shaded"] if exact else None),
                     fmt_int(exhaustive["clusters"] if exhaustive else None)])
    md.append(table(header, rows, ["---"] + ["---:"] * (len(header) - 1)))

    md.append("\n### Projectors and the whole frame\n")
    md.append(
        "*VTK's pipeline alone* (`Frame/PassThrough`): two filters that only pass the mesh on "
        "and attach new field arrays shaped like the cluster and projector filters' tables "
        "(26 arrays), the first modified each frame as a camera move modifies the cluster "
        "filter: what VTK's executive and field data cost two filters before any work, the "
        "floor under *Frame Exact* at the paper's mesh sizes.\n")
    header = ["mesh", "points", "Projectors MinRect", "Projectors OBB", "Frame Exhaustive",
              "Frame Exhaustive %dc" % cores, "Frame Rand 1%+coh", "Frame Exact",
              "Frame Exact + OBB", "VTK's pipeline alone"]
    rows = []
    for mesh in meshes:
        exact = find(results, "Frame", "Exact+MinRectangle", mesh)
        rows.append([mesh, fmt_int(exact["points"] if exact else None),
                     fmt_ms(ms(find(results, "Projectors", "MinRectangle", mesh))),
                     fmt_ms(ms(find(results, "Projectors", "OBB", mesh))),
                     fmt_ms(ms(find(results, "Frame", "Exhaustive+MinRectangle", mesh,
                                    threads=1))),
                     fmt_ms(ms(find(results, "Frame", "Exhaustive+MinRectangle", mesh,
                                    threads=cores))),
                     fmt_ms(ms(find(results, "Frame", "Randomized1%+coherence+MinRectangle",
                                    mesh))),
                     fmt_ms(ms(exact)), fmt_ms(ms(find(results, "Frame", "Exact+OBB", mesh))),
                     fmt_ms(ms(find(results, "Frame", "PassThrough", mesh)))])
    md.append(table(header, rows, ["---"] + ["---:"] * (len(header) - 1)))

    md.append("\n### VTK's peers on the same data\n")
    md.append(
        "`vtkPolyDataConnectivityFilter` with scalar connectivity on `ToonLabel` in [1.5, 2.5] "
        "is what a VTK user would try first; it joins the *cells* touching the mask, which are "
        "not our clusters. `vtkExtractEdges` (once, not timed) + the edges with both ends "
        "specular + `vtkPolyDataConnectivityFilter` gives exactly our clusters (the "
        "`ClusterOracle` tests). Both get the mask for free; *our grouping* is Exhaustive "
        "minus its intensity pass, two separate timings (*noise* where their difference is "
        "within 10% of Exhaustive's time). `vtkProjectedTexture` computes one projector's texture "
        "coordinates for every point; our mapper applies the projector matrix per fragment "
        "on the GPU, so the CPU pays nothing per frame — *matrix on CPU* is the same "
        "arithmetic as a loop, for comparison.\n")
    header = ["mesh", "points", "scalar connectivity", "edges + connectivity (same clusters)",
              "our Exhaustive", "our grouping", "our Exact", "scalar ÷ Exhaustive",
              "edges ÷ Exhaustive", "edges ÷ Exact", "vtkProjectedTexture",
              "matrix on CPU"]
    rows = []
    for mesh in meshes:
        scalar = find(results, "Peer", "vtkPolyDataConnectivityFilter", mesh)
        edges = find(results, "Peer", "vtkExtractEdges+vtkPolyDataConnectivityFilter", mesh)
        tex = find(results, "TexCoords", "vtkProjectedTexture", mesh)
        if not scalar and not edges and not tex:
            continue
        exhaustive = find(results, "Search", "Exhaustive", mesh, threads=1)
        intensity = find(results, "Intensity", "all", mesh, threads=1)
        exact = find(results, "Search", "Exact", mesh)
        grouping = ms(exhaustive) - ms(intensity) if exhaustive and intensity else None
        grouping_text = fmt_ms(grouping)
        if grouping is not None and grouping < 0.1 * ms(exhaustive):
            grouping_text = "noise"
        rows.append([mesh, fmt_int(exhaustive["points"] if exhaustive else None),
                     fmt_ms(ms(scalar)), fmt_ms(ms(edges)), fmt_ms(ms(exhaustive)),
                     grouping_text, fmt_ms(ms(exact)),
                     fmt_ratio(ms(scalar), ms(exhaustive)), fmt_ratio(ms(edges), ms(exhaustive)),
                     fmt_ratio(ms(edges), ms(exact)), fmt_ms(ms(tex)),
                     fmt_ms(ms(find(results, "TexCoords", "ProjectorMatrix", mesh)))])
    md.append(table(header, rows, ["---"] + ["---:"] * (len(header) - 1)))

    # Log-log scaling plots, one per mesh family with several sizes.
    for fam, title in (("sphere", "UV sphere"), ("bunny00", "bunny00, Loop-refined")):
        labels = [m for m in meshes if family(m) == fam]
        if len(labels) < 2:
            continue
        curves = [("Exhaustive", ("Search", "Exhaustive"), 1),
                  ("Exhaustive, %d cores" % cores, ("Search", "Exhaustive"), cores),
                  ("Intensity pass", ("Intensity", "all"), 1),
                  ("Randomized 1% + coherence", ("Search", "Randomized1%+coherence"), None),
                  ("Exact", ("Search", "Exact"), None),
                  ("Frame, Exact", ("Frame", "Exact+MinRectangle"), None),
                  ("vtkPolyDataConnectivityFilter", ("Peer", "vtkPolyDataConnectivityFilter"),
                   None),
                  ("vtkExtractEdges + connectivity",
                   ("Peer", "vtkExtractEdges+vtkPolyDataConnectivityFilter"), None),
                  ("vtkProjectedTexture", ("TexCoords", "vtkProjectedTexture"), None)]
        series = []
        for index, (label, key, threads) in enumerate(curves):
            if cores == 1 and threads == cores and key == ("Search", "Exhaustive") and index:
                continue
            xs, ys = [], []
            for mesh in labels:
                r = find(results, key[0], key[1], mesh, threads=threads)
                if r:
                    xs.append(r["points"])
                    ys.append(r.ms)
            series.append((label, xs, ys, "line", COLOURS[index % len(COLOURS)]))
        name = "bench-scaling-%s.png" % fam
        chart_png(os.path.join(images, name), "ms per frame against points: " + title,
                  "points", "ms per frame", series, log_x=True, log_y=True, legend="bottom-right")
        md.append("\n![ms against points, %s](images/%s)\n" % (title, name))
    return "\n".join(md)


def fraction_for_recall(results, mesh, coherence, target=0.99):
    """The smallest swept sample fraction whose vertex recall reaches `target`."""
    best = None
    for r in results:
        if r.parts[:2] != ["Accuracy", "Search"] or r.parts[3] != mesh:
            continue
        if not r.parts[2].startswith("Randomized") or int(r["coherence"]) != int(coherence):
            continue
        if r["vertex_recall"] >= target and (best is None or r["fraction"] < best["fraction"]):
            best = r
    return best


def accuracy_sections(results, images):
    md = []
    if not results:
        return "## Accuracy\n\nNo `%s` in this run.\n" % ACCURACY_FILE
    search = [r for r in results if r.parts[:2] == ["Accuracy", "Search"]]
    meshes = []
    for r in search:
        if r.parts[3] not in meshes:
            meshes.append(r.parts[3])
    md.append("## Accuracy against time: the search\n")
    md.append(
        "Along a 72-step camera orbit (5° a step, one full turn, the light following the "
        "camera), every frame compared with Exhaustive's: *vertex recall* = specular vertices "
        "found / specular vertices, *precision* = found that are specular / found, *cluster "
        "recall* = Exhaustive clusters found with exactly their points / Exhaustive clusters "
        "(micro-averaged over the frames); *worst* is the worst frame's vertex recall. Time: "
        "the cluster filter's execution per frame (one core).\n")
    for mesh in meshes:
        rows = []
        entries = [r for r in search if r.parts[3] == mesh]
        points = entries[0]["points"] if entries else None
        for r in entries:
            rows.append([r.parts[2], fmt_ms(r.ms), "%.4f" % r["vertex_recall"],
                         "%.4f" % r["vertex_precision"], "%.4f" % r["cluster_recall"],
                         "%.4f" % r["cluster_precision"], "%.3f" % r["worst_frame_vertex_recall"],
                         fmt_int(r["shaded_per_frame"])])
        md.append("\n### %s (%s points, %.1f clusters per frame)\n" % (
            mesh, fmt_int(points), entries[0]["clusters_per_frame"] if entries else 0))
        md.append(table(["search", "ms/frame", "vertex recall", "vertex precision",
                         "cluster recall", "cluster precision", "worst", "shaded/frame"], rows,
                        ["---"] + ["---:"] * 7))
        exact = find(results, "Accuracy", "Search", "Exact", mesh)
        lines = []
        for coherence in (True, False):
            hit = fraction_for_recall(results, mesh, coherence)
            name = "with coherence" if coherence else "without coherence"
            if hit:
                lines.append("Randomized %s reaches 99%% vertex recall at fraction %g: "
                             "%s ms/frame, Exact %s ms/frame (%s)." % (
                                 name, hit["fraction"], fmt_ms(hit.ms), fmt_ms(ms(exact)),
                                 "Exact faster" if exact and exact.ms <= hit.ms else
                                 "Exact slower"))
            else:
                lines.append("Randomized %s never reaches 99%% vertex recall below fraction 1."
                             % name)
        md.append("\n" + " ".join(lines) + "\n")
        series = []
        index = 0
        for coherence in (True, False):
            for measure, label in (("vertex_recall", "vertex recall"),
                                   ("cluster_recall", "cluster recall")):
                xs, ys = [], []
                for r in entries:
                    if r.parts[2].startswith("Randomized") and int(r["coherence"]) == coherence:
                        xs.append(r.ms)
                        ys.append(r[measure])
                series.append(("Randomized %s, %s" % ("+ coherence" if coherence else "alone",
                                                      label), xs, ys, "line", COLOURS[index]))
                index += 1
        for name, colour in (("Exact", COLOURS[4]), ("Exhaustive", COLOURS[7])):
            r = find(results, "Accuracy", "Search", name, mesh)
            if r:
                series.append((name + " (recall 1)", [r.ms], [r["vertex_recall"]], "points",
                               colour))
        png = "bench-accuracy-%s.png" % mesh.replace(".", "-")
        chart_png(os.path.join(images, png),
                  "Recall against time, %s (%s points): sample fraction 1e-4 .. 1" % (
                      mesh, fmt_int(points)),
                  "ms per frame", "recall against Exhaustive", series, log_x=True,
                  y_range=(0.0, 1.05), legend="bottom-right")
        md.append("\n![recall against ms, %s](images/%s)\n" % (mesh, png))

    ups = [r for r in results if r.parts[:2] == ["Accuracy", "UpVector"]]
    caps = [r for r in results if r.parts[:2] == ["Accuracy", "ObbCap"]]
    if ups:
        md.append("\n## Accuracy against time: the up vector\n")
        md.append(
            "The projector filter alone on Exhaustive's clusters along the same 72-step orbit. "
            "*to OBB*: angle between the mode's up vector and the OBB mode's (the paper's, "
            "hull capped at 64 points), as lines (the sign of the up vector does not change a "
            "symmetric pattern), mean and 95th percentile over all clusters and frames. "
            "*turn*: how far a cluster's up vector turns from one frame to the next (5° of "
            "camera orbit), following each cluster to the previous frame's cluster it shares "
            "most points with.\n")
        rows = [[r.parts[3], r.parts[2], fmt_ms(r.ms), "%.2f°" % r["angle_to_reference_mean"],
                 "%.2f°" % r["angle_to_reference_p95"], "%.2f°" % r["turn_mean"],
                 "%.2f°" % r["turn_p95"], "%.1f°" % r["turn_max"],
                 "%.1f" % r["clusters_per_frame"]] for r in ups]
        md.append(table(["mesh", "up vector", "ms/frame", "to OBB, mean", "to OBB, p95",
                         "turn, mean", "turn, p95", "turn, max", "clusters/frame"], rows,
                        ["---", "---"] + ["---:"] * 7))
    if caps:
        md.append("\n### The OBB point cap\n")
        md.append("The OBB mode with at most *cap* convex-hull vertices handed to CGAL's "
                  "optimizer, against the uncapped OBB on the whole hull.\n")
        rows = [[r.parts[3], r.parts[2], fmt_ms(r.ms), "%.2f°" % r["angle_to_reference_mean"],
                 "%.2f°" % r["angle_to_reference_p95"], "%.2f°" % r["turn_mean"]] for r in caps]
        md.append(table(["mesh", "cap", "ms/frame", "to uncapped, mean", "to uncapped, p95",
                         "turn, mean"], rows, ["---", "---:", "---:", "---:", "---:", "---:"]))
    if ups or caps:
        series = []
        index = 0
        for r in ups:
            series.append(("%s, %s" % (r.parts[2], r.parts[3]), [r.ms],
                           [r["angle_to_reference_mean"]], "points", COLOURS[index % 10]))
            index += 1
        for mesh in sorted(set(r.parts[3] for r in caps)):
            entries = [r for r in caps if r.parts[3] == mesh]
            series.append(("OBB cap 8..256 vs uncapped, %s" % mesh, [r.ms for r in entries],
                           [r["angle_to_reference_mean"] for r in entries], "line",
                           COLOURS[index % 10]))
            index += 1
        chart_png(os.path.join(images, "bench-upvector.png"),
                  "Up vector: mean angle to the reference against time",
                  "ms per frame (projector filter)", "mean angle (degrees)", series, log_x=True)
        md.append("\n![up-vector angle against ms](images/bench-upvector.png)\n")
    return "\n".join(md)


def projector_section(results):
    if not results:
        return "## Up-vector constructions per cluster\n\nNo `%s` in this run.\n" % \
            PROJECTORS_FILE
    md = ["## Up-vector constructions per cluster size\n",
          "`build/bin/BenchProjectors`: one synthetic elongated cap of *n* points. "
          "`VtkObbTreeComputeObb` is VTK's PCA box (the peer of our PCA axis; *degrees* is "
          "its longest axis against ours).\n"]
    rows = []
    for r in results:
        extra = ""
        if "degrees_from_uncapped" in r.counters:
            extra = "%.2f° from uncapped" % r["degrees_from_uncapped"]
        if "degrees_from_our_pca" in r.counters:
            extra = "%.2f° from our PCA" % r["degrees_from_our_pca"]
        rows.append([r.parts[0], "/".join(r.parts[1:]), fmt_ms(r.ms), extra])
    md.append(table(["construction", "n (/cap, /reuse)", "ms", ""], rows,
                    ["---", "---:", "---:", "---"]))
    return "\n".join(md)


def temporal_section(results, images):
    """Issue 14's measures: Temporal/<path>/<mode>/<variant>/<mesh>, ObbReuse/<path>/<mesh>."""
    if not results:
        return "## Highlights in motion\n\nNo `%s` in this run.\n" % TEMPORAL_FILE
    runs = {}
    reuse = []
    for r in results:
        if r.parts[0] == "Temporal" and len(r.parts) >= 5:
            runs[tuple(r.parts[1:5])] = r
        elif r.parts[0] == "ObbReuse" and len(r.parts) >= 3:
            reuse.append(r)
    paths = [p for p in ("orbit1", "orbit5", "light5") if any(k[0] == p for k in runs)]
    meshes = []
    for key in runs:
        if key[3] not in meshes:
            meshes.append(key[3])
    modes = ["OBB", "PCA", "MinRectangle", "Curvature"]
    described = {"orbit1": "camera orbit, 1° per frame", "orbit5": "camera orbit, 5° per frame",
                 "light5": "light circling the view axis, 5° per frame"}
    md = ["## Highlights in motion: tracking and temporal coherence\n",
          "`build/bin/BenchTemporal` (`./scripts/bench --temporal` alone). Each run is a whole "
          "path on one mesh, the scene of the other benchmarks (camera light, ka 0.1, kd 0.7, "
          "ks 0.5, n 40, specular threshold 1.0, Exhaustive search). *coherent*: tracked "
          "clusters and `TemporalCoherence` (the defaults); *fresh*: the same tracks, every "
          "projector placed afresh (the paper). The turn is the up vector's angle from one "
          "frame to the next as lines, over the tracks live in both frames. The flicker ratio "
          "is |P_t xor P_t+1| / |P_t or P_t+1| of the rendered pattern pixels over the same "
          "for the plain highlight mask (300 × 300 pixels, summed over the path; the filters "
          "see that window, so the pattern size floor and the support check act as for a "
          "user); 1 means the pattern changes no more than the highlight under it. In "
          "brackets, the *motion ratio*: the same changed pixels over the masks' outline "
          "lengths instead of their areas, i.e. how far the pattern's outline moves per frame "
          "over how far the highlight's does (a star has several times a disc's outline for "
          "its area, so moving exactly with its highlight it still changes a larger share of "
          "its pixels). How it works: [temporal.md](temporal.md).\n"]
    for path in paths:
        rows = []
        for mesh in meshes:
            for mode in modes:
                c = runs.get((path, mode, "coherent", mesh))
                f = runs.get((path, mode, "fresh", mesh))
                if not c or not f:
                    continue
                flicker = "—"
                if "flicker_ratio" in c.counters:
                    flicker = "%.2f / %.2f" % (c["flicker_ratio"], f["flicker_ratio"])
                    if "motion_ratio" in c.counters:
                        flicker += " (%.2f / %.2f)" % (c["motion_ratio"], f["motion_ratio"])
                rows.append([mesh, mode, "%.2f / %.1f" % (c["turn_mean"], f["turn_mean"]),
                             "%.2f / %.1f" % (c["turn_p95"], f["turn_p95"]),
                             "%.1f / %.1f" % (c["turn_max"], f["turn_max"]), flicker,
                             "%.1f" % c["lifetime_mean"],
                             "%.2f / %.2f" % (c["births_per_frame"], c["deaths_per_frame"]),
                             "%s / %s" % (fmt_ms(c["projector_ms"]), fmt_ms(f["projector_ms"]))])
        if not rows:
            continue
        md.append("### %s (%s)\n" % (path, described.get(path, path)))
        md.append(table(["mesh", "up vector", "turn mean °", "turn p95 °", "turn max °",
                         "flicker ratio (motion ratio)", "track life (frames)",
                         "births / deaths per frame",
                         "projector ms"],
                        rows, ["---", "---"] + ["---:"] * 7))
        md.append("Each pair: coherent / fresh.\n")
    # The goal at 1 degree per frame, over every mesh and mode.
    coherent1 = [r for k, r in runs.items() if k[0] == "orbit1" and k[2] == "coherent"]
    if coherent1:
        worst_p95 = max(r["turn_p95"] for r in coherent1)
        worst_max = max(r["turn_max"] for r in coherent1)
        # A mesh on which no pattern is shown (0) says nothing about flicker.
        flickers = [r["flicker_ratio"] for r in coherent1
                    if "flicker_ratio" in r.counters and r["flicker_ratio"] > 0]
        motions = [r["motion_ratio"] for r in coherent1
                   if "motion_ratio" in r.counters and r["flicker_ratio"] > 0]
        md.append("**Against the goals at 1° per frame** (p95 ≤ 2°, max ≤ 10°, flicker ratio "
                  "≤ 1): worst p95 over the meshes and modes %.2f°, worst max %.2f°; flicker "
                  "ratio %s (motion ratio %s) on the meshes that show patterns.\n"
                  % (worst_p95, worst_max,
                     "%.2f–%.2f" % (min(flickers), max(flickers)) if flickers else "not measured",
                     "%.2f–%.2f" % (min(motions), max(motions)) if motions else "not measured"))
    # Cost of tracking (cluster filter) and of smoothing and fades (projector filter).
    rows = []
    for mesh in meshes:
        t = runs.get(("orbit1", "MinRectangle", "coherent", mesh))
        u = runs.get(("orbit1", "MinRectangle", "untracked", mesh))
        f = runs.get(("orbit1", "MinRectangle", "fresh", mesh))
        o = runs.get(("orbit1", "OBB", "coherent", mesh))
        o2 = runs.get(("orbit1", "OBB", "coherent2threads", mesh))
        t2 = runs.get(("orbit1", "MinRectangle", "coherent2threads", mesh))
        if not (t and u and f):
            continue
        after = "projector_ms_after_first"
        first = "projector_ms_first"
        rows.append([mesh, fmt_int(t["points"]), "%.1f" % t["clusters_per_frame"],
                     fmt_ms(u["cluster_ms_after_first"]), fmt_ms(t["cluster_ms_after_first"]),
                     fmt_ms(f["projector_ms"]), fmt_ms(t["projector_ms"]),
                     "%s (%s)" % (fmt_ms(o["projector_ms"]), fmt_ms(o[after])) if o else "—",
                     "%s (%s)" % (fmt_ratio(o["projector_ms"], t["projector_ms"]),
                                  fmt_ratio(o[after], t[after])) if o else "—",
                     "%.0f%%" % (100 * o["reused_share"]) if o else "—",
                     "%s (%s)" % (fmt_ms(o2["projector_ms"]), fmt_ratio(o2["projector_ms"],
                                                                        t2["projector_ms"]))
                     if o2 and t2 else "—",
                     "%s → %s" % (fmt_ms(o[first]), fmt_ms(o2[first]))
                     if o and o2 and first in o.counters else "—"])
    if rows:
        md.append("### What following costs per frame (orbit1)\n")
        md.append("Tracking is the difference between the two cluster columns (after the first "
                  "frame, which builds the mesh's graph); smoothing and "
                  "fades between the two MinRectangle columns. OBB with coherence: the mean "
                  "over the path (in brackets: after the first frame, whose clusters are all "
                  "new and each runs CGAL's optimizer once). *Two threads*: the same OBB path "
                  "with vtkSMPTools on two threads (STDThread), where the clusters that run "
                  "CGAL's optimizer are constructed in parallel, and in brackets over "
                  "MinRectangle on two threads; *first frame*: the projector filter's first "
                  "execution, one thread → two.\n")
        md.append(table(["mesh", "points", "clusters", "cluster ms untracked",
                         "cluster ms tracked", "MinRect ms fresh", "MinRect ms coherent",
                         "OBB ms coherent", "OBB / MinRect", "OBB boxes reused",
                         "OBB ms, two threads (/ MinRect)", "OBB first frame ms"], rows,
                        ["---"] + ["---:"] * 11))
    rows = []
    for r in reuse:
        rows.append([r.parts[1], r.parts[2],
                     "%s (%s)" % (fmt_ms(r["reusing_ms"]), fmt_ms(r["reusing_ms_after_first"])),
                     "%s (%s)" % (fmt_ms(r["recomputing_ms"]),
                                  fmt_ms(r["recomputing_ms_after_first"])),
                     "%.2f" % r["box_angle_mean"] if "box_angle_mean" in r.counters else "—",
                     "%.2f / %.2f / %.2f" % (r["box_angle_p50"], r["box_angle_p95"],
                                             r["box_angle_p99"])
                     if "box_angle_p95" in r.counters else "—",
                     "%.3f / %.3f / %.2f" % (r["box_footprint_p50"], r["box_footprint_p95"],
                                             r["box_footprint_max"])
                     if "box_footprint_p95" in r.counters else "—",
                     "%.2f" % r["angle_mean"], "%.2f" % r["angle_p95"]])
    if rows:
        md.append("### OBB boxes of tracked clusters: reused and refined against recomputed\n")
        md.append("Both with temporal coherence. *reused and refined* (the default, "
                  "ObbReuseOverlap 0.99): a tracked cluster keeps its box while its vertices "
                  "overlap the box's by 0.99 (intersection over union); below that its box is "
                  "the smallest of the boxes refined locally from its previous box, its "
                  "principal axes and its minimum rectangle about its mean normal (a cluster "
                  "born after the first frame: the last two); *recomputed* (ObbReuseOverlap "
                  "1): CGAL's optimizer for every changed vertex set, a fresh OBB. In "
                  "brackets: after the first frame. *Box angle*: between the up vectors the "
                  "two constructions chose (`HighlightConstructedUp`, before coherence "
                  "follows them), per cluster and frame; *footprint*: the largest face of "
                  "each up vector's smallest box about it (the cluster's minimum rectangle "
                  "across it), ours over the fresh OBB's, per cluster and frame: near 1 where "
                  "the angle is large, the two boxes are a tie, not a worse box; *drawn "
                  "angle*: between the two runs' drawn up vectors (each followed by its own "
                  "coherence).\n")
        md.append(table(["path", "mesh", "ms reused and refined", "ms recomputed",
                         "box angle mean °", "box angle p50 / p95 / p99 °",
                         "footprint ours ÷ fresh p50 / p95 / max",
                         "drawn angle mean °", "drawn angle p95 °"], rows,
                        ["---", "---"] + ["---:"] * 7))
    # A chart: the turn's p95 per mesh at 1 degree per frame, coherent against fresh.
    series = []
    for i, (mode, variant) in enumerate([(m, v) for m in ("OBB", "MinRectangle")
                                         for v in ("coherent", "fresh")]):
        xs, ys = [], []
        for j, mesh in enumerate(meshes):
            r = runs.get(("orbit1", mode, variant, mesh))
            if r:
                xs.append(j + 1)
                ys.append(max(r["turn_p95"], 0.01))
        series.append(("%s %s" % (mode, variant), xs, ys, "points", COLOURS[i]))
    if any(s[1] for s in series):
        chart_png(os.path.join(images, "bench-temporal-turn.png"),
                  "Up-vector turn per frame, p95, 1° camera orbit",
                  "mesh (" + ", ".join("%d %s" % (j + 1, m) for j, m in enumerate(meshes)) + ")",
                  "degrees (log)", series, log_y=True, legend="bottom-left",
                  x_range=(0.5, len(meshes) + 0.5))
        md.append("\n![turn p95 per mesh](images/bench-temporal-turn.png)\n")
    return "\n".join(md)


def render_section(results, images):
    if not results:
        return "## Rendering\n\nNo `%s` in this run.\n" % RENDER_FILE
    md = ["## Rendering on this machine's software renderer\n",
          "Mesa llvmpipe under Xvfb, 400 × 400 pixels, the camera moving 1° a frame. *Toon* is "
          "the whole toon frame: the filters' update (Exact search, MinRectangle) pulled by "
          "the mapper, and the draw with a star pattern. *Phong* is VTK's "
          "`vtkOpenGLPolyDataMapper` with Phong interpolation and the same material.\n"]
    meshes = meshes_of(results, "Render")
    rows = []
    for mesh in meshes:
        phong = find(results, "Render", "Phong", mesh)
        toon = find(results, "Render", "Toon+star", mesh)
        fragment = find(results, "Render", "Toon+star+fragment", mesh)
        sent = toon["bytes_per_frame"] if toon and "bytes_per_frame" in toon.counters else None
        held = (toon["mapper_bytes"] / toon["points"]
                if toon and "mapper_bytes" in toon.counters and toon["points"] else None)
        rows.append([mesh, fmt_int(phong["points"] if phong else None), fmt_ms(ms(phong)),
                     fmt_ms(ms(toon)), fmt_ms(ms(fragment)),
                     "%.2f" % (toon.ms / phong.ms) if toon and phong else "—",
                     "%.2f" % (fragment.ms / phong.ms) if fragment and phong else "—",
                     fmt_int(sent), fmt_int(8 * toon["points"]) if sent is not None else "—",
                     fmt_int(toon["buffer_builds"]) if sent is not None else "—",
                     "%.1f" % held if held is not None else "—"])
    md.append(table(["mesh", "points", "Phong ms", "Toon ms", "Toon, fragment mask ms",
                     "Toon ÷ Phong", "fragment ÷ Phong", "bytes sent / frame",
                     "whole toon attributes", "VTK buffer rebuilds", "mapper bytes / point"],
                    rows, ["---"] + ["---:"] * 10))
    md.append("\n*Bytes sent / frame*: what the toon mapper sent to the GPU per frame along the "
              "sweep (`vtkToonPolyDataMapper::GetUploadedBytes`): the changed ranges of the "
              "label and projector-id attributes and the projector texture. Before, both "
              "attributes went whole every frame (*whole toon attributes*, 8 bytes a point), "
              "and the composite mapper (ParaView's) rebuilt every buffer of every block. "
              "*VTK buffer rebuilds* counts the rebuilds of VTK's own buffers along the sweep. "
              "*Mapper bytes / point*: what the toon mapper holds "
              "(`vtkToonPolyDataMapper::GetStateBytes`: its two attributes' copies and "
              "buffers, 16 bytes a point, and its projector and pattern textures; VTK's own "
              "vertex and index buffers, which any mapper of the mesh holds, not counted).\n")
    md.append("\n### The highlight mask against an image-space ground truth\n")
    md.append(
        "Plain highlights (no pattern). Ground truth: a ray through each pixel centre "
        "(`vtkCellLocator`), the surface point and the normal interpolated from the "
        "vertices, Eq. (1) >= the specular threshold. IoU of the rendered highlight pixels "
        "with it, over three views (azimuth 0°, 120°, 240°); ms is the frame time of that "
        "mask mode.\n")
    rows = []
    series = []
    for index, mesh in enumerate(meshes):
        xs, ys = [], []
        for mode in ("Vertex", "Fragment"):
            r = find(results, "Mask", mode, mesh)
            if not r:
                continue
            rows.append([mesh, mode, fmt_ms(r.ms), "%.3f" % r["iou"], "%.3f" % r["worst_view_iou"],
                         fmt_int(r["highlight_pixels"]), fmt_int(r["truth_pixels"])])
            xs.append(r.ms)
            ys.append(r["iou"])
        series.append(("%s: vertex mask -> fragment mask" % mesh, xs, ys, "line",
                       COLOURS[index % len(COLOURS)]))
    md.append(table(["mesh", "mask", "ms/frame", "IoU", "worst view", "highlight px/view",
                     "truth px/view"], rows, ["---", "---"] + ["---:"] * 5))
    chart_png(os.path.join(images, "bench-mask.png"),
              "Highlight mask IoU against frame time (per vertex, then per fragment)",
              "ms per frame", "IoU against the ray-cast Eq. (1)", series, log_x=True,
              y_range=(0.0, 1.05), legend="bottom-right")
    md.append("\n![mask IoU against ms](images/bench-mask.png)\n")
    return "\n".join(md)


def targets_section(stages, accuracy):
    rows = []

    def near(label, target_points=1e6):
        candidates = [r for r in stages if r.parts[0] == "Search" and family(r.parts[2]) == label]
        if not candidates:
            return None
        return min(candidates, key=lambda r: abs(math.log(r["points"] / target_points))).parts[2]

    for fam in ("sphere", "bunny00"):
        mesh = near(fam)
        if not mesh:
            continue
        points = fmt_int(find(stages, "Search", "Exact", mesh)["points"])
        exhaustive = ms(find(stages, "Frame", "Exhaustive+MinRectangle", mesh, threads=1))
        coherent = ms(find(stages, "Frame", "Randomized1%+coherence+MinRectangle", mesh))
        exact = ms(find(stages, "Frame", "Exact+MinRectangle", mesh))
        search_exhaustive = ms(find(stages, "Search", "Exhaustive", mesh, threads=1))
        search_exact = ms(find(stages, "Search", "Exact", mesh))
        peer = ms(find(stages, "Peer", "vtkPolyDataConnectivityFilter", mesh))
        edges = ms(find(stages, "Peer", "vtkExtractEdges+vtkPolyDataConnectivityFilter", mesh))

        def verdict(ok):
            return "**met**" if ok else "**not met**"

        if exhaustive is not None:
            rows.append(["frame, Exhaustive <= 10 ms", "%s (%s)" % (mesh, points),
                         fmt_ms(exhaustive) + " ms", verdict(exhaustive <= 10)])
        if coherent is not None:
            rows.append(["frame, coherent (Randomized 1%) <= 1 ms", "%s (%s)" % (mesh, points),
                         fmt_ms(coherent) + " ms", verdict(coherent <= 1)])
        if exact is not None:
            rows.append(["frame, Exact <= 1 ms", "%s (%s)" % (mesh, points),
                         fmt_ms(exact) + " ms", verdict(exact <= 1)])
        if search_exact and search_exhaustive:
            rows.append(["Exact >= 10× faster than Exhaustive", "%s (%s)" % (mesh, points),
                         fmt_ratio(search_exhaustive, search_exact),
                         verdict(search_exhaustive >= 10 * search_exact)])
        if peer and search_exhaustive:
            rows.append(["Exhaustive >= 100× faster than vtkPolyDataConnectivityFilter (scalar)",
                         "%s (%s)" % (mesh, points), fmt_ratio(peer, search_exhaustive),
                         verdict(peer >= 100 * search_exhaustive)])
        if edges and search_exhaustive:
            rows.append(["… than the VTK pipeline giving the same clusters (edges)",
                         "%s (%s)" % (mesh, points), fmt_ratio(edges, search_exhaustive),
                         verdict(edges >= 100 * search_exhaustive)])
    for r in accuracy:
        if r.parts[:3] != ["Accuracy", "Search", "Exact"]:
            continue
        mesh = r.parts[3]
        for coherence in (True, False):
            hit = fraction_for_recall(accuracy, mesh, coherence)
            label = "Exact at least as fast as Randomized%s at 99%% recall" % (
                " + coherence" if coherence else "")
            if hit:
                rows.append([label, "%s (%s)" % (mesh, fmt_int(r["points"])),
                             "%s vs %s ms (fraction %g)" % (fmt_ms(r.ms), fmt_ms(hit.ms),
                                                            hit["fraction"]),
                             "**met**" if r.ms <= hit.ms else "**not met**"])
            else:
                rows.append([label, "%s (%s)" % (mesh, fmt_int(r["points"])),
                             "%s ms; Randomized below 99%% up to fraction 0.3" % fmt_ms(r.ms),
                             "**met**"])
    if not rows:
        return ""
    return "## Targets (DESIGN.md and issue 7), as measured\n\n" + table(
        ["target", "mesh", "measured", ""], rows, ["---", "---", "---:", "---"])


def goals_section(sources):
    """Issues 14 and 18's goals, each against the run that measures it (`sources`: file name
    -> (context, results)); a goal whose run is missing is left out."""
    rows = []

    def when(name):
        date = (sources.get(name, ({}, []))[0] or {}).get("date", "")
        return date[:10] if date else "—"

    def verdict(ok):
        return "**met**" if ok else "**not met**"

    def add(issue, goal, measured, ok, name):
        rows.append([issue, goal, measured, verdict(ok), when(name)])

    steps = sources.get(TIMESTEPS_FILE, ({}, []))[1]
    if steps:
        # Goal 1: every mode, new coordinates and a reader's new arrays, one thread.
        by_mesh = {}
        for r in steps:
            if r.parts[0] != "TimeStep" or r.parts[1] not in ("points", "reader") or r.threads != 1:
                continue
            mode, mesh = r.parts[2], r.parts[3]
            camera = find(steps, "CameraMove", mode, mesh, threads=1)
            if camera and camera.ms > 0:
                worst = by_mesh.get(mesh)
                if worst is None or r.ms / camera.ms > worst[0]:
                    by_mesh[mesh] = (r.ms / camera.ms, mode, r.parts[1])
        for mesh, (ratio, mode, how) in by_mesh.items():
            add("18.1", "a time step (same cells) <= 2× a camera move, every mode",
                "%s: worst %.2f× (%s, %s)" % (mesh, ratio, mode, how), ratio <= 2, TIMESTEPS_FILE)
        # The reader's case of a mesh that does not move (new arrays, the same values).
        fixed = {}
        for r in steps:
            if r.parts[:2] == ["TimeStep", "fixed"] and r.threads == 1:
                camera = find(steps, "CameraMove", r.parts[2], r.parts[3], threads=1)
                if camera and camera.ms > 0 and r.ms / camera.ms > fixed.get(r.parts[3], (0,))[0]:
                    fixed[r.parts[3]] = (r.ms / camera.ms, r.parts[2])
        for mesh, (ratio, mode) in fixed.items():
            add("18.1", "… a fixed mesh's step (new arrays, the same values), every mode",
                "%s: worst %.2f× (%s)" % (mesh, ratio, mode), ratio <= 2, TIMESTEPS_FILE)
    setup = sources.get(SETUP_FILE, ({}, []))[1]
    if setup:
        largest = max((r for r in setup if r.parts[0] == "SetUp"), key=lambda r: r["points"],
                      default=None)
        if largest and largest["points"] >= 5e6:
            mesh = largest.parts[-1]
            projectors = ms(find(setup, "SetUp", "Projectors", mesh))
            for mode in ("Exhaustive", "Exact"):
                clusters = ms(find(setup, "SetUp", "Clusters", mode, mesh))
                if clusters is not None and projectors is not None:
                    total = (clusters + projectors) / 1000
                    add("18.2", "set-up of a new 10M-point mesh <= 3 s, one core",
                        "%s (%s points), %s: %.2f s" % (mesh, fmt_int(largest["points"]), mode,
                                                        total), total <= 3, SETUP_FILE)
    intensity = sources.get(INTENSITY_FILE, ({}, []))[1]
    for mesh in meshes_of(intensity, "Intensity"):
        one = find(intensity, "Intensity", "float", mesh, threads=1)
        two = find(intensity, "Intensity", "float", mesh, threads=2)
        if one and one["points"] >= 5e5:
            per_million = one.ms * 1e6 / one["points"]
            add("18.3", "Eq. (1) on every point <= 5 ms per 1M points, one core",
                "%s: %.2f ms per 1M" % (mesh, per_million), per_million <= 5, INTENSITY_FILE)
            if two and two.ms > 0:
                add("18.3", "… >= 1.8× faster on two cores",
                    "%s: %.2f×" % (mesh, one.ms / two.ms), one.ms / two.ms >= 1.8,
                    INTENSITY_FILE)
    stages = sources.get(STAGES_FILE, ({}, []))[1]
    for r in stages:
        if r.parts[:2] != ["Frame", "Exact+MinRectangle"] or r.threads != 1:
            continue
        points = r["points"]
        mesh = r.parts[2]
        floor = find(stages, "Frame", "PassThrough", mesh, threads=1)
        floor_text = "; VTK's pipeline alone %s ms" % fmt_ms(floor.ms) if floor else ""
        if 5e5 <= points <= 2e6:
            add("18.4", "a frame (clusters + projectors), Exact, <= 1 ms at 1M points",
                "%s: %s ms%s" % (mesh, fmt_ms(r.ms), floor_text), r.ms <= 1, STAGES_FILE)
        elif 300 <= points <= 6000:
            add("18.4", "… <= 0.05 ms at the paper's sizes (300–6,000 vertices)",
                "%s: %s ms%s" % (mesh, fmt_ms(r.ms), floor_text), r.ms <= 0.05, STAGES_FILE)
    render = sources.get(RENDER_FILE, ({}, []))[1]
    for mesh in meshes_of(render, "Render"):
        phong = find(render, "Render", "Phong", mesh)
        toon = find(render, "Render", "Toon+star", mesh)
        if phong and toon and phong.ms > 0:
            add("18.5", "the toon frame <= 1.2× VTK's Phong frame",
                "%s: %.2f×" % (mesh, toon.ms / phong.ms), toon.ms <= 1.2 * phong.ms, RENDER_FILE)
    paraview = os.path.join(sources.get("directory", ""), PARAVIEW_FILE)
    if os.path.exists(paraview):
        with open(paraview) as f:
            for r in json.load(f).get("results", []):
                if r.get("Surface") and r.get("Toon Highlights"):
                    ratio = r["Toon Highlights"] / r["Surface"]
                    rows.append(["18.5", "ParaView: an orbit with Toon Highlights (defaults) "
                                 "<= 1.3× Surface", "%s: %.2f×" % (r["mesh"], ratio),
                                 verdict(ratio <= 1.3), "(`bench-paraview.json`)"])
    temporal = sources.get(TEMPORAL_FILE, ({}, []))[1]
    coherent1 = [r for r in temporal if r.parts[0] == "Temporal" and len(r.parts) >= 5
                 and r.parts[1] == "orbit1" and r.parts[3] == "coherent"]
    if coherent1:
        worst_p95 = max(coherent1, key=lambda r: r["turn_p95"])
        worst_max = max(coherent1, key=lambda r: r["turn_max"])
        add("14", "up-vector turn at 1° per frame: p95 <= 2°",
            "worst %.2f° (%s, %s)" % (worst_p95["turn_p95"], worst_p95.parts[4],
                                      worst_p95.parts[2]), worst_p95["turn_p95"] <= 2,
            TEMPORAL_FILE)
        add("14", "… max <= 10°", "worst %.2f° (%s, %s)" % (
            worst_max["turn_max"], worst_max.parts[4], worst_max.parts[2]),
            worst_max["turn_max"] <= 10, TEMPORAL_FILE)
        flicker = {}
        for r in coherent1:
            if r.parts[2] in ("OBB", "MinRectangle") and r["flicker_ratio"] > 0:
                flicker.setdefault(r.parts[4], []).append(r)
        for mesh, runs in flicker.items():
            add("14", "flicker ratio <= 1 at 1° per frame (OBB, MinRectangle)",
                "%s: %s (motion ratio %s)" % (
                    mesh, " / ".join("%.2f" % r["flicker_ratio"] for r in runs),
                    " / ".join("%.2f" % r["motion_ratio"] for r in runs)),
                all(r["flicker_ratio"] <= 1 for r in runs), TEMPORAL_FILE)
        for r in coherent1:
            if r.parts[2] != "OBB":
                continue
            mesh = r.parts[4]
            for variant, label in (("coherent", "one thread"), ("coherent2threads", "two threads")):
                obb = next((o for o in temporal if o.parts[:5] == ["Temporal", "orbit1", "OBB",
                                                                 variant, mesh]), None)
                rect = next((o for o in temporal if o.parts[:5] == [
                    "Temporal", "orbit1", "MinRectangle", variant, mesh]), None)
                if obb and rect and rect["projector_ms"] > 0:
                    ratio = obb["projector_ms"] / rect["projector_ms"]
                    add("14", "OBB per frame <= 2× MinRectangle, whole 1° orbit (%s)" % label,
                        "%s: %.2f×" % (mesh, ratio), ratio <= 2, TEMPORAL_FILE)
    reuse = [r for r in temporal if r.parts[0] == "ObbReuse" and "box_angle_p95" in r.counters]
    if reuse:
        within = [r for r in reuse if r["box_angle_p95"] <= 1]
        outside = ", ".join("%s %s %.1f°" % (r.parts[2], r.parts[1], r["box_angle_p95"])
                            for r in reuse if r["box_angle_p95"] > 1)
        add("14", "OBB's up vector within 1° of a fresh OBB (p95 per path)",
            "%d of %d paths%s" % (len(within), len(reuse), "; above: " + outside if outside
                                  else ""), len(within) == len(reuse), TEMPORAL_FILE)
    if not rows:
        return ""
    return ("## Issues 14 and 18: the goals, as measured\n\n"
            "Each goal against the run that measures it (*run*: that benchmark's date; the "
            "sections below give the whole tables). Issue 18 goal 6 (a 10M-point mesh within "
            "4 GB in the CLI and in pvbatch) is measured by hand with `/usr/bin/time` (README, "
            "*Benchmarks*).\n\n" + table(["issue", "goal", "measured", "", "run"], rows,
                                          ["---", "---", "---", "---", "---"]))


def machine_section(directory, context, elapsed):
    machine = {}
    path = os.path.join(directory, MACHINE_FILE)
    if os.path.exists(path):
        with open(path) as f:
            machine = json.load(f)
    lines = ["## Machine and command\n"]
    cpu = machine.get("cpu", "unknown CPU")
    lines.append("- %s, %s cores at %s MHz, %s GiB of memory; %s; Release build." % (
        cpu, context.get("num_cpus", "?"), int(context.get("mhz_per_cpu", 0)),
        machine.get("memory_gib", "?"), machine.get("system", "Linux")))
    lines.append("- Run on %s with `./scripts/bench`%s." % (
        context.get("date", "?"), " in %.1f minutes" % (elapsed / 60.0) if elapsed else ""))
    lines.append("- One repetition per benchmark (Google Benchmark picks the iteration count for "
                 "0.2 s each; 5 iterations at ~10^7 points, 1–3 for the slow VTK peers); the "
                 "machine is shared, so expect ±20% between runs.")
    lines.append("- Raw JSON beside this page: `bench-cluster-search.json`, `bench-accuracy.json`, "
                 "`bench-projectors.json`, `bench-render.json`.\n")
    return "\n".join(lines)


def timesteps_section(steps, intensity):
    """Issue 18's measures: TimeStep/<how>/<mode>/<mesh> against CameraMove/<mode>/<mesh>, and
    Intensity/<all|float>/<mesh>/threads:N (the Exhaustive pass, double against float)."""
    md = ["## Time steps against camera moves\n"]
    if not steps:
        md.append("No `%s` in this run.\n" % TIMESTEPS_FILE)
    else:
        md.append("`build/bin/BenchTimeSteps`, one core and (the large meshes) two: clusters "
                  "and projectors (MinRectangle) per frame, wall-clock. *points*: new "
                  "coordinates written into the mesh's own vtkPoints; "
                  "*reader*: a time series (a new vtkPolyData with new points and new cell "
                  "arrays of the same connectivity each step, chosen by the pipeline's "
                  "UPDATE_TIME_STEP); *remesh*: the cells listed in another order each step (a "
                  "new topology: the full rebuild); *fixed mesh*: a time series of a mesh that "
                  "does not move, a field changing over it (new points with the values of the "
                  "step before, new cell arrays of the same connectivity, a new point scalar "
                  "array: nothing is made again, the new arrays are compared and read in "
                  "place). The steps carry no normals (the filter "
                  "computes them). *ratio*: the time step over the camera move. *light kit*: "
                  "the camera move under VTK's light kit (ParaView's default lights: five "
                  "searches merged into one set of arrays), one core.\n")
        rows = []
        meshes = []
        for r in steps:
            if len(r.parts) >= 3 and r.parts[-1] not in meshes:
                meshes.append(r.parts[-1])
        for mesh in meshes:
            for threads in (1, 2):
                for mode in ("Exhaustive", "Exact", "Randomized1%+coherence"):
                    camera = find(steps, "CameraMove", mode, mesh, threads=threads)
                    if not camera:
                        continue
                    kit = find(steps, "CameraMove", "LightKit", mode, mesh, threads=threads)
                    row = [mesh, mode, str(threads), fmt_int(camera["points"]), fmt_ms(ms(camera)),
                           fmt_ms(ms(kit)) if kit else "—"]
                    for how in ("points", "reader", "remesh", "fixed"):
                        step = find(steps, "TimeStep", how, mode, mesh, threads=threads)
                        row.append("%s (%s)" % (fmt_ms(ms(step)), fmt_ratio(ms(step), ms(camera)))
                                   if step else "—")
                    rows.append(row)
        md.append(table(["mesh", "search", "threads", "points", "camera move ms",
                         "light kit ms", "points ms (ratio)", "reader ms (ratio)",
                         "remesh ms (ratio)", "fixed mesh ms (ratio)"], rows,
                        ["---", "---", "---:", "---:", "---:", "---:", "---:", "---:", "---:",
                         "---:"]))
        floors = []
        for mesh in meshes:
            floor = find(steps, "Floor", "Read", mesh, threads=1)
            exact = find(steps, "CameraMove", "Exact", mesh, threads=1)
            step = find(steps, "TimeStep", "points", "Exact", mesh, threads=1)
            if floor:
                floors.append([mesh, fmt_int(floor["points"]),
                               "%.1f" % (floor["bytes"] / 1e6) if floor["bytes"] else "—",
                               fmt_ms(ms(floor)),
                               fmt_ms(2 * ms(exact)) if exact else "—",
                               fmt_ms(ms(step)) if step else "—"])
        if floors:
            md.append("*The memory floor* (`Floor/Read`): one pass that only reads a step's new "
                      "coordinates and every id of the cells, what the normals of a moving step "
                      "need at least, one core, each iteration another step's points; against "
                      "twice the Exact camera move (the goal's budget for that step) and the "
                      "Exact step itself.\n")
            md.append(table(["mesh", "points", "MB read", "floor ms", "2× Exact camera move ms",
                             "Exact step (points) ms"], floors,
                            ["---", "---:", "---:", "---:", "---:", "---:"]))
    md.append("### Eq. (1) on every point: double against the float pass\n")
    if not intensity:
        md.append("No `%s` in this run.\n" % INTENSITY_FILE)
    else:
        md.append("`BenchClusterSearch` `Intensity/all` (the double reference) and "
                  "`Intensity/float` (the Exhaustive pass: float, structure of arrays, "
                  "vectorized; the points it cannot decide in float shaded again in double), "
                  "STDThread backend for 2 threads; each row runs the pass once untimed "
                  "first, as every frame after a mesh's first. On the 10M sphere the two "
                  "threads are not short of memory bandwidth: each of the 16 chunks runs at "
                  "the one-thread speed (2.4-2.7 ms per 625k points; 2.5-4.8 with the "
                  "highlight's points, which the double reference shades again), and the "
                  "chunks' own time adds up to 22-23 ms; the whole pass takes 23-31 ms from "
                  "one iteration to the next on this VM (a finer grain changed nothing).\n")
        rows = []
        for mesh in meshes_of(intensity, "Intensity"):
            row = [mesh]
            for how in ("all", "float"):
                for threads in (1, 2):
                    row.append(fmt_ms(ms(find(intensity, "Intensity", how, mesh, threads=threads))))
            one = find(intensity, "Intensity", "float", mesh, threads=1)
            two = find(intensity, "Intensity", "float", mesh, threads=2)
            row.append(fmt_ratio(ms(one), ms(two)))
            rows.append(row)
        md.append(table(["mesh", "double, 1 thread", "double, 2", "float, 1 thread", "float, 2",
                         "float: 2 threads' speed-up"], rows,
                        ["---", "---:", "---:", "---:", "---:", "---:"]))
    return "\n".join(md)


def setup_section(results):
    """Set-up on a new mesh: SetUp/<filter>[/<mode>]/<mesh>, Build/<ours>/<mesh>, VTK/<class>/<mesh>."""
    md = ["## Set-up on a new mesh against its size\n"]
    if not results:
        md.append("No `%s` in this run.\n" % SETUP_FILE)
        return "\n".join(md)
    md.append("`build/bin/BenchSetUp`, one core, a UV sphere without normals: the filters' "
              "first execution on a new mesh, each of our builders, and VTK's own builders "
              "on the same mesh (ms).\n")
    meshes = []
    for r in results:
        if r.parts[-1] not in meshes:
            meshes.append(r.parts[-1])
    columns = [("clusters, Exhaustive", ("SetUp", "Clusters", "Exhaustive")),
               ("clusters, Exact", ("SetUp", "Clusters", "Exact")),
               ("projectors", ("SetUp", "Projectors")),
               ("MeshGraph", ("Build", "MeshGraph")),
               ("welded normals", ("Build", "WeldedNormals")),
               ("patches", ("Build", "NormalConePatches")),
               ("PointGrid", ("Build", "PointGrid")),
               ("vtkStaticPointLocator", ("VTK", "vtkStaticPointLocator")),
               ("vtkStaticCellLinks", ("VTK", "vtkStaticCellLinks")),
               ("vtkTriangleMeshPointNormals", ("VTK", "vtkTriangleMeshPointNormals"))]
    rows = []
    for mesh in meshes:
        first = next((r for r in results if r.parts[-1] == mesh), None)
        row = [mesh, fmt_int(first["points"]) if first else "—"]
        for _, parts in columns:
            row.append(fmt_ms(ms(find(results, *(parts + (mesh,))))))
        rows.append(row)
    md.append(table(["mesh", "points"] + [c[0] for c in columns], rows,
                    ["---"] + ["---:"] * (len(columns) + 1)))
    md.append("### Memory the filters hold between executions\n")
    md.append("`GetStateBytes()` of each filter after its first execution, per point. The "
              "toon mapper's own state (16 bytes a point and its textures) is in the "
              "rendering table's *mapper bytes / point*.\n")
    rows = []
    for mesh in meshes:
        row = [mesh]
        for parts in (("SetUp", "Clusters", "Exhaustive"), ("SetUp", "Clusters", "Exact"),
                      ("SetUp", "Projectors")):
            r = find(results, *(parts + (mesh,)))
            row.append("%.0f" % r["bytes_per_point"] if r and "bytes_per_point" in r.counters
                       else "—")
        rows.append(row)
    md.append(table(["mesh", "cluster filter, Exhaustive", "cluster filter, Exact",
                     "projector filter"], rows, ["---", "---:", "---:", "---:"]))
    return "\n".join(md)


def paraview_section(directory):
    """Testing/Benchmarks/paraview_orbit.py's JSON: Surface against Toon Highlights."""
    md = ["## ParaView: Toon Highlights against Surface along an orbit\n"]
    path = os.path.join(directory, PARAVIEW_FILE)
    if not os.path.exists(path):
        md.append("No `%s` in this run.\n" % PARAVIEW_FILE)
        return "\n".join(md)
    try:
        with open(path) as f:
            data = json.load(f)
        results = data["results"]
    except (OSError, ValueError, KeyError) as error:
        fail("%s: not the ParaView orbit's JSON (%s)" % (path, error))
    md.append("`Testing/Benchmarks/paraview_orbit.py` in pvbatch: stock ParaView defaults, a "
              "400 × 400 view, %d frames of orbit, the median milliseconds per frame "
              "(render included, llvmpipe); Surface, Toon Highlights, Pattern None and one "
              "pass twice each, every orbit in a view of its own (in one view the representation shown second runs "
              "up to 1.7× slower, whichever it is). *Bytes sent / frame*: what the toon "
              "mapper sent to the GPU per frame; *max* is the one rebuild of VTK's buffers "
              "after ParaView set the mapper up (its first camera move); *mapper bytes / "
              "point*: what the toon composite mapper holds after the orbit "
              "(`GetStateBytes`, as in the rendering table). *Pattern None*: Toon "
              "Highlights with plain highlights, where the mapper draws from the cluster "
              "filter and the projector filter does not execute. *One pass*: Toon "
              "Highlights with the pattern in the tones' pass "
              "(`vtkToonShading::SetSeparatePatternPass` off, what the mapper drew before "
              "the pattern had a pass of its own over its footprint's triangles). Since "
              "2026-12-24 the toon representation keeps its actor's shader property: "
              "vtkPVLODActor hands a null one to the actor that draws, which then makes a "
              "new one on every render, newer than the last shader build, so VTK rebuilt "
              "and looked up the programs every frame (the toon representation's two, "
              "~0.2 ms a frame on the elephant; Surface's one, which stock ParaView still "
              "does: Surface's elephant orbit is ~0.15 ms faster with the property kept).\n"
              % data.get("frames", 0))
    plain = "Toon Highlights, Pattern None"
    one_pass = "Toon Highlights, one pass"

    def ratio(r, key):
        return "%.2f×" % (r[key] / r["Surface"]) if r.get(key) and r["Surface"] > 0 else "—"

    rows = [[r["mesh"], fmt_int(r["points"]), fmt_ms(r["Surface"]), fmt_ms(r["Toon Highlights"]),
             ratio(r, "Toon Highlights"),
             fmt_ms(r[plain]) if r.get(plain) is not None else "—", ratio(r, plain),
             fmt_ms(r[one_pass]) if r.get(one_pass) is not None else "—", ratio(r, one_pass),
             fmt_int(r.get("bytes per frame")), fmt_int(r.get("max bytes per frame")),
             fmt_int(r.get("buffer rebuilds")),
             "%.1f" % (r["mapper bytes"] / r["points"])
             if r.get("mapper bytes") is not None and r["points"] else "—"]
            for r in results]
    md.append(table(["mesh", "points", "Surface ms", "Toon Highlights ms", "ratio",
                     "Pattern None ms", "ratio", "one pass ms", "ratio",
                     "bytes sent / frame (median)", "max", "VTK buffer rebuilds",
                     "mapper bytes / point"], rows,
                    ["---", "---:", "---:", "---:", "---:", "---:", "---:", "---:", "---:",
                     "---:", "---:", "---:", "---:"]))
    return "\n".join(md)


def main(argv):
    args = list(argv[1:])
    elapsed = None
    if "--elapsed" in args:
        i = args.index("--elapsed")
        try:
            elapsed = float(args[i + 1])
        except (IndexError, ValueError):
            fail("--elapsed wants a number of seconds")
        del args[i:i + 2]
    if len(args) != 2:
        fail("usage: bench_report.py JSON_DIR OUT_DIR [--elapsed SECONDS]")
    source, out = args
    if not os.path.isdir(source):
        fail("%s: no such directory" % source)
    images = os.path.join(out, "images")
    os.makedirs(images, exist_ok=True)
    context, stages = load(source, STAGES_FILE)
    _, accuracy = load(source, ACCURACY_FILE)
    _, projectors = load(source, PROJECTORS_FILE)
    render_context, render = load(source, RENDER_FILE)
    temporal_context, temporal = load(source, TEMPORAL_FILE)
    steps_context, steps = load(source, TIMESTEPS_FILE)
    intensity_context, intensity = load(source, INTENSITY_FILE)
    setup_context, setup = load(source, SETUP_FILE)
    if not (stages or accuracy or projectors or render or temporal or steps or intensity or
            setup):
        fail("%s: no benchmark results in any of the JSON files" % source)
    parts = [
        "# Performance: what accuracy costs in time\n",
        "Generated by `./scripts/bench` (`scripts/bench_report.py` from the benchmarks' "
        "JSON); do not edit by hand. The benchmarks are in `Testing/Benchmarks/`.\n",
        machine_section(source, context or {}, elapsed),
        targets_section(stages, accuracy),
        goals_section({"directory": source, STAGES_FILE: (context, stages),
                       RENDER_FILE: (render_context, render),
                       TEMPORAL_FILE: (temporal_context, temporal),
                       TIMESTEPS_FILE: (steps_context, steps),
                       INTENSITY_FILE: (intensity_context, intensity),
                       SETUP_FILE: (setup_context, setup)}),
        "### Threads\n\nParaView 5.11's VTK builds vtkSMPTools with the *Sequential* backend "
        "as the default: `vtkSMPTools::Initialize(2)` alone changes nothing. The filters now "
        "switch it to STDThread on their first execution unless the application chose a "
        "backend (`VTK_SMP_BACKEND_IN_USE`) or turned "
        "`vtkHighlightClusterFilter::SetAutomaticThreading(false)`; the benchmarks turn it off "
        "and select the backend per column themselves (`threads:1` Sequential, `threads:2` "
        "STDThread). In our code the Exhaustive intensity pass, the normals and the patches' "
        "refits of a new mesh or time step, the connectivity fingerprint of new cell arrays, "
        "and (OBB mode) the projectors of clusters that run "
        "CGAL's optimizer (the first frame of a mesh) are parallel; the grouping, the other "
        "searches and the other projectors are serial. STDThread's `For` starts a pool of "
        "threads on every call (~120 us on this machine): the per-point loops run on the "
        "calling thread below 131,072 points, with VTK's own grain above (before, two "
        "threads made the elephant's Exhaustive search 2.4x slower than one).\n",
        stage_sections(stages, images, out),
        accuracy_sections(accuracy, images),
        projector_section(projectors),
        render_section(render, images),
        temporal_section(temporal, images),
        timesteps_section(steps, intensity),
        setup_section(setup),
        paraview_section(source),
    ]
    with open(os.path.join(out, "performance.md"), "w") as f:
        f.write("\n".join(p for p in parts if p))
    print("wrote %s" % os.path.join(out, "performance.md"))


if __name__ == "__main__":
    main(sys.argv)
