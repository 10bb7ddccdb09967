"""The ToonHighlights plugin with a separate pvserver: the client and the server both load
it, the elephant is shown with the "Toon Highlights" representation, rendered locally and
then remotely (on the server, where the representation then follows the camera), and
compared with the builtin session's baseline; rendered on the client, a turned view
settles through the ToonSettling and ToonSettleFrame properties.

usage: pvpython test_client_server.py PLUGIN MESH BASELINE OUTPUT_DIR

The script starts pvserver and runs the client in a second pvpython against it; on a
failure it prints what pvserver printed (a pvserver crash at the first Show was seen once
in CI, never here, and pvserver runs this test clean under valgrind).
"""

import os
import shutil
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from checks import (check, finish, free_port, image_error, pattern_pixels,  # noqa: E402
                    wait_for_server)
from test_plugin import SIZE, show_toon, turn_and_settle  # noqa: E402

from paraview.simple import (Connect, Disconnect, GetActiveCamera,  # noqa: E402
                             GetSettingsProxy, LoadPlugin, OpenDataFile, Render,
                             SaveScreenshot)


CLIENT_PORT = "TOONHIGHLIGHTS_CLIENT_SERVER_PORT"


def main():
    """Starts pvserver, runs the client against it in its own pvpython, judges both."""
    if CLIENT_PORT in os.environ:
        run_client(int(os.environ[CLIENT_PORT]), *sys.argv[1:5])
        finish()
        return
    client = [shutil.which("pvpython"), "--force-offscreen-rendering", os.path.abspath(__file__)]
    log_file = os.path.join(sys.argv[4], "pvserver.log")
    port = free_port()
    with open(log_file, "w") as log:
        server = subprocess.Popen(["pvserver", f"--server-port={port}",
                                   "--force-offscreen-rendering"],
                                  stdout=log, stderr=subprocess.STDOUT)
    status = 1
    if wait_for_server(server, log_file):
        status = subprocess.call(client + sys.argv[1:5], env={**os.environ, CLIENT_PORT: str(port)})
    # pvserver may end by itself once the client disconnects; anything else is a crash.
    died = server.poll() not in (None, 0)
    if server.poll() is None:
        server.terminate()
        server.wait(timeout=30)
    if status == 0 and not died:
        return
    state = f"died under the client ({server.returncode})" if died else "was still running"
    print(f"the client exited with {status}; pvserver {state} and printed, in {log_file}:")
    with open(log_file, errors="replace") as log:
        print("".join(log.readlines()[-80:]), flush=True)
    sys.exit(1)


def run_client(port, plugin, mesh_file, baseline, output_dir):
    """Connects to the server, shows the mesh with the representation, renders on both
    sides."""
    Connect("127.0.0.1", port)
    LoadPlugin(plugin, remote=True, ns=globals())
    LoadPlugin(plugin, remote=False, ns=globals())
    reader = OpenDataFile(mesh_file)
    check(reader is not None, "the server opens the .off mesh with the plugin's reader")
    view, display = show_toon(reader)
    settings = GetSettingsProxy("RenderViewSettings")
    for where, threshold in (("client", 1e9), ("server", 0.0)):
        settings.RemoteRenderThreshold = threshold
        Render(view)
        picture = os.path.join(output_dir, f"client-server-{where}.png")
        SaveScreenshot(picture, view, ImageResolution=[SIZE, SIZE])
        error = image_error(picture, baseline)
        check(error < 0.5, f"rendered on the {where}: matches the builtin baseline "
              f"({error:.2f}% of the pixels differ)")
    # Turned in steps, as a user turns it: a pattern new at the last step is still fading in.
    for _ in range(8):
        GetActiveCamera().Azimuth(5.0)
        Render(view)
    turned = os.path.join(output_dir, "client-server-turned.png")
    SaveScreenshot(turned, view, ImageResolution=[SIZE, SIZE])
    check(pattern_pixels(turned) > 40, "turned on the server: the pattern highlights are there")
    check(image_error(turned, baseline) > 2.0, "turned on the server: the picture changed")
    display.ToonFadeFrames = 12
    # Rendered on the client, its ToonSettling (the client's answer) settles the view.
    settings.RemoteRenderThreshold = 1e9
    Render(view)
    turn_and_settle(view, display, GetActiveCamera(), "rendered on the client")
    display.ToonFadeFrames = 4
    Disconnect()


if __name__ == "__main__":
    main()
