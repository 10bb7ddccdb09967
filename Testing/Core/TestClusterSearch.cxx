// SPDX-License-Identifier: BSD-3-Clause
// Cluster search on small constructed meshes whose clusters are known by construction.
#include "HighlightClusterSearch.h"
#include "MeshGraph.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <numeric>
#include <set>
#include <string>
#include <vector>

namespace
{
constexpr std::uint8_t Specular = static_cast<std::uint8_t>(toon::ToonLabel::Specular);

/// An n x n grid of points on z = 0, as quads or as triangles (diagonal i,j -> i+1,j+1).
struct Grid
{
  int N;
  std::vector<double> Points;
  std::vector<double> Normals;
  std::vector<std::int64_t> Offsets{ 0 };
  std::vector<std::int64_t> Connectivity;

  Grid(int n, bool triangles)
    : N(n)
  {
    for (int j = 0; j < n; ++j)
    {
      for (int i = 0; i < n; ++i)
      {
        Points.insert(Points.end(), { double(i), double(j), 0.0 });
        Normals.insert(Normals.end(), { 0.0, 0.0, 1.0 });
      }
    }
    for (int j = 0; j + 1 < n; ++j)
    {
      for (int i = 0; i + 1 < n; ++i)
      {
        const std::int64_t a = Id(i, j), b = Id(i + 1, j), c = Id(i + 1, j + 1), d = Id(i, j + 1);
        if (triangles)
        {
          AddCell({ a, b, c });
          AddCell({ a, c, d });
        }
        else
        {
          AddCell({ a, b, c, d });
        }
      }
    }
  }

  std::int64_t Id(int i, int j) const { return std::int64_t(j) * N + i; }

  void AddCell(std::initializer_list<std::int64_t> ids)
  {
    Connectivity.insert(Connectivity.end(), ids);
    Offsets.push_back(static_cast<std::int64_t>(Connectivity.size()));
  }

  toon::PolygonList Polygons() const
  {
    return { Offsets.data(), Connectivity.data(), static_cast<std::int64_t>(Offsets.size()) - 1 };
  }
};

/// Fields with the given specular points (everything else dark), ready for GroupExhaustive.
struct Fields
{
  std::vector<float> Intensity;
  std::vector<std::uint8_t> Label;
  std::vector<std::int32_t> ClusterId;

  Fields(std::size_t n, const std::vector<std::int64_t>& specular)
    : Intensity(n, 0.0F)
    , Label(n, 0)
    , ClusterId(n, -1)
  {
    for (std::int64_t p : specular)
    {
      Label[p] = Specular;
      Intensity[p] = 1.0F + 0.001F * static_cast<float>(p);
    }
  }

  toon::PointFields View() { return { Intensity.data(), Label.data(), ClusterId.data() }; }
};

std::set<std::set<std::int64_t>> Partition(const std::vector<std::int32_t>& clusterIds)
{
  std::vector<std::set<std::int64_t>> clusters;
  for (std::size_t p = 0; p < clusterIds.size(); ++p)
  {
    if (clusterIds[p] >= 0)
    {
      clusters.resize(std::max<std::size_t>(clusters.size(), clusterIds[p] + 1));
      clusters[clusterIds[p]].insert(static_cast<std::int64_t>(p));
    }
  }
  return { clusters.begin(), clusters.end() };
}

struct Grouping
{
  std::vector<toon::HighlightCluster> Clusters;
  std::vector<std::int32_t> Ids;
};

Grouping GroupGrid(const Grid& grid, const std::vector<std::int64_t>& specular)
{
  toon::MeshGraph graph;
  std::string error;
  EXPECT_TRUE(
    graph.Build(grid.Points.data(), std::int64_t(grid.N) * grid.N, grid.Polygons(), &error))
    << error;
  Fields fields(grid.Points.size() / 3, specular);
  const toon::VertexShading shading(
    grid.Points.data(), grid.Normals.data(), toon::Material(), toon::ViewSetup());
  toon::HighlightClusterSearch search;
  Grouping run;
  search.GroupExhaustive(graph, shading, fields.View(), run.Clusters);
  run.Ids = fields.ClusterId;
  return run;
}
}

TEST(ClusterSearch, TwoSeparateCaps)
{
  const Grid grid(10, true);
  // Cap A: 2x2 block at (6..7, 6..7); cap B: 3x1 row at (1..3, 1). Listed out of order.
  const std::vector<std::int64_t> specular = { grid.Id(6, 6), grid.Id(7, 6), grid.Id(6, 7),
    grid.Id(7, 7), grid.Id(1, 1), grid.Id(2, 1), grid.Id(3, 1) };
  const Grouping run = GroupGrid(grid, specular);
  ASSERT_EQ(run.Clusters.size(), 2U);
  // Ordered by smallest point id: the row (id 11) comes first.
  EXPECT_EQ(run.Clusters[0].VertexCount, 3);
  EXPECT_EQ(run.Clusters[1].VertexCount, 4);
  EXPECT_EQ(run.Ids[grid.Id(2, 1)], 0);
  EXPECT_EQ(run.Ids[grid.Id(7, 7)], 1);
  // P_m by hand: row (2, 1, 0); block (6.5, 6.5, 0). Peak: the highest intensity.
  EXPECT_DOUBLE_EQ(run.Clusters[0].Center[0], 2.0);
  EXPECT_DOUBLE_EQ(run.Clusters[0].Center[1], 1.0);
  EXPECT_DOUBLE_EQ(run.Clusters[1].Center[0], 6.5);
  EXPECT_DOUBLE_EQ(run.Clusters[1].Center[1], 6.5);
  EXPECT_DOUBLE_EQ(run.Clusters[1].MeanNormal[2], 1.0);
  EXPECT_EQ(run.Clusters[1].PeakVertex, grid.Id(7, 7));
  EXPECT_EQ(run.Ids[grid.Id(0, 0)], -1);
}

