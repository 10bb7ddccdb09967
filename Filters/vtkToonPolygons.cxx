// SPDX-License-Identifier: BSD-3-Clause
#include "vtkToonPolygons.h"

#include "vtkCellArray.h"
#include "vtkDataSetAttributes.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkUnsignedCharArray.h"
#include "vtkWeakPointer.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <mutex>
#include <vector>

namespace
{
/// Calls `visit(cellSize, ids)` for every cell of `cells`, in order, from its raw arrays
/// (32- or 64-bit): the cell iterator copies each cell, this reads in place.
template <typename Visitor>
void ForEachCell(vtkCellArray* cells, Visitor&& visit)
{
  auto walk = [&](auto* offsets, auto* connectivity)
  {
    const auto* o = offsets->GetPointer(0);
    const auto* c = connectivity->GetPointer(0);
    const vtkIdType count = offsets->GetNumberOfValues() - 1;
    for (vtkIdType cell = 0; cell < count; ++cell)
    {
      visit(o[cell + 1] - o[cell], c + o[cell]);
    }
  };
  if (cells->IsStorage64Bit())
  {
    walk(cells->GetOffsetsArray64(), cells->GetConnectivityArray64());
  }
  else
  {
    walk(cells->GetOffsetsArray32(), cells->GetConnectivityArray32());
  }
}

/// Folds 64-bit words into a hash: splitmix64's multiply-xorshift mixing for single words;
/// the arrays' bulk two words per 64 x 64 -> 128-bit multiplication (wyhash's folded
/// multiply), in four interleaved lanes so that neighbouring multiplications overlap.
struct WordHash
{
  std::uint64_t State = 0x9e3779b97f4a7c15ULL;

  static std::uint64_t Mix(std::uint64_t state, std::uint64_t word)
  {
    std::uint64_t z = (state ^ word) * 0xbf58476d1ce4e5b9ULL;
    z ^= z >> 31;
    return z * 0x94d049bb133111ebULL + 0x9e3779b97f4a7c15ULL;
  }

  /// The two halves of a * b (128 bits) folded by exclusive or.
  static std::uint64_t FoldedProduct(std::uint64_t a, std::uint64_t b)
  {
    const unsigned __int128 product = static_cast<unsigned __int128>(a) * b;
    return static_cast<std::uint64_t>(product) ^ static_cast<std::uint64_t>(product >> 64U);
  }

  void Add(std::uint64_t word) { this->State = Mix(this->State, word); }

  /// The hash of values [begin, end) from `seed`, in four lanes of two words a step.
  template <typename Value>
  static std::uint64_t Chunk(
    const Value* values, vtkIdType begin, vtkIdType end, std::uint64_t seed)
  {
    constexpr std::uint64_t First = 0xa0761d6478bd642fULL; // wyhash's secrets
    constexpr std::uint64_t Second = 0xe7037ed1a0b428dbULL;
    std::uint64_t lanes[4] = { seed, seed + 1, seed + 2, seed + 3 };
    vtkIdType k = begin;
    for (; k + 8 <= end; k += 8)
    {
      for (vtkIdType lane = 0; lane < 4; ++lane)
      {
        const auto a = static_cast<std::uint64_t>(values[k + 2 * lane]);
        const auto b = static_cast<std::uint64_t>(values[k + 2 * lane + 1]);
        lanes[lane] = FoldedProduct(a ^ First ^ lanes[lane], b ^ Second);
      }
    }
    for (; k < end; ++k)
    {
      lanes[0] = Mix(lanes[0], static_cast<std::uint64_t>(values[k]));
    }
    std::uint64_t folded = seed;
    for (std::uint64_t lane : lanes)
    {
      folded = Mix(folded, lane);
    }
    return folded;
  }

  /**
   * The array's values in chunks of ChunkValues, hashed apart (on vtkSMPTools' threads
   * from a few chunks on: the hash is bound by its multiplications) and folded in order:
   * the same value on any number of threads.
   */
  template <typename Array>
  void AddValues(Array* array)
  {
    constexpr vtkIdType ChunkValues = vtkIdType(1) << 16;
    const auto* values = array->GetPointer(0);
    const vtkIdType count = array->GetNumberOfValues();
    const vtkIdType chunks = (count + ChunkValues - 1) / ChunkValues;
    std::vector<std::uint64_t> hashes(static_cast<std::size_t>(chunks));
    const std::uint64_t seed = this->State;
    vtkSMPTools::For(0, chunks, chunks >= 8 ? 1 : chunks,
      [&](vtkIdType first, vtkIdType last)
      {
        for (vtkIdType c = first; c < last; ++c)
        {
          hashes[static_cast<std::size_t>(c)] = Chunk(values, c * ChunkValues,
            std::min(count, (c + 1) * ChunkValues), Mix(seed, static_cast<std::uint64_t>(c)));
        }
      });
    this->Add(static_cast<std::uint64_t>(count));
    for (const std::uint64_t hash : hashes)
    {
      this->Add(hash);
    }
  }

