// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file ReflectionModel.h
 * @brief Eq. (1) of the paper: Blinn-Phong intensity per vertex, and the three labels.
 *
 *   I = Ia*ka + Il*(kd*max(L.N, 0) + ks*max(N.H, 0)^n),  H = normalize(L + V)
 *
 * The specular term is zero wherever L.N <= 0, so a highlight never appears on the unlit
 * side, and wherever N.H <= 0 (also for n = 0, where 0^0 would otherwise read as 1).
 * Everything is in one common frame (world coordinates); vectors are unit length.
 */
#ifndef ToonHighlights_ReflectionModel_h
#define ToonHighlights_ReflectionModel_h

#include <cstdint>

namespace toon
{

/// Coefficients of Eq. (1).
struct Material
{
  double Ambient = 0.1;          ///< ka
  double Diffuse = 0.7;          ///< kd
  double Specular = 0.5;         ///< ks
  double SpecularPower = 40.0;   ///< n
  double AmbientIntensity = 1.0; ///< Ia
  double LightIntensity = 1.0;   ///< Il
};

/// Where the light and the eye are, in the same frame as the vertices.
struct ViewSetup
{
  /// Positional light: LightVector is its position. Directional: unit vector to the light.
  bool LightPositional = false;
  double LightVector[3] = { 0.0, 0.0, 1.0 };
  /// Perspective camera: EyeVector is its position. Parallel: unit vector to the camera.
  bool ViewParallel = false;
  double EyeVector[3] = { 0.0, 0.0, 1.0 };
};

/// Labels written to the `ToonLabel` array.
enum class ToonLabel : std::uint8_t
{
  Dark = 0,
  Bright = 1,
  Specular = 2
};

/**
 * x^n, the specular term's power. Integer exponents, the common case (VTK's property takes
 * any double, but materials are set as 10, 30, 100, ...), by repeated squaring: a handful of
 * multiplications instead of std::pow's exp and log, within a few ulps of it; other
 * exponents by std::pow. Eq. (1) and the exact search's bounds both use it.
 */
double SpecularPowerOf(double x, double n);

/**
 * Eq. (1) at point `p` with unit normal `n`. Returns 0 contributions for the direction
 * terms where L or V is undefined (the point coincides with a positional light or the eye).
 */
double EvaluateIntensity(
  const Material& material, const ViewSetup& view, const double p[3], const double n[3]);

/**
 * The label of an intensity: Specular at or above `specularThreshold`, Bright at or above
 * `brightThreshold`, Dark below (a value on a threshold takes the higher label).
 */
inline ToonLabel ClassifyIntensity(
  double intensity, double brightThreshold, double specularThreshold)
{
  if (intensity >= specularThreshold)
  {
    return ToonLabel::Specular;
  }
  return intensity >= brightThreshold ? ToonLabel::Bright : ToonLabel::Dark;
}

}

#endif
