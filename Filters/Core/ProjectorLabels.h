// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file ProjectorLabels.h
 * @brief Which projector each mesh point draws with: its cluster's, dilated by one ring of
 *        polygons, in time proportional to the clusters.
 *
 * The mappers pass the projector id as a flat per-vertex attribute: a triangle takes the id
 * of its provoking vertex. For the pattern to reach the border of a highlight, every vertex
 * of a polygon that touches a cluster must name that cluster, so the points outside every
 * cluster take the lowest-numbered cluster of a polygon they share with one.
 */
#ifndef ToonHighlights_ProjectorLabels_h
#define ToonHighlights_ProjectorLabels_h

#include "HeldBytes.h"
#include "MeshGraph.h"

#include <cstdint>
#include <functional>
#include <limits>
#include <vector>

namespace toon
{

/**
 * The polygons around each point of a polygon list. The list itself is not copied: this
 * object views it (the caller keeps its storage alive and calls Rebind() when the same
 * connectivity moves to other storage) and holds only the point-to-polygon links.
 */
class PointPolygons
{
public:
  /// The most points, and polygons, a list can link: ids are held in 32 bits (half the
  /// memory of VTK's 64-bit ones; the cluster filter has the same bound on points).
  static constexpr std::int64_t MaximumCount = std::numeric_limits<std::int32_t>::max();

  /**
   * Links the points [0, numberOfPoints) to the polygons of `polygons` that use them.
   * Indices outside that range are ignored (the cluster filter skips such polygons too).
   * Needs at most MaximumCount points and polygons (the caller checks).
   */
  void Build(const PolygonList& polygons, std::int64_t numberOfPoints);

  /// The list Build() was given, now in other storage (a time step's new cell arrays of
  /// the same connectivity).
  void Rebind(const PolygonList& polygons) { this->Polygons = polygons; }

  std::int64_t NumberOfPoints() const
  {
    return static_cast<std::int64_t>(this->PointOffsets.size()) - 1;
  }

  /// Bytes held (the links; the viewed list is the caller's).
  std::int64_t Bytes() const { return HeldBytes(this->PointOffsets, this->Cells); }

  /// Calls `visit(q)` for every point of every polygon around `p` (`p` itself included,
  /// a point repeated for each polygon that has it; only points in range).
  template <typename Visitor>
  void ForEachPointAround(std::int64_t p, Visitor&& visit) const
  {
    const std::int64_t n = this->NumberOfPoints();
    if (this->Triangles)
    {
      // Polygon c is at 3c: one read of the list per polygon instead of two.
      for (std::int64_t j = this->PointOffsets[p]; j < this->PointOffsets[p + 1]; ++j)
      {
        const std::int64_t* corners = this->Polygons.Connectivity +
          3 * std::int64_t{ this->Cells[static_cast<std::size_t>(j)] };
        for (int k = 0; k < 3; ++k)
        {
          const std::int64_t q = corners[k];
          if (q >= 0 && q < n)
          {
            visit(q);
          }
        }
      }
      return;
    }
    for (std::int64_t j = this->PointOffsets[p]; j < this->PointOffsets[p + 1]; ++j)
    {
      const std::int64_t cell = this->Cells[static_cast<std::size_t>(j)];
      for (std::int64_t k = this->Polygons.Offsets[cell]; k < this->Polygons.Offsets[cell + 1]; ++k)
      {
        const std::int64_t q = this->Polygons.Connectivity[k];
        if (q >= 0 && q < n)
        {
          visit(q);
        }
      }
    }
  }