TEST(ClusterSearch, RingIsOneCluster)
{
  const Grid grid(9, false);
  std::vector<std::int64_t> ring;
  for (int j = 2; j <= 6; ++j)
  {
    for (int i = 2; i <= 6; ++i)
    {
      if (i == 2 || i == 6 || j == 2 || j == 6)
      {
        ring.push_back(grid.Id(i, j));
      }
    }
  }
  const Grouping run = GroupGrid(grid, ring);
  ASSERT_EQ(run.Clusters.size(), 1U);
  EXPECT_EQ(run.Clusters[0].VertexCount, 16);
  EXPECT_EQ(run.Ids[grid.Id(4, 4)], -1); // the hole stays outside
  EXPECT_DOUBLE_EQ(run.Clusters[0].Center[0], 4.0);
  EXPECT_DOUBLE_EQ(run.Clusters[0].Center[1], 4.0);
}

TEST(ClusterSearch, ClusterTouchingTheMeshBorder)
{
  const Grid grid(6, true);
  const std::vector<std::int64_t> corner = { grid.Id(0, 0), grid.Id(1, 0), grid.Id(0, 1),
    grid.Id(5, 5) };
  const Grouping run = GroupGrid(grid, corner);
  ASSERT_EQ(run.Clusters.size(), 2U);
  EXPECT_EQ(run.Clusters[0].VertexCount, 3);
  EXPECT_EQ(run.Clusters[1].VertexCount, 1);
}

TEST(ClusterSearch, ConnectedOnlyAlongEdges)
{
  // Diagonal points of a quad share no edge; in the triangulated grid they do.
  const std::vector<std::int64_t> quadDiagonal = { 0, 10 + 1 };
  EXPECT_EQ(GroupGrid(Grid(10, false), quadDiagonal).Clusters.size(), 2U);
  EXPECT_EQ(GroupGrid(Grid(10, true), quadDiagonal).Clusters.size(), 1U);
}

TEST(ClusterSearch, TriangleSoupIsWelded)
{
  // Every triangle with its own three points: without welding each would be a cluster.
  const Grid grid(8, true);
  Grid soup(0, true);
  soup.N = grid.N;
  std::vector<std::int64_t> specularSoup;
  auto isSpecular = [&](std::int64_t p)
  {
    const double x = grid.Points[3 * p], y = grid.Points[3 * p + 1];
    return (x - 3) * (x - 3) + (y - 3) * (y - 3) <= 4.0;
  };
  for (std::size_t c = 0; c + 1 < grid.Offsets.size(); ++c)
  {
    std::vector<std::int64_t> ids;
    for (std::int64_t k = grid.Offsets[c]; k < grid.Offsets[c + 1]; ++k)
    {
      const std::int64_t p = grid.Connectivity[k];
      const auto id = static_cast<std::int64_t>(soup.Points.size() / 3);
      soup.Points.insert(
        soup.Points.end(), grid.Points.begin() + 3 * p, grid.Points.begin() + 3 * p + 3);
      soup.Normals.insert(soup.Normals.end(), { 0.0, 0.0, 1.0 });
      if (isSpecular(p))
      {
        specularSoup.push_back(id);
      }
      ids.push_back(id);
    }
    soup.Connectivity.insert(soup.Connectivity.end(), ids.begin(), ids.end());
    soup.Offsets.push_back(static_cast<std::int64_t>(soup.Connectivity.size()));
  }
  toon::MeshGraph graph;
  const auto n = static_cast<std::int64_t>(soup.Points.size() / 3);
  ASSERT_TRUE(graph.Build(soup.Points.data(), n, soup.Polygons(), nullptr));
  EXPECT_EQ(graph.NumberOfWeldedVertices(), 64);
  Fields fields(static_cast<std::size_t>(n), specularSoup);
  const toon::VertexShading shading(
    soup.Points.data(), soup.Normals.data(), toon::Material(), toon::ViewSetup());
  toon::HighlightClusterSearch search;
  std::vector<toon::HighlightCluster> clusters;
  search.GroupExhaustive(graph, shading, fields.View(), clusters);
  ASSERT_EQ(clusters.size(), 1U);
  EXPECT_EQ(clusters[0].VertexCount, static_cast<std::int32_t>(specularSoup.size()));
}

// A grid welds nothing: each point is its own group (held as nothing); moving point 7 onto
// point 3 welds the two, and moving it back parts them, as fresh graphs on those points.
TEST(ClusterSearch, WeldGroupsOfAnUnweldedMeshAndAfterAPointMovesOntoAnother)
{
  Grid grid(6, true);
  const auto n = static_cast<toon::VertexId>(grid.Points.size() / 3);
  toon::MeshGraph graph;
  ASSERT_TRUE(graph.Build(grid.Points.data(), n, grid.Polygons(), nullptr));
  const std::int64_t unweldedBytes = graph.Bytes();
  const auto members = [&graph](toon::VertexId p)
  { return std::vector<toon::VertexId>(graph.WeldMembersBegin(p), graph.WeldMembersEnd(p)); };
  const auto expectAlone = [&]()
  {
    EXPECT_EQ(graph.NumberOfWeldedVertices(), n);
    for (toon::VertexId p = 0; p < n; ++p)
    {
      EXPECT_EQ(graph.WeldGroup(p), p);
      EXPECT_EQ(graph.WeldGroupSize(p), 1);
      EXPECT_EQ(graph.WeldGroupFirst(p), p);
      EXPECT_EQ(members(p), std::vector<toon::VertexId>{ p });
    }
  };
  expectAlone();

  std::vector<double> moved = grid.Points;
  std::copy_n(grid.Points.begin() + 9, 3, moved.begin() + 21); // point 7 onto point 3
  EXPECT_TRUE(graph.UpdatePoints(moved.data()));
  EXPECT_EQ(graph.NumberOfWeldedVertices(), n - 1);
  EXPECT_EQ(members(3), (std::vector<toon::VertexId>{ 3, 7 }));
  EXPECT_EQ(members(7), (std::vector<toon::VertexId>{ 3, 7 }));
  EXPECT_EQ(graph.WeldGroupSize(7), 2);
  EXPECT_EQ(graph.WeldGroupFirst(graph.WeldGroup(7)), 3);
  EXPECT_EQ(graph.WeldGroup(8), 7); // the groups after the pair are numbered one lower
  EXPECT_EQ(members(8), std::vector<toon::VertexId>{ 8 });
  // The welded graph lists its groups: more bytes than the one that welds nothing.
  EXPECT_GT(graph.Bytes(), unweldedBytes);
  toon::MeshGraph fresh;
  ASSERT_TRUE(fresh.Build(moved.data(), n, grid.Polygons(), nullptr));
  for (toon::VertexId p = 0; p < n; ++p)
  {
    EXPECT_EQ(graph.WeldGroup(p), fresh.WeldGroup(p));
    EXPECT_EQ(
      members(p), std::vector<toon::VertexId>(fresh.WeldMembersBegin(p), fresh.WeldMembersEnd(p)));
  }

  EXPECT_TRUE(graph.UpdatePoints(grid.Points.data()));
  expectAlone();
  EXPECT_EQ(graph.Bytes(), unweldedBytes);
}

