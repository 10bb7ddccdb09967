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
#include <type_traits>
#include <utility>

namespace toon
{
bool MeshGraph::Build(Coordinates points, std::int64_t numberOfPoints, const PolygonList& polygons,
  std::string* error, const RangeRunner& run)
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

  this->Weld(points, run);
  return true;
}

namespace
{
/// A coordinate's bits for hashing, with -0 read as +0 (they compare equal).
template <typename Real>
auto CoordinateBits(Real x)
{
  using Bits = std::conditional_t<sizeof(Real) == 4, std::uint32_t, std::uint64_t>;
  const Real canonical = x == Real(0) ? Real(0) : x;
  Bits bits;
  std::memcpy(&bits, &canonical, sizeof(bits));
  return bits;
}

/// The 128-bit product of two words, folded to one (wyhash's mixing).
inline std::uint64_t FoldedProduct(std::uint64_t a, std::uint64_t b)
{
  const unsigned __int128 product = static_cast<unsigned __int128>(a) * b;
  return static_cast<std::uint64_t>(product) ^ static_cast<std::uint64_t>(product >> 64U);
}

/// A point's hash: equal coordinates (of one type) hash equal. Single precision takes one
/// folded multiplication, double two.
template <typename Real>
std::uint64_t HashPoint(const Real* x)
{
  constexpr std::uint64_t S0 = 0xa0761d6478bd642fULL;
  constexpr std::uint64_t S1 = 0xe7037ed1a0b428dbULL;
  constexpr std::uint64_t S2 = 0x8ebc6af09c88c6e3ULL;
  if constexpr (sizeof(Real) == 4)
  {
    const std::uint64_t a =
      std::uint64_t{ CoordinateBits(x[0]) } | std::uint64_t{ CoordinateBits(x[1]) } << 32U;
    return FoldedProduct(a ^ S0, std::uint64_t{ CoordinateBits(x[2]) } ^ S1);
  }
  else
  {
    const std::uint64_t h = FoldedProduct(CoordinateBits(x[0]) ^ S0, CoordinateBits(x[1]) ^ S1);
    return FoldedProduct(h ^ CoordinateBits(x[2]) ^ S2, S1);
  }
}
}

