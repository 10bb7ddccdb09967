// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file PieceMerge.h
 * @brief Highlight clusters of a mesh split into pieces (ParaView's MPI ranks) made those of
 *        the whole mesh: the arithmetic, without any communication.
 *
 * Each piece (rank) clusters its own polygons. A highlight that crosses a piece boundary is
 * then found as one part per piece; the parts touch at the points the pieces share. The
 * pieces name a point by its coordinates (PointKey: the cluster filter's welding rule,
 * exactly equal coordinates are one vertex), so no global numbering is needed.
 *
 * What a piece contributes (PieceClusters), gathered from every piece in rank order:
 * - a ClusterPart per local cluster: the sums over its points that no other piece holds;
 * - a SharedMember per clustered point that other pieces may hold too (the piece's
 *   boundary), with what the table needs of it.
 * MergePieces, run identically on every rank over the gathered pieces, joins the parts that
 * share a point (a union-find; only parts of the same light), counts a shared point once
 * (in the lowest rank that clusters it) and makes the global cluster table with the same
 * rules as one piece holding the whole mesh (HighlightClusterSearch): the mean position
 * and mean unit normal (the peak's normal where the normals cancel), the peak intensity
 * (ties: the smaller order key), clusters in light order, then by their smallest order key.
 * The order key of a point is its global id when the mesh has global point ids (then the
 * order is one piece's on the whole mesh numbered by those ids), else rank * 2^40 + local
 * id. Sums are made in a fixed order, so every rank computes the same bits; against one
 * piece holding the whole mesh they differ only by rounding (the order of the additions).
 *
 * SumSharedNormals does the same for the area-weighted normal sums of the shared points,
 * before any clustering: each piece sums the polygons it owns, and a shared point's normal
 * is the sum over every piece.
 */
#ifndef ToonHighlights_PieceMerge_h
#define ToonHighlights_PieceMerge_h

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace toon
{

/// A point as every piece names it: its coordinates' bits (-0 taken as +0).
struct PointKey
{
  std::array<std::uint64_t, 3> Bits{};

  static PointKey Of(const double* x);
  /// The coordinates back.
  void Coordinates(double* x) const;
  friend bool operator<(const PointKey& a, const PointKey& b) { return a.Bits < b.Bits; }
  friend bool operator==(const PointKey& a, const PointKey& b) { return a.Bits == b.Bits; }
};

/// Order keys without global ids: the rank, then the local id.
std::int64_t RankOrderKey(int rank, std::int64_t localId);

/// The sums of a local cluster over its points that no other piece holds.
struct ClusterPart
{
  std::int32_t Light = 0;
  std::int64_t Count = 0;
  double Origin[3] = { 0.0, 0.0, 0.0 }; ///< the positions are summed relative to it
  double Offset[3] = { 0.0, 0.0, 0.0 }; ///< sum of (x - Origin)
  double NormalSum[3] = { 0.0, 0.0, 0.0 };
  double PeakIntensity = 0.0;
  std::int64_t PeakOrder = -1; ///< -1: no point of its own (every point shared)
  std::int64_t PeakLocalId = -1;
  double PeakNormal[3] = { 0.0, 0.0, 0.0 };
  std::int64_t FirstOrder = -1; ///< smallest order key, -1 when Count is 0
};

/// A clustered point that other pieces may hold too.
struct SharedMember
{
  PointKey Key;
  std::int32_t Cluster = 0; ///< local cluster index
  double Intensity = 0.0;
  double Normal[3] = { 0.0, 0.0, 0.0 }; ///< unit
  std::int64_t Order = 0;
  std::int64_t LocalId = 0;
};

/// One piece's contribution.
struct PieceClusters
{
  std::vector<ClusterPart> Parts;
  std::vector<SharedMember> Shared;
};

/// A cluster of the whole mesh.
struct GlobalCluster
{
  std::int32_t Light = 0;
  std::int64_t VertexCount = 0;
  double Center[3] = { 0.0, 0.0, 0.0 };
  double MeanNormal[3] = { 0.0, 0.0, 0.0 };
  double PeakIntensity = 0.0;
  std::int64_t PeakOrder = -1;
  int PeakRank = -1; ///< the piece whose point is the peak, and its id there
  std::int64_t PeakLocalId = -1;
};

struct MergedClusters
{
  std::vector<GlobalCluster> Clusters;
  /// The global cluster of each piece's local clusters: GlobalOf[rank][local].
  std::vector<std::vector<std::int32_t>> GlobalOf;
};

/// The global clusters of `pieces` (one per rank, in rank order).
MergedClusters MergePieces(const std::vector<PieceClusters>& pieces);

/// A point of a cluster as a piece sends it, for the whole cluster's point list.
struct ClusterPoint
{
  std::int32_t Cluster = 0;
  std::int64_t Order = 0;
  double X[3] = { 0.0, 0.0, 0.0 };
};

/**
 * Each of `clusters` clusters' points from every piece's `pieces[r]` (rank order): a
 * position of a cluster once, from the lowest rank sending it (the table's counting rule),
 * ordered by order key (equal keys in rank order). The same on every rank.
 */
std::vector<std::vector<ClusterPoint>> WholeClusters(
  const std::vector<std::vector<ClusterPoint>>& pieces, std::size_t clusters);

/**
 * The normal sums of `rank`'s shared points over every piece: `keys[r]` and `sums[r]` (3
 * per key) are piece r's shared points and its sums over the polygons it owns; returns the
 * totals for `keys[rank]`, each summed in rank order (every rank gets the same bits).
 */
std::vector<double> SumSharedNormals(const std::vector<std::vector<PointKey>>& keys,
  const std::vector<std::vector<double>>& sums, int rank);

}

#endif
