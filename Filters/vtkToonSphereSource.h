// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkToonSphereSource
 * @brief   The built-in default scene: a unit sphere from a subdivided icosahedron.
 *
 * Loop subdivision of an outward-wound icosahedron, every point pushed onto the unit sphere,
 * with exact normals (the points themselves) in "Normals". Unlike vtkSphereSource it has no
 * poles, so highlights look the same in every direction. SubdivisionLevels 4 (the default)
 * gives 2,562 points; each level multiplies the point count by about four. toon-render and
 * ToonStudio show it when no mesh is given.
 */
#ifndef vtkToonSphereSource_h
#define vtkToonSphereSource_h

#include "ToonHighlightsFiltersModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

class TOONHIGHLIGHTSFILTERS_EXPORT vtkToonSphereSource : public vtkPolyDataAlgorithm
{
public:
  static vtkToonSphereSource* New();
  vtkTypeMacro(vtkToonSphereSource, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Loop subdivision levels, 0..9 (default 4; 9 gives 2.6M points).
  vtkSetClampMacro(SubdivisionLevels, int, 0, 9);
  vtkGetMacro(SubdivisionLevels, int);
  ///@}

protected:
  vtkToonSphereSource();
  ~vtkToonSphereSource() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int SubdivisionLevels = 4;

private:
  vtkToonSphereSource(const vtkToonSphereSource&) = delete;
  void operator=(const vtkToonSphereSource&) = delete;
};

#endif
