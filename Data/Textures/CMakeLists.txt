# The built-in highlight patterns, made by our own generator at build time.
add_executable(toon-generate-patterns GeneratePatterns.cxx)
target_link_libraries(toon-generate-patterns PRIVATE VTK::CommonDataModel VTK::IOImage)
set(TOONHIGHLIGHTS_TEXTURE_DIR "${CMAKE_BINARY_DIR}/Data/Textures" CACHE INTERNAL "")
set(patterns star sparkle cross streak ring dots)
set(pattern_files)
foreach (pattern IN LISTS patterns)
  list(APPEND pattern_files "${TOONHIGHLIGHTS_TEXTURE_DIR}/${pattern}.png")
endforeach ()
add_custom_command(
  OUTPUT ${pattern_files}
  COMMAND "${CMAKE_COMMAND}" -E make_directory "${TOONHIGHLIGHTS_TEXTURE_DIR}"
  COMMAND toon-generate-patterns "${TOONHIGHLIGHTS_TEXTURE_DIR}"
  DEPENDS toon-generate-patterns
  COMMENT "Generating the highlight patterns")
add_custom_target(ToonHighlightsPatterns ALL DEPENDS ${pattern_files})
