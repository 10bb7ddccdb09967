// SPDX-License-Identifier: BSD-3-Clause
// Projectors on hard cases, each in every up-vector mode and both projections: every output
// finite, the frame orthonormal to 1e-9, identical bits over two runs, and the documented
// fallback where the construction degenerates.
#include "HighlightProjector.h"

#include <Eigen/Geometry>
#include <Eigen/QR>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <functional>
#include <limits>
#include <random>

namespace
{
using toon::ClusterGeometry;
using toon::Projector;
using toon::UpSource;
using toon::UpVectorMode;
using toon::Vector3;

const UpVectorMode Modes[] = { UpVectorMode::OBB, UpVectorMode::PCA, UpVectorMode::MinRectangle,
  UpVectorMode::Curvature };
const toon::ProjectionMode Projections[] = { toon::ProjectionMode::Orthographic,
  toon::ProjectionMode::Perspective };

double Dot(const Vector3& a, const Vector3& b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

bool Finite(const double* v, std::size_t n)
{
  for (std::size_t i = 0; i < n; ++i)
  {
    if (!std::isfinite(v[i]))
    {
      return false;
    }
  }
  return true;
}

/// The guarantees every projector must meet.
void ExpectValid(const Projector& p, const std::string& label)
{
  EXPECT_TRUE(Finite(p.Position.data(), 3)) << label;
  EXPECT_TRUE(Finite(p.Look.data(), 3) && Finite(p.Up.data(), 3) && Finite(p.Right.data(), 3))
    << label;
  EXPECT_TRUE(Finite(p.Matrix.data(), 16) && Finite(p.RelativeMatrix.data(), 16)) << label;
  EXPECT_TRUE(Finite(p.DepthRange.data(), 2) && std::isfinite(p.Extent)) << label;
  EXPECT_LT(std::abs(std::sqrt(Dot(p.Look, p.Look)) - 1.0), 1e-9) << label;
  EXPECT_LT(std::abs(std::sqrt(Dot(p.Up, p.Up)) - 1.0), 1e-9) << label;
  EXPECT_LT(std::abs(std::sqrt(Dot(p.Right, p.Right)) - 1.0), 1e-9) << label;
  EXPECT_LT(std::abs(Dot(p.Look, p.Up)), 1e-9) << label;
  EXPECT_LT(std::abs(Dot(p.Look, p.Right)), 1e-9) << label;
  EXPECT_LT(std::abs(Dot(p.Up, p.Right)), 1e-9) << label;
  EXPECT_GT(p.Extent, 0.0) << label;
  EXPECT_LT(p.DepthRange[0], p.DepthRange[1]) << label;
}

/// Bit-for-bit equality (NaN payloads and the sign of zero included).
template <std::size_t N>
bool BitsEqual(const std::array<double, N>& a, const std::array<double, N>& b)
{
  for (std::size_t i = 0; i < N; ++i)
  {
    std::uint64_t x = 0;
    std::uint64_t y = 0;
    std::memcpy(&x, &a[i], sizeof(x));
    std::memcpy(&y, &b[i], sizeof(y));
    if (x != y)
    {
      return false;
    }
  }
  return true;
}

bool SameBits(const Projector& a, const Projector& b)
{
  return BitsEqual(a.Position, b.Position) && BitsEqual(a.Up, b.Up) &&
    BitsEqual(a.Right, b.Right) && BitsEqual(a.Matrix, b.Matrix) &&
    BitsEqual(a.DepthRange, b.DepthRange) && a.Extent == b.Extent && a.Source == b.Source;
}

/// Runs `check` on the projector of `cluster` in every mode and projection, after checking
/// validity and bit-for-bit determinism.
void ForEveryMode(const ClusterGeometry& cluster, const std::string& name,
  const std::function<void(UpVectorMode, const Projector&)>& check = nullptr)
{
  for (UpVectorMode mode : Modes)
  {
    for (toon::ProjectionMode projection : Projections)
    {
      toon::ProjectorParameters parameters;
      parameters.UpMode = mode;
      parameters.Projection = projection;
      const std::string label = name + " mode " + std::to_string(int(mode)) + " projection " +
        std::to_string(int(projection));
      const Projector first = toon::ComputeProjector(cluster, parameters);
      const Projector second = toon::ComputeProjector(cluster, parameters);
      ExpectValid(first, label);
      EXPECT_TRUE(SameBits(first, second)) << label;
      // The cluster's own points land inside the pattern's frustum.
      for (const Vector3& p : cluster.Points)
      {
        const auto st = toon::ProjectTextureCoordinates(first, p);
        EXPECT_TRUE(st[0] >= 0.0 && st[0] <= 1.0 && st[1] >= 0.0 && st[1] <= 1.0)
          << label << ": (" << st[0] << ", " << st[1] << ")";
      }
      if (check)
      {
        check(mode, first);
      }
    }
  }
}

/// A point cloud on the plane z = 0 around the origin, in a rectangle a x b turned by angle.
std::vector<Vector3> Rectangle(double a, double b, double angle, int na, int nb)
{
  std::vector<Vector3> points;
  points.reserve(static_cast<std::size_t>(na) * nb);
  const double c = std::cos(angle), s = std::sin(angle);
  for (int i = 0; i < na; ++i)
  {
    for (int j = 0; j < nb; ++j)
    {
      const double x = a * (double(i) / (na - 1) - 0.5);
      const double y = b * (double(j) / (nb - 1) - 0.5);
      points.push_back({ c * x - s * y, s * x + c * y, 0.0 });
    }
  }
  return points;
}

/// A round cap of the unit sphere around +z: rings of regular polygons.
std::vector<Vector3> RoundCap(double jitter = 0.0)
{
  std::mt19937 random(5);
  std::uniform_real_distribution<double> noise(-jitter, jitter);
  std::vector<Vector3> points = { { 0, 0, 1 } };
  for (int ring = 1; ring <= 4; ++ring)
  {
    const double polar = 0.05 * ring;
    for (int k = 0; k < 6 * ring; ++k)
    {
      const double azimuth = 2.0 * M_PI * k / (6 * ring);
      points.push_back({ std::sin(polar) * std::cos(azimuth) + noise(random),
        std::sin(polar) * std::sin(azimuth) + noise(random), std::cos(polar) });
    }
  }
  return points;
}

ClusterGeometry Make(const std::vector<Vector3>& points, Vector3 normal = { 0, 0, 1 })
{
  ClusterGeometry cluster;
  cluster.Points = points;
  for (const Vector3& p : points)
  {
    for (int k = 0; k < 3; ++k)
    {
      cluster.Center[k] += p[k] / double(points.size());
    }
  }
  cluster.MeanNormal = normal;
  cluster.Spacing = 0.05;
  return cluster;
}

double Parallelism(const Vector3& a, const Vector3& b)
{
  return std::abs(Dot(a, b)) / std::sqrt(Dot(a, a) * Dot(b, b));
}
}

TEST(Projector, SingleVertex)
{
  ForEveryMode(Make({ { 0.3, -0.2, 0.9 } }), "single",
    [](UpVectorMode, const Projector& p)
    {
      EXPECT_EQ(p.Source, UpSource::Reference);
      EXPECT_NEAR(p.Up[1], 1.0, 1e-12);          // +y projected on the plane normal to z
      EXPECT_NEAR(p.Extent, 0.05 * 1.25, 1e-12); // the vertex spacing plus the margin
    });
}

TEST(Projector, TwoVertices)
{
  ForEveryMode(Make({ { 0, 0, 0 }, { 1, 0.5, 0 } }), "two",
    [](UpVectorMode mode, const Projector& p)
    {
      if (mode != UpVectorMode::Curvature)
      {
        EXPECT_GT(Parallelism(p.Up, { 1, 0.5, 0 }), 1.0 - 1e-12);
        EXPECT_EQ(p.Source, mode == UpVectorMode::PCA ? UpSource::Mode : UpSource::PrincipalAxis);
      }
    });
}

TEST(Projector, CollinearVertices)
{
  std::vector<Vector3> line;
  line.reserve(12);
  for (int i = 0; i < 12; ++i)
  {
    line.push_back({ 0.1 * i, 0.1 * i, 0.0 });
  }
  ForEveryMode(Make(line), "collinear",
    [](UpVectorMode mode, const Projector& p)
    {
      if (mode != UpVectorMode::Curvature)
      {
        EXPECT_GT(Parallelism(p.Up, { 1, 1, 0 }), 1.0 - 1e-12);
      }
    });
}

TEST(Projector, PlanarCluster)
{
  const double angle = 30.0 * M_PI / 180.0;
  const Vector3 longAxis{ std::cos(angle), std::sin(angle), 0.0 };
  ForEveryMode(Make(Rectangle(3.0, 1.0, angle, 16, 6)), "planar",
    [&](UpVectorMode mode, const Projector& p)
    {
      if (mode != UpVectorMode::Curvature)
      {
        EXPECT_GT(Parallelism(p.Up, longAxis), 1.0 - 1e-9) << int(mode);
        EXPECT_EQ(p.Source,
          mode == UpVectorMode::OBB || mode == UpVectorMode::PCA ||
              mode == UpVectorMode::MinRectangle
            ? UpSource::Mode
            : UpSource::PrincipalAxis);
      }
      // Frustum fits the half-diagonal of the turned rectangle, plus the 25% margin.
      EXPECT_GT(p.Extent, 1.5 * 1.25 * 0.99);
    });
}

TEST(Projector, NearIsotropicCapUsesTheReferenceAxisAndDoesNotFlip)
{
  const ClusterGeometry cap = Make(RoundCap());
  // Perturbations of 1e-4 of the cap's radius (0.2): the anisotropy stays far below 0.1.
  const ClusterGeometry perturbed = Make(RoundCap(2e-5));
  ForEveryMode(cap, "cap",
    [&](UpVectorMode mode, const Projector& p)
    {
      if (mode == UpVectorMode::Curvature)
      {
        return;
      }
      EXPECT_EQ(p.Source, UpSource::Reference);
      toon::ProjectorParameters parameters;
      parameters.UpMode = mode;
      const Projector q = toon::ComputeProjector(perturbed, parameters);
      // The guarantee: the up vector moves no more than the mean normal does (here both
      // normals are +z, so it does not move at all).
      EXPECT_GT(Dot(p.Up, q.Up), 1.0 - 1e-12);
    });
}

TEST(Projector, AxisParallelToLook)
{
  std::vector<Vector3> alongNormal;
  alongNormal.reserve(9);
  for (int i = 0; i < 9; ++i)
  {
    alongNormal.push_back({ 0.0, 0.0, 0.1 * i });
  }
  ForEveryMode(Make(alongNormal), "parallel",
    [](UpVectorMode mode, const Projector& p)
    {
      if (mode != UpVectorMode::Curvature)
      {
        EXPECT_EQ(p.Source, UpSource::Reference);
      }
    });
}

TEST(Projector, MeanNormalNearZeroOrNotFinite)
{
  const std::vector<Vector3> points = Rectangle(2.0, 1.0, 0.3, 8, 4);
  for (const Vector3 normal : { Vector3{ 0, 0, 0 }, Vector3{ std::nan(""), 0, 0 },
         Vector3{ 0, std::numeric_limits<double>::infinity(), 0 }, Vector3{ 1e-300, 0, 1e-300 } })
  {
    ForEveryMode(Make(points, normal), "normal",
      [&](UpVectorMode, const Projector& p)
      {
        if (!(std::abs(normal[0]) > 0.0))
        {
          EXPECT_EQ(p.Look[2], -1.0); // the documented fallback: look down -z
        }
      });
  }
}

TEST(Projector, NonUnitNormalEqualsUnitNormal)
{
  const std::vector<Vector3> points = Rectangle(2.0, 1.0, 0.3, 8, 4);
  toon::ProjectorParameters parameters;
  for (UpVectorMode mode : Modes)
  {
    parameters.UpMode = mode;
    const Projector unit = toon::ComputeProjector(Make(points, { 0, 0.6, 0.8 }), parameters);
    const Projector scaled = toon::ComputeProjector(Make(points, { 0, 6, 8 }), parameters);
    for (int k = 0; k < 3; ++k)
    {
      EXPECT_NEAR(unit.Up[k], scaled.Up[k], 1e-12);
      EXPECT_NEAR(unit.Position[k], scaled.Position[k], 1e-12);
    }
  }
}

TEST(Projector, ScaledAndMovedClustersGiveTheSameFrame)
{
  // Tolerances: directions 1e-9 for pure scaling; 1e-7 after moving by 1e7, where a double
  // holds the coordinates to about 2e-9 absolute (cluster size 3: relative 1e-9, and the
  // OBB optimizer sees that noise).
  std::vector<Vector3> base = Rectangle(3.0, 1.0, 0.4, 12, 5);
  for (Vector3& p : base)
  {
    p[2] = 0.05 * (p[0] * p[0] - p[1] * p[1]); // a saddle, so every mode has work to do
  }
  struct Transform
  {
    double Scale;
    double Shift;
    double Tolerance;
  };
  for (const Transform t :
    { Transform{ 1e-6, 0.0, 1e-9 }, Transform{ 1e6, 0.0, 1e-9 }, Transform{ 1.0, 1e7, 1e-7 } })
  {
    std::vector<Vector3> moved;
    moved.reserve(base.size());
    for (const Vector3& p : base)
    {
      moved.push_back(
        { p[0] * t.Scale + t.Shift, p[1] * t.Scale + t.Shift, p[2] * t.Scale + t.Shift });
    }
    ClusterGeometry reference = Make(base, { 0.1, 0.2, 1.0 });
    ClusterGeometry transformed = Make(moved, { 0.1, 0.2, 1.0 });
    transformed.Spacing = reference.Spacing * t.Scale;
    reference.Neighborhood = base;
    transformed.Neighborhood = moved;
    for (UpVectorMode mode : Modes)
    {
      for (toon::ProjectionMode projection : Projections)
      {
        toon::ProjectorParameters parameters;
        parameters.UpMode = mode;
        parameters.Projection = projection;
        const Projector a = toon::ComputeProjector(reference, parameters);
        const Projector b = toon::ComputeProjector(transformed, parameters);
        ExpectValid(b, "transformed");
        for (int k = 0; k < 3; ++k)
        {
          EXPECT_NEAR(a.Up[k], b.Up[k], t.Tolerance)
            << "scale " << t.Scale << " mode " << int(mode);
          EXPECT_NEAR(a.Right[k], b.Right[k], t.Tolerance);
          EXPECT_NEAR((b.Position[k] - t.Shift) / t.Scale, a.Position[k], t.Tolerance * 10);
        }
        EXPECT_NEAR(b.Extent / t.Scale, a.Extent, a.Extent * t.Tolerance);
        // The texture coordinates of corresponding points agree.
        for (std::size_t i = 0; i < base.size(); ++i)
        {
          const auto sa = toon::ProjectTextureCoordinates(a, base[i]);
          const auto sb = toon::ProjectTextureCoordinates(b, moved[i]);
          EXPECT_NEAR(sa[0], sb[0], t.Tolerance * 10);
          EXPECT_NEAR(sa[1], sb[1], t.Tolerance * 10);
        }
      }
    }
  }
}

TEST(Projector, CurvatureFollowsTheLeastBendingDirection)
{
  // A paraboloid z = (2 x^2 + 0.5 y^2) / 2: curvatures 2 along x and 0.5 along y at the
  // origin, so the minimal principal direction is y.
  ClusterGeometry cluster = Make({ { 0, 0, 0 }, { 0.02, 0, 0.0004 }, { -0.02, 0, 0.0004 } });
  cluster.Center = { 0, 0, 0 };
  const double angle = 0.5; // turn the x/y labels so the answer is not an axis
  const Vector3 minimal{ -std::sin(angle), std::cos(angle), 0.0 };
  cluster.Neighborhood.push_back({ 0, 0, 0 });
  for (int i = -3; i <= 3; ++i)
  {
    for (int j = -3; j <= 3; ++j)
    {
      if (i == 0 && j == 0)
      {
        continue;
      }
      const double x = 0.05 * i, y = 0.05 * j;
      const double z = 0.5 * (2.0 * x * x + 0.5 * y * y);
      cluster.Neighborhood.push_back({ std::cos(angle) * x - std::sin(angle) * y,
        std::sin(angle) * x + std::cos(angle) * y, z });
    }
  }
  toon::ProjectorParameters parameters;
  parameters.UpMode = UpVectorMode::Curvature;
  const Projector p = toon::ComputeProjector(cluster, parameters);
  ExpectValid(p, "paraboloid");
  EXPECT_EQ(p.Source, UpSource::Mode);
  EXPECT_GT(Parallelism(p.Up, minimal), 1.0 - 1e-6);

  // On a sphere every direction is principal: the reference axis.
  ClusterGeometry sphere = Make(RoundCap());
  sphere.Neighborhood = RoundCap();
  const Projector q = toon::ComputeProjector(sphere, parameters);
  ExpectValid(q, "umbilic");
  EXPECT_EQ(q.Source, UpSource::Reference);
}

TEST(Projector, ObbPointCapChangesLittle)
{
  // 2,000 points of an elongated blob: the capped OBB axis stays close to the full one.
  std::mt19937 random(3);
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::vector<Vector3> blob;
  blob.reserve(2000);
  for (int i = 0; i < 2000; ++i)
  {
    blob.push_back({ 3.0 * gauss(random), 1.0 * gauss(random), 0.3 * gauss(random) });
  }
  Vector3 capped{};
  Vector3 full{};
  ASSERT_TRUE(toon::ObbLongestAxis(blob, 64, 0, capped));
  ASSERT_TRUE(toon::ObbLongestAxis(blob, 100000, 0, full));
  const double degrees = std::acos(std::min(1.0, Parallelism(capped, full))) * 180.0 / M_PI;
  std::printf("OBB axis with 64 hull points vs all: %.3f degrees apart\n", degrees);
  EXPECT_LT(degrees, 10.0);
  EXPECT_GT(Parallelism(full, { 1, 0, 0 }), 0.95);
}

TEST(Projector, HouseholderQIsEigensBitForBit)
{
  // CGAL's OBB traits orthogonalize with Eigen's HouseholderQR; ours must give the same
  // bits, or the paper's boxes would change. The matrices the optimizer makes (rotations,
  // their blends and reflections), Gaussian ones, and the cases where a reflection is
  // skipped (a zero or subnormal column tail, signed zeros, rank-deficient matrices).
  std::mt19937_64 random(11);
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const auto rotation = [&]
  {
    const Eigen::Quaterniond q(gauss(random), gauss(random), gauss(random), gauss(random));
    return Eigen::Matrix3d(q.normalized().toRotationMatrix());
  };
  const double specials[] = { 0.0, -0.0, 1e-160, -1e-170, 1e-300, 1.0, -1.0, 2.0 };
  for (int i = 0; i < 300000; ++i)
  {
    Eigen::Matrix3d m;
    switch (i % 4)
    {
      case 0:
        m = Eigen::Matrix3d::NullaryExpr([&] { return gauss(random); });
        break;
      case 1:
        m = rotation();
        break;
      case 2: // a blend or a reflection through a centroid, as the optimizer's steps
        m = unit(random) * rotation() + 2.0 * unit(random) * rotation();
        break;
      default: // entries drawn from the special values
        m = Eigen::Matrix3d::NullaryExpr(
          [&] { return specials[static_cast<std::size_t>(random() % std::size(specials))]; });
        break;
    }
    std::array<double, 9> in{};
    for (int r = 0; r < 3; ++r)
    {
      for (int c = 0; c < 3; ++c)
      {
        in[3 * r + c] = m(r, c);
      }
    }
    const Eigen::Matrix3d eigenQ(Eigen::HouseholderQR<Eigen::Matrix3d>(m).householderQ());
    std::array<double, 9> expected{};
    for (int r = 0; r < 3; ++r)
    {
      for (int c = 0; c < 3; ++c)
      {
        expected[3 * r + c] = eigenQ(r, c);
      }
    }
    const std::array<double, 9> q = toon::HouseholderQ(in);
    ASSERT_TRUE(BitsEqual(q, expected)) << "matrix " << i << ":\n"
                                        << m << "\nEigen's Q:\n"
                                        << eigenQ;
  }
}

TEST(Projector, ReusedAxisGivesTheSameProjector)
{
  const ClusterGeometry cluster = Make(Rectangle(3.0, 1.0, 0.2, 10, 4));
  toon::ProjectorParameters parameters;
  Vector3 axis{};
  const Projector fresh = toon::ComputeProjector(cluster, parameters, nullptr, &axis);
  const Projector reused = toon::ComputeProjector(cluster, parameters, &axis);
  EXPECT_EQ(reused.Source, UpSource::Cached);
  EXPECT_TRUE(BitsEqual(fresh.Matrix, reused.Matrix));
}

TEST(Projector, DistinctPointsDropDuplicatesAndNonFiniteAndKeepTheFirst)
{
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<Vector3> points = { { 2, 0, 0 }, { 1, 0, 0 }, { 2, 0, 0 }, { nan, 0, 0 },
    { 0, 5, 0 }, { 1, 0, 0 }, { 2, 0, 0 } };
  const std::vector<Vector3> expected = { { 2, 0, 0 }, { 1, 0, 0 }, { 0, 5, 0 } };
  EXPECT_EQ(toon::DistinctPoints(points), expected);
  EXPECT_TRUE(toon::DistinctPoints({}).empty());
  // -0 equals 0 (as ==), infinities are not finite.
  const double inf = std::numeric_limits<double>::infinity();
  const std::vector<Vector3> zeros = { { -0.0, 1, 0 }, { 0.0, 1, -0.0 }, { inf, 1, 0 } };
  ASSERT_EQ(toon::DistinctPoints(zeros).size(), 1u);
  EXPECT_TRUE(std::signbit(toon::DistinctPoints(zeros)[0][0])) << "the first one is kept";
  std::vector<Vector3> signs;
  for (int i = 0; i < 200; ++i)
  {
    signs.push_back({ 0.0, static_cast<double>(i), -0.0 });
    signs.push_back({ -0.0, static_cast<double>(i), 0.0 });
  }
  EXPECT_EQ(toon::DistinctPoints(signs).size(), 200u);
  // 5,000 points on a coarse grid (many repeats, a float mesh far from the origin), against
  // the quadratic definition: each finite point not equal to an earlier one, in order.
  std::mt19937 random(9);
  std::uniform_int_distribution<int> coordinate(0, 15);
  std::vector<Vector3> grid;
  grid.reserve(5000);
  for (int i = 0; i < 5000; ++i)
  {
    grid.push_back({ 1e6 + 0.125 * coordinate(random), 0.5 * coordinate(random),
      i % 97 == 0 ? nan : 0.25 * coordinate(random) });
  }
  std::vector<Vector3> oracle;
  for (const Vector3& p : grid)
  {
    if (std::isfinite(p[2]) && std::find(oracle.begin(), oracle.end(), p) == oracle.end())
    {
      oracle.push_back(p);
    }
  }
  ASSERT_GT(oracle.size(), 1000u);
  ASSERT_LT(oracle.size(), 4000u);
  EXPECT_EQ(toon::DistinctPoints(grid), oracle);
}

// A float32 mesh far from the origin puts a neighbourhood of dozens of points on a handful
// of positions. Every construction must decline such problems (Eigen's SVD inside CGAL's
// jet fitting crashed on them), and a projector must still come out valid.
TEST(Projector, CollapsedNeighbourhoodsNeverReachCGAL)
{
  std::mt19937 random(11);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int trial = 0; trial < 600; ++trial)
  {
    const int distinct = 1 + trial % 8;
    const double scale = std::pow(10.0, -9 + 3 * (trial % 7)); // 1e-9 .. 1e9
    // Positions on a line, a plane or in space, as a coarse float grid leaves them.
    const int dimensions = 1 + (trial / 8) % 3;
    std::vector<Vector3> positions;
    positions.reserve(static_cast<std::size_t>(distinct));
    for (int k = 0; k < distinct; ++k)
    {
      positions.push_back({ scale * std::round(4 * unit(random)),
        dimensions > 1 ? scale * std::round(4 * unit(random)) : 0.0,
        dimensions > 2 ? scale * std::round(4 * unit(random)) : 0.0 });
    }
    std::vector<Vector3> points;
    const int count = 6 + trial % 40;
    points.reserve(static_cast<std::size_t>(count));
    for (int k = 0; k < count; ++k)
    {
      points.push_back(positions[static_cast<std::size_t>(k % distinct)]);
    }
    const std::string label = "trial " + std::to_string(trial) + ": " + std::to_string(distinct) +
      " positions in " + std::to_string(dimensions) + "D";
    Vector3 axis{};
    if (toon::MinimalCurvatureDirection(points, 0.1, axis))
    {
      EXPECT_TRUE(Finite(axis.data(), 3)) << label;
    }
    if (toon::ObbLongestAxis(points, 64, 0, axis))
    {
      EXPECT_TRUE(Finite(axis.data(), 3)) << label;
    }
    if (toon::MinRectangleAxis(points, { 0.0, 0.0, -1.0 }, axis))
    {
      EXPECT_TRUE(Finite(axis.data(), 3)) << label;
    }
    // Fewer than six distinct points cannot carry a quadratic jet.
    if (distinct < 6)
    {
      EXPECT_FALSE(toon::MinimalCurvatureDirection(points, 0.1, axis)) << label;
    }
    ClusterGeometry cluster = Make(points);
    cluster.Neighborhood = points;
    cluster.Spacing = 0.0;
    for (UpVectorMode mode : Modes)
    {
      toon::ProjectorParameters parameters;
      parameters.UpMode = mode;
      const Projector projector = toon::ComputeProjector(cluster, parameters);
      ExpectValid(projector, label + " mode " + std::to_string(int(mode)));
    }
  }
}

