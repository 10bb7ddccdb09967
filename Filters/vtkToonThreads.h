// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file vtkToonThreads.h
 * @brief How the filters split their per-point loops over vtkSMPTools' threads (private to
 *        ToonHighlights::Filters; the benchmarks time the Exhaustive pass with the same
 *        split).
 */
#ifndef vtkToonThreads_h
#define vtkToonThreads_h

#include "vtkSMPTools.h"
#include "vtkType.h"

#include <algorithm>

/// Points from which a per-point loop is worth vtkSMPTools' threads.
constexpr vtkIdType vtkToonParallelPointsFrom = 131072;

/**
 * The grain of a vtkSMPTools::For over `items`: an eighth of each thread's share from
 * `parallelFrom` items on, below that all of them, so the loop runs on the calling thread.
 * STDThread's For starts a pool of threads each call (~120 us on a 2-core VM), more than the
 * Exhaustive pass of a 30k-point mesh takes: threaded, small meshes were slower (the
 * elephant's search 0.08 ms on one thread, 0.21 on two), and at 150k points one thread and
 * two were even. An eighth, not VTK's quarter: the pass's work is uneven (the points near a
 * threshold or specular are shaded again in double, and they lie together), and on the 1M
 * sphere two threads took 2.50 ms with a quarter, 2.41 with an eighth (one: 4.6).
 */
inline vtkIdType vtkToonGrainOf(vtkIdType items, vtkIdType parallelFrom)
{
  const vtkIdType threads = std::max(1, vtkSMPTools::GetEstimatedNumberOfThreads());
  return items < parallelFrom ? std::max<vtkIdType>(items, 1)
                              : std::max<vtkIdType>(items / (8 * threads), 1);
}

#endif
