// SPDX-License-Identifier: BSD-3-Clause
// The float pass of Eq. (1) against the double reference (ShadeRange): the same labels on
// every point, thresholds placed exactly on points' intensities included, for every kind of
// light and view, powers 0..1024, far from the origin and with the eye close; the specular
// points' intensities exactly, the others' to float precision; a point's result the same in
// a block as alone.
#include "FastShading.h"
#include "HighlightClusterSearch.h"
#include "ReflectionModel.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <string>
#include <vector>

namespace
{
struct Fields
{
  explicit Fields(std::size_t n)
    : Intensity(n)
    , Label(n)
    , ClusterId(n)
  {
  }
  toon::PointFields View() { return { Intensity.data(), Label.data(), ClusterId.data() }; }
  std::vector<float> Intensity;
  std::vector<std::uint8_t> Label;
  std::vector<std::int32_t> ClusterId;
};

/// Points on a sphere of radius `radius` about `center`, with their outward normals and a
/// few hostile ones (non-finite, zero normal).
void MakeCloud(std::mt19937_64& random, const double center[3], double radius, int count,
  std::vector<double>& points, std::vector<double>& normals)
{
  std::normal_distribution<double> gauss;
  for (int p = 0; p < count; ++p)
  {
    double n[3] = { gauss(random), gauss(random), gauss(random) };
    const double length = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    for (int k = 0; k < 3; ++k)
    {
      n[k] /= length;
      points.push_back(center[k] + radius * n[k]);
      normals.push_back(n[k] * (p % 3 + 1)); // not unit: the shading normalizes
    }
  }
  // Point 5 without a normal, point 7 not finite, point 9 with an infinite normal.
  normals[15] = normals[16] = normals[17] = 0.0;
  points[21] = std::numeric_limits<double>::quiet_NaN();
  normals[28] = std::numeric_limits<double>::infinity();
}

struct Scenario
{
  std::string Name;
  double Center[3];
  double Radius;
  toon::ViewSetup View;
  double Power;
};

std::vector<Scenario> Scenarios()
{
  std::vector<Scenario> all;
  for (double power : { 0.0, 1.0, 15.0, 40.0, 1024.0 })
  {
    for (int kind = 0; kind < 4; ++kind)
    {
      Scenario s{ "power " + std::to_string(power) + " kind " + std::to_string(kind),
        { 0.0, 0.0, 0.0 }, 1.0, {}, power };
      s.View.LightPositional = (kind & 1) != 0;
      s.View.ViewParallel = (kind & 2) != 0;
      const double light[3] = { -0.4, 0.5, 0.77 };
      const double eye[3] = { 0.3, 0.2, 0.93 };
      for (int k = 0; k < 3; ++k)
      {
        s.View.LightVector[k] = s.View.LightPositional ? 4.0 * light[k] : light[k];
        s.View.EyeVector[k] = s.View.ViewParallel ? eye[k] : 5.0 * eye[k];
      }
      all.push_back(s);
    }
  }
  // Far from the origin (float32 meshes collapse there; the pass works relative to the
  // points' centre), and the eye almost on the surface.
  Scenario far{ "far from the origin", { 3e6, -2e6, 1e6 }, 1.0, {}, 40.0 };
  far.View.LightPositional = true;
  far.View.LightVector[0] = 3e6 - 2.0;
  far.View.LightVector[1] = -2e6 + 2.0;
  far.View.LightVector[2] = 1e6 + 3.0;
  far.View.EyeVector[0] = 3e6 + 1.0;
  far.View.EyeVector[1] = -2e6 + 0.5;
  far.View.EyeVector[2] = 1e6 + 4.0;
  all.push_back(far);
  Scenario close{ "eye on the surface", { 0.0, 0.0, 0.0 }, 1.0, {}, 40.0 };
  close.View.EyeVector[0] = 0.0;
  close.View.EyeVector[1] = 0.0;
  close.View.EyeVector[2] = 1.0000001;
  all.push_back(close);
  // Beyond float's range: the reference shades everything (and no conversion overflows).
  Scenario huge{ "a light at 1e300", { 0.0, 0.0, 0.0 }, 1.0, {}, 40.0 };
  huge.View.LightPositional = true;
  huge.View.LightVector[0] = 1e300;
  all.push_back(huge);
  return all;
}

/// Compares the pass with the reference on `points` for thresholds (bright, specular).
void ExpectLikeReference(const std::vector<double>& points, const std::vector<double>& normals,
  const toon::Material& material, const toon::ViewSetup& view, double bright, double specular,
  const std::string& label)
{
  const auto n = static_cast<toon::VertexId>(points.size() / 3);
  const toon::VertexShading reference(points.data(), normals.data(), material, view);
  Fields expected(points.size() / 3);
  toon::ShadeRange(reference, bright, specular, 0, n, expected.View());
  toon::FloatShadingPoints floats;
  floats.Assign(points.data(), normals.data(), n);
  const toon::FastShadingPass pass(floats, reference, material, view, bright, specular);
  Fields fast(points.size() / 3);
  pass.Shade(0, n, fast.View());
  Fields alone(points.size() / 3);
  for (toon::VertexId p = 0; p < n; ++p)
  {
    pass.Shade(p, p + 1, alone.View());
  }
  const double largest = material.Ambient + material.Diffuse + material.Specular;
  int labels = 0;
  int intensities = 0;
  int blocks = 0;
  for (toon::VertexId p = 0; p < n; ++p)
  {
    labels += fast.Label[p] != expected.Label[p] ? 1 : 0;
    const bool exact = expected.Label[p] == static_cast<std::uint8_t>(toon::ToonLabel::Specular);
    const double error = std::abs(double(fast.Intensity[p]) - double(expected.Intensity[p]));
    intensities += (exact ? error != 0.0 : !(error <= 3e-5 * largest)) ? 1 : 0;
    blocks += fast.Intensity[p] != alone.Intensity[p] || fast.Label[p] != alone.Label[p] ? 1 : 0;
    EXPECT_EQ(fast.ClusterId[p], -1);
  }
  EXPECT_EQ(labels, 0) << label << ": labels unlike the reference's";
  EXPECT_EQ(intensities, 0) << label << ": intensities unlike the reference's";
  EXPECT_EQ(blocks, 0) << label << ": a point's result differs in a block and alone";
}
}