// Points on a conic or on two lines of the tangent plane leave the quadratic fit singular
// although there are enough of them: the fit is declined, not handed to the SVD.
TEST(Projector, SingularJetFitIsDeclined)
{
  std::vector<Vector3> twoLines;
  for (int k = -5; k <= 5; ++k)
  {
    twoLines.push_back({ 0.1 * k, 0.0, 0.01 * k * k });
    twoLines.push_back({ 0.0, 0.1 * k, 0.02 * k * k });
  }
  twoLines.insert(twoLines.begin(), { 0.0, 0.0, 0.0 });
  Vector3 axis{};
  EXPECT_FALSE(toon::MinimalCurvatureDirection(twoLines, 0.1, axis));
  // The same surface sampled on a grid is fitted: z = x^2 + 2 y^2 bends least along x.
  std::vector<Vector3> grid = { { 0.0, 0.0, 0.0 } };
  for (int i = -3; i <= 3; ++i)
  {
    for (int j = -3; j <= 3; ++j)
    {
      if (i != 0 || j != 0)
      {
        grid.push_back(
          { 0.05 * i, 0.05 * j, 0.5 * (0.05 * i) * (0.05 * i) + (0.05 * j) * (0.05 * j) });
      }
    }
  }
  ASSERT_TRUE(toon::MinimalCurvatureDirection(grid, 0.1, axis));
  EXPECT_GT(Parallelism(axis, { 1.0, 0.0, 0.0 }), 0.99);
}

