// SPDX-License-Identifier: BSD-3-Clause
// toon::PointGrid, its grid and its scans, against brute force: the k nearest points
// (distance, then id) for queries inside and outside the points' box, on clouds that are
// solid, flat, straight, a single point, full of duplicates, with non-finite points, and in
// float and double.
#include "Geometry.h"
#include "PointGrid.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <utility>
#include <vector>

namespace
{
template <typename Real>
std::vector<std::int64_t> BruteForce(const std::vector<Real>& xyz, const double at[3], int k)
{
  std::vector<std::pair<double, std::int64_t>> all;
  for (std::size_t p = 0; p < xyz.size() / 3; ++p)
  {
    const Real* x = xyz.data() + 3 * p;
    if (!std::isfinite(x[0]) || !std::isfinite(x[1]) || !std::isfinite(x[2]))
    {
      continue;
    }
    const double d[3] = { x[0] - at[0], x[1] - at[1], x[2] - at[2] };
    all.emplace_back(d[0] * d[0] + d[1] * d[1] + d[2] * d[2], static_cast<std::int64_t>(p));
  }
  std::sort(all.begin(), all.end());
  all.resize(std::min(all.size(), static_cast<std::size_t>(k)));
  std::vector<std::int64_t> ids;
  ids.reserve(all.size());
  for (const auto& e : all)
  {
    ids.push_back(e.second);
  }
  return ids;
}

template <typename Real>
void ExpectLikeBruteForce(const std::vector<Real>& xyz, const char* what)
{
  toon::PointGrid grid;
  const auto n = static_cast<std::int64_t>(xyz.size() / 3);
  grid.Build(xyz.data(), n);
  std::mt19937_64 random(11);
  std::uniform_real_distribution<double> coordinate(-1.5, 1.5);
  std::vector<std::int64_t> found;
  for (int query = 0; query < 200; ++query)
  {
    double at[3] = { coordinate(random), coordinate(random), coordinate(random) };
    if (query % 4 == 0 && n > 0)
    {
      const std::int64_t p = query % n; // on a mesh point, as the filter asks
      for (int a = 0; a < 3; ++a)
      {
        at[a] = std::isfinite(xyz[3 * p + a]) ? xyz[3 * p + a] : 0.0;
      }
    }
    for (int k : { 1, 7, 30 })
    {
      const std::vector<std::int64_t> expected = BruteForce(xyz, at, k);
      grid.Nearest(xyz.data(), at, k, found);
      EXPECT_EQ(found, expected) << what << ", query " << query << ", k " << k;
      toon::PointGrid::ScanNearest(xyz.data(), n, at, k, found);
      EXPECT_EQ(found, expected) << what << ", scan, query " << query << ", k " << k;
    }
  }
}
}

TEST(PointGrid, NearestPointsAreThoseOfBruteForce)
{
  std::mt19937_64 random(3);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::vector<double> solid;
  std::vector<float> flat;
  std::vector<double> straight;
  std::vector<double> duplicated;
  std::vector<double> hostile;
  for (int p = 0; p < 3000; ++p)
  {
    const double x = unit(random), y = unit(random), z = unit(random);
    solid.insert(solid.end(), { x, y, z });
    flat.insert(flat.end(), { static_cast<float>(x), static_cast<float>(y), 0.25f });
    straight.insert(straight.end(), { x, 2.0 * x, 0.0 });
    // A grid of 10 positions per axis, each used several times: ties everywhere.
    duplicated.insert(
      duplicated.end(), { std::round(5 * x) / 5, std::round(5 * y) / 5, std::round(5 * z) / 5 });
    const double bad = p % 7 == 0 ? std::numeric_limits<double>::quiet_NaN()
                                  : (p % 11 == 0 ? std::numeric_limits<double>::infinity() : z);
    hostile.insert(hostile.end(), { x, y, bad });
  }
  ExpectLikeBruteForce(solid, "solid");
  ExpectLikeBruteForce(flat, "flat, float");
  ExpectLikeBruteForce(straight, "straight");
  ExpectLikeBruteForce(duplicated, "duplicated");
  ExpectLikeBruteForce(hostile, "non-finite points");
  ExpectLikeBruteForce(std::vector<double>{ 0.5, 0.5, 0.5 }, "one point");
  ExpectLikeBruteForce(std::vector<double>{}, "no point");
  const double nan = std::numeric_limits<double>::quiet_NaN();
  ExpectLikeBruteForce(std::vector<double>{ nan, 0, 0, 0, nan, 0 }, "only non-finite points");
}

