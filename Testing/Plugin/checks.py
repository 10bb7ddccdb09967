"""What the ParaView-side test scripts share: named checks that are all reported before
the script fails, and PNG pixels as numpy arrays (no ParaView import: the ToonStudio
checker runs in /usr/bin/python3)."""

import socket
import sys
import time

import numpy as np
from vtkmodules.numpy_interface import dataset_adapter as dsa
from vtkmodules.vtkIOImage import vtkPNGReader

FAILURES = []


def check(condition, message):
    print(("ok   " if condition else "FAIL ") + message)
    if not condition:
        FAILURES.append(message)


def finish():
    """Exits 1 when a check failed."""
    if FAILURES:
        print(f"{len(FAILURES)} check(s) failed")
        sys.exit(1)
    print("all checks passed")


def read_png(path):
    reader = vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    return reader.GetOutput()


def pixels(path):
    """RGB as an array of rows, top row first (VTK images start at the bottom row)."""
    image = read_png(path)
    width, height, _ = image.GetDimensions()
    rgb = np.asarray(dsa.WrapDataObject(image).PointData[0])[:, :3].astype(int)
    return rgb.reshape(height, width, 3)[::-1]


def pattern_pixels(path):
    """Near-white pixels: the pattern highlights."""
    return int(np.count_nonzero(np.all(pixels(path) > 230, axis=-1)))


def image_error(picture, baseline):
    """Percent of the pixels that differ by more than 32 in a channel.

    Not vtkTesting's thresholded error: VTK 9.2's vtkImageDifference ignores colour
    differences below 105 and passes a red picture against a blue one.
    """
    a = pixels(picture)
    b = pixels(baseline)
    if a.shape != b.shape:
        return 100.0
    return 100.0 * float(np.count_nonzero(np.abs(a - b).max(axis=-1) > 32)) / (a.shape[0] * a.shape[1])


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def wait_for_server(server, log_file):
    """Whether pvserver, started with its output to `log_file`, accepts a connection."""
    deadline = time.time() + 60
    while "Accepting connection" not in open(log_file).read():
        if server.poll() is not None or time.time() > deadline:
            print(f"pvserver did not start (see {log_file})")
            return False
        time.sleep(0.1)
    return True