// A cluster 1e150 or 1e-150 across squares past double's range: solved at unit size and
// scaled back, it gives the unit cluster's frame (a similarity changes no direction).
TEST(Projector, HugeAndTinyClustersGiveTheUnitClustersFrame)
{
  // A bent rectangle, clearly longer one way, so every mode has one axis to find.
  std::vector<Vector3> cap = Rectangle(0.4, 0.15, 0.3, 9, 5);
  for (Vector3& p : cap)
  {
    p[2] = 1.0 - 0.5 * (p[0] * p[0] + 0.2 * p[1] * p[1]);
  }
  for (const double scale : { 1e150, 1e-150 })
  {
    std::vector<Vector3> scaled = cap;
    for (Vector3& p : scaled)
    {
      p = { p[0] * scale, p[1] * scale, p[2] * scale };
    }
    ClusterGeometry unit = Make(cap);
    unit.Neighborhood = cap;
    ClusterGeometry far = Make(scaled);
    far.Neighborhood = scaled;
    far.Spacing = unit.Spacing * scale;
    const std::string name = "scale " + std::to_string(std::log10(scale));
    ForEveryMode(far, name,
      [&](UpVectorMode mode, const Projector& projector)
      {
        toon::ProjectorParameters parameters;
        parameters.UpMode = mode;
        const Projector expected = toon::ComputeProjector(unit, parameters);
        EXPECT_GT(Dot(projector.Up, expected.Up), 1.0 - 1e-9) << name << " mode " << int(mode);
        EXPECT_NEAR(projector.Extent / scale, expected.Extent, 1e-9 * expected.Extent) << name;
      });
  }
}

