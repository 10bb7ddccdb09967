# The libFuzzer targets, built on their own with clang (./scripts/test --fuzz does it):
#   cmake -S Testing/Fuzz -B build-fuzz -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang
# fuzz_mesh: OFF bytes -> the C++ core; fuzz_vtk_filters: bytes -> both VTK filters.
cmake_minimum_required(VERSION 3.16)
project(ToonHighlightsFuzz LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 17)
if (NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "the fuzz targets need clang (libFuzzer)")
endif ()
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(CGAL REQUIRED)
include(CGAL_Eigen3_support)
set(core "${CMAKE_CURRENT_SOURCE_DIR}/../../Filters/Core")

# Every source of the core (a list kept here would miss the next new file: the fuzz build
# then fails to link only in ./scripts/test's last step).
file(GLOB core_sources CONFIGURE_DEPENDS "${core}/*.cxx")

# A target of the fuzz sources plus the core's, compiled with coverage and the sanitizers.
function(toon_add_fuzz_target name)
  add_executable(${name} ${ARGN} ${core_sources})
  target_include_directories(${name} PRIVATE "${core}")
  target_compile_options(${name} PRIVATE -g -O1 -fsanitize=fuzzer,address,undefined
    -fno-sanitize-recover=undefined)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(${name} PRIVATE CGAL::CGAL CGAL::Eigen3_support Eigen3::Eigen)
endfunction()

toon_add_fuzz_target(fuzz_mesh FuzzMesh.cxx)

# The VTK layer: vtkHighlightClusterFilter and vtkHighlightProjectorFilter compiled here
# with coverage, against ParaView's VTK (not instrumented).
find_package(MPI REQUIRED COMPONENTS C)
find_package(VTK REQUIRED
  COMPONENTS CommonCore CommonDataModel CommonExecutionModel CommonMath CommonTransforms
    FiltersCore ParallelCore RenderingCore
  PATHS /usr/lib/x86_64-linux-gnu/cmake/paraview-5.11/vtk)
set(filters "${CMAKE_CURRENT_SOURCE_DIR}/../../Filters")
file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/module/ToonHighlightsFiltersModule.h"
  "#define TOONHIGHLIGHTSFILTERS_EXPORT\n")
toon_add_fuzz_target(fuzz_vtk_filters FuzzVtkFilters.cxx
  "${filters}/vtkHighlightClusterFilter.cxx" "${filters}/vtkHighlightProjectorFilter.cxx"
  "${filters}/vtkToonPolygons.cxx" "${filters}/vtkToonArrayChanges.cxx"
  "${filters}/vtkToonPieces.cxx" "${filters}/vtkToonMeshFilter.cxx")
target_include_directories(fuzz_vtk_filters PRIVATE "${filters}"
  "${CMAKE_CURRENT_BINARY_DIR}/module")
target_link_libraries(fuzz_vtk_filters PRIVATE
  VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel VTK::CommonMath
  VTK::CommonTransforms VTK::FiltersCore VTK::ParallelCore VTK::RenderingCore)
vtk_module_autoinit(TARGETS fuzz_vtk_filters MODULES VTK::RenderingCore)
