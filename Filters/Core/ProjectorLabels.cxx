// SPDX-License-Identifier: BSD-3-Clause
#include "ProjectorLabels.h"

#include <algorithm>
#include <numeric>
#include <utility>

namespace toon
{

void PointPolygons::Build(const PolygonList& polygons, std::int64_t numberOfPoints)
{
  const auto n = static_cast<std::size_t>(numberOfPoints);
  this->CellOffsets.assign(1, 0);
  this->CellOffsets.reserve(static_cast<std::size_t>(polygons.NumberOfCells) + 1);
  this->CellPoints.clear();
  this->CellPoints.reserve(static_cast<std::size_t>(
    polygons.NumberOfCells > 0 ? polygons.Offsets[polygons.NumberOfCells] : 0));
  this->PointOffsets.assign(n + 1, 0);
  for (std::int64_t c = 0; c < polygons.NumberOfCells; ++c)
  {
    for (std::int64_t k = polygons.Offsets[c]; k < polygons.Offsets[c + 1]; ++k)
    {
      const std::int64_t p = polygons.Connectivity[k];
      if (p >= 0 && p < numberOfPoints)
      {
        this->CellPoints.push_back(static_cast<std::int32_t>(p));
        ++this->PointOffsets[static_cast<std::size_t>(p) + 1];
      }
    }
    this->CellOffsets.push_back(static_cast<std::int64_t>(this->CellPoints.size()));
  }
  std::partial_sum(
    this->PointOffsets.begin(), this->PointOffsets.end(), this->PointOffsets.begin());
  this->Cells.assign(static_cast<std::size_t>(this->PointOffsets[n]), 0);
  std::vector<std::int64_t> fill(this->PointOffsets.begin(), this->PointOffsets.end() - 1);
  for (std::size_t c = 0; c + 1 < this->CellOffsets.size(); ++c)
  {
    for (std::int64_t k = this->CellOffsets[c]; k < this->CellOffsets[c + 1]; ++k)
    {
      const auto p = static_cast<std::size_t>(this->CellPoints[static_cast<std::size_t>(k)]);
      this->Cells[static_cast<std::size_t>(fill[p]++)] = static_cast<std::int32_t>(c);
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
  for (std::int64_t p : this->Assigned)
  {
    labels[p] = -1.0F;
  }
  std::swap(this->Assigned, this->Reset);
  this->Assigned.clear();
  this->Stages.clear();
  std::uint8_t stage = 0;
  const auto claim = [&](std::int64_t p, std::size_t c)
  {
    if (labels[p] < 0.0F)
    {
      labels[p] = static_cast<float>(c);
      this->Assigned.push_back(p);
      this->Stages.push_back(stage);
    }
  };
  // Points, then rings, in increasing order: a ring point between two clusters takes the
  // lower id; the clusters first, then the fading projectors.
  const std::size_t split = std::min(live, members.size());
  for (const auto& group :
    { std::make_pair(std::size_t{ 0 }, split), std::make_pair(split, members.size()) })
  {
    const std::uint8_t first = stage; // 0 for the clusters, 3 for the fading projectors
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
      for (std::int64_t p : reach[c])
      {
        claim(p, c);
        links.ForEachPointAround(p, [&](std::int64_t q) { claim(q, c); });
      }
    }
    stage = static_cast<std::uint8_t>(first + 3);
  }
}

}
