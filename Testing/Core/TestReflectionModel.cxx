// SPDX-License-Identifier: BSD-3-Clause
// Eq. (1) against values computed by hand (the arithmetic is in the comments).
#include "Geometry.h"
#include "ReflectionModel.h"

#include <gtest/gtest.h>

#include <cmath>

namespace
{
toon::ViewSetup DirectionalView(const double light[3], const double eye[3])
{
  toon::ViewSetup view;
  view.LightPositional = false;
  view.ViewParallel = true;
  for (int k = 0; k < 3; ++k)
  {
    view.LightVector[k] = light[k];
    view.EyeVector[k] = eye[k];
  }
  return view;
}

const double Z[3] = { 0.0, 0.0, 1.0 };
const double Origin[3] = { 0.0, 0.0, 0.0 };
}

TEST(ReflectionModel, HeadOnIsAmbientPlusDiffusePlusSpecular)
{
  // ka Ia + Il (kd + ks) = 0.1 + 0.7 + 0.5
  const toon::Material material;
  EXPECT_DOUBLE_EQ(toon::EvaluateIntensity(material, DirectionalView(Z, Z), Origin, Z), 1.3);
}

TEST(ReflectionModel, DirectionalLightAtSixtyDegrees)
{
  // N at 60 degrees from L = V = z: L.N = 0.5, H = z, N.H = 0.5, n = 2:
  // 0.1 + 0.7 * 0.5 + 0.5 * 0.25 = 0.575
  toon::Material material;
  material.SpecularPower = 2.0;
  const double n[3] = { std::sqrt(3.0) / 2.0, 0.0, 0.5 };
  EXPECT_NEAR(toon::EvaluateIntensity(material, DirectionalView(Z, Z), Origin, n), 0.575, 1e-12);
}

TEST(ReflectionModel, PositionalLightAndEye)
{
  // p = (1,0,0), N = x; light at (2,0,1): L = (1,0,1)/sqrt2, L.N = 1/sqrt2;
  // eye at (2,0,-1): V = (1,0,-1)/sqrt2, H = x, N.H = 1:
  // 0.1 + 0.7/sqrt2 + 0.5 = 1.0949747468...
  toon::ViewSetup view;
  view.LightPositional = true;
  view.ViewParallel = false;
  const double light[3] = { 2.0, 0.0, 1.0 };
  const double eye[3] = { 2.0, 0.0, -1.0 };
  for (int k = 0; k < 3; ++k)
  {
    view.LightVector[k] = light[k];
    view.EyeVector[k] = eye[k];
  }
  const double p[3] = { 1.0, 0.0, 0.0 };
  const double n[3] = { 1.0, 0.0, 0.0 };
  EXPECT_NEAR(toon::EvaluateIntensity(toon::Material(), view, p, n), 1.0949747468305833, 1e-12);
}

TEST(ReflectionModel, NegativeNDotHHasNoSpecular)
{
  // L = z, N 80 degrees off z towards +x: L.N = cos 80 = 0.17364817766693;
  // V = -x: H = (-1,0,1)/sqrt2, N.H = (cos80 - sin80)/sqrt2 < 0: no specular.
  // 0.1 + 0.7 * 0.17364817766693 = 0.22155372436685
  const double angle = 80.0 * M_PI / 180.0;
  const double n[3] = { std::sin(angle), 0.0, std::cos(angle) };
  const double minusX[3] = { -1.0, 0.0, 0.0 };
  EXPECT_NEAR(toon::EvaluateIntensity(toon::Material(), DirectionalView(Z, minusX), Origin, n),
    0.22155372436685, 1e-12);
}

TEST(ReflectionModel, UnlitSideHasNoHighlight)
{
  // L slightly below the tangent plane, V = N: N.H > 0 but L.N < 0, so only ambient.
  const double light[3] = { 0.99503719020999, 0.0, -0.099503719020999 };
  EXPECT_DOUBLE_EQ(
    toon::EvaluateIntensity(toon::Material(), DirectionalView(light, Z), Origin, Z), 0.1);
}

TEST(ReflectionModel, ShininessZeroGivesFullSpecularWhereLit)
{
  // n = 0: (N.H)^0 = 1 where N.H > 0. N at 60 degrees: 0.1 + 0.35 + 0.5 = 0.95
  toon::Material material;
  material.SpecularPower = 0.0;
  const double n[3] = { std::sqrt(3.0) / 2.0, 0.0, 0.5 };
  EXPECT_NEAR(toon::EvaluateIntensity(material, DirectionalView(Z, Z), Origin, n), 0.95, 1e-12);
}

