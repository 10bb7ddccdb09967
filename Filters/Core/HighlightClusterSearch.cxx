// SPDX-License-Identifier: BSD-3-Clause
#include "HighlightClusterSearch.h"

#include "Geometry.h"

#include "NormalConePatches.h"
#include "PieceMerge.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <utility>

namespace toon
{
namespace
{
constexpr auto SpecularLabel = static_cast<std::uint8_t>(ToonLabel::Specular);

/// SplitMix64: a counter-based generator, so sample i depends only on (seed, i).
std::uint64_t Mix(std::uint64_t x)
{
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

/**
 * The cosine of the widest angle a specular point's normal can make with `halfVector`'s
 * direction (the patch's H at its centre), or -1 where nothing can be ruled out (or only
 * beyond a right angle). I >= T needs ks (N.H)^n >= (T - Ia ka) / Il - kd L.N, with
 * L.N <= MaxLN; so N.H >= cos(thetaS) and, H turning by up to Spread over the patch, the
 * angle to the centre's H is at most thetaS + Spread. With a margin far above rounding.
 */
double SpecularCosineLimit(
  const NormalConePatches::HalfVectorBound& halfVector, const Material& material, double threshold)
{
  if (!halfVector.Known || !(material.LightIntensity > 0.0) || !(material.Specular > 0.0) ||
    !(material.SpecularPower > 0.0))
  {
    return -1.0;
  }
  const double needed =
    ((threshold - material.AmbientIntensity * material.Ambient) / material.LightIntensity -
      material.Diffuse * halfVector.MaxLN) /
    material.Specular;
  if (!(needed > 0.0) || !std::isfinite(needed))
  {
    return -1.0; // diffuse light alone may reach the threshold
  }
  const double cosS = std::min(1.0, std::pow(needed * (1.0 - 1e-9), 1.0 / material.SpecularPower));
  const double sinS = std::sqrt(std::max(0.0, 1.0 - cosS * cosS));
  // cos(thetaS + Spread); both angles are below a right angle, so their sum is below pi.
  const double limit = cosS * halfVector.CosSpread - sinS * halfVector.SinSpread - 1e-9;
  return limit > 0.0 ? limit : -1.0;
}

/// Sorts distinct non-negative point ids in increasing order: short runs with std::sort,
/// longer ones by least-significant-digit radix sort on 11-bit digits (as many passes as
/// the largest id needs), which is several times faster on the clusters of large meshes.
void SortPointIds(VertexId* begin, VertexId* end, std::vector<VertexId>& scratch)
{
  const auto count = static_cast<std::size_t>(end - begin);
  if (count < 256)
  {
    std::sort(begin, end);
    return;
  }
  const auto largest = static_cast<std::uint32_t>(*std::max_element(begin, end));
  constexpr unsigned Bits = 11;
  constexpr std::uint32_t Mask = (1U << Bits) - 1U;
  scratch.resize(count);
  VertexId* from = begin;
  VertexId* to = scratch.data();
  std::vector<std::size_t> starts(Mask + 1U);
  for (unsigned shift = 0; shift < 32U && (largest >> shift) != 0U; shift += Bits)
  {
    std::fill(starts.begin(), starts.end(), 0);
    auto digit = [shift](VertexId p) { return (static_cast<std::uint32_t>(p) >> shift) & Mask; };
    for (std::size_t k = 0; k < count; ++k)
    {
      ++starts[digit(from[k])];
    }
    std::size_t total = 0;
    for (std::size_t& start : starts)
    {
      const std::size_t size = start;
      start = total;
      total += size;
    }
    for (std::size_t k = 0; k < count; ++k)
    {
      to[starts[digit(from[k])]++] = from[k];
    }
    std::swap(from, to);
  }
  if (from != begin)
  {
    std::copy(from, from + count, begin);
  }
}
}

VertexShading::VertexShading(Coordinates points, Coordinates normals, const Material& material,
  const ViewSetup& view, const double* modelMatrix, const double* normalMatrix)
  : PointValues(points)
  , NormalValues(normals)
  , Coefficients(material)
  , View(view)
  , Transformed(modelMatrix != nullptr && normalMatrix != nullptr)
{
  std::fill(this->Model, this->Model + 16, 0.0);
  std::fill(this->NormalModel, this->NormalModel + 9, 0.0);
  if (this->Transformed)
  {
    std::copy(modelMatrix, modelMatrix + 16, this->Model);
    std::copy(normalMatrix, normalMatrix + 9, this->NormalModel);
  }
}

bool VertexShading::ShadeAt(const double* point, const double* normal, double& intensity) const
{
  intensity = 0.0;
  if (!IsFinite3(point) || !IsFinite3(normal))
  {
    return false;
  }
  double x[3] = { point[0], point[1], point[2] };
  double n[3] = { normal[0], normal[1], normal[2] };
  if (this->Transformed)
  {
    const double* m = this->Model;
    const double* g = this->NormalModel;
    for (std::size_t r = 0; r < 3; ++r)
    {
      x[r] = m[4 * r] * point[0] + m[4 * r + 1] * point[1] + m[4 * r + 2] * point[2] + m[4 * r + 3];
      n[r] = g[3 * r] * normal[0] + g[3 * r + 1] * normal[1] + g[3 * r + 2] * normal[2];
    }
  }
  // Input normals need not be unit length; a zero one has no direction to shade.
  const double length = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  if (!(length > 0.0) || !std::isfinite(length) || !IsFinite3(x))
  {
    return false;
  }
  n[0] /= length;
  n[1] /= length;
  n[2] /= length;
  intensity = EvaluateIntensity(this->Coefficients, this->View, x, n);
  if (!std::isfinite(intensity))
  {
    intensity = 0.0;
    return false;
  }
  return true;
}

void ShadeRange(const VertexShading& shading, double brightThreshold, double specularThreshold,
  VertexId begin, VertexId end, const PointFields& fields)
{
  for (VertexId p = begin; p < end; ++p)
  {
    double intensity = 0.0;
    const bool shaded = shading.Shade(p, intensity);
    fields.Intensity[p] = static_cast<float>(intensity);
    fields.Label[p] = shaded
      ? static_cast<std::uint8_t>(ClassifyIntensity(intensity, brightThreshold, specularThreshold))
      : static_cast<std::uint8_t>(ToonLabel::Dark);
    fields.ClusterId[p] = -1;
  }
}

template <typename Admit>
void HighlightClusterSearch::Grow(const MeshGraph& graph, VertexId seed, std::int32_t cluster,
  const PointFields& fields, Admit&& admit)
{
  this->MemberOffsets.push_back(static_cast<std::int64_t>(this->Members.size()));
  fields.ClusterId[seed] = cluster;
  this->Queue.clear();
  this->Queue.push_back(seed);
  for (std::size_t head = 0; head < this->Queue.size(); ++head)
  {
    const VertexId p = this->Queue[head];
    this->Members.push_back(p);
    this->Scratch->Walk.ForEachLinkedPoint(graph, p,
      [&](VertexId q)
      {
        if (fields.ClusterId[q] < 0 && admit(q))
        {
          fields.ClusterId[q] = cluster;
          this->Queue.push_back(q);
        }
      });
  }
}

void HighlightClusterSearch::GroupExhaustive(const MeshGraph& graph, const VertexShading& shading,
  const PointFields& fields, std::vector<HighlightCluster>& clusters)
{
  this->Members.clear();
  this->MemberOffsets.clear();
  const VertexId n = graph.NumberOfPoints();
  auto isSpecular = [&fields](VertexId q) { return fields.Label[q] == SpecularLabel; };
  this->Scratch->Walk.Begin(graph); // one walk for every cluster of the run: each weld group once
  std::int32_t cluster = 0;
  for (VertexId p = 0; p < n; ++p)
  {
    if (fields.Label[p] == SpecularLabel && fields.ClusterId[p] < 0)
    {
      this->Grow(graph, p, cluster++, fields, isSpecular);
    }
  }
  this->LastShadedCount = n;
  this->Finish(shading, fields, clusters);
}

namespace
{
/// The number of strata (= samples) of a stratified sample of `n` keys.
std::int64_t NumberOfStrata(std::int64_t n, double fraction)
{
  const auto wanted = static_cast<std::int64_t>(std::ceil(fraction * static_cast<double>(n)));
  return std::clamp<std::int64_t>(wanted, 1, n);
}

/// Stratum i of k over n keys is [i*n/k, (i+1)*n/k): a jittered grid over the vertex order,
/// which in meshes is usually spatially coherent, so the samples spread over the surface.
std::int64_t StratumSample(std::int64_t i, std::int64_t k, std::int64_t n, std::uint64_t seed)
{
  // 128-bit products: global ids may pass 2^32 (VertexId bounds n for a whole mesh).
  const auto lo = static_cast<std::int64_t>(static_cast<__int128>(i) * n / k);
  const auto hi = static_cast<std::int64_t>(static_cast<__int128>(i + 1) * n / k);
  const std::uint64_t r = Mix(seed ^ Mix(static_cast<std::uint64_t>(i)));
  return lo + static_cast<std::int64_t>(r % static_cast<std::uint64_t>(hi - lo));
}
}

std::vector<VertexId> HighlightClusterSearch::SampleVertices(
  VertexId n, double fraction, std::uint64_t seed)
{
  std::vector<VertexId> samples;
  if (n <= 0)
  {
    return samples;
  }
  const std::int64_t k = NumberOfStrata(n, fraction);
  samples.reserve(static_cast<std::size_t>(k));
  for (std::int64_t i = 0; i < k; ++i)
  {
    samples.push_back(static_cast<VertexId>(StratumSample(i, k, n, seed)));
  }
  return samples;
}

bool HighlightClusterSearch::IsSampled(
  std::int64_t key, std::int64_t keySpace, double fraction, std::uint64_t seed)
{
  if (key < 0 || key >= keySpace)
  {
    return false;
  }
  const std::int64_t k = NumberOfStrata(keySpace, fraction);
  // The stratum holding `key`: the largest i with i*n/k <= key (k <= n, so strata are not
  // empty).
  const auto n = static_cast<__int128>(keySpace);
  auto i = static_cast<std::int64_t>((static_cast<__int128>(key) * k + k - 1) / n);
  while (i > 0 && static_cast<__int128>(i) * n / k > key)
  {
    --i;
  }
  while (i + 1 < k && static_cast<__int128>(i + 1) * n / k <= key)
  {
    ++i;
  }
  return StratumSample(i, k, keySpace, seed) == key;
}

std::vector<VertexId> HighlightClusterSearch::PieceSamples(
  const std::int64_t* keys, VertexId n, std::int64_t keySpace, double fraction, std::uint64_t seed)
{
  std::vector<VertexId> samples;
  for (VertexId p = 0; p < n; ++p)
  {
    if (IsSampled(keys[p], keySpace, fraction, seed))
    {
      samples.push_back(p);
    }
  }
  return samples;
}

std::vector<VertexId> HighlightClusterSearch::PositionSamples(
  Coordinates points, VertexId n, double fraction, std::uint64_t seed)
{
  std::vector<VertexId> samples;
  // Sampled when the hash falls below fraction * 2^64 (every point at 1).
  const bool all = fraction >= 1.0;
  const auto below = static_cast<std::uint64_t>(std::ldexp(std::max(fraction, 0.0), 64));
  for (VertexId p = 0; p < n; ++p)
  {
    const PointKey key = PointKey::Of(points.Get(p).data());
    std::uint64_t h = Mix(seed ^ 0x9e3779b97f4a7c15ULL);
    for (const std::uint64_t bits : key.Bits)
    {
      h = Mix(h ^ bits);
    }
    if (all || h < below)
    {
      samples.push_back(p);
    }
  }
  return samples;
}

void HighlightClusterSearch::BeginSparseRun(
  VertexId n, const PointFields& fields, bool fieldsHoldPreviousRun)
{
  this->ResetEverything = !fieldsHoldPreviousRun || this->RunPoints != n;
  if (!this->ResetEverything)
  {
    ClearPoints(fields, this->Shaded);
  }
  else
  {
    std::fill(fields.Intensity, fields.Intensity + n, 0.0F);
    std::fill(fields.Label, fields.Label + n, static_cast<std::uint8_t>(ToonLabel::Dark));
    std::fill(fields.ClusterId, fields.ClusterId + n, -1);
  }
  if (this->RunPoints != n)
  {
    this->RunPoints = n;
    this->ShadedStamp.clear();
    this->PreviousSpecular.clear();
  }
  std::swap(this->Shaded, this->PreviouslyShaded);
  this->Shaded.clear();
  this->Members.clear();
  this->MemberOffsets.clear();
}

bool HighlightClusterSearch::ShadeOnce(VertexId p, const VertexShading& shading,
  double brightThreshold, double specularThreshold, const PointFields& fields)
{
  if (this->ShadedStamp[p] != this->Epoch)
  {
    this->ShadedStamp[p] = this->Epoch;
    this->Shaded.push_back(p);
    ShadeRange(shading, brightThreshold, specularThreshold, p, p + 1, fields);
  }
  return fields.Label[p] == SpecularLabel;
}

void HighlightClusterSearch::SearchRandomized(const MeshGraph& graph, const VertexShading& shading,
  const ClusterSearchParameters& parameters, const PointFields& fields, bool fieldsHoldPreviousRun,
  std::vector<HighlightCluster>& clusters, const PieceSampling* piece)
{
  const VertexId n = graph.NumberOfPoints();
  this->BeginSparseRun(n, fields, fieldsHoldPreviousRun);
  // A new shading epoch (only this search shades points more than once per run).
  if (this->ShadedStamp.size() != static_cast<std::size_t>(n))
  {
    ReserveHuge(this->ShadedStamp, static_cast<std::size_t>(n));
    this->ShadedStamp.assign(static_cast<std::size_t>(n), 0);
    this->Epoch = 0;
  }
  if (++this->Epoch == 0)
  {
    // The stamp wrapped around: clear it once every 2^32 runs.
    std::fill(this->ShadedStamp.begin(), this->ShadedStamp.end(), 0);
    this->Epoch = 1;
  }
  auto shade = [&](VertexId p)
  {
    return this->ShadeOnce(
      p, shading, parameters.BrightThreshold, parameters.SpecularThreshold, fields);
  };
  std::int32_t cluster = 0;
  this->Scratch->Walk.Begin(graph);
  auto trySeed = [&](VertexId p)
  {
    if (shade(p) && fields.ClusterId[p] < 0)
    {
      this->Grow(graph, p, cluster++, fields, shade);
    }
  };
  if (parameters.FrameCoherence)
  {
    for (VertexId p : this->PreviousSpecular)
    {
      trySeed(p);
    }
  }
  if (piece && piece->Samples)
  {
    for (const VertexId p : *piece->Samples)
    {
      trySeed(p);
    }
  }
  else
  {
    for (VertexId p : SampleVertices(n, parameters.SampleFraction, parameters.Seed))
    {
      trySeed(p);
    }
  }
  if (piece && piece->Exchange)
  {
    // Rounds until no piece grows anything new: a cluster crossing several pieces reaches
    // one more piece a round.
    std::vector<VertexId> clustered;
    std::vector<VertexId> seeds;
    std::size_t sent = 0;
    for (;;)
    {
      clustered.assign(
        this->Members.begin() + static_cast<std::ptrdiff_t>(sent), this->Members.end());
      sent = this->Members.size();
      seeds.clear();
      if (!piece->Exchange(clustered, seeds))
      {
        break;
      }
      for (const VertexId p : seeds)
      {
        trySeed(p);
      }
    }
  }
  this->LastShadedCount = static_cast<std::int64_t>(this->Shaded.size());
  this->Finish(shading, fields, clusters);
  // Finish sorted Members by cluster and id, so the coherent seeds are deterministic.
  this->PreviousSpecular = this->Members;
}

void HighlightClusterSearch::SearchExact(const MeshGraph& graph, const NormalConePatches& patches,
  const VertexShading& shading, const Material& material, const ViewSetup& view,
  const double* modelMatrix, const ClusterSearchParameters& parameters, const PointFields& fields,
  bool fieldsHoldPreviousRun, std::vector<HighlightCluster>& clusters)
{
  const VertexId n = graph.NumberOfPoints();
  this->BeginSparseRun(n, fields, fieldsHoldPreviousRun);
  // Only the patches whose bound reaches the threshold can hold a specular point; groups of
  // patches first: one bound below the threshold skips all their patches.
  std::vector<VertexId>& specular = this->Candidates;
  specular.clear();
  ReserveHuge(this->Scratch->Marks, static_cast<std::size_t>(n));
  this->Scratch->Marks.resize(static_cast<std::size_t>(n), 0);
  const std::int32_t groups = patches.NumberOfGroups();
  for (std::int32_t group = 0; group < groups; ++group)
  {
    if (patches.GroupIntensityBound(group, material, view, modelMatrix) <
      parameters.SpecularThreshold)
    {
      continue;
    }
    for (const std::int32_t* patch = patches.GroupBegin(group); patch != patches.GroupEnd(group);
         ++patch)
    {
      NormalConePatches::HalfVectorBound halfVector;
      if (patches.IntensityBound(*patch, material, view, modelMatrix, &halfVector) <
        parameters.SpecularThreshold)
      {
        continue;
      }
      // Each point is in one patch, so it is shaded once (a patch's points lie close
      // together in the mesh's order on most meshes). Cluster ids are already -1
      // (BeginSparseRun), and a point this run did not shade is Dark. A point whose normal
      // is too far from every H of the patch cannot be specular: it is not shaded either.
      const double limit = SpecularCosineLimit(halfVector, material, parameters.SpecularThreshold);
      const double limit2 = limit * limit;
      const double* h = halfVector.Direction;
      const VertexId* members = patches.PatchBegin(*patch);
      const std::int64_t count = patches.PatchEnd(*patch) - members;
      const Coordinates& points = shading.Points();
      const Coordinates& normals = shading.Normals();
      for (std::int64_t k = 0; k < count; ++k)
      {
        const VertexId p = members[k];
        const std::array<double, 3> m = normals.Get(p);
        if (limit > 0.0)
        {
          const double d = m[0] * h[0] + m[1] * h[1] + m[2] * h[2];
          if (!(d > 0.0 && d * d >= limit2 * (m[0] * m[0] + m[1] * m[1] + m[2] * m[2])))
          {
            continue;
          }
        }
        double intensity = 0.0;
        const bool shaded = shading.ShadeAt(points.Get(p).data(), m.data(), intensity);
        const ToonLabel label = shaded
          ? ClassifyIntensity(intensity, parameters.BrightThreshold, parameters.SpecularThreshold)
          : ToonLabel::Dark;
        fields.Intensity[p] = static_cast<float>(intensity);
        fields.Label[p] = static_cast<std::uint8_t>(label);
        this->Shaded.push_back(p);
        if (label == ToonLabel::Specular)
        {
          specular.push_back(p);
          this->Scratch->Marks[static_cast<std::size_t>(p)] = 1;
        }
      }
    }
  }
  this->Scratch->Walk.Begin(graph);
  // Connected components do not depend on the seeds' order, and Finish numbers them by
  // their smallest point: the partition and its order are those of Exhaustive. The growth
  // walks the mesh graph (Marks: 1 specular, 2 taken); BeginSparseRun emptied the member
  // lists.
  for (const VertexId seed : specular)
  {
    if (this->Scratch->Marks[static_cast<std::size_t>(seed)] != 1)
    {
      continue;
    }
    this->MemberOffsets.push_back(static_cast<std::int64_t>(this->Members.size()));
    this->Scratch->Marks[static_cast<std::size_t>(seed)] = 2;
    this->Queue.assign(1, seed);
    for (std::size_t head = 0; head < this->Queue.size(); ++head)
    {
      const VertexId p = this->Queue[head];
      this->Members.push_back(p);
      this->Scratch->Walk.ForEachLinkedPoint(graph, p,
        [this](VertexId q)
        {
          if (this->Scratch->Marks[static_cast<std::size_t>(q)] == 1)
          {
            this->Scratch->Marks[static_cast<std::size_t>(q)] = 2;
            this->Queue.push_back(q);
          }
        });
    }
  }
  for (const VertexId p : specular)
  {
    this->Scratch->Marks[static_cast<std::size_t>(p)] = 0;
  }
  this->LastShadedCount = static_cast<std::int64_t>(this->Shaded.size());
  this->Finish(shading, fields, clusters);
}

void HighlightClusterSearch::ResetCoherence()
{
  this->PreviousSpecular.clear();
  this->Shaded.clear();
  this->ShadedStamp.clear();
  this->Epoch = 0;
  this->RunPoints = -1;
}

void HighlightClusterSearch::Finish(
  const VertexShading& shading, const PointFields& fields, std::vector<HighlightCluster>& clusters)
{
  const auto found = static_cast<std::int32_t>(this->MemberOffsets.size());
  this->MemberOffsets.push_back(static_cast<std::int64_t>(this->Members.size()));
  // Sort each cluster's points, then order the clusters by their smallest point.
  for (std::int32_t c = 0; c < found; ++c)
  {
    SortPointIds(this->Members.data() + this->MemberOffsets[c],
      this->Members.data() + this->MemberOffsets[c + 1], this->Queue);
  }
  std::vector<std::int32_t> order(static_cast<std::size_t>(found));
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(),
    [this](std::int32_t a, std::int32_t b)
    { return this->Members[this->MemberOffsets[a]] < this->Members[this->MemberOffsets[b]]; });

