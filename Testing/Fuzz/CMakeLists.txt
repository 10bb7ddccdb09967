# The libFuzzer target, built on its own with clang (./scripts/test --fuzz does it):
#   cmake -S Testing/Fuzz -B build-fuzz -DCMAKE_CXX_COMPILER=clang++
cmake_minimum_required(VERSION 3.16)
project(ToonHighlightsFuzz LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 17)
if (NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "the fuzz target needs clang (libFuzzer)")
endif ()
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(CGAL REQUIRED)
include(CGAL_Eigen3_support)
set(core "${CMAKE_CURRENT_SOURCE_DIR}/../../Filters/Core")
add_executable(fuzz_mesh FuzzMesh.cxx
  "${core}/HighlightClusterSearch.cxx" "${core}/HighlightProjector.cxx"
  "${core}/HighlightProjectorCGAL.cxx" "${core}/MeshGraph.cxx" "${core}/NormalConePatches.cxx"
  "${core}/OffFormat.cxx" "${core}/ReflectionModel.cxx")
target_include_directories(fuzz_mesh PRIVATE "${core}")
target_compile_options(fuzz_mesh PRIVATE -g -O1 -fsanitize=fuzzer,address,undefined
  -fno-sanitize-recover=undefined)
target_link_options(fuzz_mesh PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_libraries(fuzz_mesh PRIVATE CGAL::CGAL CGAL::Eigen3_support Eigen3::Eigen)

# The VTK layer: vtkHighlightClusterFilter and vtkHighlightProjectorFilter compiled here
# with coverage, against ParaView's VTK (not instrumented).
find_package(MPI REQUIRED COMPONENTS C)
find_package(VTK REQUIRED
  COMPONENTS CommonCore CommonDataModel CommonExecutionModel CommonMath CommonTransforms
    FiltersCore RenderingCore
  PATHS /usr/lib/x86_64-linux-gnu/cmake/paraview-5.11/vtk)
set(filters "${CMAKE_CURRENT_SOURCE_DIR}/../../Filters")
file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/module/ToonHighlightsFiltersModule.h"
  "#define TOONHIGHLIGHTSFILTERS_EXPORT\n")
add_executable(fuzz_vtk_filters FuzzVtkFilters.cxx
  "${filters}/vtkHighlightClusterFilter.cxx" "${filters}/vtkHighlightProjectorFilter.cxx"
  "${core}/HighlightClusterSearch.cxx" "${core}/HighlightProjector.cxx"
  "${core}/HighlightProjectorCGAL.cxx" "${core}/MeshGraph.cxx" "${core}/NormalConePatches.cxx"
  "${core}/ReflectionModel.cxx")
target_include_directories(fuzz_vtk_filters PRIVATE "${filters}" "${core}"
  "${CMAKE_CURRENT_BINARY_DIR}/module")
find_path(TOONHIGHLIGHTS_GLM_INCLUDE_DIR glm/glm.hpp REQUIRED)
target_include_directories(fuzz_vtk_filters PRIVATE "${TOONHIGHLIGHTS_GLM_INCLUDE_DIR}")
target_compile_options(fuzz_vtk_filters PRIVATE -g -O1 -fsanitize=fuzzer,address,undefined
  -fno-sanitize-recover=undefined)
target_link_options(fuzz_vtk_filters PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_libraries(fuzz_vtk_filters PRIVATE CGAL::CGAL CGAL::Eigen3_support Eigen3::Eigen
  VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel VTK::CommonMath
  VTK::CommonTransforms VTK::FiltersCore VTK::RenderingCore)
vtk_module_autoinit(TARGETS fuzz_vtk_filters MODULES VTK::RenderingCore)