TEST(ClusterSearch, WeldedNormalsOfAPlaneAndOfATent)
{
  const Grid grid(4, true);
  toon::MeshGraph graph;
  ASSERT_TRUE(graph.Build(grid.Points.data(), 16, grid.Polygons(), nullptr));
  std::vector<double> normals(48, -1.0);
  graph.ComputeWeldedNormals(grid.Points.data(), grid.Polygons(), normals.data());
  for (int p = 0; p < 16; ++p)
  {
    EXPECT_NEAR(normals[3 * p + 2], 1.0, 1e-15);
  }
  // Two triangles folded along x = 0 at 90 degrees, equal areas: the ridge normal is the
  // normalized sum (-1,0,1)/sqrt2 + (1,0,1)/sqrt2 -> (0, 0, 1).
  const std::vector<double> tent = { 0, 0, 0, 0, 1, 0, -1, 0, -1, 1, 0, -1 };
  const std::vector<std::int64_t> offsets = { 0, 3, 6 };
  const std::vector<std::int64_t> cells = { 0, 1, 2, 0, 3, 1 };
  const toon::PolygonList polygons{ offsets.data(), cells.data(), 2 };
  toon::MeshGraph tentGraph;
  ASSERT_TRUE(tentGraph.Build(tent.data(), 4, polygons, nullptr));
  std::vector<double> tentNormals(12);
  tentGraph.ComputeWeldedNormals(tent.data(), polygons, tentNormals.data());
  EXPECT_NEAR(tentNormals[0], 0.0, 1e-15);
  EXPECT_NEAR(tentNormals[2], 1.0, 1e-15);
  EXPECT_NEAR(tentNormals[6], -1.0 / std::sqrt(2.0), 1e-15);
  EXPECT_NEAR(tentNormals[8], 1.0 / std::sqrt(2.0), 1e-15);
}

// The normal sums by parts of the polygons (what threads compute; a part queues what it adds
// to points an earlier part touches) are the whole pass's bit for bit, on a bumpy height field of
// triangles and quads with a welded seam (its points listed twice) and a non-finite point; and each
// normal is the normalized sum of its polygons' cross products (a hand oracle).
TEST(ClusterSearch, WeldedNormalSumsByPartsAreTheWholeSums)
{
  constexpr int Side = 24;
  std::vector<double> xyz;
  std::vector<std::int64_t> id(static_cast<std::size_t>(Side) * Side);
  for (int j = 0; j < Side; ++j)
  {
    for (int i = 0; i < Side; ++i)
    {
      const double z = 0.3 * std::sin(0.7 * i) * std::cos(0.45 * j);
      id[j * Side + i] = static_cast<std::int64_t>(xyz.size() / 3);
      xyz.insert(xyz.end(), { 0.1 * i, 0.1 * j, z });
    }
  }
  const auto seamCopy = static_cast<std::int64_t>(xyz.size() / 3);
  for (int j = 0; j < Side; ++j) // column 12 again: the cells right of it use the copies
  {
    const double* x = xyz.data() + 3 * id[j * Side + 12];
    xyz.insert(xyz.end(), { x[0], x[1], x[2] });
  }
  xyz[3 * id[5 * Side + 5] + 2] = std::numeric_limits<double>::quiet_NaN();
  const auto corner = [&](int i, int j)
  { return i == 12 && j >= 0 ? seamCopy + j : id[j * Side + i]; };
  std::vector<std::int64_t> offsets = { 0 };
  std::vector<std::int64_t> cells;
  for (int j = 0; j + 1 < Side; ++j)
  {
    for (int i = 0; i + 1 < Side; ++i)
    {
      const auto at = [&](int di, int dj)
      { return i + di == 12 && i >= 12 ? corner(12, j + dj) : id[(j + dj) * Side + i + di]; };
      if ((i + j) % 3 == 0)
      {
        cells.insert(cells.end(), { at(0, 0), at(1, 0), at(1, 1), at(0, 1) });
        offsets.push_back(static_cast<std::int64_t>(cells.size()));
      }
      else
      {
        cells.insert(cells.end(), { at(0, 0), at(1, 0), at(1, 1) });
        offsets.push_back(static_cast<std::int64_t>(cells.size()));
        cells.insert(cells.end(), { at(0, 0), at(1, 1), at(0, 1) });
        offsets.push_back(static_cast<std::int64_t>(cells.size()));
      }
    }
  }
  const toon::PolygonList polygons{ offsets.data(), cells.data(),
    static_cast<std::int64_t>(offsets.size() - 1) };
  const auto n = static_cast<std::int64_t>(xyz.size() / 3);
  toon::MeshGraph graph;
  ASSERT_TRUE(graph.Build(xyz.data(), n, polygons, nullptr));
  const toon::VertexId groups = graph.NumberOfWeldedVertices();
  ASSERT_EQ(groups, n - Side); // the seam is welded
  const std::vector<double> whole = graph.WeldedNormalSums(xyz.data(), polygons, nullptr);
  int queued = 0;
  for (int parts : { 1, 2, 3, 7, 40 })
  {
    toon::MeshGraph::NormalSumPlan plan;
    graph.PlanNormalSums(polygons, parts, plan);
    std::vector<double> byParts(whole.size(), 0.0);
    for (int part = parts - 1; part >= 0; --part) // in any order, as threads would
    {
      graph.PartNormalSums(xyz.data(), polygons, nullptr, part, plan, byParts.data());
      queued += static_cast<int>(plan.Queued[static_cast<std::size_t>(part)].size());
    }
    toon::MeshGraph::AddQueuedNormalSums(plan, byParts.data());
    EXPECT_EQ(std::memcmp(whole.data(), byParts.data(), whole.size() * sizeof(double)), 0)
      << parts << " parts";
  }
  EXPECT_GT(queued, 0); // the parts shared points: their additions were queued
  // The oracle: each polygon's area vector as a fan of cross products.
  std::vector<double> oracle(3 * static_cast<std::size_t>(groups), 0.0);
  for (std::size_t c = 0; c + 1 < offsets.size(); ++c)
  {
    const double* o = xyz.data() + 3 * cells[offsets[c]];
    double area[3] = { 0.0, 0.0, 0.0 };
    for (std::int64_t k = offsets[c] + 1; k + 1 < offsets[c + 1]; ++k)
    {
      const double* a = xyz.data() + 3 * cells[k];
      const double* b = xyz.data() + 3 * cells[k + 1];
      const double u[3] = { a[0] - o[0], a[1] - o[1], a[2] - o[2] };
      const double v[3] = { b[0] - o[0], b[1] - o[1], b[2] - o[2] };
      area[0] += u[1] * v[2] - u[2] * v[1];
      area[1] += u[2] * v[0] - u[0] * v[2];
      area[2] += u[0] * v[1] - u[1] * v[0];
    }
    if (!std::isfinite(area[0] + area[1] + area[2]))
    {
      continue;
    }
    for (std::int64_t k = offsets[c]; k < offsets[c + 1]; ++k)
    {
      const toon::VertexId group = graph.WeldGroup(static_cast<toon::VertexId>(cells[k]));
      for (int a = 0; a < 3; ++a)
      {
        oracle[3 * static_cast<std::size_t>(group) + a] += area[a];
      }
    }
  }
  std::vector<double> normals(3 * static_cast<std::size_t>(n));
  graph.NormalsFromSums(whole.data(), normals.data());
  int checked = 0;
  for (std::int64_t p = 0; p < n; ++p)
  {
    const double* s =
      oracle.data() + 3 * static_cast<std::size_t>(graph.WeldGroup(static_cast<toon::VertexId>(p)));
    const double length = std::sqrt(s[0] * s[0] + s[1] * s[1] + s[2] * s[2]);
    for (int a = 0; a < 3; ++a)
    {
      EXPECT_NEAR(normals[3 * p + a], length > 0.0 ? s[a] / length : 0.0, 1e-12) << p;
    }
    checked += length > 0.0 ? 1 : 0;
  }
  EXPECT_GT(checked, n - 10); // all but the non-finite point
}

