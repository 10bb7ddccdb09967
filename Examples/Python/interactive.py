"""An interactive ToonHighlights window: trackball camera, 'p' cycles the pattern, 'l' moves
the light, 'q' quits.

usage: interactive.py [MESH] [--frames N [--screenshot FILE.png]]
With --frames N it plays N scripted interactions (orbit steps, pattern and light changes),
optionally saves the last frame, and exits: what the test does. Without a display it says so
and exits with code 1.
"""

import os
import sys

if not os.environ.get("DISPLAY"):
    sys.exit("interactive.py: no display (set DISPLAY, or run under xvfb-run for --frames)")

import vtkmodules.vtkInteractionStyle  # noqa: F401,E402
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401,E402
from vtkmodules.vtkInteractionStyle import vtkInteractorStyleTrackballCamera  # noqa: E402
from vtkmodules.vtkRenderingCore import (vtkActor, vtkLight, vtkRenderWindow,  # noqa: E402
                                         vtkRenderWindowInteractor, vtkRenderer)

from toonhighlights import (vtkHighlightClusterFilter, vtkHighlightProjectorFilter,  # noqa: E402
                            vtkToonMeshReader, vtkToonPolyDataMapper)

def option(name):
    return sys.argv[sys.argv.index(name) + 1] if name in sys.argv else None


frames = int(option("--frames") or 0)
screenshot = option("--screenshot")
args = [a for a in sys.argv[1:] if not a.startswith("--") and a not in (str(frames), screenshot)]
mesh = args[0] if args else os.path.join(
    os.environ.get("TOONHIGHLIGHTS_MESH_DIR", "build/Data/data/meshes"), "cow.off")

reader = vtkToonMeshReader()
reader.SetFileName(mesh)
reader.Update()
if reader.GetErrorMessage():
    sys.exit("interactive.py: " + reader.GetErrorMessage())

PATTERNS = ["star", "sparkle", "cross", "streak", "ring", "dots"]
renderer = vtkRenderer()
renderer.SetBackground(0.16, 0.18, 0.25)
light = vtkLight()
light.SetLightTypeToCameraLight()
light.SetPosition(-1.0, 1.0, 2.0)
renderer.AddLight(light)
actor = vtkActor()                      # its property is the material of Eq. (1)
actor.GetProperty().SetAmbientColor(0.95, 0.45, 0.2)
actor.GetProperty().SetDiffuseColor(0.95, 0.45, 0.2)
actor.GetProperty().SetSpecular(0.5)
actor.GetProperty().SetSpecularPower(15.0)
clusters = vtkHighlightClusterFilter()
clusters.SetInputConnection(reader.GetOutputPort())
clusters.SetRenderer(renderer)          # the highlights follow the trackball and the lights
clusters.SetProp3D(actor)
clusters.SetSpecularThreshold(0.85)
projectors = vtkHighlightProjectorFilter()
projectors.SetInputConnection(clusters.GetOutputPort())
projectors.SetUpVectorModeToMinRectangle()
mapper = vtkToonPolyDataMapper()
mapper.SetInputConnection(projectors.GetOutputPort())
mapper.SetPattern(PATTERNS[0])
actor.SetMapper(mapper)
renderer.AddActor(actor)
renderer.ResetCamera()

window = vtkRenderWindow()
window.SetSize(640, 640)
window.SetWindowName("ToonHighlights")
window.AddRenderer(renderer)
state = {"pattern": 0, "light": 0}
LIGHTS = [(-1.0, 1.0, 2.0), (1.0, 1.0, 2.0), (1.0, -1.0, 2.0), (-1.0, -1.0, 2.0)]


def key(obj, _event):
    k = obj.GetKeySym() if obj else _event
    if k == "p":
        state["pattern"] = (state["pattern"] + 1) % len(PATTERNS)
        mapper.SetPattern(PATTERNS[state["pattern"]])
        print("pattern:", PATTERNS[state["pattern"]])
    elif k == "l":
        state["light"] = (state["light"] + 1) % len(LIGHTS)
        light.SetPosition(*LIGHTS[state["light"]])
        print("light:", LIGHTS[state["light"]])
    window.Render()


if frames:
    window.SetOffScreenRendering(1)
    for frame in range(frames):
        renderer.GetActiveCamera().Azimuth(15.0)
        key(None, "p" if frame % 2 == 0 else "l")
        print("frame %d: %d clusters" % (frame, clusters.GetNumberOfClusters()))
    # Patterns fade and projectors follow their clusters frame by frame: with the view
    # still, new frames of it let them settle before the screenshot (what the timer below
    # does in the interactive window).
    settle = 0
    while projectors.GetSettling() and settle < 300:
        clusters.Modified()
        window.Render()
        settle += 1
    print("settled after %d more frames" % settle)
    if screenshot:
        from vtkmodules.vtkIOImage import vtkPNGWriter
        from vtkmodules.vtkRenderingCore import vtkWindowToImageFilter
        grab = vtkWindowToImageFilter()
        grab.SetInput(window)
        writer = vtkPNGWriter()
        writer.SetInputConnection(grab.GetOutputPort())
        writer.SetFileName(screenshot)
        writer.Write()
    print("ok: %d frames, %d shader builds" % (frames, mapper.GetShaderBuildCount()))
else:
    interactor = vtkRenderWindowInteractor()
    interactor.SetRenderWindow(window)
    interactor.SetInteractorStyle(vtkInteractorStyleTrackballCamera())
    interactor.AddObserver("KeyPressEvent", key)

    def settle(_obj, _event):
        # Fades and smoothing advance by frames: while the view is still and a pattern is
        # still fading or moving, draw another frame of it (else a pale pattern would stay
        # where a drag ended).
        if projectors.GetSettling():
            clusters.Modified()
            window.Render()

    interactor.AddObserver("TimerEvent", settle)
    print("trackball camera; 'p' next pattern, 'l' move the light, 'q' quit")
    window.Render()
    interactor.Initialize()
    interactor.CreateRepeatingTimer(30)
    interactor.Start()
