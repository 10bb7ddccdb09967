// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkToonCompositePolyDataMapper
 * @brief   The toon look of vtkToonPolyDataMapper for composite data.
 *
 * A vtkCompositePolyDataMapper2 whose helpers (the mappers that draw batches of blocks)
 * shade with a vtkToonShading, the same object and code vtkToonPolyDataMapper uses. Each
 * block carries its own clusters and projectors (run vtkHighlightClusterFilter and
 * vtkHighlightProjectorFilter on the composite data set: the pipeline runs them block by
 * block); the helper puts the projectors of all the blocks it draws into one texture, and
 * each block reads its own through an offset.
 *
 * The toon attributes (label, projector id) of all the blocks live in buffers of the
 * helper's own, updated only where they changed, and VTK's buffers are rebuilt only when
 * what VTK draws changed (see vtkToonShading::NeedToRebuildBuffers): a camera move sends
 * the changed ranges and the projectors, not every buffer of every block.
 *
 * This is the mapper of ParaView's "Toon Highlights" representation; it works as well for a
 * plain VTK pipeline with a vtkMultiBlockDataSet.
 */
#ifndef vtkToonCompositePolyDataMapper_h
#define vtkToonCompositePolyDataMapper_h

#include "ToonHighlightsRenderingModule.h" // for export macro
#include "vtkCompositePolyDataMapper2.h"
#include "vtkSmartPointer.h" // for vtkSmartPointer
#include "vtkStateStorage.h" // for vtkStateStorage

class vtkToonShading;

class TOONHIGHLIGHTSRENDERING_EXPORT vtkToonCompositePolyDataMapper
  : public vtkCompositePolyDataMapper2
{
public:
  static vtkToonCompositePolyDataMapper* New();
  vtkTypeMacro(vtkToonCompositePolyDataMapper, vtkCompositePolyDataMapper2);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The toon look (never null); may be shared with other toon mappers.
  void SetShading(vtkToonShading* shading);
  vtkToonShading* GetShading() const;
  ///@}

  ///@{
  /// Bytes sent to the GPU so far by all helpers (see vtkToonPolyDataMapper::GetUploadedBytes:
  /// after a camera move, only the toon attributes' changed ranges and the projectors; VTK's
  /// buffers only when what VTK draws changed), and the times they built VTK's buffers.
  vtkTypeInt64 GetUploadedBytes() const { return this->UploadedBytes; }
  int GetBufferBuildCount() const { return this->BufferBuildCount; }
  ///@}

  /// Bytes the helpers' toon state holds (see vtkToonPolyDataMapper::GetStateBytes).
  vtkTypeInt64 GetStateBytes() const;

  /// Triangles the helpers' last pattern passes drew (see
  /// vtkToonPolyDataMapper::GetPatternPassTriangles).
  vtkIdType GetPatternPassTriangles() const;

  /// For the helpers: what they sent and built.
  void CountUpload(vtkTypeInt64 bytes, bool rebuilt)
  {
    this->UploadedBytes += bytes;
    this->BufferBuildCount += rebuilt ? 1 : 0;
  }

protected:
  vtkToonCompositePolyDataMapper();
  ~vtkToonCompositePolyDataMapper() override;

  vtkCompositeMapperHelper2* CreateHelper() override;
  /// Only when the blocks' points or cells or their visibility changed
  /// (vtkToonShading::SameGeometry), not on every frame.
  void ComputeBounds() override;
  void CopyMapperValuesToHelper(vtkCompositeMapperHelper2* helper) override;

private:
  vtkToonCompositePolyDataMapper(const vtkToonCompositePolyDataMapper&) = delete;
  void operator=(const vtkToonCompositePolyDataMapper&) = delete;

  vtkSmartPointer<vtkToonShading> Shading;
  vtkTypeInt64 UploadedBytes = 0;
  int BufferBuildCount = 0;
  vtkStateStorage BoundsState; ///< the geometry the bounds were computed from
};

#endif
