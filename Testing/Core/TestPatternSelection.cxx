// SPDX-License-Identifier: BSD-3-Clause
// Pattern selection by hand: the strongest first, each limit exactly, spacing between kept
// patterns only.
#include "PatternSelection.h"

#include <gtest/gtest.h>

namespace
{
toon::PatternCandidate At(double x, double halfSize, double peak, std::int64_t vertices)
{
  toon::PatternCandidate candidate;
  candidate.Center = { x, 0.0, 0.0 };
  candidate.HalfSize = halfSize;
  candidate.PeakIntensity = peak;
  candidate.Vertices = vertices;
  return candidate;
}
}

TEST(PatternSelection, EveryLimitExactly)
{
  // Scores (peak x vertices): 10, 40, 5, 40, 1.
  const std::vector<toon::PatternCandidate> candidates = { At(0, 1, 1.0, 10), At(10, 1, 2.0, 20),
    At(20, 1, 1.0, 5), At(30, 1, 1.0, 40), At(40, 1, 1.0, 1) };
  toon::SelectionParameters parameters;
  EXPECT_EQ(toon::SelectPatterns(candidates, parameters),
    std::vector<bool>({ true, true, true, true, true }));
  // The two strongest (a tie of 40: the lower id first, then the other).
  parameters.MaximumPatterns = 2;
  EXPECT_EQ(toon::SelectPatterns(candidates, parameters),
    std::vector<bool>({ false, true, false, true, false }));
  parameters.MaximumPatterns = 3;
  EXPECT_EQ(toon::SelectPatterns(candidates, parameters),
    std::vector<bool>({ true, true, false, true, false }));
  parameters.MaximumPatterns = 0;
  EXPECT_EQ(toon::SelectPatterns(candidates, parameters), std::vector<bool>(5, false));
  // At least 10 vertices, no limit.
  parameters.MaximumPatterns = -1;
  parameters.MinimumVertices = 10;
  EXPECT_EQ(toon::SelectPatterns(candidates, parameters),
    std::vector<bool>({ true, true, false, true, false }));
}

TEST(PatternSelection, SpacingKeepsTheStrongerOfTwoOverlappingPatterns)
{
  // 0 and 1 overlap (distance 1.5 < 1 + 1); 2 is far. 1 is stronger.
  const std::vector<toon::PatternCandidate> candidates = { At(0, 1, 1.0, 10), At(1.5, 1, 1.0, 20),
    At(9, 1, 1.0, 1) };
  toon::SelectionParameters parameters;
  parameters.Spacing = 1.0;
  EXPECT_EQ(toon::SelectPatterns(candidates, parameters), std::vector<bool>({ false, true, true }));
  // Spacing 0.5: 1.5 >= 0.5 x 2, both stay.
  parameters.Spacing = 0.5;
  EXPECT_EQ(toon::SelectPatterns(candidates, parameters), std::vector<bool>({ true, true, true }));
  // A dropped candidate does not push others away: 0 is crowded by 1, and 3 (near 0 only)
  // stays.
  const std::vector<toon::PatternCandidate> chain = { At(0, 1, 1.0, 10), At(1.5, 1, 1.0, 20),
    At(-1.6, 1, 1.0, 5) };
  parameters.Spacing = 1.0;
  EXPECT_EQ(toon::SelectPatterns(chain, parameters), std::vector<bool>({ false, true, true }));
}

TEST(PatternSelection, PatternsShownLastFrameComeFirst)
{
  // 1 is stronger, but 0 was shown in the last frame: 0 keeps its pattern.
  std::vector<toon::PatternCandidate> candidates = { At(0, 1, 1.0, 10), At(1.5, 1, 1.0, 20) };
  candidates[0].Shown = true;
  toon::SelectionParameters parameters;
  parameters.Spacing = 1.0;
  EXPECT_EQ(toon::SelectPatterns(candidates, parameters), std::vector<bool>({ true, false }));
  parameters.Spacing = 0.0;
  parameters.MaximumPatterns = 1;
  EXPECT_EQ(toon::SelectPatterns(candidates, parameters), std::vector<bool>({ true, false }));
  // Both shown: the score decides.
  candidates[1].Shown = true;
  EXPECT_EQ(toon::SelectPatterns(candidates, parameters), std::vector<bool>({ false, true }));
}

