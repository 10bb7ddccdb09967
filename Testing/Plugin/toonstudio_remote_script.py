"""Run inside ToonStudio connected to a pvserver (--url): the view renders on the server
(Remote Render Threshold 0), turns in four renders and stops with patterns fading, for
test_toonstudio_remote.py to judge from the log."""

from paraview.simple import GetActiveView, GetSettingsProxy, Render

GetSettingsProxy("RenderViewSettings").RemoteRenderThreshold = 0.0
view = GetActiveView()
if view:
    view.GetActiveCamera().Azimuth(5.0)
    for _ in range(4):
        view.GetActiveCamera().Azimuth(6.0)
        Render(view)