template <typename Real>
std::vector<MeshGraph::Coincidence> MeshGraph::CoincidentIn(
  const Real* points, bool fresh, const RangeRunner& run) const
{
  // Radix-partitioned hashing, O(points) expected: the finite points' hashes scattered in id
  // order into buckets by their top bits (one sequential pass over memory), then each bucket
  // (about BucketSize entries) matched in a small table that stays in the cache. A table of
  // every point instead is one cache miss per point. An entry holds the low half of its
  // point's hash beside the point's id, so that a probe reads coordinates only when the
  // halves agree. Non-finite points (NaN equals nothing) are left out: alone. The points are
  // counted and scattered in fixed chunks and the buckets matched apart, so `run` may give
  // them to threads; the answer is the same on any number.
  constexpr VertexId BucketSize = 1024;
  constexpr std::int64_t ChunkSize = 65536;
  const VertexId n = this->PointCount;
  int bits = 0;
  while (bits < 20 && (static_cast<std::int64_t>(n) >> bits) > BucketSize)
  {
    ++bits;
  }
  const std::size_t buckets = std::size_t{ 1 } << bits;
  const std::int64_t chunks = std::clamp<std::int64_t>(n / ChunkSize, 1, 64);
  const auto bucketOf = [bits](std::uint64_t h)
  { return bits == 0 ? std::size_t{ 0 } : static_cast<std::size_t>(h >> (64 - bits)); };
  const auto forRanges = [&](std::int64_t count, const RangeBody& body)
  {
    if (run && n >= ChunkSize)
    {
      run(count, body);
    }
    else
    {
      body(0, count);
    }
  };
  const auto forChunkPoints = [&](std::int64_t chunk, auto&& visit)
  {
    const std::int64_t end = n * (chunk + 1) / chunks;
    for (std::int64_t p = n * chunk / chunks; p < end; ++p)
    {
      const Real* x = points + 3 * p;
      if (IsFinite3(x))
      {
        visit(static_cast<VertexId>(p), HashPoint(x));
      }
    }
  };
  // Each chunk's count of each bucket, then where each chunk writes in each bucket: in
  // bucket order, and chunk order within one (so a bucket lists its points in id order).
  std::vector<std::int64_t> at(static_cast<std::size_t>(chunks) * buckets, 0);
  forRanges(chunks,
    [&](std::int64_t first, std::int64_t end)
    {
      for (std::int64_t chunk = first; chunk < end; ++chunk)
      {
        std::int64_t* counts = at.data() + chunk * static_cast<std::int64_t>(buckets);
        forChunkPoints(chunk, [&](VertexId, std::uint64_t h) { ++counts[bucketOf(h)]; });
      }
    });
  std::vector<std::int64_t> offsets(buckets + 1, 0);
  std::int64_t written = 0;
  for (std::size_t b = 0; b < buckets; ++b)
  {
    offsets[b] = written;
    for (std::int64_t chunk = 0; chunk < chunks; ++chunk)
    {
      std::int64_t& count = at[static_cast<std::size_t>(chunk) * buckets + b];
      const std::int64_t size = count;
      count = written;
      written += size;
    }
  }
  offsets[buckets] = written;
  std::vector<std::uint64_t> entries;
  if (fresh)
  {
    ReserveHuge(entries, static_cast<std::size_t>(written));
  }
  entries.resize(static_cast<std::size_t>(written));
  forRanges(chunks,
    [&](std::int64_t first, std::int64_t end)
    {
      for (std::int64_t chunk = first; chunk < end; ++chunk)
      {
        std::int64_t* fill = at.data() + chunk * static_cast<std::int64_t>(buckets);
        forChunkPoints(chunk,
          [&](VertexId p, std::uint64_t h)
          {
            entries[static_cast<std::size_t>(fill[bucketOf(h)]++)] =
              (h & 0xffffffffU) << 32U | static_cast<std::uint32_t>(p);
          });
      }
    });
  std::vector<std::vector<Coincidence>> found(buckets);
  forRanges(static_cast<std::int64_t>(buckets),
    [&](std::int64_t firstBucket, std::int64_t endBucket)
    {
      // A slot holds an entry (no point has the id of Empty's low half).
      constexpr std::uint64_t Empty = ~std::uint64_t{ 0 };
      std::vector<std::uint64_t> table; // as large as this range's largest bucket needs
      for (auto b = static_cast<std::size_t>(firstBucket); b < static_cast<std::size_t>(endBucket);
           ++b)
      {
        const std::uint64_t* bucket = entries.data() + offsets[b];
        const auto size = static_cast<std::size_t>(offsets[b + 1] - offsets[b]);
        // A quarter full at most (the smallest power of two at least four times the bucket,
        // less 1): most probes find an empty slot at once (half full: a third more time).
        std::size_t mask = 15;
        while (mask + 1 < 4 * size)
        {
          mask = 2 * mask + 1;
        }
        table.resize(std::max(table.size(), mask + 1));
        std::fill_n(table.begin(), mask + 1, Empty);
        for (std::size_t e = 0; e < size; ++e)
        {
          const std::uint64_t entry = bucket[e];
          for (std::size_t slot = (entry >> 32U) & mask;; slot = (slot + 1) & mask)
          {
            const std::uint64_t held = table[slot];
            if (held == Empty)
            {
              table[slot] = entry;
              break;
            }
            if ((held ^ entry) >> 32U == 0)
            {
              const auto p = static_cast<VertexId>(entry & 0xffffffffU);
              const auto first = static_cast<VertexId>(held & 0xffffffffU);
              const Real* x = points + 3 * static_cast<std::int64_t>(p);
              const Real* y = points + 3 * static_cast<std::int64_t>(first);
              if (x[0] == y[0] && x[1] == y[1] && x[2] == y[2])
              {
                found[b].push_back({ p, first }); // a bucket is in id order: first < p
                break;
              }
            }
          }
        }
      }
    });
  std::vector<Coincidence> coincident;
  for (const std::vector<Coincidence>& some : found)
  {
    coincident.insert(coincident.end(), some.begin(), some.end());
  }
  return coincident;
}

std::vector<MeshGraph::Coincidence> MeshGraph::Coincident(
  Coordinates points, bool fresh, const RangeRunner& run) const
{
  return points.Visit([&](const auto* values) { return this->CoincidentIn(values, fresh, run); });
}

