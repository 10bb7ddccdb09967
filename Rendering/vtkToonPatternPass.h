// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkToonPatternPass
 * @brief   The projected pattern drawn in a pass of its own, over the triangles that can
 *          show it. Private to ToonHighlights::Rendering.
 *
 * A software renderer (Mesa's llvmpipe, ParaView's renderer without a GPU) runs both sides
 * of a shader's branch for every fragment, under a mask: the pattern's projection and its
 * texture reads cost it on every pixel of the mesh, highlight or not. So an opaque surface
 * is drawn in two passes (vtkToonShading::UsesPatternPass): VTK's draw with the tones alone,
 * then, with the whole program at depth GL_LEQUAL, only the triangles whose provoking vertex
 * (the last: it gives the flat projector id) has a projector. The second pass draws the same
 * pixels the one-pass program would (outside its frustum the whole program draws the tone),
 * at the pattern's cost only where a pattern can appear.
 *
 * The triangles are VTK's own (its triangle index buffer, read back in chunks when VTK
 * rebuilt it from other polygons, so the order and the provoking vertices are VTK's),
 * grouped by provoking vertex. The set of
 * vertices with a projector follows the projector attribute's changed indices
 * (vtkToonVertexAttributes), and the pass's index buffer is rebuilt from it when it changed:
 * both O(highlight) per frame.
 */
#ifndef vtkToonPatternPass_h
#define vtkToonPatternPass_h

#include "vtkOpenGLHelper.h"
#include "vtkStateStorage.h"
#include "vtkType.h"

#include <utility>
#include <vector>

class vtkOpenGLIndexBufferObject;
class vtkToonVertexAttributes;
class vtkWindow;

class vtkToonPatternPass
{
public:
  vtkToonPatternPass();

  /// The pass's program, vertex array and index buffer, for the mapper's UpdateShaders.
  vtkOpenGLHelper& GetHelper() { return this->Helper; }

  /// VTK rebuilt its triangle index buffer from `triangles` (what it is made of): read it
  /// again before the next Update unless that is what it was made of.
  void Invalidate(const vtkStateStorage& triangles);

  /// Where a piece's triangles are in the pass's index buffer: [begin, end) in indices.
  using Range = std::pair<vtkIdType, vtkIdType>;

  /**
   * Brings the pass's index buffer up to date (the GL context current): `triangles` is
   * VTK's triangle index buffer, `attributes` the toon attributes as the mapper last sent
   * them, `pieces` each piece's [first, next) vertex in the buffers, ascending. Fills
   * `ranges` (one per piece) and returns the bytes read back and sent.
   */
  vtkTypeInt64 Update(vtkOpenGLIndexBufferObject* triangles,
    const vtkToonVertexAttributes& attributes,
    const std::vector<std::pair<vtkIdType, vtkIdType>>& pieces, std::vector<Range>& ranges);

  /// Bytes held on the CPU and in the pass's index buffer.
  vtkTypeInt64 GetHeldBytes() const;

  /// Times VTK's triangles were read back and grouped.
  int GetReadCount() const { return this->ReadCount; }

  /// Meshes of more triangles are drawn in one pass: the pass's grouping holds about 10 bytes
  /// a triangle, and what it saves is bounded by the pixels of the view, not by the mesh.
  static constexpr vtkIdType MaximumTriangles = vtkIdType{ 1 } << 22;

  void ReleaseGraphicsResources(vtkWindow* window);

private:
  /// Reads VTK's triangles back and groups them by provoking vertex; returns the bytes read.
  vtkTypeInt64 Group(vtkOpenGLIndexBufferObject* triangles, unsigned int vertices);

  vtkOpenGLHelper Helper;
  bool Read = false;         ///< ByVertex holds VTK's current triangles
  vtkStateStorage Triangles; ///< what they were made of
  int ReadCount = 0;
  /// VTK's triangles grouped by provoking vertex, each as its first two indices (the third
  /// is the vertex): vertex v's are ByVertex[2 * First[v], 2 * First[v + 1]).
  std::vector<unsigned int> ByVertex;
  std::vector<unsigned int> First;
  /// The vertices with a projector, ascending, as of projector attribute generation Seen.
  std::vector<unsigned int> Marked;
  unsigned long Seen = 0;
  bool Stale = true;                 ///< the index buffer is not of Marked and Pieces
  std::vector<unsigned int> Indices; ///< what the pass's index buffer holds
  std::vector<std::pair<vtkIdType, vtkIdType>> Pieces; ///< what Indices was built for
  std::vector<Range> Ranges;                           ///< and where each piece is in it
};

#endif
