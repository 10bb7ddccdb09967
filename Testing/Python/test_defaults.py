"""One set of defaults: the toon parameters' defaults are the same in C++ (read here through
the Python wrapping of fresh instances), in the command-line tools (their --help) and in
the ParaView server-manager XML (the plugin's configured XML, every default_values). The
material's defaults are VTK's vtkProperty's everywhere the toon classes define none.

usage: python3 test_defaults.py TOON_RENDER TOON_CLUSTERS PLUGIN_XML
"""

import os
import re
import subprocess
import sys
import xml.etree.ElementTree as ElementTree

from vtkmodules.vtkRenderingCore import vtkLight, vtkProperty

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "Plugin"))
from checks import check, finish  # noqa: E402

from toonhighlights import (vtkHighlightClusterFilter, vtkHighlightProjectorFilter,  # noqa: E402
                            vtkToonPolyDataMapper)

clusters = vtkHighlightClusterFilter()
projectors = vtkHighlightProjectorFilter()
shading = vtkToonPolyDataMapper().GetShading()
material = vtkProperty()
SEARCH = ["exhaustive", "randomized", "exact"]
UP = ["obb", "pca", "minrect", "curvature"]
MASK = ["vertex", "fragment"]
PROJECTION = ["orthographic", "perspective"]
FIT = ["cover", "contain", "screen", "world"]


def same(a, b):
    a = a if isinstance(a, (list, tuple)) else [a]
    b = b if isinstance(b, (list, tuple)) else [b]
    return len(a) == len(b) and all(abs(float(x) - float(y)) < 1e-12 for x, y in zip(a, b))


def help_defaults(tool):
    """'option' -> the text in '(default: ...)' of each option of `tool --help`."""
    text = subprocess.run([tool, "--help"], capture_output=True, text=True, check=True).stdout
    found = {}
    for match in re.finditer(r"\n  (--[a-z-]+)[^\n]*?(?:\n {20,}[^\n]*?)*\(default: ([^)]*)\)",
                             text):
        found[match.group(1)] = match.group(2).replace("VTK's, ", "")
    return found


# The command-line tools.
render = help_defaults(sys.argv[1])
expected = {
    "--tones": str(shading.GetNumberOfTones()),
    "--thresholds": f"{clusters.GetBrightThreshold():g},{clusters.GetSpecularThreshold():g}",
    "--material": f"{material.GetAmbient():g},{material.GetDiffuse():g},"
                  f"{material.GetSpecular():g},{material.GetSpecularPower():g}",
    "--mask": MASK[shading.GetMaskMode()],
    "--softness": f"{shading.GetSoftness():g}",
    "--search": SEARCH[clusters.GetSearchMode()],
    "--sample-fraction": f"{clusters.GetSampleFraction():g}",
    "--up": UP[projectors.GetUpVectorMode()],
    "--fit": FIT[projectors.GetPatternFit()],
    "--pattern-size": f"{projectors.GetPatternSize():g}",
    "--min-pattern-size": f"{projectors.GetMinimumPatternSize():g}",
    "--view-facing": f"{projectors.GetViewFacing():g}",
    "--min-cluster": f"{projectors.GetMinimumClusterSize():g}",
    "--pattern-spacing": f"{projectors.GetPatternSpacing():g}",
    "--min-cluster-area": f"{projectors.GetMinimumClusterArea():g}",
    "--min-support": f"{projectors.GetMinimumPatternSupport():g}",
    "--support-shift": f"{projectors.GetSupportShift():g}",
    "--merge": f"{projectors.GetMergeDistance():g}",
    "--smooth-normals": f"{clusters.GetNormalSmoothing():g}",
}
for option, value in expected.items():
    check(render.get(option) == value,
          f"toon-render {option}: default {render.get(option)!r} is the classes' {value!r}")
clusters_help = help_defaults(sys.argv[2])
for option in ("--thresholds", "--search", "--sample-fraction", "--up"):
    check(clusters_help.get(option) == expected[option],
          f"toon-clusters {option}: default {clusters_help.get(option)!r} is {expected[option]!r}")
check(clusters_help.get("--projection") == PROJECTION[projectors.GetProjectionMode()],
      f"toon-clusters --projection: default {clusters_help.get('--projection')!r}")

