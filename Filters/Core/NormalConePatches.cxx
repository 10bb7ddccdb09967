// SPDX-License-Identifier: BSD-3-Clause
#include "NormalConePatches.h"

#include "Geometry.h"
#include "HugePages.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <vector>

namespace toon
{
namespace
{
constexpr double Pi = 3.14159265358979323846;

/// Angle between two unit vectors, robust near 0 and pi.
double Angle(const double* a, const double* b)
{
  const double cross[3] = { a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2],
    a[0] * b[1] - a[1] * b[0] };
  return std::atan2(Length(cross), Dot(a, b));
}

/// An angle in [0, pi] by its cosine and sine (sine >= 0).
struct Turn
{
  double Cos = 1.0;
  double Sin = 0.0;
  bool Full = false; ///< pi or more: every direction
};

/// The sum of two angles in [0, pi] (Full once it reaches pi).
Turn Add(const Turn& a, const Turn& b)
{
  Turn sum;
  sum.Cos = a.Cos * b.Cos - a.Sin * b.Sin;
  sum.Sin = a.Sin * b.Cos + a.Cos * b.Sin;
  sum.Full = a.Full || b.Full || sum.Sin < 0.0 || (sum.Sin == 0.0 && sum.Cos < 0.0);
  return sum;
}

/**
 * cos(max(0, angle(u, w) - slack)) for unit u and w: 1 where the angle is within the slack,
 * by cos(a - b) = cos a cos b + sin a sin b otherwise; a little above, against rounding.
 */
double CosineBeyond(const double* u, const double* w, const Turn& slack)
{
  if (slack.Full)
  {
    return 1.0;
  }
  const double c = Dot(u, w);
  if (c >= slack.Cos)
  {
    return 1.0;
  }
  const double cross[3] = { u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2],
    u[0] * w[1] - u[1] * w[0] };
  return std::min(1.0, c * slack.Cos + Length(cross) * slack.Sin + 1e-12);
}

/// Unit vector towards `target` (positional) or the direction itself, and how far it can
/// turn over a sphere (centre, radius): asin(radius / distance), all of it when inside.
void DirectionOverSphere(bool positional, const double* vector, const double* center, double radius,
  double direction[3], Turn& spread)
{
  spread = Turn();
  for (int k = 0; k < 3; ++k)
  {
    direction[k] = positional ? vector[k] - center[k] : vector[k];
  }
  const double distance = Length(direction);
  if (!(distance > 0.0))
  {
    direction[0] = direction[1] = 0.0;
    direction[2] = 1.0;
    spread.Full = true;
    return;
  }
  for (int k = 0; k < 3; ++k)
  {
    direction[k] /= distance;
  }
  if (positional)
  {
    if (radius >= distance)
    {
      spread.Full = true;
      return;
    }
    // Widened a little against rounding, as the cone and sphere are.
    spread.Sin = std::min(1.0, radius / distance * (1.0 + 1e-12));
    spread.Cos = std::sqrt(std::max(0.0, 1.0 - spread.Sin * spread.Sin));
  }
}

NormalConePatches::Bound WithTrigonometry(NormalConePatches::Bound bound)
{
  bound.CosHalfAngle = std::cos(std::max(0.0, bound.HalfAngle));
  bound.SinHalfAngle = std::sin(std::max(0.0, bound.HalfAngle));
  return bound;
}
}

