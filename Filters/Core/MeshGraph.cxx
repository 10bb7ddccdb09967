// SPDX-License-Identifier: BSD-3-Clause
#include "MeshGraph.h"

#include "Geometry.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <limits>
#include <memory>
#include <numeric>

namespace toon
{
bool MeshGraph::Build(const double* points, std::int64_t numberOfPoints,
  const PolygonList& polygons, std::string* error)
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
  std::vector<std::int64_t> counts(static_cast<std::size_t>(n) + 1, 0);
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
  std::vector<std::int64_t> cursor(counts.begin(), counts.end() - 1);
  forEachEdge(
    [&](VertexId a, VertexId b)
    {
      directed[cursor[a]++] = b;
      directed[cursor[b]++] = a;
    });
  this->NeighborOffsets.assign(static_cast<std::size_t>(n) + 1, 0);
  std::int64_t written = 0;
  for (VertexId p = 0; p < n; ++p)
  {
    VertexId* first = directed.get() + counts[p];
    VertexId* last = directed.get() + counts[p + 1];
    std::sort(first, last);
    last = std::unique(first, last);
    this->NeighborOffsets[p] = written;
    for (const VertexId* it = first; it != last; ++it)
    {
      directed[written++] = *it;
    }
  }
  this->NeighborOffsets[n] = written;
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

std::uint64_t HashPoint(const double* x)
{
  std::uint64_t h = 0x9e3779b97f4a7c15ULL;
  for (int k = 0; k < 3; ++k)
  {
    h = (h ^ CoordinateBits(x[k])) * 0xbf58476d1ce4e5b9ULL;
    h ^= h >> 29;
  }
  return h;
}
}

void MeshGraph::Weld(const double* points)
{
  // Weld groups: equal finite coordinates form a group, numbered in order of each group's
  // smallest point id. One pass in id order over an open-addressing table of the first
  // point at each position: O(points) expected. Non-finite points stay alone (NaN equals
  // nothing).
  const VertexId n = this->PointCount;
  std::size_t capacity = 16;
  while (capacity < 2 * static_cast<std::size_t>(n))
  {
    capacity *= 2;
  }
  std::vector<VertexId> table(capacity, -1);
  this->WeldGroupOf.resize(static_cast<std::size_t>(n));
  VertexId groups = 0;
  // Each point's slot is a cache miss: ask for the slot of a point a few ahead while
  // placing this one.
  constexpr VertexId Ahead = 16;
  const auto slotOf = [&](VertexId p)
  { return HashPoint(points + 3 * static_cast<std::int64_t>(p)) & (capacity - 1); };
  for (VertexId p = 0; p < n; ++p)
  {
    if (p + Ahead < n)
    {
      __builtin_prefetch(table.data() + slotOf(p + Ahead));
    }
    const double* x = points + 3 * static_cast<std::int64_t>(p);
    if (!IsFinite3(x))
    {
      this->WeldGroupOf[p] = groups++;
      continue;
    }
    std::size_t slot = slotOf(p);
    for (;;)
    {
      const VertexId first = table[slot];
      if (first < 0)
      {
        table[slot] = p;
        this->WeldGroupOf[p] = groups++;
        break;
      }
      const double* y = points + 3 * static_cast<std::int64_t>(first);
      if (x[0] == y[0] && x[1] == y[1] && x[2] == y[2])
      {
        this->WeldGroupOf[p] = this->WeldGroupOf[first];
        break;
      }
      slot = (slot + 1) & (capacity - 1);
    }
  }
  this->WeldCount = groups;
  this->WeldOffsets.assign(static_cast<std::size_t>(groups) + 1, 0);
  for (VertexId p = 0; p < n; ++p)
  {
    ++this->WeldOffsets[this->WeldGroupOf[p] + 1];
  }
  std::partial_sum(this->WeldOffsets.begin(), this->WeldOffsets.end(), this->WeldOffsets.begin());
  this->WeldMembers.resize(static_cast<std::size_t>(n));
  std::vector<VertexId> fill(this->WeldOffsets.begin(), this->WeldOffsets.end() - 1);
  for (VertexId p = 0; p < n; ++p)
  {
    this->WeldMembers[fill[this->WeldGroupOf[p]]++] = p;
  }
}

