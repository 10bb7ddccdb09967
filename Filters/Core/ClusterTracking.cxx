// SPDX-License-Identifier: BSD-3-Clause
#include "ClusterTracking.h"

#include <algorithm>
#include <cmath>
#include <tuple>

namespace toon
{
namespace
{
/// [begin, end) of cluster c in a member list.
std::pair<std::size_t, std::size_t> Range(
  const std::vector<std::int64_t>& members, const std::vector<std::int64_t>& offsets, std::size_t c)
{
  const auto begin = static_cast<std::size_t>(offsets[c]);
  const auto end =
    c + 1 < offsets.size() ? static_cast<std::size_t>(offsets[c + 1]) : members.size();
  return { begin, end };
}

double Distance(const std::array<double, 3>& a, const std::array<double, 3>& b)
{
  return std::sqrt(
    (a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}
}

std::vector<double> ClusterReach(Coordinates points, const std::vector<std::int64_t>& members,
  const std::vector<std::int64_t>& offsets, const std::vector<std::array<double, 3>>& centers,
  double slide)
{
  std::vector<double> reach(offsets.size(), slide);
  for (std::size_t c = 0; c < offsets.size(); ++c)
  {
    double radius = 0.0;
    const auto range = Range(members, offsets, c);
    for (std::size_t j = range.first; j < range.second; ++j)
    {
      radius = std::max(radius, Distance(points.Get(members[j]), centers[c]));
    }
    reach[c] += radius;
  }
  return reach;
}

void ClusterTracker::OwnerTable::Build(const std::vector<std::int64_t>& members,
  const std::vector<std::int64_t>& offsets, const std::vector<Track>& tracks)
{
  std::size_t capacity = 16;
  while (capacity < 2 * members.size())
  {
    capacity *= 2;
  }
  this->Mask = capacity - 1;
  this->Keys.resize(capacity);
  this->Lights.resize(capacity);
  this->Owner.assign(capacity, -1);
  for (std::size_t t = 0; t < offsets.size(); ++t)
  {
    const auto range = Range(members, offsets, t);
    for (std::size_t j = range.first; j < range.second; ++j)
    {
      const int light = tracks[t].Light;
      std::size_t slot = this->Slot(members[j], light);
      while (this->Owner[slot] >= 0)
      {
        slot = (slot + 1) & this->Mask;
      }
      this->Keys[slot] = members[j];
      this->Lights[slot] = light;
      this->Owner[slot] = static_cast<std::int32_t>(t);
    }
  }
}

std::int32_t ClusterTracker::OwnerTable::Find(std::int64_t key, int light) const
{
  for (std::size_t slot = this->Slot(key, light);; slot = (slot + 1) & this->Mask)
  {
    if (this->Owner[slot] < 0 || (this->Keys[slot] == key && this->Lights[slot] == light))
    {
      return this->Owner[slot];
    }
  }
}

void ClusterTracker::Reset()
{
  this->Tracks.clear();
  this->Members.clear();
  this->Offsets.clear();
  this->NextId = 0;
}

std::vector<TrackState> ClusterTracker::Update(const TrackingInput& input)
{
  const std::vector<std::int64_t>& members = *input.Members;
  const std::vector<std::int64_t>& offsets = *input.Offsets;
  const std::size_t k = offsets.size();
  const std::size_t previous = this->Tracks.size();

  // Which previous track of each light held each point (a light's clusters are disjoint,
  // several lights' may share points), then the overlaps (cluster, track) -> shared
  // points, a cluster at a time, and each track's heir.
  this->Owners.Build(this->Members, this->Offsets, this->Tracks);
  constexpr std::size_t none = static_cast<std::size_t>(-1);
  std::vector<std::size_t> heir(previous, none);
  std::vector<std::int64_t> heirShare(previous, 0);
  std::vector<bool> overlapped(k, false);
  std::vector<std::int64_t> shared(previous, 0);
  std::vector<std::size_t> touched;
  for (std::size_t c = 0; c < k; ++c) // in cluster order: the lower index wins a tie
  {
    const auto range = Range(members, offsets, c);
    for (std::size_t j = range.first; j < range.second; ++j)
    {
      const std::int32_t t = this->Owners.Find(members[j], input.Lights[c]);
      if (t >= 0 && shared[static_cast<std::size_t>(t)]++ == 0)
      {
        touched.push_back(static_cast<std::size_t>(t));
      }
    }
    for (const std::size_t t : touched)
    {
      overlapped[c] = true;
      if (shared[t] > heirShare[t])
      {
        heir[t] = c;
        heirShare[t] = shared[t];
      }
      shared[t] = 0;
    }
    touched.clear();
  }

  std::vector<TrackState> result(k);
  std::vector<bool> matched(k, false);
  for (std::size_t t = 0; t < previous; ++t)
  {
    const std::size_t c = heir[t];
    if (c == none)
    {
      continue;
    }
    const TrackState& candidate = this->Tracks[t].State;
    if (!matched[c] || candidate.Age > result[c].Age ||
      (candidate.Age == result[c].Age && candidate.Id < result[c].Id))
    {
      result[c] = candidate;
      matched[c] = true;
    }
  }
  for (std::size_t c = 0; c < k; ++c)
  {
    if (matched[c])
    {
      ++result[c].Age;
    }
  }

  // Sliding: clusters that overlap nothing, tracks that no cluster overlaps.
  std::vector<std::tuple<double, std::size_t, std::int32_t, std::size_t>> pairs;
  for (std::size_t c = 0; c < k; ++c)
  {
    if (overlapped[c])
    {
      continue;
    }
    for (std::size_t t = 0; t < previous; ++t)
    {
      const Track& track = this->Tracks[t];
      const double d = Distance(input.Centers[c], track.Center);
      if (heirShare[t] == 0 && track.Light == input.Lights[c] &&
        d <= std::max(input.Reach[c], track.Reach))
      {
        pairs.emplace_back(d, c, track.State.Id, t);
      }
    }
  }
  std::sort(pairs.begin(), pairs.end());
  std::vector<bool> slid(previous, false);
  for (const auto& pair : pairs)
  {
    const std::size_t c = std::get<1>(pair);
    const std::size_t t = std::get<3>(pair);
    if (!matched[c] && !slid[t])
    {
      result[c] = this->Tracks[t].State;
      ++result[c].Age;
      matched[c] = true;
      slid[t] = true;
    }
  }
  for (std::size_t c = 0; c < k; ++c)
  {
    if (!matched[c])
    {
      result[c] = TrackState{ this->NextId++, 0 };
    }
  }

  this->Tracks.clear();
  for (std::size_t c = 0; c < k; ++c)
  {
    this->Tracks.push_back({ result[c], input.Centers[c], input.Reach[c], input.Lights[c] });
  }
  this->Members = members;
  this->Offsets = offsets;
  return result;
}

}
