"""The ToonHighlights ParaView plugin in pvbatch: the "Toon Highlights" representation on a
real mesh against a baseline picture, and its highlights following the view's camera.

usage: pvbatch test_plugin.py PLUGIN MESH BASELINE OUTPUT_DIR

The labels the representation computed are checked against Eq. (1) evaluated here with
numpy from the view's camera and key light, before and after the camera turns; the picture
is compared with BASELINE (TOONHIGHLIGHTS_WRITE_BASELINES=1 rewrites it instead).
"""

import os
import sys

import numpy as np
from paraview import servermanager
from paraview.simple import (CreateView, GetActiveCamera, LoadPlugin, OpenDataFile,
                             Render, SaveScreenshot, Show)
from vtkmodules.numpy_interface import dataset_adapter as dsa

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from checks import check, finish, image_error, pattern_pixels, pixels  # noqa: E402

SIZE = 400


def show_toon(source):
    """A 400 x 400 view of `source` with the Toon Highlights representation, the star."""
    view = CreateView("RenderView")
    view.ViewSize = [SIZE, SIZE]
    view.OrientationAxesVisibility = 0
    view.Background = [0.16, 0.18, 0.25]
    display = Show(source, view)
    display.SetRepresentationType("Toon Highlights")
    display.DiffuseColor = [0.95, 0.45, 0.2]
    display.ToonPattern = "Star"
    view.ResetCamera()
    return view, display


def camera_frame(camera):
    """The camera's right, up and back (towards the viewer) unit vectors."""
    back = np.array(camera.GetPosition()) - np.array(camera.GetFocalPoint())
    back /= np.linalg.norm(back)
    up = np.array(camera.GetViewUp())
    up -= back * up.dot(back)
    up /= np.linalg.norm(up)
    return np.cross(up, back), up, back


def view_lights(view, camera):
    """The render view's switched-on lights as Eq. (1) sees them: (unit vector towards the
    light in world, intensity), from each vtkLight's own parameters (ParaView's light kit:
    camera lights; its headlight is off by default). A view without one: a headlight."""
    right, up, back = camera_frame(camera)
    lights = []
    collection = view.GetClientSideObject().GetRenderer().GetLights()
    on = [collection.GetItemAsObject(i) for i in range(collection.GetNumberOfItems())]
    on = [light for light in on if light.GetSwitch()]
    if any(light.GetPositional() for light in on):
        check(False, "the view's lights are directional (the oracle handles no other)")
    for light in on:
        if light.LightTypeIsHeadlight():
            direction = back
        else:
            direction = np.array(light.GetPosition()) - np.array(light.GetFocalPoint())
            if light.LightTypeIsCameraLight():
                direction = direction[0] * right + direction[1] * up + direction[2] * back
        lights.append((direction / np.linalg.norm(direction), light.GetIntensity()))
    return lights or [(back, 1.0)]


def eq1_specular(mesh, view_of, lights, material, threshold):
    """Eq. (1) per vertex and light: `view_of(points)` gives the unit vectors towards the
    viewer, `lights` (direction, intensity) pairs, `material` (ka, kd, ks, n). Returns each
    vertex's intensities (one column per light) and which vertices are specular for a light."""
    ka, kd, ks, power = material
    points = np.asarray(mesh.Points, dtype=float)
    normals = np.asarray(mesh.PointData["Normals"], dtype=float)
    normals /= np.linalg.norm(normals, axis=1)[:, None]
    view = view_of(points)
    columns = []
    for light, il in lights:
        ln = normals @ light
        half = view + light[None, :]
        half /= np.linalg.norm(half, axis=1)[:, None]
        nh = np.maximum(np.einsum("ij,ij->i", normals, half), 0.0)
        columns.append(ka + np.where(ln > 0.0, il * (kd * ln + ks * nh ** power), 0.0))
    intensity = np.stack(columns, axis=1)
    return intensity, np.any(intensity >= threshold, axis=1)


def display_material(display):
    """ParaView's own material properties, which the representation's property holds."""
    return (display.Ambient, display.Diffuse, display.Specular, display.SpecularPower)


def perspective_view(camera):
    def view_of(points):
        view = np.array(camera.GetPosition())[None, :] - points
        return view / np.linalg.norm(view, axis=1)[:, None]
    return view_of