void NormalConePatches::Build(
  const MeshGraph& graph, Coordinates points, Coordinates normals, std::int32_t patchSize)
{
  const VertexId n = graph.NumberOfPoints();
  ReserveHuge(this->Patch, static_cast<std::size_t>(n));
  this->Patch.assign(static_cast<std::size_t>(n), -1);
  this->Offsets.assign(1, 0);
  this->Members.clear();
  ReserveHuge(this->Members, static_cast<std::size_t>(n));
  std::vector<VertexId> queue;
  // Two walks over the graph, each through every weld group once (LinkWalk): the growth,
  // and the border that collects the next seeds (points a full patch left out of the growth
  // are on the border, so every point is still reached).
  LinkWalk growth;
  LinkWalk border;
  growth.Begin(graph);
  border.Begin(graph);
  // Each patch is seeded next to the earlier ones (from the points just beyond their
  // borders, first come first served), so patches tile the surface as a wavefront instead
  // of starting all over it at once and leaving slivers between them (subdivided meshes
  // number their coarse vertices first, which are spread over the whole surface).
  std::vector<VertexId> frontier;
  std::size_t frontierHead = 0;
  VertexId nextUnassigned = 0;
  for (;;)
  {
    VertexId seed = -1;
    while (frontierHead < frontier.size() && seed < 0)
    {
      const VertexId candidate = frontier[frontierHead++];
      seed = this->Patch[candidate] < 0 ? candidate : -1;
    }
    while (seed < 0 && nextUnassigned < n)
    {
      seed = this->Patch[nextUnassigned] < 0 ? nextUnassigned : -1;
      ++nextUnassigned;
    }
    if (seed < 0)
    {
      break;
    }
    if (frontierHead > frontier.size() / 2 && frontierHead > 4096)
    {
      frontier.erase(
        frontier.begin(), frontier.begin() + static_cast<std::ptrdiff_t>(frontierHead));
      frontierHead = 0;
    }
    const auto patch = static_cast<std::int32_t>(this->Offsets.size() - 1);
    const std::size_t first = this->Members.size();
    queue.assign(1, seed);
    this->Patch[seed] = patch;
    for (std::size_t head = 0; head < queue.size(); ++head)
    {
      const VertexId p = queue[head];
      this->Members.push_back(p);
      if (static_cast<std::int32_t>(queue.size()) >= patchSize)
      {
        continue;
      }
      growth.ForEachLinkedPoint(graph, p,
        [&](VertexId q)
        {
          if (this->Patch[q] < 0 && static_cast<std::int32_t>(queue.size()) < patchSize)
          {
            this->Patch[q] = patch;
            queue.push_back(q);
          }
        });
    }
    this->Offsets.push_back(static_cast<std::int64_t>(this->Members.size()));
    for (std::size_t k = first; k < this->Members.size(); ++k)
    {
      border.ForEachLinkedPoint(graph, this->Members[k],
        [&](VertexId q)
        {
          if (this->Patch[q] < 0)
          {
            frontier.push_back(q);
          }
        });
    }
    // Members in id order: a refit then reads the points and normals forward, a few
    // ascending runs per patch instead of the growth's order.
    std::sort(this->Members.begin() + static_cast<std::ptrdiff_t>(first), this->Members.end());
  }
  this->BuildGroups(graph, 16);
  this->Refit(points, normals);
}

void NormalConePatches::Refit(Coordinates points, Coordinates normals)
{
  this->PrepareRefit(points, normals);
  this->RefitPatches(0, this->NumberOfPatches());
  this->RefitGroups(0, this->NumberOfGroups());
}

void NormalConePatches::PrepareRefit(Coordinates points, Coordinates normals)
{
  this->PointsIn = points;
  this->NormalsIn = normals;
  this->Bounds.resize(this->Offsets.size() - 1);
  this->GroupBounds.resize(static_cast<std::size_t>(this->NumberOfGroups()));
}

void NormalConePatches::RefitPatches(std::int32_t first, std::int32_t end)
{
  for (std::int32_t patch = first; patch < end; ++patch)
  {
    this->Bounds[patch] = this->FitPatch(patch);
  }
}

void NormalConePatches::RefitGroups(std::int32_t first, std::int32_t end)
{
  for (std::int32_t group = first; group < end; ++group)
  {
    this->GroupBounds[group] = this->FitGroup(group);
  }
}

namespace
{
/// FitPatch's per-point arrays (structure of arrays, one thread's).
struct PatchScratch
{
  std::vector<double> X, Y, Z;    ///< the points
  std::vector<double> UX, UY, UZ; ///< their unit normals (NaN: an invalid point)
  std::vector<double> Distance, Sine, Cosine;

