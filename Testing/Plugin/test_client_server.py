"""The ToonHighlights plugin with a separate pvserver: the client and the server both load
it, the elephant is shown with the "Toon Highlights" representation, rendered locally and
then remotely (on the server, where the representation then follows the camera), and
compared with the builtin session's baseline.

usage: pvpython test_client_server.py PLUGIN MESH BASELINE OUTPUT_DIR
"""

import os
import socket
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from checks import check, finish, image_error, pattern_pixels  # noqa: E402
from test_plugin import SIZE, show_toon  # noqa: E402

from paraview.simple import (Connect, Disconnect, GetActiveCamera,  # noqa: E402
                             GetSettingsProxy, LoadPlugin, OpenDataFile, Render,
                             SaveScreenshot)


def free_port():
    with socket.socket() as s:
        s.bind(("localhost", 0))
        return s.getsockname()[1]


def main():
    plugin, mesh_file, baseline, output_dir = sys.argv[1:5]
    port = free_port()
    log_file = os.path.join(output_dir, "pvserver.log")
    with open(log_file, "w") as log:
        server = subprocess.Popen(["pvserver", f"--server-port={port}",
                                   "--force-offscreen-rendering"],
                                  stdout=log, stderr=subprocess.STDOUT)
    try:
        deadline = time.time() + 60
        while "Accepting connection" not in open(log_file).read():
            if server.poll() is not None or time.time() > deadline:
                check(False, f"pvserver started (see {log_file})")
                sys.exit(1)
            time.sleep(0.1)
        Connect("localhost", port)
        LoadPlugin(plugin, remote=True, ns=globals())
        LoadPlugin(plugin, remote=False, ns=globals())
        reader = OpenDataFile(mesh_file)
        check(reader is not None, "the server opens the .off mesh with the plugin's reader")
        view, _ = show_toon(reader)
        settings = GetSettingsProxy("RenderViewSettings")
        for where, threshold in (("client", 1e9), ("server", 0.0)):
            settings.RemoteRenderThreshold = threshold
            Render(view)
            picture = os.path.join(output_dir, f"client-server-{where}.png")
            SaveScreenshot(picture, view, ImageResolution=[SIZE, SIZE])
            error = image_error(picture, baseline)
            check(error < 10.0, f"rendered on the {where}: matches the builtin baseline "
                  f"(thresholded error {error:.2f})")
        GetActiveCamera().Azimuth(40.0)
        Render(view)
        turned = os.path.join(output_dir, "client-server-turned.png")
        SaveScreenshot(turned, view, ImageResolution=[SIZE, SIZE])
        check(pattern_pixels(turned) > 40, "turned on the server: the pattern highlights are there")
        check(image_error(turned, baseline) > 10.0, "turned on the server: the picture changed")
        Disconnect()
    finally:
        if server.poll() is None:
            server.terminate()
            server.wait(timeout=30)
    finish()


if __name__ == "__main__":
    main()
