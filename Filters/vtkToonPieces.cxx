// SPDX-License-Identifier: BSD-3-Clause
#include "vtkToonPieces.h"

#include "PieceMerge.h"

#include "vtkAlgorithm.h"
#include "vtkCommunicator.h"
#include "vtkCompositeDataIterator.h"
#include "vtkCompositeDataSet.h"
#include "vtkDataArray.h"
#include "vtkDataObject.h"
#include "vtkDataObjectTreeIterator.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMultiProcessController.h"
#include "vtkNew.h"
#include "vtkObject.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

vtkToonPieces::vtkToonPieces(vtkMultiProcessController* controller)
  : Controller(controller)
{
  if (controller && controller->GetNumberOfProcesses() > 1)
  {
    this->LocalRank = controller->GetLocalProcessId();
    this->Ranks = controller->GetNumberOfProcesses();
  }
}

long long vtkToonPieces::OrderKey(vtkDataArray* globalIds, long long p) const
{
  return globalIds ? static_cast<long long>(globalIds->GetTuple1(p))
                   : static_cast<long long>(toon::RankOrderKey(this->LocalRank, p));
}

bool vtkToonPieces::Any(bool value) const
{
  if (!this->Distributed())
  {
    return value;
  }
  int mine = value ? 1 : 0;
  int any = 0;
  this->Controller->AllReduce(&mine, &any, 1, vtkCommunicator::MAX_OP);
  this->SentBytes += static_cast<long long>(sizeof(mine));
  return any != 0;
}

std::unique_ptr<char[]> vtkToonPieces::GatherBytes(
  const char* bytes, std::size_t length, std::vector<long long>& offsets) const
{
  const auto ranks = static_cast<std::size_t>(this->Ranks);
  const auto mine = static_cast<vtkIdType>(length);
  std::vector<vtkIdType> lengths(ranks, 0);
  this->Controller->AllGather(&mine, lengths.data(), 1);
  std::vector<vtkIdType> starts(ranks, 0);
  offsets.assign(ranks + 1, 0);
  for (std::size_t r = 0; r < ranks; ++r)
  {
    starts[r] = static_cast<vtkIdType>(offsets[r]);
    offsets[r + 1] = offsets[r] + lengths[r];
  }
  // Not zero-filled: every byte is received (and one more, so the pointer is valid).
  std::unique_ptr<char[]> all(new char[static_cast<std::size_t>(offsets[ranks]) + 1]);
  char unused = 0;
  this->Controller->AllGatherV(
    length ? bytes : &unused, all.get(), mine, lengths.data(), starts.data());
  this->SentBytes += static_cast<long long>(sizeof(mine)) + mine;
  return all;
}

void vtkToonPieces::FillPolyDataOrCompositeInput(vtkInformation* info)
{
  info->Remove(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE());
  info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkCompositeDataSet");
}

void vtkToonPieces::FillDataObjectOutput(vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), "vtkDataObject");
}

int vtkToonPieces::RequestDataObject(
  vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkDataObject* input = vtkDataObject::GetData(inputVector[0]);
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkDataObject* output = vtkDataObject::GetData(outInfo);
  if (vtkCompositeDataSet::SafeDownCast(input))
  {
    if (!output || !output->IsA(input->GetClassName()))
    {
      vtkSmartPointer<vtkDataObject> made = vtk::TakeSmartPointer(input->NewInstance());
      outInfo->Set(vtkDataObject::DATA_OBJECT(), made);
    }
  }
  else if (!vtkPolyData::SafeDownCast(output))
  {
    vtkNew<vtkPolyData> made;
    outInfo->Set(vtkDataObject::DATA_OBJECT(), made);
  }
  return 1;
}

bool vtkToonPieces::RunOnLeaves(vtkObject* self, vtkCompositeDataSet* input,
  vtkCompositeDataSet* output, std::map<unsigned int, vtkSmartPointer<vtkPolyData>>& empty,
  const LeafStep& step) const
{
  output->CopyStructure(input);
  vtkSmartPointer<vtkCompositeDataIterator> leaves = vtk::TakeSmartPointer(input->NewIterator());
  leaves->SkipEmptyNodesOff();
  if (auto* tree = vtkDataObjectTreeIterator::SafeDownCast(leaves))
  {
    tree->VisitOnlyLeavesOn();
    tree->TraverseSubTreeOn();
  }
  unsigned int count = 0;
  for (leaves->InitTraversal(); !leaves->IsDoneWithTraversal(); leaves->GoToNextItem())
  {
    ++count;
  }
  // Distributed, every rank must walk the same leaves.
  bool same = true;
  for (const std::vector<unsigned int>& other : this->Gather(std::vector<unsigned int>{ count }))
  {
    same = same && other.front() == count;
  }
  const vtkToonPieces alone(nullptr);
  const vtkToonPieces& pieces = same ? *this : alone;
  if (!same)
  {
    vtkWarningWithObjectMacro(self,
      "the ranks hold composite data of different structures: each rank works on its own "
      "leaves alone (highlights that cross the pieces are not joined)");
  }
  bool ok = true;
  for (leaves->InitTraversal(); !leaves->IsDoneWithTraversal(); leaves->GoToNextItem())
  {
    const unsigned int leaf = leaves->GetCurrentFlatIndex();
    vtkDataObject* object = leaves->GetCurrentDataObject();
    auto* mesh = vtkPolyData::SafeDownCast(object);
    if (object && !mesh)
    {
      vtkErrorWithObjectMacro(
        self, "leaf " << leaf << " is a " << object->GetClassName() << ", not a vtkPolyData");
      ok = false;
    }
    if (mesh)
    {
      vtkNew<vtkPolyData> result;
      ok = step(mesh, result, leaf, pieces) && ok;
      output->SetDataSet(leaves, result);
    }
    else if (pieces.Distributed())
    {
      vtkSmartPointer<vtkPolyData>& stand = empty[leaf];
      if (!stand)
      {
        stand = vtkSmartPointer<vtkPolyData>::New();
        stand->SetPoints(vtkNew<vtkPoints>());
      }
      vtkNew<vtkPolyData> result; // no points, and the tables every rank gets
      ok = step(stand, result, leaf, pieces) && ok;
      output->SetDataSet(leaves, result);
    }
  }
  return ok;
}

bool vtkToonPieces::Execute(vtkObject* self, vtkInformationVector** inputVector,
  vtkInformationVector* outputVector, std::map<unsigned int, vtkSmartPointer<vtkPolyData>>& empty,
  const LeafStep& step) const
{
  vtkDataObject* input = vtkDataObject::GetData(inputVector[0]);
  vtkDataObject* output = vtkDataObject::GetData(outputVector);
  if (auto* composite = vtkCompositeDataSet::SafeDownCast(input))
  {
    auto* leaves = vtkCompositeDataSet::SafeDownCast(output);
    return leaves && this->RunOnLeaves(self, composite, leaves, empty, step);
  }
  auto* mesh = vtkPolyData::SafeDownCast(input);
  auto* result = vtkPolyData::SafeDownCast(output);
  if (!result)
  {
    return false;
  }
  if (!mesh)
  {
    result->Initialize();
    return input == nullptr; // no input: an empty output
  }
  return step(mesh, result, 0, *this);
}
