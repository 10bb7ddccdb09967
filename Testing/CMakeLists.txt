include(GoogleTest)

# Filters/Core alone: no VTK.
add_executable(TestCore
  Core/TestReflectionModel.cxx
  Core/TestClusterSearch.cxx
  Core/TestOffFormat.cxx
  Core/TestProjector.cxx)
target_link_libraries(TestCore PRIVATE ToonHighlights::Core GTest::gtest_main)
gtest_discover_tests(TestCore DISCOVERY_TIMEOUT 60)

# The VTK filters, against VTK's own filters as oracles and on the real meshes.
add_executable(TestFilters
  Filters/TestClusterFilter.cxx
  Filters/TestClusterOracle.cxx
  Filters/TestRandomizedSearch.cxx
  Filters/TestMeshReader.cxx
  Filters/TestProjectorFilter.cxx
  Filters/FilterTestUtilities.cxx)
target_link_libraries(TestFilters PRIVATE
  ToonHighlights::Filters ToonHighlightsScene GTest::gtest_main
  VTK::FiltersCore VTK::FiltersSources VTK::FiltersGeneral VTK::RenderingCore VTK::IOGeometry VTK::IOPLY VTK::IOLegacy VTK::IOXML
  VTK::CommonTransforms VTK::FiltersModeling)
target_compile_definitions(TestFilters PRIVATE
  "TOONHIGHLIGHTS_MESH_DIR=\"${TOONHIGHLIGHTS_MESH_DIR}\"")
add_dependencies(TestFilters ToonHighlightsMeshes)
vtk_module_autoinit(TARGETS TestFilters MODULES VTK::RenderingCore)
gtest_discover_tests(TestFilters DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)

# The command-line tool.
add_test(NAME CLI COMMAND "${CMAKE_COMMAND}"
  -DTOOL=$<TARGET_FILE:toon-clusters>
  -DMESH_DIR=${TOONHIGHLIGHTS_MESH_DIR}
  -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/cli
  -P "${CMAKE_CURRENT_SOURCE_DIR}/CLI/TestToonClusters.cmake")

# Python: /usr/bin/python3 (ParaView's vtkmodules) and pvpython.
set(python_env
  "PYTHONPATH=${CMAKE_BINARY_DIR}/${TOONHIGHLIGHTS_PYTHON_DIR}"
  "LD_LIBRARY_PATH=${CMAKE_BINARY_DIR}/lib"
  "TOONHIGHLIGHTS_MESH_DIR=${TOONHIGHLIGHTS_MESH_DIR}")
add_test(NAME Python.ClusterPipeline
  COMMAND /usr/bin/python3 "${CMAKE_CURRENT_SOURCE_DIR}/Python/test_cluster_pipeline.py")
find_program(TOONHIGHLIGHTS_PVPYTHON pvpython REQUIRED)
add_test(NAME Python.ClusterPipeline.pvpython
  COMMAND "${TOONHIGHLIGHTS_PVPYTHON}" --force-offscreen-rendering
          "${CMAKE_CURRENT_SOURCE_DIR}/Python/test_cluster_pipeline.py")
add_test(NAME Python.RenderPipeline
  COMMAND /usr/bin/python3 "${CMAKE_CURRENT_SOURCE_DIR}/Python/test_render_pipeline.py")
add_test(NAME Python.RenderPipeline.pvpython
  COMMAND "${TOONHIGHLIGHTS_PVPYTHON}" --force-offscreen-rendering
          "${CMAKE_CURRENT_SOURCE_DIR}/Python/test_render_pipeline.py")
set_tests_properties(Python.ClusterPipeline Python.ClusterPipeline.pvpython
  Python.RenderPipeline Python.RenderPipeline.pvpython
  PROPERTIES ENVIRONMENT "${python_env}")
add_subdirectory(Benchmarks)

# Rendering: regression images and quantitative checks, headless under Xvfb.
find_package(OpenGL REQUIRED)
add_executable(TestRendering Rendering/TestToonRendering.cxx)
target_link_libraries(TestRendering PRIVATE
  ToonHighlights::Filters ToonHighlights::Rendering ToonHighlightsScene GTest::gtest_main
  VTK::RenderingOpenGL2 VTK::TestingRendering VTK::FiltersCore VTK::FiltersSources VTK::IOImage
  VTK::glew OpenGL::GL)
file(MAKE_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/rendering")
target_compile_definitions(TestRendering PRIVATE
  "TOONHIGHLIGHTS_MESH_DIR=\"${TOONHIGHLIGHTS_MESH_DIR}\""
  "TOONHIGHLIGHTS_BASELINE_DIR=\"${CMAKE_CURRENT_SOURCE_DIR}/Baseline\""
  "TOONHIGHLIGHTS_TEST_OUTPUT_DIR=\"${CMAKE_CURRENT_BINARY_DIR}/rendering\"")
add_dependencies(TestRendering ToonHighlightsMeshes ToonHighlightsPatterns)
vtk_module_autoinit(TARGETS TestRendering MODULES VTK::RenderingOpenGL2 VTK::RenderingCore)
gtest_discover_tests(TestRendering DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