// A float32 mesh may hold a point at 1e300 next to a highlight of ordinary size: among the
// curvature neighbourhood it must not shrink the cluster to nothing (a fuzz finding).
TEST(Projector, FarNeighbourLeavesTheFrameFinite)
{
  ClusterGeometry single = Make({ { -5374.0, 1.0, -1686.5 } }, { -0.678, 0.0, 0.735 });
  single.Spacing = 5743.0;
  single.Neighborhood = { single.Center, { 1e300, 0.0, 0.0 }, { -3e299, 1.0, 2.0 } };
  ForEveryMode(single, "single vertex with far neighbours");
}

// Spacing by hand: distances 1, 2 and 3 from the first point, a zero distance left out.
TEST(Projector, MeanSpacingAveragesTheNextDistances)
{
  const std::vector<Vector3> around = { { 1, 1, 1 }, { 2, 1, 1 }, { 1, 3, 1 }, { 1, 1, 1 },
    { 1, 1, 4 } };
  EXPECT_DOUBLE_EQ(toon::MeanSpacing(around, 6), 2.0);
  EXPECT_DOUBLE_EQ(toon::MeanSpacing(around, 2), 1.5);
  EXPECT_DOUBLE_EQ(toon::MeanSpacing(around, 1), 1.0);
  EXPECT_EQ(toon::MeanSpacing({ { 1, 1, 1 } }, 6), 0.0);
  EXPECT_EQ(toon::MeanSpacing({}, 6), 0.0);
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_DOUBLE_EQ(toon::MeanSpacing({ { 0, 0, 0 }, { inf, 0, 0 }, { 0, 0, 5 } }, 6), 5.0);
}

// The OBB cache gives back an axis for the same vertex set on the next execution only, and
// forgets everything when the geometry, its time or an OBB parameter changes.
TEST(Projector, AxisCacheReusesExactVertexSetsOfTheLastExecution)
{
  toon::AxisCache cache;
  toon::ProjectorParameters parameters;
  const int geometry = 0;
  const toon::AxisCache::Members a = { 1, 2, 3 };
  const toon::AxisCache::Members b = { 1, 2, 4 };
  const Vector3 axis = { 0, 1, 0 };
  cache.Begin(&geometry, 7, parameters);
  EXPECT_EQ(cache.Find(a).Axis, nullptr);
  cache.Keep(a, axis);
  EXPECT_EQ(cache.Find(a).Axis, nullptr) << "kept axes serve the next execution, not this one";
  cache.End();

  cache.Begin(&geometry, 7, parameters);
  ASSERT_NE(cache.Find(a).Axis, nullptr);
  EXPECT_EQ(*cache.Find(a).Axis, axis);
  EXPECT_EQ(cache.Find(b).Axis, nullptr);
  cache.End(); // `a` not kept this time
  cache.Begin(&geometry, 7, parameters);
  EXPECT_EQ(cache.Find(a).Axis, nullptr) << "an axis lives one execution unless kept again";
  cache.Keep(a, axis);
  cache.End();

  const auto forgets = [&](const void* where, std::uint64_t time,
                         const toon::ProjectorParameters& changed, const char* what)
  {
    toon::AxisCache copy = cache;
    copy.Begin(where, time, changed);
    EXPECT_EQ(copy.Find(a).Axis, nullptr) << what;
  };
  const int other = 0;
  forgets(&other, 7, parameters, "other geometry");
  forgets(&geometry, 8, parameters, "geometry modified");
  toon::ProjectorParameters changed = parameters;
  changed.ObbPointCap = 32;
  forgets(&geometry, 7, changed, "point cap");
  changed = parameters;
  changed.ObbSeed = 1;
  forgets(&geometry, 7, changed, "seed");
  changed = parameters;
  changed.IsotropyTolerance = 0.2;
  forgets(&geometry, 7, changed, "isotropy tolerance");
  cache.Begin(&geometry, 7, parameters);
  EXPECT_NE(cache.Find(a).Axis, nullptr);
}

