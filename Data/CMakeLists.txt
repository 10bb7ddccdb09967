# Real meshes made by other people: extracted from Debian's libcgal-demo at build time into
# the build tree (never committed).
set(TOONHIGHLIGHTS_CGAL_DATA "/usr/share/doc/libcgal-dev/data.tar.gz"
  CACHE FILEPATH "CGAL's data archive (Debian package libcgal-demo)")
set(TOONHIGHLIGHTS_MESHES elephant cow bunny00 fandisk knot1 mushroom)
set(TOONHIGHLIGHTS_MESH_DIR "${CMAKE_CURRENT_BINARY_DIR}/data/meshes" CACHE INTERNAL "")

if (NOT EXISTS "${TOONHIGHLIGHTS_CGAL_DATA}")
  message(FATAL_ERROR
    "${TOONHIGHLIGHTS_CGAL_DATA} is missing: install Debian's libcgal-demo "
    "(./scripts/demo and ./scripts/test do it)")
endif ()

set(members)
set(outputs)
foreach (mesh IN LISTS TOONHIGHLIGHTS_MESHES)
  list(APPEND members "data/meshes/${mesh}.off")
  list(APPEND outputs "${TOONHIGHLIGHTS_MESH_DIR}/${mesh}.off")
endforeach ()
add_custom_command(
  OUTPUT ${outputs}
  COMMAND "${CMAKE_COMMAND}" -E tar xzf "${TOONHIGHLIGHTS_CGAL_DATA}" ${members}
  COMMAND "${CMAKE_COMMAND}" -E touch ${outputs}
  WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}"
  DEPENDS "${TOONHIGHLIGHTS_CGAL_DATA}"
  COMMENT "Extracting test meshes from libcgal-demo")
add_custom_target(ToonHighlightsMeshes ALL DEPENDS ${outputs})
add_subdirectory(Textures)
