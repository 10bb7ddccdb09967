"""Judges a ToonStudio start: what its --script recorded, its render view and the whole
window's screenshot; or (--mesh) a start with a mesh on the command line: its log and the
window's screenshot. usage: check_toonstudio.py OUTPUT_DIR | --mesh LOG WINDOW_PNG"""

import json
import os
import re
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from checks import check, finish, pixels  # noqa: E402


def toon_highlights(rgb, label):
    """The orange toon sphere, in at least two flat tones, with a white pattern inside it."""
    r, g, b = rgb[..., 0], rgb[..., 1], rgb[..., 2]
    orange = (r > 80) & (r > g + 40) & (g > b + 10)
    check(orange.sum() > 2000, f"{label}: the toon-shaded sphere is there ({orange.sum()} px)")
    if not orange.any():
        return
    rows, cols = np.nonzero(orange)
    box = rgb[rows.min():rows.max() + 1, cols.min():cols.max() + 1]
    white = np.all(box > 230, axis=-1)
    check(white.sum() > 100, f"{label}: a white pattern highlight on the sphere ({white.sum()} px)")
    # Flat tones: a few colours cover nearly all of the sphere (smooth shading would not).
    _, counts = np.unique(rgb[orange] // 8, axis=0, return_counts=True)
    counts = np.sort(counts)[::-1]
    share = counts[:3].sum() / counts.sum()
    check(len(counts) >= 2 and counts[1] > 0.05 * counts.sum() and share > 0.85,
          f"{label}: flat toon tones (the 3 commonest colours cover {share:.0%})")


def check_mesh_start(log_file, window_file):
    """`toonstudio elephant.off`: applied at once, shown with Toon Highlights and its
    patterns, in ParaView's default white (so the patterns read by their keyline)."""
    log = open(log_file).read() if os.path.exists(log_file) else ""
    check("showing elephant.off with Toon Highlights" in log,
          "the mesh on the command line is shown with Toon Highlights")
    check("toonstudio: elephant.off applied" in log, "and applied at once (no pending Apply)")
    check(os.path.exists(window_file), "ToonStudio saved its window")
    if not os.path.exists(window_file):
        return
    window = pixels(window_file)
    height, width, _ = window.shape
    view = window[height // 5:, width // 3:]
    colours, counts = np.unique(view.reshape(-1, 3), axis=0, return_counts=True)
    background = colours[np.argmax(counts)]  # the view's background is its commonest colour
    mesh = np.any(np.abs(view - background) > 12, axis=-1)
    check(mesh.sum() > 20000, f"the elephant fills the view ({mesh.sum()} px)")
    rows, cols = np.nonzero(mesh)
    box = view[rows.min():rows.max() + 1, cols.min():cols.max() + 1]
    light = np.all(box > 150, axis=-1)
    keyline = np.all(box < 70, axis=-1)
    check(light.sum() > 5000, f"light toon tones of the white solid colour ({light.sum()} px)")
    check(keyline.sum() > 30, f"the patterns' dark keyline on the light tones ({keyline.sum()} px)")


def main():
    if sys.argv[1] == "--mesh":
        check_mesh_start(sys.argv[2], sys.argv[3])
        finish()
        return
    out = sys.argv[1]
    record_file = os.path.join(out, "toonstudio-script.json")
    check(os.path.exists(record_file), "ToonStudio ran the --script")
    record = json.load(open(record_file)) if os.path.exists(record_file) else {}
    check(record.get("source") == "ToonSphere",
          f"the default scene (Toon Sphere) is the active source: {record.get('source')}")
    check(record.get("representation") == "Toon Highlights",
          f"it is shown with the Toon Highlights representation: {record.get('representation')}")
    check(record.get("pattern") == 1, f"with the star pattern (1): {record.get('pattern')}")
    check(record.get("opened") == "ToonOFFReader" and record.get("opened_points", 0) > 1000,
          f"a mesh file opens: {record.get('opened')}, {record.get('opened_points')} points")
    # The script turned the view and stopped with patterns fading: the plugin's client
    # behaviour drew frames until they settled (its own count), before the window was saved.
    log_file = os.path.join(out, "script-log.txt")
    log = open(log_file).read() if os.path.exists(log_file) else ""
    settled = [int(n) for n in re.findall(r"Toon Highlights: patterns settled after (\d+) frames",
                                           log)]
    check(len(settled) > 0 and settled[-1] > 0 and "still moving after" not in log,
          f"after the view stopped, frames were drawn until the patterns settled ({settled})")
    view = os.path.join(out, "toonstudio-view.png")
    if os.path.exists(view):
        toon_highlights(pixels(view), "render view")
    else:
        check(False, "the render view was saved")
    window_file = os.path.join(out, "toonstudio-window.png")
    check(os.path.exists(window_file), "ToonStudio saved its window")
    if os.path.exists(window_file):
        window = pixels(window_file)
        height, width, _ = window.shape
        check(width >= 1000 and height >= 700, f"the window is {width}x{height}")
        # The render view: right of the panels, below the menus and toolbars.
        toon_highlights(window[height // 5 :, width // 3 :], "window's render view")
        # The left third is ParaView's panels (light widgets), not the view.
        left = window[:, : width // 4]
        light = np.all(left > 200, axis=-1).mean()
        check(light > 0.4, f"the panels are on the left ({light:.0%} light pixels)")
    finish()


if __name__ == "__main__":
    main()
