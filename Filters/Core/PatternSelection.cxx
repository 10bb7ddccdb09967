// SPDX-License-Identifier: BSD-3-Clause
#include "PatternSelection.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace toon
{

std::vector<bool> SelectPatterns(const std::vector<PatternCandidate>& candidates,
  const SelectionParameters& parameters, const std::function<bool(std::size_t)>& eligible)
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
    const bool crowded = parameters.Spacing > 0.0 &&
      std::any_of(chosen.begin(), chosen.end(),
        [&](std::size_t k)
        {
          const PatternCandidate& other = candidates[k];
          const double reach = parameters.Spacing * (candidate.HalfSize + other.HalfSize);
          const double dx = candidate.Center[0] - other.Center[0];
          const double dy = candidate.Center[1] - other.Center[1];
          const double dz = candidate.Center[2] - other.Center[2];
          return dx * dx + dy * dy + dz * dz < reach * reach;
        });
    if (!crowded && (!eligible || eligible(c)))
    {
      kept[c] = true;
      chosen.push_back(c);
    }
  }
  return kept;
}

}
