vtk_module_add_module(ToonHighlights::ParaView
  CLASSES
    vtkPVHighlightClusterFilter
    vtkToonHighlightsRepresentation)
