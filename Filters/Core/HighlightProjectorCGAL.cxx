// SPDX-License-Identifier: BSD-3-Clause
// The three constructions of HighlightProjector.h that use CGAL, kept apart because CGAL's
// headers are heavy to compile.
#include "HighlightProjector.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Monge_via_jet_fitting.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/convex_hull_2.h>
#include <CGAL/convex_hull_3.h>
#include <CGAL/min_quadrilateral_2.h>
#include <CGAL/optimal_bounding_box.h>

#include <algorithm>
#include <array>
#include <cmath>

namespace toon
{
namespace
{
using Epick = CGAL::Exact_predicates_inexact_constructions_kernel;
using Cartesian = CGAL::Simple_cartesian<double>;

}

bool ObbLongestAxis(const std::vector<Vector3>& relativePoints, std::size_t pointCap,
  unsigned int seed, Vector3& axis)
{
  // CGAL's optimizer needs four points that span a volume: on a line there is no box
  // axis to choose (the caller falls back to the line), and in a plane every in-plane
  // orientation gives a zero-volume box, so there the box is the plane's minimum rectangle.
  std::array<Vector3, 3> axes{};
  std::array<double, 3> variances{};
  if (relativePoints.size() < 4 || !PrincipalAxes(relativePoints, axes, variances) ||
    !(variances[1] > 1e-18 * variances[0]))
  {
    return false;
  }
  if (!(variances[2] > 1e-18 * variances[0]))
  {
    return MinRectangleAxis(relativePoints, axes[2], axis);
  }
  std::vector<Epick::Point_3> points;
  points.reserve(relativePoints.size());
  for (const Vector3& q : relativePoints)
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
    CGAL::oriented_bounding_box(
      hull, corners, CGAL::parameters::use_convex_hull(false).random_seed(seed));
    // The box's longest axis is the principal axis of its eight corners, whatever order
    // CGAL lists them in.
    std::vector<Vector3> box;
    box.reserve(corners.size());
    for (const Epick::Point_3& c : corners)
    {
      box.push_back({ c.x(), c.y(), c.z() });
    }
    axis = PrincipalAxis(box);
  }
  catch (const CGAL::Failure_exception&)
  {
    return false;
  }
  return std::isfinite(axis[0]) && (axis[0] != 0.0 || axis[1] != 0.0 || axis[2] != 0.0);
}

bool MinRectangleAxis(
  const std::vector<Vector3>& relativePoints, const Vector3& look, Vector3& axis)
{
  if (relativePoints.size() < 3)
  {
    return false;
  }
  // An orthonormal basis (e1, e2) of the plane normal to V_look.
  const Vector3 seed = std::abs(look[0]) < 0.9 ? Vector3{ 1, 0, 0 } : Vector3{ 0, 1, 0 };
  const double s = seed[0] * look[0] + seed[1] * look[1] + seed[2] * look[2];
  Vector3 e1{ seed[0] - s * look[0], seed[1] - s * look[1], seed[2] - s * look[2] };
  const double l1 = std::sqrt(e1[0] * e1[0] + e1[1] * e1[1] + e1[2] * e1[2]);
  e1 = { e1[0] / l1, e1[1] / l1, e1[2] / l1 };
  const Vector3 e2{ look[1] * e1[2] - look[2] * e1[1], look[2] * e1[0] - look[0] * e1[2],
    look[0] * e1[1] - look[1] * e1[0] };
  std::vector<Cartesian::Point_2> projected;
  projected.reserve(relativePoints.size());
  for (const Vector3& q : relativePoints)
  {
    projected.emplace_back(
      q[0] * e1[0] + q[1] * e1[1] + q[2] * e1[2], q[0] * e2[0] + q[1] * e2[1] + q[2] * e2[2]);
  }
  try
  {
    std::vector<Cartesian::Point_2> hull;
    CGAL::convex_hull_2(projected.begin(), projected.end(), std::back_inserter(hull));
    if (hull.size() < 3)
    {
      return false;
    }
    std::vector<Cartesian::Point_2> rectangle;
    CGAL::min_rectangle_2(hull.begin(), hull.end(), std::back_inserter(rectangle));
    if (rectangle.size() != 4)
    {
      return false;
    }
    const Cartesian::Vector_2 a = rectangle[1] - rectangle[0];
    const Cartesian::Vector_2 b = rectangle[2] - rectangle[1];
    const Cartesian::Vector_2 longer = a.squared_length() >= b.squared_length() ? a : b;
    axis = { longer.x() * e1[0] + longer.y() * e2[0], longer.x() * e1[1] + longer.y() * e2[1],
      longer.x() * e1[2] + longer.y() * e2[2] };
  }
  catch (const CGAL::Failure_exception&)
  {
    return false;
  }
  return std::isfinite(axis[0]) && (axis[0] != 0.0 || axis[1] != 0.0 || axis[2] != 0.0);
}

bool MinimalCurvatureDirection(
  const std::vector<Vector3>& relativeNeighborhood, double isotropyTolerance, Vector3& direction)
{
  // A degree-2 jet needs (2+1)(2+2)/2 = 6 points.
  constexpr int degree = 2;
  if (relativeNeighborhood.size() < 6)
  {
    return false;
  }
  using Fitting = CGAL::Monge_via_jet_fitting<Cartesian>;
  std::vector<Cartesian::Point_3> points;
  points.reserve(relativeNeighborhood.size());
  for (const Vector3& q : relativeNeighborhood)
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
  catch (const CGAL::Failure_exception&)
  {
    return false;
  }
  return std::isfinite(direction[0]) && std::isfinite(direction[1]) && std::isfinite(direction[2]);
}

}