// A tracked cluster reuses its axis while its vertex set stays within the overlap of the set
// the axis was computed for, however many executions that takes; then it needs a new box.
TEST(Projector, AxisCacheFollowsATrackedClusterWhileItOverlaps)
{
  EXPECT_DOUBLE_EQ(toon::AxisCache::Overlap({ 1, 2, 3, 4 }, { 2, 3, 4, 5 }), 3.0 / 5.0);
  EXPECT_DOUBLE_EQ(toon::AxisCache::Overlap({}, {}), 1.0);
  EXPECT_DOUBLE_EQ(toon::AxisCache::Overlap({ 1 }, {}), 0.0);
  toon::AxisCache cache;
  const toon::ProjectorParameters parameters;
  const int geometry = 0;
  const Vector3 axis = { 1, 0, 0 };
  toon::AxisCache::Members basis;
  for (std::int64_t p = 0; p < 10; ++p)
  {
    basis.push_back(p);
  }
  cache.Begin(&geometry, 1, parameters);
  cache.Keep(basis, axis, 4);
  cache.End();
  // One point more each execution: 10/11, 10/12, 10/13 of the basis (>= 0.75), then 10/14.
  toon::AxisCache::Members members = basis;
  for (std::int64_t extra = 1; extra <= 4; ++extra)
  {
    members.push_back(100 + extra);
    cache.Begin(&geometry, 1, parameters);
    const toon::AxisCache::Hit untracked = cache.Find(members, -1, 0.75);
    EXPECT_EQ(untracked.Axis, nullptr) << "only a track may reuse a changed set";
    const toon::AxisCache::Hit other = cache.Find(members, 5, 0.75);
    EXPECT_EQ(other.Axis, nullptr) << "another track's axis";
    const toon::AxisCache::Hit hit = cache.Find(members, 4, 0.75);
    if (extra <= 3)
    {
      ASSERT_NE(hit.Axis, nullptr) << extra;
      EXPECT_EQ(*hit.Basis, basis);
      cache.Keep(*hit.Basis, *hit.Axis, 4);
    }
    else
    {
      EXPECT_EQ(hit.Axis, nullptr) << "drifted beyond the overlap";
    }
    cache.End();
  }
}

namespace
{
/// Points filling a box of half-extents (3, 2, 1) turned by `rotation` (its columns), plus
/// its eight corners so the optimal box is known.
std::vector<Vector3> TurnedCuboid(const toon::BoxAxes& rotation, unsigned seed)
{
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const double half[3] = { 3.0, 2.0, 1.0 };
  std::vector<Vector3> points;
  const auto place = [&](double a, double b, double c)
  {
    Vector3 p{ 0, 0, 0 };
    for (int k = 0; k < 3; ++k)
    {
      p[static_cast<std::size_t>(k)] = a * rotation[0][static_cast<std::size_t>(k)] +
        b * rotation[1][static_cast<std::size_t>(k)] + c * rotation[2][static_cast<std::size_t>(k)];
    }
    points.push_back(p);
  };
  for (int i = 0; i < 200; ++i)
  {
    place(half[0] * unit(random), half[1] * unit(random), half[2] * unit(random));
  }
  for (int corner = 0; corner < 8; ++corner)
  {
    place(corner & 1 ? half[0] : -half[0], corner & 2 ? half[1] : -half[1],
      corner & 4 ? half[2] : -half[2]);
  }
  return points;
}

/// The rotation by `degrees` about the unit `axis` applied to the identity's columns.
toon::BoxAxes Turned(const Vector3& axis, double degrees)
{
  const double a = degrees * M_PI / 180.0;
  const double c = std::cos(a), s = std::sin(a);
  toon::BoxAxes out{};
  const Vector3 basis[3] = { { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } };
  for (int k = 0; k < 3; ++k)
  {
    const Vector3& v = basis[k];
    const double d = Dot(axis, v);
    const Vector3 cross{ axis[1] * v[2] - axis[2] * v[1], axis[2] * v[0] - axis[0] * v[2],
      axis[0] * v[1] - axis[1] * v[0] };
    for (int j = 0; j < 3; ++j)
    {
      out[static_cast<std::size_t>(k)][static_cast<std::size_t>(j)] =
        v[static_cast<std::size_t>(j)] * c + cross[static_cast<std::size_t>(j)] * s +
        axis[static_cast<std::size_t>(j)] * d * (1.0 - c);
    }
  }
  return out;
}
}

// A box turned 7 degrees from the truth comes back to it: each axis within half a degree, the
// longest first, the volume within 1% (the measure grows linearly with the angle off a box's
// faces, so half a degree is about half a percent).
TEST(Projector, RefineBoxFindsTheBoxNearItsStart)
{
  const double n = 1.0 / std::sqrt(3.0);
  const toon::BoxAxes truth = Turned({ n, n, n }, 35.0);
  const std::vector<Vector3> points = TurnedCuboid(truth, 3);
  const toon::BoxAxes start = Turned({ 0.0, 0.6, 0.8 }, 7.0);
  toon::BoxAxes startTurned{};
  for (std::size_t a = 0; a < 3; ++a)
  {
    // start = truth turned by 7 degrees: compose by expressing start's columns in truth's frame.
    for (std::size_t j = 0; j < 3; ++j)
    {
      startTurned[a][j] =
        start[a][0] * truth[0][j] + start[a][1] * truth[1][j] + start[a][2] * truth[2][j];
    }
  }
  const toon::BoxAxes refined = toon::RefineBox(points, startTurned);
  EXPECT_LE(toon::BoxMeasure(points, refined), toon::BoxMeasure(points, startTurned));
  EXPECT_NEAR(toon::BoxMeasure(points, refined), toon::BoxMeasure(points, truth),
    1e-2 * toon::BoxMeasure(points, truth));
  EXPECT_GT(toon::BoxMeasure(points, startTurned), 1.1 * toon::BoxMeasure(points, truth))
    << "the start is clearly off";
  for (std::size_t a = 0; a < 3; ++a)
  {
    EXPECT_GT(std::abs(Dot(refined[a], truth[a])), std::cos(0.5 * M_PI / 180.0)) << "axis " << a;
  }
  // Deterministic, and a start at the optimum stays there.
  const toon::BoxAxes again = toon::RefineBox(points, startTurned);
  EXPECT_TRUE(BitsEqual(again[0], refined[0]) && BitsEqual(again[2], refined[2]));
  const toon::BoxAxes stay = toon::RefineBox(points, truth);
  EXPECT_GT(std::abs(Dot(stay[0], truth[0])), std::cos(0.2 * M_PI / 180.0));
}

// On random clouds the refined box is never larger than the start's, and its axes stay
// orthonormal.
TEST(Projector, RefineBoxNeverGrowsTheBox)
{
  std::mt19937 random(17);
  std::normal_distribution<double> gauss(0.0, 1.0);
  for (int trial = 0; trial < 20; ++trial)
  {
    std::vector<Vector3> points;
    points.reserve(40);
    for (int i = 0; i < 40; ++i)
    {
      points.push_back({ 2.0 * gauss(random), gauss(random), 0.3 * gauss(random) });
    }
    const toon::BoxAxes start = Turned({ 0.0, 0.0, 1.0 }, 10.0 * trial);
    const toon::BoxAxes refined = toon::RefineBox(points, start);
    EXPECT_LE(toon::BoxMeasure(points, refined), toon::BoxMeasure(points, start) * (1 + 1e-12));
    for (std::size_t a = 0; a < 3; ++a)
    {
      EXPECT_NEAR(Dot(refined[a], refined[a]), 1.0, 1e-9);
      EXPECT_NEAR(Dot(refined[a], refined[(a + 1) % 3]), 0.0, 1e-9);
    }
  }
}

// Where RefineBox stops, no turn it tries shrinks the box any more: the refined box of
// random clouds, turned by 1/8 degree about each of its axes and their six diagonals both
// ways (Rodrigues' formula on the world vectors, independent of RefineBox's own turns), is
// never smaller by the measure itself. Turns that were not rotations (a box measured on
// shrunken axes looks smaller) stop elsewhere and fail this.
TEST(Projector, RefineBoxStopsAtALocalOptimumOfItsMeasure)
{
  std::mt19937 random(23);
  std::normal_distribution<double> gauss(0.0, 1.0);
  const auto turn = [](const Vector3& v, const Vector3& k, double degrees)
  {
    const double c = std::cos(degrees * M_PI / 180.0);
    const double s = std::sin(degrees * M_PI / 180.0);
    const Vector3 kv{ k[1] * v[2] - k[2] * v[1], k[2] * v[0] - k[0] * v[2],
      k[0] * v[1] - k[1] * v[0] };
    const double along = Dot(k, v) * (1.0 - c);
    return Vector3{ c * v[0] + s * kv[0] + along * k[0], c * v[1] + s * kv[1] + along * k[1],
      c * v[2] + s * kv[2] + along * k[2] };
  };
  for (int trial = 0; trial < 20; ++trial)
  {
    std::vector<Vector3> points;
    points.reserve(60);
    for (int i = 0; i < 60; ++i)
    {
      points.push_back({ 2.0 * gauss(random), gauss(random), 0.3 * gauss(random) });
    }
    const toon::BoxAxes box = toon::RefineBox(points, Turned({ 0.0, 0.0, 1.0 }, 13.0 * trial));
    const double measure = toon::BoxMeasure(points, box);
    for (std::size_t a = 0; a < 3; ++a)
    {
      for (std::size_t b = a; b < 3; ++b)
      {
        for (const double sign : { 1.0, -1.0 })
        {
          Vector3 k = box[a];
          if (b != a)
          {
            const double r = 1.0 / std::sqrt(2.0);
            k = { r * (box[a][0] + sign * box[b][0]), r * (box[a][1] + sign * box[b][1]),
              r * (box[a][2] + sign * box[b][2]) };
          }
          for (const double degrees : { 0.125, -0.125 })
          {
            const toon::BoxAxes turned{ turn(box[0], k, degrees), turn(box[1], k, degrees),
              turn(box[2], k, degrees) };
            EXPECT_GE(toon::BoxMeasure(points, turned), measure * (1.0 - 1e-9))
              << "trial " << trial << ", about " << a << "/" << b << " by " << degrees;
          }
        }
      }
    }
  }
}