  void Resize(std::size_t size)
  {
    for (std::vector<double>* v : { &this->X, &this->Y, &this->Z, &this->UX, &this->UY, &this->UZ,
           &this->Distance, &this->Sine, &this->Cosine })
    {
      v->resize(size);
    }
  }
};

/// The unit normals of `size` gathered normals (in UX, UY, UZ, overwritten), NaN where the
/// point or the normal is invalid: branch-free on restricted arrays, so vectorized.
inline void UnitsOf(const double* __restrict x, const double* __restrict y,
  const double* __restrict z, double* __restrict ux, double* __restrict uy, double* __restrict uz,
  std::size_t size)
{
  constexpr double NaN = std::numeric_limits<double>::quiet_NaN();
  for (std::size_t k = 0; k < size; ++k)
  {
    const double m0 = ux[k];
    const double m1 = uy[k];
    const double m2 = uz[k];
    const double length = std::sqrt(m0 * m0 + m1 * m1 + m2 * m2);
    const bool valid = IsFiniteCompare(x[k]) & IsFiniteCompare(y[k]) & IsFiniteCompare(z[k]) &
      IsFiniteCompare(m0) & IsFiniteCompare(m1) & IsFiniteCompare(m2) & (length > 0.0);
    const double inverse = 1.0 / length; // one division, three products
    ux[k] = valid ? m0 * inverse : NaN;
    uy[k] = valid ? m1 * inverse : NaN;
    uz[k] = valid ? m2 * inverse : NaN;
  }
}

/// Each point's squared distance from `center` and the sine and cosine of its normal's angle to
/// `axis` (NaN for invalid points): vectorized as UnitsOf is.
inline void AnglesOf(const double* __restrict x, const double* __restrict y,
  const double* __restrict z, const double* __restrict ux, const double* __restrict uy,
  const double* __restrict uz, const double center[3], const double axis[3],
  double* __restrict distance, double* __restrict sine, double* __restrict cosine, std::size_t size)
{
  const double c0 = center[0];
  const double c1 = center[1];
  const double c2 = center[2];
  const double a0 = axis[0];
  const double a1 = axis[1];
  const double a2 = axis[2];
  for (std::size_t k = 0; k < size; ++k)
  {
    const double d0 = x[k] - c0;
    const double d1 = y[k] - c1;
    const double d2 = z[k] - c2;
    distance[k] = d0 * d0 + d1 * d1 + d2 * d2; // squared: one root of the largest at the end
    const double cross0 = a1 * uz[k] - a2 * uy[k];
    const double cross1 = a2 * ux[k] - a0 * uz[k];
    const double cross2 = a0 * uy[k] - a1 * ux[k];
    sine[k] = std::sqrt(cross0 * cross0 + cross1 * cross1 + cross2 * cross2);
    cosine[k] = a0 * ux[k] + a1 * uy[k] + a2 * uz[k];
  }
}
}