def check_labels(mesh, intensity, expected, threshold, label):
    labels = np.asarray(mesh.PointData["ToonLabel"])
    found = labels == 2
    decided = np.all(np.abs(intensity - threshold) > 1e-4, axis=1)
    wrong = int(np.count_nonzero((found != expected) & decided))
    check(expected.sum() > 0, f"{label}: the view has highlights ({int(expected.sum())} vertices)")
    check(wrong == 0, f"{label}: specular labels match Eq. (1) ({wrong} of {len(labels)} differ)")
    return set(np.flatnonzero(found).tolist())


def first_block(data):
    return dsa.WrapDataObject(data.GetBlock(0) if data.IsA("vtkMultiBlockDataSet") else data)


def check_follows_view(view, display, cluster_filter, camera, label, threshold=0.9):
    """The representation's specular labels are Eq. (1) at this view, for the view's lights
    and the display's material (up to rounding at the threshold, which scales with the
    brightest light's intensity); returns the set of specular vertices and the mesh."""
    mesh = first_block(cluster_filter.GetOutputDataObject(0))
    lights = view_lights(view, camera)
    threshold *= max(intensity for _, intensity in lights)
    intensity, expected = eq1_specular(mesh, perspective_view(camera), lights,
                                       display_material(display), threshold)
    return check_labels(mesh, intensity, expected, threshold, label), mesh


def check_filters(reader):
    """The filter proxies: Highlight Clusters looking down -Z with a headlight (parallel
    projection: the view and light vectors are both +Z), then Highlight Projectors."""
    # LoadPlugin(ns=globals()) defined the plugin's proxies in this module.
    clusters = globals()["HighlightClusters"](Input=reader)
    clusters.ViewDirection = [0.0, 0.0, -1.0]
    projectors = globals()["HighlightProjectors"](Input=clusters)
    projectors.UpVectorMode = "Min Rectangle"
    mesh = dsa.WrapDataObject(servermanager.Fetch(clusters))
    towards = np.array([0.0, 0.0, 1.0])
    # The filter's own material: VTK's default vtkProperty (ka 0, kd 1, ks 0, n 1).
    intensity, expected = eq1_specular(mesh, lambda points: np.tile(towards, (len(points), 1)),
                                       [(towards, 1.0)], (0.0, 1.0, 0.0, 1.0), 0.9)
    check_labels(mesh, intensity, expected, 0.9, "Highlight Clusters filter, view -Z")
    table = mesh.GetFieldData().GetArray("HighlightVertexCount")
    check(table is not None and table.GetNumberOfTuples() >= 1,
          "Highlight Clusters: the cluster table is field data")
    projected = servermanager.Fetch(projectors)
    matrices = projected.GetFieldData().GetArray("HighlightProjectorMatrix")
    check(matrices is not None and table is not None and
          matrices.GetNumberOfTuples() == table.GetNumberOfTuples(),
          "Highlight Projectors: one projector matrix per cluster")
    ids = projected.GetPointData().GetArray("HighlightProjectorId")
    check(ids is not None, "Highlight Projectors: each point's projector id")
    tracks = projected.GetFieldData().GetArray("HighlightTrackId")
    check(tracks is not None and tracks.GetNumberOfTuples() == table.GetNumberOfTuples(),
          "Highlight Clusters: a track id per cluster (Track Clusters is on by default)")
    # The motion properties of the filter proxies reach the filters.
    clusters.TrackClusters = 0
    projectors.TemporalCoherence = 0
    projectors.FadeFrames = 9
    projected = servermanager.Fetch(projectors)
    check(projected.GetFieldData().GetArray("HighlightTrackId") is None,
          "Highlight Clusters: Track Clusters off, no track ids")
    opacity = projected.GetFieldData().GetArray("HighlightPatternOpacity")
    check(opacity is not None and all(opacity.GetValue(c) in (0.0, 1.0)
                                      for c in range(opacity.GetNumberOfTuples())) and
          any(opacity.GetValue(c) == 1.0 for c in range(opacity.GetNumberOfTuples())),
          "Highlight Projectors: without tracking no pattern fades (each shown or not)")


def settling(display):
    """The representation's ToonSettling, pulled as the client behaviour pulls it."""
    prop = display.SMProxy.GetProperty("ToonSettling")
    prop.GetParent().UpdatePropertyInformation(prop)
    return prop.GetElement(0) != 0


