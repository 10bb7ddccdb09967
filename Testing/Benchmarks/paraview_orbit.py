"""ParaView's Surface against Toon Highlights along an orbit, in pvbatch (the defaults, a
400 x 400 view, Mesa llvmpipe under Xvfb): milliseconds per frame, median of the frames;
Toon Highlights also with Pattern None (plain highlights) and with the pattern drawn in one
pass with the tones.

usage: pvbatch paraview_orbit.py PLUGIN MESH_DIR OUT_JSON [--frames N] [--meshes a,b,...]
"""

import json
import os
import statistics
import sys
import time

from paraview.simple import (CreateView, Delete, GetActiveCamera, Hide, LoadPlugin,
                             OpenDataFile, Render, Show)


PLAIN = "Toon Highlights, Pattern None"
ONE_PASS = "Toon Highlights, one pass"


def orbit(view, display, representation, frames, uploads=None):
    """Milliseconds of each frame of a `frames`-step orbit, 360 / frames degrees a step.
    For Toon Highlights, `uploads` (a dict) gets the bytes the mapper sent to the GPU per
    frame (median, max) and how often it rebuilt VTK's buffers along the orbit. PLAIN is
    Toon Highlights with Pattern None (plain highlights: no projector filter), ONE_PASS with
    the pattern drawn in the same pass as the tones (vtkToonShading::SetSeparatePatternPass
    off: the mapper's choice before the pattern had a pass of its own)."""
    toon = representation in (PLAIN, ONE_PASS)
    display.SetRepresentationType("Toon Highlights" if toon else representation)
    if representation == PLAIN:
        display.ToonPattern = "None"
    view.ResetCamera()
    Render(view)  # the first frame builds everything: not timed
    if representation == ONE_PASS:
        toon_mapper = display.GetClientSideObject().GetActiveRepresentation().GetMapper()
        toon_mapper.GetShading().SetSeparatePatternPass(False)
    Render(view)
    mapper = None
    if uploads is not None:
        mapper = display.GetClientSideObject().GetActiveRepresentation().GetMapper()
        builds = mapper.GetBufferBuildCount()
        uploaded = mapper.GetUploadedBytes()
    camera = GetActiveCamera()
    times = []
    sent = []
    for _ in range(frames):
        camera.Azimuth(360.0 / frames)
        start = time.perf_counter()
        Render(view)
        times.append(1e3 * (time.perf_counter() - start))
        if mapper is not None:
            sent.append(mapper.GetUploadedBytes() - uploaded)
            uploaded = mapper.GetUploadedBytes()
    if mapper is not None:
        uploads["bytes per frame"] = statistics.median(sent)
        uploads["max bytes per frame"] = max(sent)
        uploads["buffer rebuilds"] = mapper.GetBufferBuildCount() - builds
        uploads["mapper bytes"] = mapper.GetStateBytes()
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
    import toonhighlights.ToonHighlightsParaView  # noqa: F401  (the representation's class)
    import toonhighlights.ToonHighlightsRendering  # noqa: F401  (its mapper's)
    results = []
    for name in meshes:
        reader = OpenDataFile(os.path.join(mesh_dir, name + ".off"))
        reader.UpdatePipeline()
        row = {"mesh": name, "points": reader.GetDataInformation().GetNumberOfPoints()}
        uploads = {}
        # Each orbit in a view of its own: in one view, whichever representation is shown
        # second runs up to 1.7x slower on llvmpipe (Surface after Toon Highlights as much
        # as Toon Highlights after Surface), which would make the ratio depend on the order.
        times = {}
        for representation in ("Surface", "Toon Highlights", PLAIN, ONE_PASS) * 2:
            view = CreateView("RenderView")
            view.ViewSize = [400, 400]
            display = Show(reader, view)
            times.setdefault(representation, []).extend(
                orbit(view, display, representation, frames,
                      uploads if representation == "Toon Highlights" else None))
            Hide(reader, view)
            Delete(view)
        for representation, frame_times in times.items():
            row[representation] = statistics.median(frame_times)
        row.update(uploads)
        results.append(row)
        print("%-10s %8d points: Surface %.2f ms, Toon Highlights %.2f ms (%.2fx), "
              "Pattern None %.2f ms (%.2fx), one pass %.2f ms (%.2fx); "
              "%d bytes per frame (max %d), %d buffer rebuilds, mapper %.1f bytes a point" % (
                  name, row["points"], row["Surface"], row["Toon Highlights"],
                  row["Toon Highlights"] / row["Surface"], row[PLAIN],
                  row[PLAIN] / row["Surface"], row[ONE_PASS], row[ONE_PASS] / row["Surface"],
                  row["bytes per frame"],
                  row["max bytes per frame"], row["buffer rebuilds"],
                  row["mapper bytes"] / row["points"]))
        Delete(reader)
    with open(out, "w") as f:
        json.dump({"frames": frames, "results": results}, f, indent=1)


if __name__ == "__main__":
    main()
