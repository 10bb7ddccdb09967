// SPDX-License-Identifier: BSD-3-Clause
#include "vtkToonCompositePolyDataMapper.h"

#include "vtkToonShading.h"

#include "vtkCellArray.h"
#include "vtkCompositeDataDisplayAttributes.h"
#include "vtkCompositeDataIterator.h"
#include "vtkCompositeDataSet.h"
#include "vtkDataArray.h"
#include "vtkHardwareSelector.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLCellToVTKCellMap.h"
#include "vtkOpenGLHelper.h"
#include "vtkOpenGLIndexBufferObject.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLVertexBufferObject.h"
#include "vtkOpenGLVertexBufferObjectGroup.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"
#include "vtkShaderProgram.h"
#include "vtkStateStorage.h"
#include "vtkTimeStamp.h"

// After vtkHardwareSelector.h (the helper's header uses it).
#include "vtkCompositeMapperHelper2.h"

#include <algorithm>
#include <iterator>
#include <map>
#include <utility>
#include <vector>

/// Draws a batch of blocks with the parent's vtkToonShading.
class vtkToonCompositeMapperHelper : public vtkCompositeMapperHelper2
{
public:
  static vtkToonCompositeMapperHelper* New();
  vtkTypeMacro(vtkToonCompositeMapperHelper, vtkCompositeMapperHelper2);

  void SetShading(vtkToonShading* shading)
  {
    if (shading != this->Shading)
    {
      this->Shading = shading;
      this->ShadingTime.Modified();
      this->Modified();
    }
  }

  /// Bytes its toon state holds (vtkToonShading::GetHeldBytes).
  vtkTypeInt64 GetHeldBytes() const { return vtkToonShading::GetHeldBytes(*this->Resources); }
  /// What its last pattern pass drew.
  vtkIdType GetPatternPassTriangles() const
  {
    return vtkToonShading::GetPatternPassTriangles(*this->Resources);
  }

  vtkMTimeType GetMTime() override
  {
    // While VTK decides on the shaders: the parent's settings (which CopyMapperValuesToHelper
    // copies here) and the effects, not the helper's own time, which every execution of the
    // filters moves (the composite pipeline delivers new block objects, and AddData marks
    // the helper modified): the shaders were rebuilt on every camera move in ParaView.
    const vtkMTimeType own = this->JudgingShaders && this->Parent
      ? std::max(this->Parent->GetMTime(), this->ShadingTime.GetMTime())
      : this->Superclass::GetMTime();
    return this->Shading ? std::max(own, this->Shading->GetEffectTime()) : own;
  }

  void ReleaseGraphicsResources(vtkWindow* window) override
  {
    this->DrawnState.Clear();
    if (this->Shading)
    {
      this->Shading->ReleaseGraphicsResources(*this->Resources, window);
    }
    this->Superclass::ReleaseGraphicsResources(window);
  }

protected:
  vtkToonCompositeMapperHelper()
    : Resources(vtkToonShading::NewResources())
  {
  }
  ~vtkToonCompositeMapperHelper() override = default;

  void ReplaceShaderValues(
    std::map<vtkShader::Type, vtkShader*> shaders, vtkRenderer* ren, vtkActor* actor) override
  {
    // As in vtkToonPolyDataMapper: the triangles leave the pattern to its own pass.
    const bool triangles = this->LastBoundBO == &this->Primitives[PrimitiveTris];
    const bool withPattern = !(triangles && this->PatternPass);
    this->TrianglesWithPattern = triangles ? withPattern : this->TrianglesWithPattern;
    this->Shading->ReplaceShaderValues(shaders,
      this->PrimitiveInfo[this->LastBoundBO].LastLightComplexity > 0, withPattern,
      this->Shading->ProgramLights(*this->Resources, this->LastBoundBO, ren));
    this->Superclass::ReplaceShaderValues(shaders, ren, actor);
  }

  bool GetNeedToRebuildShaders(vtkOpenGLHelper& cellBO, vtkRenderer* ren, vtkActor* act) override
  {
    this->JudgingShaders = true; // see GetMTime
    const bool rebuild = this->Superclass::GetNeedToRebuildShaders(cellBO, ren, act);
    this->JudgingShaders = false;
    return rebuild || vtkToonShading::LightsChanged(*this->Resources, cellBO, ren) ||
      (&cellBO == &this->Primitives[PrimitiveTris] &&
        this->TrianglesWithPattern == this->PatternPass);
  }

