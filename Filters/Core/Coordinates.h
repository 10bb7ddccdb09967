// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file Coordinates.h
 * @brief Three values a point, interleaved, in float or in double: a view of a mesh's own
 *        points or normals, so that the core reads a float mesh without a double copy.
 */
#ifndef ToonHighlights_Coordinates_h
#define ToonHighlights_Coordinates_h

#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>

namespace toon
{

/**
 * A view of 3 values a point (x, y, z of point p at 3p, 3p + 1, 3p + 2) in float or in
 * double; the caller keeps the storage alive. Every value reads as the double it widens to,
 * exactly, so a float array and its double copy give the core the same results.
 *
 * Per point: Get(). In a loop over many points, Visit() runs the loop once on the typed
 * pointer (no choice per value, so that it vectorizes as on a plain array).
 */
class Coordinates
{
public:
  Coordinates() = default;
  // Implicit: a plain array is its own view (the core's callers and tests pass doubles).
  Coordinates(const double* values)
    : Doubles(values)
  {
  }
  Coordinates(const float* values)
    : Floats(values)
  {
  }

  /// Point `p`'s three values (NaN from an empty view: no point to shade).
  std::array<double, 3> Get(std::int64_t p) const
  {
    const auto i = 3 * static_cast<std::size_t>(p);
    if (this->Floats)
    {
      return { this->Floats[i], this->Floats[i + 1], this->Floats[i + 2] };
    }
    if (this->Doubles)
    {
      return { this->Doubles[i], this->Doubles[i + 1], this->Doubles[i + 2] };
    }
    const double none = std::numeric_limits<double>::quiet_NaN();
    return { none, none, none };
  }

  /// `visit(values)` with the typed pointer (const float* or const double*).
  template <typename Visitor>
  decltype(auto) Visit(Visitor&& visit) const
  {
    return this->Floats ? visit(this->Floats) : visit(this->Doubles);
  }

private:
  const double* Doubles = nullptr;
  const float* Floats = nullptr;
};

}

#endif
