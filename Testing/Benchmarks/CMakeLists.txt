find_package(benchmark REQUIRED)

# What the benchmarks share: meshes, scene, accuracy measures.
add_library(ToonHighlightsBench STATIC BenchCommon.cxx)
target_include_directories(ToonHighlightsBench PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(ToonHighlightsBench PUBLIC
  ToonHighlights::Filters ToonHighlights::Core ToonHighlightsScene VTK::FiltersCore VTK::FiltersSources
  VTK::FiltersModeling VTK::FiltersGeneral VTK::CommonCore VTK::RenderingCore benchmark::benchmark)
target_compile_definitions(ToonHighlightsBench PRIVATE
  "TOONHIGHLIGHTS_MESH_DIR=\"${TOONHIGHLIGHTS_MESH_DIR}\"")
add_dependencies(ToonHighlightsBench ToonHighlightsMeshes)

# Smoke runs (--smoke: tiny meshes, minimal time) keep every benchmark from rotting; they
# assert nothing about time, only (--check) the accuracy claims the report makes.
add_executable(BenchProjectors BenchProjectors.cxx)
target_link_libraries(BenchProjectors PRIVATE
  ToonHighlights::Core benchmark::benchmark CGAL::CGAL CGAL::Eigen3_support VTK::FiltersGeneral
  VTK::CommonCore)
add_test(NAME Benchmarks.ProjectorsSmoke COMMAND BenchProjectors
  --benchmark_filter=/10$|/10/|/24$ --benchmark_min_time=0.001)

add_executable(BenchClusterSearch BenchClusterSearch.cxx)
target_link_libraries(BenchClusterSearch PRIVATE ToonHighlightsBench benchmark::benchmark)
target_include_directories(BenchClusterSearch PRIVATE "${PROJECT_SOURCE_DIR}/Filters")
vtk_module_autoinit(TARGETS BenchClusterSearch MODULES VTK::RenderingCore)
add_test(NAME Benchmarks.ClusterSearchSmoke COMMAND BenchClusterSearch --smoke
  --benchmark_min_time=0.001)

add_executable(BenchAccuracy BenchAccuracy.cxx)
target_link_libraries(BenchAccuracy PRIVATE ToonHighlightsBench benchmark::benchmark)
vtk_module_autoinit(TARGETS BenchAccuracy MODULES VTK::RenderingCore)
add_test(NAME Benchmarks.AccuracySmoke COMMAND BenchAccuracy --smoke --check)

# Needs an X display (ctest runs under xvfb-run in scripts/test and scripts/bench).
add_executable(BenchRender BenchRender.cxx)
target_link_libraries(BenchRender PRIVATE ToonHighlightsBench ToonHighlights::Rendering
  benchmark::benchmark VTK::RenderingOpenGL2)
add_dependencies(BenchRender ToonHighlightsPatterns)
vtk_module_autoinit(TARGETS BenchRender MODULES VTK::RenderingOpenGL2 VTK::RenderingCore)
add_test(NAME Benchmarks.RenderSmoke COMMAND BenchRender --smoke --check)
set_tests_properties(Benchmarks.RenderSmoke PROPERTIES ENVIRONMENT "${rendering_env}")

# The report generator (scripts/bench_report.py) on the smoke runs' JSON.
add_test(NAME Benchmarks.ReportSmoke COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/test_report.sh"
  "$<TARGET_FILE_DIR:BenchClusterSearch>" "${PROJECT_SOURCE_DIR}/scripts/bench_report.py"
  "${CMAKE_CURRENT_BINARY_DIR}/report-smoke")
set_tests_properties(Benchmarks.ReportSmoke PROPERTIES ENVIRONMENT "${rendering_env}")

# Highlights in motion: tracking and temporal coherence against the construction alone.
# Renders (the flicker measure): needs an X display.
add_executable(BenchTemporal BenchTemporal.cxx)
target_link_libraries(BenchTemporal PRIVATE ToonHighlightsBench ToonHighlights::Rendering
  benchmark::benchmark VTK::RenderingOpenGL2)
add_dependencies(BenchTemporal ToonHighlightsPatterns)
vtk_module_autoinit(TARGETS BenchTemporal MODULES VTK::RenderingOpenGL2 VTK::RenderingCore)
add_test(NAME Benchmarks.TemporalSmoke COMMAND BenchTemporal --smoke --benchmark_min_time=0.001)
set_tests_properties(Benchmarks.TemporalSmoke PROPERTIES ENVIRONMENT "${rendering_env}")

# Time steps (new points over the same cells) against camera moves.
add_executable(BenchTimeSteps BenchTimeSteps.cxx)
target_link_libraries(BenchTimeSteps PRIVATE ToonHighlightsBench benchmark::benchmark)
vtk_module_autoinit(TARGETS BenchTimeSteps MODULES VTK::RenderingCore)
add_test(NAME Benchmarks.TimeStepsSmoke COMMAND BenchTimeSteps --smoke --benchmark_min_time=0.001)

# Set-up on a new mesh against its size, next to VTK's own builders.
add_executable(BenchSetUp BenchSetUp.cxx)
target_include_directories(BenchSetUp PRIVATE "${PROJECT_SOURCE_DIR}/Filters")
target_link_libraries(BenchSetUp PRIVATE ToonHighlightsBench benchmark::benchmark
  VTK::FiltersCore VTK::CommonDataModel)
vtk_module_autoinit(TARGETS BenchSetUp MODULES VTK::RenderingCore)
add_test(NAME Benchmarks.SetUpSmoke COMMAND BenchSetUp --smoke --benchmark_min_time=0.001)
