"""ToonStudio connected to a separate pvserver that renders the view: after the view
stops with patterns fading, the plugin's client behaviour asks the server (the client drew
nothing) and draws frames until they settle.

usage: python3 test_toonstudio_remote.py TOONSTUDIO PLUGIN_DIR OUTPUT_DIR

pvserver loads the plugin from PLUGIN_DIR (PV_PLUGIN_PATH); ToonStudio loads its own copy,
opens the default scene on the server and runs toonstudio_remote_script.py."""

import os
import re
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from checks import FAILURES, check, finish, free_port, wait_for_server  # noqa: E402


def main():
    toonstudio, plugin_dir, out = sys.argv[1:4]
    script = os.path.join(os.path.dirname(os.path.abspath(__file__)),
                          "toonstudio_remote_script.py")
    server_log = os.path.join(out, "remote-pvserver.log")
    client_log = os.path.join(out, "remote-toonstudio.log")
    window = os.path.join(out, "remote-window.png")
    for stale in (server_log, client_log, window):
        if os.path.exists(stale):
            os.remove(stale)
    port = free_port()
    with open(server_log, "w") as log:
        server = subprocess.Popen(["pvserver", f"--server-port={port}",
                                   "--force-offscreen-rendering"],
                                  env={**os.environ, "PV_PLUGIN_PATH": plugin_dir},
                                  stdout=log, stderr=subprocess.STDOUT)
    try:
        check(wait_for_server(server, server_log), "pvserver started")
        with open(client_log, "w") as log:
            status = subprocess.call(
                [toonstudio, f"--url=cs://127.0.0.1:{port}", f"--script={script}"],
                env={**os.environ, "PARAVIEW_LOG_RENDERING_VERBOSITY": "INFO",
                     "TOONSTUDIO_WINDOW_SCREENSHOT": window},
                stdout=log, stderr=subprocess.STDOUT, timeout=240)
        check(status == 0, f"ToonStudio exited with {status}")
    finally:
        if server.poll() is None:
            server.terminate()
            server.wait(timeout=30)
    log = open(client_log, errors="replace").read() if os.path.exists(client_log) else ""
    check("use_distributed_rendering=1" in log, "the view rendered on the server")
    settled = [int(n) for n in re.findall(r"Toon Highlights: patterns settled after (\d+) frames",
                                           log)]
    check(len(settled) > 0 and settled[-1] > 0 and "still moving after" not in log,
          f"after the view stopped, frames were drawn until the server's patterns settled "
          f"({settled})")
    check(os.path.exists(window), "ToonStudio saved its window")
    if FAILURES:
        print("".join(log.splitlines(True)[-60:]))
    finish()


if __name__ == "__main__":
    main()
