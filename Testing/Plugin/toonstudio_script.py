"""Run inside ToonStudio with --script: records what the application opened at start and
saves the render view, then opens TOONSTUDIO_TEST_MESH, for check_toonstudio.py to judge.
The output folder is the TOONSTUDIO_TEST_DIR environment variable."""

import json
import os

from paraview.simple import (GetActiveSource, GetActiveView, GetDisplayProperties,
                             SaveScreenshot, SetActiveSource)

out = os.environ["TOONSTUDIO_TEST_DIR"]
source = GetActiveSource()
view = GetActiveView()
record = {"source": source.GetXMLName() if source else None}
if source and view:
    display = GetDisplayProperties(source, view)
    record["representation"] = display.SMProxy.GetProperty("Representation").GetElement(0)
    record["pattern"] = display.SMProxy.GetProperty("ToonPattern").GetElement(0)
    SaveScreenshot(os.path.join(out, "toonstudio-view.png"), view, ImageResolution=[400, 400])
# Opening a mesh file works as in ParaView (the .off goes to the plugin's reader).
mesh = os.environ.get("TOONSTUDIO_TEST_MESH")
if mesh:
    from paraview.simple import OpenDataFile
    from paraview import servermanager

    reader = OpenDataFile(mesh)
    record["opened"] = reader.GetXMLName() if reader else None
    record["opened_points"] = servermanager.Fetch(reader).GetNumberOfPoints() if reader else 0
    SetActiveSource(source)  # the window's picture shows the default scene's properties
with open(os.path.join(out, "toonstudio-script.json"), "w") as f:
    json.dump(record, f)
# The view turns and stops while patterns fade: ToonStudio draws frames until they settle
# (the plugin's pqToonSettling logs how many; check_toonstudio.py reads the log).
if view:
    from paraview.simple import Render

    view.GetActiveCamera().Azimuth(5.0)
    for _ in range(4):
        view.GetActiveCamera().Azimuth(6.0)
        Render(view)
