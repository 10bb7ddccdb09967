// SPDX-License-Identifier: BSD-3-Clause
#include "ProjectorLabels.h"

#include "HugePages.h"

#include <algorithm>
#include <unordered_map>
#include <utility>

namespace toon
{

void PointPolygons::Build(const PolygonList& polygons, std::int64_t numberOfPoints)
{
  this->Polygons = polygons;
  const auto n = static_cast<std::size_t>(numberOfPoints);
  const auto inRange = [numberOfPoints](std::int64_t p) { return p >= 0 && p < numberOfPoints; };
  // Count each point's polygons into PointOffsets[p + 1], turn the counts into the start of
  // the previous point's range, and fill: each point's cursor ends where its range ends.
  ReserveHuge(this->PointOffsets, n + 1);
  this->PointOffsets.assign(n + 1, 0);
  const std::int64_t cells = polygons.NumberOfCells;
  const std::int64_t first = cells > 0 ? polygons.Offsets[0] : 0; // the cells' ranges in a row
  const std::int64_t last = cells > 0 ? polygons.Offsets[cells] : 0;
  this->Triangles = cells > 0;
  for (std::int64_t c = 0; c <= cells && this->Triangles; ++c)
  {
    this->Triangles = polygons.Offsets[c] == 3 * c;
  }
  for (std::int64_t k = first; k < last; ++k)
  {
    const std::int64_t p = polygons.Connectivity[k];
    if (inRange(p))
    {
      ++this->PointOffsets[static_cast<std::size_t>(p) + 1];
    }
  }
  std::int64_t start = 0;
  for (std::size_t p = 1; p <= n; ++p)
  {
    const std::int64_t count = this->PointOffsets[p];
    this->PointOffsets[p] = start;
    start += count;
  }
  ReserveHuge(this->Cells, static_cast<std::size_t>(start));
  this->Cells.assign(static_cast<std::size_t>(start), 0);
  for (std::int64_t c = 0; c < cells; ++c)
  {
    for (std::int64_t k = polygons.Offsets[c]; k < polygons.Offsets[c + 1]; ++k)
    {
      const std::int64_t p = polygons.Connectivity[k];
      if (inRange(p))
      {
        std::int64_t& cursor = this->PointOffsets[static_cast<std::size_t>(p) + 1];
        this->Cells[static_cast<std::size_t>(cursor++)] = static_cast<std::int32_t>(c);
      }
    }
  }
}

void ProjectorLabels::Assign(const PointPolygons& links,
  const std::vector<std::vector<std::int64_t>>& members, float* labels, std::size_t live)
{
  this->Assign(links, members, {}, labels, live);
}

void ProjectorLabels::Assign(const PointPolygons& links,
  const std::vector<std::vector<std::int64_t>>& members,
  const std::vector<std::vector<std::int64_t>>& reach, float* labels, std::size_t live)
{
  this->Assign(links, members, reach, {}, labels, live);
}

void ProjectorLabels::Assign(const PointPolygons& links,
  const std::vector<std::vector<std::int64_t>>& members,
  const std::vector<std::vector<std::int64_t>>& reach,
  const std::vector<std::vector<std::int64_t>>& rings, float* labels, std::size_t live)
{
  this->Assign(links, members, reach, rings, labels, live, Unreached{});
}

void ProjectorLabels::Assign(const PointPolygons& links,
  const std::vector<std::vector<std::int64_t>>& members,
  const std::vector<std::vector<std::int64_t>>& reach,
  const std::vector<std::vector<std::int64_t>>& rings, float* labels, std::size_t live,
  const Unreached& unreached, bool seams)
{
  for (std::int64_t p : this->Assigned)
  {
    labels[p] = -1.0F;
  }
  std::swap(this->Assigned, this->Reset);
  this->Assigned.clear();
  this->Stages.clear();
  this->Others.clear();
  const std::size_t split = std::min(live, members.size());
  // With `unreached`: the first fading claim met at each point a cluster holds (claims go
  // in the order they rank, so the first is the best).
  std::unordered_map<std::int64_t, std::pair<float, std::uint8_t>> beneath;
  std::uint8_t stage = 0;
  const auto claim = [&](std::int64_t p, std::size_t c)
  {
    if (labels[p] < 0.0F)
    {
      labels[p] = static_cast<float>(c);
      this->Assigned.push_back(p);
      if (seams)
      {
        this->Stages.push_back(stage);
      }
    }
    else if (unreached && c >= split && labels[p] < static_cast<float>(split))
    {
      beneath.emplace(p, std::make_pair(static_cast<float>(c), stage));
    }
  };
  std::size_t clustersWrote = 0; // the entries the clusters wrote (they come first)
  // Points, then rings, in increasing order: a ring point between two clusters takes the
  // lower id; the clusters first, then the fading projectors.
  for (const auto& group :
    { std::make_pair(std::size_t{ 0 }, split), std::make_pair(split, members.size()) })
  {
    const std::uint8_t first = stage; // 0 for the clusters, 3 for the fading projectors
    clustersWrote = first == 0 ? 0 : this->Assigned.size();
    for (std::size_t c = group.first; c < group.second; ++c)
    {
      for (std::int64_t p : members[c])
      {
        claim(p, c);
      }
    }
    stage = static_cast<std::uint8_t>(first + 1);
    for (std::size_t c = group.first; c < group.second; ++c)
    {
      for (std::int64_t p : members[c])
      {
        links.ForEachPointAround(p, [&](std::int64_t q) { claim(q, c); });
      }
    }
    stage = static_cast<std::uint8_t>(first + 2);
    for (std::size_t c = group.first; c < std::min(group.second, reach.size()); ++c)
    {
      if (c < rings.size())
      {
        // The ring of reach[c] lies in members[c] (taken above), the ring of members[c]
        // (taken above), reach[c] and rings[c]: claiming the last two claims what is left.
        for (const std::vector<std::int64_t>* list : { &reach[c], &rings[c] })
        {
          for (std::int64_t p : *list)
          {
            claim(p, c);
          }
        }
        continue;
      }
      for (std::int64_t p : reach[c])
      {
        claim(p, c);
        links.ForEachPointAround(p, [&](std::int64_t q) { claim(q, c); });
      }
    }
    stage = static_cast<std::uint8_t>(first + 3);
  }
  if (beneath.empty())
  {
    return;
  }
  if (!seams)
  {
    // Each point on its own: the order does not matter.
    for (const auto& [p, fading] : beneath)
    {
      if (unreached(static_cast<std::size_t>(labels[p]), p))
      {
        labels[p] = fading.first;
      }
    }
    return;
  }
  for (std::size_t k = 0; k < clustersWrote; ++k)
  {
    const std::int64_t p = this->Assigned[k];
    const auto found = beneath.find(p);
    if (found == beneath.end())
    {
      continue;
    }
    const float cluster = labels[p];
    if (unreached(static_cast<std::size_t>(cluster), p))
    {
      this->Others.push_back({ k, cluster, this->Stages[k] });
      labels[p] = found->second.first;
      this->Stages[k] = found->second.second;
    }
    else
    {
      this->Others.push_back({ k, found->second.first, found->second.second });
    }
  }
}

}
