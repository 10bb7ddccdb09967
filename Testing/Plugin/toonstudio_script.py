"""Run inside ToonStudio with --script: records what the application opened at start and
saves the render view, for check_toonstudio.py to judge. usage: the output folder in the
TOONSTUDIO_TEST_DIR environment variable."""

import json
import os

from paraview.simple import GetActiveSource, GetActiveView, GetDisplayProperties, SaveScreenshot

out = os.environ["TOONSTUDIO_TEST_DIR"]
source = GetActiveSource()
view = GetActiveView()
record = {"source": source.GetXMLName() if source else None}
if source and view:
    display = GetDisplayProperties(source, view)
    record["representation"] = display.SMProxy.GetProperty("Representation").GetElement(0)
    record["pattern"] = display.SMProxy.GetProperty("ToonPattern").GetElement(0)
    SaveScreenshot(os.path.join(out, "toonstudio-view.png"), view, ImageResolution=[400, 400])
with open(os.path.join(out, "toonstudio-script.json"), "w") as f:
    json.dump(record, f)
