"""The README's gallery: one contact sheet per control on one real mesh (knot1 of
libcgal-demo), each panel one value of the control, rendered by toon-render.

usage: gallery.py TOON_RENDER MESH_DIR OUT_DIR
Writes OUT_DIR/<control>.png (panels left to right in the order of CONTROLS) and prints the
command line of each panel. Runs with /usr/bin/python3 after `source scripts/env.sh`, under
Xvfb (./scripts/bench --gallery).
"""

import os
import subprocess
import sys
import tempfile

from vtkmodules.vtkImagingCore import vtkImageConstantPad
from vtkmodules.vtkIOImage import vtkPNGReader, vtkPNGWriter
from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter
from vtkmodules.vtkFiltersCore import vtkImageAppend

from legibility import jittered

SIZE = "260x260"
VIEW = ["--camera", "20,15,1.3"]
# (sheet, mesh, [(caption, extra options)]): the first panel of each is the defaults.
CONTROLS = [
    ("fit", "knot1", [("defaults (contain)", []), ("cover, --min-support 0", ["--fit", "cover", "--min-support", "0"]),
                      ("cover, clipped (the paper)", ["--fit", "cover", "--clip-pattern",
                                                      "--min-pattern-size", "0"]),
                      ("screen 32 px", ["--fit", "screen", "--pattern-size", "32"])]),
    ("split", "knot1", [("defaults (no split)", []), ("--split 2,2", ["--split", "2,2"]),
                        ("--split 4,2", ["--split", "4,2"]),
                        ("--split 8,1.5", ["--split", "8,1.5"])]),
    ("abstraction", "knot1-noisy", [
        ("noisy, defaults", []), ("--min-cluster 4", ["--min-cluster", "4"]),
        ("--smooth-normals 3", ["--smooth-normals", "3"]),
        ("--smooth-normals 3 --max-patterns 3", ["--smooth-normals", "3", "--max-patterns", "3"])]),
    ("support", "knot1", [("defaults (--min-support 0.9)", []),
                          ("--min-support 0.6", ["--min-support", "0.6"]),
                          ("--min-support 0.3", ["--min-support", "0.3"]),
                          ("--min-support 0", ["--min-support", "0"])]),
    ("facing", "knot1", [("--view-facing 0", ["--view-facing", "0"]),
                         ("--view-facing 0.5", ["--view-facing", "0.5"]),
                         ("defaults (--view-facing 1)", []),
                         ("--view-facing 0 --min-support 0", ["--view-facing", "0", "--min-support", "0"])]),
    ("size", "knot1", [("defaults (--min-pattern-size 24)", []),
                       ("--min-pattern-size 0", ["--min-pattern-size", "0"]),
                       ("--min-pattern-size 40", ["--min-pattern-size", "40"]),
                       ("--fit world --pattern-size 0.1", ["--fit", "world", "--pattern-size", "0.1"])]),
    ("selection", "knot1-noisy", [("noisy, defaults", []),
                                  ("--pattern-spacing 0", ["--pattern-spacing", "0"]),
                                  ("--min-cluster-area 60", ["--min-cluster-area", "60"]),
                                  ("--merge 0.15", ["--merge", "0.15"])]),
    ("rotate", "knot1", [("defaults", []), ("--pattern-rotate 18", ["--pattern-rotate", "18"]),
                         ("--pattern-rotate 36", ["--pattern-rotate", "36"]),
                         ("--pattern-rotate 90", ["--pattern-rotate", "90"])]),
    ("scale", "knot1", [("defaults", []), ("--pattern-scale 0.6", ["--pattern-scale", "0.6"]),
                        ("--pattern-scale 1.5,0.7", ["--pattern-scale", "1.5,0.7"]),
                        ("--pattern-squash 0.5", ["--pattern-squash", "0.5"])]),
    ("offset", "knot1", [("defaults", []), ("--pattern-offset 0.5,0", ["--pattern-offset", "0.5,0"]),
                         ("--pattern-offset 0,0.5", ["--pattern-offset", "0,0.5"]),
                         ("--pattern-offset -0.5,-0.5", ["--pattern-offset", "-0.5,-0.5"])]),
    ("softness", "knot1", [("defaults (0)", []), ("--softness 0.3", ["--softness", "0.3"]),
                           ("--softness 0.6", ["--softness", "0.6"]),
                           ("--softness 1", ["--softness", "1"])]),
]


def noisy(path, out, sigma=0.15, seed=1):
    """The mesh with its normals jittered by N(0, sigma) per component (a noisy scan), as
    the legibility benchmark makes it, written to `out`."""
    writer = vtkXMLPolyDataWriter()
    writer.SetInputData(jittered(path, sigma, seed))
    writer.SetFileName(out)
    writer.Write()


def main():
    tool, mesh_dir, out_dir = sys.argv[1:4]
    os.makedirs(out_dir, exist_ok=True)
    work = tempfile.mkdtemp()
    noisy(os.path.join(mesh_dir, "knot1.off"), os.path.join(work, "knot1-noisy.vtp"))
    for sheet, mesh, panels in CONTROLS:
        path = (os.path.join(work, mesh + ".vtp") if mesh.endswith("-noisy")
                else os.path.join(mesh_dir, mesh + ".off"))
        append = vtkImageAppend()
        append.SetAppendAxis(0)
        for i, (caption, options) in enumerate(panels):
            png = os.path.join(work, f"{sheet}-{i}.png")
            command = [tool, path, "--size", SIZE, *VIEW, *options, "--out", png]
            subprocess.run(command, check=True, stdout=subprocess.DEVNULL)
            print(f"{sheet}: {caption}: toon-render {mesh} {' '.join(VIEW + options)}")
            reader = vtkPNGReader()
            reader.SetFileName(png)
            reader.Update()
            pad = vtkImageConstantPad()  # a 4-pixel gap between panels
            pad.SetInputConnection(reader.GetOutputPort())
            extent = reader.GetOutput().GetExtent()
            pad.SetOutputWholeExtent(extent[0], extent[1] + (4 if i + 1 < len(panels) else 0),
                                     extent[2], extent[3], extent[4], extent[5])
            pad.SetConstant(255)
            pad.Update()
            append.AddInputData(pad.GetOutput())
        writer = vtkPNGWriter()
        writer.SetInputConnection(append.GetOutputPort())
        writer.SetFileName(os.path.join(out_dir, sheet + ".png"))
        writer.Write()


if __name__ == "__main__":
    main()
