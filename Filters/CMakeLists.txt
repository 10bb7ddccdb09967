vtk_module_add_module(ToonHighlights::Filters
  CLASSES
    vtkHighlightClusterFilter
    vtkToonMeshReader)
vtk_module_link(ToonHighlights::Filters PRIVATE ToonHighlights::Core)