TEST(PointGrid, AtFindsExactlyThePointsAtAPosition)
{
  // A float cloud on a coarse lattice (many duplicates), with a non-finite point: At gives
  // the ids a scan for equal coordinates gives, for every point and for positions between.
  std::mt19937 random(7);
  std::uniform_int_distribution<int> lattice(0, 9);
  std::vector<float> xyz;
  for (int p = 0; p < 3000; ++p)
  {
    for (int k = 0; k < 3; ++k)
    {
      xyz.push_back(0.25F * static_cast<float>(lattice(random)) - 1.0F);
    }
  }
  xyz[30] = std::numeric_limits<float>::quiet_NaN();
  toon::PointGrid grid;
  grid.Build(xyz.data(), static_cast<std::int64_t>(xyz.size() / 3));
  std::vector<std::int64_t> found;
  for (std::size_t q = 0; q < xyz.size() / 3; q += 7)
  {
    const double at[3] = { xyz[3 * q], xyz[3 * q + 1], xyz[3 * q + 2] };
    std::vector<std::int64_t> expected;
    for (std::size_t p = 0; p < xyz.size() / 3; ++p)
    {
      if (xyz[3 * p] == at[0] && xyz[3 * p + 1] == at[1] && xyz[3 * p + 2] == at[2])
      {
        expected.push_back(static_cast<std::int64_t>(p));
      }
    }
    grid.At(xyz.data(), at, found);
    ASSERT_EQ(found, expected) << "point " << q;
    toon::PointGrid::ScanAt(xyz.data(), static_cast<std::int64_t>(xyz.size() / 3), at, found);
    ASSERT_EQ(found, expected) << "scan, point " << q;
  }
  const double between[3] = { 0.1, 0.1, 0.1 };
  grid.At(xyz.data(), between, found);
  EXPECT_TRUE(found.empty());
  toon::PointGrid::ScanAt(xyz.data(), static_cast<std::int64_t>(xyz.size() / 3), between, found);
  EXPECT_TRUE(found.empty());
  const double outside[3] = { 5.0, -7.0, 0.0 };
  grid.At(xyz.data(), outside, found);
  EXPECT_TRUE(found.empty());
}

namespace
{
/// toon::FiniteBounds (the grid's and the float copy's bounds) against a loop over the
/// points: every count from 0 to 40 (the vector blocks and the tails), ranges that do not
/// start at 0, and points with a NaN or an infinite coordinate (whose other coordinates
/// must not count), in float and double.
template <typename Real>
void ExpectBoundsOfFinitePoints()
{
  std::mt19937 random(11);
  std::uniform_real_distribution<double> value(-50.0, 50.0);
  for (int trial = 0; trial < 4; ++trial)
  {
    for (std::int64_t count = 0; count <= 40; ++count)
    {
      const std::int64_t first = trial % 2 == 0 ? 0 : 3;
      std::vector<Real> xyz(static_cast<std::size_t>(3 * (first + count)));
      for (Real& x : xyz)
      {
        x = static_cast<Real>(value(random));
      }
      if (trial >= 2 && count > 0)
      {
        // One point with a NaN, one with an infinity: their other coordinates are the
        // extremes, which only a wrong rule would count.
        const auto bad = static_cast<std::size_t>(3 * (first + count / 2));
        xyz[bad] = std::numeric_limits<Real>::quiet_NaN();
        xyz[bad + 1] = static_cast<Real>(1e6);
        xyz[bad + 2] = static_cast<Real>(-1e6);
        const auto inf = static_cast<std::size_t>(3 * (first + count - 1));
        xyz[inf + 1] = std::numeric_limits<Real>::infinity();
        xyz[inf] = static_cast<Real>(2e6);
      }
      double low[3] = { 0, 0, 0 };
      double high[3] = { 0, 0, 0 };
      const std::int64_t finite = toon::FiniteBounds(xyz.data(), first, first + count, low, high);
      std::int64_t expected = 0;
      double expectedLow[3] = { INFINITY, INFINITY, INFINITY };
      double expectedHigh[3] = { -INFINITY, -INFINITY, -INFINITY };
      for (std::int64_t p = first; p < first + count; ++p)
      {
        const Real* x = xyz.data() + 3 * p;
        if (std::isfinite(x[0]) && std::isfinite(x[1]) && std::isfinite(x[2]))
        {
          ++expected;
          for (int k = 0; k < 3; ++k)
          {
            expectedLow[k] = std::min(expectedLow[k], static_cast<double>(x[k]));
            expectedHigh[k] = std::max(expectedHigh[k], static_cast<double>(x[k]));
          }
        }
      }
      ASSERT_EQ(finite, expected) << "count " << count << ", trial " << trial;
      for (int k = 0; k < 3; ++k)
      {
        ASSERT_EQ(low[k], expectedLow[k]) << "count " << count << ", trial " << trial;
        ASSERT_EQ(high[k], expectedHigh[k]) << "count " << count << ", trial " << trial;
      }
    }
  }
}
}

TEST(PointGrid, BoundsAreThoseOfTheFinitePoints)
{
  ExpectBoundsOfFinitePoints<float>();
  ExpectBoundsOfFinitePoints<double>();
}
