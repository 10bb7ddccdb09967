add_library(ToonHighlightsCore STATIC
  ClusterTracking.cxx
  HighlightClusterSearch.cxx
  HighlightProjector.cxx
  HighlightProjectorCGAL.cxx
  MeshGraph.cxx
  NormalConePatches.cxx
  OffFormat.cxx
  PointGrid.cxx
  PatternSelection.cxx
  ProjectorCoherence.cxx
  ProjectorLabels.cxx
  ReflectionModel.cxx)
add_library(ToonHighlights::Core ALIAS ToonHighlightsCore)
target_include_directories(ToonHighlightsCore PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
set_target_properties(ToonHighlightsCore PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_compile_features(ToonHighlightsCore PUBLIC cxx_std_17)
# CGAL (header-only here), its Eigen support for the OBB, and GLM for the projector matrices.
target_link_libraries(ToonHighlightsCore PRIVATE CGAL::CGAL CGAL::Eigen3_support Eigen3::Eigen)
find_path(TOONHIGHLIGHTS_GLM_INCLUDE_DIR glm/glm.hpp REQUIRED)
target_include_directories(ToonHighlightsCore PRIVATE "${TOONHIGHLIGHTS_GLM_INCLUDE_DIR}")