  // As in vtkToonPolyDataMapper: the program is compiled before VTK uses it.
  void UpdateShaders(vtkOpenGLHelper& cellBO, vtkRenderer* ren, vtkActor* actor) override
  {
    if (this->GetNeedToRebuildShaders(cellBO, ren, actor) &&
      !this->Shading->CheckProgram(ren,
        [&](std::map<vtkShader::Type, vtkShader*>& shaders)
        {
          this->LastBoundBO = &cellBO; // what VTK's UpdateShaders sets before it builds
          this->BuildShaders(shaders, ren, actor);
        }))
    {
      return;
    }
    this->Superclass::UpdateShaders(cellBO, ren, actor);
  }

  void RenderPieceDraw(vtkRenderer* ren, vtkActor* actor) override
  {
    if (this->Shading->GetShaderFallback() == vtkToonShading::NothingCompiles)
    {
      return;
    }
    this->Superclass::RenderPieceDraw(ren, actor);
    this->DrawPatternPass(ren, actor);
  }

  /// The pattern's own pass over the blocks' footprint triangles, block by block as VTK
  /// draws them (each block's colours and projector offset).
  void DrawPatternPass(vtkRenderer* ren, vtkActor* actor)
  {
    std::vector<vtkCompositeMapperHelperData*> blocks;
    blocks.reserve(this->Data.size());
    for (const auto& entry : this->Data)
    {
      blocks.push_back(entry.second);
    }
    std::sort(blocks.begin(), blocks.end(),
      [](const vtkCompositeMapperHelperData* a, const vtkCompositeMapperHelperData* b)
      { return a->StartVertex < b->StartVertex; });
    std::vector<std::pair<vtkIdType, vtkIdType>> pieces;
    pieces.reserve(blocks.size());
    for (const vtkCompositeMapperHelperData* block : blocks)
    {
      pieces.emplace_back(block->StartVertex, block->NextVertex);
    }
    const vtkTypeInt64 bytes = vtkToonShading::DrawPatternPass(
      *this->Resources, ren, this->PatternPass, this->Primitives[PrimitiveTris].IBO, pieces,
      [&](vtkOpenGLHelper& pass)
      {
        this->DrawingVertices = false; // VTK's loops leave them at their last primitive's
        this->DrawingSelection = false;
        this->UpdateShaders(pass, ren, actor);
        return pass.Program;
      },
      [&](std::size_t b, vtkShaderProgram* program)
      {
        vtkCompositeMapperHelperData* block = blocks[b];
        if (block->Visibility)
        {
          this->SetShaderValues(
            program, block, block->CellCellMap->GetPrimitiveOffsets()[PrimitiveTris]);
        }
        return block->Visibility;
      });
    this->Owner()->CountUpload(bytes, false);
  }

  /**
   * Only when what VTK draws changed (vtkToonShading::NeedToRebuildBuffers): VTK would
   * rebuild every buffer of every block after each camera move. The composite pipeline
   * delivers new block objects on every execution, so the helper gets new per-block records
   * without their place in the buffers: it is restored from the last build, by flat index.
   */
  bool GetNeedToRebuildBufferObjects(vtkRenderer* ren, vtkActor* act) override
  {
    const bool vtkRebuilds = this->Superclass::GetNeedToRebuildBufferObjects(ren, act);
    std::vector<vtkCompositeMapperHelperData*> blocks;
    blocks.reserve(this->Data.size());
    for (const auto& entry : this->Data)
    {
      blocks.push_back(entry.second);
    }
    std::sort(blocks.begin(), blocks.end(),
      [](const vtkCompositeMapperHelperData* a, const vtkCompositeMapperHelperData* b)
      { return a->FlatIndex < b->FlatIndex; });
    std::vector<vtkPolyData*> pieces;
    pieces.reserve(blocks.size());
    for (const vtkCompositeMapperHelperData* block : blocks)
    {
      pieces.push_back(block->Data);
    }
    // The parent's time, not the helper's: the helper is modified whenever blocks come and go.
    if (vtkToonShading::NeedToRebuildBuffers(
          vtkRebuilds, this->DrawnState, this->Parent, ren, act, pieces))
    {
      return true;
    }
    if (vtkRebuilds && !this->RestoreLayouts(ren, act, blocks))
    {
      this->DrawnState.Clear();
      return true;
    }
    return false;
  }

