// SPDX-License-Identifier: BSD-3-Clause
// The three constructions of HighlightProjector.h that use CGAL, kept apart because CGAL's
// headers are heavy to compile.
#include "HighlightProjector.h"

#include "Geometry.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Monge_via_jet_fitting.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/convex_hull_2.h>
#include <CGAL/convex_hull_3.h>
#include <CGAL/min_quadrilateral_2.h>
#include <CGAL/optimal_bounding_box.h>
#include <Eigen/Eigenvalues>

#include <algorithm>
#include <array>
#include <cmath>
#include <exception>
#include <limits>

namespace toon
{
namespace
{
using Epick = CGAL::Exact_predicates_inexact_constructions_kernel;
using Cartesian = CGAL::Simple_cartesian<double>;

bool IsUsableAxis(const Vector3& axis)
{
  return std::isfinite(axis[0]) && std::isfinite(axis[1]) && std::isfinite(axis[2]) &&
    (axis[0] != 0.0 || axis[1] != 0.0 || axis[2] != 0.0);
}

/**
 * `points` minus `origin`, divided by their largest coordinate: the constructions below only
 * give directions, which a similarity does not change, while CGAL's own arithmetic (volumes,
 * the jet's fourth powers) overflows or underflows far sooner than the coordinates do.
 */
std::vector<Vector3> AtUnitScale(const std::vector<Vector3>& points, const Vector3& origin)
{
  double magnitude = 0.0;
  for (const Vector3& q : points)
  {
    for (int k = 0; k < 3; ++k)
    {
      magnitude = std::max(magnitude, std::abs(q[k] - origin[k]));
    }
  }
  return ScaledAbout(points, origin, magnitude);
}

/**
 * At most HullInputCap + 26 of `points` for the convex hull, in a deterministic order: all of
 * them when there are few, else every k-th one plus the extreme points along the 26
 * directions of a cube's faces, edges and corners, which keep the box's extent. CGAL's
 * quickhull takes time proportional to points times hull vertices, and a large cluster whose
 * points all lie on its hull (a fan of a million triangles: its rim) would take minutes; the
 * optimizer sees at most ObbPointCap hull vertices anyway.
 */
std::vector<Vector3> HullCandidates(const std::vector<Vector3>& points)
{
  constexpr std::size_t HullInputCap = 4096;
  if (points.size() <= HullInputCap)
  {
    return points;
  }
  std::vector<std::size_t> chosen;
  const std::size_t stride = (points.size() + HullInputCap - 1) / HullInputCap;
  for (std::size_t k = 0; k < points.size(); k += stride)
  {
    chosen.push_back(k);
  }
  for (int dx = -1; dx <= 1; ++dx)
  {
    for (int dy = -1; dy <= 1; ++dy)
    {
      for (int dz = -1; dz <= 1; ++dz)
      {
        if (dx == 0 && dy == 0 && dz == 0)
        {
          continue;
        }
        std::size_t best = 0;
        double bestValue = -std::numeric_limits<double>::infinity();
        for (std::size_t k = 0; k < points.size(); ++k)
        {
          const double value = dx * points[k][0] + dy * points[k][1] + dz * points[k][2];
          if (value > bestValue)
          {
            bestValue = value;
            best = k;
          }
        }
        chosen.push_back(best);
      }
    }
  }
  std::sort(chosen.begin(), chosen.end());
  chosen.erase(std::unique(chosen.begin(), chosen.end()), chosen.end());
  std::vector<Vector3> candidates;
  candidates.reserve(chosen.size());
  for (const std::size_t k : chosen)
  {
    candidates.push_back(points[k]);
  }
  return candidates;
}

/**
 * One Householder reflection of HouseholderQ, as Eigen's makeHouseholder makes it from the
 * column (c0, tail): H = I - tau (1, essential)(1, essential)^T, no reflection (tau 0) when
 * the tail's squared norm is at most the smallest normal double.
 */
template <int TailSize>
double MakeReflection(
  double c0, const std::array<double, TailSize>& tail, std::array<double, TailSize>& essential)
{
  double tailSquaredNorm = 0.0;
  for (int i = 0; i < TailSize; ++i)
  {
    tailSquaredNorm = i == 0 ? tail[i] * tail[i] : tailSquaredNorm + tail[i] * tail[i];
  }
  essential.fill(0.0);
  if (tailSquaredNorm <= std::numeric_limits<double>::min())
  {
    return 0.0;
  }
  double beta = std::sqrt(c0 * c0 + tailSquaredNorm);
  if (c0 >= 0.0)
  {
    beta = -beta;
  }
  for (int i = 0; i < TailSize; ++i)
  {
    essential[i] = tail[i] / (c0 - beta);
  }
  return (beta - c0) / beta;
}

/**
 * Rows `first`.. and columns `firstColumn`.. of the row-major 3 x 3 `a` times that
 * reflection from the left, as Eigen's applyHouseholderOnTheLeft does it: per column
 * t = essential . bottom + top, top -= tau t, bottom -= t (tau essential).
 */
template <int TailSize>
void ReflectFromTheLeft(std::array<double, 9>& a, int first, int firstColumn, double tau,
  const std::array<double, TailSize>& essential)
{
  if (tau == 0.0)
  {
    return;
  }
  for (int c = firstColumn; c < 3; ++c)
  {
    double t = 0.0;
    for (int i = 0; i < TailSize; ++i)
    {
      t = i == 0 ? essential[i] * a[3 * (first + 1 + i) + c]
                 : t + essential[i] * a[3 * (first + 1 + i) + c];
    }
    t += a[3 * first + c];
    a[3 * first + c] -= tau * t;
    for (int i = 0; i < TailSize; ++i)
    {
      a[3 * (first + 1 + i) + c] -= t * (tau * essential[i]);
    }
  }
}

/**
 * CGAL's OBB traits with the orthogonalization its optimizer calls after every step (some
 * 25,000 times a box) done by HouseholderQ: the same bits as the base class's Eigen
 * HouseholderQR, in straight-line code instead of Eigen's loops over dynamic-size blocks
 * of the fixed 3 x 3 matrix (a third of the optimizer's time). `get_Q` is the traits
 * concept's own customization point (OrientedBoundingBoxTraits_3).
 */
struct ObbTraits : CGAL::Oriented_bounding_box_traits_3<Epick>
{
  using Matrix = CGAL::Oriented_bounding_box_traits_3<Epick>::Matrix;