// Edges of the tent by hand: 0-1 of length 1, 0-2 and 0-3 of sqrt 2, 1-2 and 1-3 of sqrt 3,
// the shared edge 0-1 counted once.
TEST(ClusterSearch, MeanEdgeLengthCountsEachEdgeOnce)
{
  const std::vector<double> tent = { 0, 0, 0, 0, 1, 0, -1, 0, -1, 1, 0, -1 };
  const std::vector<std::int64_t> offsets = { 0, 3, 6 };
  const std::vector<std::int64_t> cells = { 0, 1, 2, 0, 3, 1 };
  toon::MeshGraph graph;
  ASSERT_TRUE(graph.Build(tent.data(), 4, { offsets.data(), cells.data(), 2 }, nullptr));
  EXPECT_NEAR(graph.MeanEdgeLength(tent.data()),
    (1.0 + 2.0 * std::sqrt(2.0) + 2.0 * std::sqrt(3.0)) / 5.0, 1e-15);
  toon::MeshGraph empty;
  ASSERT_TRUE(empty.Build(tent.data(), 4, { offsets.data(), cells.data(), 0 }, nullptr));
  EXPECT_EQ(empty.MeanEdgeLength(tent.data()), 0.0);
}

// A strip of 2 x 8,192 points (twice EdgeSamples: every second point is measured):
// bottom point 2i at (i, 0), top point 2i + 1 at (i, 5). The even points are the bottom row;
// from their smaller end they have the vertical edge (5) and the edge to the next bottom
// point (1), and none of the diagonals (5.1) or the top row's edges (1).
TEST(ClusterSearch, MeanEdgeLengthOfALargeMeshMeasuresEveryStrideThPoint)
{
  constexpr std::int64_t columns = toon::MeshGraph::EdgeSamples;
  std::vector<double> xyz;
  for (std::int64_t i = 0; i < columns; ++i)
  {
    xyz.insert(xyz.end(), { double(i), 0.0, 0.0, double(i), 5.0, 0.0 });
  }
  std::vector<std::int64_t> offsets = { 0 };
  std::vector<std::int64_t> cells;
  for (std::int64_t i = 0; i + 1 < columns; ++i)
  {
    cells.insert(cells.end(), { 2 * i, 2 * i + 2, 2 * i + 1, 2 * i + 1, 2 * i + 2, 2 * i + 3 });
    offsets.push_back(static_cast<std::int64_t>(cells.size()) - 3);
    offsets.push_back(static_cast<std::int64_t>(cells.size()));
  }
  toon::MeshGraph graph;
  ASSERT_TRUE(graph.Build(xyz.data(), 2 * columns,
    { offsets.data(), cells.data(), static_cast<std::int64_t>(offsets.size()) - 1 }, nullptr));
  ASSERT_EQ(graph.EdgeStride(), 2);
  const std::pair<double, std::int64_t> edges = graph.EdgeLengths(xyz.data());
  EXPECT_EQ(edges.second, 2 * columns - 1);
  EXPECT_NEAR(graph.MeanEdgeLength(xyz.data()),
    (5.0 * columns + 1.0 * (columns - 1)) / static_cast<double>(2 * columns - 1), 1e-12);
}