VertexId MeshGraph::GroupsOf(
  const std::vector<Coincidence>& coincident, std::vector<VertexId>& groupOf) const
{
  // Groups numbered in order of their smallest point id: each point first names the smallest
  // id at its position (itself, or an earlier point), then takes a new number or that one's.
  const VertexId n = this->PointCount;
  ReserveHuge(groupOf, static_cast<std::size_t>(n));
  groupOf.resize(static_cast<std::size_t>(n));
  std::iota(groupOf.begin(), groupOf.end(), 0);
  if (coincident.empty())
  {
    return n;
  }
  for (const Coincidence& c : coincident)
  {
    groupOf[c.Point] = c.First;
  }
  VertexId groups = 0;
  for (VertexId p = 0; p < n; ++p)
  {
    const VertexId first = groupOf[p];
    groupOf[p] = first == p ? groups++ : groupOf[first];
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

void MeshGraph::Weld(Coordinates points, const RangeRunner& run)
{
  this->IndexWelds(this->GroupsOf(this->Coincident(points, true, run), this->WeldGroupOf));
}

bool MeshGraph::UpdatePoints(Coordinates points, const RangeRunner& run)
{
  const std::vector<Coincidence> coincident = this->Coincident(points, false, run);
  if (coincident.empty() && this->WeldCount == this->PointCount)
  {
    return false; // nothing welded before or now
  }
  std::vector<VertexId> groupOf;
  const VertexId groups = this->GroupsOf(coincident, groupOf);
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
 * polygons. False when a point or the result is not finite.
 *
 * The result alone tells: a non-finite coordinate of point a (as an edge's first point)
 * enters area[1] or area[2] (x), area[2] or area[0] (y), area[0] or area[1] (z) as a
 * product with an infinite or NaN factor, which no later sum or product makes finite.
 */
template <typename Real>
bool NewellArea(const Real* points, const std::int64_t* ids, std::int64_t size, double area[3])
{
  const Real* first = points + 3 * ids[0];
  const double origin[3] = { first[0], first[1], first[2] }; // in double from here on
  area[0] = area[1] = area[2] = 0.0;
  for (std::int64_t k = 0; k < size; ++k)
  {
    const Real* a = points + 3 * ids[k];
    const Real* b = points + 3 * ids[k + 1 == size ? 0 : k + 1];
    const double ax = a[0] - origin[0], ay = a[1] - origin[1], az = a[2] - origin[2];
    const double bx = b[0] - origin[0], by = b[1] - origin[1], bz = b[2] - origin[2];
    area[0] += (ay - by) * (az + bz);
    area[1] += (az - bz) * (ax + bx);
    area[2] += (ax - bx) * (ay + by);
  }
  return IsFinite3(area);
}

/// Adds a polygon's area to weld group `group`'s normal sum.
inline void AddArea(VertexId group, const double area[3], double* sums)
{
  double* sum = sums + 3 * static_cast<std::size_t>(group);
  sum[0] += area[0];
  sum[1] += area[1];
  sum[2] += area[2];
}

/// A polygon's area for one of its corners' weld group, in `part`: added to the sums when
/// the group's first polygon is in this part (or there is one part), else queued for
/// MeshGraph::AddQueuedNormalSums, so each sum adds in polygon order.
inline void AddOrQueue(VertexId group, const double area[3], int part,
  const MeshGraph::NormalSumPlan& plan, double* sums,
  std::vector<MeshGraph::NormalSumPlan::Addition>& queued)
{
  if (plan.Parts == 1 || plan.FirstPart[group] == part)
  {
    AddArea(group, area, sums);
  }
  else
  {
    queued.push_back({ group, { area[0], area[1], area[2] } });
  }
}

/**
 * Newell's result for a triangle in fewer operations: the cross product (b - a) x (c - a),
 * in double relative to a. False when it is not finite; as for NewellArea the result
 * alone tells: each edge vector's component is a factor of two of the three products.
 */
template <typename Real>
inline bool TriangleArea(const Real* points, const std::int64_t* ids, double area[3])
{
  const Real* a = points + 3 * ids[0];
  const Real* b = points + 3 * ids[1];
  const Real* c = points + 3 * ids[2];
  const double ux = double{ b[0] } - a[0], uy = double{ b[1] } - a[1], uz = double{ b[2] } - a[2];
  const double vx = double{ c[0] } - a[0], vy = double{ c[1] } - a[1], vz = double{ c[2] } - a[2];
  area[0] = uy * vz - uz * vy;
  area[1] = uz * vx - ux * vz;
  area[2] = ux * vy - uy * vx;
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
  const std::int64_t first = polygons.NumberOfCells * part / plan.Parts;
  const std::int64_t end = polygons.NumberOfCells * (part + 1) / plan.Parts;
  if (this->Skipped == 0 && polygons.Offsets[polygons.NumberOfCells] == 3 * polygons.NumberOfCells)
  {
    // Every polygon a usable triangle (the common mesh): the same sums without reading the
    // offsets or the usable flags, the coordinate type chosen once.
    points.Visit(
      [&](const auto* values) {
        this->TriangleNormalSums(values, polygons.Connectivity, skip, first, end, part, plan, sums);
      });
    return;
  }
  for (std::int64_t c = first; c < end; ++c)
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
      [&](const auto* values) {
        return size == 3 ? TriangleArea(values, ids, area) : NewellArea(values, ids, size, area);
      });
    if (!finite)
    {
      continue;
    }
    for (std::int64_t k = 0; k < size; ++k)
    {
      AddOrQueue(this->WeldGroupOf[ids[k]], area, part, plan, sums, queued);
    }
  }
}

template <typename Real>
void MeshGraph::TriangleNormalSums(const Real* points, const std::int64_t* connectivity,
  const std::uint8_t* skip, std::int64_t first, std::int64_t end, int part, NormalSumPlan& plan,
  double* sums) const
{
  std::vector<NormalSumPlan::Addition>& queued = plan.Queued[static_cast<std::size_t>(part)];
  const bool alone = this->WeldCount == this->PointCount; // group p is point p
  for (std::int64_t c = first; c < end; ++c)
  {
    if (skip && skip[c])
    {
      continue;
    }
    const std::int64_t* ids = connectivity + 3 * c;
    double area[3];
    if (!TriangleArea(points, ids, area))
    {
      continue;
    }
    for (int k = 0; k < 3; ++k)
    {
      AddOrQueue(alone ? static_cast<VertexId>(ids[k]) : this->WeldGroupOf[ids[k]], area, part,
        plan, sums, queued);
    }
  }
}

void MeshGraph::AddQueuedNormalSums(NormalSumPlan& plan, double* sums)
{
  for (std::vector<NormalSumPlan::Addition>& queued : plan.Queued)
  {
    for (const NormalSumPlan::Addition& addition : queued)
    {
      AddArea(addition.Group, addition.Area, sums);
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
    const double inverse = 1.0 / length; // one division, three products
    out[3 * i] = usable ? x * inverse : 0.0;
    out[3 * i + 1] = usable ? y * inverse : 0.0;
    out[3 * i + 2] = usable ? z * inverse : 0.0;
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
    const bool alone = this->WeldOffsets.empty(); // group p is point p: no indirection
    for (std::size_t i = 0; i < count; ++i)
    {
      const double* sum =
        sums + 3 * (alone ? chunk + i : static_cast<std::size_t>(this->WeldGroupOf[chunk + i]));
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
  return points.Visit([&](const auto* values) { return this->EdgeLengthsOf(values); });
}

template <typename Real>
std::pair<double, std::int64_t> MeshGraph::EdgeLengthsOf(const Real* points) const
{
  double sum = 0.0;
  std::int64_t count = 0;
  if (!points)
  {
    return { sum, count };
  }
  // The sampled points: the multiples of the stride.
  const std::int64_t stride = std::max<VertexId>(1, this->EdgeStride());
  for (std::int64_t sample = 0; sample < this->PointCount; sample += stride)
  {
    const auto p = static_cast<VertexId>(sample);
    // Each edge once, from its smaller end: the neighbours above p, a suffix of the sorted
    // list (no branch per neighbour).
    const VertexId* last = this->NeighborsEnd(p);
    const Real* a = points + 3 * sample;
    const double ax = a[0], ay = a[1], az = a[2];
    for (const VertexId* q = std::upper_bound(this->NeighborsBegin(p), last, p); q != last; ++q)
    {
      const Real* b = points + 3 * static_cast<std::int64_t>(*q);
      const double d[3] = { b[0] - ax, b[1] - ay, b[2] - az };
      // Finite exactly when the length is (the root of a finite square is finite).
      const double squared = Dot(d, d);
      if (IsFiniteCompare(squared))
      {
        sum += std::sqrt(squared);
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
