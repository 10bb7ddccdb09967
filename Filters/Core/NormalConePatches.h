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
 *
 * Patches are themselves grouped (about 16 neighbouring patches a group, grown over patch
 * adjacency), each group bounded by a sphere around its patches' spheres and a cone around
 * their cones: a group whose bound stays below the threshold skips all its patches, so a
 * frame costs about (groups + patches of the lit groups) bounds instead of one per patch.
 */
#ifndef ToonHighlights_NormalConePatches_h
#define ToonHighlights_NormalConePatches_h

#include "Coordinates.h"
#include "HeldBytes.h"
#include "MeshGraph.h"
#include "ReflectionModel.h"

#include <cstdint>
#include <vector>

namespace toon
{

class NormalConePatches
{
public:
  NormalConePatches() = default;
  // It refers to its caller's points and normals (see Build): a copy would keep referring
  // to the original's.
  NormalConePatches(const NormalConePatches&) = delete;
  NormalConePatches& operator=(const NormalConePatches&) = delete;
  NormalConePatches(NormalConePatches&&) = default;
  NormalConePatches& operator=(NormalConePatches&&) = default;
  ~NormalConePatches() = default;

  /**
   * Grows patches of at most `patchSize` points breadth-first over `graph`, each seeded
   * next to the patches before it (the smallest unassigned point when there is none, as
   * for the first patch of each connected part), and bounds each one. Points with a non-finite
   * coordinate or a zero or non-finite normal are left out of the bounds (they are never specular).
   * `points` and `normals` (3 values a point) are kept by reference for the refits (a patch's
   * points lie close together in the mesh's own order on most meshes, so they are read
   * through its member ids rather than held again in patch order): the caller keeps them,
   * unchanged, while it uses the patches, or refits them. The search reads its own views
   * of the same arrays (VertexShading).
   */
  void Build(
    const MeshGraph& graph, Coordinates points, Coordinates normals, std::int32_t patchSize = 64);

  /**
   * The same mesh with its points or normals changed (a time step over the same graph):
   * the partition and the groups stay, every bound is made again, as Build on
   * the new values would make them, and these arrays are the ones kept. O(points).
   */
  void Refit(Coordinates points, Coordinates normals);

  /**
   * Refit in steps, for threads: PrepareRefit with the new arrays, then RefitPatches on
   * disjoint ranges covering [0, NumberOfPatches()), then RefitGroups on disjoint ranges
   * covering [0, NumberOfGroups()) (each range thread safe; the same result as Refit).
   */
  void PrepareRefit(Coordinates points, Coordinates normals);
  void RefitPatches(std::int32_t first, std::int32_t end);
  void RefitGroups(std::int32_t first, std::int32_t end);

  /// Bytes held.
  std::int64_t Bytes() const
  {
    return HeldBytes(this->Offsets, this->Members, this->Patch, this->Bounds, this->GroupOffsets,
      this->GroupPatches, this->GroupBounds);
  }

  std::int32_t NumberOfPatches() const
  {
    return static_cast<std::int32_t>(this->Offsets.size()) - 1;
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

  /// Groups of neighbouring patches; group g holds patches GroupBegin(g) .. GroupEnd(g).
  std::int32_t NumberOfGroups() const
  {
    return static_cast<std::int32_t>(this->GroupOffsets.size()) - 1;
  }
  const std::int32_t* GroupBegin(std::int32_t group) const
  {
    return this->GroupPatches.data() + this->GroupOffsets[group];
  }
  const std::int32_t* GroupEnd(std::int32_t group) const
  {
    return this->GroupPatches.data() + this->GroupOffsets[group + 1];
  }

  /// What the bound of a patch knows of its half vectors, for a per-vertex test.
  struct HalfVectorBound
  {
    bool Known = false;       ///< false: H is unbounded (the eye or light is too close)
    double Direction[3] = {}; ///< H at the patch's centre (unit, in the patch's own frame)
    double CosSpread = 1.0;   ///< cos and sin of the largest angle between it and H anywhere
    double SinSpread = 0.0;   ///< in the patch (below a right angle)
    double MaxLN = 1.0;       ///< the largest L.N in the patch
  };

  /**
   * The largest intensity Eq. (1) can reach in `patch` for `view`, in the frame of `view`.
   * `modelMatrix` (row-major 4x4, may be null) takes the patch into that frame; it must be a
   * similarity (rotation, uniform scale, translation), see IsSimilarity. With `halfVector`,
   * also what bounds H there (its direction taken back into the patch's frame).
   */
  double IntensityBound(std::int32_t patch, const Material& material, const ViewSetup& view,
    const double* modelMatrix, HalfVectorBound* halfVector = nullptr) const;
  /// The same bound over every patch of `group` (at least the largest of theirs).
  double GroupIntensityBound(std::int32_t group, const Material& material, const ViewSetup& view,
    const double* modelMatrix) const;

  /// True when the 3x3 part of a row-major 4x4 matrix is a rotation times a uniform scale.
  static bool IsSimilarity(const double* modelMatrix);

  /// A bounding sphere and a normal cone (HalfAngle < 0: nothing inside can be lit).
  struct Bound
  {
    double Center[3];
    double Radius;
    double Axis[3]; ///< unit; zero when the cone is the whole sphere of directions
    double HalfAngle;
    double CosHalfAngle = 1.0; ///< of HalfAngle, kept for the bound (which uses no trigonometry)
    double SinHalfAngle = 0.0;
  };

private:
  static double BoundIntensity(const Bound& bound, const Material& material, const ViewSetup& view,
    const double* modelMatrix, HalfVectorBound* halfVector);
  void BuildGroups(const MeshGraph& graph, std::int32_t groupSize);
  Bound FitPatch(std::int32_t patch) const;
  Bound FitGroup(std::int32_t group) const;

  std::vector<std::int64_t> Offsets;
  std::vector<VertexId> Members;
  Coordinates PointsIn;  ///< the caller's, see Build
  Coordinates NormalsIn; ///< the caller's, see Build
  std::vector<std::int32_t> Patch;
  std::vector<Bound> Bounds; ///< one per patch
  std::vector<std::int32_t> GroupOffsets;
  std::vector<std::int32_t> GroupPatches;
  std::vector<Bound> GroupBounds; ///< one per group
};

}

#endif
