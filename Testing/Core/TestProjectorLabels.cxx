// SPDX-License-Identifier: BSD-3-Clause
// Projector labels on a strip of four quads, by hand: each cluster's points, then the ring
// of polygons around them, the lower cluster winning a shared ring point; only what the
// previous frame wrote is reset.
#include "ProjectorLabels.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <vector>

namespace
{
//  0---1---2---3---4
//  |   |   |   |   |
//  5---6---7---8---9     quads q0..q3 left to right, plus a triangle (4, 9, 10) and a
//                        polygon naming point 99, which the mesh does not have.
struct Strip
{
  std::vector<std::int64_t> Offsets = { 0, 4, 8, 12, 16, 19, 22 };
  std::vector<std::int64_t> Connectivity = { 0, 5, 6, 1, 1, 6, 7, 2, 2, 7, 8, 3, 3, 8, 9, 4, 4, 9,
    10, 10, 99, 9 };
  toon::PolygonList List() const { return { this->Offsets.data(), this->Connectivity.data(), 6 }; }
};

std::vector<float> Labels(const std::vector<std::pair<std::vector<int>, float>>& set, int n)
{
  std::vector<float> labels(static_cast<std::size_t>(n), -1.0F);
  for (const auto& group : set)
  {
    for (int p : group.first)
    {
      labels[static_cast<std::size_t>(p)] = group.second;
    }
  }
  return labels;
}
}

TEST(ProjectorLabels, ClusterThenItsRing)
{
  const Strip strip;
  toon::PointPolygons links;
  links.Build(strip.List(), 11);
  EXPECT_EQ(links.NumberOfPoints(), 11);
  std::vector<float> labels(11, -1.0F);
  toon::ProjectorLabels writer;

  // Cluster 0 = {0}: quad q0 gives 1, 5, 6.
  writer.Assign(links, { { 0 } }, labels.data());
  EXPECT_EQ(labels, Labels({ { { 0, 1, 5, 6 }, 0.0F } }, 11));

  // Next frame: cluster 0 = {2}, cluster 1 = {3}. Point 0's old label is reset. q1 and q2
  // (around 2) go to 0 first; q3 (around 3, not 2) gives 4, 9 to cluster 1; 8 and 7 are 0's.
  writer.Assign(links, { { 2 }, { 3 } }, labels.data());
  EXPECT_EQ(labels, Labels({ { { 1, 2, 6, 7, 8 }, 0.0F }, { { 3, 4, 9 }, 1.0F } }, 11));

  // Cluster 0 = {9}: q3 and the triangle (4, 9, 10); the polygon naming 99 gives 10 only.
  writer.Assign(links, { { 9 } }, labels.data());
  EXPECT_EQ(labels, Labels({ { { 3, 4, 8, 9, 10 }, 0.0F } }, 11));

  // No cluster: everything back to -1.
  writer.Assign(links, {}, labels.data());
  EXPECT_EQ(labels, std::vector<float>(11, -1.0F));
}

TEST(ProjectorLabels, ForgetLeavesANewArrayAlone)
{
  const Strip strip;
  toon::PointPolygons links;
  links.Build(strip.List(), 11);
  toon::ProjectorLabels writer;
  std::vector<float> first(11, -1.0F);
  writer.Assign(links, { { 0, 1 } }, first.data());
  // A new array (the filter handed the old one downstream): a sentinel where the old frame
  // wrote shows the reset does not touch it.
  std::vector<float> second(11, -1.0F);
  second[0] = 5.0F;
  writer.Forget();
  writer.Assign(links, { { 4 } }, second.data());
  EXPECT_EQ(second[0], 5.0F);
  EXPECT_EQ(second[4], 0.0F);
  EXPECT_EQ(second[10], 0.0F);
}

TEST(ProjectorLabels, ReachAfterEveryRing)
{
  const Strip strip;
  toon::PointPolygons links;
  links.Build(strip.List(), 11);
  toon::ProjectorLabels writer;
  std::vector<float> labels(11, -1.0F);
  // Cluster 0 = {0} reaches point 3 (a pattern drawn whole beyond its highlight); cluster
  // 1 = {4}. 0's ring is 1, 5, 6; 1's ring (q3, the triangle) is 3, 8, 9, 10: the rings
  // come first, so 0's reach takes 2 and 7 (around 3) but not 3 itself.
  writer.Assign(links, { { 0 }, { 4 } }, { { 3 }, {} }, labels.data());
  EXPECT_EQ(labels, Labels({ { { 0, 1, 2, 5, 6, 7 }, 0.0F }, { { 3, 4, 8, 9, 10 }, 1.0F } }, 11));
  // Without the second cluster the reach and its ring are 0's; the next frame resets them.
  writer.Assign(links, { { 0 } }, { { 3 } }, labels.data());
  EXPECT_EQ(labels, Labels({ { { 0, 1, 2, 3, 4, 5, 6, 7, 8, 9 }, 0.0F } }, 11));
  writer.Assign(links, { { 0 } }, labels.data());
  EXPECT_EQ(labels, Labels({ { { 0, 1, 5, 6 }, 0.0F } }, 11));
}

