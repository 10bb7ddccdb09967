// SPDX-License-Identifier: BSD-3-Clause
#include "vtkToonMeshFilter.h"

#include "vtkDemandDrivenPipeline.h"
#include "vtkInformation.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkToonPieces.h"

#include <map>

struct vtkToonMeshFilter::Internals
{
  /// Distributed composite input: the stand-in of each leaf this rank does not hold.
  std::map<unsigned int, vtkSmartPointer<vtkPolyData>> EmptyLeaves;
};

vtkToonMeshFilter::vtkToonMeshFilter()
  : Internal(new Internals)
{
}

vtkToonMeshFilter::~vtkToonMeshFilter()
{
  delete this->Internal;
}

int vtkToonMeshFilter::FillInputPortInformation(int, vtkInformation* info)
{
  vtkToonPieces::FillPolyDataOrCompositeInput(info);
  return 1;
}

int vtkToonMeshFilter::FillOutputPortInformation(int, vtkInformation* info)
{
  vtkToonPieces::FillDataObjectOutput(info);
  return 1;
}

vtkTypeBool vtkToonMeshFilter::ProcessRequest(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  if (request->Has(vtkDemandDrivenPipeline::REQUEST_DATA_OBJECT()))
  {
    return vtkToonPieces::RequestDataObject(inputVector, outputVector);
  }
  return this->Superclass::ProcessRequest(request, inputVector, outputVector);
}

int vtkToonMeshFilter::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  return vtkToonPieces(this->GetPiecesController())
           .Execute(this, inputVector, outputVector, this->Internal->EmptyLeaves,
             [&](vtkPolyData* mesh, vtkPolyData* result, unsigned int leaf, const vtkToonPieces& on)
             { return this->ExecuteMesh(mesh, result, outputVector, leaf, on); })
    ? 1
    : 0;
}

void vtkToonMeshFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