  void BuildBufferObjects(vtkRenderer* ren, vtkActor* actor) override
  {
    vtkTimeStamp start;
    start.Modified();
    this->Superclass::BuildBufferObjects(ren, actor);
    std::vector<vtkToonShading::Piece> pieces;
    pieces.reserve(this->Data.size());
    for (const auto& entry : this->Data)
    {
      pieces.push_back({ entry.first, entry.second->StartVertex });
    }
    vtkToonShading::InvalidatePatternPass(*this->Resources, pieces);
    this->Owner()->CountUpload(vtkToonShading::VertexBufferBytes(this->VBOs, start) +
        vtkToonShading::IndexBufferBytes(this->Primitives, PrimitiveEnd),
      true);
    this->Layouts.clear();
    for (const auto& entry : this->Data)
    {
      const vtkCompositeMapperHelperData& block = *entry.second;
      BlockLayout& layout = this->Layouts[block.FlatIndex];
      layout.StartVertex = block.StartVertex;
      layout.NextVertex = block.NextVertex;
      std::copy(std::begin(block.StartIndex), std::end(block.StartIndex), layout.StartIndex);
      std::copy(std::begin(block.NextIndex), std::end(block.NextIndex), layout.NextIndex);
      layout.CellStart = block.CellCellMap->GetPrimitiveOffsets()[0];
    }
  }

  /// Where a block's points and indices are in the buffers of the last build.
  struct BlockLayout
  {
    unsigned int StartVertex = 0;
    unsigned int NextVertex = 0;
    unsigned int StartIndex[PrimitiveEnd] = {};
    unsigned int NextIndex[PrimitiveEnd] = {};
    vtkIdType CellStart = 0;
  };

  /// Gives `blocks` their layout of the last build; false when that is not enough (a block
  /// the build did not have, cell scalars or normals, whose maps are rebuilt, or picking).
  bool RestoreLayouts(
    vtkRenderer* ren, vtkActor* act, const std::vector<vtkCompositeMapperHelperData*>& blocks)
  {
    if (this->HaveCellScalars || this->HaveCellNormals || ren->GetSelector() ||
      blocks.size() != this->Layouts.size())
    {
      return false;
    }
    const int representation = act->GetProperty()->GetRepresentation();
    for (vtkCompositeMapperHelperData* block : blocks)
    {
      const auto found = this->Layouts.find(block->FlatIndex);
      if (found == this->Layouts.end())
      {
        return false;
      }
      const BlockLayout& layout = found->second;
      block->StartVertex = layout.StartVertex;
      block->NextVertex = layout.NextVertex;
      std::copy(std::begin(layout.StartIndex), std::end(layout.StartIndex), block->StartIndex);
      std::copy(std::begin(layout.NextIndex), std::end(layout.NextIndex), block->NextIndex);
      vtkPolyData* poly = block->Data;
      vtkCellArray* prims[4] = { poly->GetVerts(), poly->GetLines(), poly->GetPolys(),
        poly->GetStrips() };
      block->CellCellMap->SetStartOffset(layout.CellStart);
      block->CellCellMap->BuildPrimitiveOffsetsIfNeeded(prims, representation, poly->GetPoints());
    }
    return true;
  }

  void RenderPieceStart(vtkRenderer* ren, vtkActor* actor) override
  {
    // The pattern projection needs the model coordinates as given (see ToonPattern.glsl).
    this->SetVBOShiftScaleMethod(vtkOpenGLVertexBufferObject::DISABLE_SHIFT_SCALE);
    this->Superclass::RenderPieceStart(ren, actor);
    std::vector<vtkToonShading::Piece> blocks;
    blocks.reserve(this->Data.size());
    for (const auto& entry : this->Data)
    {
      blocks.push_back({ entry.first, entry.second->StartVertex });
    }
    this->Shading->StartRender(
      *this->Resources, vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow()), blocks);
    this->Owner()->CountUpload(vtkToonShading::GetUploadedBytes(*this->Resources), false);
    this->PatternPass =
      this->Shading->UsesPatternPass(ren, actor, this->HaveCellScalars || this->HaveCellNormals,
        static_cast<vtkIdType>(this->Primitives[PrimitiveTris].IBO->IndexCount / 3));
  }

  void RenderPieceFinish(vtkRenderer* ren, vtkActor* actor) override
  {
    this->Shading->FinishRender(*this->Resources);
    this->Superclass::RenderPieceFinish(ren, actor);
  }

  void SetMapperShaderParameters(
    vtkOpenGLHelper& cellBO, vtkRenderer* ren, vtkActor* actor) override
  {
    this->Superclass::SetMapperShaderParameters(cellBO, ren, actor);
    this->Shading->BindAttributes(*this->Resources, cellBO);
    this->Shading->SetUniforms(*this->Resources, cellBO.Program, ren, actor);
  }

  void SetShaderValues(
    vtkShaderProgram* program, vtkCompositeMapperHelperData* hdata, size_t primOffset) override
  {
    this->Superclass::SetShaderValues(program, hdata, primOffset);
    if (program->IsUniformUsed("toonProjectorOffset"))
    {
      program->SetUniformi(
        "toonProjectorOffset", this->Shading->GetProjectorOffset(*this->Resources, hdata->Data));
    }
  }

