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
  Filters/TestExactSearch.cxx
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

add_test(NAME CLI.ToonRender COMMAND "${CMAKE_COMMAND}"
  -DTOOL=$<TARGET_FILE:toon-render>
  -DMESH_DIR=${TOONHIGHLIGHTS_MESH_DIR}
  -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/toon-render
  -P "${CMAKE_CURRENT_SOURCE_DIR}/CLI/TestToonRender.cmake")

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

# The example scripts of Examples/Python, headless, with both interpreters.
set(examples "${CMAKE_SOURCE_DIR}/Examples/Python")
set(check "${CMAKE_CURRENT_SOURCE_DIR}/Python/check_example_png.py")
set(out "${CMAKE_CURRENT_BINARY_DIR}/examples")
file(MAKE_DIRECTORY "${out}")
foreach (interpreter python3 pvpython)
  if (interpreter STREQUAL "python3")
    set(exe /usr/bin/python3)
  else ()
    set(exe "${TOONHIGHLIGHTS_PVPYTHON}")
  endif ()
  add_test(NAME Example.render_mesh.${interpreter} COMMAND sh -c
    "'${exe}' '${examples}/render_mesh.py' '${TOONHIGHLIGHTS_MESH_DIR}/bunny00.off' '${out}/render-${interpreter}.png' && /usr/bin/python3 '${check}' '${out}/render-${interpreter}.png' 600 600")
  add_test(NAME Example.orbit.${interpreter} COMMAND sh -c
    "'${exe}' '${examples}/orbit.py' '${TOONHIGHLIGHTS_MESH_DIR}/elephant.off' 6 '${out}/orbit-${interpreter}' && /usr/bin/python3 '${check}' '${out}/orbit-${interpreter}/frame-0005.png' 320 320")
  add_test(NAME Example.interactive.${interpreter} COMMAND sh -c
    "'${exe}' '${examples}/interactive.py' '${TOONHIGHLIGHTS_MESH_DIR}/cow.off' --frames 4 --screenshot '${out}/interactive-${interpreter}.png' && /usr/bin/python3 '${check}' '${out}/interactive-${interpreter}.png' 640 640")
  set_tests_properties(Example.render_mesh.${interpreter} Example.orbit.${interpreter}
    Example.interactive.${interpreter} PROPERTIES ENVIRONMENT "${python_env}")
endforeach ()
add_test(NAME Example.interactive.no-display COMMAND env -u DISPLAY /usr/bin/python3
  "${examples}/interactive.py")
set_tests_properties(Example.interactive.no-display PROPERTIES
  ENVIRONMENT "${python_env}" PASS_REGULAR_EXPRESSION "interactive.py: no display")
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
