// SPDX-License-Identifier: BSD-3-Clause
// What each up-vector construction costs against cluster size, and what the OBB choices
// (convex hull first, a cap on the points handed to CGAL's optimizer, reuse) cost and change;
// VTK's vtkOBBTree::ComputeOBB (a PCA box) as the peer of our PCA axis.
#include "HighlightProjector.h"

#include "vtkNew.h"
#include "vtkOBBTree.h"
#include "vtkPoints.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/optimal_bounding_box.h>

#include <benchmark/benchmark.h>

#include <array>
#include <cmath>
#include <random>
#include <vector>

namespace
{
using toon::Vector3;

/// A highlight-like cluster: n points on an elongated cap (3:1) of a curved surface.
std::vector<Vector3> Cluster(std::size_t n)
{
  std::mt19937 random(11);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::vector<Vector3> points;
  while (points.size() < n)
  {
    const double u = unit(random), v = unit(random);
    if (u * u + v * v <= 1.0)
    {
      const double x = 0.3 * u, y = 0.1 * v;
      points.push_back({ x, y, -0.5 * (x * x + y * y) });
    }
  }
  return points;
}

double AngleDegrees(const Vector3& a, const Vector3& b)
{
  const double dot = std::abs(a[0] * b[0] + a[1] * b[1] + a[2] * b[2]) /
    std::sqrt(
      (a[0] * a[0] + a[1] * a[1] + a[2] * a[2]) * (b[0] * b[0] + b[1] * b[1] + b[2] * b[2]));
  return std::acos(std::min(1.0, dot)) * 180.0 / M_PI;
}

/// CGAL's optimal OBB on every point of the cluster, as the paper would call it.
void CgalObbOnAllPoints(benchmark::State& state)
{
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  std::vector<K::Point_3> points;
  for (const Vector3& q : Cluster(static_cast<std::size_t>(state.range(0))))
  {
    points.emplace_back(q[0], q[1], q[2]);
  }
  for (auto _ : state)
  {
    std::array<K::Point_3, 8> box;
    CGAL::oriented_bounding_box(points, box, CGAL::parameters::random_seed(0));
    benchmark::DoNotOptimize(box);
  }
}

/// Ours: convex hull, at most `cap` hull vertices, seeded optimizer. Reports the angle to
/// the uncapped axis.
void ObbHullCapped(benchmark::State& state)
{
  const auto points = Cluster(static_cast<std::size_t>(state.range(0)));
  const auto cap = static_cast<std::size_t>(state.range(1));
  Vector3 axis{};
  for (auto _ : state)
  {
    benchmark::DoNotOptimize(toon::ObbLongestAxis(points, cap, 0, axis));
  }
  Vector3 full{};
  toon::ObbLongestAxis(points, 1U << 30, 0, full);
  state.counters["degrees_from_uncapped"] = AngleDegrees(axis, full);
}

void Pca(benchmark::State& state)
{
  const auto points = Cluster(static_cast<std::size_t>(state.range(0)));
  for (auto _ : state)
  {
    benchmark::DoNotOptimize(toon::PrincipalAxis(points));
  }
}

/// VTK's PCA box on the same points; reports the angle of its longest axis to ours.
void VtkObbTreeComputeObb(benchmark::State& state)
{
  const auto cluster = Cluster(static_cast<std::size_t>(state.range(0)));
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  for (const Vector3& q : cluster)
  {
    points->InsertNextPoint(q.data());
  }
  double corner[3], longest[3], middle[3], shortest[3], size[3];
  for (auto _ : state)
  {
    vtkOBBTree::ComputeOBB(points, corner, longest, middle, shortest, size);
    benchmark::DoNotOptimize(longest);
  }
  const Vector3 ours = toon::PrincipalAxis(cluster);
  state.counters["degrees_from_our_pca"] =
    AngleDegrees({ longest[0], longest[1], longest[2] }, ours);
}

void MinRectangle(benchmark::State& state)
{
  const auto points = Cluster(static_cast<std::size_t>(state.range(0)));
  Vector3 axis{};
  for (auto _ : state)
  {
    benchmark::DoNotOptimize(toon::MinRectangleAxis(points, { 0.0, 0.0, -1.0 }, axis));
  }
}

void CurvatureJet(benchmark::State& state)
{
  const auto points = Cluster(static_cast<std::size_t>(state.range(0)));
  Vector3 direction{};
  for (auto _ : state)
  {
    benchmark::DoNotOptimize(toon::MinimalCurvatureDirection(points, 0.1, direction));
  }
}

/// A whole projector, fresh or with the OBB axis reused from the previous frame.
void Projector(benchmark::State& state)
{
  toon::ClusterGeometry cluster;
  cluster.Points = Cluster(static_cast<std::size_t>(state.range(0)));
  cluster.MeanNormal = { 0.0, 0.0, 1.0 };
  toon::ProjectorParameters parameters;
  Vector3 axis{};
  toon::ComputeProjector(cluster, parameters, nullptr, &axis);
  const bool reuse = state.range(1) != 0;
  for (auto _ : state)
  {
    benchmark::DoNotOptimize(toon::ComputeProjector(cluster, parameters, reuse ? &axis : nullptr));
  }
}
}

BENCHMARK(CgalObbOnAllPoints)
  ->Arg(10)
  ->Arg(100)
  ->Arg(1000)
  ->Arg(13000)
  ->Unit(benchmark::kMillisecond);
BENCHMARK(ObbHullCapped)
  ->Args({ 10, 64 })
  ->Args({ 100, 64 })
  ->Args({ 1000, 64 })
  ->Args({ 13000, 64 })
  ->Args({ 13000, 16 })
  ->Args({ 13000, 1 << 30 })
  ->Unit(benchmark::kMillisecond);
BENCHMARK(Pca)->Arg(10)->Arg(1000)->Arg(13000)->Unit(benchmark::kMillisecond);
BENCHMARK(VtkObbTreeComputeObb)->Arg(10)->Arg(1000)->Arg(13000)->Unit(benchmark::kMillisecond);
BENCHMARK(MinRectangle)->Arg(10)->Arg(1000)->Arg(13000)->Unit(benchmark::kMillisecond);
BENCHMARK(CurvatureJet)->Arg(24)->Arg(100)->Unit(benchmark::kMillisecond);
BENCHMARK(Projector)->Args({ 1000, 0 })->Args({ 1000, 1 })->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
