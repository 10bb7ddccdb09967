"""The Toon Highlights representation in stock ParaView (pvbatch), with ParaView's defaults:
Color By a point array and a cell array puts the lookup table's colours in the tones (every
surface pixel is a table colour at a tone level, the oracle being ParaView's own lookup
table and the view's brightest light), the scalar bar renders, and the default white solid
colour still shows its patterns. Each picture is also a regression baseline.

usage: pvbatch test_coloring.py PLUGIN BASELINE_DIR OUTPUT_DIR
"""

import os
import sys

import numpy as np
from paraview.simple import (ColorBy, CreateView, Elevation, GetColorTransferFunction,
                             GetSources, Hide, LoadPlugin, PointDatatoCellData, Render,
                             SaveScreenshot, Show, Sphere)

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from checks import check, finish, image_error, pattern_pixels, pixels  # noqa: E402

SIZE = 400
LEVELS = (0.35, 0.675, 1.0)  # the three tones' levels of the lit colour


def toon_view(view, source):
    """`source` alone in `view` with the Toon Highlights representation, nothing else set."""
    for shown in GetSources().values():
        Hide(shown, view)
    display = Show(source, view)
    display.SetRepresentationType("Toon Highlights")
    view.ResetCamera()
    return display


def brightest_light_color(view):
    lights = view.GetClientSideObject().GetRenderer().GetLights()
    on = [lights.GetItemAsObject(i) for i in range(lights.GetNumberOfItems())]
    on = [light for light in on if light.GetSwitch()]
    brightest = max(on, key=lambda light: light.GetIntensity())
    return np.array(brightest.GetDiffuseColor())


def screenshot(view, name, output_dir):
    picture = os.path.join(output_dir, name + ".png")
    SaveScreenshot(picture, view, ImageResolution=[SIZE, SIZE])
    return picture


def save(view, name, baseline_dir, output_dir):
    picture = screenshot(view, name, output_dir)
    baseline = os.path.join(baseline_dir, name + ".png")
    if os.environ.get("TOONHIGHLIGHTS_WRITE_BASELINES"):
        os.replace(picture, baseline)
        print("wrote " + baseline)
        return pixels(baseline)
    error = image_error(picture, baseline)
    check(error < 0.5, f"{name}: matches its baseline ({error:.2f}% of the pixels differ)")
    return pixels(picture)


def surface_mask(rgb):
    """Not the background (the corner's colour), not a white highlight."""
    background = rgb[0, 0]
    not_background = np.any(np.abs(rgb - background) > 2, axis=-1)
    white = np.all(rgb > 235, axis=-1)
    return not_background & ~white


def check_lookup_table_tones(rgb, bar, lut, tint, label):
    """Every surface pixel (not the scalar bar's) is a lookup-table colour at a tone level
    (within 6 of 255). Pixels on an edge (a neighbour of another colour: the silhouette, the
    tone boundaries, the pattern) are blends of two and are not judged."""
    table = table_colors(lut)
    candidates = np.concatenate([255.0 * level * table * tint for level in LEVELS])
    flat = np.ones(rgb.shape[:2], dtype=bool)
    for axis in (0, 1):
        for step in (1, -1):
            flat &= np.all(np.abs(rgb - np.roll(rgb, step, axis=axis)) <= 8, axis=-1)
    region = surface_mask(rgb) & ~bar & flat
    surface = rgb[region].astype(float)
    distance = np.min(np.max(np.abs(surface[:, None, :] - candidates[None, :, :]), axis=-1),
                      axis=1)
    off = float(np.count_nonzero(distance > 6)) / max(1, len(surface))
    check(len(surface) > 5000, f"{label}: {len(surface)} px of the sphere are judged")
    check(off < 0.005, f"{label}: the surface is the lookup table's colours in tones "
          f"({100 * off:.1f}% of the pixels are not)")
    blue = np.count_nonzero((surface[:, 2] > surface[:, 0] + 40))
    red = np.count_nonzero((surface[:, 0] > surface[:, 2] + 40))
    check(blue > 500 and red > 500, f"{label}: both ends of the colour map ({blue} blue, "
          f"{red} red px)")
    check(np.count_nonzero(np.all(rgb > 235, axis=-1)) > 20, f"{label}: the highlights show")


def check_scalar_bar(rgb, bar, lut, label):
    """The scalar bar (the pixels that change when it is shown): the table's own colours."""
    table = 255.0 * table_colors(lut)
    shown = rgb[bar].astype(float)
    distance = np.min(np.max(np.abs(shown[:, None, :] - table[None, :, :]), axis=-1), axis=1)
    count = int(np.count_nonzero(distance <= 3))
    check(count > 300, f"{label}: the scalar bar shows the colour map ({count} px)")


def table_colors(lut):
    """The lookup table's colours over its range, 512 samples."""
    colors = []
    for x in np.linspace(*lut.GetRange(), 512):
        rgb = [0.0, 0.0, 0.0]
        lut.GetColor(x, rgb)
        colors.append(rgb)
    return np.array(colors)