// The box depends on the points, not on their order nor on those inside: RefineBox reorders
// the points as it goes (the extremes first) and RefineBoxFromStarts refines on the points
// themselves or on their hull. A curved cap of 300 noisy points (the shape of a highlight)
// with its points reversed, shuffled, its interior repeated, and its convex hull's vertices
// alone (CGAL) all give the same box bit for bit.
TEST(Projector, RefineBoxDependsOnTheBoxNotOnTheOrderOrTheInterior)
{
  std::mt19937 random(5);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  std::vector<Vector3> points;
  while (points.size() < 300)
  {
    const double x = 0.3 * uniform(random), y = 0.1 * uniform(random);
    points.push_back({ x, y, -(x * x + y * y) + 1e-3 * uniform(random) });
  }
  const toon::BoxAxes start = Turned({ 0.0, 0.0, 1.0 }, 11.0);
  const toon::BoxAxes box = toon::RefineBox(points, start);
  ASSERT_GT(std::abs(box[0][0]), std::cos(2.0 * M_PI / 180.0)) << "the long axis is x";
  std::vector<Vector3> reversed(points.rbegin(), points.rend());
  std::vector<Vector3> shuffled = points;
  std::shuffle(shuffled.begin(), shuffled.end(), random);
  std::vector<Vector3> repeated = points;
  for (const Vector3& p : points)
  {
    repeated.push_back({ 0.5 * p[0], 0.5 * p[1], 0.5 * p[2] - 0.01 }); // inside the cap's box
  }
  const std::vector<Vector3> hull = toon::HullVertices(points);
  ASSERT_LT(hull.size(), points.size()) << "the cap has points off its hull";
  for (const std::vector<Vector3>* other :
    std::array<const std::vector<Vector3>*, 4>{ &reversed, &shuffled, &repeated, &hull })
  {
    const toon::BoxAxes again = toon::RefineBox(*other, start);
    for (std::size_t a = 0; a < 3; ++a)
    {
      EXPECT_TRUE(BitsEqual(again[a], box[a])) << "axis " << a << " from " << other->size();
    }
  }
  const toon::BoxAxes fromStarts = toon::RefineBoxFromStarts(points, { start });
  const toon::BoxAxes fromHull = toon::RefineBoxFromStarts(hull, { start });
  for (std::size_t a = 0; a < 3; ++a)
  {
    EXPECT_TRUE(BitsEqual(fromStarts[a], box[a]) && BitsEqual(fromHull[a], box[a])) << a;
  }
}

// A 3 x 1 slab with its corners cut at 45 degrees: the box flush with the cuts is a local
// optimum (area 4.8 against 3), so RefineBox started there stays there; from the starts OBB
// mode hands it (that box, the principal axes, the minimum rectangle about the slab's
// normal) the smallest box is the global one, which a sweep of the rectangle's area over
// every turn about the normal (by hand, 0.01 degree steps) finds too.
TEST(Projector, RefineBoxFromStartsLeavesALocalOptimum)
{
  const double c = 0.45;
  const std::vector<std::array<double, 2>> outline = { { 1.5 - c, 0.5 }, { 1.5, 0.5 - c },
    { 1.5, -0.5 + c }, { 1.5 - c, -0.5 }, { -1.5 + c, -0.5 }, { -1.5, -0.5 + c }, { -1.5, 0.5 - c },
    { -1.5 + c, 0.5 } };
  std::vector<Vector3> points;
  for (double z : { -0.01, 0.01 })
  {
    for (const auto& q : outline)
    {
      points.push_back({ q[0], q[1], z });
    }
  }
  points.push_back({ 0.2, 0.1, 0.0 }); // inside
  // The sweep: the bounding rectangle's area about z, its smallest turn.
  double bestArea = std::numeric_limits<double>::infinity(), bestTurn = 0.0;
  for (int step = 0; step < 18000; ++step)
  {
    const double t = 0.01 * step * M_PI / 180.0;
    double lowU = 1e300, highU = -1e300, lowV = 1e300, highV = -1e300;
    for (const auto& q : outline)
    {
      const double u = q[0] * std::cos(t) + q[1] * std::sin(t);
      const double v = -q[0] * std::sin(t) + q[1] * std::cos(t);
      lowU = std::min(lowU, u);
      highU = std::max(highU, u);
      lowV = std::min(lowV, v);
      highV = std::max(highV, v);
    }
    if ((highU - lowU) * (highV - lowV) < bestArea - 1e-12)
    {
      bestArea = (highU - lowU) * (highV - lowV);
      bestTurn = t;
    }
  }
  ASSERT_NEAR(bestArea, 3.0, 1e-9);
  const Vector3 best{ std::cos(bestTurn), std::sin(bestTurn), 0.0 };

  const double h = std::sqrt(0.5);
  const toon::BoxAxes flush{ Vector3{ h, h, 0 }, Vector3{ -h, h, 0 }, Vector3{ 0, 0, 1 } };
  const toon::BoxAxes trapped = toon::RefineBox(points, flush);
  EXPECT_GT(toon::BoxMeasure(points, trapped),
    1.5 * toon::BoxMeasure(points, { best, Vector3{ -best[1], best[0], 0 }, Vector3{ 0, 0, 1 } }))
    << "one start alone is not trapped: the test shows nothing";

  std::array<Vector3, 3> principal{};
  std::array<double, 3> variances{};
  ASSERT_TRUE(toon::PrincipalAxes(points, principal, variances));
  Vector3 rectangle{ 0, 0, 0 };
  ASSERT_TRUE(toon::MinRectangleAxis(points, { 0, 0, 1 }, rectangle));
  const double length = std::hypot(rectangle[0], rectangle[1]);
  ASSERT_GT(length, 0.0);
  const Vector3 along{ rectangle[0] / length, rectangle[1] / length, 0.0 };
  const toon::BoxAxes flat{ along, Vector3{ -along[1], along[0], 0 }, Vector3{ 0, 0, 1 } };
  for (const std::vector<toon::BoxAxes>& starts :
    { std::vector<toon::BoxAxes>{ flush, principal, flat },
      std::vector<toon::BoxAxes>{ flush, flat }, std::vector<toon::BoxAxes>{ flush, principal } })
  {
    const toon::BoxAxes box = toon::RefineBoxFromStarts(points, starts);
    EXPECT_GT(std::abs(Dot(box[0], best)), std::cos(0.5 * M_PI / 180.0)) << starts.size();
    EXPECT_GT(std::abs(box[2][2]), std::cos(0.5 * M_PI / 180.0)) << "the shortest axis is z";
    EXPECT_LE(toon::BoxMeasure(points, box), toon::BoxMeasure(points, trapped));
  }
  // One start: RefineBox's own box; none: an empty box.
  const toon::BoxAxes alone = toon::RefineBoxFromStarts(points, { flush });
  EXPECT_GT(std::abs(Dot(alone[0], trapped[0])), std::cos(1e-6));
  const toon::BoxAxes none = toon::RefineBoxFromStarts(points, {});
  EXPECT_EQ(Dot(none[0], none[0]), 0.0);
}

