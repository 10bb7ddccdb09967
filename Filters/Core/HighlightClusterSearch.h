// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file HighlightClusterSearch.h
 * @brief Shading of the vertices and grouping of the specular ones into highlight clusters.
 *
 * Three strategies:
 * - Exhaustive: every vertex is shaded (in parallel by the caller, see ShadeRange) and the
 *   specular ones are grouped by a breadth-first search over the MeshGraph.
 * - Randomized (the paper): only a stratified random sample of the vertices is shaded; each
 *   specular sample seeds a region growth that shades the neighbours it reaches and keeps
 *   going while they are specular. With frame coherence the previous run's specular
 *   vertices are tried first. A cluster no seed reaches is missed: that is the trade.
 * - Exact: only the mesh patches whose bound on Eq. (1) reaches the threshold are shaded
 *   (NormalConePatches.h): no trade, recall 1, the Exhaustive partition.
 *
 * Clusters are numbered 0..K-1 in increasing order of their smallest point id, whatever the
 * strategy, so Randomized with every vertex sampled gives exactly the Exhaustive result.
 */
#ifndef ToonHighlights_HighlightClusterSearch_h
#define ToonHighlights_HighlightClusterSearch_h

#include "Coordinates.h"
#include "HeldBytes.h"
#include "MeshGraph.h"
#include "ReflectionModel.h"

#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

namespace toon
{

/**
 * Eq. (1) for the points of one mesh. Points and normals are in the mesh's own (model)
 * frame; an optional model matrix (row-major 4x4) takes them to the frame of the
 * ViewSetup, normals by the inverse transpose of its 3x3 part (given by the caller).
 * A point with a non-finite coordinate, or a normal that is zero or not finite, is Dark
 * with intensity 0 and never specular.
 */
class VertexShading
{
public:
  VertexShading(Coordinates points, Coordinates normals, const Material& material,
    const ViewSetup& view, const double* modelMatrix = nullptr,
    const double* normalMatrix = nullptr);

  /// Intensity and label of point `p`; false (and 0, Dark) for an unshadeable point.
  bool Shade(VertexId p, double& intensity) const
  {
    return this->ShadeAt(this->Point(p).data(), this->Normal(p).data(), intensity);
  }
  /// The same for a point and normal given directly (copies kept in another order).
  bool ShadeAt(const double* point, const double* normal, double& intensity) const;

  std::array<double, 3> Point(VertexId p) const { return this->PointValues.Get(p); }
  std::array<double, 3> Normal(VertexId p) const { return this->NormalValues.Get(p); }
  /// The points and normals it shades (views of the caller's arrays).
  const Coordinates& Points() const { return this->PointValues; }
  const Coordinates& Normals() const { return this->NormalValues; }

private:
  Coordinates PointValues;
  Coordinates NormalValues;
  Material Coefficients;
  ViewSetup View;
  bool Transformed = false;
  double Model[16];
  double NormalModel[9];
};

enum class SearchMode : std::uint8_t
{
  Exhaustive = 0,
  Randomized = 1,
  Exact = 2
};

class NormalConePatches;

struct ClusterSearchParameters
{
  SearchMode Mode = SearchMode::Exhaustive;
  double BrightThreshold = 0.5;
  double SpecularThreshold = 1.0;
  double SampleFraction = 0.05; ///< Randomized: share of the vertices sampled, in (0, 1]
  std::uint64_t Seed = 0;       ///< Randomized: the sample set is a pure function of it
  bool FrameCoherence = true;   ///< Randomized: start from the previous run's clusters
};

/**
 * A Randomized search on one piece of a mesh split over several processes (the caller's
 * communication behind `Exchange`), so that the pieces together find what one search on
 * the whole mesh finds:
 * - with `Samples` (this piece's points whose global ids are in the whole mesh's sample,
 *   HighlightClusterSearch::PieceSamples), the pieces sample what one search would; without,
 *   each piece samples its own points;
 * - a cluster reached in one piece is grown in the others through the points they share:
 *   `Exchange` is given the points this piece clustered since its last call and fills
 *   `seeds` with the points of this piece that other pieces' clusters reached. It returns
 *   false, on every piece at the same call, when no piece clustered anything new.
 */
struct PieceSampling
{
  const std::vector<VertexId>* Samples = nullptr;
  std::function<bool(const std::vector<VertexId>& clustered, std::vector<VertexId>& seeds)>
    Exchange;
};

/// Per-point output arrays, each NumberOfPoints() long, owned by the caller.
struct PointFields
{
  float* Intensity = nullptr;
  std::uint8_t* Label = nullptr;
  std::int32_t* ClusterId = nullptr;
};

struct HighlightCluster
{
  std::int32_t VertexCount = 0;
  double Center[3] = { 0.0, 0.0, 0.0 };     ///< P_m, model frame
  double MeanNormal[3] = { 0.0, 0.0, 0.0 }; ///< N_m, unit, model frame
  double PeakIntensity = 0.0;
  VertexId PeakVertex = -1; ///< smallest id among the points of peak intensity
};

/**
 * Shades points [begin, end) into `fields` (cluster ids set to -1). Thread safe for
 * disjoint ranges: the Exhaustive strategy calls it from a parallel loop.
 */
void ShadeRange(const VertexShading& shading, double brightThreshold, double specularThreshold,
  VertexId begin, VertexId end, const PointFields& fields);

class HighlightClusterSearch
{
public:
  /**
   * Exhaustive grouping: `fields` holds every point shaded by ShadeRange. Writes cluster
   * ids and the cluster table.
   */
  void GroupExhaustive(const MeshGraph& graph, const VertexShading& shading,
    const PointFields& fields, std::vector<HighlightCluster>& clusters);

