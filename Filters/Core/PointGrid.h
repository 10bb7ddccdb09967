// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file PointGrid.h
 * @brief Nearest-point queries on a mesh's points: a uniform grid of buckets, built in
 *        linear time (a counting sort of the points by bucket), rebuilt at every time step.
 *
 * The projector filter asks for the few points nearest a cluster's peak (its spacing, the
 * curvature fit's neighbourhood): a handful of queries per frame. vtkStaticPointLocator
 * answers them as well but sorts every point by bucket to build (O(n log n), a quarter of a
 * second at 10^6 points on one core), which a deforming mesh pays at every step; this grid
 * builds in two passes over the points and holds 4 bytes per point and per bucket.
 *
 * Points with a non-finite coordinate are never returned. Ties in distance are broken by the
 * smaller point id, so answers do not depend on the grid's layout.
 */
#ifndef ToonHighlights_PointGrid_h
#define ToonHighlights_PointGrid_h

#include "HeldBytes.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <vector>

namespace toon
{

class PointGrid
{
public:
  /// Buckets the `count` points `xyz` (3 per point, float or double), about
  /// `pointsPerBucket` per bucket. The points must stay in place for the queries.
  template <typename Real>
  void Build(const Real* xyz, std::int64_t count, double pointsPerBucket = 3.0);

  /**
   * The `k` points nearest `at` (fewer when the grid holds fewer), nearest first, into
   * `nearest`. `xyz` is the array given to Build. Time proportional to the buckets the
   * search visits: about the points within the k-th distance.
   */
  template <typename Real>
  void Nearest(
    const Real* xyz, const double at[3], int k, std::vector<std::int64_t>& nearest) const;

  /// The points whose coordinates equal `at` exactly (welded duplicates), in increasing id
  /// order, into `found`: one bucket's scan.
  template <typename Real>
  void At(const Real* xyz, const double at[3], std::vector<std::int64_t>& found) const;

  /**
   * What Nearest gives on a grid built on these `count` points, by one scan of them: no
   * grid to build. A scan costs about a tenth of a build, so a few queries on points that
   * change every frame (a time series) are answered sooner this way.
   */
  template <typename Real>
  static void ScanNearest(const Real* xyz, std::int64_t count, const double at[3], int k,
    std::vector<std::int64_t>& nearest);

  /// What At gives on a grid built on these `count` points, by one scan of them.
  template <typename Real>
  static void ScanAt(
    const Real* xyz, std::int64_t count, const double at[3], std::vector<std::int64_t>& found);

  std::int64_t NumberOfPoints() const { return this->Count; }
  /// Bytes held.
  std::int64_t Bytes() const { return HeldBytes(this->Offsets, this->Ids); }

private:
  /**
   * The grid cell of position `x` (clamped to the grid): where Build puts such a point.
   * floor(c) clamped to [0, d - 1] is 0 below 1 and the truncation of min(c, d - 1) from 1
   * on: the same cell without std::floor, which the baseline x86-64 target (no SSE4.1)
   * calls in libm three times a point. Inline: Build asks it for every point.
   */
  std::array<std::int64_t, 3> CellOf(const double x[3]) const
  {
    std::array<std::int64_t, 3> cell{};
    for (int k = 0; k < 3; ++k)
    {
      const double c = (x[k] - this->Origin[k]) / this->Spacing[k];
      cell[k] = c >= 1.0
        ? static_cast<std::int64_t>(std::min(c, static_cast<double>(this->Dimensions[k] - 1)))
        : 0;
    }
    return cell;
  }

  std::int64_t BucketOf(const std::array<std::int64_t, 3>& cell) const
  {
    return cell[0] + this->Dimensions[0] * (cell[1] + this->Dimensions[1] * cell[2]);
  }

  std::int64_t Count = 0;
  std::array<double, 3> Origin{ 0.0, 0.0, 0.0 };
  std::array<double, 3> Spacing{ 1.0, 1.0, 1.0 };
  std::array<std::int64_t, 3> Dimensions{ 0, 0, 0 };
  std::vector<std::int64_t> Offsets; ///< per bucket, into Ids (one more at the end)
  std::vector<std::int32_t> Ids;     ///< point ids bucket by bucket, increasing in each
};

}

#endif
