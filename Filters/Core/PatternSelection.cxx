// SPDX-License-Identifier: BSD-3-Clause
#include "PatternSelection.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace toon
{

std::vector<bool> SelectPatterns(const std::vector<PatternCandidate>& candidates,
  const SelectionParameters& parameters,
  const std::function<bool(std::size_t, std::array<double, 3>&)>& eligible)
{
  std::vector<std::size_t> order(candidates.size());
  std::iota(order.begin(), order.end(), std::size_t{ 0 });
  const auto score = [&](std::size_t c)
  { return candidates[c].PeakIntensity * static_cast<double>(candidates[c].Vertices); };
  std::stable_sort(order.begin(), order.end(),
    [&](std::size_t a, std::size_t b)
    {
      if (candidates[a].Shown != candidates[b].Shown)
      {
        return candidates[a].Shown;
      }
      return score(a) > score(b);
    });
  std::vector<bool> kept(candidates.size(), false);
  std::vector<std::size_t> chosen;
  std::vector<std::array<double, 3>> centers; // of the chosen, where they are shown
  const auto crowded = [&](const PatternCandidate& candidate, const std::array<double, 3>& at)
  {
    if (!(parameters.Spacing > 0.0))
    {
      return false;
    }
    for (std::size_t i = 0; i < chosen.size(); ++i)
    {
      const double reach =
        parameters.Spacing * (candidate.HalfSize + candidates[chosen[i]].HalfSize);
      const double dx = at[0] - centers[i][0];
      const double dy = at[1] - centers[i][1];
      const double dz = at[2] - centers[i][2];
      if (dx * dx + dy * dy + dz * dz < reach * reach)
      {
        return true;
      }
    }
    return false;
  };
  for (std::size_t c : order)
  {
    const PatternCandidate& candidate = candidates[c];
    if (!candidate.Eligible || candidate.Vertices < parameters.MinimumVertices ||
      (candidate.PixelArea >= 0.0 && candidate.PixelArea < parameters.MinimumPixelArea) ||
      (parameters.MaximumPatterns >= 0 &&
        static_cast<std::int64_t>(chosen.size()) >= parameters.MaximumPatterns))
    {
      continue;
    }
    std::array<double, 3> at = candidate.Center;
    if (crowded(candidate, at) || (eligible && !eligible(c, at)) ||
      (at != candidate.Center && crowded(candidate, at)))
    {
      continue;
    }
    kept[c] = true;
    chosen.push_back(c);
    centers.push_back(at);
  }
  return kept;
}

}