TEST(ClusterSearch, BadPolygonsAreSkippedAndNonFinitePointsAreDark)
{
  Grid grid(5, true);
  grid.AddCell({ 0, 1, 99 }); // out of range
  grid.AddCell({ 0, -1, 2 }); // negative
  grid.AddCell({ 3, 4 });     // not a polygon
  const double nan = std::numeric_limits<double>::quiet_NaN();
  grid.Points[3 * grid.Id(2, 2)] = nan;
  toon::MeshGraph graph;
  ASSERT_TRUE(graph.Build(grid.Points.data(), 25, grid.Polygons(), nullptr));
  EXPECT_EQ(graph.SkippedPolygons(), 3);
  // Light and eye head on: every finite point is specular, the NaN one is dark.
  toon::ViewSetup view;
  view.ViewParallel = true;
  const toon::VertexShading shading(
    grid.Points.data(), grid.Normals.data(), toon::Material(), view);
  Fields fields(25, {});
  toon::ShadeRange(shading, 0.5, 1.0, 0, 25, fields.View());
  EXPECT_EQ(fields.Label[grid.Id(2, 2)], 0);
  EXPECT_EQ(fields.Intensity[grid.Id(2, 2)], 0.0F);
  EXPECT_EQ(fields.Label[grid.Id(1, 1)], Specular);
  toon::HighlightClusterSearch search;
  std::vector<toon::HighlightCluster> clusters;
  search.GroupExhaustive(graph, shading, fields.View(), clusters);
  ASSERT_EQ(clusters.size(), 1U);
  EXPECT_EQ(clusters[0].VertexCount, 24);
  EXPECT_TRUE(std::isfinite(clusters[0].Center[0]));
}

TEST(ClusterSearch, ZeroNormalIsDark)
{
  const Grid grid(3, true);
  std::vector<double> normals = grid.Normals;
  normals[3 * 4 + 2] = 0.0;
  normals[3 * 5 + 2] = 7.0; // not unit: normalized
  toon::ViewSetup view;
  view.ViewParallel = true;
  const toon::VertexShading shading(grid.Points.data(), normals.data(), toon::Material(), view);
  double intensity = -1.0;
  EXPECT_FALSE(shading.Shade(4, intensity));
  EXPECT_EQ(intensity, 0.0);
  EXPECT_TRUE(shading.Shade(5, intensity));
  EXPECT_DOUBLE_EQ(intensity, 1.3);
}

TEST(ClusterSearch, SamplesAreStratifiedAndDeterministic)
{
  const auto a = toon::HighlightClusterSearch::SampleVertices(1000, 0.01, 7);
  const auto b = toon::HighlightClusterSearch::SampleVertices(1000, 0.01, 7);
  const auto c = toon::HighlightClusterSearch::SampleVertices(1000, 0.01, 8);
  ASSERT_EQ(a.size(), 10U);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
  for (std::size_t i = 0; i < a.size(); ++i)
  {
    EXPECT_GE(a[i], static_cast<toon::VertexId>(100 * i));
    EXPECT_LT(a[i], static_cast<toon::VertexId>(100 * (i + 1)));
  }
  const auto all = toon::HighlightClusterSearch::SampleVertices(50, 1.0, 3);
  ASSERT_EQ(all.size(), 50U);
  for (int i = 0; i < 50; ++i)
  {
    EXPECT_EQ(all[i], i);
  }
  EXPECT_EQ(toon::HighlightClusterSearch::SampleVertices(50, 1e-9, 3).size(), 1U);
}

TEST(ClusterSearch, APieceSamplesWhatTheWholeMeshSamples)
{
  // Oracle: SampleVertices on the whole key range. IsSampled must say yes exactly there.
  for (const toon::VertexId n : { 1, 2, 7, 50, 999, 1000, 4097 })
  {
    for (const double fraction : { 1e-9, 0.01, 0.05, 0.3, 0.999, 1.0 })
    {
      for (const std::uint64_t seed : { 0ULL, 7ULL, 0xfeedULL })
      {
        const auto samples = toon::HighlightClusterSearch::SampleVertices(n, fraction, seed);
        std::vector<char> sampled(static_cast<std::size_t>(n), 0);
        for (const toon::VertexId s : samples)
        {
          sampled[static_cast<std::size_t>(s)] = 1;
        }
        for (toon::VertexId key = 0; key < n; ++key)
        {
          ASSERT_EQ(toon::HighlightClusterSearch::IsSampled(key, n, fraction, seed),
            sampled[static_cast<std::size_t>(key)] != 0)
            << "n " << n << " fraction " << fraction << " seed " << seed << " key " << key;
        }
        EXPECT_FALSE(toon::HighlightClusterSearch::IsSampled(-1, n, fraction, seed));
        EXPECT_FALSE(toon::HighlightClusterSearch::IsSampled(n, n, fraction, seed));

        // A piece holding every third key, in its own order, with a point without a key.
        std::vector<std::int64_t> keys;
        for (toon::VertexId key = n - 1; key >= 0; key -= 3)
        {
          keys.push_back(key);
        }
        keys.push_back(-1);
        const auto piece = toon::HighlightClusterSearch::PieceSamples(
          keys.data(), static_cast<toon::VertexId>(keys.size()), n, fraction, seed);
        std::vector<toon::VertexId> expected;
        for (std::size_t p = 0; p < keys.size(); ++p)
        {
          if (keys[p] >= 0 && sampled[static_cast<std::size_t>(keys[p])])
          {
            expected.push_back(static_cast<toon::VertexId>(p));
          }
        }
        EXPECT_EQ(piece, expected);
      }
    }
  }
  // Key spaces past 32 bits (key * strata passes 2^63): in windows at the start, the middle
  // and the end, each stratum [i*n/k, (i+1)*n/k) holds exactly one sampled key.
  for (const std::int64_t n : { 8589934597LL, 4611686018427387904LL })
  {
    for (const double fraction : { 0.5, 0.3 })
    {
      const auto k = static_cast<std::int64_t>(std::ceil(fraction * static_cast<double>(n)));
      for (const std::int64_t first : { std::int64_t(0), k / 2, k - 300 })
      {
        for (std::int64_t i = first; i < first + 300; ++i)
        {
          const auto lo = static_cast<std::int64_t>(static_cast<__int128>(i) * n / k);
          const auto hi = static_cast<std::int64_t>(static_cast<__int128>(i + 1) * n / k);
          int count = 0;
          for (std::int64_t key = lo; key < hi; ++key)
          {
            count += toon::HighlightClusterSearch::IsSampled(key, n, fraction, 11) ? 1 : 0;
          }
          ASSERT_EQ(count, 1) << "n " << n << " stratum " << i;
        }
      }
    }
  }
}

