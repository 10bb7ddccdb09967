// SPDX-License-Identifier: BSD-3-Clause
#include "PointGrid.h"

#include "Geometry.h"
#include "HugePages.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace toon
{
namespace
{
template <typename Real>
bool FinitePoint(const Real* x)
{
  return std::isfinite(x[0]) && std::isfinite(x[1]) && std::isfinite(x[2]);
}

/// Whether a grid would hold anything: finite coordinates to query, and ids it can store.
bool Queryable(const double at[3], std::int64_t count)
{
  return count > 0 && count <= std::numeric_limits<std::int32_t>::max() && std::isfinite(at[0]) &&
    std::isfinite(at[1]) && std::isfinite(at[2]);
}

/// At most this many buckets along one axis (a needle-like mesh still gets a grid).
constexpr std::int64_t MaximumDimension = 1 << 20;
}

template <typename Real>
void PointGrid::Build(const Real* xyz, std::int64_t count, double pointsPerBucket)
{
  this->Count = count;
  this->Dimensions = { 0, 0, 0 };
  this->Offsets.clear();
  this->Ids.clear();
  std::array<double, 3> low{ 0, 0, 0 };
  std::array<double, 3> high{ 0, 0, 0 };
  const std::int64_t finite = FiniteBounds(xyz, 0, count, low.data(), high.data());
  if (finite == 0 || count > std::numeric_limits<std::int32_t>::max())
  {
    return; // nothing to find (the mesh graph refuses such meshes before)
  }
  // A bucket edge giving about `pointsPerBucket` points a bucket over the axes the points
  // span (a flat or straight mesh spans fewer than three).
  const double target = std::max(1.0, static_cast<double>(finite) / pointsPerBucket);
  double measure = 1.0;
  int spanned = 0;
  for (int k = 0; k < 3; ++k)
  {
    const double extent = high[k] - low[k];
    if (extent > 0.0 && std::isfinite(extent))
    {
      measure *= extent;
      ++spanned;
    }
  }
  const double edge = spanned ? std::pow(measure / target, 1.0 / spanned) : 1.0;
  for (int k = 0; k < 3; ++k)
  {
    const double extent = high[k] - low[k];
    const double cells =
      extent > 0.0 && edge > 0.0 && std::isfinite(extent / edge) ? std::ceil(extent / edge) : 1.0;
    this->Dimensions[k] =
      static_cast<std::int64_t>(std::clamp(cells, 1.0, static_cast<double>(MaximumDimension)));
    this->Origin[k] = low[k];
    this->Spacing[k] = extent > 0.0 && std::isfinite(extent)
      ? extent / static_cast<double>(this->Dimensions[k])
      : 1.0;
  }
  // Buckets beyond the points' count would only cost memory: coarsen the longest axes.
  while (this->Dimensions[0] * this->Dimensions[1] * this->Dimensions[2] > finite)
  {
    const auto longest =
      static_cast<std::size_t>(std::max_element(this->Dimensions.begin(), this->Dimensions.end()) -
        this->Dimensions.begin());
    this->Dimensions[longest] = std::max<std::int64_t>(1, this->Dimensions[longest] / 2);
    this->Spacing[longest] =
      (high[longest] - low[longest]) / static_cast<double>(this->Dimensions[longest]);
  }

  // Counting sort of the finite points by bucket, in increasing id order within each.
  const auto bucketOf = [&](const Real* x)
  {
    const double at[3] = { static_cast<double>(x[0]), static_cast<double>(x[1]),
      static_cast<double>(x[2]) };
    return this->BucketOf(this->CellOf(at));
  };
  const std::int64_t buckets = this->Dimensions[0] * this->Dimensions[1] * this->Dimensions[2];
  ReserveHuge(this->Offsets, static_cast<std::size_t>(buckets) + 1);
  this->Offsets.assign(static_cast<std::size_t>(buckets) + 1, 0);
  std::vector<std::int32_t> bucket;
  ReserveHuge(bucket, static_cast<std::size_t>(count));
  bucket.resize(static_cast<std::size_t>(count));
  // The buckets in one pass (no stores but its own: it vectorizes), the counts in another.
  for (std::int64_t p = 0; p < count; ++p)
  {
    const Real* x = xyz + 3 * p;
    const bool usable = IsFiniteCompare(x[0]) & IsFiniteCompare(x[1]) & IsFiniteCompare(x[2]);
    bucket[p] = usable ? static_cast<std::int32_t>(bucketOf(x)) : -1; // -1: not finite
  }
  for (std::int64_t p = 0; p < count; ++p)
  {
    this->Offsets[static_cast<std::size_t>(bucket[p]) + 1] += bucket[p] >= 0 ? 1 : 0;
  }
  for (std::int64_t b = 0; b < buckets; ++b)
  {
    this->Offsets[b + 1] += this->Offsets[b];
  }
  ReserveHuge(this->Ids, static_cast<std::size_t>(finite));
  this->Ids.resize(static_cast<std::size_t>(finite));
  std::vector<std::int64_t> fill;
  ReserveHuge(fill, static_cast<std::size_t>(buckets));
  fill.assign(this->Offsets.begin(), this->Offsets.end() - 1);
  for (std::int64_t p = 0; p < count; ++p)
  {
    if (bucket[p] >= 0)
    {
      this->Ids[static_cast<std::size_t>(fill[bucket[p]]++)] = static_cast<std::int32_t>(p);
    }
  }
}

template <typename Real>
void PointGrid::Nearest(
  const Real* xyz, const double at[3], int k, std::vector<std::int64_t>& nearest) const
{
  nearest.clear();
  if (k <= 0 || this->Ids.empty() || !std::isfinite(at[0]) || !std::isfinite(at[1]) ||
    !std::isfinite(at[2]))
  {
    return;
  }
  const std::array<std::int64_t, 3> center = this->CellOf(at);
  double scale = 0.0; // the size of the coordinates, for rounding
  for (int a = 0; a < 3; ++a)
  {
    scale = std::max({ scale, std::abs(at[a]),
      std::abs(this->Origin[a]) + static_cast<double>(this->Dimensions[a]) * this->Spacing[a] });
  }
  // (squared distance, id): ordered by distance, then by id.
  std::vector<std::pair<double, std::int64_t>> best;
  const auto wanted = static_cast<std::size_t>(k);
  const auto visit = [&](const std::array<std::int64_t, 3>& cell)
  {
    const std::int64_t b = this->BucketOf(cell);
    for (std::int64_t j = this->Offsets[b]; j < this->Offsets[b + 1]; ++j)
    {
      const std::int64_t p = this->Ids[static_cast<std::size_t>(j)];
      const Real* x = xyz + 3 * p;
      const double d[3] = { static_cast<double>(x[0]) - at[0], static_cast<double>(x[1]) - at[1],
        static_cast<double>(x[2]) - at[2] };
      best.emplace_back(d[0] * d[0] + d[1] * d[1] + d[2] * d[2], p);
    }
  };
  for (std::int64_t r = 0;; ++r)
  {
    // The shell of buckets at Chebyshev distance r from the centre's, inside the grid.
    std::array<std::int64_t, 3> lo{};
    std::array<std::int64_t, 3> hi{};
    bool whole = true;
    for (int a = 0; a < 3; ++a)
    {
      lo[a] = std::max<std::int64_t>(0, center[a] - r);
      hi[a] = std::min<std::int64_t>(this->Dimensions[a] - 1, center[a] + r);
      whole = whole && lo[a] == 0 && hi[a] == this->Dimensions[a] - 1;
    }
    std::array<std::int64_t, 3> cell{};
    for (cell[2] = lo[2]; cell[2] <= hi[2]; ++cell[2])
    {
      const bool zFace = std::abs(cell[2] - center[2]) == r;
      for (cell[1] = lo[1]; cell[1] <= hi[1]; ++cell[1])
      {
        const bool yzFace = zFace || std::abs(cell[1] - center[1]) == r;
        for (cell[0] = lo[0]; cell[0] <= hi[0]; ++cell[0])
        {
          if (yzFace || std::abs(cell[0] - center[0]) == r)
          {
            visit(cell);
          }
          else
          {
            cell[0] = std::max(cell[0], center[0] + r - 1); // skip the inside, searched before
          }
        }
      }
    }
    if (best.size() > wanted)
    {
      std::nth_element(
        best.begin(), best.begin() + static_cast<std::ptrdiff_t>(wanted - 1), best.end());
      best.resize(wanted);
    }
    if (whole)
    {
      break;
    }
    // Every point outside the searched block is at least this far (sides at the grid's
    // boundary hold nothing beyond).
    double reach = std::numeric_limits<double>::infinity();
    for (int a = 0; a < 3; ++a)
    {
      if (center[a] - r > 0)
      {
        reach = std::min(
          reach, at[a] - (this->Origin[a] + static_cast<double>(center[a] - r) * this->Spacing[a]));
      }
      if (center[a] + r < this->Dimensions[a] - 1)
      {
        reach = std::min(reach,
          this->Origin[a] + static_cast<double>(center[a] + r + 1) * this->Spacing[a] - at[a]);
      }
    }
    // Less a margin for rounding: a point on a bucket's boundary may fall either side.
    reach -= 1e-12 * scale;
    if (best.size() == wanted && reach > 0.0)
    {
      const double kth =
        std::max_element(best.begin(), best.end())->first; // the k-th nearest so far
      if (kth < reach * reach)
      {
        break;
      }
    }
  }
  std::sort(best.begin(), best.end());
  nearest.reserve(best.size());
  for (const auto& entry : best)
  {
    nearest.push_back(entry.second);
  }
}

template <typename Real>
void PointGrid::At(const Real* xyz, const double at[3], std::vector<std::int64_t>& found) const
{
  found.clear();
  if (this->Ids.empty() || !std::isfinite(at[0]) || !std::isfinite(at[1]) || !std::isfinite(at[2]))
  {
    return;
  }
  const std::int64_t bucket = this->BucketOf(this->CellOf(at)); // where Build put such a point
  for (std::int64_t j = this->Offsets[bucket]; j < this->Offsets[bucket + 1]; ++j)
  {
    const std::int64_t p = this->Ids[static_cast<std::size_t>(j)];
    const Real* x = xyz + 3 * p;
    if (static_cast<double>(x[0]) == at[0] && static_cast<double>(x[1]) == at[1] &&
      static_cast<double>(x[2]) == at[2])
    {
      found.push_back(p);
    }
  }
}

template <typename Real>
void PointGrid::ScanNearest(const Real* xyz, std::int64_t count, const double at[3], int k,
  std::vector<std::int64_t>& nearest)
{
  nearest.clear();
  if (k <= 0 || !Queryable(at, count))
  {
    return;
  }
  // A max-heap of the k nearest so far, (squared distance, id) as Nearest orders them. Ids
  // come in increasing order, so a later point displaces the farthest only when nearer.
  std::vector<std::pair<double, std::int64_t>> best;
  const auto wanted = static_cast<std::size_t>(k);
  best.reserve(wanted);
  for (std::int64_t p = 0; p < count; ++p)
  {
    const Real* x = xyz + 3 * p;
    if (!FinitePoint(x))
    {
      continue;
    }
    const double d[3] = { static_cast<double>(x[0]) - at[0], static_cast<double>(x[1]) - at[1],
      static_cast<double>(x[2]) - at[2] };
    const double squared = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
    if (best.size() < wanted)
    {
      best.emplace_back(squared, p);
      std::push_heap(best.begin(), best.end());
    }
    else if (squared < best.front().first)
    {
      std::pop_heap(best.begin(), best.end());
      best.back() = { squared, p };
      std::push_heap(best.begin(), best.end());
    }
  }
  std::sort_heap(best.begin(), best.end());
  nearest.reserve(best.size());
  for (const auto& entry : best)
  {
    nearest.push_back(entry.second);
  }
}

template <typename Real>
void PointGrid::ScanAt(
  const Real* xyz, std::int64_t count, const double at[3], std::vector<std::int64_t>& found)
{
  found.clear();
  if (!Queryable(at, count))
  {
    return;
  }
  for (std::int64_t p = 0; p < count; ++p)
  {
    const Real* x = xyz + 3 * p;
    if (static_cast<double>(x[0]) == at[0] && static_cast<double>(x[1]) == at[1] &&
      static_cast<double>(x[2]) == at[2])
    {
      found.push_back(p);
    }
  }
}

template void PointGrid::Build<float>(const float*, std::int64_t, double);
template void PointGrid::Build<double>(const double*, std::int64_t, double);
template void PointGrid::Nearest<float>(
  const float*, const double[3], int, std::vector<std::int64_t>&) const;
template void PointGrid::Nearest<double>(
  const double*, const double[3], int, std::vector<std::int64_t>&) const;

template void PointGrid::At<float>(const float*, const double[3], std::vector<std::int64_t>&) const;
template void PointGrid::At<double>(
  const double*, const double[3], std::vector<std::int64_t>&) const;
template void PointGrid::ScanNearest<float>(
  const float*, std::int64_t, const double[3], int, std::vector<std::int64_t>&);
template void PointGrid::ScanNearest<double>(
  const double*, std::int64_t, const double[3], int, std::vector<std::int64_t>&);
template void PointGrid::ScanAt<float>(
  const float*, std::int64_t, const double[3], std::vector<std::int64_t>&);
template void PointGrid::ScanAt<double>(
  const double*, std::int64_t, const double[3], std::vector<std::int64_t>&);

}
