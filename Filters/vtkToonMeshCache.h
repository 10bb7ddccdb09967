// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file vtkToonMeshCache.h
 * @brief A filter's per-mesh state (graphs, locators, coherence), one entry per mesh, so
 *        that composite input keeps each block's state from one frame to the next.
 *
 * A composite pipeline executes the filter once per block, every frame. With one cached
 * mesh each block would evict the previous one and rebuild everything per frame; here each
 * block keeps its entry. A mesh is known by its vtkPoints and polygon vtkCellArray (what a
 * shallow copy passes on: the blocks a composite pipeline hands downstream are new
 * vtkPolyData objects every execution, their points and cells are not). Each entry checks
 * for itself whether its mesh changed since (modification times).
 *
 * Entries whose points or polygons were deleted are dropped, and so are those that report
 * themselves Orphaned() (an entry holding the mesh's points itself, as a point locator
 * does, sees them held by nobody else); beyond Capacity live meshes, the least recently
 * used entry goes. Private to ToonHighlights::Filters.
 */
#ifndef vtkToonMeshCache_h
#define vtkToonMeshCache_h

#include "vtkCellArray.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkWeakPointer.h"

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

template <typename Entry>
class vtkToonMeshCache
{
public:
  /// How many meshes keep their entry (the blocks of one composite data set, typically).
  static constexpr std::size_t Capacity = 16;

  /// The entry of `mesh` (which must have points), a new one when it has none.
  Entry& Find(vtkPolyData* mesh)
  {
    ++this->Clock;
    vtkPoints* points = mesh->GetPoints();
    vtkCellArray* polys = mesh->GetPolys();
    this->Slots.erase(
      std::remove_if(this->Slots.begin(), this->Slots.end(),
        [](const Slot& slot) { return !slot.Points || !slot.Polys || slot.Value->Orphaned(); }),
      this->Slots.end());
    for (Slot& slot : this->Slots)
    {
      if (slot.Points.Get() == points && slot.Polys.Get() == polys)
      {
        slot.LastUse = this->Clock;
        return *slot.Value;
      }
    }
    if (this->Slots.size() >= Capacity)
    {
      this->Slots.erase(std::min_element(this->Slots.begin(), this->Slots.end(),
        [](const Slot& a, const Slot& b) { return a.LastUse < b.LastUse; }));
    }
    this->Slots.push_back(Slot{ points, polys, this->Clock, std::make_unique<Entry>() });
    return *this->Slots.back().Value;
  }

  template <typename Function>
  void ForEach(Function&& function)
  {
    for (Slot& slot : this->Slots)
    {
      function(*slot.Value);
    }
  }

  std::size_t Size() const { return this->Slots.size(); }

private:
  struct Slot
  {
    vtkWeakPointer<vtkPoints> Points;
    vtkWeakPointer<vtkCellArray> Polys;
    std::uint64_t LastUse;
    std::unique_ptr<Entry> Value;
  };
  std::vector<Slot> Slots;
  std::uint64_t Clock = 0;
};

#endif