bool MeshGraph::UpdatePoints(const double* points)
{
  const std::vector<VertexId> previous = this->WeldGroupOf;
  this->Weld(points);
  return this->WeldGroupOf != previous;
}

void MeshGraph::ComputeWeldedNormals(
  const double* points, const PolygonList& polygons, double* normals) const
{
  const std::vector<double> sums = this->WeldedNormalSums(points, polygons, nullptr);
  this->NormalsFromSums(sums.data(), normals);
}

std::vector<double> MeshGraph::WeldedNormalSums(
  const double* points, const PolygonList& polygons, const std::uint8_t* skip) const
{
  std::vector<double> sums(3 * static_cast<std::size_t>(this->WeldCount), 0.0);
  for (std::int64_t c = 0; c < polygons.NumberOfCells; ++c)
  {
    if (!this->PolygonUsable[c] || (skip && skip[c]))
    {
      continue;
    }
    const std::int64_t begin = polygons.Offsets[c];
    const std::int64_t size = polygons.Offsets[c + 1] - begin;
    // Newell's method, relative to the first point for precision far from the origin:
    // twice the area times the unit normal, robust for non-planar polygons.
    const double* origin = points + 3 * polygons.Connectivity[begin];
    double area[3] = { 0.0, 0.0, 0.0 };
    bool finite = true;
    for (std::int64_t k = 0; k < size; ++k)
    {
      const double* a = points + 3 * polygons.Connectivity[begin + k];
      const double* b = points + 3 * polygons.Connectivity[begin + (k + 1) % size];
      const double ax = a[0] - origin[0], ay = a[1] - origin[1], az = a[2] - origin[2];
      const double bx = b[0] - origin[0], by = b[1] - origin[1], bz = b[2] - origin[2];
      area[0] += (ay - by) * (az + bz);
      area[1] += (az - bz) * (ax + bx);
      area[2] += (ax - bx) * (ay + by);
      finite = finite && IsFinite3(a);
    }
    if (!finite || !IsFinite3(area))
    {
      continue;
    }
    for (std::int64_t k = begin; k < begin + size; ++k)
    {
      double* sum =
        sums.data() + 3 * static_cast<std::size_t>(this->WeldGroupOf[polygons.Connectivity[k]]);
      sum[0] += area[0];
      sum[1] += area[1];
      sum[2] += area[2];
    }
  }
  return sums;
}

void MeshGraph::NormalsFromSums(const double* sums, double* normals) const
{
  for (VertexId p = 0; p < this->PointCount; ++p)
  {
    UnitNormal(sums + 3 * static_cast<std::size_t>(this->WeldGroupOf[p]),
      normals + 3 * static_cast<std::int64_t>(p));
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

double MeshGraph::MeanEdgeLength(const double* points) const
{
  const std::pair<double, std::int64_t> edges = this->EdgeLengths(points);
  return edges.second ? edges.first / static_cast<double>(edges.second) : 0.0;
}

std::pair<double, std::int64_t> MeshGraph::EdgeLengths(const double* points) const
{
  double sum = 0.0;
  std::int64_t count = 0;
  for (VertexId p = 0; p < this->PointCount; ++p)
  {
    for (const VertexId* q = this->NeighborsBegin(p); q != this->NeighborsEnd(p); ++q)
    {
      if (*q > p)
      {
        const double* a = points + 3 * static_cast<std::ptrdiff_t>(p);
        const double* b = points + 3 * static_cast<std::ptrdiff_t>(*q);
        const double d[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
        const double length = Length(d);
        if (std::isfinite(length))
        {
          sum += length;
          ++count;
        }
      }
    }
  }
  return { sum, count };
}

bool MeshGraph::SmoothedGroupNormal(const double* previous, VertexId group, double normal[3]) const
{
  const VertexId* begin = this->WeldMembers.data() + this->WeldOffsets[group];
  const VertexId* end = this->WeldMembers.data() + this->WeldOffsets[group + 1];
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
  for (VertexId k = this->WeldOffsets[group]; k < this->WeldOffsets[group + 1]; ++k)
  {
    std::copy(normal, normal + 3, out + 3 * static_cast<std::size_t>(this->WeldMembers[k]));
  }
}

void MeshGraph::SmoothNormals(const double* normals, int rings, double* out) const
{
  const auto n = static_cast<std::size_t>(this->PointCount);
  std::copy(normals, normals + 3 * n, out);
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
