find_package(benchmark REQUIRED)
add_executable(BenchProjectors BenchProjectors.cxx)
target_link_libraries(BenchProjectors PRIVATE
  ToonHighlights::Core benchmark::benchmark CGAL::CGAL CGAL::Eigen3_support)
# A smoke run so the benchmark cannot rot; it asserts nothing about time.
add_test(NAME Benchmarks.ProjectorsSmoke COMMAND BenchProjectors
  --benchmark_filter=/10$|/10/|/24$ --benchmark_min_time=0.001)

add_executable(BenchClusterSearch BenchClusterSearch.cxx)
target_link_libraries(BenchClusterSearch PRIVATE
  ToonHighlights::Filters ToonHighlightsScene benchmark::benchmark
  VTK::FiltersCore VTK::FiltersSources VTK::CommonCore VTK::RenderingCore)
vtk_module_autoinit(TARGETS BenchClusterSearch MODULES VTK::RenderingCore)
add_test(NAME Benchmarks.ClusterSearchSmoke COMMAND BenchClusterSearch
  --benchmark_filter=/10000/ --benchmark_min_time=0.001)
