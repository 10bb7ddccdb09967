add_library(ToonHighlightsCore STATIC
  ClusterTracking.cxx
  FastShading.cxx
  HighlightClusterSearch.cxx
  HighlightProjector.cxx
  HighlightProjectorCGAL.cxx
  HugePages.cxx
  MeshGraph.cxx
  NormalConePatches.cxx
  OffFormat.cxx
  PatternSelection.cxx
  PieceMerge.cxx
  PointGrid.cxx
  ProjectorCoherence.cxx
  ProjectorLabels.cxx
  ReflectionModel.cxx)
add_library(ToonHighlights::Core ALIAS ToonHighlightsCore)
# The float pass of Eq. (1) vectorizes without errno and without CGAL's -frounding-math (it
# uses no CGAL), and forms no fused multiply-adds, so a point gets the same float result in a
# full block as alone (FastShading.h). Without trapping math the compiler may compute both
# sides of a choice and select (it changes no result: no operation is reordered or fused),
# which is what lets the loop that decides each point vectorize (GCC: "control flow in
# loop" otherwise). MeshGraph.cxx and NormalConePatches.cxx (no CGAL either) the same, for
# their per-point passes (unit normals, patch bounds).
set_source_files_properties(FastShading.cxx MeshGraph.cxx NormalConePatches.cxx PROPERTIES
  COMPILE_OPTIONS "-fno-math-errno;-fno-rounding-math;-fno-trapping-math;-ffp-contract=off")
target_include_directories(ToonHighlightsCore PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
set_target_properties(ToonHighlightsCore PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_compile_features(ToonHighlightsCore PUBLIC cxx_std_17)
# CGAL (header-only here), its Eigen support for the OBB, and GLM for the projector matrices.
target_link_libraries(ToonHighlightsCore PRIVATE CGAL::CGAL CGAL::Eigen3_support Eigen3::Eigen)
find_path(TOONHIGHLIGHTS_GLM_INCLUDE_DIR glm/glm.hpp REQUIRED)
target_include_directories(ToonHighlightsCore PRIVATE "${TOONHIGHLIGHTS_GLM_INCLUDE_DIR}")