TEST(ClusterSearch, PositionSamplesFollowThePositionsAlone)
{
  // 10,000 points on a jittered grid, a few duplicated, one at -0.
  std::vector<double> points;
  for (int i = 0; i < 10000; ++i)
  {
    const int row = i / 100;
    points.insert(points.end(), { 0.37 * (i % 100) + 1e-3 * std::sin(i), 0.41 * row, 0.0 });
  }
  points[2] = -0.0;
  const auto n = static_cast<toon::VertexId>(points.size() / 3);
  const auto samples = toon::HighlightClusterSearch::PositionSamples(points.data(), n, 0.3, 7);
  EXPECT_EQ(samples, toon::HighlightClusterSearch::PositionSamples(points.data(), n, 0.3, 7));
  EXPECT_NE(samples, toon::HighlightClusterSearch::PositionSamples(points.data(), n, 0.3, 8));
  // About the fraction (a binomial's 6 sigma is 275 here).
  EXPECT_GT(samples.size(), 2700U);
  EXPECT_LT(samples.size(), 3300U);
  EXPECT_EQ(toon::HighlightClusterSearch::PositionSamples(points.data(), n, 1.0, 7).size(),
    static_cast<std::size_t>(n));
  // The same positions in another order and with other points: the same decisions.
  std::vector<double> other = { 5.5, 6.5, 7.5 };
  std::vector<toon::VertexId> from;
  for (toon::VertexId p = n - 1; p >= 0; p -= 2)
  {
    const std::ptrdiff_t at = 3 * static_cast<std::ptrdiff_t>(p);
    other.insert(other.end(), points.begin() + at, points.begin() + at + 3);
    from.push_back(p);
  }
  other.insert(other.end(), { 0.0, 0.0, 0.0 }); // +0: point 0's position (-0 in `points`)
  from.push_back(0);
  const std::set<toon::VertexId> whole(samples.begin(), samples.end());
  const auto piece = toon::HighlightClusterSearch::PositionSamples(
    other.data(), static_cast<toon::VertexId>(other.size() / 3), 0.3, 7);
  const std::set<toon::VertexId> taken(piece.begin(), piece.end());
  for (std::size_t k = 0; k < from.size(); ++k)
  {
    EXPECT_EQ(taken.count(static_cast<toon::VertexId>(k + 1)) == 1, whole.count(from[k]) == 1)
      << "point " << from[k];
  }
}

TEST(ClusterSearch, RandomizedGrowsFromOneSampleAndSkipsTheRest)
{
  // A 30x30 plane lit so that only a disc is specular (positional light close above it).
  const Grid grid(30, true);
  toon::MeshGraph graph;
  ASSERT_TRUE(graph.Build(grid.Points.data(), 900, grid.Polygons(), nullptr));
  toon::ViewSetup view;
  view.LightPositional = true;
  view.ViewParallel = true;
  view.LightVector[0] = 10.0;
  view.LightVector[1] = 10.0;
  view.LightVector[2] = 3.0;
  const toon::VertexShading shading(
    grid.Points.data(), grid.Normals.data(), toon::Material(), view);

  Fields exhaustiveFields(900, {});
  toon::ShadeRange(shading, 0.5, 1.0, 0, 900, exhaustiveFields.View());
  toon::HighlightClusterSearch exhaustive;
  std::vector<toon::HighlightCluster> truth;
  exhaustive.GroupExhaustive(graph, shading, exhaustiveFields.View(), truth);
  ASSERT_EQ(truth.size(), 1U);
  ASSERT_GT(truth[0].VertexCount, 4);

  // Fraction 1: the same partition, the same table, bit for bit.
  toon::ClusterSearchParameters parameters;
  parameters.Mode = toon::SearchMode::Randomized;
  parameters.SampleFraction = 1.0;
  Fields full(900, {});
  toon::HighlightClusterSearch randomized;
  std::vector<toon::HighlightCluster> found;
  randomized.SearchRandomized(graph, shading, parameters, full.View(), false, found);
  EXPECT_EQ(full.ClusterId, exhaustiveFields.ClusterId);
  EXPECT_EQ(full.Intensity, exhaustiveFields.Intensity);
  ASSERT_EQ(found.size(), 1U);
  EXPECT_EQ(found[0].Center[0], truth[0].Center[0]);
  EXPECT_EQ(found[0].MeanNormal[2], truth[0].MeanNormal[2]);

  // Coherence alone (a tiny fraction whose one sample misses the disc) keeps the cluster,
  // and shades only the cluster and its border, not the mesh.
  parameters.SampleFraction = 1e-6;
  parameters.Seed = 1;
  const auto samples = toon::HighlightClusterSearch::SampleVertices(900, 1e-6, 1);
  ASSERT_EQ(samples.size(), 1U);
  ASSERT_EQ(exhaustiveFields.ClusterId[samples[0]], -1) << "pick a seed whose sample misses";
  std::vector<toon::HighlightCluster> coherent;
  randomized.SearchRandomized(graph, shading, parameters, full.View(), true, coherent);
  ASSERT_EQ(coherent.size(), 1U);
  EXPECT_EQ(full.ClusterId, exhaustiveFields.ClusterId);
  EXPECT_LT(randomized.ShadedCount(), 200);
  // Points it did not shade read as dark, intensity 0.
  EXPECT_EQ(full.Intensity[grid.Id(29, 0)], 0.0F);

  // Without coherence and a sample that misses, nothing is found.
  parameters.FrameCoherence = false;
  randomized.SearchRandomized(graph, shading, parameters, full.View(), true, coherent);
  EXPECT_TRUE(coherent.empty());
  EXPECT_EQ(std::count(full.ClusterId.begin(), full.ClusterId.end(), -1), 900);
}

