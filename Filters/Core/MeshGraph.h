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

#include <cstdint>
#include <string>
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
  /**
   * Builds the graph of `numberOfPoints` points (xyz interleaved) and `polygons`.
   * Points with a NaN or infinite coordinate are never welded to another point.
   * Polygons with fewer than three points, or with an index outside [0, numberOfPoints),
   * are skipped and counted in SkippedPolygons(). Returns false with `error` set when the
   * mesh cannot be represented (too many points for 32-bit vertex ids).
   */
  bool Build(const double* points, std::int64_t numberOfPoints, const PolygonList& polygons,
    std::string* error);

  VertexId NumberOfPoints() const { return this->PointCount; }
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
    return this->WeldMembers.data() + this->WeldOffsets[this->WeldGroupOf[p]];
  }
  const VertexId* WeldMembersEnd(VertexId p) const
  {
    return this->WeldMembers.data() + this->WeldOffsets[this->WeldGroupOf[p] + 1];
  }

  /// Calls `visit(q)` for every point linked to `p`: edge neighbours, then weld partners.
  template <typename Visitor>
  void ForEachLinkedPoint(VertexId p, Visitor&& visit) const
  {
    for (const VertexId* q = this->NeighborsBegin(p); q != this->NeighborsEnd(p); ++q)
    {
      visit(*q);
    }
    for (const VertexId* q = this->WeldMembersBegin(p); q != this->WeldMembersEnd(p); ++q)
    {
      if (*q != p)
      {
        visit(*q);
      }
    }
  }

  /**
   * Area-weighted vertex normals of the welded mesh (Newell's polygon normal summed over
   * the polygons around each weld group), written as unit vectors for every point of the
   * group. Where the sum vanishes (an isolated point, normals that cancel) the normal
   * is (0, 0, 0), which the shading treats as invalid. `normals` holds 3 * NumberOfPoints().
   */
  void ComputeWeldedNormals(
    const double* points, const PolygonList& polygons, double* normals) const;

private:
  VertexId PointCount = 0;
  VertexId WeldCount = 0;
  std::int64_t Skipped = 0;
  std::vector<std::int64_t> NeighborOffsets;
  std::vector<VertexId> Neighbors;
  std::vector<VertexId> WeldGroupOf;
  std::vector<VertexId> WeldOffsets;
  std::vector<VertexId> WeldMembers;
  std::vector<std::uint8_t> PolygonUsable;
};

}

#endif