def main():
    plugin, baseline_dir, output_dir = sys.argv[1:4]
    LoadPlugin(plugin, remote=False, ns=globals())
    sphere = Sphere(ThetaResolution=96, PhiResolution=96)
    elevation = Elevation(Input=sphere, LowPoint=[0.0, -0.5, 0.0], HighPoint=[0.0, 0.5, 0.0])
    cells = PointDatatoCellData(Input=elevation)

    view = CreateView("RenderView")
    view.ViewSize = [SIZE, SIZE]
    view.OrientationAxesVisibility = 0
    for source, association, name in ((elevation, "POINTS", "paraview-color-points"),
                                      (cells, "CELLS", "paraview-color-cells")):
        display = toon_view(view, source)
        ColorBy(display, (association, "Elevation"))
        display.RescaleTransferFunctionToDataRange(True, False)
        Render(view)
        without = pixels(screenshot(view, name + "-without-bar", output_dir))
        display.SetScalarBarVisibility(view, True)
        Render(view)
        lut = GetColorTransferFunction("Elevation").GetClientSideObject()
        rgb = save(view, name, baseline_dir, output_dir)
        bar = np.any(rgb != without, axis=-1)
        check_lookup_table_tones(rgb, bar, lut, brightest_light_color(view), name)
        check_scalar_bar(rgb, bar, lut, name)
        display.SetScalarBarVisibility(view, False)

    # ParaView's default white: the patterns still read (a keyline no tone has).
    toon_view(view, sphere)
    Render(view)
    rgb = save(view, "paraview-white", baseline_dir, output_dir)
    tint = brightest_light_color(view)
    tones = np.array([255.0 * level * tint for level in LEVELS])
    surface = rgb[surface_mask(rgb)].astype(float)
    distance = np.min(np.max(np.abs(surface[:, None, :] - tones[None, :, :]), axis=-1), axis=1)
    keyline = int(np.count_nonzero((distance > 40) & (surface.max(axis=1) < tones[0].max())))
    check(keyline > 40, f"white solid colour: the patterns' keyline, unlike every tone "
          f"({keyline} px)")
    check_unlit(view, sphere, output_dir)
    finish()


def pattern_opacities(display):
    """The pattern opacities of the display's projectors (HighlightPatternOpacity)."""
    import toonhighlights.ToonHighlightsParaView  # noqa: F401  (the representation's class)
    representation = display.GetClientSideObject().GetActiveRepresentation()
    data = representation.GetProjectorFilter().GetOutputDataObject(0)
    while data is not None and data.IsA("vtkMultiBlockDataSet"):
        data = data.GetBlock(0)
    opacity = data.GetFieldData().GetArray("HighlightPatternOpacity")
    return {opacity.GetValue(i) for i in range(opacity.GetNumberOfTuples())}


def check_unlit(view, sphere, output_dir):
    """The Light Kit off and no light added: nothing lights the surface. ParaView's Surface
    draws the flat colour; Toon Highlights draws the same picture (no light, no tones, no
    highlights), with no compile error and no fallback, and its picture comes back with the
    Light Kit."""
    from vtkmodules.vtkCommonCore import vtkOutputWindow, vtkStringOutputWindow
    log = vtkStringOutputWindow()
    previous = vtkOutputWindow.GetInstance()
    vtkOutputWindow.SetInstance(log)
    lit = pixels(screenshot(view, "lit", output_dir))
    view.UseLight = 0
    display = toon_view(view, sphere)
    Render(view)
    toon = pixels(screenshot(view, "unlit-toon", output_dir))
    display.SetRepresentationType("Surface")
    Render(view)
    surface = pixels(screenshot(view, "unlit-surface", output_dir))
    display.SetRepresentationType("Toon Highlights")
    view.UseLight = 1
    Render(view)
    # The star, gone while unlit, fades in over Fade Frames: a script settles the view (as
    # the GUI does by itself) before its screenshot.
    fading = pattern_opacities(display)
    from toonhighlights.paraview import settle
    frames = settle(view)
    settled = pattern_opacities(display)
    relit_picture = screenshot(view, "relit-toon", output_dir)
    again = pixels(relit_picture)
    vtkOutputWindow.SetInstance(previous)
    check(any(0.0 < v < 1.0 for v in fading) and 0 < frames < 300 and
          settled <= {0.0, 1.0} and 1.0 in settled,
          f"Light Kit on again: the star fades in ({sorted(fading)}), settle() makes it whole "
          f"in {frames} frames ({sorted(settled)})")
    differing = int(np.count_nonzero(np.any(toon != surface, axis=-1)))
    check(differing == 0, f"Light Kit off: Toon Highlights draws Surface's unlit picture "
          f"({differing} px differ)")
    surface_pixels = toon[np.any(np.abs(toon - toon[0, 0]) > 2, axis=-1)]
    _, counts = np.unique(surface_pixels, axis=0, return_counts=True)
    flat = counts.max() / max(1, len(surface_pixels))
    check(len(surface_pixels) > 20000 and flat > 0.97,
          f"Light Kit off: one flat colour but at the silhouette ({len(surface_pixels)} px, "
          f"{100 * flat:.1f}% of them one colour)")
    check("ERR" not in log.GetOutput() and "compile" not in log.GetOutput(),
          "Light Kit off: no error (" + log.GetOutput().strip()[:300] + ")")
    import toonhighlights.ToonHighlightsParaView  # noqa: F401  (the representation's class)
    import toonhighlights.ToonHighlightsRendering  # noqa: F401  (the mapper's class)
    mapper = display.GetClientSideObject().GetActiveRepresentation().GetMapper()
    check(mapper.GetShading().GetShaderFallback() == 0, "Light Kit off: no shader fallback")
    # The tones as before; the star anew (a fresh track: on a sphere's round cap its turn
    # is the box's choice), so only the star's square may differ.
    rows, columns = np.nonzero(np.any(again != lit, axis=-1))
    extent = (int(np.ptp(rows)) + 1, int(np.ptp(columns)) + 1) if len(rows) else (0, 0)
    check(max(extent) < 80, f"Light Kit on again: the toon picture comes back, but for the "
          f"star's turn ({len(rows)} px differ, within {extent[0]} x {extent[1]})")
    check(pattern_pixels(relit_picture) > 40, "Light Kit on again: the star shows")


if __name__ == "__main__":
    main()