TEST(ClusterSearch, LargeClustersListTheirPointsInIncreasingOrder)
{
  // Every point of an n x n grid is specular: one cluster, grown breadth-first from point 0,
  // whose member list must come out sorted (900 points: one radix digit; 12,100: two).
  for (int n : { 10, 30, 110 })
  {
    const Grid grid(n, true);
    const auto count = static_cast<std::int64_t>(n) * n;
    std::vector<std::int64_t> all(static_cast<std::size_t>(count));
    std::iota(all.begin(), all.end(), 0);
    toon::MeshGraph graph;
    std::string error;
    ASSERT_TRUE(graph.Build(grid.Points.data(), count, grid.Polygons(), &error)) << error;
    Fields fields(static_cast<std::size_t>(count), all);
    const toon::VertexShading shading(
      grid.Points.data(), grid.Normals.data(), toon::Material(), toon::ViewSetup());
    toon::HighlightClusterSearch search;
    std::vector<toon::HighlightCluster> clusters;
    search.GroupExhaustive(graph, shading, fields.View(), clusters);
    ASSERT_EQ(clusters.size(), 1U) << n;
    const std::vector<toon::VertexId> members(search.ClusterBegin(0), search.ClusterEnd(0));
    ASSERT_EQ(members.size(), static_cast<std::size_t>(count)) << n;
    for (std::size_t k = 0; k < members.size(); ++k)
    {
      ASSERT_EQ(members[k], static_cast<toon::VertexId>(k)) << n;
    }
    // The centre of the whole grid, (n - 1) / 2 in x and y.
    EXPECT_NEAR(clusters[0].Center[0], 0.5 * (n - 1), 1e-9) << n;
    EXPECT_NEAR(clusters[0].Center[1], 0.5 * (n - 1), 1e-9) << n;
  }
}

// Two lights' results merged as the filter does: the larger intensity and label, the first
// light's cluster where both have one, the second's renumbered after the first's.
TEST(ClusterSearch, MergeLightKeepsTheFirstLightsClusters)
{
  std::vector<float> intensity = { 0.2F, 1.2F, 0.0F, 1.1F };
  std::vector<std::uint8_t> label = { 0, Specular, 0, Specular };
  std::vector<std::int32_t> id = { -1, 0, -1, 1 };
  std::vector<float> lightIntensity = { 1.3F, 1.0F, 0.6F, 1.4F };
  std::vector<std::uint8_t> lightLabel = { Specular, Specular, 1, Specular };
  std::vector<std::int32_t> lightId = { 0, 0, -1, 1 };
  const toon::PointFields output{ intensity.data(), label.data(), id.data() };
  const toon::PointFields light{ lightIntensity.data(), lightLabel.data(), lightId.data() };
  toon::MergeLight(light, output, 2, 4);
  EXPECT_EQ(intensity, (std::vector<float>{ 1.3F, 1.2F, 0.6F, 1.4F }));
  EXPECT_EQ(label, (std::vector<std::uint8_t>{ Specular, Specular, 1, Specular }));
  EXPECT_EQ(id, (std::vector<std::int32_t>{ 2, 0, -1, 1 }));
}

// The member lists: each cluster's points in increasing order, without the points that a
// light before it took (their merged id is another cluster's).
TEST(ClusterSearch, MemberListsFollowTheMergedIds)
{
  const Grid grid(10, true);
  const std::vector<std::int64_t> specular = { grid.Id(6, 6), grid.Id(7, 6), grid.Id(6, 7),
    grid.Id(7, 7), grid.Id(1, 1), grid.Id(2, 1), grid.Id(3, 1) };
  toon::MeshGraph graph;
  ASSERT_TRUE(graph.Build(grid.Points.data(), 100, grid.Polygons(), nullptr));
  Fields fields(100, specular);
  const toon::VertexShading shading(
    grid.Points.data(), grid.Normals.data(), toon::Material(), toon::ViewSetup());
  toon::HighlightClusterSearch search;
  std::vector<toon::HighlightCluster> clusters;
  search.GroupExhaustive(graph, shading, fields.View(), clusters);
  ASSERT_EQ(clusters.size(), 2U);
  // As the second light's clusters (offset 5), with point (7, 7) already a first light's.
  std::vector<std::int32_t> merged(100, -1);
  for (std::int64_t p : specular)
  {
    merged[p] = fields.ClusterId[p] + 5;
  }
  merged[grid.Id(7, 7)] = 3;
  std::vector<std::int64_t> members = { 42 };
  std::vector<std::int64_t> offsets = { 0 };
  toon::AppendMembers(search, 2, merged.data(), 5, members, offsets);
  EXPECT_EQ(offsets, (std::vector<std::int64_t>{ 0, 1, 4 }));
  EXPECT_EQ(members,
    (std::vector<std::int64_t>{ 42, grid.Id(1, 1), grid.Id(2, 1), grid.Id(3, 1), grid.Id(6, 6),
      grid.Id(7, 6), grid.Id(6, 7) }));
}

// NormalSmoothing's averaging by hand: a triangle soup of two triangles on a square (six
// points, four positions, welded along the diagonal), each point with its own normal.
TEST(MeshGraph, SmoothNormalsAveragesTheWeldedOneRing)
{
  // Triangles (0, 1, 2) and (3, 4, 5); 3 sits on 2 and 5 on 0: the shared diagonal.
  const std::vector<double> points = { 0, 0, 0, 1, 0, 0, 1, 1, 0, 1, 1, 0, 0, 1, 0, 0, 0, 0 };
  const std::vector<std::int64_t> offsets = { 0, 3, 6 };
  const std::vector<std::int64_t> connectivity = { 0, 1, 2, 3, 4, 5 };
  toon::PolygonList polygons;
  polygons.Offsets = offsets.data();
  polygons.Connectivity = connectivity.data();
  polygons.NumberOfCells = 2;
  toon::MeshGraph graph;
  std::string error;
  ASSERT_TRUE(graph.Build(points.data(), 6, polygons, &error)) << error;
  const std::vector<double> normals = { 1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 0 };
  std::vector<double> out(18);
  graph.SmoothNormals(normals.data(), 0, out.data());
  EXPECT_EQ(out, normals);
  graph.SmoothNormals(normals.data(), 1, out.data());
  // Point 1 (alone at its position): itself and its two neighbours 0 and 2.
  const double third = 1.0 / std::sqrt(3.0);
  EXPECT_NEAR(out[3], third, 1e-15);
  EXPECT_NEAR(out[4], third, 1e-15);
  EXPECT_NEAR(out[5], third, 1e-15);
  // Points 2 and 3 (one weld group): 2, 3 and their edge neighbours 0, 1 and 4, 5 (5's
  // normal is zero and counts as nothing): (1, 1, 3); points 0 and 5 the same.
  const double norm = std::sqrt(11.0);
  for (std::size_t p : { 0U, 2U, 3U, 5U })
  {
    EXPECT_NEAR(out[3 * p], 1.0 / norm, 1e-15) << p;
    EXPECT_NEAR(out[3 * p + 1], 1.0 / norm, 1e-15) << p;
    EXPECT_NEAR(out[3 * p + 2], 3.0 / norm, 1e-15) << p;
  }
  // A constant field stays as it is over any number of rings.
  const std::vector<double> up = { 0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1 };
  graph.SmoothNormals(up.data(), 5, out.data());
  EXPECT_EQ(out, up);
}

