// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file PatternSelection.h
 * @brief Which highlights get a pattern: abstraction for bumpy and noisy surfaces.
 *
 * An illustrator places a few clean, whole shapes, not one per speck of light. The
 * candidates (one per cluster) are taken strongest first, by peak intensity times vertex
 * count (ties: the lower cluster id first), those whose pattern was shown in the last frame
 * before the others (so that the choice does not flicker as the highlights move); a candidate is
 * dropped when it is not Eligible, has fewer than MinimumVertices vertices or covers fewer than
 * MinimumPixelArea pixels on screen (where that is known), when MaximumPatterns are already kept,
 * or when its centre lies closer to a kept one's than Spacing times the sum of their pattern
 * half-sizes (Spacing 1: no two patterns overlap; the stronger highlight keeps its pattern, the
 * weaker shows none). Time O(K log K + K * kept).
 *
 * An eligibility that costs (the pattern's support on the surface) can be given as a
 * function instead, asked only of the candidates that would otherwise be kept, in the
 * order they are taken: the same choice as the candidates' Eligible set beforehand, for
 * the candidates it needs.
 */
#ifndef ToonHighlights_PatternSelection_h
#define ToonHighlights_PatternSelection_h

#include <array>
#include <cstdint>
#include <functional>
#include <vector>

namespace toon
{

struct PatternCandidate
{
  std::array<double, 3> Center{ 0, 0, 0 }; ///< the pattern's centre
  double HalfSize = 0.0;                   ///< the pattern's half-size (its extent)
  double PeakIntensity = 0.0;
  std::int64_t Vertices = 0;
  /// The highlight's area on screen in pixels (< 0: no view known, never dropped by it).
  double PixelArea = -1.0;
  bool Shown = false;   ///< its pattern was shown in the last frame
  bool Eligible = true; ///< false: never kept (the caller's own reason: no room for it)
};

struct SelectionParameters
{
  std::int64_t MinimumVertices = 1;
  double MinimumPixelArea = 0.0;     ///< drop highlights smaller than this on screen (0: off)
  std::int64_t MaximumPatterns = -1; ///< < 0: no limit
  double Spacing = 0.0;              ///< 0: patterns may overlap
};

/// Whether each candidate keeps its pattern (in the candidates' order). `eligible` (when
/// set) is asked, by candidate index, of each candidate that would otherwise be kept, with
/// its centre: it may move it (where the pattern would be shown instead), and the spacing is
/// then weighed again there; the later candidates keep their distance from where it moved.
std::vector<bool> SelectPatterns(const std::vector<PatternCandidate>& candidates,
  const SelectionParameters& parameters,
  const std::function<bool(std::size_t, std::array<double, 3>&)>& eligible = nullptr);

}

#endif
