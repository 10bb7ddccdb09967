"""pvpython / pvbatch helpers for the Toon Highlights representation.

``from toonhighlights.paraview import settle`` (with the plugin loaded).
"""


def settle(view, limit=300):
    """Renders `view` until no Toon Highlights display in it has a pattern still fading or
    moving (its ToonSettling), at most `limit` frames; returns the frames rendered.

    Patterns fade in and out and follow their highlights over a few frames (Fade Frames,
    Smooth Projectors). The ParaView GUI draws those frames by itself when the view stops;
    a script that changes a property or the lights and then saves a screenshot calls this
    first, so that the picture shows every pattern whole.
    """
    from paraview.simple import Render

    frames = 0
    while frames < limit:
        settling = []
        for display in view.Representations:
            proxy = display.SMProxy
            prop = proxy.GetProperty("ToonSettling")
            if prop is None or not display.Visibility:
                continue
            proxy.UpdatePropertyInformation(prop)
            if prop.GetElement(0) != 0:
                settling.append(proxy)
        if not settling:
            break
        for proxy in settling:
            proxy.InvokeCommand("ToonSettleFrame")
        Render(view)
        frames += 1
    return frames
