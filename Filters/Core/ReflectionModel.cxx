// SPDX-License-Identifier: BSD-3-Clause
#include "ReflectionModel.h"

#include "Geometry.h"

#include <cmath>

namespace toon
{
namespace
{
/// Unit vector to `target` (directional: already unit), false where it is undefined.
bool UnitVectorTo(bool positional, const double vector[3], const double p[3], double out[3])
{
  if (positional)
  {
    for (int k = 0; k < 3; ++k)
    {
      out[k] = vector[k] - p[k];
    }
  }
  else
  {
    for (int k = 0; k < 3; ++k)
    {
      out[k] = vector[k];
    }
  }
  const double length = std::sqrt(Dot(out, out));
  if (!(length > 0.0) || !std::isfinite(length))
  {
    return false;
  }
  for (int k = 0; k < 3; ++k)
  {
    out[k] /= length;
  }
  return true;
}

}

double SpecularPowerOf(double x, double n)
{
  if (n >= 1.0 && n <= 1024.0 && n == std::trunc(n))
  {
    auto e = static_cast<unsigned>(n);
    double result = 1.0;
    double square = x;
    while (e != 0)
    {
      if ((e & 1U) != 0)
      {
        result *= square;
      }
      square *= square;
      e >>= 1U;
    }
    return result;
  }
  return std::pow(x, n);
}

double EvaluateIntensity(
  const Material& material, const ViewSetup& view, const double p[3], const double n[3])
{
  double intensity = material.AmbientIntensity * material.Ambient;
  double l[3];
  if (!UnitVectorTo(view.LightPositional, view.LightVector, p, l))
  {
    return intensity;
  }
  const double ln = Dot(l, n);
  if (ln <= 0.0)
  {
    return intensity;
  }
  double lit = material.Diffuse * ln;
  double v[3];
  if (UnitVectorTo(!view.ViewParallel, view.EyeVector, p, v))
  {
    double h[3] = { l[0] + v[0], l[1] + v[1], l[2] + v[2] };
    const double hLength = std::sqrt(Dot(h, h));
    // L = -V leaves H undefined; that point faces away from the eye or the light anyway.
    if (hLength > 0.0)
    {
      const double nh = Dot(n, h) / hLength;
      if (nh > 0.0)
      {
        lit += material.Specular * SpecularPowerOf(nh, material.SpecularPower);
      }
    }
  }
  return intensity + material.LightIntensity * lit;
}

}
