vtk_module_add_module(ToonHighlights::Filters
  CLASSES
    vtkHighlightClusterFilter
    vtkHighlightProjectorFilter
    vtkToonArrayChanges
    vtkToonMeshFilter
    vtkToonMeshReader
    vtkToonSphereSource
    vtkToonXMLPolyDataReader
    vtkToonXMLUnstructuredGridReader
  PRIVATE_CLASSES
    vtkToonXMLDataParser
  SOURCES
    vtkToonPieces.cxx
    vtkToonPolygons.cxx
  PRIVATE_HEADERS
    vtkToonPieces.h
    vtkToonPolygons.h)
vtk_module_link(ToonHighlights::Filters PRIVATE ToonHighlights::Core)
vtk_module_link(ToonHighlights::Filters PRIVATE ${CMAKE_DL_LIBS})
