vtk_module_add_module(ToonHighlights::Filters
  CLASSES
    vtkHighlightClusterFilter
    vtkHighlightProjectorFilter
    vtkToonMeshReader
    vtkToonSphereSource)
vtk_module_link(ToonHighlights::Filters PRIVATE ToonHighlights::Core)
