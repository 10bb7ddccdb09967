// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file FastShading.h
 * @brief The Exhaustive pass of Eq. (1) on every point, in float, structure of arrays,
 *        branch-free and vectorizable, with the labels of the double reference.
 *
 * The boundary rule: labels are always those of Eq. (1) in double (VertexShading). The
 * float pass also bounds its own error at each point (the coordinates' rounding relative to
 * the distances to the eye and the light, the half vector's length, the specular power's
 * amplification n * nh^(n-1)); a point within that bound of either threshold, a point
 * float cannot stand for (non-finite, beyond float's range, a zero normal, the eye or a
 * positional light on it) and every specular point are shaded again in double. So the
 * labels, the specular points' intensities and each cluster's peak are exactly the
 * reference's; the intensity of the other points is Eq. (1) to float precision: within
 * 3e-5 (ka + kd + ks) of the reference, a hundredth of an 8-bit colour step (a point whose
 * bound is larger, as a power of 1024 makes it near a highlight, is shaded in double too).
 */
#ifndef ToonHighlights_FastShading_h
#define ToonHighlights_FastShading_h

#include "HeldBytes.h"
#include "HighlightClusterSearch.h"
#include "ReflectionModel.h"

#include <cstdint>
#include <vector>

namespace toon
{

/// A mesh's points and unit normals as float, structure of arrays, relative to the centre
/// of the points' bounds (which keeps float's precision on meshes far from the origin).
class FloatShadingPoints
{
public:
  /// Converts `count` points and normals (3 doubles each, as VertexShading reads them).
  void Assign(Coordinates points, Coordinates normals, VertexId count);

  /**
   * Assign in steps, for threads: Prepare (the centre, the arrays sized; `run` may give
   * the bounds to threads), Convert on
   * disjoint ranges covering [0, count) (thread safe; returns the range's largest distance
   * from the centre), then SetRadius with the largest of those. The same result as Assign.
   */
  void Prepare(Coordinates points, VertexId count, const MeshGraph::RangeRunner& run = {});
  double Convert(Coordinates points, Coordinates normals, VertexId begin, VertexId end);
  void SetRadius(double radius) { this->Radius = radius; }

  VertexId Size() const { return static_cast<VertexId>(this->Usable.size()); }
  /// Bytes held (6 floats and a flag a point).
  std::int64_t Bytes() const
  {
    return HeldBytes(this->X, this->Y, this->Z, this->NX, this->NY, this->NZ, this->Usable);
  }

private:
  friend class FastShadingPass;
  double Center[3] = { 0.0, 0.0, 0.0 };
  double Radius = 0.0; ///< the largest distance of a usable point from Center
  std::vector<float> X, Y, Z, NX, NY, NZ;
  std::vector<std::uint8_t> Usable; ///< 0: only the double reference can shade this point
};

/**
 * Eq. (1) over a range of points in float (see the file comment). Valid for integer
 * specular powers 0..1024 without a model matrix (Applies()); thread safe for disjoint
 * ranges, as ShadeRange, whose output it reproduces up to the rule above.
 */
class FastShadingPass
{
public:
  FastShadingPass(const FloatShadingPoints& points, const VertexShading& reference,
    const Material& material, const ViewSetup& view, double brightThreshold,
    double specularThreshold);

  /// Whether the float pass can shade for this material (else use ShadeRange).
  static bool Applies(const Material& material, bool transformed);

  void Shade(VertexId begin, VertexId end, const PointFields& fields) const;

private:
  template <int Lanes>
  void ShadeBlock(VertexId first, const PointFields& fields) const;
  void ShadeExactly(VertexId p, const PointFields& fields) const;

  const FloatShadingPoints& Points;
  const VertexShading& Reference;
  double Bright;
  double Specular;
  bool InRange = false; ///< the scene's values fit float (else the reference shades)
  // Eq. (1)'s constants in float, the light and the eye relative to the points' centre.
  bool LightPositional;
  bool ViewPerspective;
  float Light[3];
  float Eye[3];
  float Ambient; ///< Ia ka
  float Diffuse; ///< Il kd
  float Shine;   ///< Il ks
  unsigned Power;
  // The error bound of each point: its light and eye directions' rounding (which grows
  // with the light's and the eye's distance from the points over their distance from it).
  float LightReach; ///< the light's distance from the centre plus the points' radius
  float EyeReach;
  float DiffuseError; ///< Il kd: how the light direction's error grows in the diffuse term
  float FloorError;   ///< rounding of the sums, relative to the largest intensity
  float Tolerance;    ///< the largest error a float intensity may carry (else: double)
};

}

#endif
