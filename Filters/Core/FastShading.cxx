// SPDX-License-Identifier: BSD-3-Clause
#include "FastShading.h"

#include "Geometry.h"
#include "HugePages.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <limits>

// Built with -fno-math-errno (sqrtf vectorizes) and -ffp-contract=off (a lane computes the
// same operations whatever the block's width): see Filters/Core/CMakeLists.txt.

namespace toon
{
namespace
{
constexpr float Unit = 5.9604645e-08F; ///< float's unit roundoff, 2^-24
constexpr int Block = 16;
constexpr std::ptrdiff_t Width = 8; ///< floats in a GCC vector of RaiseLanes (one AVX2 register)
constexpr auto DarkLabel = static_cast<std::uint8_t>(ToonLabel::Dark);
constexpr auto BrightLabel = static_cast<std::uint8_t>(ToonLabel::Bright);

/**
 * The unit vector from (x, y, z) towards `target` (`fromPoint` 1: a position; 0: `target`
 * is the direction itself) into `unit`; returns how far its direction may be off by
 * rounding, which grows with `reach` (the target's distance from the centre plus the
 * points' radius) over the distance.
 */
inline float UnitToward(
  const float target[3], float fromPoint, float reach, float x, float y, float z, float unit[3])
{
  unit[0] = target[0] - fromPoint * x;
  unit[1] = target[1] - fromPoint * y;
  unit[2] = target[2] - fromPoint * z;
  const float inverse = 1.0F / std::sqrt(unit[0] * unit[0] + unit[1] * unit[1] + unit[2] * unit[2]);
  unit[0] *= inverse;
  unit[1] *= inverse;
  unit[2] *= inverse;
  return 6.0F * Unit + 2.0F * Unit * reach * inverse;
}

/**
 * power = max(nh, 0)^e and high = (max(nh, 0) + spread)^e by repeated squaring, the bits of
 * `e` the same for every lane, on GCC vectors of Width lanes (each lane does the same IEEE
 * operations as one lane alone): as plain loops GCC unrolls the lanes of a block completely
 * and leaves the chain of squarings scalar, each lane spilled to the stack (and a vector of
 * a whole block is lowered through memory).
 */
template <int Lanes>
inline __attribute__((always_inline)) void RaiseLanes(
  unsigned e, const float* nh, const float* spread, float* power, float* high)
{
  if constexpr (Lanes % Width == 0)
  {
    using Lane = float __attribute__((vector_size(Width * sizeof(float))));
    constexpr int Count = Lanes / Width;
    const Lane zero = {};
    Lane square[Count];
    Lane highSquare[Count];
    Lane p[Count];
    Lane h[Count];
    for (int k = 0; k < Count; ++k)
    {
      Lane base;
      Lane slack;
      std::memcpy(&base, nh + Width * k, sizeof(base));
      std::memcpy(&slack, spread + Width * k, sizeof(slack));
      square[k] = base > zero ? base : zero;
      highSquare[k] = square[k] + slack;
      p[k] = zero + 1.0F;
      h[k] = p[k];
    }
    for (; e != 0; e >>= 1U)
    {
      for (int k = 0; k < Count; ++k)
      {
        if ((e & 1U) != 0)
        {
          p[k] *= square[k];
          h[k] *= highSquare[k];
        }
        square[k] *= square[k];
        highSquare[k] *= highSquare[k];
      }
    }
    for (int k = 0; k < Count; ++k)
    {
      std::memcpy(power + Width * k, &p[k], sizeof(p[k]));
      std::memcpy(high + Width * k, &h[k], sizeof(h[k]));
    }
  }
  else
  {
    for (int i = 0; i < Lanes; ++i)
    {
      float square = nh[i] > 0.0F ? nh[i] : 0.0F;
      float highSquare = square + spread[i];
      power[i] = 1.0F;
      high[i] = 1.0F;
      for (unsigned bits = e; bits != 0; bits >>= 1U)
      {
        if ((bits & 1U) != 0)
        {
          power[i] *= square;
          high[i] *= highSquare;
        }
        square *= square;
        highSquare *= highSquare;
      }
    }
  }
}
}

void FloatShadingPoints::Assign(Coordinates points, Coordinates normals, VertexId count)
{
  this->Prepare(points, count);
  this->Radius = this->Convert(points, normals, 0, count);
}

void FloatShadingPoints::Prepare(
  Coordinates points, VertexId count, const MeshGraph::RangeRunner& run)
{
  const auto n = static_cast<std::size_t>(count);
  constexpr double Infinity = std::numeric_limits<double>::infinity();
  // The bounds of fixed chunks (on `run`'s threads), then of all: minima and maxima are
  // exact, so the centre is the same however split.
  constexpr std::size_t Chunk = 65536;
  const std::size_t chunks = std::max<std::size_t>(1, (n + Chunk - 1) / Chunk);
  std::vector<std::array<double, 6>> bounds(
    chunks, { Infinity, Infinity, Infinity, -Infinity, -Infinity, -Infinity });
  const auto bound = [&](std::int64_t firstChunk, std::int64_t endChunk)
  {
    points.Visit(
      [&](const auto* values)
      {
        for (auto chunk = static_cast<std::size_t>(firstChunk);
             chunk < static_cast<std::size_t>(endChunk); ++chunk)
        {
          std::array<double, 6>& b = bounds[chunk];
          FiniteBounds(values, static_cast<std::int64_t>(chunk * Chunk),
            static_cast<std::int64_t>(std::min(n, (chunk + 1) * Chunk)), b.data(), b.data() + 3);
        }
      });
  };
  if (run && chunks > 1)
  {
    run(static_cast<std::int64_t>(chunks), bound);
  }
  else
  {
    bound(0, static_cast<std::int64_t>(chunks));
  }
  double low[3] = { Infinity, Infinity, Infinity };
  double high[3] = { -Infinity, -Infinity, -Infinity };
  for (const std::array<double, 6>& b : bounds)
  {
    for (int k = 0; k < 3; ++k)
    {
      low[k] = std::min(low[k], b[k]);
      high[k] = std::max(high[k], b[3 + k]);
    }
  }
  for (int k = 0; k < 3; ++k)
  {
    this->Center[k] = low[k] <= high[k] ? 0.5 * low[k] + 0.5 * high[k] : 0.0;
  }
  // Convert writes every element: no need to clear them first.
  for (std::vector<float>* v : { &this->X, &this->Y, &this->Z, &this->NX, &this->NY, &this->NZ })
  {
    ReserveHuge(*v, n);
    v->resize(n);
  }
  ReserveHuge(this->Usable, n);
  this->Usable.resize(n);
  this->Radius = 0.0;
}

namespace
{
constexpr std::size_t ConvertChunk = 256;

/**
 * FloatShadingPoints::Convert on `count` <= ConvertChunk points copied apart (`in`: x, y, z,
 * nx, ny, nz, ConvertChunk doubles each): branch-free (the conditions combined with `&`,
 * the results selected) and on restricted arrays, so that the loop is vectorized. `counted`
 * gets each point's squared distance from `center` (0 when unusable).
 */
inline void ConvertPoints(const double (*__restrict in)[ConvertChunk], const double center[3],
  std::size_t count, float* __restrict x, float* __restrict y, float* __restrict z,
  float* __restrict nx, float* __restrict ny, float* __restrict nz,
  std::uint8_t* __restrict usableOut, double* __restrict counted)
{
  constexpr double Largest = 1e30; // well inside float's range, squares included
  const double cx = center[0];
  const double cy = center[1];
  const double cz = center[2];
  for (std::size_t i = 0; i < count; ++i)
  {
    const double d0 = in[0][i] - cx;
    const double d1 = in[1][i] - cy;
    const double d2 = in[2][i] - cz;
    const double m0 = in[3][i];
    const double m1 = in[4][i];
    const double m2 = in[5][i];
    const double length = std::sqrt(m0 * m0 + m1 * m1 + m2 * m2);
    const double squared = d0 * d0 + d1 * d1 + d2 * d2; // the largest's root at the end
    // Unusable points keep zeros: the reference decides them (Dark, 0).
    const bool usable = IsFiniteCompare(in[0][i]) & IsFiniteCompare(in[1][i]) &
      IsFiniteCompare(in[2][i]) & IsFiniteCompare(m0) & IsFiniteCompare(m1) & IsFiniteCompare(m2) &
      (length > 0.0) & IsFiniteCompare(length) & (squared < Largest * Largest);
    x[i] = usable ? static_cast<float>(d0) : 0.0F;
    y[i] = usable ? static_cast<float>(d1) : 0.0F;
    z[i] = usable ? static_cast<float>(d2) : 0.0F;
    const double inverse = 1.0 / length; // one division, three products
    nx[i] = usable ? static_cast<float>(m0 * inverse) : 0.0F;
    ny[i] = usable ? static_cast<float>(m1 * inverse) : 0.0F;
    nz[i] = usable ? static_cast<float>(m2 * inverse) : 0.0F;
    usableOut[i] = usable ? 1 : 0;
    counted[i] = usable ? squared : 0.0;
  }
}
}

// Compiled for AVX2 and the baseline as FastShadingPass::Shade is: the same IEEE operations
// in the same order either way.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && defined(__linux__)
__attribute__((target_clones("avx2", "default")))
#endif
double
FloatShadingPoints::Convert(Coordinates points, Coordinates normals, VertexId begin, VertexId end)
{
  // In chunks: the interleaved coordinates copied apart first.
  double in[6][ConvertChunk];
  double counted[ConvertChunk];
  double radius = 0.0;
  for (auto first = static_cast<std::size_t>(begin); first < static_cast<std::size_t>(end);
       first += ConvertChunk)
  {
    const std::size_t count = std::min(ConvertChunk, static_cast<std::size_t>(end) - first);
    // Rows 0-2 the points, 3-5 the normals.
    const auto copyApart = [&](const Coordinates& values, int row)
    {
      values.Visit(
        [&](const auto* typed)
        {
          for (std::size_t i = 0; i < count; ++i)
          {
            for (int k = 0; k < 3; ++k)
            {
              in[row + k][i] = typed[3 * (first + i) + k];
            }
          }
        });
    };
    copyApart(points, 0);
    copyApart(normals, 3);
    ConvertPoints(in, this->Center, count, this->X.data() + first, this->Y.data() + first,
      this->Z.data() + first, this->NX.data() + first, this->NY.data() + first,
      this->NZ.data() + first, this->Usable.data() + first, counted);
    // The largest squared distance (in four lanes: a maximum does not vectorize without fast
    // math).
    double lanes[4] = { radius, radius, radius, radius };
    for (std::size_t i = 0; i < count; ++i)
    {
      lanes[i % 4] = std::max(lanes[i % 4], counted[i]);
    }
    radius = std::max({ lanes[0], lanes[1], lanes[2], lanes[3] });
  }
  return std::sqrt(radius); // the root of the largest is the largest root (monotonic)
}

bool FastShadingPass::Applies(const Material& material, bool transformed)
{
  const double n = material.SpecularPower;
  return !transformed && n >= 0.0 && n <= 1024.0 && n == std::trunc(n);
}

FastShadingPass::FastShadingPass(const FloatShadingPoints& points, const VertexShading& reference,
  const Material& material, const ViewSetup& view, double brightThreshold, double specularThreshold)
  : Points(points)
  , Reference(reference)
  , Bright(brightThreshold)
  , Specular(specularThreshold)
  , LightPositional(view.LightPositional)
  , ViewPerspective(!view.ViewParallel)
{
  double light[3];
  double eye[3];
  for (int k = 0; k < 3; ++k)
  {
    light[k] = this->LightPositional ? view.LightVector[k] - points.Center[k] : view.LightVector[k];
    eye[k] = this->ViewPerspective ? view.EyeVector[k] - points.Center[k] : view.EyeVector[k];
  }
  // Everything in float's range (with room for squares), or the reference shades it all: a
  // light or an eye at 1e300, a light of intensity 1e40 or a threshold of 1e39 would
  // overflow the conversions.
  constexpr double Largest = 1e15;
  const double values[] = { Length(light), Length(eye), points.Radius,
    material.AmbientIntensity * material.Ambient, material.LightIntensity * material.Diffuse,
    material.LightIntensity * material.Specular, brightThreshold, specularThreshold };
  this->InRange = true;
  for (const double value : values)
  {
    this->InRange = this->InRange && std::abs(value) < Largest;
  }
  if (!this->InRange)
  {
    return;
  }
  // Directions as the reference takes them: unit vectors.
  const double lightLength = Length(light);
  const double eyeLength = Length(eye);
  for (int k = 0; k < 3; ++k)
  {
    this->Light[k] = static_cast<float>(
      this->LightPositional || !(lightLength > 0.0) ? light[k] : light[k] / lightLength);
    this->Eye[k] =
      static_cast<float>(this->ViewPerspective || !(eyeLength > 0.0) ? eye[k] : eye[k] / eyeLength);
  }
  this->Ambient = static_cast<float>(material.AmbientIntensity * material.Ambient);
  this->Diffuse = static_cast<float>(material.LightIntensity * material.Diffuse);
  this->Shine = static_cast<float>(material.LightIntensity * material.Specular);
  this->Power = static_cast<unsigned>(material.SpecularPower);
  this->LightReach = static_cast<float>(this->LightPositional ? lightLength + points.Radius : 0.0);
  this->EyeReach = static_cast<float>(this->ViewPerspective ? eyeLength + points.Radius : 0.0);
  this->DiffuseError = std::abs(this->Diffuse);
  const double largest = std::abs(this->Ambient) + std::abs(this->Diffuse) + std::abs(this->Shine);
  // Not much tighter: at 4e-6 the bound near a highlight (which the power amplifies) sent
  // ~7% of the points of a lit sphere to the double reference, 40% of the pass's time.
  this->Tolerance = static_cast<float>(3e-5 * largest);
  this->FloorError = static_cast<float>(
    16.0 * Unit * (largest + std::max(std::abs(brightThreshold), std::abs(specularThreshold))));
}

void FastShadingPass::ShadeExactly(VertexId p, const PointFields& fields) const
{
  ShadeRange(this->Reference, this->Bright, this->Specular, p, p + 1, fields);
}

template <int Lanes>
inline __attribute__((always_inline)) void FastShadingPass::ShadeBlock(
  VertexId first, const PointFields& fields) const
{
  const FloatShadingPoints& pts = this->Points;
  const float* px = pts.X.data() + first;
  const float* py = pts.Y.data() + first;
  const float* pz = pts.Z.data() + first;
  const float* nx = pts.NX.data() + first;
  const float* ny = pts.NY.data() + first;
  const float* nz = pts.NZ.data() + first;
  float ln[Lanes];
  float nh[Lanes];
  float slack[Lanes]; // the error bound before the specular term's growth
  float spread[Lanes];
  // Uniform choices as factors, so that the lane loops hold no branch: a directional light
  // or a parallel view subtracts nothing (their vectors are unit already).
  const float fromLight = this->LightPositional ? 1.0F : 0.0F;
  const float fromEye = this->ViewPerspective ? 1.0F : 0.0F;
  const float light[3] = { this->Light[0], this->Light[1], this->Light[2] };
  const float eye[3] = { this->Eye[0], this->Eye[1], this->Eye[2] };
  const float lightReach = this->LightReach;
  const float eyeReach = this->EyeReach;
  for (int i = 0; i < Lanes; ++i)
  {
    float l[3];
    float v[3];
    const float lightSlack = UnitToward(light, fromLight, lightReach, px[i], py[i], pz[i], l);
    const float eyeSlack = UnitToward(eye, fromEye, eyeReach, px[i], py[i], pz[i], v);
    const float hx = l[0] + v[0];
    const float hy = l[1] + v[1];
    const float hz = l[2] + v[2];
    const float toHalf = 1.0F / std::sqrt(hx * hx + hy * hy + hz * hz);
    ln[i] = l[0] * nx[i] + l[1] * ny[i] + l[2] * nz[i];
    nh[i] = (nx[i] * hx + ny[i] * hy + nz[i] * hz) * toHalf;
    slack[i] = lightSlack;
    spread[i] = (lightSlack + eyeSlack + 6.0F * Unit) * toHalf;
  }
  // nh^n by repeated squaring, the exponent's bits the same for every lane.
  // Also (nh + spread)^n: nh^n grows monotonically, so the difference bounds what the error
  // in nh does to the specular term (where it matters, near the highlight, and nowhere else).
  float power[Lanes];
  float high[Lanes];
  RaiseLanes<Lanes>(this->Power, nh, spread, power, high);
  // Locals, not members: the stores to the output arrays below cannot then alias them.
  const auto bright = static_cast<float>(this->Bright);
  const auto specular = static_cast<float>(this->Specular);
  const float ambient = this->Ambient;
  const float diffuse = this->Diffuse;
  const float shine = this->Shine;
  const float shineError = std::abs(shine);
  const float diffuseError = this->DiffuseError;
  const float floorError = this->FloorError;
  const float tolerance = this->Tolerance;
  const float powerZero = this->Power == 0 ? 1.0F : 0.0F;
  std::int32_t usable[Lanes]; // widened so that the loop below compares 32-bit lanes only
  for (int i = 0; i < Lanes; ++i)
  {
    usable[i] = pts.Usable[first + i];
  }
  float intensity[Lanes];
  std::int32_t decided[Lanes]; // 32-bit lanes like the floats', so the loop vectorizes
  std::int32_t label[Lanes];
  for (int i = 0; i < Lanes; ++i)
  {
    const float specularTerm = nh[i] > 0.0F ? shine * power[i] : 0.0F;
    const float lit = ln[i] > 0.0F ? diffuse * ln[i] + specularTerm : 0.0F;
    intensity[i] = ambient + lit;
    const float margin = 4.0F *
        (diffuseError * slack[i] + shineError * ((high[i] - power[i]) + 16.0F * Unit * high[i])) +
      floorError;
    // Decided in float: a usable point, known to 3e-5 of the largest intensity (a high
    // power amplifies direction errors), clearly on one side of the terminator (where the
    // specular term starts), of the zero of N.H for n = 0, and of both thresholds, and not
    // specular (specular points take the reference's intensity, for the peaks).
    const bool clear = (margin <= tolerance) & (std::abs(ln[i]) > 2.0F * slack[i]) &
      (std::abs(nh[i]) > 2.0F * spread[i] * powerZero) &
      (std::abs(intensity[i] - bright) > margin) & (intensity[i] < specular - margin) &
      (usable[i] != 0);
    decided[i] = clear ? 1 : 0;
    label[i] = intensity[i] >= bright ? BrightLabel : DarkLabel;
  }
  std::copy(intensity, intensity + Lanes, fields.Intensity + first);
  for (int i = 0; i < Lanes; ++i)
  {
    fields.Label[first + i] = static_cast<std::uint8_t>(label[i]);
  }
  std::fill(fields.ClusterId + first, fields.ClusterId + first + Lanes, -1);
  for (int i = 0; i < Lanes; ++i)
  {
    if (decided[i] == 0)
    {
      this->ShadeExactly(first + i, fields);
    }
  }
}

// Compiled twice, for AVX2 (8 lanes at a time) and for the x86-64 baseline (SSE2, 4), the
// machine picking at load time; both do the same IEEE operations in the same order, so
// their results are the same.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && defined(__linux__)
__attribute__((target_clones("avx2", "default")))
#endif
void FastShadingPass::Shade(VertexId begin, VertexId end, const PointFields& fields) const
{
  if (!this->InRange)
  {
    ShadeRange(this->Reference, this->Bright, this->Specular, begin, end, fields);
    return;
  }
  VertexId p = begin;
  for (; p + Block <= end; p += Block)
  {
    this->ShadeBlock<Block>(p, fields);
  }
  for (; p < end; ++p)
  {
    this->ShadeBlock<1>(p, fields);
  }
}

}