private:
  vtkToonCompositeMapperHelper(const vtkToonCompositeMapperHelper&) = delete;
  void operator=(const vtkToonCompositeMapperHelper&) = delete;

  vtkToonShading* Shading = nullptr; // the parent's, which outlives its helpers
  vtkTimeStamp ShadingTime;          ///< when Shading was set
  bool JudgingShaders = false;       ///< inside GetNeedToRebuildShaders
  bool PatternPass = false;          ///< this frame draws the pattern in a pass of its own
  bool TrianglesWithPattern = true;  ///< the triangles' program holds the pattern
  vtkToonShading::ResourcesPointer Resources;
  vtkStateStorage DrawnState;                  ///< what the vertex buffers were last built from
  std::map<unsigned int, BlockLayout> Layouts; ///< each block's place in them, by flat index

  /// The parent (CreateHelper made this helper for it).
  vtkToonCompositePolyDataMapper* Owner() const
  {
    return static_cast<vtkToonCompositePolyDataMapper*>(this->Parent);
  }
};

vtkStandardNewMacro(vtkToonCompositeMapperHelper);
vtkStandardNewMacro(vtkToonCompositePolyDataMapper);

vtkToonCompositePolyDataMapper::vtkToonCompositePolyDataMapper()
  : Shading(vtkSmartPointer<vtkToonShading>::New())
{
  this->SetVBOShiftScaleMethod(vtkOpenGLVertexBufferObject::DISABLE_SHIFT_SCALE);
}

vtkToonCompositePolyDataMapper::~vtkToonCompositePolyDataMapper() = default;

void vtkToonCompositePolyDataMapper::SetShading(vtkToonShading* shading)
{
  if (vtkToonShading::Assign(this, this->Shading, shading))
  {
    this->Modified();
  }
}

vtkToonShading* vtkToonCompositePolyDataMapper::GetShading() const
{
  return this->Shading;
}

void vtkToonCompositePolyDataMapper::ComputeBounds()
{
  auto* input = vtkCompositeDataSet::SafeDownCast(this->GetInputDataObject(0, 0));
  if (!input)
  {
    this->Superclass::ComputeBounds();
    return;
  }
  std::vector<vtkPolyData*> blocks;
  vtkSmartPointer<vtkCompositeDataIterator> iterator;
  iterator.TakeReference(input->NewIterator());
  for (iterator->InitTraversal(); !iterator->IsDoneWithTraversal(); iterator->GoToNextItem())
  {
    blocks.push_back(vtkPolyData::SafeDownCast(iterator->GetCurrentDataObject()));
  }
  vtkCompositeDataDisplayAttributes* attributes = this->GetCompositeDataDisplayAttributes();
  if (!vtkToonShading::SameGeometry(
        this->BoundsState, blocks, attributes ? attributes->GetMTime() : 0))
  {
    this->Superclass::ComputeBounds();
  }
}

namespace
{
/// The sum of `value(helper)` over the toon helpers of `helpers` (the composite mapper's).
template <typename Helpers, typename Value>
auto SumOverHelpers(const Helpers& helpers, Value value)
{
  decltype(value(std::declval<const vtkToonCompositeMapperHelper&>())) sum = 0;
  for (const auto& entry : helpers)
  {
    if (auto* helper = vtkToonCompositeMapperHelper::SafeDownCast(entry.second))
    {
      sum += value(*helper);
    }
  }
  return sum;
}
}

vtkTypeInt64 vtkToonCompositePolyDataMapper::GetStateBytes() const
{
  return SumOverHelpers(this->Helpers,
    [](const vtkToonCompositeMapperHelper& helper) { return helper.GetHeldBytes(); });
}

vtkIdType vtkToonCompositePolyDataMapper::GetPatternPassTriangles() const
{
  return SumOverHelpers(this->Helpers,
    [](const vtkToonCompositeMapperHelper& helper) { return helper.GetPatternPassTriangles(); });
}

vtkCompositeMapperHelper2* vtkToonCompositePolyDataMapper::CreateHelper()
{
  auto* helper = vtkToonCompositeMapperHelper::New();
  helper->SetShading(this->Shading);
  return helper;
}

void vtkToonCompositePolyDataMapper::CopyMapperValuesToHelper(vtkCompositeMapperHelper2* helper)
{
  this->Superclass::CopyMapperValuesToHelper(helper);
  static_cast<vtkToonCompositeMapperHelper*>(helper)->SetShading(this->Shading);
  helper->SetVBOShiftScaleMethod(vtkOpenGLVertexBufferObject::DISABLE_SHIFT_SCALE);
}

void vtkToonCompositePolyDataMapper::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Shading:\n";
  this->Shading->PrintSelf(os, indent.GetNextIndent());
}