TEST(ProjectorLabels, LinksReadTheListTheyWereRebound)
{
  // The links view the polygon list (no copy). A time step's new cell arrays of the same
  // connectivity are rebound; the old storage may then be gone (here: overwritten).
  Strip original;
  toon::PointPolygons links;
  links.Build(original.List(), 11);
  const Strip moved;
  links.Rebind(moved.List());
  std::fill(original.Connectivity.begin(), original.Connectivity.end(), 0);
  std::vector<float> labels(11, -1.0F);
  toon::ProjectorLabels writer;
  writer.Assign(links, { { 0 } }, labels.data());
  EXPECT_EQ(labels, Labels({ { { 0, 1, 5, 6 }, 0.0F } }, 11));
  std::vector<std::vector<std::int64_t>> around;
  links.ForEachPolygonAround(9,
    [&](const std::int64_t* begin, const std::int64_t* end) { around.emplace_back(begin, end); });
  const std::vector<std::vector<std::int64_t>> expected = { { 3, 8, 9, 4 }, { 4, 9, 10 },
    { 10, 99, 9 } };
  EXPECT_EQ(around, expected) << "as listed, 99 included: the caller skips it";
}

// Given the rings of the reach (what a flood from the cluster meets outside its frustum),
// Assign claims the same points in the same stages as when it walks the polygons around
// every reach point: on a grid of quads and triangles, over random clusters (live and
// fading), random reaches grown from them, and frames that follow each other.
TEST(ProjectorLabels, RingsGivenAreRingsWalked)
{
  constexpr int Side = 40; // points per row
  std::vector<std::int64_t> offsets = { 0 };
  std::vector<std::int64_t> connectivity;
  for (int y = 0; y + 1 < Side; ++y)
  {
    for (int x = 0; x + 1 < Side; ++x)
    {
      const std::int64_t a = y * Side + x;
      if ((x + y) % 3 == 0) // two triangles
      {
        connectivity.insert(
          connectivity.end(), { a, a + 1, a + Side + 1, a, a + Side + 1, a + Side });
        offsets.push_back(offsets.back() + 3);
        offsets.push_back(offsets.back() + 3);
      }
      else
      {
        connectivity.insert(connectivity.end(), { a, a + 1, a + Side + 1, a + Side });
        offsets.push_back(offsets.back() + 4);
      }
    }
  }
  const std::int64_t n = std::int64_t{ Side } * Side;
  toon::PointPolygons links;
  links.Build(
    { offsets.data(), connectivity.data(), static_cast<std::int64_t>(offsets.size() - 1) }, n);
  std::uint64_t state = 12345;
  const auto next = [&state](std::uint64_t bound)
  {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return (state >> 33U) % bound;
  };
  toon::ProjectorLabels walked;
  toon::ProjectorLabels given;
  std::vector<float> walkedLabels(static_cast<std::size_t>(n), -1.0F);
  std::vector<float> givenLabels(static_cast<std::size_t>(n), -1.0F);
  for (int frame = 0; frame < 60; ++frame)
  {
    const std::size_t count = 1 + next(6);
    const std::size_t live = next(count + 1);
    std::vector<std::vector<std::int64_t>> members(count);
    std::vector<std::vector<std::int64_t>> reach(count);
    std::vector<std::vector<std::int64_t>> rings(count);
    for (std::size_t c = 0; c < count; ++c)
    {
      // A cluster: a random point and some of its neighbours.
      std::vector<char> mark(static_cast<std::size_t>(n), 0);
      const auto seed = static_cast<std::int64_t>(next(static_cast<std::uint64_t>(n)));
      members[c].push_back(seed);
      mark[static_cast<std::size_t>(seed)] = 1;
      links.ForEachPointAround(seed,
        [&](std::int64_t q)
        {
          if (mark[static_cast<std::size_t>(q)] == 0 && next(2) == 0)
          {
            mark[static_cast<std::size_t>(q)] = 1;
            members[c].push_back(q);
          }
        });
      // Its reach: a flood from it through a random "frustum" (a random half of the points
      // within a box), or none (a hidden pattern); the ring: what the flood met outside.
      if (next(4) != 0)
      {
        const std::int64_t x0 = seed % Side - static_cast<std::int64_t>(next(8));
        const std::int64_t y0 = seed / Side - static_cast<std::int64_t>(next(8));
        const auto inside = [&](std::int64_t q)
        {
          const std::int64_t x = q % Side - x0;
          const std::int64_t y = q / Side - y0;
          return x >= 0 && y >= 0 && x < 14 && y < 14 && (q * 7 + frame) % 5 != 0;
        };
        std::vector<std::int64_t> front = members[c];
        while (!front.empty())
        {
          const std::int64_t p = front.back();
          front.pop_back();
          links.ForEachPointAround(p,
            [&](std::int64_t q)
            {
              char& m = mark[static_cast<std::size_t>(q)];
              if (m == 0)
              {
                m = inside(q) ? 1 : 2;
                (m == 1 ? reach[c] : rings[c]).push_back(q);
                if (m == 1)
                {
                  front.push_back(q);
                }
              }
            });
        }
      }
      else
      {
        // No reach: the ring of the cluster alone.
        for (std::int64_t p : members[c])
        {
          links.ForEachPointAround(p,
            [&](std::int64_t q)
            {
              if (mark[static_cast<std::size_t>(q)] == 0)
              {
                mark[static_cast<std::size_t>(q)] = 2;
                rings[c].push_back(q);
              }
            });
        }
      }
    }
    walked.Assign(links, members, reach, walkedLabels.data(), live);
    given.Assign(links, members, reach, rings, givenLabels.data(), live);
    ASSERT_EQ(walkedLabels, givenLabels) << "frame " << frame;
    // The same entries, claimed in the same stages.
    std::vector<std::pair<std::int64_t, std::uint8_t>> a;
    std::vector<std::pair<std::int64_t, std::uint8_t>> b;
    for (std::size_t k = 0; k < walked.Written().size(); ++k)
    {
      a.emplace_back(walked.Written()[k], walked.WrittenStages()[k]);
    }
    for (std::size_t k = 0; k < given.Written().size(); ++k)
    {
      b.emplace_back(given.Written()[k], given.WrittenStages()[k]);
    }
    std::sort(a.begin(), a.end());
    std::sort(b.begin(), b.end());
    ASSERT_EQ(a, b) << "frame " << frame;
    EXPECT_FALSE(a.empty());
  }
}