TEST(PatternSelection, MinimumPixelAreaOnlyWhereTheAreaIsKnown)
{
  std::vector<toon::PatternCandidate> candidates = { At(0, 1, 1.0, 10), At(10, 1, 1.0, 10),
    At(20, 1, 1.0, 10) };
  candidates[0].PixelArea = 50.0;
  candidates[1].PixelArea = 49.0; // just below
  // candidates[2]: no view known (-1), never dropped by the area.
  toon::SelectionParameters parameters;
  parameters.MinimumPixelArea = 50.0;
  EXPECT_EQ(toon::SelectPatterns(candidates, parameters), std::vector<bool>({ true, false, true }));
  parameters.MinimumPixelArea = 0.0;
  EXPECT_EQ(toon::SelectPatterns(candidates, parameters), std::vector<bool>(3, true));
}

// An eligibility given as a function chooses as the same eligibility set beforehand, and is
// asked only of the candidates that pass every other test (the support raster it stands for
// is the costly part of a frame). Oracle: the eager selection; random candidates with every
// limit in play.
TEST(PatternSelection, EligibilityAskedLazilyChoosesTheSameAndOnlyWhereItDecides)
{
  std::uint64_t state = 12345;
  const auto next = [&state]()
  {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<double>(state >> 11) / 9007199254740992.0; // [0, 1)
  };
  for (int round = 0; round < 200; ++round)
  {
    const auto count = static_cast<std::size_t>(1 + 40 * next());
    std::vector<toon::PatternCandidate> candidates;
    std::vector<bool> eligible;
    for (std::size_t c = 0; c < count; ++c)
    {
      candidates.push_back(
        At(20.0 * next(), 0.2 + next(), next(), static_cast<std::int64_t>(1 + 20 * next())));
      candidates.back().PixelArea = next() < 0.2 ? -1.0 : 100.0 * next();
      candidates.back().Shown = next() < 0.3;
      eligible.push_back(next() < 0.6);
    }
    toon::SelectionParameters parameters;
    parameters.MinimumVertices = round % 3;
    parameters.MinimumPixelArea = round % 2 == 0 ? 10.0 : 0.0;
    parameters.MaximumPatterns = round % 4 == 0 ? -1 : static_cast<std::int64_t>(round % 7);
    parameters.Spacing = round % 5 == 0 ? 0.0 : 1.0;
    std::vector<toon::PatternCandidate> eager = candidates;
    for (std::size_t c = 0; c < count; ++c)
    {
      eager[c].Eligible = eligible[c];
    }
    const std::vector<bool> expected = toon::SelectPatterns(eager, parameters);
    // Asked of a candidate only when it would be kept were it eligible: the eager
    // selection with it alone made eligible keeps it.
    std::vector<int> asked(count, 0);
    const std::vector<bool> lazy = toon::SelectPatterns(candidates, parameters,
      [&](std::size_t c, std::array<double, 3>&)
      {
        ++asked[c];
        std::vector<toon::PatternCandidate> probe = eager;
        probe[c].Eligible = true;
        EXPECT_TRUE(toon::SelectPatterns(probe, parameters)[c]) << "round " << round;
        return eligible[c];
      });
    EXPECT_EQ(lazy, expected) << "round " << round;
    int questions = 0;
    for (std::size_t c = 0; c < count; ++c)
    {
      EXPECT_LE(asked[c], 1) << "round " << round;
      EXPECT_TRUE(asked[c] == 1 || !expected[c]) << "round " << round; // each kept one asked
      questions += asked[c];
    }
    EXPECT_LE(questions, static_cast<int>(count));
  }
}

// A candidate the eligibility moves (SupportShift) keeps its distance where it moved, by hand:
// half-sizes 1, spacing 1 (centres at least 2 apart). A at 0 (the strongest), B at 2.5 moved
// to 1.5 (crowded there: dropped), C at 5 moved to 4 (kept) and D at 6.5 (2.5 from C's
// place, 1.5 from where C was: kept, because it is C's new place that counts).
TEST(PatternSelection, AMovedCandidateIsSpacedWhereItMoved)
{
  const std::vector<toon::PatternCandidate> candidates = { At(0.0, 1.0, 1.0, 40),
    At(2.5, 1.0, 1.0, 30), At(5.0, 1.0, 1.0, 20), At(6.5, 1.0, 1.0, 10) };
  toon::SelectionParameters parameters;
  parameters.Spacing = 1.0;
  EXPECT_EQ(
    toon::SelectPatterns(candidates, parameters), std::vector<bool>({ true, true, true, false }))
    << "unmoved: D is 1.5 from C";
  const std::vector<double> moves = { 0.0, -1.0, -1.0, 0.0 };
  EXPECT_EQ(toon::SelectPatterns(candidates, parameters,
              [&](std::size_t c, std::array<double, 3>& at)
              {
                at[0] += moves[c];
                return true;
              }),
    std::vector<bool>({ true, false, true, true }));
}
