// SPDX-License-Identifier: BSD-3-Clause
// The exact search's patch bounds against Eq. (1) evaluated at every point: on bumpy grids
// with noisy normals, for lights and eyes far and near (inside the patches' spheres too),
// with and without a similarity transform, every patch's and group's bound is at least the
// largest intensity in it, and every point's half vector lies within the bounded spread.
#include "MeshGraph.h"
#include "NormalConePatches.h"
#include "ReflectionModel.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

namespace
{
/// An n x n grid of triangles with random heights and random normals around +z.
struct BumpyGrid
{
  std::vector<double> Points;
  std::vector<double> Normals;
  std::vector<std::int64_t> Offsets{ 0 };
  std::vector<std::int64_t> Connectivity;

  BumpyGrid(int n, double noise, std::uint32_t seed)
  {
    std::mt19937 random(seed);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    for (int j = 0; j < n; ++j)
    {
      for (int i = 0; i < n; ++i)
      {
        Points.insert(Points.end(), { i / double(n), j / double(n), 0.05 * unit(random) });
        Normals.insert(Normals.end(), { noise * unit(random), noise * unit(random), 1.0 });
      }
    }
    for (int j = 0; j + 1 < n; ++j)
    {
      for (int i = 0; i + 1 < n; ++i)
      {
        const std::int64_t a = j * n + i, b = a + 1, c = a + n + 1, d = a + n;
        Connectivity.insert(Connectivity.end(), { a, b, c, a, c, d });
        Offsets.push_back(static_cast<std::int64_t>(Connectivity.size()) - 3);
        Offsets.push_back(static_cast<std::int64_t>(Connectivity.size()));
      }
    }
  }

