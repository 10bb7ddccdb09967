// SPDX-License-Identifier: BSD-3-Clause
#include "PieceMerge.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numeric>
#include <utility>

namespace toon
{

PointKey PointKey::Of(const double* x)
{
  PointKey key;
  for (std::size_t i = 0; i < 3; ++i)
  {
    const double value = x[i] + 0.0; // -0 becomes +0: the welding compares values
    std::memcpy(&key.Bits[i], &value, sizeof(value));
  }
  return key;
}

void PointKey::Coordinates(double* x) const
{
  for (std::size_t i = 0; i < 3; ++i)
  {
    std::memcpy(x + i, &this->Bits[i], sizeof(double));
  }
}

std::int64_t RankOrderKey(int rank, std::int64_t localId)
{
  return (static_cast<std::int64_t>(rank) << 40) + localId;
}

namespace
{
struct UnionFind
{
  std::vector<std::int64_t> Parent;

  explicit UnionFind(std::int64_t n)
    : Parent(static_cast<std::size_t>(n))
  {
    std::iota(this->Parent.begin(), this->Parent.end(), 0);
  }

  std::int64_t Find(std::int64_t a)
  {
    while (this->Parent[a] != a)
    {
      this->Parent[a] = this->Parent[this->Parent[a]];
      a = this->Parent[a];
    }
    return a;
  }

  /// The smaller root stays: the result does not depend on the order of the unions.
  void Join(std::int64_t a, std::int64_t b)
  {
    a = this->Find(a);
    b = this->Find(b);
    if (a != b)
    {
      this->Parent[std::max(a, b)] = std::min(a, b);
    }
  }
};

/// A global cluster being summed.
struct Accumulator
{
  GlobalCluster Cluster;
  bool HasOrigin = false;
  double Origin[3] = { 0.0, 0.0, 0.0 };
  double Offset[3] = { 0.0, 0.0, 0.0 };
  double Normal[3] = { 0.0, 0.0, 0.0 };
  double PeakNormal[3] = { 0.0, 0.0, 0.0 };
  std::int64_t FirstOrder = -1;

  /// `count` points at `origin` + `offset` / `count` on average.
  void AddPositions(std::int64_t count, const double* origin, const double* offset)
  {
    if (!this->HasOrigin)
    {
      std::copy(origin, origin + 3, this->Origin);
      this->HasOrigin = true;
    }
    for (int j = 0; j < 3; ++j)
    {
      this->Offset[j] += static_cast<double>(count) * (origin[j] - this->Origin[j]) + offset[j];
    }
    this->Cluster.VertexCount += count;
  }

  void AddPeak(
    double intensity, std::int64_t order, int rank, std::int64_t localId, const double* normal)
  {
    GlobalCluster& c = this->Cluster;
    if (c.PeakOrder < 0 || intensity > c.PeakIntensity ||
      (intensity == c.PeakIntensity && order < c.PeakOrder))
    {
      c.PeakIntensity = intensity;
      c.PeakOrder = order;
      c.PeakRank = rank;
      c.PeakLocalId = localId;
      std::copy(normal, normal + 3, this->PeakNormal);
    }
  }

  void AddFirst(std::int64_t order)
  {
    this->FirstOrder = this->FirstOrder < 0 ? order : std::min(this->FirstOrder, order);
  }

