// SPDX-License-Identifier: BSD-3-Clause
#include "vtkToonPieces.h"

#include "vtkCommunicator.h"
#include "vtkMultiProcessController.h"

vtkToonPieces::vtkToonPieces(vtkMultiProcessController* controller)
  : Controller(controller)
{
  if (controller && controller->GetNumberOfProcesses() > 1)
  {
    this->LocalRank = controller->GetLocalProcessId();
    this->Ranks = controller->GetNumberOfProcesses();
  }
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

std::vector<std::vector<char>> vtkToonPieces::GatherBytes(const std::vector<char>& bytes) const
{
  if (!this->Distributed())
  {
    return { bytes };
  }
  const auto ranks = static_cast<std::size_t>(this->Ranks);
  vtkIdType length = static_cast<vtkIdType>(bytes.size());
  std::vector<vtkIdType> lengths(ranks, 0);
  this->Controller->AllGather(&length, lengths.data(), 1);
  std::vector<vtkIdType> offsets(ranks, 0);
  vtkIdType total = 0;
  for (std::size_t r = 0; r < ranks; ++r)
  {
    offsets[r] = total;
    total += lengths[r];
  }
  std::vector<char> all(static_cast<std::size_t>(total) + 1); // never empty: a valid pointer
  char unused = 0;
  this->Controller->AllGatherV(
    bytes.empty() ? &unused : bytes.data(), all.data(), length, lengths.data(), offsets.data());
  this->SentBytes += static_cast<long long>(sizeof(length)) + length;
  std::vector<std::vector<char>> out(ranks);
  for (std::size_t r = 0; r < ranks; ++r)
  {
    out[r].assign(all.begin() + offsets[r], all.begin() + offsets[r] + lengths[r]);
  }
  return out;
}