  toon::PolygonList Polygons() const
  {
    return { Offsets.data(), Connectivity.data(), static_cast<std::int64_t>(Offsets.size()) - 1 };
  }
};

/// x through the row-major 4x4 `m` (w = 1 for points, 0 for directions).
void Apply(const double* m, const double* x, double w, double* out)
{
  for (std::size_t r = 0; r < 3; ++r)
  {
    out[r] = m[4 * r] * x[0] + m[4 * r + 1] * x[1] + m[4 * r + 2] * x[2] + m[4 * r + 3] * w;
  }
}

double Dot(const double* a, const double* b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

void Normalize(double* v)
{
  const double length = std::sqrt(Dot(v, v));
  v[0] /= length;
  v[1] /= length;
  v[2] /= length;
}

/// The unit half vector at world point x.
void HalfVector(const toon::ViewSetup& view, const double* x, double* h)
{
  double l[3];
  double v[3];
  for (int k = 0; k < 3; ++k)
  {
    l[k] = view.LightPositional ? view.LightVector[k] - x[k] : view.LightVector[k];
    v[k] = view.ViewParallel ? view.EyeVector[k] : view.EyeVector[k] - x[k];
  }
  Normalize(l);
  Normalize(v);
  for (int k = 0; k < 3; ++k)
  {
    h[k] = l[k] + v[k];
  }
  Normalize(h);
}
}

TEST(NormalConePatches, BoundsHoldEveryPointsIntensityAndHalfVector)
{
  // A rotation by 30 degrees about z, scaled by 1.7, moved: a similarity.
  const double c = std::cos(0.5235987755982988);
  const double s = std::sin(0.5235987755982988);
  const double similarity[16] = { 1.7 * c, -1.7 * s, 0.0, 0.3, 1.7 * s, 1.7 * c, 0.0, -0.2, 0.0,
    0.0, 1.7, 0.1, 0.0, 0.0, 0.0, 1.0 };
  std::mt19937 random(7);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  long checkedPoints = 0;
  long tightPatches = 0;
  for (double noise : { 0.0, 0.2, 1.0 })
  {
    const BumpyGrid grid(40, noise, 11);
    const std::int64_t n = static_cast<std::int64_t>(grid.Points.size() / 3);
    toon::MeshGraph graph;
    std::string error;
    ASSERT_TRUE(graph.Build(grid.Points.data(), n, grid.Polygons(), &error)) << error;
    toon::NormalConePatches patches;
    patches.Build(graph, grid.Points.data(), grid.Normals.data(), 16);
    for (int trial = 0; trial < 24; ++trial)
    {
      const double* model = (trial % 2) ? similarity : nullptr;
      toon::ViewSetup view;
      view.LightPositional = (trial / 2) % 2 == 0;
      view.ViewParallel = (trial / 4) % 2 == 0;
      // Far, near, and (every sixth trial) right above the grid, inside patch spheres.
      const double reach = (trial % 6 == 5) ? 0.08 : (trial % 3 == 0 ? 5.0 : 1.2);
      for (int k = 0; k < 3; ++k)
      {
        view.LightVector[k] = reach * unit(random);
        view.EyeVector[k] = reach * unit(random);
      }
      view.LightVector[2] = std::abs(view.LightVector[2]) + (view.LightPositional ? 0.06 : 0.2);
      view.EyeVector[2] = std::abs(view.EyeVector[2]) + (view.ViewParallel ? 0.2 : 0.06);
      if (!view.LightPositional)
      {
        Normalize(view.LightVector);
      }
      if (view.ViewParallel)
      {
        Normalize(view.EyeVector);
      }
      toon::Material material;
      material.SpecularPower = (trial % 3 == 1) ? 200.0 : 12.5;
      std::vector<double> patchLargest(static_cast<std::size_t>(patches.NumberOfPatches()));
      for (std::int32_t patch = 0; patch < patches.NumberOfPatches(); ++patch)
      {
        toon::NormalConePatches::HalfVectorBound halfVector;
        const double bound = patches.IntensityBound(patch, material, view, model, &halfVector);
        double largest = 0.0;
        for (const toon::VertexId* p = patches.PatchBegin(patch); p != patches.PatchEnd(patch); ++p)
        {
          double x[3];
          double m[3];
          const double* point = grid.Points.data() + 3 * static_cast<std::ptrdiff_t>(*p);
          const double* normal = grid.Normals.data() + 3 * static_cast<std::ptrdiff_t>(*p);
          if (model)
          {
            Apply(model, point, 1.0, x);
            Apply(model, normal, 0.0, m); // a similarity turns normals as it turns vectors
          }
          else
          {
            std::copy(point, point + 3, x);
            std::copy(normal, normal + 3, m);
          }
          Normalize(m);
          const double intensity = toon::EvaluateIntensity(material, view, x, m);
          largest = std::max(largest, intensity);
          ASSERT_GE(bound, intensity)
            << "noise " << noise << ", trial " << trial << ", patch " << patch << ", point " << *p;
          if (halfVector.Known)
          {
            // Direction is in the patch's own frame: take it to world before comparing.
            double direction[3];
            if (model)
            {
              Apply(model, halfVector.Direction, 0.0, direction);
              Normalize(direction);
            }
            else
            {
              std::copy(halfVector.Direction, halfVector.Direction + 3, direction);
            }
            double h[3];
            HalfVector(view, x, h);
            ASSERT_GE(Dot(h, direction), halfVector.CosSpread - 1e-12)
              << "noise " << noise << ", trial " << trial << ", patch " << patch;
          }
          ++checkedPoints;
        }
        patchLargest[static_cast<std::size_t>(patch)] = largest;
        // Not only safe but useful: mostly within a few percent of the truth far away.
        if (bound <= largest * 1.05 + 1e-9)
        {
          ++tightPatches;
        }
      }
      for (std::int32_t group = 0; group < patches.NumberOfGroups(); ++group)
      {
        const double bound = patches.GroupIntensityBound(group, material, view, model);
        for (const std::int32_t* patch = patches.GroupBegin(group);
             patch != patches.GroupEnd(group); ++patch)
        {
          ASSERT_GE(bound, patchLargest[static_cast<std::size_t>(*patch)])
            << "noise " << noise << ", trial " << trial << ", group " << group;
        }
      }
    }
  }
  EXPECT_EQ(checkedPoints, 3L * 24L * 40L * 40L);
  EXPECT_GT(tightPatches, 0);
}
