// SPDX-License-Identifier: BSD-3-Clause
// Clusters of a mesh split into pieces made the whole mesh's (PieceMerge.h), on constructed
// pieces whose merged table is worked out by hand: chains of parts across ranks, a shared
// point counted once, lights kept apart, the global order, peaks and their ties, normals
// that cancel, and the shared normal sums.
#include "PieceMerge.h"

#include <gtest/gtest.h>

#include <vector>

namespace
{
/// A clustered point of a piece: where it is, its intensity and normal, whether other
/// pieces hold it too, and its order key.
struct Point
{
  double X[3];
  double Intensity;
  double Normal[3];
  bool Shared;
  std::int64_t Order;
};

/// A piece's contribution as the cluster filter makes it: one part per cluster (`light`
/// each), the shared points listed apart.
toon::PieceClusters Piece(
  const std::vector<std::vector<Point>>& clusters, const std::vector<int>& lights)
{
  toon::PieceClusters piece;
  for (std::size_t c = 0; c < clusters.size(); ++c)
  {
    toon::ClusterPart part;
    part.Light = lights[c];
    std::int64_t local = 0;
    for (const Point& p : clusters[c])
    {
      if (p.Shared)
      {
        toon::SharedMember member;
        member.Key = toon::PointKey::Of(p.X);
        member.Cluster = static_cast<std::int32_t>(c);
        member.Intensity = p.Intensity;
        std::copy(p.Normal, p.Normal + 3, member.Normal);
        member.Order = p.Order;
        member.LocalId = local++;
        piece.Shared.push_back(member);
        continue;
      }
      if (part.Count++ == 0)
      {
        std::copy(p.X, p.X + 3, part.Origin);
        part.FirstOrder = p.Order;
      }
      for (int j = 0; j < 3; ++j)
      {
        part.Offset[j] += p.X[j] - part.Origin[j];
        part.NormalSum[j] += p.Normal[j];
      }
      if (part.PeakOrder < 0 || p.Intensity > part.PeakIntensity ||
        (p.Intensity == part.PeakIntensity && p.Order < part.PeakOrder))
      {
        part.PeakIntensity = p.Intensity;
        part.PeakOrder = p.Order;
        part.PeakLocalId = local;
        std::copy(p.Normal, p.Normal + 3, part.PeakNormal);
      }
      part.FirstOrder = std::min(part.FirstOrder, p.Order);
      ++local;
    }
    piece.Parts.push_back(part);
  }
  return piece;
}

Point At(double x, double intensity, bool shared, std::int64_t order)
{
  return Point{ { x, 0.0, 0.0 }, intensity, { 0.0, 0.0, 1.0 }, shared, order };
}
}

TEST(PieceMerge, ChainAcrossThreeRanksIsOneClusterCountingSharedPointsOnce)
{
  // x = 0 | 1 | 2 | 3: rank 0 holds 0 and 1, rank 1 holds 1 and 2, rank 2 holds 2 and 3.
  const std::vector<toon::PieceClusters> pieces = {
    Piece({ { At(0, 0.95, false, 0), At(1, 0.97, true, 1) } }, { 0 }),
    Piece({ { At(1, 0.97, true, 1), At(2, 0.99, true, 2) } }, { 0 }),
    Piece({ { At(2, 0.99, true, 2), At(3, 0.96, false, 3) } }, { 0 }),
  };
  const toon::MergedClusters merged = toon::MergePieces(pieces);
  ASSERT_EQ(merged.Clusters.size(), 1U);
  const toon::GlobalCluster& c = merged.Clusters[0];
  EXPECT_EQ(c.VertexCount, 4);
  EXPECT_DOUBLE_EQ(c.Center[0], 1.5);
  EXPECT_DOUBLE_EQ(c.MeanNormal[2], 1.0);
  EXPECT_DOUBLE_EQ(c.PeakIntensity, 0.99);
  EXPECT_EQ(c.PeakOrder, 2);
  EXPECT_EQ(c.PeakRank, 1); // the lowest rank holding the shared peak point counts it
  for (int r = 0; r < 3; ++r)
  {
    EXPECT_EQ(merged.GlobalOf[r], std::vector<std::int32_t>{ 0 });
  }
}

TEST(PieceMerge, PartsWithoutASharedPointStayApartAndAreOrderedByLightThenFirstPoint)
{
  // Rank 0: a light-1 cluster (first order 1) and a light-0 one (9); rank 1: two light-0
  // clusters (4, and 7 with two points).
  const std::vector<toon::PieceClusters> pieces = {
    Piece({ { At(1, 0.95, false, 1) }, { At(20, 0.95, false, 9) } }, { 1, 0 }),
    Piece(
      { { At(30, 0.95, false, 4) }, { At(9, 0.95, false, 7), At(10, 0.95, false, 8) } }, { 0, 0 }),
  };
  const toon::MergedClusters merged = toon::MergePieces(pieces);
  ASSERT_EQ(merged.Clusters.size(), 4U);
  // Light 0 by first order: rank 1's (4), rank 1's (7), rank 0's (9); then light 1.
  EXPECT_EQ(merged.GlobalOf[1], (std::vector<std::int32_t>{ 0, 1 }));
  EXPECT_EQ(merged.GlobalOf[0], (std::vector<std::int32_t>{ 3, 2 }));
  EXPECT_EQ(merged.Clusters[3].Light, 1);
  EXPECT_EQ(merged.Clusters[3].VertexCount, 1);
  EXPECT_EQ(merged.Clusters[1].VertexCount, 2);
  EXPECT_DOUBLE_EQ(merged.Clusters[1].Center[0], 9.5);
}

