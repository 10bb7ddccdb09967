"""ParaView's Surface against Toon Highlights along an orbit, in pvbatch (the defaults, a
400 x 400 view, Mesa llvmpipe under Xvfb): milliseconds per frame, median of the frames.

usage: pvbatch paraview_orbit.py PLUGIN MESH_DIR OUT_JSON [--frames N] [--meshes a,b,...]
"""

import json
import os
import statistics
import sys
import time

from paraview.simple import (CreateView, Delete, GetActiveCamera, Hide, LoadPlugin,
                             OpenDataFile, Render, Show)


def orbit(view, display, representation, frames):
    """Milliseconds of each frame of a `frames`-step orbit, 360 / frames degrees a step."""
    display.SetRepresentationType(representation)
    view.ResetCamera()
    Render(view)  # the first frame builds everything: not timed
    Render(view)
    camera = GetActiveCamera()
    times = []
    for _ in range(frames):
        camera.Azimuth(360.0 / frames)
        start = time.perf_counter()
        Render(view)
        times.append(1e3 * (time.perf_counter() - start))
    return times


def main():
    args = sys.argv[1:]
    frames = 36
    meshes = ["bunny00", "elephant", "knot1", "cow"]
    if "--frames" in args:
        i = args.index("--frames")
        frames = int(args[i + 1])
        del args[i:i + 2]
    if "--meshes" in args:
        i = args.index("--meshes")
        meshes = args[i + 1].split(",")
        del args[i:i + 2]
    plugin, mesh_dir, out = args
    LoadPlugin(plugin, remote=False, ns=globals())
    results = []
    for name in meshes:
        reader = OpenDataFile(os.path.join(mesh_dir, name + ".off"))
        view = CreateView("RenderView")
        view.ViewSize = [400, 400]
        display = Show(reader, view)
        row = {"mesh": name, "points": reader.GetDataInformation().GetNumberOfPoints()}
        for representation in ("Surface", "Toon Highlights", "Surface"):
            times = orbit(view, display, representation, frames)
            row[representation] = statistics.median(times)
        results.append(row)
        print("%-10s %8d points: Surface %.2f ms, Toon Highlights %.2f ms (%.2fx)" % (
            name, row["points"], row["Surface"], row["Toon Highlights"],
            row["Toon Highlights"] / row["Surface"]))
        Hide(reader, view)
        Delete(view)
        Delete(reader)
    with open(out, "w") as f:
        json.dump({"frames": frames, "results": results}, f, indent=1)


if __name__ == "__main__":
    main()