def settle_frame(display):
    """Makes the next render a new frame of the same view (ToonSettleFrame)."""
    display.SMProxy.GetProperty("ToonSettleFrame").GetParent().InvokeCommand("ToonSettleFrame")


def turn(view, display, camera, label):
    """Turns the view by 24 degrees in four renders; checks that patterns were left
    settling (ToonSettling 1)."""
    seen = False
    for _ in range(4):
        camera.Azimuth(6.0)
        Render(view)
        seen = seen or settling(display)
    check(seen, f"{label}: turning the view leaves patterns settling (ToonSettling 1)")


def turn_and_settle(view, display, camera, label, limit=300):
    """turn(), then settle frames while ToonSettling says so: they settle within `limit`;
    the view is turned back."""
    turn(view, display, camera, label)
    frames = 0
    while settling(display) and frames < limit:
        settle_frame(display)
        Render(view)
        frames += 1
    check(0 < frames < limit, f"{label}: the patterns settle in {frames} frames")
    camera.Azimuth(-24.0)
    Render(view)
    return frames


def check_settling(view, display, representation, camera):
    """A view that stops while patterns fade: ToonSettling says so, each ToonSettleFrame
    and render is a new frame (the filters execute again) until every pattern is whole or
    gone, and then ToonSettling is 0."""
    clusters = representation.GetClusterFilter()
    projectors = representation.GetProjectorFilter()
    display.ToonFadeFrames = 12
    turn(view, display, camera, "a view stopped mid-fade")
    frames, executed = 0, 0
    while settling(display) and frames < 300:
        stamp = clusters.GetOutputDataObject(0).GetMTime()
        settle_frame(display)
        Render(view)
        executed += clusters.GetOutputDataObject(0).GetMTime() != stamp
        frames += 1
    check(0 < frames < 300 and executed == frames,
          f"ToonSettleFrame makes each render a new frame until the patterns settle "
          f"({executed} of {frames} frames executed the filters)")
    opacity = first_block(projectors.GetOutputDataObject(0)).GetFieldData().GetArray(
        "HighlightPatternOpacity")
    values = [opacity.GetValue(i) for i in range(opacity.GetNumberOfTuples())]
    check(len(values) > 0 and all(v in (0.0, 1.0) for v in values),
          f"settled, every pattern is whole or gone (opacities {sorted(set(values))[:6]})")
    stamp = clusters.GetOutputDataObject(0).GetMTime()
    Render(view)
    check(clusters.GetOutputDataObject(0).GetMTime() == stamp,
          "settled, a render without ToonSettleFrame recomputes nothing")
    display.ToonFadeFrames = 4
    camera.Azimuth(-24.0)  # the view the later checks expect
    Render(view)