  /**
   * Randomized search. Only the points it shaded (samples, coherent seeds, region growth
   * and its one-ring border) get their intensity and label; the others read intensity 0,
   * Dark, cluster -1. `fieldsHoldPreviousRun` says whether `fields` still hold this
   * object's previous output (then only the points it wrote are reset, and the run costs
   * time proportional to what it shades, not to the mesh); otherwise every entry is reset.
   * `piece` (may be null): the mesh is one piece of a distributed one, see PieceSampling.
   */
  void SearchRandomized(const MeshGraph& graph, const VertexShading& shading,
    const ClusterSearchParameters& parameters, const PointFields& fields,
    bool fieldsHoldPreviousRun, std::vector<HighlightCluster>& clusters,
    const PieceSampling* piece = nullptr);

  /**
   * Exact search: shades only the patches whose Eq. (1) bound (NormalConePatches) reaches
   * the specular threshold, so it finds every specular point and gives the Exhaustive
   * partition, numbered the same way. Unshaded points read as in SearchRandomized.
   * `modelMatrix` (may be null) must be a similarity, see NormalConePatches::IsSimilarity.
   */
  void SearchExact(const MeshGraph& graph, const NormalConePatches& patches,
    const VertexShading& shading, const Material& material, const ViewSetup& view,
    const double* modelMatrix, const ClusterSearchParameters& parameters, const PointFields& fields,
    bool fieldsHoldPreviousRun, std::vector<HighlightCluster>& clusters);

  /**
   * Bytes held (the runs' scratch and coherence state); `withScratch` false leaves out the
   * per-point scratch, which searches that ShareScratch count once.
   */
  std::int64_t Bytes(bool withScratch = true) const
  {
    return HeldBytes(this->Members, this->MemberOffsets, this->Queue, this->Candidates,
             this->ShadedStamp, this->Shaded, this->PreviouslyShaded, this->PreviousSpecular) +
      (withScratch ? this->Scratch->Bytes() : 0);
  }

  /**
   * Uses the per-point scratch of `other` (the graph walk's stamps, the exact search's
   * marks), which every run leaves ready for the next one: for searches that never run at
   * the same time (one per light, one after the other), one scratch instead of one each.
   */
  void ShareScratch(const HighlightClusterSearch& other) { this->Scratch = other.Scratch; }

  /// Number of points shaded by the last run (all of them for Exhaustive).
  std::int64_t ShadedCount() const { return this->LastShadedCount; }

  ///@{
  /**
   * What the last sparse run (Randomized, Exact) may have changed in its fields: the points
   * it shaded and those the run before it had shaded (reset to Dark, -1), unless it reset
   * every point (ResetEveryPoint(): the fields did not hold the previous run, or the mesh
   * changed size).
   */
  bool ResetEveryPoint() const { return this->ResetEverything; }
  const std::vector<VertexId>& ShadedPoints() const { return this->Shaded; }
  const std::vector<VertexId>& ResetPoints() const { return this->PreviouslyShaded; }
  ///@}

  /// The points of cluster `c` of the last run, in increasing id order.
  const VertexId* ClusterBegin(std::int32_t c) const
  {
    return this->Members.data() + this->MemberOffsets[c];
  }
  const VertexId* ClusterEnd(std::int32_t c) const
  {
    return this->Members.data() + this->MemberOffsets[c + 1];
  }

  /// Forgets the previous run (call when the mesh changes).
  void ResetCoherence();

