// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file MeshGraph.h
 * @brief Vertex adjacency of a polygon mesh on its welded vertex set.
 *
 * Highlight clusters are connected along mesh edges of the *welded* mesh: points with
 * exactly equal coordinates count as one vertex, so an STL triangle soup or a mesh with
 * split normals does not fall apart into one cluster per triangle. The graph keeps the
 * original points (each keeps its own normal and label) and links them two ways:
 * polygon edges, and membership of the same weld group.
 *
 * Built once per geometry change; the per-frame passes only read it.
 */
#ifndef ToonHighlights_MeshGraph_h
#define ToonHighlights_MeshGraph_h

#include "Coordinates.h"
#include "HeldBytes.h"
#include "HugePages.h"

#include <algorithm>
#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace toon
{

using VertexId = std::int32_t;

/// Polygons as a compressed list: cell c uses Connectivity[Offsets[c] .. Offsets[c+1]).
struct PolygonList
{
  const std::int64_t* Offsets = nullptr; ///< NumberOfCells + 1 entries
  const std::int64_t* Connectivity = nullptr;
  std::int64_t NumberOfCells = 0;
};

class MeshGraph
{
public:
  /// A range's work: the items [first, end).
  using RangeBody = std::function<void(std::int64_t first, std::int64_t end)>;
  /**
   * Runs a RangeBody over ranges that cover [0, count) exactly once, each range once, on
   * threads if it has them (the filters give vtkSMPTools::For). Empty: one range.
   */
  using RangeRunner = std::function<void(std::int64_t count, const RangeBody& body)>;

  /**
   * Builds the graph of `numberOfPoints` points (xyz interleaved) and `polygons`.
   * Points with a NaN or infinite coordinate are never welded to another point.
   * Polygons with fewer than three points, or with an index outside [0, numberOfPoints),
   * are skipped and counted in SkippedPolygons(). Returns false with `error` set when the
   * mesh cannot be represented (too many points for 32-bit vertex ids). `run` may give the
   * welding to threads (the same graph on any number).
   */
  bool Build(Coordinates points, std::int64_t numberOfPoints, const PolygonList& polygons,
    std::string* error, const RangeRunner& run = {});

  /**
   * The same polygons with their points moved (a time step of a deforming mesh): the edge
   * adjacency stays, the weld groups are made again from `points`. Returns true when the
   * groups changed (points came together or apart), false when the whole graph is as a
   * fresh Build on `points` would make it. O(points); `run` as for Build.
   */
  bool UpdatePoints(Coordinates points, const RangeRunner& run = {});

  VertexId NumberOfPoints() const { return this->PointCount; }
  /// Bytes held.
  std::int64_t Bytes() const
  {
    return HeldBytes(this->NeighborOffsets, this->Neighbors, this->WeldGroupOf, this->WeldOffsets,
      this->WeldMembers, this->PolygonUsable);
  }
  VertexId NumberOfWeldedVertices() const { return this->WeldCount; }
  std::int64_t SkippedPolygons() const { return this->Skipped; }

  /// Points that share a polygon edge with `p` (sorted, without duplicates or `p`).
  const VertexId* NeighborsBegin(VertexId p) const
  {
    return this->Neighbors.data() + this->NeighborOffsets[p];
  }
  const VertexId* NeighborsEnd(VertexId p) const
  {
    return this->Neighbors.data() + this->NeighborOffsets[p + 1];
  }

  /// The weld group of `p` and its points (including `p`), in increasing id order.
  VertexId WeldGroup(VertexId p) const { return this->WeldGroupOf[p]; }
  const VertexId* WeldMembersBegin(VertexId p) const
  {
    return this->GroupMembersBegin(this->WeldGroupOf[p]);
  }
  const VertexId* WeldMembersEnd(VertexId p) const
  {
    return this->GroupMembersEnd(this->WeldGroupOf[p]);
  }

  /// The number of points in the weld group of `p` (1: a point of its own).
  VertexId WeldGroupSize(VertexId p) const
  {
    return static_cast<VertexId>(this->WeldMembersEnd(p) - this->WeldMembersBegin(p));
  }

  /**
   * Area-weighted vertex normals of the welded mesh (Newell's polygon normal summed over
   * the polygons around each weld group), written as unit vectors for every point of the
   * group. Where the sum vanishes (an isolated point, normals that cancel) the normal
   * is (0, 0, 0), which the shading treats as invalid. `normals` holds 3 * NumberOfPoints().
   */
  void ComputeWeldedNormals(Coordinates points, const PolygonList& polygons, double* normals) const;

  /**
   * ComputeWeldedNormals in two steps, for a mesh split into pieces whose shared points sum
   * the pieces' polygons (PieceMerge.h): the Newell sums per weld group (3 per group) over
   * the polygons not marked in `skip` (one flag per polygon, may be null: every polygon),
   * and the unit normals of every point from such sums.
   */
  std::vector<double> WeldedNormalSums(
    Coordinates points, const PolygonList& polygons, const std::uint8_t* skip) const;

  /**
   * WeldedNormalSums by parts, each an equal range of the polygons (one per thread), with
   * the same sums bit for bit: each group's sum is still added up in polygon order. A part
   * adds straight into the sums of the groups that no earlier part touches and queues its
   * other additions, which AddQueuedNormalSums makes afterwards, part by part. The plan
   * (each group's first part; none for a single part) is made once per connectivity and
   * part count.
   * Per evaluation: zero `sums`, PartNormalSums for every part (thread safe for distinct
   * parts), then AddQueuedNormalSums.
   */
  struct NormalSumPlan
  {
    struct Addition
    {
      VertexId Group;
      double Area[3];
    };
    int Parts = 0;
    std::vector<std::uint8_t> FirstPart;       ///< per weld group (empty for one part)
    std::vector<std::vector<Addition>> Queued; ///< per part, in polygon order
  };
  void PlanNormalSums(const PolygonList& polygons, int parts, NormalSumPlan& plan) const;
  void PartNormalSums(Coordinates points, const PolygonList& polygons, const std::uint8_t* skip,
    int part, NormalSumPlan& plan, double* sums) const;
  static void AddQueuedNormalSums(NormalSumPlan& plan, double* sums);

  /// `sums` may be `normals` when every weld group is a single point.
  void NormalsFromSums(const double* sums, double* normals) const;
  /// NormalsFromSums for points [first, end) (thread safe for disjoint ranges).
  void NormalsFromSums(const double* sums, double* normals, VertexId first, VertexId end) const;
  /// A normal sum as a unit vector, (0, 0, 0) where it vanishes or is not finite.
  static void UnitNormal(const double* sum, double* out);

  /// The weld groups on the boundary of the polygons not marked in `skip` (may be null):
  /// those of the edges that an odd number of them use. Increasing order.
  std::vector<VertexId> BoundaryWeldGroups(
    const PolygonList& polygons, const std::uint8_t* skip) const;

  /// The first point of weld group `group`.
  VertexId WeldGroupFirst(VertexId group) const { return *this->GroupMembersBegin(group); }

  /**
   * NormalSmoothing (X-Toon's abstracted normals): `rings` rounds of averaging over the
   * welded one-ring. Each round gives every weld group the normalized sum of its points'
   * normals and of their edge neighbours' (the input's zero normals count as nothing); a
   * group whose sum vanishes keeps its points' normals. Rings of 0 copy `normals`.
   * `normals` and `out` hold 3 * NumberOfPoints() and may not overlap. Time
   * O(rings (points + polygon corners)).
   */
  void SmoothNormals(Coordinates normals, int rings, double* out) const;
  /// One group's step of SmoothNormals: the normalized sum over `previous`; false (and
  /// `normal` untouched) where it vanishes.
  bool SmoothedGroupNormal(const double* previous, VertexId group, double normal[3]) const;
  /// Writes `normal` to every point of weld group `group` in `out`.
  void SetGroupNormal(VertexId group, const double normal[3], double* out) const;

  /// The mean length of the polygon edges (each edge once; 0 without edges): the mesh's
  /// typical spacing. Edges with a non-finite length are left out. On meshes of more than
  /// EdgeSamples points, the edges of every EdgeStride()-th point only (from its smaller
  /// end, as every edge is counted): an estimate in O(EdgeSamples), the same for the same
  /// points whoever asks.
  double MeanEdgeLength(Coordinates points) const;
  /// MeanEdgeLength's sum and count (pieces of a mesh add theirs), and their mean (0 for
  /// no edges). O(EdgeSamples) edges: one pass, no threads needed.
  std::pair<double, std::int64_t> EdgeLengths(Coordinates points) const;
  static double MeanOf(const std::pair<double, std::int64_t>& edges);
  /// The most points whose edges MeanEdgeLength measures, and the stride that keeps it so.
  static constexpr VertexId EdgeSamples = 1 << 13;
  VertexId EdgeStride() const
  {
    return static_cast<VertexId>(
      (std::int64_t{ this->PointCount } + EdgeSamples - 1) / EdgeSamples);
  }

private:
  friend class LinkWalk;
  void Weld(Coordinates points, const RangeRunner& run);
  /// A point at the position of an earlier one: `First` is the smallest id there.
  struct Coincidence
  {
    VertexId Point;
    VertexId First;
  };
  /// Every point whose finite coordinates equal an earlier point's, with that earlier
  /// point. `fresh`: a new mesh's (its scratch asks for huge pages; a time step's comes from
  /// memory freed by the step before).
  std::vector<Coincidence> Coincident(Coordinates points, bool fresh, const RangeRunner& run) const;
  template <typename Real>
  std::vector<Coincidence> CoincidentIn(
    const Real* points, bool fresh, const RangeRunner& run) const;
  /// The weld group of each point into `groupOf` (numbered by their smallest point ids) from
  /// Coincident's answer; returns the number of groups.
  VertexId GroupsOf(
    const std::vector<Coincidence>& coincident, std::vector<VertexId>& groupOf) const;
  /// PartNormalSums of cells [first, end) when every polygon is a usable triangle.
  template <typename Real>
  void TriangleNormalSums(const Real* points, const std::int64_t* connectivity,
    const std::uint8_t* skip, std::int64_t first, std::int64_t end, int part, NormalSumPlan& plan,
    double* sums) const;
  /// EdgeLengths on the coordinate type at hand.
  template <typename Real>
  std::pair<double, std::int64_t> EdgeLengthsOf(const Real* points) const;
  /// WeldCount, WeldOffsets and WeldMembers from WeldGroupOf's `groups` groups.
  void IndexWelds(VertexId groups);
  VertexId PointCount = 0;
  VertexId WeldCount = 0;
  std::int64_t Skipped = 0;
  std::vector<std::int64_t> NeighborOffsets;
  std::vector<VertexId> Neighbors;
  std::vector<VertexId> WeldGroupOf;
  // The points of each weld group: WeldMembers[WeldOffsets[g] .. WeldOffsets[g + 1]). When no
  // point is welded to another (most meshes but triangle soups), group g is point g alone:
  // both are left empty, and its one member is read from WeldGroupOf[g] (which is g).
  std::vector<VertexId> WeldOffsets;
  std::vector<VertexId> WeldMembers;
  const VertexId* GroupMembersBegin(VertexId group) const
  {
    return this->WeldOffsets.empty() ? this->WeldGroupOf.data() + group
                                     : this->WeldMembers.data() + this->WeldOffsets[group];
  }
  const VertexId* GroupMembersEnd(VertexId group) const
  {
    return this->WeldOffsets.empty() ? this->WeldGroupOf.data() + group + 1
                                     : this->WeldMembers.data() + this->WeldOffsets[group + 1];
  }
  std::vector<std::uint8_t> PolygonUsable;
};

/**
 * One walk over the links of a MeshGraph (a breadth-first search, a pass of cluster growth):
 * polygon edges, and weld partners. A weld group of k points links each of them to the
 * k - 1 others, k^2 links in all: thousands of points on one position (a float32 mesh
 * collapsed far from the origin) would make every walk quadratic. A walk goes through each
 * weld group once instead: the first time it reaches one of its points it visits all the
 * others, and later never again. Every point reachable is still reached, so a search that
 * admits points by a property of the point alone (its label) finds the same components.
 * Cost: O(points + polygon corners) per walk, plus one stamp per weld group.
 */
class LinkWalk
{
public:
  /// Starts a new walk over `graph` (constant time but for the first walk or a bigger graph).
  void Begin(const MeshGraph& graph)
  {
    if (this->Stamp.size() != static_cast<std::size_t>(graph.WeldCount))
    {
      ReserveHuge(this->Stamp, static_cast<std::size_t>(graph.WeldCount));
      this->Stamp.assign(static_cast<std::size_t>(graph.WeldCount), 0);
      this->Epoch = 0;
    }
    if (++this->Epoch == 0) // wrapped around: forget every stamp
    {
      std::fill(this->Stamp.begin(), this->Stamp.end(), 0);
      this->Epoch = 1;
    }
  }

  /// Bytes held (a stamp per weld group).
  std::int64_t Bytes() const { return HeldBytes(this->Stamp); }

  /// True the first time this walk reaches weld group `group`.
  bool FirstVisit(VertexId group)
  {
    std::uint32_t& stamp = this->Stamp[static_cast<std::size_t>(group)];
    const bool first = stamp != this->Epoch;
    stamp = this->Epoch;
    return first;
  }

  /// Calls `visit(q)` for the edge neighbours of `p`, then, the first time the walk reaches
  /// `p`'s weld group, for its other points.
  template <typename Visitor>
  void ForEachLinkedPoint(const MeshGraph& graph, VertexId p, Visitor&& visit)
  {
    for (const VertexId* q = graph.NeighborsBegin(p); q != graph.NeighborsEnd(p); ++q)
    {
      visit(*q);
    }
    if (graph.WeldGroupSize(p) > 1 && this->FirstVisit(graph.WeldGroup(p)))
    {
      for (const VertexId* q = graph.WeldMembersBegin(p); q != graph.WeldMembersEnd(p); ++q)
      {
        if (*q != p)
        {
          visit(*q);
        }
      }
    }
  }

private:
  std::vector<std::uint32_t> Stamp; ///< per weld group: the walk that last reached it
  std::uint32_t Epoch = 0;
};

}

#endif