// The per-point arithmetic in vectorized loops over the patch's points gathered apart, the
// sums and the choices in point order as before: the same operations, the same bounds.
// Compiled for AVX2 and the baseline (the same IEEE operations in the same order either way).
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && defined(__linux__)
__attribute__((target_clones("avx2", "default")))
#endif
NormalConePatches::Bound
NormalConePatches::FitPatch(std::int32_t patch) const
{
  const std::int64_t first = this->Offsets[patch];
  const std::int64_t last = this->Offsets[patch + 1];
  const auto size = static_cast<std::size_t>(last - first);
  // Bounds over the valid points: centroid and radius, mean normal and its half-angle. The
  // valid points' unit normals are made once for both passes (NaN marks an invalid point).
  thread_local PatchScratch scratch;
  scratch.Resize(size);
  // The members' points, then their normals, gathered apart.
  const VertexId* members = this->Members.data() + first;
  const auto gather = [&](const Coordinates& values, double* x, double* y, double* z)
  {
    values.Visit(
      [&](const auto* typed)
      {
        for (std::size_t k = 0; k < size; ++k)
        {
          const auto* v = typed + 3 * static_cast<std::int64_t>(members[k]);
          x[k] = v[0];
          y[k] = v[1];
          z[k] = v[2];
        }
      });
  };
  gather(this->PointsIn, scratch.X.data(), scratch.Y.data(), scratch.Z.data());
  gather(this->NormalsIn, scratch.UX.data(), scratch.UY.data(), scratch.UZ.data());
  UnitsOf(scratch.X.data(), scratch.Y.data(), scratch.Z.data(), scratch.UX.data(),
    scratch.UY.data(), scratch.UZ.data(), size);
  double center[3] = { 0.0, 0.0, 0.0 };
  double axis[3] = { 0.0, 0.0, 0.0 };
  int valid = 0;
  for (std::size_t k = 0; k < size; ++k)
  {
    if (!std::isnan(scratch.UX[k]))
    {
      center[0] += scratch.X[k];
      axis[0] += scratch.UX[k];
      center[1] += scratch.Y[k];
      axis[1] += scratch.UY[k];
      center[2] += scratch.Z[k];
      axis[2] += scratch.UZ[k];
      ++valid;
    }
  }
  double radius = 0.0;
  double halfAngle = 0.0;
  const double axisLength = Length(axis);
  if (valid > 0)
  {
    for (double& c : center)
    {
      c /= valid;
    }
    for (double& a : axis)
    {
      a = axisLength > 0.0 ? a / axisLength : 0.0;
    }
    AnglesOf(scratch.X.data(), scratch.Y.data(), scratch.Z.data(), scratch.UX.data(),
      scratch.UY.data(), scratch.UZ.data(), center, axis, scratch.Distance.data(),
      scratch.Sine.data(), scratch.Cosine.data(), size);
    // The widest normal by comparing angles as (sin, cos) pairs, one atan2 at the end.
    double widestSin = 0.0;
    double widestCos = 1.0;
    for (std::size_t k = 0; k < size; ++k)
    {
      if (std::isnan(scratch.UX[k]))
      {
        continue;
      }
      radius = std::max(radius, scratch.Distance[k]);
      const double sine = scratch.Sine[k];
      const double cosine = scratch.Cosine[k];
      // atan2(sine, cosine) is the wider angle (both in [0, pi]; two zero sines compare
      // by their cosines: pi is wider than 0).
      if (sine * widestCos > widestSin * cosine ||
        (sine == 0.0 && widestSin == 0.0 && cosine < widestCos))
      {
        widestSin = sine;
        widestCos = cosine;
      }
    }
    radius = std::sqrt(radius); // the largest root is the root of the largest (monotonic)
    halfAngle = axisLength > 0.0 ? std::atan2(widestSin, widestCos) : Pi;
    // Rounding: widen both bounds a little so no vertex escapes them.
    radius = radius * (1.0 + 1e-9) + 1e-300;
    halfAngle = std::min(Pi, halfAngle + 1e-9);
  }
  else
  {
    halfAngle = -1.0; // no valid point: nothing in this patch can be specular
  }
  return WithTrigonometry(
    Bound{ { center[0], center[1], center[2] }, radius, { axis[0], axis[1], axis[2] }, halfAngle });
}