// ComputeProjector with a seed box refines it instead of running CGAL, and says so.
TEST(Projector, SeedBoxIsRefinedNotRecomputed)
{
  ClusterGeometry cluster = Make(RoundCap());
  for (Vector3& p : cluster.Points)
  {
    p[0] = 2.5 * p[0]; // elongated along x
  }
  toon::ProjectorParameters parameters;
  toon::BoxAxes fresh{};
  Vector3 axis{ 0, 0, 0 };
  const Projector first =
    toon::ComputeProjector(cluster, parameters, nullptr, &axis, nullptr, &fresh);
  EXPECT_EQ(first.Source, UpSource::Mode);
  EXPECT_GT(Dot(fresh[0], fresh[0]), 0.5) << "CGAL's box comes back";
  toon::BoxAxes refined{};
  const Projector second =
    toon::ComputeProjector(cluster, parameters, nullptr, &axis, &fresh, &refined);
  EXPECT_EQ(second.Source, UpSource::Refined);
  EXPECT_GT(std::abs(Dot(second.Up, first.Up)), std::cos(1.0 * M_PI / 180.0));
}

namespace
{
toon::ProjectorParameters Fitted(toon::PatternFit fit, double size = 32.0)
{
  toon::ProjectorParameters parameters;
  parameters.UpMode = UpVectorMode::PCA;
  parameters.Fit = fit;
  parameters.PatternSize = size;
  return parameters;
}
}

TEST(Projector, ContainKeepsTheAspectAndFitsTheMinorAxis)
{
  // A 3 x 1 rectangle turned by 30 degrees: the long axis is V_up, the short one V_right.
  const ClusterGeometry cluster = Make(Rectangle(3.0, 1.0, M_PI / 6.0, 31, 11));
  for (toon::ProjectionMode projection : Projections)
  {
    toon::ProjectorParameters parameters = Fitted(toon::PatternFit::Contain);
    parameters.Projection = projection;
    const Projector p = toon::ComputeProjector(cluster, parameters);
    ExpectValid(p, "contain");
    // Half the minor extent (0.5), no margin.
    EXPECT_NEAR(p.Extent, 0.5, 1e-12);
    // Aspect 1 in the projector's texture coordinates: the same offset along V_up and
    // V_right (in the plane of P_m) moves (s, t) by the same amount.
    for (double a : { 0.1, 0.25, 0.5 })
    {
      const auto right = toon::ProjectTextureCoordinates(
        p, { cluster.Center[0] + a * p.Right[0], cluster.Center[1] + a * p.Right[1], 0.0 });
      const auto up = toon::ProjectTextureCoordinates(
        p, { cluster.Center[0] + a * p.Up[0], cluster.Center[1] + a * p.Up[1], 0.0 });
      EXPECT_NEAR(right[0] - 0.5, up[1] - 0.5, 1e-12) << a;
      EXPECT_NEAR(right[1], 0.5, 1e-12);
      EXPECT_NEAR(up[0], 0.5, 1e-12);
    }
    // The pattern spans the minor axis exactly: s over the cluster's points fills [0, 1];
    // t leaves it (the cluster is longer than the pattern).
    double sMin = 1.0;
    double sMax = 0.0;
    double tMax = 0.0;
    for (const Vector3& q : cluster.Points)
    {
      const auto st = toon::ProjectTextureCoordinates(p, q);
      sMin = std::min(sMin, st[0]);
      sMax = std::max(sMax, st[0]);
      tMax = std::max(tMax, st[1]);
    }
    EXPECT_NEAR(sMin, 0.0, 1e-9);
    EXPECT_NEAR(sMax, 1.0, 1e-9);
    EXPECT_NEAR(tMax, 0.5 + 0.5 * 1.5 / 0.5, 1e-9);
  }
}

TEST(Projector, ContainTakesTheNearerSideAndAtLeastTheSpacing)
{
  // Points at x = -1 .. 3 and y = -0.5 .. 0.5 around a centre set at the origin: the
  // reaches are 1 (toward -x) and 0.5 (along y); the nearer is 0.5.
  ClusterGeometry cluster = Make(Rectangle(4.0, 1.0, 0.0, 41, 11));
  for (Vector3& q : cluster.Points)
  {
    q[0] += 1.0;
  }
  cluster.Center = { 0, 0, 0 };
  EXPECT_NEAR(
    toon::ComputeProjector(cluster, Fitted(toon::PatternFit::Contain)).Extent, 0.5, 1e-12);
  for (Vector3& q : cluster.Points)
  {
    q[1] *= 0.01; // 0.005 from the centre: below the spacing (0.05)
  }
  EXPECT_NEAR(
    toon::ComputeProjector(cluster, Fitted(toon::PatternFit::Contain)).Extent, 0.05, 1e-12);
}

TEST(Projector, CoverIsThePapersFrustum)
{
  // Cover: the square that holds the cluster in the frame, plus the margin, bit for bit the
  // frame's half-size times 1.25 (what every projector was before the fits).
  const ClusterGeometry cluster = Make(Rectangle(3.0, 1.0, M_PI / 6.0, 31, 11));
  const Projector p = toon::ComputeProjector(cluster, Fitted(toon::PatternFit::Cover));
  std::vector<Vector3> relative;
  for (const Vector3& q : cluster.Points)
  {
    relative.push_back({ q[0] - cluster.Center[0], q[1] - cluster.Center[1], q[2] });
  }
  const double halfSize = toon::FrameHalfSize(relative, p.Up, p.Right, 0.05, 1.0);
  EXPECT_EQ(p.Extent, halfSize * 1.25 * 1.0);
  EXPECT_NEAR(halfSize, 1.5, 1e-9);
  EXPECT_TRUE(SameBits(p,
    toon::ComputeProjector(cluster,
      []
      {
        toon::ProjectorParameters parameters;
        parameters.UpMode = UpVectorMode::PCA;
        return parameters; // the core's default fit is Cover
      }())));
}

TEST(Projector, ScreenAndWorldSizes)
{
  ClusterGeometry cluster = Make(Rectangle(3.0, 1.0, 0.0, 31, 11));
  // WorldSize: PatternSize across, times the pattern scale.
  toon::ProjectorParameters world = Fitted(toon::PatternFit::WorldSize, 2.0);
  world.PatternScale = 1.5;
  EXPECT_NEAR(toon::ComputeProjector(cluster, world).Extent, 1.5, 1e-12);
  // ScreenSize: 32 pixels of 0.01 across; without a pixel size, Contain's.
  const toon::ProjectorParameters screen = Fitted(toon::PatternFit::ScreenSize, 32.0);
  EXPECT_NEAR(toon::ComputeProjector(cluster, screen).Extent, 0.5, 1e-12);
  cluster.PixelSize = 0.01;
  EXPECT_NEAR(toon::ComputeProjector(cluster, screen).Extent, 0.16, 1e-12);
  // A cluster 1e120 times larger (solved at unit size and scaled back) keeps the sizes.
  ClusterGeometry huge = cluster;
  for (Vector3& q : huge.Points)
  {
    for (double& x : q)
    {
      x *= 1e120;
    }
  }
  huge.Center = { 0, 0, 0 };
  huge.Spacing *= 1e120;
  huge.PixelSize *= 1e120;
  EXPECT_NEAR(toon::ComputeProjector(huge, screen).Extent, 0.16e120, 1e108);
  world.PatternSize = 2e120;
  EXPECT_NEAR(toon::ComputeProjector(huge, world).Extent, 1.5e120, 1e108);
}

TEST(Projector, InsideFrustumIsTheShadersTest)
{
  const ClusterGeometry cluster = Make(Rectangle(2.0, 2.0, 0.0, 11, 11));
  for (toon::ProjectionMode projection : Projections)
  {
    toon::ProjectorParameters parameters = Fitted(toon::PatternFit::WorldSize, 1.0);
    parameters.Projection = projection;
    const Projector p = toon::ComputeProjector(cluster, parameters);
    EXPECT_TRUE(toon::InsideFrustum(p, { 0, 0, 0 }));
    EXPECT_TRUE(toon::InsideFrustum(p, { 0.49 * p.Right[0], 0.49 * p.Right[1], 0 }));
    EXPECT_FALSE(toon::InsideFrustum(p, { 0.51 * p.Right[0], 0.51 * p.Right[1], 0 }));
    EXPECT_FALSE(toon::InsideFrustum(p, { 0.51 * p.Up[0], 0.51 * p.Up[1], 0 }));
    // Behind the cluster by more than the depth margin, and beyond the projector.
    EXPECT_FALSE(toon::InsideFrustum(p, { 0, 0, -1.0 }));
    EXPECT_FALSE(toon::InsideFrustum(p, { 0, 0, 10.0 }));
  }
}

