# The libFuzzer target, built on its own with clang (./scripts/test --fuzz does it):
#   cmake -S Testing/Fuzz -B build-fuzz -DCMAKE_CXX_COMPILER=clang++
cmake_minimum_required(VERSION 3.16)
project(ToonHighlightsFuzz LANGUAGES CXX)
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