  clusters.assign(static_cast<std::size_t>(found), HighlightCluster());
  std::vector<VertexId> sorted;
  sorted.reserve(this->Members.size());
  std::vector<std::int64_t> sortedOffsets(1, 0);
  sortedOffsets.reserve(this->MemberOffsets.size());
  for (std::int32_t id = 0; id < found; ++id)
  {
    const std::int32_t c = order[id];
    HighlightCluster& out = clusters[id];
    const std::int64_t begin = this->MemberOffsets[c];
    const std::int64_t end = this->MemberOffsets[c + 1];
    sortedOffsets.push_back(sortedOffsets.back() + (end - begin));
    out.VertexCount = static_cast<std::int32_t>(end - begin);
    // Sums relative to the first point keep precision for meshes far from the origin.
    const std::array<double, 3> origin = shading.Point(this->Members[begin]);
    double offset[3] = { 0.0, 0.0, 0.0 };
    double normal[3] = { 0.0, 0.0, 0.0 };
    for (std::int64_t k = begin; k < end; ++k)
    {
      const VertexId p = this->Members[k];
      sorted.push_back(p);
      fields.ClusterId[p] = id;
      const std::array<double, 3> x = shading.Point(p);
      const std::array<double, 3> nrm = shading.Normal(p);
      const double length = std::sqrt(nrm[0] * nrm[0] + nrm[1] * nrm[1] + nrm[2] * nrm[2]);
      for (int j = 0; j < 3; ++j)
      {
        offset[j] += x[j] - origin[j];
        normal[j] += nrm[j] / length; // specular points have a finite non-zero normal
      }
      if (fields.Intensity[p] > out.PeakIntensity || out.PeakVertex < 0)
      {
        out.PeakIntensity = fields.Intensity[p];
        out.PeakVertex = p;
      }
    }
    const double count = static_cast<double>(out.VertexCount);
    for (int j = 0; j < 3; ++j)
    {
      out.Center[j] = origin[j] + offset[j] / count;
    }
    // Normals that cancel (a thin fold) leave no mean direction: use the peak's normal.
    double length =
      std::sqrt(normal[0] * normal[0] + normal[1] * normal[1] + normal[2] * normal[2]);
    if (!(length > 1e-9 * count))
    {
      const std::array<double, 3> peak = shading.Normal(out.PeakVertex);
      std::copy(peak.begin(), peak.end(), normal);
      length = std::sqrt(normal[0] * normal[0] + normal[1] * normal[1] + normal[2] * normal[2]);
    }
    for (int j = 0; j < 3; ++j)
    {
      out.MeanNormal[j] = normal[j] / length;
    }
  }
  this->Members.swap(sorted);
  this->MemberOffsets.swap(sortedOffsets);
}

namespace
{
/// MergeLight's rule at point `p`.
inline void MergePoint(
  const PointFields& light, const PointFields& output, std::int32_t clusterOffset, std::int64_t p)
{
  output.Intensity[p] = std::max(output.Intensity[p], light.Intensity[p]);
  output.Label[p] = std::max(output.Label[p], light.Label[p]);
  if (output.ClusterId[p] < 0 && light.ClusterId[p] >= 0)
  {
    output.ClusterId[p] = light.ClusterId[p] + clusterOffset;
  }
}
}

void MergeLight(const PointFields& light, const PointFields& output, std::int32_t clusterOffset,
  std::int64_t numberOfPoints)
{
  for (std::int64_t p = 0; p < numberOfPoints; ++p)
  {
    MergePoint(light, output, clusterOffset, p);
  }
}

void MergeLightAt(const PointFields& light, const PointFields& output, std::int32_t clusterOffset,
  const std::vector<VertexId>& points)
{
  for (const VertexId p : points)
  {
    MergePoint(light, output, clusterOffset, p);
  }
  ClearPoints(light, points);
}

void ClearPoints(const PointFields& fields, const std::vector<VertexId>& points)
{
  for (const VertexId p : points)
  {
    fields.Intensity[p] = 0.0F;
    fields.Label[p] = static_cast<std::uint8_t>(ToonLabel::Dark);
    fields.ClusterId[p] = -1;
  }
}

void AppendMembers(const HighlightClusterSearch& search, std::int32_t count,
  const std::int32_t* clusterId, std::int32_t clusterOffset, std::vector<std::int64_t>& members,
  std::vector<std::int64_t>& offsets)
{
  for (std::int32_t c = 0; c < count; ++c)
  {
    offsets.push_back(static_cast<std::int64_t>(members.size()));
    for (const VertexId* p = search.ClusterBegin(c); p != search.ClusterEnd(c); ++p)
    {
      if (clusterId[*p] == clusterOffset + c)
      {
        members.push_back(*p);
      }
    }
  }
}

}