  void AddCells(vtkCellArray* cells)
  {
    if (cells->IsStorage64Bit())
    {
      this->AddValues(cells->GetOffsetsArray64());
      this->AddValues(cells->GetConnectivityArray64());
    }
    else
    {
      this->AddValues(cells->GetOffsetsArray32());
      this->AddValues(cells->GetConnectivityArray32());
    }
  }
};
}

void vtkToonPolygons::Collect(vtkPolyData* mesh)
{
  this->Offsets.assign(1, 0);
  this->Connectivity.clear();
  this->Viewed = nullptr;
  vtkCellArray* polys = mesh->GetPolys();
  vtkCellArray* strips = mesh->GetStrips();
  if (polys->IsStorage64Bit() && strips->GetNumberOfCells() == 0)
  {
    this->Viewed = polys;
    return;
  }
  this->Offsets.reserve(static_cast<std::size_t>(polys->GetNumberOfCells()) + 1);
  this->Connectivity.reserve(static_cast<std::size_t>(polys->GetNumberOfConnectivityIds()));
  ForEachCell(polys,
    [this](vtkIdType size, const auto* ids)
    {
      this->Connectivity.insert(this->Connectivity.end(), ids, ids + size);
      this->Offsets.push_back(static_cast<std::int64_t>(this->Connectivity.size()));
    });
  ForEachCell(strips,
    [this](vtkIdType size, const auto* ids)
    {
      for (vtkIdType k = 0; k + 2 < size; ++k)
      {
        const bool odd = (k % 2) != 0;
        this->Connectivity.push_back(ids[k]);
        this->Connectivity.push_back(ids[odd ? k + 2 : k + 1]);
        this->Connectivity.push_back(ids[odd ? k + 1 : k + 2]);
        this->Offsets.push_back(static_cast<std::int64_t>(this->Connectivity.size()));
      }
    });
}

namespace
{
/// A fingerprint made, known by the cell arrays and their modification times.
struct Remembered
{
  vtkWeakPointer<vtkCellArray> Polys;
  vtkWeakPointer<vtkCellArray> Strips;
  vtkMTimeType PolysTime = 0;
  vtkMTimeType StripsTime = 0;
  vtkIdType Points = -1;
  std::uint64_t Value = 0;
};

/// The last few fingerprints (the filters of one pipeline ask for the same arrays').
struct Memory
{
  std::mutex Mutex;
  std::array<Remembered, 4> Entries;
  std::size_t Next = 0;
};

Memory& Fingerprints()
{
  static Memory memory;
  return memory;
}
}

std::uint64_t vtkToonPolygons::Fingerprint(vtkPolyData* mesh)
{
  vtkCellArray* polys = mesh->GetPolys();
  vtkCellArray* strips = mesh->GetStrips();
  const vtkIdType points = mesh->GetNumberOfPoints();
  Memory& memory = Fingerprints();
  {
    const std::lock_guard<std::mutex> lock(memory.Mutex);
    for (const Remembered& entry : memory.Entries)
    {
      if (entry.Polys.Get() == polys && entry.Strips.Get() == strips && polys &&
        entry.PolysTime == polys->GetMTime() && entry.StripsTime == strips->GetMTime() &&
        entry.Points == points)
      {
        return entry.Value;
      }
    }
  }
  WordHash hash;
  hash.Add(static_cast<std::uint64_t>(points));
  hash.AddCells(polys);
  hash.AddCells(strips);
  const std::lock_guard<std::mutex> lock(memory.Mutex);
  memory.Entries[memory.Next] =
    Remembered{ polys, strips, polys->GetMTime(), strips->GetMTime(), points, hash.State };
  memory.Next = (memory.Next + 1) % memory.Entries.size();
  return hash.State;
}

std::vector<std::uint8_t> vtkToonPolygons::GhostPolygons(vtkPolyData* mesh)
{
  vtkUnsignedCharArray* ghosts = mesh->GetCellGhostArray();
  std::vector<std::uint8_t> flags;
  if (!ghosts)
  {
    return flags;
  }
  const auto ghost = [ghosts](vtkIdType cell)
  { return (ghosts->GetValue(cell) & vtkDataSetAttributes::DUPLICATECELL) != 0 ? 1 : 0; };
  const vtkIdType polysStart = mesh->GetNumberOfVerts() + mesh->GetNumberOfLines();
  const vtkIdType polys = mesh->GetNumberOfPolys();
  flags.reserve(static_cast<std::size_t>(polys));
  for (vtkIdType c = 0; c < polys; ++c)
  {
    flags.push_back(ghost(polysStart + c));
  }
  vtkIdType strip = polysStart + polys;
  ForEachCell(mesh->GetStrips(),
    [&](vtkIdType size, const auto*)
    {
      flags.insert(
        flags.end(), static_cast<std::size_t>(std::max<vtkIdType>(size - 2, 0)), ghost(strip++));
    });
  return flags;
}