def check_patterns_off(view, display, representation, camera, output_dir):
    """No pattern drawn (Pattern None, or Show Highlights off): the projector filter leaves
    the path, so it does not execute as the view turns, and nothing settles. With Pattern
    None the clusters follow the view and the plain highlights show; with Show Highlights
    off nothing is searched and the cluster filter does not execute either (the tones are
    the picture a searching filter gives). With the star back the projector filter executes
    again, afresh (every live pattern whole)."""
    clusters = representation.GetClusterFilter()
    projectors = representation.GetProjectorFilter()
    for prop, off, on, label in (("ToonPattern", "None", "Star", "Pattern None"),
                                 ("ToonShowHighlights", 0, 1, "Show Highlights off")):
        setattr(display, prop, off)
        Render(view)
        before = projectors.GetOutputDataObject(0).GetMTime()
        labels = clusters.GetOutputDataObject(0).GetMTime()
        turn_settled = False
        for _ in range(3):
            camera.Azimuth(8.0)
            Render(view)
            turn_settled = turn_settled or settling(display)
        check(projectors.GetOutputDataObject(0).GetMTime() == before, f"{label}: the "
              "projector filter does not execute as the view turns")
        if prop == "ToonPattern":
            check(clusters.GetOutputDataObject(0).GetMTime() != labels,
                  f"{label}: the clusters still follow the view")
        else:
            check(clusters.GetOutputDataObject(0).GetMTime() == labels and
                  clusters.GetNumberOfClusters() == 0, f"{label}: no search, and the cluster "
                  "filter does not execute as the view turns")
        check(not turn_settled, f"{label}: nothing settles (no pattern fades)")
        picture = os.path.join(output_dir, f"paraview-elephant-{prop}-off.png")
        SaveScreenshot(picture, view, ImageResolution=[SIZE, SIZE])
        if prop == "ToonPattern":
            check(pattern_pixels(picture) > 40, f"{label}: the plain highlights show")
        else:
            clusters.SetFindHighlights(True)
            Render(view)
            searched = os.path.join(output_dir, f"paraview-elephant-{prop}-off-searched.png")
            SaveScreenshot(searched, view, ImageResolution=[SIZE, SIZE])
            clusters.SetFindHighlights(False)
            check(clusters.GetNumberOfClusters() > 0 and image_error(picture, searched) == 0.0,
                  f"{label}: the tones alone are the picture with the search "
                  f"({image_error(picture, searched):.2f}% of the pixels differ)")
        setattr(display, prop, on)
        Render(view)
        check(projectors.GetOutputDataObject(0).GetMTime() != before,
              f"{label} undone: the projector filter executes again")
        opacity = first_block(projectors.GetOutputDataObject(0)).GetFieldData().GetArray(
            "HighlightPatternOpacity")
        values = {opacity.GetValue(i) for i in range(opacity.GetNumberOfTuples())}
        check(values <= {0.0, 1.0} and 1.0 in values, f"{label} undone: the patterns start "
              f"afresh, whole (opacities {sorted(values)[:6]})")
        picture = os.path.join(output_dir, f"paraview-elephant-{prop}-on.png")
        SaveScreenshot(picture, view, ImageResolution=[SIZE, SIZE])
        check(pattern_pixels(picture) > 40, f"{label} undone: the stars show")
        camera.Azimuth(-24.0)
        Render(view)


