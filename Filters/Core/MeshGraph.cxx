// SPDX-License-Identifier: BSD-3-Clause
#include "MeshGraph.h"

#include "Geometry.h"
#include "HugePages.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <limits>
#include <memory>
#include <numeric>
#include <utility>

namespace toon
{
bool MeshGraph::Build(
  Coordinates points, std::int64_t numberOfPoints, const PolygonList& polygons, std::string* error)
{
  if (numberOfPoints < 0 || numberOfPoints >= std::numeric_limits<VertexId>::max())
  {
    if (error)
    {
      *error =
        "mesh has " + std::to_string(numberOfPoints) + " points; at most 2147483646 are supported";
    }
    return false;
  }
  const auto n = static_cast<VertexId>(numberOfPoints);
  this->PointCount = n;

  // Which polygons are usable: at least 3 points, every index in range.
  this->Skipped = 0;
  ReserveHuge(this->PolygonUsable, static_cast<std::size_t>(polygons.NumberOfCells));
  this->PolygonUsable.assign(static_cast<std::size_t>(polygons.NumberOfCells), 0);
  for (std::int64_t c = 0; c < polygons.NumberOfCells; ++c)
  {
    const std::int64_t begin = polygons.Offsets[c];
    const std::int64_t end = polygons.Offsets[c + 1];
    bool usable = end - begin >= 3;
    for (std::int64_t k = begin; usable && k < end; ++k)
    {
      usable = polygons.Connectivity[k] >= 0 && polygons.Connectivity[k] < numberOfPoints;
    }
    this->PolygonUsable[c] = usable ? 1 : 0;
    this->Skipped += usable ? 0 : 1;
  }

  // Edge adjacency: count both directions of every polygon edge, fill, then sort and
  // deduplicate each point's list in place.
  auto forEachEdge = [&](auto&& visit)
  {
    for (std::int64_t c = 0; c < polygons.NumberOfCells; ++c)
    {
      if (!this->PolygonUsable[c])
      {
        continue;
      }
      const std::int64_t begin = polygons.Offsets[c];
      const std::int64_t size = polygons.Offsets[c + 1] - begin;
      for (std::int64_t k = 0; k < size; ++k)
      {
        const auto a = static_cast<VertexId>(polygons.Connectivity[begin + k]);
        const auto b = static_cast<VertexId>(polygons.Connectivity[begin + (k + 1) % size]);
        if (a != b)
        {
          visit(a, b);
        }
      }
    }
  };
  std::vector<std::int64_t> counts;
  ReserveHuge(counts, static_cast<std::size_t>(n) + 1);
  counts.assign(static_cast<std::size_t>(n) + 1, 0);
  forEachEdge(
    [&counts](VertexId a, VertexId b)
    {
      ++counts[a + 1];
      ++counts[b + 1];
    });
  std::partial_sum(counts.begin(), counts.end(), counts.begin());
  // Not zero-filled first (every entry is written next): at 10^7 points that fill and its
  // page faults cost more than the fill below.
  const std::unique_ptr<VertexId[]> directed(new VertexId[static_cast<std::size_t>(counts[n])]);
  AdviseHugePages(directed.get(), sizeof(VertexId) * static_cast<std::size_t>(counts[n]));
  // counts[p] is p's cursor while filling: it then holds the end of p's list (new memory is
  // what set-up pays for most, so no cursor array, and the offsets are made in counts).
  forEachEdge(
    [&](VertexId a, VertexId b)
    {
      directed[counts[a]++] = b;
      directed[counts[b]++] = a;
    });
  std::int64_t begin = 0;
  std::int64_t written = 0;
  for (VertexId p = 0; p < n; ++p)
  {
    const std::int64_t end = counts[p];
    VertexId* first = directed.get() + begin;
    VertexId* last = directed.get() + end;
    std::sort(first, last);
    last = std::unique(first, last);
    counts[p] = written;
    for (const VertexId* it = first; it != last; ++it)
    {
      directed[written++] = *it;
    }
    begin = end;
  }
  counts[n] = written;
  this->NeighborOffsets = std::move(counts);
  ReserveHuge(this->Neighbors, static_cast<std::size_t>(written));
  this->Neighbors.assign(directed.get(), directed.get() + written);

  this->Weld(points);
  return true;
}

namespace
{
/// A coordinate's bits for hashing, with -0 read as +0 (they compare equal).
std::uint64_t CoordinateBits(double x)
{
  const double canonical = x == 0.0 ? 0.0 : x;
  std::uint64_t bits;
  std::memcpy(&bits, &canonical, sizeof(bits));
  return bits;
}

template <typename Real>
std::uint64_t HashPoint(const Real* x)
{
  std::uint64_t h = 0x9e3779b97f4a7c15ULL;
  for (int k = 0; k < 3; ++k)
  {
    h = (h ^ CoordinateBits(static_cast<double>(x[k]))) * 0xbf58476d1ce4e5b9ULL;
    h ^= h >> 29;
  }
  return h;
}
}

VertexId MeshGraph::GroupCoincident(
  Coordinates points, std::vector<VertexId>& groupOf, bool fresh) const
{
  return points.Visit(
    [&](const auto* values) { return this->GroupCoincidentIn(values, groupOf, fresh); });
}

template <typename Real>
VertexId MeshGraph::GroupCoincidentIn(
  const Real* points, std::vector<VertexId>& groupOf, bool fresh) const
{
  // Weld groups: equal finite coordinates form a group, numbered in order of each group's
  // smallest point id. One pass in id order over an open-addressing table of the first
  // point at each position: O(points) expected. Non-finite points stay alone (NaN equals
  // nothing). A slot holds the upper half of its point's hash beside the point's id + 1, so
  // that a probe reads the point's coordinates only when the hashes agree.
  const VertexId n = this->PointCount;
  std::size_t capacity = 16;
  while (capacity < static_cast<std::size_t>(n) + static_cast<std::size_t>(n) / 2)
  {
    capacity *= 2;
  }
  std::vector<std::uint64_t> table;
  if (fresh)
  {
    ReserveHuge(table, capacity);
  }
  table.assign(capacity, 0);
  ReserveHuge(groupOf, static_cast<std::size_t>(n));
  groupOf.resize(static_cast<std::size_t>(n));
  VertexId groups = 0;
  // Each point's slot is a cache miss: hash a few points ahead and ask for their slots
  // while placing this one.
  constexpr VertexId Ahead = 16;
  std::array<std::uint64_t, Ahead> hashes{};
  const auto hashOf = [&](VertexId p)
  {
    const std::uint64_t h = HashPoint(points + 3 * static_cast<std::int64_t>(p));
    __builtin_prefetch(table.data() + (h & (capacity - 1)));
    hashes[static_cast<std::size_t>(p % Ahead)] = h;
  };
  for (VertexId p = 0; p < std::min(n, Ahead); ++p)
  {
    hashOf(p);
  }
  for (VertexId p = 0; p < n; ++p)
  {
    const std::uint64_t h = hashes[static_cast<std::size_t>(p % Ahead)];
    if (p + Ahead < n)
    {
      hashOf(p + Ahead);
    }
    const Real* x = points + 3 * static_cast<std::int64_t>(p);
    if (!IsFinite3(x))
    {
      groupOf[p] = groups++;
      continue;
    }
    const std::uint64_t tag = h >> 32U;
    std::size_t slot = h & (capacity - 1);
    for (;;)
    {
      const std::uint64_t entry = table[slot];
      if (entry == 0)
      {
        table[slot] = tag << 32U | (static_cast<std::uint64_t>(p) + 1);
        groupOf[p] = groups++;
        break;
      }
      if (entry >> 32U == tag)
      {
        const auto first = static_cast<VertexId>((entry & 0xffffffffU) - 1);
        const Real* y = points + 3 * static_cast<std::int64_t>(first);
        if (x[0] == y[0] && x[1] == y[1] && x[2] == y[2])
        {
          groupOf[p] = groupOf[first];
          break;
        }
      }
      slot = (slot + 1) & (capacity - 1);
    }
  }
  return groups;
}

void MeshGraph::IndexWelds(VertexId groups)
{
  const VertexId n = this->PointCount;
  this->WeldCount = groups;
  if (groups == n)
  {
    // Nothing welded: every group is its point (GroupMembersBegin), nothing to hold.
    std::vector<VertexId>().swap(this->WeldOffsets);
    std::vector<VertexId>().swap(this->WeldMembers);
    return;
  }
  ReserveHuge(this->WeldOffsets, static_cast<std::size_t>(groups) + 1);
  this->WeldOffsets.assign(static_cast<std::size_t>(groups) + 1, 0);
  for (VertexId p = 0; p < n; ++p)
  {
    ++this->WeldOffsets[this->WeldGroupOf[p] + 1];
  }
  std::partial_sum(this->WeldOffsets.begin(), this->WeldOffsets.end(), this->WeldOffsets.begin());
  ReserveHuge(this->WeldMembers, static_cast<std::size_t>(n));
  this->WeldMembers.resize(static_cast<std::size_t>(n));
  std::vector<VertexId> fill;
  ReserveHuge(fill, static_cast<std::size_t>(groups));
  fill.assign(this->WeldOffsets.begin(), this->WeldOffsets.end() - 1);
  for (VertexId p = 0; p < n; ++p)
  {
    this->WeldMembers[fill[this->WeldGroupOf[p]]++] = p;
  }
}

void MeshGraph::Weld(Coordinates points)
{
  this->IndexWelds(this->GroupCoincident(points, this->WeldGroupOf, true));
}

bool MeshGraph::UpdatePoints(Coordinates points)
{
  std::vector<VertexId> groupOf;
  const VertexId groups = this->GroupCoincident(points, groupOf, false);
  if (groupOf == this->WeldGroupOf)
  {
    return false; // the same groups: the same offsets and members
  }
  this->WeldGroupOf = std::move(groupOf);
  this->IndexWelds(groups);
  return true;
}

void MeshGraph::ComputeWeldedNormals(
  Coordinates points, const PolygonList& polygons, double* normals) const
{
  const std::vector<double> sums = this->WeldedNormalSums(points, polygons, nullptr);
  this->NormalsFromSums(sums.data(), normals);
}

namespace
{
/**
 * Newell's method for the polygon of `size` points `ids`, relative to its first point for
 * precision far from the origin: twice the area times the unit normal, robust for non-planar
 * polygons. False when a point or the result is not finite. `Size` > 0 fixes the size at
 * compile time (a triangle: the loop unrolled, the same operations).
 *
 * The result alone tells: a non-finite coordinate of point a (as an edge's first point)
 * enters area[1] or area[2] (x), area[2] or area[0] (y), area[0] or area[1] (z) as a
 * product with an infinite or NaN factor, which no later sum or product makes finite.
 */
template <int Size, typename Real>
bool NewellArea(const Real* points, const std::int64_t* ids, std::int64_t size, double area[3])
{
  const std::int64_t count = Size > 0 ? Size : size;
  const Real* first = points + 3 * ids[0];
  const double origin[3] = { first[0], first[1], first[2] }; // in double from here on
  area[0] = area[1] = area[2] = 0.0;
  for (std::int64_t k = 0; k < count; ++k)
  {
    const Real* a = points + 3 * ids[k];
    const Real* b = points + 3 * ids[k + 1 == count ? 0 : k + 1];
    const double ax = a[0] - origin[0], ay = a[1] - origin[1], az = a[2] - origin[2];
    const double bx = b[0] - origin[0], by = b[1] - origin[1], bz = b[2] - origin[2];
    area[0] += (ay - by) * (az + bz);
    area[1] += (az - bz) * (ax + bx);
    area[2] += (ax - bx) * (ay + by);
  }
  return IsFinite3(area);
}
}

std::vector<double> MeshGraph::WeldedNormalSums(
  Coordinates points, const PolygonList& polygons, const std::uint8_t* skip) const
{
  std::vector<double> sums;
  ReserveHuge(sums, 3 * static_cast<std::size_t>(this->WeldCount));
  sums.assign(3 * static_cast<std::size_t>(this->WeldCount), 0.0);
  NormalSumPlan whole;
  this->PlanNormalSums(polygons, 1, whole); // one part: every addition straight into the sums
  this->PartNormalSums(points, polygons, skip, 0, whole, sums.data());
  return sums;
}

void MeshGraph::PlanNormalSums(const PolygonList& polygons, int parts, NormalSumPlan& plan) const
{
  plan.Parts = std::clamp(parts, 1, 255);
  plan.Queued.assign(static_cast<std::size_t>(plan.Parts), {});
  plan.FirstPart.clear();
  if (plan.Parts == 1)
  {
    return; // one part adds everything straight into the sums
  }
  plan.FirstPart.assign(static_cast<std::size_t>(this->WeldCount), 255);
  for (int part = 0; part < plan.Parts; ++part)
  {
    const std::int64_t end = polygons.NumberOfCells * (part + 1) / plan.Parts;
    for (std::int64_t c = polygons.NumberOfCells * part / plan.Parts; c < end; ++c)
    {
      if (!this->PolygonUsable[c])
      {
        continue;
      }
      for (std::int64_t k = polygons.Offsets[c]; k < polygons.Offsets[c + 1]; ++k)
      {
        std::uint8_t& first = plan.FirstPart[this->WeldGroupOf[polygons.Connectivity[k]]];
        first = std::min(first, static_cast<std::uint8_t>(part));
      }
    }
  }
}

void MeshGraph::PartNormalSums(Coordinates points, const PolygonList& polygons,
  const std::uint8_t* skip, int part, NormalSumPlan& plan, double* sums) const
{
  std::vector<NormalSumPlan::Addition>& queued = plan.Queued[static_cast<std::size_t>(part)];
  queued.clear();
  const std::int64_t end = polygons.NumberOfCells * (part + 1) / plan.Parts;
  for (std::int64_t c = polygons.NumberOfCells * part / plan.Parts; c < end; ++c)
  {
    if (!this->PolygonUsable[c] || (skip && skip[c]))
    {
      continue;
    }
    const std::int64_t begin = polygons.Offsets[c];
    const std::int64_t size = polygons.Offsets[c + 1] - begin;
    const std::int64_t* ids = polygons.Connectivity + begin;
    double area[3];
    const bool finite = points.Visit(
      [&](const auto* values)
      {
        return size == 3 ? NewellArea<3>(values, ids, size, area)
                         : NewellArea<0>(values, ids, size, area);
      });
    if (!finite)
    {
      continue;
    }
    for (std::int64_t k = 0; k < size; ++k)
    {
      const VertexId group = this->WeldGroupOf[ids[k]];
      if (plan.Parts == 1 || plan.FirstPart[group] == part)
      {
        double* sum = sums + 3 * static_cast<std::size_t>(group);
        sum[0] += area[0];
        sum[1] += area[1];
        sum[2] += area[2];
      }
      else
      {
        queued.push_back({ group, { area[0], area[1], area[2] } });
      }
    }
  }
}

void MeshGraph::AddQueuedNormalSums(NormalSumPlan& plan, double* sums)
{
  for (std::vector<NormalSumPlan::Addition>& queued : plan.Queued)
  {
    for (const NormalSumPlan::Addition& addition : queued)
    {
      double* sum = sums + 3 * static_cast<std::size_t>(addition.Group);
      sum[0] += addition.Area[0];
      sum[1] += addition.Area[1];
      sum[2] += addition.Area[2];
    }
    queued.clear();
  }
}

void MeshGraph::NormalsFromSums(const double* sums, double* normals) const
{
  this->NormalsFromSums(sums, normals, 0, this->PointCount);
}

namespace
{
constexpr std::size_t NormalChunk = 256;

/// UnitNormal on `count` <= NormalChunk sums copied apart (`in`: x, y, z), written
/// interleaved to `out`: the same operations, branch-free on restricted arrays (vectorized).
inline void UnitNormals(
  const double (*__restrict in)[NormalChunk], std::size_t count, double* __restrict out)
{
  for (std::size_t i = 0; i < count; ++i)
  {
    const double x = in[0][i];
    const double y = in[1][i];
    const double z = in[2][i];
    const double length = std::sqrt(x * x + y * y + z * z);
    const bool usable = (length > 0.0) & IsFiniteCompare(length);
    out[3 * i] = usable ? x / length : 0.0;
    out[3 * i + 1] = usable ? y / length : 0.0;
    out[3 * i + 2] = usable ? z / length : 0.0;
  }
}
}

// UnitNormal for every point, in chunks (the group sums gathered first); compiled for AVX2
// and the baseline (the same IEEE operations in the same order either way).
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && defined(__linux__)
__attribute__((target_clones("avx2", "default")))
#endif
void MeshGraph::NormalsFromSums(
  const double* sums, double* normals, VertexId first, VertexId end) const
{
  double in[3][NormalChunk];
  for (auto chunk = static_cast<std::size_t>(first); chunk < static_cast<std::size_t>(end);
       chunk += NormalChunk)
  {
    const std::size_t count = std::min(NormalChunk, static_cast<std::size_t>(end) - chunk);
    for (std::size_t i = 0; i < count; ++i)
    {
      const double* sum = sums + 3 * static_cast<std::size_t>(this->WeldGroupOf[chunk + i]);
      in[0][i] = sum[0];
      in[1][i] = sum[1];
      in[2][i] = sum[2];
    }
    UnitNormals(in, count, normals + 3 * chunk);
  }
}

void MeshGraph::UnitNormal(const double* sum, double* out)
{
  const double length = std::sqrt(sum[0] * sum[0] + sum[1] * sum[1] + sum[2] * sum[2]);
  for (int k = 0; k < 3; ++k)
  {
    out[k] = length > 0.0 && std::isfinite(length) ? sum[k] / length : 0.0;
  }
}

std::vector<VertexId> MeshGraph::BoundaryWeldGroups(
  const PolygonList& polygons, const std::uint8_t* skip) const
{
  // Each edge of the polygons kept, as the pair of its weld groups (smaller first); an edge
  // listed an odd number of times bounds them.
  std::vector<std::uint64_t> edges;
  for (std::int64_t c = 0; c < polygons.NumberOfCells; ++c)
  {
    if (!this->PolygonUsable[c] || (skip && skip[c]))
    {
      continue;
    }
    const std::int64_t begin = polygons.Offsets[c];
    const std::int64_t size = polygons.Offsets[c + 1] - begin;
    for (std::int64_t k = 0; k < size; ++k)
    {
      auto a = static_cast<std::uint64_t>(this->WeldGroupOf[polygons.Connectivity[begin + k]]);
      auto b = static_cast<std::uint64_t>(
        this->WeldGroupOf[polygons.Connectivity[begin + (k + 1) % size]]);
      if (a != b)
      {
        edges.push_back((std::min(a, b) << 32) | std::max(a, b));
      }
    }
  }
  std::sort(edges.begin(), edges.end());
  std::vector<std::uint8_t> boundary(static_cast<std::size_t>(this->WeldCount), 0);
  for (std::size_t begin = 0; begin < edges.size();)
  {
    std::size_t end = begin;
    while (end < edges.size() && edges[end] == edges[begin])
    {
      ++end;
    }
    if ((end - begin) % 2 == 1)
    {
      boundary[edges[begin] >> 32] = 1;
      boundary[edges[begin] & 0xffffffffU] = 1;
    }
    begin = end;
  }
  std::vector<VertexId> groups;
  for (VertexId g = 0; g < this->WeldCount; ++g)
  {
    if (boundary[g])
    {
      groups.push_back(g);
    }
  }
  return groups;
}

double MeshGraph::MeanEdgeLength(Coordinates points) const
{
  return MeanOf(this->EdgeLengths(points));
}

double MeshGraph::MeanOf(const std::pair<double, std::int64_t>& edges)
{
  return edges.second ? edges.first / static_cast<double>(edges.second) : 0.0;
}

std::pair<double, std::int64_t> MeshGraph::EdgeLengths(Coordinates points) const
{
  double sum = 0.0;
  std::int64_t count = 0;
  // The sampled points: the multiples of the stride.
  const std::int64_t stride = std::max<VertexId>(1, this->EdgeStride());
  for (std::int64_t sample = 0; sample < this->PointCount; sample += stride)
  {
    const auto p = static_cast<VertexId>(sample);
    // Each edge once, from its smaller end: the neighbours above p, a suffix of the sorted
    // list (no branch per neighbour).
    const VertexId* last = this->NeighborsEnd(p);
    const std::array<double, 3> a = points.Get(p);
    for (const VertexId* q = std::upper_bound(this->NeighborsBegin(p), last, p); q != last; ++q)
    {
      const std::array<double, 3> b = points.Get(*q);
      const double d[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
      const double length = Length(d);
      if (std::isfinite(length))
      {
        sum += length;
        ++count;
      }
    }
  }
  return { sum, count };
}

bool MeshGraph::SmoothedGroupNormal(const double* previous, VertexId group, double normal[3]) const
{
  const VertexId* begin = this->GroupMembersBegin(group);
  const VertexId* end = this->GroupMembersEnd(group);
  std::array<double, 3> sum{ 0, 0, 0 };
  const auto add = [&](VertexId q)
  {
    for (int k = 0; k < 3; ++k)
    {
      const double v = previous[3 * static_cast<std::size_t>(q) + k];
      sum[k] += std::isfinite(v) ? v : 0.0;
    }
  };
  for (const VertexId* p = begin; p != end; ++p)
  {
    add(*p);
    std::for_each(this->NeighborsBegin(*p), this->NeighborsEnd(*p), add);
  }
  if (!Normalize3(sum))
  {
    return false;
  }
  std::copy(sum.begin(), sum.end(), normal);
  return true;
}

void MeshGraph::SetGroupNormal(VertexId group, const double normal[3], double* out) const
{
  for (const VertexId* p = this->GroupMembersBegin(group); p != this->GroupMembersEnd(group); ++p)
  {
    std::copy(normal, normal + 3, out + 3 * static_cast<std::size_t>(*p));
  }
}

void MeshGraph::SmoothNormals(Coordinates normals, int rings, double* out) const
{
  const auto n = static_cast<std::size_t>(this->PointCount);
  normals.Visit([&](const auto* values) { std::copy(values, values + 3 * n, out); });
  std::vector<double> previous;
  for (int ring = 0; ring < rings; ++ring)
  {
    previous.assign(out, out + 3 * n);
    for (VertexId g = 0; g < this->WeldCount; ++g)
    {
      double normal[3];
      if (this->SmoothedGroupNormal(previous.data(), g, normal))
      {
        this->SetGroupNormal(g, normal, out);
      } // else the previous round's normals stay
    }
  }
}

}
