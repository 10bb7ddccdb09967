// SPDX-License-Identifier: BSD-3-Clause
// Projector labels on a strip of four quads, by hand: each cluster's points, then the ring
// of polygons around them, the lower cluster winning a shared ring point; only what the
// previous frame wrote is reset.
#include "ProjectorLabels.h"

#include <gtest/gtest.h>

#include <algorithm>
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
