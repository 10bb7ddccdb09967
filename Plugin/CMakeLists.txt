# The ParaView plugin: the VTK modules (client-server wrapped by paraview_add_plugin), the
# ParaView-side module (representation, filter proxy class) and the server-manager XML.

# ToonHighlights::ParaView needs ParaView's RemotingViews, so it is scanned and built here,
# apart from the modules that build against plain VTK.
vtk_module_scan(
  MODULE_FILES "${CMAKE_CURRENT_SOURCE_DIR}/Representation/vtk.module"
  REQUEST_MODULES ToonHighlights::ParaView
  PROVIDES_MODULES toon_paraview_modules
  ENABLE_TESTS OFF)
vtk_module_build(
  MODULES ${toon_paraview_modules}
  PACKAGE ToonHighlightsParaView
  ${toon_module_build_arguments})

# The "Toon Highlights" representation type is added to every representation that shows a
# surface; the exposed properties are listed once.
set(toon_exposed_properties
  ToonNumberOfTones ToonToneColors ToonShowHighlights ToonPattern ToonPatternFile
  ToonAutomaticHighlightColor ToonHighlightColor ToonMaskMode ToonPatternScale ToonPatternFit
  ToonPatternSize ToonClipPattern ToonMinimumPatternSize ToonViewFacing
  ToonMinimumClusterSize ToonMaximumPatterns ToonPatternSpacing ToonMinimumClusterArea
  ToonMinimumPatternSupport ToonSupportShift
  ToonMergeDistance ToonNormalSmoothing ToonSplitElongated ToonSplitAspect ToonMaximumSplit
  ToonPatternOffset ToonPatternRotation ToonPatternAxisScale ToonPatternSquash
  ToonLightPatternTransforms ToonTrackPatternTransforms ToonSoftness ToonOutline
  ToonOutlineWidth ToonOutlineColor ToonBrightThreshold ToonSpecularThreshold ToonSearchMode
  ToonSampleFraction ToonFrameCoherence ToonTrackHighlights ToonSmoothProjectors ToonFadeFrames
  ToonUpVectorMode ToonProjectionMode ToonSettling ToonSettleFrame)
set(TOON_EXPOSED "")
foreach (property IN LISTS toon_exposed_properties)
  string(APPEND TOON_EXPOSED "            <Property name=\"${property}\"/>\n")
endforeach ()
file(READ "${CMAKE_CURRENT_SOURCE_DIR}/ToonHighlightsExtension.xml.in" toon_extension)
set(TOON_EXTENSIONS "")
foreach (TOON_BASE IN ITEMS GeometryRepresentation UnstructuredGridRepresentation
    StructuredGridRepresentation UniformGridRepresentation)
  string(CONFIGURE "${toon_extension}" extension @ONLY)
  string(APPEND TOON_EXTENSIONS "${extension}")
endforeach ()
configure_file(ToonHighlights.xml.in "${CMAKE_CURRENT_BINARY_DIR}/ToonHighlights.xml" @ONLY)

# The client behaviour that draws frames until the patterns settle after the view stops
# (pqToonSettling), in ParaView's GUI and ToonStudio; pvpython and pvbatch ignore it.
paraview_plugin_add_auto_start(
  CLASS_NAME pqToonSettling
  INTERFACES toon_ui_interfaces
  SOURCES toon_ui_sources)

paraview_add_plugin(ToonHighlights
  VERSION "${PROJECT_VERSION}"
  UI_INTERFACES ${toon_ui_interfaces}
  SOURCES Client/pqToonSettling.cxx Client/pqToonSettling.h Client/pqToonSettlingQuery.h
    ${toon_ui_sources}
  # The in-app help pages need Qt's xmlpatterns, which Debian ships apart; the
  # properties' tooltips carry the documentation.
  XML_DOCUMENTATION OFF
  MODULES ToonHighlights::Filters ToonHighlights::Rendering ToonHighlights::ParaView
  SERVER_MANAGER_XML "${CMAKE_CURRENT_BINARY_DIR}/ToonHighlights.xml")
# The generated auto-start code includes pqToonSettling.h; the libraries the behaviour uses
# are named (the sanitized build needs their typeinfo at link time).
target_include_directories(ToonHighlights PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/Client")
target_link_libraries(ToonHighlights PRIVATE
  ParaView::pqCore ParaView::RemotingServerManager ParaView::RemotingCore
  ParaView::RemotingClientServerStream)

# Python: `from toonhighlights.ToonHighlightsParaView import vtkToonHighlightsRepresentation`
# in pvpython / pvbatch, e.g. to reach a representation's filters from its client-side object.
vtk_module_wrap_python(
  MODULES ToonHighlights::ParaView ${toon_python_wrap_arguments}
  TARGET ToonHighlights::PythonParaView)