  /// The table entry, as HighlightClusterSearch makes it.
  GlobalCluster Finish() const
  {
    GlobalCluster c = this->Cluster;
    const auto count = static_cast<double>(c.VertexCount);
    for (int j = 0; j < 3; ++j)
    {
      c.Center[j] = this->Origin[j] + this->Offset[j] / count;
    }
    const double* normal = this->Normal;
    double length =
      std::sqrt(normal[0] * normal[0] + normal[1] * normal[1] + normal[2] * normal[2]);
    if (!(length > 1e-9 * count))
    {
      normal = this->PeakNormal;
      length = std::sqrt(normal[0] * normal[0] + normal[1] * normal[1] + normal[2] * normal[2]);
    }
    for (int j = 0; j < 3; ++j)
    {
      c.MeanNormal[j] = length > 0.0 ? normal[j] / length : 0.0;
    }
    return c;
  }
};

/// A shared member and the piece it came from.
struct SharedRef
{
  const SharedMember* Member;
  int Rank;
};
}

MergedClusters MergePieces(const std::vector<PieceClusters>& pieces)
{
  const auto ranks = static_cast<int>(pieces.size());
  std::vector<std::int64_t> firstNode(static_cast<std::size_t>(ranks) + 1, 0);
  std::vector<SharedRef> shared;
  for (int r = 0; r < ranks; ++r)
  {
    firstNode[r + 1] = firstNode[r] + static_cast<std::int64_t>(pieces[r].Parts.size());
    for (const SharedMember& member : pieces[r].Shared)
    {
      shared.push_back({ &member, r });
    }
  }
  const auto nodeOf = [&](const SharedRef& ref)
  { return firstNode[ref.Rank] + ref.Member->Cluster; };
  const auto lightOf = [&](const SharedRef& ref)
  { return pieces[ref.Rank].Parts[ref.Member->Cluster].Light; };

  // Parts holding the same point join (per light); the lowest rank holding it counts it.
  std::stable_sort(shared.begin(), shared.end(),
    [](const SharedRef& a, const SharedRef& b) {
      return a.Member->Key < b.Member->Key || (a.Member->Key == b.Member->Key && a.Rank < b.Rank);
    });
  UnionFind groups(firstNode[ranks]);
  std::vector<std::uint8_t> counted(shared.size(), 0);
  for (std::size_t begin = 0; begin < shared.size();)
  {
    std::size_t end = begin;
    while (end < shared.size() && shared[end].Member->Key == shared[begin].Member->Key)
    {
      ++end;
    }
    for (std::size_t k = begin; k < end; ++k)
    {
      counted[k] = shared[k].Rank == shared[begin].Rank ? 1 : 0;
      for (std::size_t j = begin; j < k; ++j)
      {
        if (lightOf(shared[j]) == lightOf(shared[k]))
        {
          groups.Join(nodeOf(shared[j]), nodeOf(shared[k]));
          break;
        }
      }
    }
    begin = end;
  }

  // Sums per group: the parts in node order, then the counted shared points in key order.
  std::vector<Accumulator> sums(static_cast<std::size_t>(firstNode[ranks]));
  for (int r = 0; r < ranks; ++r)
  {
    for (std::size_t c = 0; c < pieces[r].Parts.size(); ++c)
    {
      const ClusterPart& part = pieces[r].Parts[c];
      Accumulator& sum = sums[groups.Find(firstNode[r] + static_cast<std::int64_t>(c))];
      sum.Cluster.Light = part.Light;
      if (part.Count == 0)
      {
        continue;
      }
      sum.AddPositions(part.Count, part.Origin, part.Offset);
      for (int j = 0; j < 3; ++j)
      {
        sum.Normal[j] += part.NormalSum[j];
      }
      sum.AddPeak(part.PeakIntensity, part.PeakOrder, r, part.PeakLocalId, part.PeakNormal);
      sum.AddFirst(part.FirstOrder);
    }
  }
  for (std::size_t k = 0; k < shared.size(); ++k)
  {
    if (!counted[k])
    {
      continue;
    }
    const SharedMember& member = *shared[k].Member;
    Accumulator& sum = sums[groups.Find(nodeOf(shared[k]))];
    double x[3];
    member.Key.Coordinates(x);
    const double none[3] = { 0.0, 0.0, 0.0 };
    sum.AddPositions(1, x, none);
    for (int j = 0; j < 3; ++j)
    {
      sum.Normal[j] += member.Normal[j];
    }
    sum.AddPeak(member.Intensity, member.Order, shared[k].Rank, member.LocalId, member.Normal);
    sum.AddFirst(member.Order);
  }

  // Light order, then the smallest order key.
  std::vector<std::int64_t> roots;
  for (std::int64_t node = 0; node < firstNode[ranks]; ++node)
  {
    if (groups.Find(node) == node)
    {
      roots.push_back(node);
    }
  }
  std::sort(roots.begin(), roots.end(),
    [&](std::int64_t a, std::int64_t b)
    {
      const Accumulator& x = sums[a];
      const Accumulator& y = sums[b];
      return x.Cluster.Light != y.Cluster.Light ? x.Cluster.Light < y.Cluster.Light
                                                : x.FirstOrder < y.FirstOrder;
    });
  MergedClusters merged;
  std::vector<std::int32_t> globalOfRoot(sums.size(), -1);
  for (std::size_t id = 0; id < roots.size(); ++id)
  {
    merged.Clusters.push_back(sums[roots[id]].Finish());
    globalOfRoot[roots[id]] = static_cast<std::int32_t>(id);
  }
  merged.GlobalOf.resize(static_cast<std::size_t>(ranks));
  for (int r = 0; r < ranks; ++r)
  {
    for (std::int64_t node = firstNode[r]; node < firstNode[r + 1]; ++node)
    {
      merged.GlobalOf[r].push_back(globalOfRoot[groups.Find(node)]);
    }
  }
  return merged;
}

std::vector<std::vector<ClusterPoint>> WholeClusters(
  const std::vector<std::vector<ClusterPoint>>& pieces, std::size_t clusters)
{
  // Every point by cluster, position and rank: a position's entries from its lowest rank.
  struct Entry
  {
    PointKey Key;
    std::int32_t Cluster;
    std::uint32_t Rank;
    const ClusterPoint* Point;
  };
  std::vector<Entry> entries;
  std::size_t total = 0;
  for (const std::vector<ClusterPoint>& piece : pieces)
  {
    total += piece.size();
  }
  entries.reserve(total);
  for (std::size_t r = 0; r < pieces.size(); ++r)
  {
    for (const ClusterPoint& point : pieces[r])
    {
      if (point.Cluster >= 0 && static_cast<std::size_t>(point.Cluster) < clusters)
      {
        entries.push_back(
          { PointKey::Of(point.X), point.Cluster, static_cast<std::uint32_t>(r), &point });
      }
    }
  }
  const auto less = [](const Entry& a, const Entry& b)
  {
    if (a.Cluster != b.Cluster)
    {
      return a.Cluster < b.Cluster;
    }
    if (!(a.Key == b.Key))
    {
      return a.Key < b.Key;
    }
    return a.Rank != b.Rank ? a.Rank < b.Rank : a.Point < b.Point;
  };
  std::sort(entries.begin(), entries.end(), less);
  std::vector<std::vector<ClusterPoint>> whole(clusters);
  std::uint32_t lowest = 0; // the first rank of the current position's entries
  for (std::size_t k = 0; k < entries.size(); ++k)
  {
    const Entry& entry = entries[k];
    if (k == 0 || entries[k - 1].Cluster != entry.Cluster || !(entries[k - 1].Key == entry.Key))
    {
      lowest = entry.Rank;
    }
    if (entry.Rank == lowest)
    {
      whole[static_cast<std::size_t>(entry.Cluster)].push_back(*entry.Point);
    }
  }
  for (std::vector<ClusterPoint>& list : whole)
  {
    std::stable_sort(list.begin(), list.end(),
      [](const ClusterPoint& a, const ClusterPoint& b) { return a.Order < b.Order; });
  }
  return whole;
}

std::vector<double> SumSharedNormals(const std::vector<std::vector<PointKey>>& keys,
  const std::vector<std::vector<double>>& sums, int rank)
{
  const std::vector<PointKey>& mine = keys[rank];
  std::vector<std::size_t> order(mine.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(
    order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return mine[a] < mine[b]; });
  std::vector<double> totals(3 * mine.size(), 0.0);
  for (std::size_t r = 0; r < keys.size(); ++r)
  {
    for (std::size_t k = 0; k < keys[r].size(); ++k)
    {
      const auto found = std::lower_bound(order.begin(), order.end(), keys[r][k],
        [&](std::size_t a, const PointKey& key) { return mine[a] < key; });
      if (found == order.end() || !(mine[*found] == keys[r][k]))
      {
        continue;
      }
      for (std::size_t j = 0; j < 3; ++j)
      {
        totals[3 * *found + j] += sums[r][3 * k + j];
      }
    }
  }
  return totals;
}

}