def main():
    plugin, mesh_file, baseline, output_dir = sys.argv[1:5]
    LoadPlugin(plugin, remote=False, ns=globals())
    import toonhighlights.ToonHighlightsParaView  # noqa: F401  (wraps the representation)

    reader = OpenDataFile(mesh_file)
    check(reader is not None and reader.GetXMLName() == "ToonOFFReader",
          "the plugin's reader opens the .off mesh")
    view, display = show_toon(reader)
    Render(view)

    representation = display.GetClientSideObject().GetActiveRepresentation()
    check(representation.GetClassName() == "vtkToonHighlightsRepresentation",
          "the display's active representation is vtkToonHighlightsRepresentation")
    camera = GetActiveCamera()
    before, full = check_follows_view(view, display, representation.GetClusterFilter(),
                                      camera, "initial view")

    picture = os.path.join(output_dir, "paraview-elephant.png")
    SaveScreenshot(picture, view, ImageResolution=[SIZE, SIZE])
    check(pattern_pixels(picture) > 40, "the picture shows the pattern highlights")
    if os.environ.get("TOONHIGHLIGHTS_WRITE_BASELINES"):
        os.replace(picture, baseline)
        print("wrote " + baseline)
    else:
        error = image_error(picture, baseline)
        check(error < 0.5, f"the picture matches {baseline} ({error:.2f}% of the pixels differ)")

    # Nothing changed: rendering again recomputes nothing.
    clusters = representation.GetClusterFilter()
    stamp = clusters.GetOutputDataObject(0).GetMTime()
    Render(view)
    check(clusters.GetOutputDataObject(0).GetMTime() == stamp,
          "a render with the same view does not recompute the clusters")

    # Turn the camera: the highlights move with the view.
    camera.Azimuth(40.0)
    camera.Elevation(15.0)
    Render(view)
    after, _ = check_follows_view(view, display, representation.GetClusterFilter(), camera,
                                  "turned view")
    overlap = len(before & after) / max(1, len(before | after))
    check(overlap < 0.5, f"the specular vertices moved with the camera (overlap {overlap:.2f})")
    turned = os.path.join(output_dir, "paraview-elephant-turned.png")
    SaveScreenshot(turned, view, ImageResolution=[SIZE, SIZE])
    check(pattern_pixels(turned) > 40, "the turned picture shows the pattern highlights")

    # Along an orbit VTK's buffers are rebuilt at most once (ParaView sets the mapper up
    # after its first frame), and a frame sends less than the two toon attributes whole (4
    # bytes a point each; the filters' new blocks made every buffer be rebuilt on every
    # frame): only the ranges around the patterns (here about half of the two whole). The shader programs
    # are not rebuilt at all (vtkPVLODActor gave the drawing actor a new shader property on
    # every render, which made VTK rebuild both toon programs every frame).
    import toonhighlights.ToonHighlightsRendering  # noqa: F401  (the mapper's class)
    mapper = representation.GetMapper()
    buffers = mapper.GetBufferBuildCount()
    shaders = mapper.GetShading().GetShaderBuildCount()
    points = first_block(clusters.GetOutputDataObject(0)).GetNumberOfPoints()
    sent = []
    for _ in range(8):
        camera.Azimuth(5.0)
        uploaded = mapper.GetUploadedBytes()
        Render(view)
        sent.append(mapper.GetUploadedBytes() - uploaded)
    check(mapper.GetBufferBuildCount() - buffers <= 1,
          f"VTK's buffers rebuilt at most once ({mapper.GetBufferBuildCount() - buffers})")
    check(mapper.GetShading().GetShaderBuildCount() == shaders,
          f"no shader program rebuilt along the orbit "
          f"({mapper.GetShading().GetShaderBuildCount() - shaders} builds in 8 frames)")
    check(0 < sorted(sent)[len(sent) // 2] < 8 * points,
          f"a frame sends the changed toon attributes only ({sorted(sent)} bytes, "
          f"{points} points)")
    camera.Azimuth(-40.0)  # back to the turned view
    Render(view)

    # A representation property reaches the filters: a lower threshold, larger highlights.
    display.ToonSpecularThreshold = 0.6
    Render(view)
    lower, _ = check_follows_view(view, display, representation.GetClusterFilter(), camera,
                                  "specular threshold 0.6", threshold=0.6)
    check(len(lower) > len(after), f"a lower threshold gives more specular vertices "
          f"({len(lower)} > {len(after)})")
    display.ToonSpecularThreshold = 0.9

    # ParaView's own material is Eq. (1)'s: Specular and Specular Power move the highlights
    # with no toon property touched.
    display.Specular = 0.6
    display.SpecularPower = 20.0
    Render(view)
    shiny, _ = check_follows_view(view, display, representation.GetClusterFilter(), camera,
                                  "Specular 0.6, Specular Power 20")
    check(shiny != after, "the display's Specular changes the highlights")
    display.Specular = 0.0
    display.SpecularPower = 100.0

    # Motion: the representation tracks its highlights and smooths their projectors by
    # default, and its properties reach both paths' filters.
    projectors = representation.GetProjectorFilter()
    lod = representation.GetLevelOfDetailClusterFilter()
    check(clusters.GetTrackClusters() and lod.GetTrackClusters() and
          projectors.GetTemporalCoherence() and projectors.GetFadeFrames() == 4,
          "Track Highlights, Smooth Projectors and Fade Frames 4 by default")
    field = first_block(projectors.GetOutputDataObject(0)).GetFieldData()
    check(field.GetArray("HighlightTrackId") is not None and
          field.GetArray("HighlightPatternOpacity") is not None,
          "the representation's highlights carry track ids and pattern opacities")
    display.ToonTrackHighlights = 0
    display.ToonSmoothProjectors = 0
    display.ToonFadeFrames = 7
    Render(view)
    check(not clusters.GetTrackClusters() and not lod.GetTrackClusters() and
          not projectors.GetTemporalCoherence() and projectors.GetFadeFrames() == 7,
          "Track Highlights, Smooth Projectors and Fade Frames reach the filters")
    display.ToonTrackHighlights = 1
    display.ToonSmoothProjectors = 1
    display.ToonFadeFrames = 4
    check_settling(view, display, representation, camera)
    check_patterns_off(view, display, representation, camera, output_dir)
    # The abstraction and the artist's controls reach both paths' filters.
    display.ToonNormalSmoothing = 3
    display.ToonMergeDistance = 0.25
    display.ToonMinimumClusterArea = 12.0
    display.ToonMinimumPatternSupport = 0.5
    display.ToonSupportShift = 0.0625
    display.ToonSplitElongated = 1
    display.ToonSplitAspect = 2.5
    display.ToonMaximumSplit = 5
    display.ToonPatternOffset = [0.5, -0.25]
    display.ToonPatternRotation = 30.0
    display.ToonPatternAxisScale = [1.5, 0.75]
    display.ToonPatternSquash = 0.2
    Render(view)
    lod_projectors = representation.GetLevelOfDetailProjectorFilter()
    for which, (c, p) in (("full", (clusters, projectors)), ("level of detail", (lod, lod_projectors))):
        check(c.GetNormalSmoothing() == 3 and p.GetMergeDistance() == 0.25 and
              p.GetMinimumClusterArea() == 12.0 and p.GetMinimumPatternSupport() == 0.5 and
              p.GetSupportShift() == 0.0625 and p.GetSplitElongated() and
              p.GetSplitAspect() == 2.5 and p.GetMaximumSplit() == 5 and
              tuple(p.GetPatternOffset()) == (0.5, -0.25) and p.GetPatternRotation() == 30.0 and
              tuple(p.GetPatternAxisScale()) == (1.5, 0.75) and p.GetPatternSquash() == 0.2,
              f"the abstraction and artist properties reach the {which} path's filters")
    # The per-light and per-track transforms: repeated properties of seven values.
    display.ToonLightPatternTransforms = [0, 0.0, 0.0, 90.0, 1.0, 1.0, 0.0]
    display.ToonTrackPatternTransforms = [0, 0.5, 0.0, 0.0, 1.0, 1.0, 0.0,
                                          1, 0.0, 0.5, 0.0, 1.0, 1.0, 0.0]
    Render(view)
    printed = str(projectors)
    check("LightPatternTransforms: 1" in printed and "TrackPatternTransforms: 2" in printed,
          "Light and Track Pattern Transforms reach the projector filter (one light's, two "
          "tracks')")
    display.ToonLightPatternTransforms = []
    display.ToonTrackPatternTransforms = []
    Render(view)
    printed = str(projectors)
    check("LightPatternTransforms: 0" in printed and "TrackPatternTransforms: 0" in printed,
          "emptied, they are removed")
    display.ToonNormalSmoothing = 0
    display.ToonMergeDistance = 0.0
    display.ToonMinimumClusterArea = 0.0
    display.ToonMinimumPatternSupport = 0.9
    display.ToonSupportShift = 0.125
    display.ToonSplitElongated = 0
    display.ToonPatternOffset = [0.0, 0.0]
    display.ToonPatternRotation = 0.0
    display.ToonPatternAxisScale = [1.0, 1.0]
    display.ToonPatternSquash = 0.0

    # While the view turns ParaView may draw decimated geometry: it has its own highlights.
    view.LODThreshold = 0.0
    view.LODResolution = 0.3
    camera.Azimuth(-25.0)
    view.SMProxy.InteractiveRender()
    _, coarse = check_follows_view(view, display, representation.GetLevelOfDetailClusterFilter(),
                                   camera, "level-of-detail geometry")
    check(coarse.GetNumberOfPoints() < full.GetNumberOfPoints(),
          f"the level-of-detail geometry is coarser ({coarse.GetNumberOfPoints()} < "
          f"{full.GetNumberOfPoints()} points)")

    # Explicit tone colours (a repeatable property) replace the solid colour's shades.
    view.LODThreshold = 1e9
    tones = [[20, 30, 110], [50, 80, 190], [120, 160, 250]]
    display.ToonToneColors = [c / 255.0 for tone in tones for c in tone]
    Render(view)
    toned = os.path.join(output_dir, "paraview-elephant-tones.png")
    SaveScreenshot(toned, view, ImageResolution=[SIZE, SIZE])
    rgb = pixels(toned).reshape(-1, 3)
    near = [np.all(np.abs(rgb - np.array(t)) <= 3, axis=1) for t in tones]
    counts = [int(n.sum()) for n in near]
    # The light kit's fill and back lights leave little of the darkest tone.
    check(all(c > 100 for c in counts), f"the three tone colours are drawn ({counts} px)")
    orange = (rgb[:, 0] > rgb[:, 1] + 40) & (rgb[:, 1] > rgb[:, 2] + 10)
    check(int(orange.sum()) == 0, f"no shade of the solid colour is left ({int(orange.sum())} px)")

    check_filters(reader)
    finish()


if __name__ == "__main__":
    main()