void NormalConePatches::BuildGroups(const MeshGraph& graph, std::int32_t groupSize)
{
  const std::int32_t count = this->NumberOfPatches();
  std::vector<std::int32_t> groupOf(static_cast<std::size_t>(count), -1);
  this->GroupOffsets.assign(1, 0);
  this->GroupPatches.clear();
  this->GroupPatches.reserve(static_cast<std::size_t>(count));
  std::vector<std::int32_t> queue;
  LinkWalk walk; // each weld group once: which patches neighbour each other is a heuristic
  walk.Begin(graph);
  for (std::int32_t seed = 0; seed < count; ++seed)
  {
    if (groupOf[seed] >= 0)
    {
      continue;
    }
    // Breadth-first over patches that share a mesh edge or a weld.
    const auto group = static_cast<std::int32_t>(this->GroupOffsets.size() - 1);
    queue.assign(1, seed);
    groupOf[seed] = group;
    for (std::size_t head = 0; head < queue.size(); ++head)
    {
      const std::int32_t patch = queue[head];
      for (const VertexId* p = this->PatchBegin(patch);
           p != this->PatchEnd(patch) && static_cast<std::int32_t>(queue.size()) < groupSize; ++p)
      {
        walk.ForEachLinkedPoint(graph, *p,
          [&](VertexId q)
          {
            const std::int32_t other = this->Patch[q];
            if (groupOf[other] < 0 && static_cast<std::int32_t>(queue.size()) < groupSize)
            {
              groupOf[other] = group;
              queue.push_back(other);
            }
          });
      }
    }
    this->GroupPatches.insert(this->GroupPatches.end(), queue.begin(), queue.end());
    this->GroupOffsets.push_back(static_cast<std::int32_t>(this->GroupPatches.size()));
  }
}

NormalConePatches::Bound NormalConePatches::FitGroup(std::int32_t group) const
{
  // A sphere around the patches' spheres, a cone around their cones (lit patches only).
  Bound bound{ { 0.0, 0.0, 0.0 }, 0.0, { 0.0, 0.0, 0.0 }, -1.0 };
  int valid = 0;
  for (const std::int32_t* patch = this->GroupBegin(group); patch != this->GroupEnd(group); ++patch)
  {
    const Bound& b = this->Bounds[*patch];
    if (b.HalfAngle < 0.0)
    {
      continue;
    }
    for (int j = 0; j < 3; ++j)
    {
      bound.Center[j] += b.Center[j];
      bound.Axis[j] += b.Axis[j];
    }
    ++valid;
  }
  if (valid > 0)
  {
    const double axisLength = Length(bound.Axis);
    for (int j = 0; j < 3; ++j)
    {
      bound.Center[j] /= valid;
      bound.Axis[j] = axisLength > 1e-12 ? bound.Axis[j] / axisLength : 0.0;
    }
    bound.HalfAngle = 0.0;
    for (const std::int32_t* patch = this->GroupBegin(group); patch != this->GroupEnd(group);
         ++patch)
    {
      const Bound& b = this->Bounds[*patch];
      if (b.HalfAngle < 0.0)
      {
        continue;
      }
      const double d[3] = { b.Center[0] - bound.Center[0], b.Center[1] - bound.Center[1],
        b.Center[2] - bound.Center[2] };
      bound.Radius = std::max(bound.Radius, Length(d) + b.Radius);
      const bool axesKnown = axisLength > 1e-12 && Length(b.Axis) > 0.0;
      bound.HalfAngle =
        axesKnown ? std::max(bound.HalfAngle, Angle(bound.Axis, b.Axis) + b.HalfAngle) : Pi;
    }
    bound.Radius = bound.Radius * (1.0 + 1e-9) + 1e-300;
    bound.HalfAngle = std::min(Pi, bound.HalfAngle + 1e-9);
  }
  return WithTrigonometry(bound);
}

bool NormalConePatches::IsSimilarity(const double* m)
{
  const double c0[3] = { m[0], m[4], m[8] };
  const double c1[3] = { m[1], m[5], m[9] };
  const double c2[3] = { m[2], m[6], m[10] };
  const double s = Dot(c0, c0);
  const double tolerance = 1e-12 * s;
  return s > 0.0 && std::abs(Dot(c1, c1) - s) <= tolerance &&
    std::abs(Dot(c2, c2) - s) <= tolerance && std::abs(Dot(c0, c1)) <= tolerance &&
    std::abs(Dot(c0, c2)) <= tolerance && std::abs(Dot(c1, c2)) <= tolerance;
}

double NormalConePatches::IntensityBound(std::int32_t patch, const Material& material,
  const ViewSetup& view, const double* modelMatrix, HalfVectorBound* halfVector) const
{
  return BoundIntensity(this->Bounds[patch], material, view, modelMatrix, halfVector);
}

