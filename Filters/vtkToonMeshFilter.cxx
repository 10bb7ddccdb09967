// SPDX-License-Identifier: BSD-3-Clause
#include "vtkToonMeshFilter.h"

#include "vtkDataObject.h"
#include "vtkDemandDrivenPipeline.h"
#include "vtkInformation.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkToonPieces.h"

#include <map>
#include <string>

struct vtkToonMeshFilter::Internals
{
  /// Distributed composite input: the stand-in of each leaf this rank does not hold.
  std::map<unsigned int, vtkSmartPointer<vtkPolyData>> EmptyLeaves;
  bool Defer = false;                        ///< DeferDistributedExecution
  bool Deferred = false;                     ///< an execution was put off since Defer was turned on
  vtkSmartPointer<vtkDataObject> LastOutput; ///< the last execution's output (shallow)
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
  Internals& internal = *this->Internal;
  vtkDataObject* output = vtkDataObject::GetData(outputVector, 0);
  const vtkToonPieces pieces(this->GetPiecesController());
  if (internal.Defer && pieces.Distributed() && output)
  {
    // Put off: the last output (the input before any execution), whose points and cells
    // are this execution's too until the data changes.
    vtkDataObject* last =
      internal.LastOutput ? internal.LastOutput.Get() : vtkDataObject::GetData(inputVector[0], 0);
    if (last && std::string(last->GetClassName()) == output->GetClassName())
    {
      output->ShallowCopy(last);
    }
    internal.Deferred = true;
    return 1;
  }
  const bool done = pieces.Execute(this, inputVector, outputVector, internal.EmptyLeaves,
    [&](vtkPolyData* mesh, vtkPolyData* result, unsigned int leaf, const vtkToonPieces& on)
    { return this->ExecuteMesh(mesh, result, outputVector, leaf, on); });
  internal.LastOutput = nullptr;
  if (done && pieces.Distributed() && output)
  {
    internal.LastOutput.TakeReference(output->NewInstance());
    internal.LastOutput->ShallowCopy(output);
  }
  return done ? 1 : 0;
}

void vtkToonMeshFilter::SetDeferDistributedExecution(bool defer)
{
  Internals& internal = *this->Internal;
  internal.Defer = defer;
  if (!defer && internal.Deferred)
  {
    internal.Deferred = false;
    this->Modified();
  }
}

bool vtkToonMeshFilter::GetDeferDistributedExecution() const
{
  return this->Internal->Defer;
}

void vtkToonMeshFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "DeferDistributedExecution: " << (this->Internal->Defer ? "On" : "Off") << "\n";
}
