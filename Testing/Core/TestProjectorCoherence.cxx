// SPDX-License-Identifier: BSD-3-Clause
// Temporal coherence of projectors (ProjectorCoherence.h) on constructed sequences: the
// first execution and a new track give the fresh projector bit for bit; the sign and the
// axis are held where the construction is ambiguous; turns are bounded per execution; the
// up vector is carried along a turning normal; fades are monotonic and end at 0 or 1.
#include "ProjectorCoherence.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace
{
using toon::ClusterGeometry;
using toon::Projector;
using toon::Vector3;

constexpr double Pi = 3.14159265358979323846;

double Dot(const Vector3& a, const Vector3& b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

double Degrees(const Vector3& a, const Vector3& b)
{
  return std::acos(std::clamp(Dot(a, b), -1.0, 1.0)) * 180.0 / Pi;
}

/// An elliptical cap on the unit sphere around `normal` = +z: rings with semi-axes a and b,
/// its long axis at `angle` in the xy plane, each point moved by up to `jitter`.
ClusterGeometry EllipticalCap(double a, double b, double angle, double jitter, std::mt19937& random)
{
  std::uniform_real_distribution<double> noise(-jitter, jitter);
  ClusterGeometry cluster;
  cluster.Center = { 0, 0, 1 };
  cluster.MeanNormal = { 0, 0, 1 };
  cluster.Spacing = 0.02;
  for (int ring = 1; ring <= 4; ++ring)
  {
    for (int k = 0; k < 24; ++k)
    {
      const double t = 2.0 * Pi * k / 24.0;
      const double x = ring * 0.05 * a * std::cos(t);
      const double y = ring * 0.05 * b * std::sin(t);
      const double u = x * std::cos(angle) - y * std::sin(angle) + noise(random);
      const double v = x * std::sin(angle) + y * std::cos(angle) + noise(random);
      cluster.Points.push_back({ u, v, std::sqrt(std::max(0.0, 1.0 - u * u - v * v)) });
    }
  }
  cluster.Points.push_back({ 0, 0, 1 });
  return cluster;
}

bool SameBits(const Projector& a, const Projector& b)
{
  // Equal values (no NaN can occur here): the same bits but for the sign of a zero.
  return a.Matrix == b.Matrix && a.Up == b.Up && a.Position == b.Position && a.Extent == b.Extent;
}
}

TEST(ProjectorCoherence, FirstExecutionAndNewTracksAreTheFreshProjector)
{
  std::mt19937 random(1);
  const ClusterGeometry cap = EllipticalCap(1.4, 1.0, 0.3, 0.0, random);
  toon::ProjectorParameters parameters;
  parameters.UpMode = toon::UpVectorMode::PCA;
  const toon::CoherenceParameters coherence;
  const Projector fresh = toon::ComputeProjector(cap, parameters);
  toon::ProjectorCoherence follower;
  double opacity = 0.0;
  EXPECT_TRUE(
    SameBits(follower.Follow(0, 0, fresh, cap, {}, parameters, coherence, opacity), fresh));
  EXPECT_EQ(opacity, 1.0) << "there from the first execution: no fade";
  std::vector<toon::FadingProjector> fading;
  follower.End(coherence, fading);
  // A new track later: fresh too, fading in from 1/4.
  EXPECT_TRUE(
    SameBits(follower.Follow(7, 0, fresh, cap, {}, parameters, coherence, opacity), fresh));
  EXPECT_EQ(opacity, 0.25);
}

TEST(ProjectorCoherence, SignFlipsAndSwapsOfANearIsotropicCapAreHeld)
{
  // Anisotropy just at IsotropyTolerance (0.1): a/b = sqrt(1.1 / 0.9). Perturbed by 1e-4
  // each frame, the fresh construction goes back and forth between its own axis and the
  // reference axis (the jump this issue is about); the followed up vector does not move.
  const double a = std::sqrt(1.1 / 0.9);
  for (toon::UpVectorMode mode :
    { toon::UpVectorMode::PCA, toon::UpVectorMode::MinRectangle, toon::UpVectorMode::OBB })
  {
    std::mt19937 random(3);
    toon::ProjectorParameters parameters;
    parameters.UpMode = mode;
    const toon::CoherenceParameters coherence;
    toon::ProjectorCoherence follower;
    Vector3 first{ 0, 0, 0 };
    Vector3 previousFresh{ 0, 0, 0 };
    double worst = 0.0;
    double freshWorst = 0.0;
    const int frames = mode == toon::UpVectorMode::OBB ? 200 : 1000;
    for (int frame = 0; frame < frames; ++frame)
    {
      const ClusterGeometry cap = EllipticalCap(a, 1.0, 0.7, 1e-4, random);
      const Projector fresh = toon::ComputeProjector(cap, parameters);
      double opacity = 0.0;
      const Projector followed =
        follower.Follow(0, frame, fresh, cap, {}, parameters, coherence, opacity);
      std::vector<toon::FadingProjector> fading;
      follower.End(coherence, fading);
      if (frame == 0)
      {
        first = followed.Up;
      }
      else
      {
        freshWorst = std::max(freshWorst, Degrees(fresh.Up, previousFresh));
      }
      previousFresh = fresh.Up;
      worst = std::max(worst, Degrees(followed.Up, first));
      EXPECT_EQ(opacity, 1.0);
    }
    EXPECT_GT(freshWorst, 20.0) << "mode " << int(mode) << ": the case is not hard";
    EXPECT_LT(worst, 1.0) << "mode " << int(mode);
  }
}

TEST(ProjectorCoherence, TurnsAreBoundedAndReachTheTarget)
{
  // A clearly elongated cap whose axis turns by 60 degrees at once.
  std::mt19937 random(5);
  toon::ProjectorParameters parameters;
  parameters.UpMode = toon::UpVectorMode::PCA;
  toon::CoherenceParameters coherence;
  toon::ProjectorCoherence follower;
  const ClusterGeometry before = EllipticalCap(2.0, 1.0, 0.0, 0.0, random);
  const ClusterGeometry after = EllipticalCap(2.0, 1.0, Pi / 3.0, 0.0, random);
  double opacity = 0.0;
  Vector3 up = follower
                 .Follow(0, 0, toon::ComputeProjector(before, parameters), before, {}, parameters,
                   coherence, opacity)
                 .Up;
  const Projector target = toon::ComputeProjector(after, parameters);
  double turned = 0.0;
  for (int frame = 1; frame < 120; ++frame)
  {
    std::vector<toon::FadingProjector> fading;
    follower.End(coherence, fading);
    const Projector followed =
      follower.Follow(0, frame, target, after, {}, parameters, coherence, opacity);
    const double step = Degrees(followed.Up, up);
    EXPECT_LE(step, coherence.MaximumTurn + 1e-9) << "frame " << frame;
    turned += step;
    up = followed.Up;
  }
  EXPECT_NEAR(turned, 60.0, 1e-4) << "monotonic, no overshoot";
  EXPECT_LT(std::min(Degrees(up, target.Up), 180.0 - Degrees(up, target.Up)), 0.01);
}

TEST(ProjectorCoherence, TheUpVectorIsCarriedAlongATurningNormal)
{
  // A round cap (the construction holds nothing) whose normal tilts by 2 degrees per frame
  // about x: the carried up vector stays normal to N_m and does not spin about it.
  toon::ProjectorParameters parameters;
  parameters.UpMode = toon::UpVectorMode::PCA;
  toon::CoherenceParameters coherence;
  coherence.TimeConstant = 0.0; // follow N_m at once
  coherence.MaximumTilt = 180.0;
  toon::ProjectorCoherence follower;
  std::mt19937 random(9);
  const ClusterGeometry round = EllipticalCap(1.0, 1.0, 0.0, 0.0, random);
  Vector3 up{ 0, 0, 0 };
  for (int frame = 0; frame < 30; ++frame)
  {
    const double tilt = 2.0 * frame * Pi / 180.0;
    // The cap turned rigidly about x.
    ClusterGeometry tilted = round;
    const auto turn = [&](const Vector3& p) -> Vector3
    {
      return { p[0], std::cos(tilt) * p[1] - std::sin(tilt) * p[2],
        std::sin(tilt) * p[1] + std::cos(tilt) * p[2] };
    };
    for (Vector3& p : tilted.Points)
    {
      p = turn(p);
    }
    tilted.Center = turn(round.Center);
    tilted.MeanNormal = turn(round.MeanNormal);
    const Projector fresh = toon::ComputeProjector(tilted, parameters);
    double opacity = 0.0;
    const Projector followed =
      follower.Follow(0, frame, fresh, tilted, {}, parameters, coherence, opacity);
    std::vector<toon::FadingProjector> fading;
    follower.End(coherence, fading);
    EXPECT_LT(std::abs(Dot(followed.Up, tilted.MeanNormal)), 1e-9);
    if (frame > 0)
    {
      // Rotating about x carries up = (0, cos, sin) by exactly the tilt step.
      EXPECT_NEAR(Degrees(followed.Up, up), 2.0, 1e-6) << "frame " << frame;
      EXPECT_LT(std::abs(followed.Up[0]), 1e-9);
    }
    up = followed.Up;
  }
}

TEST(ProjectorCoherence, FadesAreMonotonicAndEndAtZeroOrOne)
{
  std::mt19937 random(11);
  const ClusterGeometry cap = EllipticalCap(1.5, 1.0, 0.0, 0.0, random);
  toon::ProjectorParameters parameters;
  parameters.UpMode = toon::UpVectorMode::PCA;
  const toon::CoherenceParameters coherence; // 4 frames
  const Projector fresh = toon::ComputeProjector(cap, parameters);
  toon::ProjectorCoherence follower;
  double opacity = 0.0;
  std::vector<toon::FadingProjector> fading;
  follower.Follow(0, 0, fresh, cap, { 1, 2 }, parameters, coherence, opacity);
  follower.End(coherence, fading);
  // Track 1 appears at frame 1 and stays: 1/4, 1/2, 3/4, 1, 1.
  const double in[] = { 0.25, 0.5, 0.75, 1.0, 1.0 };
  for (int frame = 1; frame <= 5; ++frame)
  {
    follower.Follow(1, frame - 1, fresh, cap, { 5 }, parameters, coherence, opacity);
    EXPECT_DOUBLE_EQ(opacity, in[frame - 1]) << "frame " << frame;
    fading.clear();
    follower.End(coherence, fading);
    // Track 0 is gone since frame 1: it fades out at its last place, 3/4, 1/2, 1/4, then
    // it is dropped.
    if (frame <= 3)
    {
      ASSERT_EQ(fading.size(), 1U) << "frame " << frame;
      EXPECT_EQ(fading[0].Track, 0);
      EXPECT_DOUBLE_EQ(fading[0].Opacity, 1.0 - 0.25 * frame);
      EXPECT_EQ(fading[0].Members, (std::vector<std::int64_t>{ 1, 2 }));
      EXPECT_TRUE(SameBits(fading[0].Last, fresh));
    }
    else
    {
      EXPECT_TRUE(fading.empty()) << "frame " << frame;
    }
  }
  // No fades at all with FadeFrames 0.
  toon::CoherenceParameters sudden;
  sudden.FadeFrames = 0;
  toon::ProjectorCoherence plain;
  plain.Follow(0, 0, fresh, cap, {}, parameters, sudden, opacity);
  fading.clear();
  plain.End(sudden, fading);
  plain.Follow(1, 0, fresh, cap, {}, parameters, sudden, opacity);
  EXPECT_EQ(opacity, 1.0);
  fading.clear();
  plain.End(sudden, fading);
  EXPECT_TRUE(fading.empty());
}

TEST(ProjectorCoherence, TheNormalTurnsAtMostMaximumTiltWithABoundedLag)
{
  // The normal tilts by 2 degrees per frame, the cap is 1.5: the lag grows by 0.5 degrees
  // per frame up to MaximumLag (10), then stays there (no smoothing, to see the cap alone).
  toon::ProjectorParameters parameters;
  parameters.UpMode = toon::UpVectorMode::PCA;
  toon::CoherenceParameters coherence;
  coherence.TimeConstant = 0.0;
  toon::ProjectorCoherence follower;
  std::mt19937 random(13);
  const ClusterGeometry round = EllipticalCap(1.0, 1.0, 0.0, 0.0, random);
  Vector3 look{ 0, 0, -1 };
  double lag = 0.0;
  for (int frame = 0; frame < 40; ++frame)
  {
    const double tilt = 2.0 * frame * Pi / 180.0;
    ClusterGeometry tilted = round;
    tilted.MeanNormal = { 0.0, -std::sin(tilt), std::cos(tilt) };
    double opacity = 0.0;
    const Projector followed = follower.Follow(0, frame, toon::ComputeProjector(tilted, parameters),
      tilted, {}, parameters, coherence, opacity);
    std::vector<toon::FadingProjector> fading;
    follower.End(coherence, fading);
    const Vector3 fresh = { 0.0, std::sin(tilt), -std::cos(tilt) };
    lag = Degrees(followed.Look, fresh);
    EXPECT_LE(lag, coherence.MaximumLag + 1e-9) << "frame " << frame;
    if (frame > 0)
    {
      EXPECT_LE(Degrees(followed.Look, look), 2.0 + 1e-9) << "frame " << frame;
      EXPECT_NEAR(lag, std::min(0.5 * frame, coherence.MaximumLag), 1e-6) << "frame " << frame;
    }
    look = followed.Look;
  }
  EXPECT_NEAR(lag, coherence.MaximumLag, 1e-6);
}

// A merge, by hand: a small cap (track 0) and one beside it with twice its points (track 1) become
// one cluster that keeps the older track 0. Inherit gives track 0 the larger pattern, nearer the
// merged centre, which then glides there by the smoothing's step (alpha of the distance each
// execution, no lag bound), while track 1 fades out with the small pattern where it was. Without
// Inherit, track 0's small pattern leaps to within a quarter of its half-size of the merged centre.
TEST(ProjectorCoherence, AMergedClusterContinuesTheNearestPattern)
{
  std::mt19937 random(5);
  const ClusterGeometry small = EllipticalCap(0.5, 0.5, 0.0, 0.0, random);
  ClusterGeometry large = EllipticalCap(1.2, 1.0, 0.0, 0.0, random);
  const ClusterGeometry inner = EllipticalCap(0.9, 0.8, 0.0, 0.0, random);
  large.Points.insert(
    large.Points.end(), inner.Points.begin(), inner.Points.end()); // twice the points
  for (Vector3& p : large.Points)
  {
    p[0] += 0.3;
  }
  large.Center[0] += 0.3;
  ClusterGeometry merged = large;
  merged.Points.insert(merged.Points.end(), small.Points.begin(), small.Points.end());
  merged.Center = { 0, 0, 0 };
  for (const Vector3& p : merged.Points)
  {
    for (int k = 0; k < 3; ++k)
    {
      merged.Center[k] += p[k] / static_cast<double>(merged.Points.size());
    }
  }
  toon::ProjectorParameters parameters;
  parameters.UpMode = toon::UpVectorMode::PCA;
  const toon::CoherenceParameters coherence;
  const double alpha = 1.0 - std::exp(-1.0 / coherence.TimeConstant);
  const Projector freshSmall = toon::ComputeProjector(small, parameters);
  const Projector freshLarge = toon::ComputeProjector(large, parameters);
  const Projector freshMerged = toon::ComputeProjector(merged, parameters);
  const auto distance = [](const Vector3& a, const Vector3& b)
  {
    return std::sqrt(
      Dot({ a[0] - b[0], a[1] - b[1], a[2] - b[2] }, { a[0] - b[0], a[1] - b[1], a[2] - b[2] }));
  };

  for (const bool inherit : { true, false })
  {
    toon::ProjectorCoherence follower;
    double opacity = 0.0;
    std::vector<toon::FadingProjector> fading;
    Projector lastSmall;
    Projector lastLarge;
    for (int frame = 0; frame < 2; ++frame)
    {
      follower.Begin(false);
      lastSmall =
        follower.Follow(0, frame, freshSmall, small, { 1 }, parameters, coherence, opacity);
      lastLarge =
        follower.Follow(1, frame, freshLarge, large, { 2 }, parameters, coherence, opacity);
      follower.End(coherence, fading);
    }
    ASSERT_TRUE(fading.empty());
    follower.Begin(false);
    if (inherit)
    {
      const auto traded = follower.Inherit({ 0 }, { 2 }, { freshMerged }, { merged }, { true });
      EXPECT_EQ(traded, (std::vector<std::pair<std::int32_t, std::int32_t>>{ { 0, 1 } }));
    }
    const Projector drawn =
      follower.Follow(0, 2, freshMerged, merged, { 1, 2 }, parameters, coherence, opacity);
    EXPECT_EQ(opacity, 1.0);
    follower.End(coherence, fading);
    ASSERT_EQ(fading.size(), 1U);
    EXPECT_EQ(fading[0].Track, 1);
    if (!inherit)
    {
      EXPECT_TRUE(SameBits(fading[0].Last, lastLarge));
      EXPECT_LE(distance(drawn.Center, freshMerged.Center), 0.25 * lastSmall.HalfSize + 1e-12);
      EXPECT_GT(distance(drawn.Center, lastSmall.Center),
        0.5 * distance(freshMerged.Center, lastSmall.Center));
      continue;
    }
    EXPECT_TRUE(SameBits(fading[0].Last, lastSmall));
    EXPECT_EQ(fading[0].Members, (std::vector<std::int64_t>{ 1 }));
    const double start = distance(lastLarge.Center, freshMerged.Center);
    // The lag bound alone would have moved it farther.
    ASSERT_GT((1.0 - alpha) * start, 0.25 * lastLarge.HalfSize);
    EXPECT_NEAR(distance(drawn.Center, freshMerged.Center), (1.0 - alpha) * start, 1e-9);
    // And on: alpha of what is left each execution.
    fading.clear();
    follower.Begin(false);
    EXPECT_TRUE(follower.Inherit({ 0 }, { 3 }, { freshMerged }, { merged }, { true }).empty());
    const Projector next =
      follower.Follow(0, 3, freshMerged, merged, { 1, 2 }, parameters, coherence, opacity);
    EXPECT_NEAR(
      distance(next.Center, freshMerged.Center), (1.0 - alpha) * (1.0 - alpha) * start, 1e-9);
    follower.End(coherence, fading);
    ASSERT_EQ(fading.size(), 1U);
    EXPECT_DOUBLE_EQ(fading[0].Opacity, 0.5);
  }
}