# The ParaView XML: every property's default against the C++ object its command reaches.
light = vtkLight()
targets = {
    "HighlightClusters": {
        "SetBrightThreshold": clusters.GetBrightThreshold(),
        "SetSpecularThreshold": clusters.GetSpecularThreshold(),
        "SetSearchMode": 2,  # the ParaView filter and representation search exactly (faster)
        "SetSampleFraction": clusters.GetSampleFraction(),
        "SetSeed": clusters.GetRandomSeed(),
        "SetFrameCoherence": int(clusters.GetFrameCoherence()),
        "SetNormalSmoothing": clusters.GetNormalSmoothing(),
        "SetTrackClusters": int(clusters.GetTrackClusters()),
        "SetAmbient": material.GetAmbient(),
        "SetDiffuse": material.GetDiffuse(),
        "SetSpecular": material.GetSpecular(),
        "SetSpecularPower": material.GetSpecularPower(),
        "SetLightIntensity": light.GetIntensity(),
    },
    "HighlightProjectors": {
        "Set" + name: getattr(projectors, "Get" + name)()
        for name in ("UpVectorMode", "ProjectionMode", "DistanceMode", "Distance", "Margin",
                     "PatternScale", "IsotropyTolerance", "ObbPointCap", "ObbSeed",
                     "CurvatureNeighbors", "TemporalCoherence", "SmoothingTime", "MaximumTurn",
                     "FadeFrames", "ObbReuseOverlap", "PatternFit", "PatternSize",
                     "ClipPatternToHighlight", "MinimumPatternSize", "ViewFacing",
                     "MinimumClusterSize", "MaximumPatterns", "PatternSpacing",
                     "MinimumClusterArea", "MinimumPatternSupport", "SupportShift", "MergeDistance", "SplitElongated", "SplitAspect",
                     "MaximumSplit", "PatternOffset", "PatternRotation", "PatternAxisScale",
                     "PatternSquash")
    },
    "ToonHighlightsRepresentation": {
        "SetNumberOfTones": shading.GetNumberOfTones(),
        "SetShowHighlights": int(shading.GetHighlights()),
        "SetMaskMode": shading.GetMaskMode(),
        "SetOutline": int(shading.GetOutline()),
        "SetOutlineWidth": shading.GetOutlineWidth(),
        "SetSoftness": shading.GetSoftness(),
        "SetOutlineColor": list(shading.GetOutlineColor()),
        "SetAutomaticHighlightColor": int(shading.GetAutomaticHighlightColor()),
        "SetHighlightColor": list(shading.GetHighlightColor()),
        "SetPatternScale": projectors.GetPatternScale(),
        "SetPatternFit": projectors.GetPatternFit(),
        "SetPatternSize": projectors.GetPatternSize(),
        "SetClipPatternToHighlight": int(projectors.GetClipPatternToHighlight()),
        "SetMinimumPatternSize": projectors.GetMinimumPatternSize(),
        "SetViewFacing": projectors.GetViewFacing(),
        "SetMinimumClusterSize": projectors.GetMinimumClusterSize(),
        "SetMaximumPatterns": projectors.GetMaximumPatterns(),
        "SetPatternSpacing": projectors.GetPatternSpacing(),
        "SetMinimumClusterArea": projectors.GetMinimumClusterArea(),
        "SetMinimumPatternSupport": projectors.GetMinimumPatternSupport(),
        "SetSupportShift": projectors.GetSupportShift(),
        "SetMergeDistance": projectors.GetMergeDistance(),
        "SetNormalSmoothing": clusters.GetNormalSmoothing(),
        "SetSplitElongated": int(projectors.GetSplitElongated()),
        "SetSplitAspect": projectors.GetSplitAspect(),
        "SetMaximumSplit": projectors.GetMaximumSplit(),
        "SetPatternOffset": list(projectors.GetPatternOffset()),
        "SetPatternRotation": projectors.GetPatternRotation(),
        "SetPatternAxisScale": list(projectors.GetPatternAxisScale()),
        "SetPatternSquash": projectors.GetPatternSquash(),
        "SetBrightThreshold": clusters.GetBrightThreshold(),
        "SetSpecularThreshold": clusters.GetSpecularThreshold(),
        "SetSearchMode": 2,
        "SetSampleFraction": clusters.GetSampleFraction(),
        "SetFrameCoherence": int(clusters.GetFrameCoherence()),
        "SetUpVectorMode": projectors.GetUpVectorMode(),
        "SetProjectionMode": projectors.GetProjectionMode(),
        "SetTrackHighlights": int(clusters.GetTrackClusters()),
        "SetSmoothProjectors": int(projectors.GetTemporalCoherence()),
        "SetFadeFrames": projectors.GetFadeFrames(),
        # The pattern: the C++ mapper starts plain (it may be fed the cluster filter alone);
        # the applications (toon-render, ParaView) start with the star.
        "SetPattern": 1,
    },
}
root = ElementTree.parse(sys.argv[3]).getroot()
for proxy in root.iter():
    name = proxy.get("name")
    if name not in targets or proxy.tag not in ("SourceProxy", "RepresentationProxy"):
        continue  # the extensions' references to the representation hold no properties
    seen = set()
    for prop in proxy:
        command = prop.get("command")
        default = prop.get("default_values")
        if command is None or default is None or command not in targets[name]:
            continue
        seen.add(command)
        values = [float(v) for v in default.split()]
        value = targets[name][command]
        check(same(values, value), f"{name} {prop.get('name')}: XML default {default} is {value}")
    missing = sorted(set(targets[name]) - seen)
    check(not missing, f"{name}: every expected property has an XML default (missing {missing})")
check(render.get("--tones") is not None and len(render) >= len(expected),
      "toon-render --help lists the defaults")
finish()
