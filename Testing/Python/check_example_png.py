"""Checks a PNG written by an example: it exists, has the expected size and shows white
pattern pixels and toon tones. usage: check_example_png.py FILE WIDTH HEIGHT"""

import sys

from vtkmodules.vtkIOImage import vtkPNGReader

path, width, height = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
reader = vtkPNGReader()
if not reader.CanReadFile(path):
    sys.exit("FAILED: %s is not a readable PNG" % path)
reader.SetFileName(path)
reader.Update()
dims = reader.GetOutput().GetDimensions()
if dims[:2] != (width, height):
    sys.exit("FAILED: %s is %dx%d, expected %dx%d" % (path, dims[0], dims[1], width, height))
scalars = reader.GetOutput().GetPointData().GetScalars()
white = sum(1 for i in range(scalars.GetNumberOfTuples())
            if min(scalars.GetTuple(i)[:3]) > 235)
colours = {scalars.GetTuple(i)[:3] for i in range(scalars.GetNumberOfTuples())}
if white < 10:
    sys.exit("FAILED: %s shows no pattern pixels" % path)
if len(colours) < 4:
    sys.exit("FAILED: %s shows no toon tones" % path)
print("ok: %s %dx%d, %d pattern pixels" % (path, width, height, white))
