// SPDX-License-Identifier: BSD-3-Clause
// Cluster tracking on constructed sequences, each id and age worked out by hand from the
// documented rules (ClusterTracking.h): persistence, split, merge, sliding, lights, no id
// given twice, reset, determinism.
#include "ClusterTracking.h"

#include <gtest/gtest.h>

#include <random>
#include <vector>

namespace
{
struct Cluster
{
  std::vector<std::int64_t> Points;
  std::array<double, 3> Center{ 0, 0, 0 };
  double Reach = 1.0;
  int Light = 0;
};

/// One execution: the clusters' (id, age) pairs.
std::vector<std::pair<int, int>> Step(
  toon::ClusterTracker& tracker, const std::vector<Cluster>& clusters)
{
  std::vector<std::int64_t> members;
  std::vector<std::int64_t> offsets;
  toon::TrackingInput input;
  for (const Cluster& cluster : clusters)
  {
    offsets.push_back(static_cast<std::int64_t>(members.size()));
    members.insert(members.end(), cluster.Points.begin(), cluster.Points.end());
    input.Centers.push_back(cluster.Center);
    input.Reach.push_back(cluster.Reach);
    input.Lights.push_back(cluster.Light);
  }
  input.Members = &members;
  input.Offsets = &offsets;
  std::vector<std::pair<int, int>> result;
  for (const toon::TrackState& track : tracker.Update(input))
  {
    result.emplace_back(track.Id, track.Age);
  }
  return result;
}

std::vector<std::int64_t> Span(std::int64_t begin, std::int64_t end)
{
  std::vector<std::int64_t> points;
  for (std::int64_t p = begin; p < end; ++p)
  {
    points.push_back(p);
  }
  return points;
}

using Ids = std::vector<std::pair<int, int>>;
}

TEST(ClusterTracking, APersistingClusterKeepsItsIdAndAges)
{
  toon::ClusterTracker tracker;
  EXPECT_EQ(Step(tracker, { { Span(0, 5) } }), (Ids{ { 0, 0 } }));
  // Its points change (two leave, three join) but it overlaps: the same track.
  EXPECT_EQ(Step(tracker, { { Span(2, 8) } }), (Ids{ { 0, 1 } }));
  EXPECT_EQ(Step(tracker, { { Span(6, 12) } }), (Ids{ { 0, 2 } }));
  EXPECT_EQ(tracker.NumberOfTracks(), 1U);
}

TEST(ClusterTracking, ASplitLeavesTheIdWithTheLargerPart)
{
  toon::ClusterTracker tracker;
  Step(tracker, { { Span(0, 10) } });
  // {0..3} holds 4 of the parent's points, {4..9} 6: the second keeps id 0.
  EXPECT_EQ(Step(tracker, { { Span(0, 4) }, { Span(4, 10) } }), (Ids{ { 1, 0 }, { 0, 1 } }));
  // A tie goes to the lower cluster index.
  toon::ClusterTracker tie;
  Step(tie, { { Span(0, 10) } });
  EXPECT_EQ(Step(tie, { { Span(0, 5) }, { Span(5, 10) } }), (Ids{ { 0, 1 }, { 1, 0 } }));
}

TEST(ClusterTracking, AMergeKeepsTheOldestId)
{
  toon::ClusterTracker tracker;
  Step(tracker, { { Span(10, 15) } });                 // id 0
  Step(tracker, { { Span(0, 3) }, { Span(10, 15) } }); // new id 1, id 0 age 1
  EXPECT_EQ(Step(tracker, { { Span(0, 15) } }), (Ids{ { 0, 2 } }));
  // The merged-away track ended: when a cluster comes back there, it is a new track.
  EXPECT_EQ(Step(tracker, { { Span(0, 3) }, { Span(10, 15) } }), (Ids{ { 2, 0 }, { 0, 3 } }));

  // The oldest even when it holds fewer of the merged points: id 0 (2 points, age 1) and
  // id 1 (20 points, age 0).
  toon::ClusterTracker younger;
  Step(younger, { { Span(0, 2) } });                   // id 0 age 0
  Step(younger, { { Span(0, 2) }, { Span(20, 40) } }); // id 0 age 1, id 1 age 0
  EXPECT_EQ(Step(younger, { { Span(0, 40) } }), (Ids{ { 0, 2 } }));
}

TEST(ClusterTracking, AClusterThatSlidKeepsItsIdWithinReach)
{
  toon::ClusterTracker tracker;
  Cluster first{ Span(0, 2), { 0, 0, 0 }, 1.0 };
  Step(tracker, { first });
  // No shared point, centre 0.8 away, reach 1: the same track.
  Cluster slid{ Span(2, 4), { 0.8, 0, 0 }, 1.0 };
  EXPECT_EQ(Step(tracker, { slid }), (Ids{ { 0, 1 } }));
  // 1.5 away with reaches 1 and 1: a new track. With a reach of 2 on either side: the same.
  Cluster far{ Span(4, 6), { 2.3, 0, 0 }, 1.0 };
  EXPECT_EQ(Step(tracker, { far }), (Ids{ { 1, 0 } }));
  Cluster reaching{ Span(6, 8), { 3.8, 0, 0 }, 2.0 };
  EXPECT_EQ(Step(tracker, { reaching }), (Ids{ { 1, 1 } }));
  // Two sliders and one free track: the nearer one takes it.
  toon::ClusterTracker two;
  Step(two, { Cluster{ Span(0, 2), { 0, 0, 0 }, 1.0 } });
  EXPECT_EQ(Step(two,
              { Cluster{ Span(10, 12), { 0.9, 0, 0 }, 1.0 },
                Cluster{ Span(20, 22), { -0.3, 0, 0 }, 1.0 } }),
    (Ids{ { 1, 0 }, { 0, 1 } }));
}

