add_library(ToonHighlightsScene STATIC Common/ToonScene.cxx)
target_include_directories(ToonHighlightsScene PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/Common")
target_link_libraries(ToonHighlightsScene
  PUBLIC ToonHighlights::Filters ToonHighlights::Rendering VTK::CommonCore VTK::CommonDataModel
    VTK::RenderingCore
  PRIVATE VTK::FiltersModeling VTK::FiltersSources VTK::FiltersCore VTK::IOXML VTK::IOImage
    VTK::CommonMath VTK::RenderingOpenGL2)

add_executable(toon-clusters toon-clusters.cxx)
target_link_libraries(toon-clusters PRIVATE ToonHighlightsScene ToonHighlights::Filters)
vtk_module_autoinit(TARGETS toon-clusters MODULES VTK::RenderingCore)

add_executable(toon-render toon-render.cxx)
target_link_libraries(toon-render PRIVATE ToonHighlightsScene ToonHighlights::Filters
  ToonHighlights::Rendering VTK::RenderingOpenGL2 VTK::IOImage VTK::IOFFMPEG VTK::ImagingCore
  VTK::ImagingGeneral VTK::vtksys)
vtk_module_autoinit(TARGETS toon-render MODULES VTK::RenderingCore VTK::RenderingOpenGL2)