// A list of triangles only is walked without its offsets: the same points around every
// point as the same triangles listed after a gap (offsets not at 3c: the general walk),
// out-of-range corners skipped by both.
TEST(ProjectorLabels, TrianglesWalkAsPolygons)
{
  constexpr std::int64_t Side = 12;
  std::vector<std::int64_t> connectivity;
  for (std::int64_t y = 0; y + 1 < Side; ++y)
  {
    for (std::int64_t x = 0; x + 1 < Side; ++x)
    {
      const std::int64_t a = y * Side + x;
      connectivity.insert(
        connectivity.end(), { a, a + 1, a + Side + 1, a, a + Side + 1, a + Side });
    }
  }
  connectivity.insert(connectivity.end(), { 65, -1, 1000 }); // corners not in the mesh
  const auto cells = static_cast<std::int64_t>(connectivity.size() / 3);
  std::vector<std::int64_t> offsets;
  std::vector<std::int64_t> shiftedOffsets;
  std::vector<std::int64_t> shifted = { 0, 0, 0 };
  shifted.insert(shifted.end(), connectivity.begin(), connectivity.end());
  for (std::int64_t c = 0; c <= cells; ++c)
  {
    offsets.push_back(3 * c);
    shiftedOffsets.push_back(3 * c + 3);
  }
  const std::int64_t n = Side * Side;
  toon::PointPolygons triangles;
  triangles.Build({ offsets.data(), connectivity.data(), cells }, n);
  toon::PointPolygons polygons;
  polygons.Build({ shiftedOffsets.data(), shifted.data(), cells }, n);
  for (std::int64_t p = 0; p < n; ++p)
  {
    std::vector<std::int64_t> a;
    std::vector<std::int64_t> b;
    triangles.ForEachPointAround(p, [&](std::int64_t q) { a.push_back(q); });
    polygons.ForEachPointAround(p, [&](std::int64_t q) { b.push_back(q); });
    ASSERT_EQ(a, b) << "point " << p;
    ASSERT_FALSE(a.empty());
  }
  std::vector<std::int64_t> around;
  triangles.ForEachPointAround(65, [&](std::int64_t q) { around.push_back(q); });
  EXPECT_EQ(std::count(around.begin(), around.end(), 65), 7); // six triangles and the stray one
}