TEST(Projector, ContainOnAHugeThinClusterIsFinite)
{
  // Two points 1e154 apart (what the fuzzer found): Contain's pattern is the spacing, far
  // smaller than the distance d; the depth range must still be a range (near < far).
  ClusterGeometry cluster = Make({ { 0.0, 0.0, 0.0 }, { 5e153, 1e154, 1.0 } });
  cluster.Spacing = 1e9;
  for (toon::ProjectionMode projection : Projections)
  {
    toon::ProjectorParameters parameters = Fitted(toon::PatternFit::Contain);
    parameters.Projection = projection;
    const Projector p = toon::ComputeProjector(cluster, parameters);
    ExpectValid(p, "huge thin");
    EXPECT_TRUE(Finite(p.Matrix.data(), 16));
  }
}

// The artist's controls against hand computation: the texture coordinates of points in the
// plane of P_m after each transform, in both projections.
TEST(Projector, PatternTransformMovesTurnsAndScalesThePattern)
{
  const ClusterGeometry cluster = Make(Rectangle(3.0, 1.0, M_PI / 6.0, 31, 11));
  for (toon::ProjectionMode projection : Projections)
  {
    toon::ProjectorParameters parameters = Fitted(toon::PatternFit::Contain);
    parameters.Projection = projection;
    const Projector p = toon::ComputeProjector(cluster, parameters);
    const double e = p.Extent;
    // A point at P_m + a V_right + b V_up of the untransformed projector.
    const auto at = [&](double a, double b)
    {
      Vector3 q = p.Center;
      for (int k = 0; k < 3; ++k)
      {
        q[k] += a * p.Right[k] + b * p.Up[k];
      }
      return q;
    };
    const auto expectSt =
      [&](const Projector& t, const Vector3& q, double s, double tt, const char* what)
    {
      const auto st = toon::ProjectTextureCoordinates(t, q);
      EXPECT_NEAR(st[0], s, 1e-9) << what;
      EXPECT_NEAR(st[1], tt, 1e-9) << what;
    };
    toon::PatternTransform identity;
    EXPECT_TRUE(identity.IsIdentity());
    const Projector same = toon::TransformedProjector(p, identity, projection);
    EXPECT_EQ(same.Matrix, p.Matrix);

    toon::PatternTransform offset;
    offset.Offset = { 1.0, -0.5 }; // the centre moves to P_m + e V_right - e/2 V_up
    const Projector moved = toon::TransformedProjector(p, offset, projection);
    ExpectValid(moved, "offset");
    expectSt(moved, at(e, -0.5 * e), 0.5, 0.5, "the new centre");
    expectSt(moved, p.Center, 0.0, 0.75, "the old centre");

    toon::PatternTransform turn;
    turn.Rotation = 90.0; // counter-clockwise: the old up axis becomes the new right axis
    const Projector turned = toon::TransformedProjector(p, turn, projection);
    ExpectValid(turned, "rotation");
    expectSt(turned, at(0.0, 0.5 * e), 0.75, 0.5, "the old up axis");
    expectSt(turned, at(0.5 * e, 0.0), 0.5, 0.25, "the old right axis");

    toon::PatternTransform scale;
    scale.Scale = { 2.0, 0.5 };
    const Projector scaled = toon::TransformedProjector(p, scale, projection);
    ExpectValid(scaled, "scale");
    expectSt(scaled, at(e, 0.0), 0.75, 0.5, "twice as wide");
    expectSt(scaled, at(0.0, 0.25 * e), 0.5, 0.75, "half as high");
    EXPECT_NEAR(scaled.Extent, 2.0 * e, 1e-12);

    toon::PatternTransform squash;
    squash.Squash = 0.5; // 1.5 times as wide, 1.5 times flatter
    const Projector squashed = toon::TransformedProjector(p, squash, projection);
    expectSt(squashed, at(1.5 * e, e / 1.5), 1.0, 1.0, "the corner");
    EXPECT_NEAR(squashed.Extent, 1.5 * e, 1e-12);
    EXPECT_EQ(squashed.DepthRange, p.DepthRange);
  }
  // Composition, and what is out of range.
  toon::PatternTransform a;
  a.Offset = { 1.0, 2.0 };
  a.Rotation = 10.0;
  a.Scale = { 2.0, 3.0 };
  a.Squash = 0.5;
  toon::PatternTransform b;
  b.Offset = { -0.5, 1.0 };
  b.Rotation = 20.0;
  b.Scale = { 0.5, 2.0 };
  b.Squash = -0.5;
  const toon::PatternTransform ab = a.Then(b);
  EXPECT_EQ(ab.Offset, (std::array<double, 2>{ 0.5, 3.0 }));
  EXPECT_EQ(ab.Rotation, 30.0);
  EXPECT_EQ(ab.Scale, (std::array<double, 2>{ 1.0, 6.0 }));
  EXPECT_NEAR(ab.Squash, -0.25, 1e-15); // 1.5 x 0.5 = 0.75
  EXPECT_TRUE(ab.IsValid());
  for (const auto& bad : { std::make_pair(0, 0.0), std::make_pair(1, 1.0), std::make_pair(1, -1.0),
         std::make_pair(2, std::numeric_limits<double>::quiet_NaN()),
         std::make_pair(0, std::numeric_limits<double>::infinity()) })
  {
    toon::PatternTransform t;
    (bad.first == 0 ? t.Scale[1] : bad.first == 1 ? t.Squash : t.Rotation) = bad.second;
    EXPECT_FALSE(t.IsValid()) << bad.first << " " << bad.second;
  }
}

// SplitElongated against hand computation: a 12 x 1 band holds 12 patterns of its minor
// extent; four pieces at most, centred on the middles of four equal segments.
TEST(Projector, SplitPlacesEvenlySpacedPiecesOnALongCluster)
{
  const ClusterGeometry band = Make(Rectangle(12.0, 1.0, 0.0, 121, 11));
  const Projector p = toon::ComputeProjector(band, Fitted(toon::PatternFit::Contain));
  ASSERT_NEAR(p.Extent, 0.5, 1e-12);
  ASSERT_GT(std::abs(p.Up[0]), 0.99); // the long axis is x
  toon::SplitParameters split;
  split.MaximumPieces = 4;
  for (toon::ProjectionMode projection : Projections)
  {
    const toon::ProjectorPieces pieces = toon::SplitProjector(p, band.Points, split, 0, projection);
    ASSERT_EQ(pieces.Projectors.size(), 4u);
    ASSERT_EQ(pieces.Piece.size(), band.Points.size());
    for (std::size_t k = 0; k < 4; ++k)
    {
      const Projector& piece = pieces.Projectors[k];
      ExpectValid(piece, "piece");
      EXPECT_NEAR(piece.Extent, 0.5, 1e-12);
      EXPECT_NEAR(Dot(piece.Up, p.Up), 1.0, 1e-12);
      // Centres at -4.5, -1.5, 1.5, 4.5 along the band (the sign of V_up decides the order).
      const double along = Dot(
        toon::Vector3{ piece.Center[0] - band.Center[0], piece.Center[1] - band.Center[1], 0.0 },
        p.Up);
      EXPECT_NEAR(along, -4.5 + 3.0 * static_cast<double>(k), 1e-9) << k;
      EXPECT_NEAR(toon::ProjectTextureCoordinates(piece, piece.Center)[0], 0.5, 1e-12);
    }
    // Each point is in its own segment's piece: the nearest centre along the band.
    for (std::size_t i = 0; i < band.Points.size(); ++i)
    {
      const double u = Dot(band.Points[i], p.Up) - Dot(band.Center, p.Up);
      const double t = (u + 6.0) / 3.0;
      if (std::abs(t - std::round(t)) < 1e-6)
      {
        continue; // on a boundary between two segments: either piece
      }
      const int expected = std::clamp(static_cast<int>(std::floor(t)), 0, 3);
      EXPECT_EQ(pieces.Piece[i], expected) << u;
    }
  }
  // Shorter than the aspect: one piece, the projector itself; hysteresis around a count.
  const ClusterGeometry shorter = Make(Rectangle(2.8, 1.0, 0.0, 29, 11)); // 2.8 patterns
  const Projector q = toon::ComputeProjector(shorter, Fitted(toon::PatternFit::Contain));
  const auto count = [&](int previous)
  {
    return toon::SplitProjector(
      q, shorter.Points, split, previous, toon::ProjectionMode::Orthographic)
      .Projectors.size();
  };
  EXPECT_EQ(count(0), 1u);
  EXPECT_EQ(count(3), 3u); // within a quarter pattern of the last count: kept
  split.Aspect = 2.0;
  EXPECT_EQ(count(0), 2u);
  split.MaximumPieces = 1;
  EXPECT_EQ(count(0), 1u);
}