namespace
{
/// The weld groups of `points` by brute force (an ordered map of positions, where -0 and +0
/// compare equal; NaN and infinite coordinates alone), numbered by their smallest point ids.
template <typename Real>
std::vector<toon::VertexId> BruteForceWeldGroups(const std::vector<Real>& points)
{
  std::map<std::array<Real, 3>, toon::VertexId> groupAt;
  std::vector<toon::VertexId> groups(points.size() / 3);
  toon::VertexId next = 0;
  for (std::size_t p = 0; p < groups.size(); ++p)
  {
    const std::array<Real, 3> x = { points[3 * p], points[3 * p + 1], points[3 * p + 2] };
    if (!std::isfinite(x[0]) || !std::isfinite(x[1]) || !std::isfinite(x[2]))
    {
      groups[p] = next++;
      continue;
    }
    const auto found = groupAt.emplace(x, next);
    groups[p] = found.second ? next++ : found.first->second;
  }
  return groups;
}

/// `count` points on a coarse lattice (many share a position), some with -0 for +0, some NaN
/// or infinite; `seed` varies them.
template <typename Real>
std::vector<Real> LatticePoints(std::size_t count, int side, unsigned seed)
{
  std::vector<Real> points(3 * count);
  unsigned state = seed;
  const auto next = [&state]() { return state = state * 1664525U + 1013904223U; };
  for (Real& x : points)
  {
    x = static_cast<Real>(static_cast<int>((next() >> 8U) % static_cast<unsigned>(side))) *
      Real(0.25);
    if (x == Real(0) && next() % 2 == 0)
    {
      x = -x;
    }
  }
  for (std::size_t p = 0; p < count; p += 997)
  {
    points[3 * p + (p % 3)] =
      p % 2 ? std::numeric_limits<Real>::quiet_NaN() : std::numeric_limits<Real>::infinity();
  }
  return points;
}

template <typename Real>
void ExpectWeldsAsBruteForce()
{
  // 60,000 points: many buckets of the partitioned grouping, thousands of coincidences.
  constexpr std::size_t Count = 60000;
  const std::vector<std::int64_t> offsets = { 0 };
  const toon::PolygonList none{ offsets.data(), nullptr, 0 };
  for (const int side : { 1, 30, 60, 1000000 }) // 1: every finite point at one position
  {
    const std::vector<Real> points = LatticePoints<Real>(Count, side, 7U + side);
    toon::MeshGraph graph;
    ASSERT_TRUE(graph.Build(points.data(), Count, none, nullptr));
    const std::vector<toon::VertexId> expected = BruteForceWeldGroups(points);
    const toon::VertexId groups = 1 + *std::max_element(expected.begin(), expected.end());
    EXPECT_EQ(graph.NumberOfWeldedVertices(), groups) << side;
    for (std::size_t p = 0; p < Count; ++p)
    {
      ASSERT_EQ(graph.WeldGroup(static_cast<toon::VertexId>(p)), expected[p]) << side << " " << p;
    }
    // A time step to other positions: the groups of a fresh graph (changed, UpdatePoints
    // says, unless the lattice is too fine for points to meet); the same step again changes
    // nothing.
    const std::vector<Real> moved = LatticePoints<Real>(Count, side, 11U + side);
    const std::vector<toon::VertexId> after = BruteForceWeldGroups(moved);
    EXPECT_EQ(graph.UpdatePoints(moved.data()), after != expected) << side;
    EXPECT_EQ(after != expected, side > 1 && side < 1000) << side;
    for (std::size_t p = 0; p < Count; ++p)
    {
      ASSERT_EQ(graph.WeldGroup(static_cast<toon::VertexId>(p)), after[p]) << side << " " << p;
    }
    EXPECT_FALSE(graph.UpdatePoints(moved.data())) << side;
  }
}
}

// The weld groups equal a brute-force grouping of the same points (single and double
// precision, -0 on +0, non-finite points alone), on a fresh graph and after a time step.
TEST(MeshGraph, WeldGroupsAreThoseOfABruteForceGrouping)
{
  ExpectWeldsAsBruteForce<double>();
  ExpectWeldsAsBruteForce<float>();
}

// Welding by ranges (what threads run: here each item alone, last first) gives the groups of
// one range.
TEST(MeshGraph, WeldGroupsByRangesAreThoseOfOneRange)
{
  constexpr std::size_t Count = 300000; // from the chunk size on, the ranges are used
  const std::vector<double> points = LatticePoints<double>(Count, 60, 5U);
  const std::vector<std::int64_t> offsets = { 0 };
  const toon::PolygonList none{ offsets.data(), nullptr, 0 };
  int calls = 0;
  const toon::MeshGraph::RangeRunner backwards =
    [&calls](std::int64_t count, const toon::MeshGraph::RangeBody& body)
  {
    ++calls;
    for (std::int64_t item = count - 1; item >= 0; --item)
    {
      body(item, item + 1);
    }
  };
  toon::MeshGraph one;
  toon::MeshGraph ranges;
  ASSERT_TRUE(one.Build(points.data(), Count, none, nullptr));
  ASSERT_TRUE(ranges.Build(points.data(), Count, none, nullptr, backwards));
  EXPECT_EQ(calls, 3); // count, scatter, match
  ASSERT_EQ(ranges.NumberOfWeldedVertices(), one.NumberOfWeldedVertices());
  EXPECT_LT(one.NumberOfWeldedVertices(), static_cast<toon::VertexId>(Count));
  for (toon::VertexId p = 0; p < static_cast<toon::VertexId>(Count); ++p)
  {
    ASSERT_EQ(ranges.WeldGroup(p), one.WeldGroup(p)) << p;
  }
}