  static Matrix get_Q(const Matrix& m)
  {
    std::array<double, 9> in{};
    for (int r = 0; r < 3; ++r)
    {
      for (int c = 0; c < 3; ++c)
      {
        in[3 * r + c] = m(r, c);
      }
    }
    const std::array<double, 9> q = HouseholderQ(in);
    Matrix out;
    for (int r = 0; r < 3; ++r)
    {
      for (int c = 0; c < 3; ++c)
      {
        out.set(r, c, q[3 * r + c]);
      }
    }
    return out;
  }
};

/**
 * Whether the least-squares system of a degree-2 height function over the tangent plane
 * (axes[0], axes[1]) through the first point is well conditioned: the eigenvalues of its
 * 6 x 6 normal matrix, coordinates scaled to [-1, 1], within 1e12 of each other (a
 * condition number of the system below 1e6). Points that fall on a few lines or on a conic
 * of the plane leave it singular.
 */
bool IsWellConditionedQuadraticFit(
  const std::vector<Vector3>& points, const std::array<Vector3, 3>& axes)
{
  const Vector3& origin = points.front();
  std::vector<std::array<double, 2>> plane;
  plane.reserve(points.size());
  double scale = 0.0;
  for (const Vector3& q : points)
  {
    const double d[3] = { q[0] - origin[0], q[1] - origin[1], q[2] - origin[2] };
    const double u = d[0] * axes[0][0] + d[1] * axes[0][1] + d[2] * axes[0][2];
    const double v = d[0] * axes[1][0] + d[1] * axes[1][1] + d[2] * axes[1][2];
    plane.push_back({ u, v });
    scale = std::max({ scale, std::abs(u), std::abs(v) });
  }
  if (!(scale > 0.0) || !std::isfinite(scale))
  {
    return false;
  }
  Eigen::Matrix<double, 6, 6> normal = Eigen::Matrix<double, 6, 6>::Zero();
  for (const auto& uv : plane)
  {
    const double u = uv[0] / scale;
    const double v = uv[1] / scale;
    const Eigen::Matrix<double, 6, 1> row(1.0, u, v, u * u, u * v, v * v);
    normal += row * row.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 6, 6>> solver(normal);
  if (solver.info() != Eigen::Success)
  {
    return false;
  }
  const double smallest = solver.eigenvalues()[0];
  const double largest = solver.eigenvalues()[5];
  return largest > 0.0 && std::isfinite(largest) && smallest > 1e-12 * largest;
}
}

std::array<double, 9> HouseholderQ(const std::array<double, 9>& m)
{
  // Eigen's unblocked QR: the reflection of column 0, applied to columns 1 and 2, then the
  // reflection of column 1's lower part (column 2's one-element part never reflects).
  std::array<double, 9> a = m;
  std::array<double, 2> essential0{};
  const double tau0 = MakeReflection<2>(a[0], { a[3], a[6] }, essential0);
  ReflectFromTheLeft<2>(a, 0, 1, tau0, essential0);
  std::array<double, 1> essential1{};
  const double tau1 = MakeReflection<1>(a[4], { a[7] }, essential1);
  // Q = H0 H1, made as Eigen's HouseholderSequence makes it: the identity, H1 on its lower
  // right corner, then H0 on the whole.
  std::array<double, 9> q{ 1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0 };
  ReflectFromTheLeft<1>(q, 1, 1, tau1, essential1);
  ReflectFromTheLeft<2>(q, 0, 0, tau0, essential0);
  return q;
}

bool ObbLongestAxis(const std::vector<Vector3>& relativePoints, std::size_t pointCap,
  unsigned int seed, Vector3& axis, BoxAxes* box)
{
  // CGAL's optimizer needs four distinct points that span a volume: on a line there is no box
  // axis to choose (the caller falls back to the line), and in a plane every in-plane
  // orientation gives a zero-volume box, so there the box is the plane's minimum rectangle.
  const std::vector<Vector3> distinct =
    AtUnitScale(DistinctPoints(relativePoints), Vector3{ 0.0, 0.0, 0.0 });
  std::array<Vector3, 3> axes{};
  std::array<double, 3> variances{};
  if (distinct.size() < 4 || !PrincipalAxes(distinct, axes, variances) ||
    !SpansDimensions(variances, 2))
  {
    return false;
  }
  if (!SpansDimensions(variances, 3))
  {
    // Flat: the plane's minimum rectangle, its normal the box's shortest axis.
    if (!MinRectangleAxis(distinct, axes[2], axis))
    {
      return false;
    }
    if (box)
    {
      const Vector3 u = Normalized(axis);
      *box = { u, Normalized(Cross(axes[2], u)), axes[2] };
    }
    return true;
  }
  std::vector<Epick::Point_3> points;
  for (const Vector3& q : HullCandidates(distinct))
  {
    points.emplace_back(q[0], q[1], q[2]);
  }
  try
  {
    // Convex hull first (the box of the hull is the box of the points), then at most
    // `pointCap` of its vertices, taken evenly in a sorted order so the choice is
    // deterministic: the optimizer's cost grows with the points it is handed.
    std::vector<Epick::Point_3> hull;
    CGAL::extreme_points_3(points, std::back_inserter(hull));
    std::sort(hull.begin(), hull.end());
    if (pointCap >= 4 && hull.size() > pointCap)
    {
      std::vector<Epick::Point_3> capped;
      capped.reserve(pointCap);
      for (std::size_t k = 0; k < pointCap; ++k)
      {
        capped.push_back(hull[k * hull.size() / pointCap]);
      }
      hull.swap(capped);
    }
    if (hull.size() < 4)
    {
      return false;
    }
    std::array<Epick::Point_3, 8> corners;
    CGAL::oriented_bounding_box(hull, corners,
      CGAL::parameters::use_convex_hull(false).random_seed(seed).geom_traits(ObbTraits()));
    // The box's longest axis is the principal axis of its eight corners, whatever order
    // CGAL lists them in.
    std::vector<Vector3> cornerPoints;
    cornerPoints.reserve(corners.size());
    for (const Epick::Point_3& c : corners)
    {
      cornerPoints.push_back({ c.x(), c.y(), c.z() });
    }
    axis = PrincipalAxis(cornerPoints);
    std::array<Vector3, 3> boxAxes{};
    std::array<double, 3> boxVariances{};
    if (box && PrincipalAxes(cornerPoints, boxAxes, boxVariances))
    {
      *box = boxAxes;
    }
  }
  catch (const std::exception&) // CGAL::Failure_exception, std::bad_alloc
  {
    return false;
  }
  return IsUsableAxis(axis);
}

std::vector<Vector3> HullVertices(const std::vector<Vector3>& allPoints)
{
  std::vector<Vector3> points = HullCandidates(allPoints);
  if (points.size() < 8)
  {
    return points;
  }
  std::vector<Epick::Point_3> input;
  input.reserve(points.size());
  for (const Vector3& q : points)
  {
    input.emplace_back(q[0], q[1], q[2]);
  }
  try
  {
    std::vector<Epick::Point_3> hull;
    CGAL::extreme_points_3(input, std::back_inserter(hull));
    if (hull.size() < 4)
    {
      return points;
    }
    std::vector<Vector3> vertices;
    vertices.reserve(hull.size());
    for (const Epick::Point_3& h : hull)
    {
      vertices.push_back({ h.x(), h.y(), h.z() });
    }
    return vertices;
  }
  catch (const std::exception&) // CGAL::Failure_exception, std::bad_alloc
  {
    return points;
  }
}

bool MinRectangleAxis(
  const std::vector<Vector3>& relativePoints, const Vector3& look, Vector3& axis)
{
  // An orthonormal basis (e1, e2) of the plane normal to V_look.
  const Vector3 seed = std::abs(look[0]) < 0.9 ? Vector3{ 1, 0, 0 } : Vector3{ 0, 1, 0 };
  const double s = seed[0] * look[0] + seed[1] * look[1] + seed[2] * look[2];
  Vector3 e1{ seed[0] - s * look[0], seed[1] - s * look[1], seed[2] - s * look[2] };
  const double l1 = std::sqrt(e1[0] * e1[0] + e1[1] * e1[1] + e1[2] * e1[2]);
  if (!(l1 > 0.0) || !std::isfinite(l1))
  {
    return false; // a zero or non-finite V_look
  }
  e1 = { e1[0] / l1, e1[1] / l1, e1[2] / l1 };
  const Vector3 e2{ look[1] * e1[2] - look[2] * e1[1], look[2] * e1[0] - look[0] * e1[2],
    look[0] * e1[1] - look[1] * e1[0] };
  std::vector<Vector3> inPlane;
  inPlane.reserve(relativePoints.size());
  for (const Vector3& q : relativePoints)
  {
    inPlane.push_back({ q[0] * e1[0] + q[1] * e1[1] + q[2] * e1[2],
      q[0] * e2[0] + q[1] * e2[1] + q[2] * e2[2], 0.0 });
  }
  // Three distinct points that span the plane; the hull and the rectangle use exact
  // predicates, so the hull handed to min_rectangle_2 is convex.
  const std::vector<Vector3> distinct =
    AtUnitScale(DistinctPoints(inPlane), Vector3{ 0.0, 0.0, 0.0 });
  std::array<Vector3, 3> axes{};
  std::array<double, 3> variances{};
  if (distinct.size() < 3 || !PrincipalAxes(distinct, axes, variances) ||
    !SpansDimensions(variances, 2))
  {
    return false;
  }
  std::vector<Epick::Point_2> projected;
  projected.reserve(distinct.size());
  for (const Vector3& q : distinct)
  {
    projected.emplace_back(q[0], q[1]);
  }
  try
  {
    std::vector<Epick::Point_2> hull;
    CGAL::convex_hull_2(projected.begin(), projected.end(), std::back_inserter(hull));
    if (hull.size() < 3)
    {
      return false;
    }
    std::vector<Epick::Point_2> rectangle;
    CGAL::min_rectangle_2(hull.begin(), hull.end(), std::back_inserter(rectangle));
    if (rectangle.size() != 4)
    {
      return false;
    }
    const Epick::Vector_2 a = rectangle[1] - rectangle[0];
    const Epick::Vector_2 b = rectangle[2] - rectangle[1];
    const Epick::Vector_2 longer = a.squared_length() >= b.squared_length() ? a : b;
    axis = { longer.x() * e1[0] + longer.y() * e2[0], longer.x() * e1[1] + longer.y() * e2[1],
      longer.x() * e1[2] + longer.y() * e2[2] };
  }
  catch (const std::exception&) // CGAL::Failure_exception, std::bad_alloc
  {
    return false;
  }
  return IsUsableAxis(axis);
}

bool MinimalCurvatureDirection(
  const std::vector<Vector3>& relativeNeighborhood, double isotropyTolerance, Vector3& direction)
{
  // A degree-2 jet needs (2+1)(2+2)/2 = 6 distinct points around a tangent plane, and a
  // fitting system CGAL's SVD can solve: Eigen's JacobiSVD crashes on the NaN that a
  // collapsed neighbourhood gives (a float32 mesh far from the origin).
  constexpr int degree = 2;
  std::vector<Vector3> distinct = DistinctPoints(relativeNeighborhood);
  if (distinct.size() < 6)
  {
    return false;
  }
  distinct = AtUnitScale(distinct, Vector3(distinct.front())); // the peak at the origin
  std::array<Vector3, 3> axes{};
  std::array<double, 3> variances{};
  if (distinct.size() < 6 || !PrincipalAxes(distinct, axes, variances) ||
    !SpansDimensions(variances, 2) || !(variances[2] <= 0.5 * variances[1]) ||
    !IsWellConditionedQuadraticFit(distinct, axes))
  {
    return false;
  }
  using Fitting = CGAL::Monge_via_jet_fitting<Cartesian>;
  std::vector<Cartesian::Point_3> points;
  points.reserve(distinct.size());
  for (const Vector3& q : distinct)
  {
    points.emplace_back(q[0], q[1], q[2]);
  }
  try
  {
    Fitting fitting;
    const Fitting::Monge_form monge = fitting(points.begin(), points.end(), degree, degree);
    const double k1 = monge.principal_curvatures(0);
    const double k2 = monge.principal_curvatures(1);
    // At an umbilic (a sphere) every direction is principal.
    if (!std::isfinite(k1) || !std::isfinite(k2) ||
      !(std::abs(k1 - k2) > isotropyTolerance * (std::abs(k1) + std::abs(k2))))
    {
      return false;
    }
    // k1 >= k2 is CGAL's convention; the highlight stretches along the least bending.
    const Cartesian::Vector_3 d2 = std::abs(k1) >= std::abs(k2)
      ? monge.minimal_principal_direction()
      : monge.maximal_principal_direction();
    direction = { d2.x(), d2.y(), d2.z() };
  }
  catch (const std::exception&) // CGAL::Failure_exception, std::bad_alloc
  {
    return false;
  }
  return IsUsableAxis(direction);
}

}
