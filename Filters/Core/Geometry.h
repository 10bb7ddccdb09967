// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file Geometry.h
 * @brief The small 3-vector helpers every part of the core uses, in one place: any type
 *        indexable by 0..2 (double[3], const double*, std::array<double, 3>).
 */
#ifndef ToonHighlights_Geometry_h
#define ToonHighlights_Geometry_h

#include <array>
#include <cmath>
#include <limits>

namespace toon
{

template <typename A, typename B>
inline double Dot(const A& a, const B& b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

template <typename A>
inline double Length(const A& a)
{
  return std::sqrt(Dot(a, a));
}

template <typename A>
inline bool IsFinite3(const A& a)
{
  return std::isfinite(a[0]) && std::isfinite(a[1]) && std::isfinite(a[2]);
}

/// std::isfinite as one comparison (NaN compares false): no branch, so that a loop that
/// combines several with `&` and selects its results vectorizes.
inline bool IsFiniteCompare(double v)
{
  return std::fabs(v) <= std::numeric_limits<double>::max();
}

/// Scales `v` to unit length in place; false (and `v` unchanged) when its length is zero
/// or not finite.
template <typename A>
inline bool Normalize3(A& v)
{
  const double length = Length(v);
  if (!(length > 0.0) || !std::isfinite(length))
  {
    return false;
  }
  for (int k = 0; k < 3; ++k)
  {
    v[k] /= length;
  }
  return true;
}

using Vec3 = std::array<double, 3>;

inline Vec3 Cross(const Vec3& a, const Vec3& b)
{
  return { a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0] };
}

inline Vec3 Scaled(const Vec3& a, double s)
{
  return { a[0] * s, a[1] * s, a[2] * s };
}

inline Vec3 Add(const Vec3& a, const Vec3& b)
{
  return { a[0] + b[0], a[1] + b[1], a[2] + b[2] };
}

inline Vec3 Sub(const Vec3& a, const Vec3& b)
{
  return { a[0] - b[0], a[1] - b[1], a[2] - b[2] };
}

/// `a` / |a| (not finite when `a` is zero).
inline Vec3 Normalized(const Vec3& a)
{
  return Scaled(a, 1.0 / Length(a));
}

/// `v` without its component along the unit vector `axis`.
inline Vec3 InPlane(const Vec3& v, const Vec3& axis)
{
  return Sub(v, Scaled(axis, Dot(v, axis)));
}

/// The inverse transpose of the 3x3 part of the row-major 4x4 `model`, row-major in
/// `normal`: what takes normals where `model` takes points. False when that part is
/// singular or not finite.
inline bool NormalMatrix(const double model[16], double normal[9])
{
  const double* m = model;
  // Cofactors of the 3x3 part: the inverse transpose is cofactor / determinant.
  const double c[9] = { m[5] * m[10] - m[6] * m[9], m[6] * m[8] - m[4] * m[10],
    m[4] * m[9] - m[5] * m[8], m[2] * m[9] - m[1] * m[10], m[0] * m[10] - m[2] * m[8],
    m[1] * m[8] - m[0] * m[9], m[1] * m[6] - m[2] * m[5], m[2] * m[4] - m[0] * m[6],
    m[0] * m[5] - m[1] * m[4] };
  const double determinant = m[0] * c[0] + m[1] * c[1] + m[2] * c[2];
  if (!(std::abs(determinant) > 0.0) || !std::isfinite(determinant))
  {
    return false;
  }
  for (int k = 0; k < 9; ++k)
  {
    normal[k] = c[k] / determinant;
  }
  return true;
}

}

#endif
