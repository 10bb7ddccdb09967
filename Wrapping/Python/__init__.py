"""ToonHighlights: cartoon-style specular highlights for VTK.

Import the classes from here, e.g. ``from toonhighlights import vtkHighlightClusterFilter``.
The VTK it is built against (ParaView 5.11's) must be importable as ``vtkmodules``.
"""

from .ToonHighlightsFilters import *  # noqa: F401,F403
from .ToonHighlightsRendering import *  # noqa: F401,F403