TEST(FastShading, LabelsAreTheReferencesOnEveryScenario)
{
  std::mt19937_64 random(5);
  for (const Scenario& s : Scenarios())
  {
    toon::Material material;
    material.SpecularPower = s.Power;
    ASSERT_TRUE(toon::FastShadingPass::Applies(material, false));
    std::vector<double> points;
    std::vector<double> normals;
    MakeCloud(random, s.Center, s.Radius, 4000, points, normals);
    for (const double specular : { 0.75, 1.0, 1.2, 1e39 })
    {
      ExpectLikeReference(points, normals, material, s.View, 0.3, specular, s.Name);
    }
  }
}

TEST(FastShading, ThresholdsExactlyOnIntensities)
{
  // Each threshold set to the double intensity of a point, and one ulp either side: the
  // point on it must take the higher label, as in the reference, and those beside it theirs.
  std::mt19937_64 random(9);
  for (const Scenario& s : Scenarios())
  {
    toon::Material material;
    material.SpecularPower = s.Power;
    std::vector<double> points;
    std::vector<double> normals;
    MakeCloud(random, s.Center, s.Radius, 600, points, normals);
    const toon::VertexShading reference(points.data(), normals.data(), material, s.View);
    for (toon::VertexId p = 0; p < 600; p += 37)
    {
      double intensity = 0.0;
      if (!reference.Shade(p, intensity))
      {
        continue;
      }
      for (const double on :
        { intensity, std::nextafter(intensity, 0.0), std::nextafter(intensity, 10.0) })
      {
        ExpectLikeReference(points, normals, material, s.View, 0.3, on, s.Name + " on specular");
        ExpectLikeReference(points, normals, material, s.View, on, 5.0, s.Name + " on bright");
      }
    }
  }
}

TEST(FastShading, AppliesToIntegerPowersWithoutAModelMatrix)
{
  toon::Material material;
  material.SpecularPower = 40.0;
  EXPECT_TRUE(toon::FastShadingPass::Applies(material, false));
  EXPECT_FALSE(toon::FastShadingPass::Applies(material, true));
  material.SpecularPower = 40.5;
  EXPECT_FALSE(toon::FastShadingPass::Applies(material, false));
  material.SpecularPower = 2048.0;
  EXPECT_FALSE(toon::FastShadingPass::Applies(material, false));
}