TEST(ClusterTracking, ASlidingClusterDoesNotTakeATrackThatLivesOn)
{
  toon::ClusterTracker tracker;
  Step(tracker, { Cluster{ Span(0, 4), { 0, 0, 0 }, 5.0 } });
  // Cluster 0 overlaps track 0; cluster 1 is near but may not take it.
  EXPECT_EQ(
    Step(tracker,
      { Cluster{ Span(2, 6), { 0, 0, 0 }, 5.0 }, Cluster{ Span(9, 11), { 1, 0, 0 }, 5.0 } }),
    (Ids{ { 0, 1 }, { 1, 0 } }));
}

TEST(ClusterTracking, LightsAreTrackedApart)
{
  toon::ClusterTracker tracker;
  Step(tracker, { Cluster{ Span(0, 4), { 0, 0, 0 }, 1.0, 0 } });
  // The same points lit by light 1: neither overlap nor sliding matches across lights.
  EXPECT_EQ(Step(tracker, { Cluster{ Span(0, 4), { 0, 0, 0 }, 1.0, 1 } }), (Ids{ { 1, 0 } }));
}

TEST(ClusterTracking, TwoLightsClustersSharingPointsEachKeepTheirTrack)
{
  // A key light's highlight and a fill light's overlapping it (ParaView's light kit): each
  // track is followed by the points its own light's cluster shares with it, whichever
  // other light's cluster also holds them. The centres are far apart and the reaches small,
  // so only overlap can match.
  toon::ClusterTracker tracker;
  EXPECT_EQ(
    Step(tracker,
      { Cluster{ Span(0, 10), { 0, 0, 0 }, 0.1, 0 }, Cluster{ Span(5, 15), { 9, 0, 0 }, 0.1, 1 } }),
    (Ids{ { 0, 0 }, { 1, 0 } }));
  // Light 1's cluster keeps only the points light 0's also held (5..9), and gains others.
  EXPECT_EQ(Step(tracker,
              { Cluster{ Span(0, 10), { 0, 0, 0 }, 0.1, 0 },
                Cluster{ Span(5, 10), { -9, 0, 0 }, 0.1, 1 } }),
    (Ids{ { 0, 1 }, { 1, 1 } }));
  // Both lights' clusters on exactly the same points: two tracks, each its own light's.
  EXPECT_EQ(
    Step(tracker,
      { Cluster{ Span(5, 10), { 0, 0, 0 }, 0.1, 0 }, Cluster{ Span(5, 10), { 0, 0, 0 }, 0.1, 1 } }),
    (Ids{ { 0, 2 }, { 1, 2 } }));
}

TEST(ClusterTracking, AnIdIsNeverGivenTwiceAndResetStartsAfresh)
{
  toon::ClusterTracker tracker;
  EXPECT_EQ(Step(tracker, { { Span(0, 3) } }), (Ids{ { 0, 0 } }));
  EXPECT_EQ(Step(tracker, {}), Ids{});
  EXPECT_EQ(tracker.NumberOfTracks(), 0U);
  EXPECT_EQ(Step(tracker, { { Span(0, 3) } }), (Ids{ { 1, 0 } }));
  tracker.Reset();
  EXPECT_EQ(Step(tracker, { { Span(0, 3) } }), (Ids{ { 0, 0 } }));
}

TEST(ClusterTracking, TheSameSequenceGivesTheSameIds)
{
  // Random clusters on 200 points over 50 executions, twice.
  const auto run = []()
  {
    std::mt19937 random(7);
    toon::ClusterTracker tracker;
    std::vector<Ids> all;
    for (int frame = 0; frame < 50; ++frame)
    {
      std::vector<Cluster> clusters;
      std::int64_t next = static_cast<std::int64_t>(random() % 10);
      while (next < 190)
      {
        const std::int64_t size = 1 + static_cast<std::int64_t>(random() % 12);
        Cluster cluster{ Span(next, next + size), { static_cast<double>(next), 0, 0 }, 4.0,
          static_cast<int>(random() % 2) };
        clusters.push_back(cluster);
        next += size + 1 + static_cast<std::int64_t>(random() % 20);
      }
      all.push_back(Step(tracker, clusters));
    }
    return all;
  };
  const std::vector<Ids> first = run();
  EXPECT_EQ(first, run());
  // And ids are unique within each execution.
  for (const Ids& ids : first)
  {
    for (std::size_t a = 0; a < ids.size(); ++a)
    {
      for (std::size_t b = a + 1; b < ids.size(); ++b)
      {
        EXPECT_NE(ids[a].first, ids[b].first);
      }
    }
  }
}

// Reach by hand: cluster 0 = points 0 and 1 around (0, 0, 0), the farther 2 away; cluster 1
// = point 2 on its own centre.
TEST(ClusterTracking, ReachIsTheRadiusPlusTheSlide)
{
  const double points[] = { 1, 0, 0, 0, 2, 0, 5, 5, 5 };
  const std::vector<std::int64_t> members = { 0, 1, 2 };
  const std::vector<std::int64_t> offsets = { 0, 2 };
  const std::vector<double> reach =
    toon::ClusterReach(points, members, offsets, { { 0, 0, 0 }, { 5, 5, 5 } }, 0.5);
  ASSERT_EQ(reach.size(), 2U);
  EXPECT_DOUBLE_EQ(reach[0], 2.5);
  EXPECT_DOUBLE_EQ(reach[1], 0.5);
}
