// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file NormalConePatches.h
 * @brief The mesh split once into small connected patches, each bounded by a sphere (its
 *        points) and a normal cone (its normals), to bound Eq. (1) over a whole patch.
 *
 * The exact search shades only the patches whose bound reaches the specular threshold: every
 * specular vertex is found (recall 1, the Exhaustive partition) while most of the mesh is
 * never shaded. The bound is conservative:
 *
 *   I <= Ia ka + Il (kd cos(max(0, angle(a, L0) - beta - dL))
 *                  + ks cos(max(0, angle(a, H0) - beta - dH))^n)
 *
 * with a the cone's axis, beta its half-angle, L0 and H0 the light and half vectors seen from
 * the patch's centre, dL (and dV for the eye) the largest angle by which they turn over the
 * bounding sphere (asin(r / distance); pi when the light or the eye is inside it), and
 * dH <= asin((dL' + dV') / |L0 + V0|) with dL' = 2 sin(dL / 2) the chord (pi when that is not
 * below |L0 + V0|).
 */
#ifndef ToonHighlights_NormalConePatches_h
#define ToonHighlights_NormalConePatches_h

#include "MeshGraph.h"
#include "ReflectionModel.h"

#include <cstdint>
#include <vector>

namespace toon
{

class NormalConePatches
{
public:
  /**
   * Grows patches of at most `patchSize` points breadth-first over `graph`, each seeded at
   * the smallest unassigned point, and bounds each one. Points with a non-finite coordinate
   * or a zero or non-finite normal are left out of the bounds (they are never specular).
   */
  void Build(const MeshGraph& graph, const double* points, const double* normals,
    std::int32_t patchSize = 64);

  std::int32_t NumberOfPatches() const
  {
    return static_cast<std::int32_t>(this->Centers.size() / 3);
  }
  const VertexId* PatchBegin(std::int32_t patch) const
  {
    return this->Members.data() + this->Offsets[patch];
  }
  const VertexId* PatchEnd(std::int32_t patch) const
  {
    return this->Members.data() + this->Offsets[patch + 1];
  }
  std::int32_t PatchOf(VertexId p) const { return this->Patch[p]; }

  /**
   * The largest intensity Eq. (1) can reach in `patch` for `view`, in the frame of `view`.
   * `modelMatrix` (row-major 4x4, may be null) takes the patch into that frame; it must be a
   * similarity (rotation, uniform scale, translation), see IsSimilarity.
   */
  double IntensityBound(std::int32_t patch, const Material& material, const ViewSetup& view,
    const double* modelMatrix) const;

  /// True when the 3x3 part of a row-major 4x4 matrix is a rotation times a uniform scale.
  static bool IsSimilarity(const double* modelMatrix);

private:
  std::vector<std::int64_t> Offsets;
  std::vector<VertexId> Members;
  std::vector<std::int32_t> Patch;
  std::vector<double> Centers; ///< 3 per patch
  std::vector<double> Radii;   ///< 1 per patch
  std::vector<double> Axes;    ///< 3 per patch (unit; zero when the patch has no valid normal)
  std::vector<double> HalfAngles;
};

}

#endif
