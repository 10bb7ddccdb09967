"""The plugin's VTP and VTU readers in pvbatch: files in every XML data mode open and show
with the Toon Highlights representation whatever the system's expat; what ParaView's own
reader does with the same files is printed (it fails on appended data where expat defers
reparsing: Debian 12's libexpat1 from 2.5.0-1+deb12u2 on).

usage: pvbatch test_xml_reader.py PLUGIN OUTPUT_DIR [stock-reads]

With `stock-reads` (run with libToonExpatFix preloaded, Plugin/ExpatFix) ParaView's own
reader must read every file too.
"""

import os
import sys

from paraview.simple import (CreateView, Delete, LoadPlugin, Render, Show,
                             XMLPolyDataReader)
from vtkmodules.vtkFiltersSources import vtkSphereSource
from vtkmodules.vtkCommonDataModel import vtkUnstructuredGrid
from vtkmodules.vtkIOXML import (vtkXMLPolyDataWriter, vtkXMLUnstructuredGridWriter,
                                 vtkXMLWriter)

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from checks import check, finish  # noqa: E402

plugin, out_dir = sys.argv[1:3]
stock_reads = sys.argv[3:] == ["stock-reads"]
LoadPlugin(plugin, remote=False, ns=globals())  # defines the plugin's proxies here
ToonXMLPolyDataReader = globals()["ToonXMLPolyDataReader"]
ToonXMLUnstructuredGridReader = globals()["ToonXMLUnstructuredGridReader"]

sphere = vtkSphereSource()
sphere.SetThetaResolution(40)
sphere.SetPhiResolution(40)
sphere.Update()
surface = sphere.GetOutput()
grid = vtkUnstructuredGrid()
grid.SetPoints(surface.GetPoints())
grid.SetCells(5, surface.GetPolys())  # VTK_TRIANGLE
points = surface.GetNumberOfPoints()

MODES = [("ascii", vtkXMLWriter.Ascii, False, False),
         ("binary", vtkXMLWriter.Binary, False, True),
         ("appended-raw", vtkXMLWriter.Appended, False, False),
         ("appended-base64-zlib", vtkXMLWriter.Appended, True, True)]

view = CreateView("RenderView")
view.ViewSize = [200, 200]
for name, mode, encode, compressed in MODES:
    for extension, writer, data, reader in [
            ("vtp", vtkXMLPolyDataWriter(), surface, ToonXMLPolyDataReader),
            ("vtu", vtkXMLUnstructuredGridWriter(), grid, ToonXMLUnstructuredGridReader)]:
        path = os.path.join(out_dir, f"xml-reader-{name}.{extension}")
        writer.SetInputData(data)
        writer.SetFileName(path)
        writer.SetDataMode(mode)
        writer.SetEncodeAppendedData(encode)
        if compressed:
            writer.SetCompressorTypeToZLib()
        else:
            writer.SetCompressorTypeToNone()
        check(writer.Write() == 1, f"wrote {path}")
        source = reader(FileName=path)
        source.UpdatePipeline()
        read = source.GetDataInformation().GetNumberOfPoints()
        check(read == points, f"{extension} {name}: the plugin's reader gives {read} of "
              f"{points} points")
        display = Show(source, view)
        display.SetRepresentationType("Toon Highlights")
        Render(view)
        check(display.GetRepresentedDataInformation().GetNumberOfPoints() > 0,
              f"{extension} {name}: shown with the Toon Highlights representation")
        Delete(source)
    # What ParaView's own reader makes of the same .vtp (without the expat fix information,
    # not a check: it depends on the machine's expat).
    stock = XMLPolyDataReader(FileName=[os.path.join(out_dir, f"xml-reader-{name}.vtp")])
    stock.UpdatePipeline()
    read = stock.GetDataInformation().GetNumberOfPoints()
    print(f"ParaView's own XMLPolyDataReader, {name}: {read} points")
    if stock_reads:
        check(read == points, f"vtp {name}: with libToonExpatFix ParaView's own reader gives "
              f"{read} of {points} points")
    Delete(stock)
finish()