TEST(ReflectionModel, LargeShininess)
{
  // n = 1e4 and N.H = 0.9999 (L = V = z, N.z = 0.9999):
  // 0.9999^10000 = exp(10000 ln 0.9999) = exp(-1.000050003) = 0.367861046...
  // I = 0.1 + 0.69993 + 0.183930523 = 0.983860523...
  toon::Material material;
  material.SpecularPower = 1e4;
  const double n[3] = { std::sqrt(1.0 - 0.9999 * 0.9999), 0.0, 0.9999 };
  EXPECT_NEAR(
    toon::EvaluateIntensity(material, DirectionalView(Z, Z), Origin, n), 0.983860523, 1e-8);
  // Far from the peak the power underflows to exactly zero, not to NaN.
  const double wide[3] = { 0.6, 0.0, 0.8 };
  EXPECT_DOUBLE_EQ(
    toon::EvaluateIntensity(material, DirectionalView(Z, Z), Origin, wide), 0.1 + 0.7 * 0.8);
}

TEST(ReflectionModel, IntegerAndFractionalShininessAgreeWithExpLog)
{
  // The specular term is (N.H)^n = exp(n ln(N.H)) whatever path computes it: integer n by
  // repeated squaring, other n by std::pow. N.H = 0.95 (L = V = z, N.z = 0.95).
  const double nh = 0.95;
  const double n[3] = { std::sqrt(1.0 - nh * nh), 0.0, nh };
  for (double power :
    { 1.0, 2.0, 3.0, 7.0, 30.0, 31.0, 64.0, 100.0, 1023.0, 1024.0, 1025.0, 2.5, 30.5, 1e4 + 0.25 })
  {
    toon::Material material;
    material.SpecularPower = power;
    const double expected = 0.1 + 0.7 * nh + 0.5 * std::exp(power * std::log(nh));
    EXPECT_NEAR(toon::EvaluateIntensity(material, DirectionalView(Z, Z), Origin, n), expected,
      1e-13 * expected)
      << "n = " << power;
  }
}

TEST(ReflectionModel, LightAtThePointGivesAmbientOnly)
{
  toon::ViewSetup view = DirectionalView(Z, Z);
  view.LightPositional = true;
  view.LightVector[0] = view.LightVector[1] = view.LightVector[2] = 0.0;
  EXPECT_DOUBLE_EQ(toon::EvaluateIntensity(toon::Material(), view, Origin, Z), 0.1);
}

TEST(ReflectionModel, IntensitiesScaleWithIaAndIl)
{
  // Ia = 2, Il = 0.5 head on: 2 * 0.1 + 0.5 * (0.7 + 0.5) = 0.8
  toon::Material material;
  material.AmbientIntensity = 2.0;
  material.LightIntensity = 0.5;
  EXPECT_DOUBLE_EQ(toon::EvaluateIntensity(material, DirectionalView(Z, Z), Origin, Z), 0.8);
}

TEST(ReflectionModel, LabelsAtThresholdBoundaries)
{
  using toon::ToonLabel;
  EXPECT_EQ(toon::ClassifyIntensity(0.5, 0.5, 1.0), ToonLabel::Bright);
  EXPECT_EQ(toon::ClassifyIntensity(std::nextafter(0.5, 0.0), 0.5, 1.0), ToonLabel::Dark);
  EXPECT_EQ(toon::ClassifyIntensity(1.0, 0.5, 1.0), ToonLabel::Specular);
  EXPECT_EQ(toon::ClassifyIntensity(std::nextafter(1.0, 0.0), 0.5, 1.0), ToonLabel::Bright);
  EXPECT_EQ(toon::ClassifyIntensity(-1.0, 0.5, 1.0), ToonLabel::Dark);
}

// The normal matrix by hand: the inverse transpose of a scale and of a shear; none for a
// singular or a non-finite matrix.
TEST(ReflectionModel, NormalMatrixIsTheInverseTransposeByHand)
{
  const double scale[16] = { 2, 0, 0, 5, 0, 4, 0, 6, 0, 0, 0.5, 7, 0, 0, 0, 1 };
  double normal[9];
  ASSERT_TRUE(toon::NormalMatrix(scale, normal));
  const double scaleExpected[9] = { 0.5, 0, 0, 0, 0.25, 0, 0, 0, 2 };
  for (int k = 0; k < 9; ++k)
  {
    EXPECT_DOUBLE_EQ(normal[k], scaleExpected[k]) << k;
  }
  // x += y: the inverse is x -= y, its transpose moves y by -x.
  const double shear[16] = { 1, 1, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1 };
  ASSERT_TRUE(toon::NormalMatrix(shear, normal));
  const double shearExpected[9] = { 1, 0, 0, -1, 1, 0, 0, 0, 1 };
  for (int k = 0; k < 9; ++k)
  {
    EXPECT_DOUBLE_EQ(normal[k], shearExpected[k]) << k;
  }
  const double flat[16] = { 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1 };
  EXPECT_FALSE(toon::NormalMatrix(flat, normal));
  const double broken[16] = { NAN, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1 };
  EXPECT_FALSE(toon::NormalMatrix(broken, normal));
}