TEST(PieceMerge, PeakTiesGoToTheSmallerOrderKey)
{
  const std::vector<toon::PieceClusters> pieces = {
    Piece({ { At(0, 0.98, false, 5), At(1, 0.97, true, 6) } }, { 0 }),
    Piece({ { At(1, 0.97, true, 6), At(2, 0.98, false, 3) } }, { 0 }),
  };
  const toon::MergedClusters merged = toon::MergePieces(pieces);
  ASSERT_EQ(merged.Clusters.size(), 1U);
  EXPECT_EQ(merged.Clusters[0].PeakOrder, 3);
  EXPECT_EQ(merged.Clusters[0].PeakRank, 1);
  EXPECT_EQ(merged.Clusters[0].PeakLocalId, 1);
}

TEST(PieceMerge, NormalsThatCancelTakeThePeaksNormal)
{
  Point up = At(0, 0.95, false, 0);
  Point down = At(1, 0.99, true, 1);
  down.Normal[2] = -1.0;
  const std::vector<toon::PieceClusters> pieces = { Piece({ { up, down } }, { 0 }),
    Piece({ { down } }, { 0 }) };
  const toon::MergedClusters merged = toon::MergePieces(pieces);
  ASSERT_EQ(merged.Clusters.size(), 1U);
  EXPECT_EQ(merged.Clusters[0].VertexCount, 2);
  EXPECT_DOUBLE_EQ(merged.Clusters[0].MeanNormal[2], -1.0); // the peak (x = 1) points down
}

TEST(PieceMerge, EmptyPiecesAndNoClustersGiveAnEmptyTable)
{
  const toon::MergedClusters merged = toon::MergePieces({ {}, {}, {} });
  EXPECT_TRUE(merged.Clusters.empty());
  EXPECT_EQ(merged.GlobalOf.size(), 3U);
}

TEST(PieceMerge, SharedNormalSumsAddEveryPiecesPolygonsInRankOrder)
{
  const double a[3] = { 1.0, 2.0, 3.0 };
  const double b[3] = { -0.0, 0.0, 5.0 };
  const double c[3] = { 0.0, 0.0, 5.0 }; // the same point as b: -0 is +0
  const double d[3] = { 7.0, 0.0, 0.0 };
  const std::vector<std::vector<toon::PointKey>> keys = {
    { toon::PointKey::Of(a), toon::PointKey::Of(b) },
    { toon::PointKey::Of(c), toon::PointKey::Of(d) },
    { toon::PointKey::Of(a) },
  };
  const std::vector<std::vector<double>> sums = {
    { 1, 0, 0, 0, 1, 0 },
    { 0, 2, 0, 9, 9, 9 },
    { 0, 0, 4 },
  };
  EXPECT_EQ(toon::SumSharedNormals(keys, sums, 0), (std::vector<double>{ 1, 0, 4, 0, 3, 0 }));
  EXPECT_EQ(toon::SumSharedNormals(keys, sums, 1), (std::vector<double>{ 0, 3, 0, 9, 9, 9 }));
  EXPECT_EQ(toon::SumSharedNormals(keys, sums, 2), (std::vector<double>{ 1, 0, 4 }));
  double back[3];
  toon::PointKey::Of(a).Coordinates(back);
  EXPECT_EQ(back[0], 1.0);
  EXPECT_EQ(back[2], 3.0);
}

TEST(PieceMerge, WholeClustersTakeEachPositionOnceFromItsLowestRankInOrder)
{
  // Cluster 0: x = 1 on ranks 0 and 2 (twice on rank 2: welded duplicates there), x = 2 on
  // rank 1 only; cluster 1: x = 1 on rank 2 only. Order keys give the order.
  const auto point = [](std::int32_t cluster, std::int64_t order, double x)
  {
    toon::ClusterPoint p;
    p.Cluster = cluster;
    p.Order = order;
    p.X[0] = x;
    return p;
  };
  const std::vector<std::vector<toon::ClusterPoint>> pieces = {
    { point(0, 7, 1.0) },
    { point(0, 3, 2.0), point(5, 1, 0.0) }, // cluster 5 does not exist: left out
    { point(0, 8, 1.0), point(0, 9, 1.0), point(1, 4, 1.0) },
  };
  const std::vector<std::vector<toon::ClusterPoint>> whole = toon::WholeClusters(pieces, 2);
  ASSERT_EQ(whole.size(), 2U);
  ASSERT_EQ(whole[0].size(), 2U);
  EXPECT_EQ(whole[0][0].Order, 3);
  EXPECT_EQ(whole[0][1].Order, 7); // rank 0's copy of x = 1, not rank 2's two
  ASSERT_EQ(whole[1].size(), 1U);
  EXPECT_EQ(whole[1][0].Order, 4);
}
