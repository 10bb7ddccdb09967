// SPDX-License-Identifier: BSD-3-Clause
#include "vtkToonPieces.h"

#include "PieceMerge.h"

#include "vtkCommunicator.h"
#include "vtkDataArray.h"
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
