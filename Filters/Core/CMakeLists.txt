add_library(ToonHighlightsCore STATIC
  HighlightClusterSearch.cxx
  OffFormat.cxx
  MeshGraph.cxx
  ReflectionModel.cxx)
add_library(ToonHighlights::Core ALIAS ToonHighlightsCore)
target_include_directories(ToonHighlightsCore PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
set_target_properties(ToonHighlightsCore PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_compile_features(ToonHighlightsCore PUBLIC cxx_std_17)