double NormalConePatches::GroupIntensityBound(std::int32_t group, const Material& material,
  const ViewSetup& view, const double* modelMatrix) const
{
  return BoundIntensity(this->GroupBounds[group], material, view, modelMatrix, nullptr);
}

double NormalConePatches::BoundIntensity(const Bound& bound, const Material& material,
  const ViewSetup& view, const double* modelMatrix, HalfVectorBound* halfVector)
{
  if (halfVector)
  {
    *halfVector = HalfVectorBound();
  }
  const double ambient = material.AmbientIntensity * material.Ambient;
  const double halfAngle = bound.HalfAngle;
  if (halfAngle < 0.0)
  {
    return ambient;
  }
  double center[3];
  double axis[3];
  double radius = bound.Radius;
  const double* c = bound.Center;
  const double* a = bound.Axis;
  const double* m = modelMatrix;
  const double scale = m ? std::sqrt(m[0] * m[0] + m[4] * m[4] + m[8] * m[8]) : 1.0;
  if (m)
  {
    for (std::size_t r = 0; r < 3; ++r)
    {
      center[r] = m[4 * r] * c[0] + m[4 * r + 1] * c[1] + m[4 * r + 2] * c[2] + m[4 * r + 3];
      axis[r] = (m[4 * r] * a[0] + m[4 * r + 1] * a[1] + m[4 * r + 2] * a[2]) / scale;
    }
    radius *= scale;
  }
  else
  {
    std::copy(c, c + 3, center);
    std::copy(a, a + 3, axis);
  }
  double l0[3];
  double v0[3];
  Turn spreadL;
  Turn spreadV;
  DirectionOverSphere(view.LightPositional, view.LightVector, center, radius, l0, spreadL);
  DirectionOverSphere(!view.ViewParallel, view.EyeVector, center, radius, v0, spreadV);
  Turn cone;
  cone.Cos = bound.CosHalfAngle;
  cone.Sin = bound.SinHalfAngle;
  cone.Full = halfAngle >= Pi;
  const double maxLN = CosineBeyond(axis, l0, Add(cone, spreadL));
  if (!(maxLN > 0.0))
  {
    return ambient; // unlit everywhere: no diffuse, and no highlight on the unlit side
  }
  double intensity = ambient + material.LightIntensity * material.Diffuse * maxLN;
  const double h[3] = { l0[0] + v0[0], l0[1] + v0[1], l0[2] + v0[2] };
  const double hLength = Length(h);
  // The chords the light and eye directions sweep, 2 sin(spread / 2) each.
  const double chord =
    2.0 * std::sqrt(0.5 * (1.0 - spreadL.Cos)) + 2.0 * std::sqrt(0.5 * (1.0 - spreadV.Cos));
  double maxNH = 1.0;
  if (hLength > 0.0 && chord < hLength && !spreadL.Full && !spreadV.Full)
  {
    const double unitH[3] = { h[0] / hLength, h[1] / hLength, h[2] / hLength };
    Turn spreadH;
    spreadH.Sin = chord / hLength;
    spreadH.Cos = std::sqrt(std::max(0.0, 1.0 - spreadH.Sin * spreadH.Sin));
    maxNH = CosineBeyond(axis, unitH, Add(cone, spreadH));
    if (halfVector)
    {
      halfVector->Known = true;
      halfVector->CosSpread = spreadH.Cos;
      halfVector->SinSpread = spreadH.Sin;
      halfVector->MaxLN = maxLN;
      // Back into the patch's frame: the inverse of a similarity's rotation is its
      // transpose.
      for (std::size_t r = 0; r < 3; ++r)
      {
        halfVector->Direction[r] =
          m ? (m[r] * unitH[0] + m[4 + r] * unitH[1] + m[8 + r] * unitH[2]) / scale : unitH[r];
      }
    }
  }
  if (maxNH > 0.0)
  {
    intensity +=
      material.LightIntensity * material.Specular * SpecularPowerOf(maxNH, material.SpecularPower);
  }
  return intensity * (1.0 + 1e-12);
}

}
