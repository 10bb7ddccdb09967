// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file Geometry.h
 * @brief The small 3-vector helpers every part of the core uses, in one place: any type
 *        indexable by 0..2 (double[3], const double*, std::array<double, 3>).
 */
#ifndef ToonHighlights_Geometry_h
#define ToonHighlights_Geometry_h

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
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

/// One SSE register of float or double as a GCC vector (the attribute needs a concrete
/// type; wider vectors than the baseline target's registers are lowered through memory).
template <typename Real>
struct RegisterLanes;
template <>
struct RegisterLanes<float>
{
  using Type = float __attribute__((vector_size(16)));
};
template <>
struct RegisterLanes<double>
{
  using Type = double __attribute__((vector_size(16)));
};

/**
 * The bounds of the points [first, last) of `xyz` (x, y, z each, float or double) whose
 * three coordinates are all finite, into `low` and `high` (+inf and -inf when there is
 * none); returns how many such points there are. Exact, as minima and maxima are: the
 * values are taken as a flat array, four points' twelve coordinates at a time on GCC
 * vectors of one register (as plain loops GCC leaves the twelve minima scalar), and only
 * when a value is not finite (x - x is then NaN, else exactly 0) is the range taken again
 * point by point, which leaves out every coordinate of such a point.
 */
template <typename Real>
inline std::int64_t FiniteBounds(
  const Real* xyz, std::int64_t first, std::int64_t last, double low[3], double high[3])
{
  using Lane = typename RegisterLanes<Real>::Type;
  constexpr int Width = static_cast<int>(sizeof(Lane) / sizeof(Real)); // 4 or 2
  constexpr int Lanes = 12;                                            // lane i: axis i % 3
  constexpr int Vectors = Lanes / Width;
  constexpr Real Infinity = std::numeric_limits<Real>::infinity();
  Lane lowest[Vectors];
  Lane highest[Vectors];
  Lane odd[Vectors]; // sums of v - v: 0 while every value is finite
  for (int m = 0; m < Vectors; ++m)
  {
    lowest[m] = Lane{} + Infinity;
    highest[m] = Lane{} - Infinity;
    odd[m] = Lane{};
  }
  const Real* begin = xyz + 3 * first;
  const std::int64_t values = 3 * (last - first);
  std::int64_t j = 0;
  for (; j + Lanes <= values; j += Lanes) // j is a multiple of 3: lane i is axis i % 3
  {
    for (int m = 0; m < Vectors; ++m)
    {
      Lane v;
      std::memcpy(&v, begin + j + Width * m, sizeof(v));
      lowest[m] = v < lowest[m] ? v : lowest[m];
      highest[m] = v > highest[m] ? v : highest[m];
      odd[m] += v - v;
    }
  }
  Real lanesLow[Lanes];
  Real lanesHigh[Lanes];
  Real lanesOdd[Lanes];
  std::memcpy(lanesLow, lowest, sizeof(lanesLow));
  std::memcpy(lanesHigh, highest, sizeof(lanesHigh));
  std::memcpy(lanesOdd, odd, sizeof(lanesOdd));
  for (; j < values; ++j)
  {
    const Real v = begin[j];
    const auto i = static_cast<int>(j % 3);
    lanesLow[i] = v < lanesLow[i] ? v : lanesLow[i];
    lanesHigh[i] = v > lanesHigh[i] ? v : lanesHigh[i];
    lanesOdd[i] += v - v;
  }
  bool anyOdd = false;
  for (int i = 0; i < Lanes; ++i)
  {
    anyOdd = anyOdd || lanesOdd[i] != Real{ 0 };
  }
  for (int k = 0; k < 3; ++k)
  {
    low[k] = std::numeric_limits<double>::infinity();
    high[k] = -std::numeric_limits<double>::infinity();
  }
  if (!anyOdd)
  {
    for (int i = 0; i < Lanes; ++i)
    {
      low[i % 3] = std::min(low[i % 3], static_cast<double>(lanesLow[i]));
      high[i % 3] = std::max(high[i % 3], static_cast<double>(lanesHigh[i]));
    }
    return last - first;
  }
  std::int64_t finite = 0;
  for (std::int64_t p = first; p < last; ++p)
  {
    const Real* x = xyz + 3 * p;
    if (IsFinite3(x))
    {
      for (int k = 0; k < 3; ++k)
      {
        low[k] = std::min(low[k], static_cast<double>(x[k]));
        high[k] = std::max(high[k], static_cast<double>(x[k]));
      }
      ++finite;
    }
  }
  return finite;
}

}

#endif
