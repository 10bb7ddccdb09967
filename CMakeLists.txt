cmake_minimum_required(VERSION 3.16)
project(ToonHighlights VERSION 0.1.0 LANGUAGES C CXX)
include(GNUInstallDirs)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif ()

option(TOONHIGHLIGHTS_BUILD_TESTING "Build the tests" ON)
option(TOONHIGHLIGHTS_BUILD_PARAVIEW
  "Build the ParaView plugin and ToonStudio (needs ParaView 5.11's development files)" ON)
option(TOONHIGHLIGHTS_SANITIZE "The build is instrumented with ASan/UBSan (scripts/test --sanitize)" OFF)
# The VTK modules are shared libraries, as the Python wrapping and the plugin need.
set(BUILD_SHARED_LIBS ON)

# ParaView's VTK links MPI; its config expects MPI to be found first.
find_package(MPI REQUIRED COMPONENTS C)
# One VTK for everything: the VTK 9.2 inside ParaView 5.11 (see ../shared/DESIGN.md).
# The code itself uses no ParaView-only API, so a plain VTK >= 9.1 works too.
find_package(VTK 9.1 REQUIRED
  COMPONENTS
    CommonCore CommonDataModel CommonExecutionModel CommonMath CommonTransforms
    FiltersCore FiltersSources FiltersGeneral FiltersModeling
    IOCore IOGeometry IOPLY IOLegacy IOXML
    RenderingCore RenderingOpenGL2 IOImage IOFFMPEG ImagingCore ImagingGeneral glew TestingRendering
    WrappingPythonCore Python
  PATHS /usr/lib/x86_64-linux-gnu/cmake/paraview-5.11/vtk)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(CGAL REQUIRED)
include(CGAL_Eigen3_support)

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/lib")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/lib")

# Plain C++ algorithms (no VTK types), testable with GoogleTest alone.
add_subdirectory(Filters/Core)
# Meshes and pattern textures (the patterns' folder is compiled into the mapper).
add_subdirectory(Data)

# The VTK modules.
vtk_module_find_modules(toon_module_files
  "${CMAKE_CURRENT_SOURCE_DIR}/Filters" "${CMAKE_CURRENT_SOURCE_DIR}/Rendering")
vtk_module_scan(
  MODULE_FILES ${toon_module_files}
  REQUEST_MODULES ToonHighlights::Filters ToonHighlights::Rendering
  PROVIDES_MODULES toon_modules
  ENABLE_TESTS OFF)
# Where module artifacts go (also for the ParaView module in Plugin/).
set(toon_module_build_arguments
  INSTALL_HEADERS OFF
  LIBRARY_DESTINATION lib
  ARCHIVE_DESTINATION lib
  RUNTIME_DESTINATION bin
  CMAKE_DESTINATION lib/cmake/ToonHighlights
  HEADERS_DESTINATION include/ToonHighlights
  LICENSE_DESTINATION share/licenses/ToonHighlights
  HIERARCHY_DESTINATION lib/vtk/hierarchy/ToonHighlights)
vtk_module_build(MODULES ${toon_modules} ${toon_module_build_arguments})

# Python wrapping: `from toonhighlights import vtkHighlightClusterFilter`.
set(TOONHIGHLIGHTS_PYTHON_DIR "lib/python3/dist-packages")
# (Plugin/ wraps the ParaView module into the same package.)
set(toon_python_wrap_arguments
  PYTHON_PACKAGE toonhighlights
  MODULE_DESTINATION "${TOONHIGHLIGHTS_PYTHON_DIR}"
  LIBRARY_DESTINATION lib
  BUILD_STATIC OFF
  INSTALL_HEADERS OFF
  CMAKE_DESTINATION lib/cmake/ToonHighlights)
vtk_module_wrap_python(
  MODULES ${toon_modules} ${toon_python_wrap_arguments} TARGET ToonHighlights::Python)
foreach (module IN ITEMS __init__ paraview)
  configure_file("Wrapping/Python/${module}.py"
    "${CMAKE_BINARY_DIR}/${TOONHIGHLIGHTS_PYTHON_DIR}/toonhighlights/${module}.py" COPYONLY)
endforeach ()

add_subdirectory(Examples)

if (TOONHIGHLIGHTS_BUILD_PARAVIEW)
  find_package(ParaView 5.11)
  if (NOT ParaView_FOUND)
    message(FATAL_ERROR "ToonHighlights: the ParaView plugin needs ParaView 5.11's "
      "development files (Debian: paraview-dev and the packages in scripts/setup.sh), "
      "which were not found. Install them (./scripts/setup.sh does) or configure with "
      "-DTOONHIGHLIGHTS_BUILD_PARAVIEW=OFF for the VTK modules alone.")
  endif ()
  paraview_plugin_scan(
    PLUGIN_FILES "${CMAKE_CURRENT_SOURCE_DIR}/Plugin/paraview.plugin"
    PROVIDES_PLUGINS toon_plugins
    ENABLE_BY_DEFAULT ON
    HIDE_PLUGINS_FROM_CACHE ON)
  paraview_plugin_build(
    PLUGINS ${toon_plugins}
    RUNTIME_DESTINATION bin
    LIBRARY_DESTINATION lib
    LIBRARY_SUBDIRECTORY paraview-plugins
    PLUGINS_FILE_NAME toonhighlights.plugins.xml
    TARGET ToonHighlights::plugins)
  set(TOONHIGHLIGHTS_PLUGIN_DIR "${CMAKE_BINARY_DIR}/lib/paraview-plugins/ToonHighlights")
  add_subdirectory(Plugin/ExpatFix)
  add_subdirectory(Examples/ToonStudio)
endif ()

if (TOONHIGHLIGHTS_BUILD_TESTING)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(Testing)
endif ()