  /// Calls `visit(begin, end)` with the point ids of every polygon around `p`, as listed:
  /// ids outside [0, NumberOfPoints()) are the caller's to skip.
  template <typename Visitor>
  void ForEachPolygonAround(std::int64_t p, Visitor&& visit) const
  {
    for (std::int64_t j = this->PointOffsets[p]; j < this->PointOffsets[p + 1]; ++j)
    {
      const std::int64_t cell = this->Cells[static_cast<std::size_t>(j)];
      visit(this->Polygons.Connectivity + this->Polygons.Offsets[cell],
        this->Polygons.Connectivity + this->Polygons.Offsets[cell + 1]);
    }
  }

private:
  PolygonList Polygons;                   ///< viewed, not owned
  bool Triangles = false;                 ///< every polygon a triangle, listed from 0
  std::vector<std::int64_t> PointOffsets; ///< point p: Cells[PointOffsets[p]..[p+1])
  std::vector<std::int32_t> Cells;
};

/**
 * Writes the projector id of every point into a float array the caller keeps between frames:
 * -1 outside every cluster and its ring. Only the entries the previous call wrote are reset,
 * so a frame costs time proportional to the clusters and their one ring.
 */
class ProjectorLabels
{
public:
  /**
   * `labels` holds links.NumberOfPoints() entries, all -1 but those this object wrote on
   * its previous call (call Forget() when the array is new). `members[c]` lists the points
   * of projector c, each in range. The first `live` lists (all by default) are the
   * clusters: their points, then their rings. The others (fading projectors of clusters
   * that vanished) take, in order, their points and then their rings where no cluster did.
   */
  void Assign(const PointPolygons& links, const std::vector<std::vector<std::int64_t>>& members,
    float* labels, std::size_t live = static_cast<std::size_t>(-1));
  /**
   * The same, and then, group by group after the rings, the points of `reach[c]` (the
   * points in projector c's frustum, when the pattern is drawn whole beyond its highlight)
   * and their rings, where no cluster point or ring claimed them. `reach` is as long as
   * `members`.
   */
  void Assign(const PointPolygons& links, const std::vector<std::vector<std::int64_t>>& members,
    const std::vector<std::vector<std::int64_t>>& reach, float* labels,
    std::size_t live = static_cast<std::size_t>(-1));
  /**
   * The same, with the rings of the reach given: `rings[c]` lists the points around
   * members[c] and reach[c] that are in neither (a flood that found reach[c] from members[c]
   * meets exactly those outside its frustum). The same labels and stages, for a pass over
   * those lists instead of the polygons around every reach point. `rings` empty: as above.
   */
  void Assign(const PointPolygons& links, const std::vector<std::vector<std::int64_t>>& members,
    const std::vector<std::vector<std::int64_t>>& reach,
    const std::vector<std::vector<std::int64_t>>& rings, float* labels,
    std::size_t live = static_cast<std::size_t>(-1));

  /// Whether the pattern of cluster `c` cannot reach point `p` (it lies outside that
  /// projector's frustum): a function of the point's position, the same on every piece.
  using Unreached = std::function<bool(std::size_t c, std::int64_t p)>;
  /**
   * The same, except where a cluster's claim wins over a fading projector's at a point the
   * cluster's pattern cannot reach (`unreached`): there the fading projector's best claim
   * takes the point, so a fading pattern shows wherever a live one does not draw (a
   * highlight that merged into another fades out whole, instead of losing its points to
   * the merged cluster). OtherClaims() then lists, for every point with claims of both
   * kinds, the best claim of the kind that did not win. `unreached` empty: as above.
   * `seams` false (a mesh in one piece: no seam compares claims): the same labels, without
   * WrittenStages() and OtherClaims() (both left empty), for a pass over the points both
   * kinds claimed instead of a lookup per entry the clusters wrote.
   */
  void Assign(const PointPolygons& links, const std::vector<std::vector<std::int64_t>>& members,
    const std::vector<std::vector<std::int64_t>>& reach,
    const std::vector<std::vector<std::int64_t>>& rings, float* labels, std::size_t live,
    const Unreached& unreached, bool seams = true);

  /// The array was replaced by one filled with -1: nothing to reset on the next call.
  void Forget()
  {
    this->Assigned.clear();
    this->Reset.clear();
  }

  ///@{
  /// The entries the last call may have changed: those it wrote and those it reset.
  const std::vector<std::int64_t>& Written() const { return this->Assigned; }
  const std::vector<std::int64_t>& ResetEntries() const { return this->Reset; }
  ///@}

  /**
   * What claimed each Written() entry, in the order claims go (a lower stage wins, then a
   * lower id): 0 a cluster's point, 1 its ring, 2 its reach, 3..5 the same for the fading
   * projectors. Pieces of a distributed mesh compare claims at their seams with it.
   */
  const std::vector<std::uint8_t>& WrittenStages() const { return this->Stages; }
  /// The first of the fading projectors' stages.
  static constexpr std::uint8_t FirstFadingStage = 3;

  /// A claim on a Written() entry: that entry's index in Written(), the projector, the stage.
  struct Claim
  {
    std::size_t Entry;
    float Projector;
    std::uint8_t Stage;
  };
  /// Assign() with `unreached`: for the entries a cluster and a fading projector both
  /// claimed, the best claim of the kind that did not win (in entry order). Pieces of a
  /// distributed mesh need both kinds at their seams to choose as the whole mesh would.
  const std::vector<Claim>& OtherClaims() const { return this->Others; }

  /// Bytes held.
  std::int64_t Bytes() const
  {
    return HeldBytes(this->Assigned, this->Reset, this->Stages, this->Others);
  }

private:
  std::vector<std::int64_t> Assigned; ///< entries written by the last call
  std::vector<std::uint8_t> Stages;   ///< what claimed each of them
  std::vector<std::int64_t> Reset;    ///< entries the last call reset (the call before's)
  std::vector<Claim> Others;          ///< OtherClaims()
};

}

#endif
