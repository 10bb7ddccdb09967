// SPDX-License-Identifier: BSD-3-Clause
#include "HighlightProjector.h"

#include "Geometry.h"

#include <Eigen/Eigenvalues>

#define GLM_FORCE_CTOR_INIT
#include <glm/gtc/matrix_transform.hpp>
#include <glm/mat4x4.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <utility>

namespace toon
{
namespace
{
Vector3 ReferenceAxis(const Vector3& look)
{
  return std::abs(look[1]) > 0.9 ? Vector3{ 0.0, 0.0, 1.0 } : Vector3{ 0.0, 1.0, 0.0 };
}

/// (lambda1 - lambda2) / (lambda1 + lambda2) of the in-plane covariance; 0 without spread.
double InPlaneAnisotropy(const std::vector<Vector3>& relative, const Vector3& look, double size)
{
  const Vector3 e1 = Normalized(InPlane(ReferenceAxis(look), look));
  const Vector3 e2 = Cross(look, e1);
  double ma = 0.0, mb = 0.0;
  for (const Vector3& q : relative)
  {
    ma += Dot(q, e1);
    mb += Dot(q, e2);
  }
  const auto n = static_cast<double>(relative.size());
  ma /= n;
  mb /= n;
  double caa = 0.0, cab = 0.0, cbb = 0.0;
  for (const Vector3& q : relative)
  {
    const double a = Dot(q, e1) - ma;
    const double b = Dot(q, e2) - mb;
    caa += a * a;
    cab += a * b;
    cbb += b * b;
  }
  const double trace = caa + cbb;
  if (!(trace > n * (1e-12 * size) * (1e-12 * size)))
  {
    return 0.0;
  }
  return std::sqrt((caa - cbb) * (caa - cbb) + 4.0 * cab * cab) / trace;
}

glm::dmat4 ToGlm(const std::array<double, 16>& rowMajor)
{
  glm::dmat4 m;
  for (int r = 0; r < 4; ++r)
  {
    for (int c = 0; c < 4; ++c)
    {
      m[c][r] = rowMajor[4 * r + c];
    }
  }
  return m;
}

std::array<double, 16> ToRowMajor(const glm::dmat4& m)
{
  std::array<double, 16> out{};
  for (int r = 0; r < 4; ++r)
  {
    for (int c = 0; c < 4; ++c)
    {
      out[4 * r + c] = m[c][r];
    }
  }
  return out;
}
}

bool PrincipalAxes(const std::vector<Vector3>& relativePoints, std::array<Vector3, 3>& axes,
  std::array<double, 3>& variances)
{
  if (relativePoints.size() < 2)
  {
    return false;
  }
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const Vector3& q : relativePoints)
  {
    mean += Eigen::Vector3d(q[0], q[1], q[2]);
  }
  mean /= static_cast<double>(relativePoints.size());
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (const Vector3& q : relativePoints)
  {
    const Eigen::Vector3d d = Eigen::Vector3d(q[0], q[1], q[2]) - mean;
    covariance += d * d.transpose();
  }
  covariance /= static_cast<double>(relativePoints.size());
  if (!covariance.allFinite())
  {
    return false; // non-finite or overflowing points: Eigen's solver would iterate on NaN
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(covariance);
  if (solver.info() != Eigen::Success)
  {
    return false;
  }
  for (int k = 0; k < 3; ++k) // Eigen sorts the eigenvalues in increasing order
  {
    const Eigen::Vector3d axis = solver.eigenvectors().col(2 - k);
    axes[k] = { axis[0], axis[1], axis[2] };
    variances[k] = solver.eigenvalues()[2 - k];
  }
  return true;
}

std::vector<Vector3> DistinctPoints(const std::vector<Vector3>& points)
{
  // One pass in the points' order with an open-addressing table of the points kept (by
  // index): a point is kept unless an equal one (==, so -0 equals 0) was kept before it.
  std::size_t capacity = 16;
  while (capacity < 2 * points.size())
  {
    capacity *= 2;
  }
  constexpr std::size_t Empty = std::numeric_limits<std::size_t>::max();
  std::vector<std::size_t> table(capacity, Empty);
  const auto hash = [](const Vector3& p)
  {
    std::uint64_t h = 0x9E3779B97F4A7C15ull;
    for (const double c : p)
    {
      const double d = c == 0.0 ? 0.0 : c; // -0 and 0 alike
      std::uint64_t bits = 0;
      std::memcpy(&bits, &d, sizeof(bits));
      h = (h ^ bits) * 0x100000001B3ull;
      h ^= h >> 29;
    }
    return h;
  };
  std::vector<Vector3> distinct;
  distinct.reserve(points.size());
  for (std::size_t k = 0; k < points.size(); ++k)
  {
    const Vector3& p = points[k];
    if (!IsFinite3(p))
    {
      continue;
    }
    for (std::size_t slot = hash(p) & (capacity - 1);; slot = (slot + 1) & (capacity - 1))
    {
      if (table[slot] == Empty)
      {
        table[slot] = k;
        distinct.push_back(p);
        break;
      }
      if (points[table[slot]] == p)
      {
        break; // seen before
      }
    }
  }
  return distinct;
}

bool SpansDimensions(const std::array<double, 3>& variances, int dimensions)
{
  if (!(variances[0] > 0.0) || !std::isfinite(variances[0]))
  {
    return false;
  }
  for (int k = 1; k < dimensions; ++k)
  {
    if (!(variances[k] > RankTolerance * variances[0]))
    {
      return false;
    }
  }
  return true;
}

Vector3 PrincipalAxis(const std::vector<Vector3>& relativePoints)
{
  std::array<Vector3, 3> axes{};
  std::array<double, 3> variances{};
  if (!PrincipalAxes(relativePoints, axes, variances) || !(variances[0] > 0.0))
  {
    return { 0.0, 0.0, 0.0 };
  }
  return axes[0];
}

namespace
{
/**
 * The cluster's size: its largest coordinate relative to P_m (finite ones only), or the
 * mesh spacing when that is larger (a single vertex). The neighbourhood is left out: a far
 * neighbour must not shrink the cluster to nothing (jet fitting rescales on its own).
 */
double RelativeMagnitude(const ClusterGeometry& cluster)
{
  double magnitude = std::isfinite(cluster.Spacing) ? std::abs(cluster.Spacing) : 0.0;
  for (const Vector3& p : cluster.Points)
  {
    const Vector3 q = Sub(p, cluster.Center);
    if (IsFinite3(q))
    {
      magnitude = std::max({ magnitude, std::abs(q[0]), std::abs(q[1]), std::abs(q[2]) });
    }
  }
  return magnitude;
}

/// ComputeProjector for a cluster whose coordinates relative to P_m neither overflow nor
/// underflow when squared (within 1e-100 .. 1e100); ComputeProjector rescales the others.
Projector ComputeProjectorAtScale(const ClusterGeometry& cluster,
  const ProjectorParameters& parameters, const Vector3* cachedAxis, Vector3* computedAxis,
  const BoxAxes* seedBox, BoxAxes* computedBox);
}

std::vector<Vector3> ScaledAbout(
  const std::vector<Vector3>& points, const Vector3& origin, double magnitude)
{
  std::vector<Vector3> scaled;
  scaled.reserve(points.size());
  for (const Vector3& p : points)
  {
    const Vector3 q = Scaled(Sub(p, origin), 1.0 / magnitude);
    if (IsFinite3(q))
    {
      scaled.push_back(q);
    }
  }
  return scaled;
}

double MeanSpacing(const std::vector<Vector3>& around, std::size_t count)
{
  double sum = 0.0;
  int counted = 0;
  for (std::size_t j = 1; j < around.size() && j <= count; ++j)
  {
    const double d = Length(Sub(around[j], around[0]));
    if (d > 0.0 && std::isfinite(d))
    {
      sum += d;
      ++counted;
    }
  }
  return counted ? sum / counted : 0.0;
}

bool PrincipalBox(const ClusterGeometry& cluster, BoxAxes& box)
{
  std::vector<Vector3> relative;
  relative.reserve(cluster.Points.size());
  for (const Vector3& p : cluster.Points)
  {
    relative.push_back(Sub(p, cluster.Center));
  }
  std::array<double, 3> variances{};
  return PrincipalAxes(DistinctPoints(relative), box, variances) && IsFinite3(box[0]) &&
    IsFinite3(box[1]);
}

double BoxMeasure(const std::vector<Vector3>& relativePoints, const BoxAxes& axes)
{
  std::array<double, 3> low{ 0, 0, 0 }, high{ 0, 0, 0 };
  bool first = true;
  for (const Vector3& q : relativePoints)
  {
    for (int k = 0; k < 3; ++k)
    {
      const double d = Dot(q, axes[static_cast<std::size_t>(k)]);
      low[k] = first ? d : std::min(low[k], d);
      high[k] = first ? d : std::max(high[k], d);
    }
    first = false;
  }
  const double largest = std::max({ high[0] - low[0], high[1] - low[1], high[2] - low[2] });
  const double eps = largest > 0.0 ? 1e-3 * largest : 0.0;
  return (high[0] - low[0] + eps) * (high[1] - low[1] + eps) * (high[2] - low[2] + eps);
}

namespace
{
/**
 * BoxMeasure of `points` on `axes`, or infinity as soon as it reaches `bound`: the extents,
 * their epsilon and so the measure only grow with more points, so a box whose first points
 * already measure `bound` cannot come below it (RefineBox rejects it either way); it is
 * checked whenever an extent grows. Below the bound, BoxMeasure's value exactly (the same
 * operations; a minimum or maximum does not depend on the order of the points), and
 * `extremes` the indices of the points that make the six extents (low and high along each
 * axis in turn); at or above it, `stop` the index of the point that reached it.
 */
double MeasureBelow(const std::vector<Vector3>& points, const BoxAxes& axes, double bound,
  std::array<std::size_t, 6>& extremes, std::size_t& stop)
{
  std::array<double, 3> low{ 0, 0, 0 }, high{ 0, 0, 0 };
  const auto measure = [&]()
  {
    const double largest = std::max({ high[0] - low[0], high[1] - low[1], high[2] - low[2] });
    const double eps = largest > 0.0 ? 1e-3 * largest : 0.0;
    return (high[0] - low[0] + eps) * (high[1] - low[1] + eps) * (high[2] - low[2] + eps);
  };
  std::array<std::size_t, 6> at{};
  stop = points.size();
  if (!points.empty())
  {
    for (std::size_t k = 0; k < 3; ++k)
    {
      low[k] = high[k] = Dot(points[0], axes[k]);
    }
    if (measure() >= bound)
    {
      stop = 0;
      return std::numeric_limits<double>::infinity();
    }
  }
  for (std::size_t i = 1; i < points.size(); ++i)
  {
    const std::array<double, 3> d = { Dot(points[i], axes[0]), Dot(points[i], axes[1]),
      Dot(points[i], axes[2]) };
    bool grew = false;
    for (std::size_t k = 0; k < 3; ++k)
    {
      if (d[k] < low[k]) // std::min(low, d) and std::max(high, d), NaN included
      {
        low[k] = d[k];
        at[2 * k] = i;
        grew = true;
      }
      if (d[k] > high[k])
      {
        high[k] = d[k];
        at[2 * k + 1] = i;
        grew = true;
      }
    }
    if (grew && measure() >= bound)
    {
      stop = i;
      return std::numeric_limits<double>::infinity();
    }
  }
  extremes = at;
  return measure();
}

/// Moves the points at `extremes` (a point extreme twice once) to the front of `points`, the
/// rest after them: the next boxes RefineBox tries are small turns of this one, whose
/// extents the same points make, so their measures pass the bound after a few points.
void ExtremesToFront(std::vector<Vector3>& points, std::array<std::size_t, 6> extremes)
{
  std::size_t placed = 0;
  for (std::size_t j = 0; j < extremes.size(); ++j)
  {
    const std::size_t at = extremes[j];
    if (at < placed || at >= points.size())
    {
      continue; // placed already
    }
    std::swap(points[placed], points[at]);
    for (std::size_t m = j + 1; m < extremes.size(); ++m) // where the swapped points are now
    {
      extremes[m] = extremes[m] == placed ? at : (extremes[m] == at ? placed : extremes[m]);
    }
    ++placed;
  }
}
}

BoxAxes RefineBox(const std::vector<Vector3>& relativePoints, const BoxAxes& start)
{
  // Orthonormal, right-handed, from the start's first two axes.
  BoxAxes axes{ Normalized(start[0]), { 0, 0, 0 }, { 0, 0, 0 } };
  axes[1] = Normalized(InPlane(start[1], axes[0]));
  axes[2] = Cross(axes[0], axes[1]);
  if (!IsFinite3(axes[0]) || !IsFinite3(axes[1]))
  {
    return start;
  }
  // The turns tried: about the box's axes and the six diagonals between two of them (the
  // box's measure is a maximum of linear functions, with ridges that rotations about the
  // axes alone cannot follow), both ways, by 4, 2, 1, ... 1/8 degrees. In the box's own
  // frame each is a fixed rotation (Rodrigues' matrix c I + s [k]x + (1 - c) k k^T about
  // the direction k in box coordinates), made once for every box: turning a box is then
  // nine vector sums, with no square root or division to wait for.
  constexpr std::size_t Levels = 6;
  constexpr std::size_t Turns = 18; // each direction, both signs: j = 2 * direction + sign
  using Rotation = std::array<std::array<double, 3>, 3>; // [turned axis][box axis]
  static const std::array<std::array<Rotation, Turns>, Levels> Rotations = []
  {
    const double diagonal = 1.0 / std::sqrt(2.0);
    const std::array<Vector3, 9> about{ { { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 },
      { diagonal, diagonal, 0 }, { diagonal, -diagonal, 0 }, { 0, diagonal, diagonal },
      { 0, diagonal, -diagonal }, { diagonal, 0, diagonal }, { diagonal, 0, -diagonal } } };
    std::array<std::array<Rotation, Turns>, Levels> rotations{};
    for (std::size_t level = 0; level < Levels; ++level)
    {
      const double step = 4.0 / static_cast<double>(1 << level);
      for (std::size_t j = 0; j < Turns; ++j)
      {
        const double angle = (j % 2 == 0 ? 1.0 : -1.0) * step * 3.14159265358979323846 / 180.0;
        const double c = std::cos(angle);
        const double s = std::sin(angle);
        const Vector3& k = about[j / 2];
        const Rotation skew{ { { 0.0, -k[2], k[1] }, { k[2], 0.0, -k[0] }, { -k[1], k[0], 0.0 } } };
        Rotation& r = rotations[level][j];
        for (std::size_t a = 0; a < 3; ++a) // column a of the matrix: the turned axis a
        {
          for (std::size_t b = 0; b < 3; ++b)
          {
            r[a][b] = (a == b ? c : 0.0) + s * skew[b][a] + (1.0 - c) * k[b] * k[a];
          }
        }
      }
    }
    return rotations;
  }();
  const auto turned = [](const BoxAxes& box, const Rotation& r)
  {
    BoxAxes out{};
    for (std::size_t a = 0; a < 3; ++a)
    {
      out[a] = Add(Add(Scaled(box[0], r[a][0]), Scaled(box[1], r[a][1])), Scaled(box[2], r[a][2]));
    }
    return out;
  };
  // The points in an order that makes a worse box's measure pass the bound early: the
  // current box's extremes first, then the points that last stopped a measure (a turned
  // box's extremes are often their neighbours). The order changes no measure.
  std::vector<Vector3> points = relativePoints;
  std::array<std::size_t, 6> extremes{};
  std::size_t stop = 0;
  double best = MeasureBelow(points, axes, std::numeric_limits<double>::infinity(), extremes, stop);
  ExtremesToFront(points, extremes);
  constexpr std::size_t Stoppers = 10; // kept after the six extremes
  std::size_t nextStopper = 0;
  for (const std::array<Rotation, Turns>& level : Rotations)
  {
    for (int round = 0; round < 16; ++round)
    {
      bool improved = false;
      bool inverse = false; // the next turn undoes the one just taken
      for (std::size_t j = 0; j < Turns; ++j)
      {
        if (std::exchange(inverse, false))
        {
          // It would give back the box just left (to rounding), whose measure is above the
          // new one by more than the 1e-12 margin: rejected either way, and rejecting moves
          // no measure (only the order of the points), so skipping it gives the same boxes.
          continue;
        }
        const BoxAxes candidate = turned(axes, level[j]);
        const double bound = best * (1.0 - 1e-12);
        const double measure = MeasureBelow(points, candidate, bound, extremes, stop);
        if (!(measure < bound))
        {
          const std::size_t slot = extremes.size() + nextStopper;
          if (stop > slot && stop < points.size())
          {
            std::swap(points[stop], points[slot]);
            nextStopper = (nextStopper + 1) % Stoppers;
          }
        }
        else
        {
          ExtremesToFront(points, extremes);
          axes = candidate;
          best = measure;
          improved = true;
          inverse = j % 2 == 0; // j + 1 is the same turn the other way
        }
      }
      if (!improved)
      {
        break;
      }
    }
  }
  // The turns taken drift from orthonormal by rounding alone: made orthonormal again once.
  axes[0] = Normalized(axes[0]);
  axes[1] = Normalized(InPlane(axes[1], axes[0]));
  axes[2] = Cross(axes[0], axes[1]);
  // Longest extent first.
  std::array<std::pair<double, std::size_t>, 3> extents{};
  for (std::size_t a = 0; a < 3; ++a)
  {
    double low = 0.0, high = 0.0;
    bool first = true;
    for (const Vector3& q : relativePoints)
    {
      const double d = Dot(q, axes[a]);
      low = first ? d : std::min(low, d);
      high = first ? d : std::max(high, d);
      first = false;
    }
    extents[a] = { -(high - low), a };
  }
  std::sort(extents.begin(), extents.end());
  return { axes[extents[0].second], axes[extents[1].second], axes[extents[2].second] };
}

BoxAxes RefineBoxFromStarts(
  const std::vector<Vector3>& relativePoints, const std::vector<BoxAxes>& starts)
{
  // The box of the hull is the box of the points. Up to a few thousand points the points
  // themselves are cheaper: RefineBox puts the extremes first and its measures of a worse
  // box stop after a few points (on a 2-core VM, 18-19 us a refinement for 32-256 points
  // and 135 us for 4,096, against 45-160 us and 2,600 us with CGAL's hull made first).
  // Beyond, the hull of a sample.
  constexpr std::size_t RefinedOnThePointsUpTo = 4096;
  const std::vector<Vector3> sampled = relativePoints.size() > RefinedOnThePointsUpTo
    ? HullVertices(relativePoints)
    : std::vector<Vector3>{};
  const std::vector<Vector3>& hull = sampled.empty() ? relativePoints : sampled;
  BoxAxes best{};
  double bestMeasure = std::numeric_limits<double>::infinity();
  for (const BoxAxes& start : starts)
  {
    const BoxAxes box = RefineBox(hull, start);
    const double measure = BoxMeasure(hull, box);
    if (measure < bestMeasure * (1.0 - 1e-9)) // a tie (a symmetric cluster) keeps the first
    {
      best = box;
      bestMeasure = measure;
    }
  }
  return starts.empty() ? best : (std::isfinite(bestMeasure) ? best : starts.front());
}

void AxisCache::Begin(
  const void* geometry, std::uint64_t geometryTime, const ProjectorParameters& parameters)
{
  if (geometry != this->Geometry || geometryTime != this->GeometryTime ||
    parameters.ObbPointCap != this->PointCap || parameters.ObbSeed != this->Seed ||
    parameters.IsotropyTolerance != this->Tolerance)
  {
    this->Previous.clear();
    this->PreviousTracks.clear();
    this->Geometry = geometry;
    this->GeometryTime = geometryTime;
    this->PointCap = parameters.ObbPointCap;
    this->Seed = parameters.ObbSeed;
    this->Tolerance = parameters.IsotropyTolerance;
  }
  this->Current.clear();
  this->CurrentTracks.clear();
}

AxisCache::Hit AxisCache::Find(const Members& members, std::int32_t track, double overlap) const
{
  const auto exact = this->Previous.find(members);
  if (exact != this->Previous.end())
  {
    // The track's box when it was computed for this very set.
    const auto tracked = track >= 0 ? this->PreviousTracks.find(track) : this->PreviousTracks.end();
    const BoxAxes* box = tracked != this->PreviousTracks.end() &&
        tracked->second.Basis == members && Length(tracked->second.Box[0]) > 0.0
      ? &tracked->second.Box
      : nullptr;
    return { &exact->second, &exact->first, box, nullptr };
  }
  const auto tracked = track >= 0 ? this->PreviousTracks.find(track) : this->PreviousTracks.end();
  if (tracked == this->PreviousTracks.end() || !(overlap < 1.0))
  {
    return {};
  }
  const Entry& entry = tracked->second;
  const BoxAxes* box = Length(entry.Box[0]) > 0.0 ? &entry.Box : nullptr;
  if (Overlap(members, entry.Basis) >= overlap)
  {
    return { &entry.Axis, &entry.Basis, box, nullptr };
  }
  return { nullptr, nullptr, nullptr, box };
}

void AxisCache::Keep(
  const Members& basis, const Vector3& axis, std::int32_t track, const BoxAxes& box)
{
  this->Current.emplace(basis, axis);
  if (track >= 0)
  {
    this->CurrentTracks[track] = Entry{ basis, axis, box };
  }
}

void AxisCache::End()
{
  this->Previous.swap(this->Current);
  this->PreviousTracks.swap(this->CurrentTracks);
  this->Current.clear();
  this->CurrentTracks.clear();
}

double AxisCache::Overlap(const Members& a, const Members& b)
{
  std::size_t shared = 0;
  for (std::size_t i = 0, j = 0; i < a.size() && j < b.size();)
  {
    if (a[i] == b[j])
    {
      ++shared;
      ++i;
      ++j;
    }
    else if (a[i] < b[j])
    {
      ++i;
    }
    else
    {
      ++j;
    }
  }
  const std::size_t united = a.size() + b.size() - shared;
  return united ? static_cast<double>(shared) / static_cast<double>(united) : 1.0;
}

Projector ComputeProjector(const ClusterGeometry& cluster, const ProjectorParameters& parameters,
  const Vector3* cachedAxis, Vector3* computedAxis, const BoxAxes* seedBox, BoxAxes* computedBox)
{
  if (computedBox)
  {
    *computedBox = BoxAxes{};
  }
  // Lengths and covariances square the coordinates: beyond 1e100 (relative to P_m) they
  // overflow, below 1e-100 they underflow. There the cluster is solved at unit size and the
  // projector scaled back, which is exact for every quantity (a similarity).
  const double magnitude = RelativeMagnitude(cluster);
  if (!(magnitude > 1e100 || (magnitude > 0.0 && magnitude < 1e-100)))
  {
    return ComputeProjectorAtScale(
      cluster, parameters, cachedAxis, computedAxis, seedBox, computedBox);
  }
  ClusterGeometry unit;
  unit.MeanNormal = cluster.MeanNormal;
  unit.ToViewer = cluster.ToViewer;
  unit.Points = ScaledAbout(cluster.Points, cluster.Center, magnitude);
  unit.Neighborhood = ScaledAbout(cluster.Neighborhood, cluster.Center, magnitude);
  unit.Spacing = std::isfinite(cluster.Spacing) ? cluster.Spacing / magnitude : 0.0;
  unit.PixelSize = std::isfinite(cluster.PixelSize) ? cluster.PixelSize / magnitude : 0.0;
  ProjectorParameters unitParameters = parameters;
  if (parameters.Fit == PatternFit::WorldSize)
  {
    unitParameters.PatternSize = parameters.PatternSize / magnitude;
  }
  if (parameters.AbsoluteDistance)
  {
    unitParameters.Distance = parameters.Distance / magnitude;
  }
  Projector projector =
    ComputeProjectorAtScale(unit, unitParameters, cachedAxis, computedAxis, seedBox, computedBox);
  projector.Position = Add(cluster.Center, Scaled(projector.Position, magnitude));
  projector.Center = cluster.Center;
  projector.DepthRange = { projector.DepthRange[0] * magnitude,
    projector.DepthRange[1] * magnitude };
  projector.Extent *= magnitude;
  // clip = R_unit * (p - P_m) / magnitude.
  projector.HalfSize *= magnitude;
  const glm::dmat4 relative =
    ToGlm(projector.RelativeMatrix) * glm::scale(glm::dmat4(1.0), glm::dvec3(1.0 / magnitude));
  projector.RelativeMatrix = ToRowMajor(relative);
  projector.Matrix = ToRowMajor(relative *
    glm::translate(
      glm::dmat4(1.0), glm::dvec3(-cluster.Center[0], -cluster.Center[1], -cluster.Center[2])));
  return projector;
}

namespace
{
Projector ComputeProjectorAtScale(const ClusterGeometry& cluster,
  const ProjectorParameters& parameters, const Vector3* cachedAxis, Vector3* computedAxis,
  const BoxAxes* seedBox, BoxAxes* computedBox)
{
  const Vector3& center = cluster.Center;
  std::vector<Vector3> relative;
  relative.reserve(cluster.Points.size());
  double radius = 0.0;
  for (const Vector3& p : cluster.Points)
  {
    relative.push_back(Sub(p, center));
    radius = std::max(radius, Length(relative.back()));
  }

  // N_m; a zero or non-finite one has no direction: look down -z.
  Vector3 normal = cluster.MeanNormal;
  const double normalLength = Length(normal);
  normal = normalLength > 0.0 && std::isfinite(normalLength) ? Scaled(normal, 1.0 / normalLength)
                                                             : Vector3{ 0.0, 0.0, 1.0 };
  // Toward the viewer: the pattern faces the eye more, foreshortened less.
  if (parameters.ViewFacing > 0.0 && IsFinite3(cluster.ToViewer))
  {
    Vector3 facing = Add(
      Scaled(normal, 1.0 - parameters.ViewFacing), Scaled(cluster.ToViewer, parameters.ViewFacing));
    if (Normalize3(facing))
    {
      normal = facing;
    }
  }
  const Vector3 look = Scaled(normal, -1.0);
  // The cluster's size, for tolerances and for clusters of a single point.
  double size = std::max(radius, cluster.Spacing);
  if (!(size > 0.0) || !std::isfinite(size))
  {
    size = 1.0;
  }

  // V_p from the requested construction, or a documented fallback.
  const Vector3 reference = ReferenceAxis(look);
  const double anisotropy = InPlaneAnisotropy(
    relative.empty() ? std::vector<Vector3>{ { 0, 0, 0 } } : relative, look, size);
  const bool isotropic = anisotropy < parameters.IsotropyTolerance;
  Vector3 axis{ 0.0, 0.0, 0.0 };
  UpSource source = UpSource::Mode;
  bool found = false;
  switch (parameters.UpMode)
  {
    case UpVectorMode::OBB:
      if (cachedAxis)
      {
        axis = *cachedAxis;
        source = UpSource::Cached;
        found = true;
      }
      else if (seedBox && !isotropic && relative.size() >= 2)
      {
        // From the track's box, and from the two constructions that land in the deepest
        // optimum nearby when the cluster has moved on.
        std::vector<BoxAxes> starts{ *seedBox };
        BoxAxes principal{};
        if (PrincipalBox(cluster, principal) && principal != *seedBox)
        {
          starts.push_back(principal);
        }
        Vector3 flat = cluster.MeanNormal;
        Vector3 rectangle{ 0, 0, 0 };
        if (Normalize3(flat) && MinRectangleAxis(relative, flat, rectangle))
        {
          const Vector3 along = Normalized(InPlane(rectangle, flat));
          starts.push_back({ along, Cross(flat, along), flat });
        }
        const BoxAxes box = RefineBoxFromStarts(relative, starts);
        axis = box[0];
        source = UpSource::Refined;
        found = IsFinite3(axis) && Length(axis) > 0.0;
        if (found && computedBox)
        {
          *computedBox = box;
        }
      }
      else
      {
        found = !isotropic &&
          ObbLongestAxis(relative, parameters.ObbPointCap, parameters.ObbSeed, axis, computedBox);
      }
      break;
    case UpVectorMode::PCA:
      axis = PrincipalAxis(relative);
      found = !isotropic && Length(axis) > 0.0;
      break;
    case UpVectorMode::MinRectangle:
      found = !isotropic && MinRectangleAxis(relative, look, axis);
      break;
    case UpVectorMode::Curvature:
    {
      std::vector<Vector3> neighborhood;
      neighborhood.reserve(cluster.Neighborhood.size());
      for (const Vector3& p : cluster.Neighborhood)
      {
        neighborhood.push_back(Sub(p, center));
      }
      found = MinimalCurvatureDirection(neighborhood, parameters.IsotropyTolerance, axis);
      break;
    }
  }
  if (!found && !isotropic)
  {
    axis = PrincipalAxis(relative);
    source = UpSource::PrincipalAxis;
    found = Length(axis) > 0.0;
  }
  // Eq. (4): V_up = V_p - (V_p . V_look) V_look, unless V_p is (nearly) along V_look.
  Vector3 up = InPlane(axis, look);
  if (!found || !IsFinite3(up) || !(Length(up) > 1e-6 * Length(axis)))
  {
    up = InPlane(reference, look);
    source = UpSource::Reference;
  }
  up = Normalized(up);
  // An axis has two signs: take the one along the reference axis, then along the second.
  double side = Dot(up, reference);
  if (std::abs(side) < 1e-9)
  {
    side = Dot(up, Cross(look, reference));
  }
  if (side < 0.0)
  {
    up = Scaled(up, -1.0);
  }
  if (computedAxis)
  {
    *computedAxis = axis;
  }
  // Re-orthonormalize so the frame is orthonormal to double precision.
  const Vector3 right = Normalized(Cross(look, up));
  up = Normalized(Cross(right, look));

  // The frustum: square, sized for the pattern fit, at least the vertex spacing.
  ProjectorFrame frame;
  frame.Center = center;
  frame.Normal = normal;
  frame.Up = up;
  frame.Right = right;
  frame.HalfSize = PatternHalfSize(relative, up, right, cluster, parameters, size);
  Projector projector = FramedProjector(frame, relative, radius, parameters);
  projector.Source = source;
  projector.Anisotropy = anisotropy;
  projector.ConstructedUp = up;
  return projector;
}
}

double FrameHalfSize(const std::vector<Vector3>& relative, const Vector3& up, const Vector3& right,
  double spacing, double fallback)
{
  double halfSize = 0.0;
  for (const Vector3& q : relative)
  {
    halfSize = std::max({ halfSize, std::abs(Dot(q, right)), std::abs(Dot(q, up)) });
  }
  halfSize = std::max(halfSize, spacing);
  return halfSize > 0.0 ? halfSize : fallback;
}

double PatternHalfSize(const std::vector<Vector3>& relative, const Vector3& up,
  const Vector3& right, const ClusterGeometry& cluster, const ProjectorParameters& parameters,
  double fallback)
{
  const bool pixels = cluster.PixelSize > 0.0 && std::isfinite(cluster.PixelSize);
  // The floor of Cover and Contain, and what their margin must not undo.
  const double floor = pixels ? 0.5 * parameters.MinimumPatternSize * cluster.PixelSize : 0.0;
  double halfSize = 0.0;
  switch (parameters.Fit)
  {
    case PatternFit::Cover:
      halfSize = FrameHalfSize(relative, up, right, cluster.Spacing, fallback);
      return std::max(halfSize, floor / (1.0 + parameters.Margin));
    case PatternFit::ScreenSize:
      if (pixels)
      {
        halfSize = 0.5 * parameters.PatternSize * cluster.PixelSize;
        break;
      }
      [[fallthrough]]; // no view: as Contain
    case PatternFit::Contain:
    {
      // The reach from P_m along each of +-up, +-right; the pattern fits the nearest.
      std::array<double, 4> reach{};
      for (const Vector3& q : relative)
      {
        const double u = Dot(q, up);
        const double r = Dot(q, right);
        reach = { std::max(reach[0], u), std::max(reach[1], -u), std::max(reach[2], r),
          std::max(reach[3], -r) };
      }
      halfSize =
        std::max({ *std::min_element(reach.begin(), reach.end()), cluster.Spacing, floor });
      break;
    }
    case PatternFit::WorldSize:
      halfSize = 0.5 * parameters.PatternSize;
      break;
  }
  return halfSize > 0.0 && std::isfinite(halfSize) ? halfSize : fallback;
}

Projector FramedProjector(const ProjectorFrame& frame, const std::vector<Vector3>& relative,
  double radius, const ProjectorParameters& parameters)
{
  const Vector3& center = frame.Center;
  const Vector3& normal = frame.Normal;
  const Vector3& up = frame.Up;
  const double margin = parameters.Fit == PatternFit::Cover ? parameters.Margin : 0.0;
  const double extent = frame.HalfSize * (1.0 + margin) * parameters.PatternScale;
  const double distance = parameters.AbsoluteDistance
    ? parameters.Distance
    : parameters.Distance * std::max(radius, extent);

  // Depth along V_look from P_proj: d - (q . N_m); the range covers the cluster plus a margin.
  double nearest = distance;
  double farthest = distance;
  for (const Vector3& q : relative)
  {
    const double depth = distance - Dot(q, normal);
    nearest = std::min(nearest, depth);
    farthest = std::max(farthest, depth);
  }
  // At least a millionth of d: a pattern far smaller than its cluster (Contain on a cluster
  // spanning 1e154) would otherwise get near == far in double, a singular projection.
  const double depthMargin = std::max(parameters.Margin * extent, 1e-6 * distance);
  nearest -= depthMargin;
  farthest += depthMargin;
  if (parameters.Projection == ProjectionMode::Perspective)
  {
    nearest = std::max(nearest, 1e-3 * distance); // a perspective frustum needs near > 0
  }

  // View and projection with GLM, relative to P_m, then the translation by -P_m.
  const glm::dvec3 eye(normal[0] * distance, normal[1] * distance, normal[2] * distance);
  const glm::dmat4 view = glm::lookAt(eye, glm::dvec3(0.0), glm::dvec3(up[0], up[1], up[2]));
  const glm::dmat4 projection = parameters.Projection == ProjectionMode::Orthographic
    ? glm::ortho(-extent, extent, -extent, extent, nearest, farthest)
    : glm::perspective(2.0 * std::atan(extent / distance), 1.0, nearest, farthest);
  const glm::dmat4 relativeMatrix = projection * view;
  const glm::dmat4 matrix = relativeMatrix *
    glm::translate(glm::dmat4(1.0), glm::dvec3(-center[0], -center[1], -center[2]));

  Projector projector;
  projector.Position = { center[0] + eye.x, center[1] + eye.y, center[2] + eye.z };
  projector.Center = center;
  projector.Look = Scaled(normal, -1.0);
  projector.Up = up;
  projector.Right = frame.Right;
  projector.Matrix = ToRowMajor(matrix);
  projector.RelativeMatrix = ToRowMajor(relativeMatrix);
  projector.DepthRange = { nearest, farthest };
  projector.Extent = extent;
  projector.HalfSize = frame.HalfSize;
  return projector;
}

bool PatternTransform::IsIdentity() const
{
  return this->Offset[0] == 0.0 && this->Offset[1] == 0.0 && this->Rotation == 0.0 &&
    this->Scale[0] == 1.0 && this->Scale[1] == 1.0 && this->Squash == 0.0;
}

PatternTransform PatternTransform::Then(const PatternTransform& other) const
{
  PatternTransform sum;
  sum.Offset = { this->Offset[0] + other.Offset[0], this->Offset[1] + other.Offset[1] };
  sum.Rotation = this->Rotation + other.Rotation;
  sum.Scale = { this->Scale[0] * other.Scale[0], this->Scale[1] * other.Scale[1] };
  sum.Squash = (1.0 + this->Squash) * (1.0 + other.Squash) - 1.0;
  return sum;
}

bool PatternTransform::IsValid() const
{
  const auto finite = [](double v) { return std::isfinite(v); };
  return finite(this->Offset[0]) && finite(this->Offset[1]) && finite(this->Rotation) &&
    this->Scale[0] > 0.0 && this->Scale[1] > 0.0 && finite(this->Scale[0]) &&
    finite(this->Scale[1]) && this->Squash > -1.0 && this->Squash < 1.0;
}

namespace
{
/// `projector` with the frame (Center, Position, Up, Right) and depth range already set in
/// `out`: its matrices rebuilt for a frustum of half-sizes `halfWidth` x `halfHeight`.
void Reframe(Projector& out, double halfWidth, double halfHeight, ProjectionMode projection)
{
  const Vector3 eye = Sub(out.Position, out.Center);
  const double distance = Length(eye);
  const double nearest = out.DepthRange[0];
  const double farthest = out.DepthRange[1];
  const glm::dmat4 view = glm::lookAt(glm::dvec3(eye[0], eye[1], eye[2]), glm::dvec3(0.0),
    glm::dvec3(out.Up[0], out.Up[1], out.Up[2]));
  const glm::dmat4 frustum = projection == ProjectionMode::Orthographic
    ? glm::ortho(-halfWidth, halfWidth, -halfHeight, halfHeight, nearest, farthest)
    : glm::perspective(
        2.0 * std::atan(halfHeight / distance), halfWidth / halfHeight, nearest, farthest);
  const glm::dmat4 relativeMatrix = frustum * view;
  out.RelativeMatrix = ToRowMajor(relativeMatrix);
  out.Matrix = ToRowMajor(relativeMatrix *
    glm::translate(glm::dmat4(1.0), glm::dvec3(-out.Center[0], -out.Center[1], -out.Center[2])));
  out.Extent = std::max(halfWidth, halfHeight);
}
}

Projector TransformedProjector(
  const Projector& projector, const PatternTransform& transform, ProjectionMode projection)
{
  if (transform.IsIdentity())
  {
    return projector;
  }
  Projector out = projector;
  const double extent = projector.Extent;
  const Vector3 shift = Add(Scaled(projector.Right, transform.Offset[0] * extent),
    Scaled(projector.Up, transform.Offset[1] * extent));
  out.Center = Add(projector.Center, shift);
  out.Position = Add(projector.Position, shift);
  const double angle = transform.Rotation * std::acos(-1.0) / 180.0;
  const double c = std::cos(angle);
  const double s = std::sin(angle);
  out.Up = Add(Scaled(projector.Up, c), Scaled(projector.Right, -s));
  out.Right = Add(Scaled(projector.Right, c), Scaled(projector.Up, s));
  Reframe(out, extent * transform.Scale[0] * (1.0 + transform.Squash),
    extent * transform.Scale[1] / (1.0 + transform.Squash), projection);
  return out;
}

Projector MovedProjector(const Projector& projector, const Vector3& shift)
{
  Projector out = projector;
  out.Center = Add(projector.Center, shift);
  out.Position = Add(projector.Position, shift);
  out.Matrix = ToRowMajor(ToGlm(projector.RelativeMatrix) *
    glm::translate(glm::dmat4(1.0), glm::dvec3(-out.Center[0], -out.Center[1], -out.Center[2])));
  return out;
}

ProjectorPieces SplitProjector(const Projector& projector, const std::vector<Vector3>& points,
  const SplitParameters& parameters, int previous, ProjectionMode projection)
{
  ProjectorPieces pieces;
  pieces.Piece.assign(points.size(), 0);
  pieces.Projectors.push_back(projector);
  const double extent = projector.Extent;
  if (points.empty() || !(extent > 0.0) || parameters.MaximumPieces < 2)
  {
    return pieces;
  }
  // The longer of the frame's two axes, and the cluster's span along it.
  std::array<double, 4> span{ 0, 0, 0, 0 }; // min and max along up, then right
  for (const Vector3& point : points)
  {
    const Vector3 q = Sub(point, projector.Center);
    const double u = Dot(q, projector.Up);
    const double r = Dot(q, projector.Right);
    span = { std::min(span[0], u), std::max(span[1], u), std::min(span[2], r),
      std::max(span[3], r) };
  }
  const bool alongUp = span[1] - span[0] >= span[3] - span[2];
  const Vector3& axis = alongUp ? projector.Up : projector.Right;
  const double low = alongUp ? span[0] : span[2];
  const double length = alongUp ? span[1] - span[0] : span[3] - span[2];
  // Patterns that fit along it, with a quarter pattern of hysteresis around the last count.
  const double fits = length / (2.0 * extent);
  if (!std::isfinite(fits))
  {
    return pieces;
  }
  // Capped in double before the cast (a cluster spanning 1e154 holds more than an int).
  int count = fits >= parameters.Aspect
    ? static_cast<int>(std::min(std::floor(fits), static_cast<double>(parameters.MaximumPieces)))
    : 1;
  if (previous > 1 && fits >= parameters.Aspect - 0.25 && fits >= previous - 0.25 &&
    fits < previous + 1.25)
  {
    count = previous;
  }
  count = std::min(count, parameters.MaximumPieces);
  if (!(count > 1) || !std::isfinite(fits))
  {
    return pieces;
  }
  // Each point's piece along the axis; each piece's centre evenly spaced along it, the
  // mean of its points across it.
  std::vector<Vector3> across(static_cast<std::size_t>(count), Vector3{ 0, 0, 0 });
  std::vector<double> members(static_cast<std::size_t>(count), 0.0);
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    const Vector3 q = Sub(points[i], projector.Center);
    const double t = (Dot(q, axis) - low) / length * count;
    const int k = std::isfinite(t)
      ? static_cast<int>(std::clamp(std::floor(t), 0.0, static_cast<double>(count - 1)))
      : 0;
    pieces.Piece[i] = k;
    across[static_cast<std::size_t>(k)] =
      Add(across[static_cast<std::size_t>(k)], Sub(q, Scaled(axis, Dot(q, axis))));
    members[static_cast<std::size_t>(k)] += 1.0;
  }
  pieces.Projectors.assign(static_cast<std::size_t>(count), projector);
  const double width = projector.Extent;
  for (int k = 0; k < count; ++k)
  {
    const auto kk = static_cast<std::size_t>(k);
    const Vector3 side =
      members[kk] > 0.0 ? Scaled(across[kk], 1.0 / members[kk]) : Vector3{ 0, 0, 0 };
    const Vector3 shift = Add(Scaled(axis, low + (k + 0.5) * length / count), side);
    Projector& piece = pieces.Projectors[kk];
    piece.Center = Add(projector.Center, shift);
    piece.Position = Add(projector.Position, shift);
    // The depth range moves with the piece and still holds its points.
    const double along = Dot(shift, projector.Look);
    piece.DepthRange = { projector.DepthRange[0] - along, projector.DepthRange[1] - along };
    for (std::size_t i = 0; i < points.size(); ++i)
    {
      if (pieces.Piece[i] == k)
      {
        const double depth = Dot(Sub(points[i], piece.Position), projector.Look);
        piece.DepthRange = { std::min(piece.DepthRange[0], depth - 0.25 * width),
          std::max(piece.DepthRange[1], depth + 0.25 * width) };
      }
    }
    if (projection == ProjectionMode::Perspective)
    {
      piece.DepthRange[0] =
        std::max(piece.DepthRange[0], 1e-3 * Length(Sub(piece.Position, piece.Center)));
    }
    Reframe(piece, width, width, projection);
  }
  return pieces;
}

std::array<double, 2> ProjectTextureCoordinates(const Projector& projector, const Vector3& point)
{
  const glm::dmat4 m = ToGlm(projector.RelativeMatrix);
  const Vector3 q = Sub(point, projector.Center);
  const glm::dvec4 clip = m * glm::dvec4(q[0], q[1], q[2], 1.0);
  return { 0.5 * (clip.x / clip.w + 1.0), 0.5 * (clip.y / clip.w + 1.0) };
}

bool InsideFrustum(const Projector& projector, const Vector3& point)
{
  return FrustumTest(projector)(point);
}

}
