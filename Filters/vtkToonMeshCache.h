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
 * for itself whether its mesh changed since (modification times, its connectivity).
 *
 * A mesh that is not known takes over the entry of the mesh it follows in time, so that the
 * entry can keep what does not change (the graph of the same cells) and its frame to frame
 * state: the least recently used entry with the same number of points that belongs to
 * another time step (the DATA_TIME_STEP the data carries, else the UPDATE_TIME_STEP asked
 * for; a reader delivers new arrays at each step) or whose mesh was deleted. An entry
 * used at this time step is never taken, so the blocks of one composite step keep theirs
 * (in block order, each takes its own). Without
 * time steps a new vtkPoints on the same mesh is another mesh; new values written into the
 * same vtkPoints (and Modified()) are the same mesh's next step.
 *
 * Entries whose points or polygons were deleted are dropped, and so are those that report
 * themselves Orphaned() (an entry holding the mesh's points itself, as a point locator
 * does, sees them held by nobody else); beyond Capacity live meshes, the least recently
 * used entry goes. Private to ToonHighlights::Filters.
 */
#ifndef vtkToonMeshCache_h
#define vtkToonMeshCache_h

#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkWeakPointer.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <memory>
#include <mutex>
#include <vector>

/**
 * The time step of a RequestData's data: the DATA_TIME_STEP its input carries (readers and
 * the pipeline set it; shallow copies keep it, so ParaView's representations, which hand
 * their filters the delivered data without asking for a time, pass it on), else the
 * UPDATE_TIME_STEP its output was asked for, NaN if neither.
 */
inline double vtkToonTimeStep(vtkInformationVector* outputVector, vtkDataObject* input)
{
  vtkInformation* data = input ? input->GetInformation() : nullptr;
  if (data && data->Has(vtkDataObject::DATA_TIME_STEP()))
  {
    return data->Get(vtkDataObject::DATA_TIME_STEP());
  }
  vtkInformation* info = outputVector->GetInformationObject(0);
  return info && info->Has(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP())
    ? info->Get(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP())
    : std::nan("");
}

/**
 * Whether `next` holds the bytes of `previous`, another array: the same value type,
 * tuples and components, both contiguous, their memory equal. A reader's time step of a
 * mesh that does not move (a field changing over a fixed mesh, the common simulation
 * output) delivers new point arrays with the values of the step before; what was made
 * from those values can be kept. The same array (values possibly rewritten in place) and
 * null arrays are not the same values. The last answer is remembered by the two arrays and
 * their modification times: the filters of one pipeline ask it of the same two arrays.
 */
inline bool vtkToonSameValues(vtkDataArray* previous, vtkDataArray* next)
{
  if (!previous || !next || previous == next || previous->GetDataType() != next->GetDataType() ||
    previous->GetNumberOfTuples() != next->GetNumberOfTuples() ||
    previous->GetNumberOfComponents() != next->GetNumberOfComponents() ||
    !previous->HasStandardMemoryLayout() || !next->HasStandardMemoryLayout())
  {
    return false;
  }
  struct Answer
  {
    vtkWeakPointer<vtkDataArray> Previous;
    vtkWeakPointer<vtkDataArray> Next;
    vtkMTimeType PreviousTime = 0;
    vtkMTimeType NextTime = 0;
    bool Same = false;
  };
  static std::mutex mutex;
  static Answer last;
  {
    const std::lock_guard<std::mutex> lock(mutex);
    if (last.Previous.Get() == previous && last.Next.Get() == next &&
      last.PreviousTime == previous->GetMTime() && last.NextTime == next->GetMTime())
    {
      return last.Same;
    }
  }
  const auto bytes = static_cast<std::size_t>(previous->GetNumberOfValues()) *
    static_cast<std::size_t>(previous->GetDataTypeSize());
  const bool same =
    bytes == 0 || std::memcmp(previous->GetVoidPointer(0), next->GetVoidPointer(0), bytes) == 0;
  const std::lock_guard<std::mutex> lock(mutex);
  last = Answer{ previous, next, previous->GetMTime(), next->GetMTime(), same };
  return same;
}

template <typename Entry>
class vtkToonMeshCache
{
public:
  /// How many meshes keep their entry (the blocks of one composite data set, typically).
  static constexpr std::size_t Capacity = 16;

  /**
   * The entry of `mesh` (which must have points): its own, the one of the mesh it follows
   * (see above), or a new one. `timeStep` is the time the pipeline asked for (NaN: none).
   */
  Entry& Find(vtkPolyData* mesh, double timeStep)
  {
    ++this->Clock;
    vtkPoints* points = mesh->GetPoints();
    vtkCellArray* polys = mesh->GetPolys();
    const vtkIdType count = mesh->GetNumberOfPoints();
    for (Slot& slot : this->Slots)
    {
      if (slot.Points && slot.Points.Get() == points && slot.Polys.Get() == polys)
      {
        slot.LastUse = this->Clock;
        slot.TimeStep = timeStep;
        return *slot.Value;
      }
    }
    Slot* follows = nullptr;
    for (Slot& slot : this->Slots)
    {
      const bool anotherStep =
        !std::isnan(timeStep) && !std::isnan(slot.TimeStep) && slot.TimeStep != timeStep;
      const bool gone = !slot.Points || !slot.Polys || slot.Value->Orphaned();
      if (slot.NumberOfPoints == count && (anotherStep || gone) &&
        (!follows || slot.LastUse < follows->LastUse))
      {
        follows = &slot;
      }
    }
    if (follows)
    {
      *follows = Slot{ points, polys, count, timeStep, this->Clock, std::move(follows->Value) };
      return *follows->Value;
    }
    this->Slots.erase(
      std::remove_if(this->Slots.begin(), this->Slots.end(),
        [](const Slot& slot) { return !slot.Points || !slot.Polys || slot.Value->Orphaned(); }),
      this->Slots.end());
    if (this->Slots.size() >= Capacity)
    {
      this->Slots.erase(std::min_element(this->Slots.begin(), this->Slots.end(),
        [](const Slot& a, const Slot& b) { return a.LastUse < b.LastUse; }));
    }
    this->Slots.push_back(
      Slot{ points, polys, count, timeStep, this->Clock, std::make_unique<Entry>() });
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
    vtkIdType NumberOfPoints;
    double TimeStep; ///< the last time step asked for (NaN: none)
    std::uint64_t LastUse;
    std::unique_ptr<Entry> Value;
  };
  std::vector<Slot> Slots;
  std::uint64_t Clock = 0;
};

#endif