  /// The stratified sample of a Randomized run: ceil(fraction * n) points, one per stratum.
  static std::vector<VertexId> SampleVertices(VertexId n, double fraction, std::uint64_t seed);
  /// Whether `key` is in SampleVertices(keySpace, fraction, seed), in constant time.
  static bool IsSampled(
    std::int64_t key, std::int64_t keySpace, double fraction, std::uint64_t seed);
  /// The points p < n (increasing) whose `keys[p]` IsSampled: a piece's share of the sample.
  static std::vector<VertexId> PieceSamples(const std::int64_t* keys, VertexId n,
    std::int64_t keySpace, double fraction, std::uint64_t seed);
  /**
   * The points p < n (increasing) sampled by their position (3 doubles each): a point is
   * sampled with probability `fraction`, as a pure function of its coordinates' bits and
   * `seed` (-0 as +0), so a mesh split into pieces any way samples the same positions.
   */
  static std::vector<VertexId> PositionSamples(
    Coordinates points, VertexId n, double fraction, std::uint64_t seed);

private:
  /// Breadth-first growth from `seed` over specular points; appends them to Members.
  template <typename Admit>
  void Grow(const MeshGraph& graph, VertexId seed, std::int32_t cluster, const PointFields& fields,
    Admit&& admit);
  /// Resets what the previous sparse run wrote and starts a new shading epoch.
  void BeginSparseRun(VertexId n, const PointFields& fields, bool fieldsHoldPreviousRun);
  /// Shades `p` unless this run already did; true when it is specular.
  bool ShadeOnce(VertexId p, const VertexShading& shading, double brightThreshold,
    double specularThreshold, const PointFields& fields);
  /// Renumbers the clusters found in discovery order and computes the cluster table.
  void Finish(const VertexShading& shading, const PointFields& fields,
    std::vector<HighlightCluster>& clusters);

  /// Per-point working memory of a run, left ready for the next run (ShareScratch).
  struct RunScratch
  {
    LinkWalk Walk; ///< the run's walk over the graph: each weld group visited once
    std::vector<std::uint8_t> Marks; ///< Exact: per point, 0 between runs
    std::int64_t Bytes() const { return this->Walk.Bytes() + HeldBytes(this->Marks); }
  };

  std::vector<VertexId> Members;           ///< cluster points, cluster after cluster
  std::vector<std::int64_t> MemberOffsets; ///< start of each cluster in Members (and the end)
  std::vector<VertexId> Queue;
  std::shared_ptr<RunScratch> Scratch = std::make_shared<RunScratch>();
  std::vector<VertexId> Candidates;       ///< Exact: specular points found, kept to reuse memory
  std::vector<std::uint32_t> ShadedStamp; ///< Randomized: == Epoch when shaded this run
  std::uint32_t Epoch = 0;
  VertexId RunPoints = -1;      ///< the point count of the last sparse run (-1: none since a reset)
  std::vector<VertexId> Shaded; ///< sparse runs: points written this run
  std::vector<VertexId> PreviouslyShaded; ///< those of the run before, reset by this one
  bool ResetEverything = true;            ///< this sparse run reset every point
  std::vector<VertexId> PreviousSpecular; ///< clustered points of the previous run
  std::int64_t LastShadedCount = 0;
};

/**
 * Adds a further light's labels to `output` (numberOfPoints points): the larger intensity
 * and label, and the light's cluster id plus `clusterOffset` where the point has none yet
 * (a point in the highlights of two lights belongs to the first light's cluster).
 */
void MergeLight(const PointFields& light, const PointFields& output, std::int32_t clusterOffset,
  std::int64_t numberOfPoints);

/**
 * MergeLight at `points` only, and `light` reset there to an unshaded point's values
 * (Dark, intensity 0, no cluster): after a sparse run that wrote only `points` (its
 * ShadedPoints()) into `light`, the same merge as MergeLight's, and `light` as it was before
 * the run when it was all unshaded. Intensities are never negative, so an unshaded entry
 * changes nothing in a merge.
 */
void MergeLightAt(const PointFields& light, const PointFields& output, std::int32_t clusterOffset,
  const std::vector<VertexId>& points);

/// Sets `points` of `fields` to an unshaded point's values.
void ClearPoints(const PointFields& fields, const std::vector<VertexId>& points);

/**
 * Appends the member lists of `search`'s clusters 0..count-1 to `members` (each cluster's
 * points in increasing order, after `offsets` gets where it starts): only the points whose
 * merged id in `clusterId` is the cluster's own (its id plus `clusterOffset`).
 */
void AppendMembers(const HighlightClusterSearch& search, std::int32_t count,
  const std::int32_t* clusterId, std::int32_t clusterOffset, std::vector<std::int64_t>& members,
  std::vector<std::int64_t>& offsets);

}

#endif
