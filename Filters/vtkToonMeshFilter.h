// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkToonMeshFilter
 * @brief   Base of the toon filters: a vtkPolyData, or composite data of vtkPolyData
 *          leaves, in; the same type out; one mesh at a time, on every rank together.
 *
 * The filters take composite input themselves instead of leaving it to the composite
 * pipeline's loop, which runs a simple filter once per non-null leaf: distributed over MPI
 * ranks, a rank whose leaf is null (ParaView's multiblock readers leave each leaf on one
 * rank) would skip that leaf's collective steps and the other ranks would wait forever.
 * Here every rank runs every leaf (vtkToonPieces::RunOnLeaves): a null leaf is an empty
 * piece, whose output leaf holds no points but the tables every rank gets. A subclass
 * implements ExecuteMesh for one mesh.
 */
#ifndef vtkToonMeshFilter_h
#define vtkToonMeshFilter_h

#include "ToonHighlightsFiltersModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

class vtkMultiProcessController;
class vtkToonPieces;

class TOONHIGHLIGHTSFILTERS_EXPORT vtkToonMeshFilter : public vtkPolyDataAlgorithm
{
public:
  vtkTypeMacro(vtkToonMeshFilter, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Distributed (more than one rank), while on: an execution the pipeline asks for is put
   * off, the output being the last execution's, and the filter marks itself modified when
   * this is turned off again, so it executes at the next update (default off). The steps of
   * the filters are collective, and ParaView pulls the pipeline on the root alone between
   * renders (the view's bounds pass before each render): its representation defers outside
   * its renders, so a changed property or input executes on every rank in the render.
   */
  void SetDeferDistributedExecution(bool defer);
  bool GetDeferDistributedExecution() const;
  ///@}

  vtkToonMeshFilter(const vtkToonMeshFilter&) = delete;
  void operator=(const vtkToonMeshFilter&) = delete;

protected:
  vtkToonMeshFilter();
  ~vtkToonMeshFilter() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int FillOutputPortInformation(int port, vtkInformation* info) override;
  vtkTypeBool ProcessRequest(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  /// The ranks the meshes are distributed over (the subclass's Controller; may be null).
  virtual vtkMultiProcessController* GetPiecesController() = 0;
  /// One mesh (the input, or a leaf of composite input: `leaf` its flat index, else 0) into
  /// `output`, on `pieces`. False when it failed.
  virtual bool ExecuteMesh(vtkPolyData* input, vtkPolyData* output,
    vtkInformationVector* outputVector, unsigned int leaf, const vtkToonPieces& pieces) = 0;

private:
  struct Internals;
  Internals* Internal;
};

#endif