// With `unreached`, a fading projector takes the points of a cluster whose pattern cannot
// draw there; elsewhere the cluster keeps them. By hand on the strip: cluster 0 = {1, 2}
// (its ring 0, 5, 6, 7, 8, 3), fading projector 1 = {2, 3} (its ring 1, 6, 7, 8, 4, 9), and
// cluster 0's pattern reaching only points 0 and 1.
TEST(ProjectorLabels, FadingTakesWhatTheClusterCannotDraw)
{
  const Strip strip;
  toon::PointPolygons links;
  links.Build(strip.List(), 11);
  toon::ProjectorLabels writer;
  std::vector<float> labels(11, -1.0F);
  const std::vector<std::vector<std::int64_t>> members = { { 1, 2 }, { 2, 3 } };

  // Without it: the fading projector gets only what the cluster left (4 and 9).
  writer.Assign(links, members, {}, {}, labels.data(), 1);
  EXPECT_EQ(labels, Labels({ { { 0, 1, 2, 3, 5, 6, 7, 8 }, 0.0F }, { { 4, 9 }, 1.0F } }, 11));
  EXPECT_TRUE(writer.OtherClaims().empty());

  int asked = 0;
  const toon::ProjectorLabels::Unreached unreached = [&asked](std::size_t c, std::int64_t p)
  {
    ++asked;
    EXPECT_EQ(c, 0U); // only the cluster is asked about
    return p >= 2;
  };
  writer.Assign(links, members, {}, {}, labels.data(), 1, unreached);
  EXPECT_EQ(labels, Labels({ { { 0, 1, 5 }, 0.0F }, { { 2, 3, 4, 6, 7, 8, 9 }, 1.0F } }, 11));
  // Asked once for each point both claimed: 1, 2, 3, 6, 7, 8 (not 0 or 5, which the fading
  // projector's ring does not reach).
  EXPECT_EQ(asked, 6);
  // Written in claim order: the cluster's points 1, 2, its ring 0, 5, 6, 7, 8, 3, then the
  // fading ring's 9, 4 (quad 3 lists 3, 8, 9, 4); the stages those that won.
  EXPECT_EQ(writer.Written(), (std::vector<std::int64_t>{ 1, 2, 0, 5, 6, 7, 8, 3, 9, 4 }));
  EXPECT_EQ(writer.WrittenStages(), (std::vector<std::uint8_t>{ 0, 3, 1, 1, 4, 4, 4, 3, 4, 4 }));
  // The other kind's best claim where both claimed: the fading ring's at 1 (the cluster
  // won), the cluster's where the fading projector won (its point at 2, its ring elsewhere).
  std::vector<std::array<double, 3>> others;
  for (const toon::ProjectorLabels::Claim& claim : writer.OtherClaims())
  {
    others.push_back(
      { static_cast<double>(claim.Entry), claim.Projector, static_cast<double>(claim.Stage) });
  }
  EXPECT_EQ(others,
    (std::vector<std::array<double, 3>>{
      { 0, 1, 4 }, { 1, 0, 0 }, { 4, 0, 1 }, { 5, 0, 1 }, { 6, 0, 1 }, { 7, 0, 1 } }));

  // On one piece (no seams): the same labels and entries, no stages or other claims.
  const std::vector<float> withSeams = labels;
  asked = 0;
  writer.Assign(links, members, {}, {}, labels.data(), 1, unreached, false);
  EXPECT_EQ(labels, withSeams);
  EXPECT_EQ(asked, 6);
  EXPECT_EQ(writer.Written(), (std::vector<std::int64_t>{ 1, 2, 0, 5, 6, 7, 8, 3, 9, 4 }));
  EXPECT_TRUE(writer.WrittenStages().empty());
  EXPECT_TRUE(writer.OtherClaims().empty());

  // The next call resets what this one wrote, the fading projector's points included.
  writer.Assign(links, {}, labels.data());
  EXPECT_EQ(labels, std::vector<float>(11, -1.0F));
}
