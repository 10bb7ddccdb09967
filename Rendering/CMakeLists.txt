# Each effect's GLSL is its own file, embedded at build time.
set(toon_shaders
  ToonDiffuse ToonFragmentDec ToonHighlightImpl ToonHighlightPlain ToonMaskEnd ToonMaskFragment ToonMaskVertex
  ToonOutline ToonOutlineDec ToonPattern ToonPatternDec ToonVertexDec ToonVertexImpl)
set(shader_sources)
set(shader_headers)
foreach (shader IN LISTS toon_shaders)
  vtk_encode_string(
    INPUT "${shader}.glsl"
    HEADER_OUTPUT header
    SOURCE_OUTPUT source)
  list(APPEND shader_sources "${source}")
  list(APPEND shader_headers "${header}")
endforeach ()

vtk_module_add_module(ToonHighlights::Rendering
  CLASSES
    vtkToonCompositePolyDataMapper
    vtkToonPolyDataMapper
    vtkToonShading
  SOURCES ${shader_sources}
    vtkToonPatternPass.cxx
    vtkToonVertexAttributes.cxx
  PRIVATE_HEADERS ${shader_headers}
    vtkToonPatternPass.h
    vtkToonVertexAttributes.h)
vtk_module_definitions(ToonHighlights::Rendering
  PRIVATE "TOONHIGHLIGHTS_TEXTURE_DIR=\"${TOONHIGHLIGHTS_TEXTURE_DIR}\"")
