// SPDX-License-Identifier: BSD-3-Clause
#include "vtkToonPolyDataMapper.h"

#include "vtkActor.h"
#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkDataObject.h"
#include "vtkDataSetAttributes.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLHelper.h"
#include "vtkOpenGLIndexBufferObject.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLVertexBufferObject.h"
#include "vtkOpenGLVertexBufferObjectGroup.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"
#include "vtkTimeStamp.h"

#include <algorithm>

vtkStandardNewMacro(vtkToonPolyDataMapper);

vtkToonPolyDataMapper::vtkToonPolyDataMapper()
  : Shading(vtkSmartPointer<vtkToonShading>::New())
  , Resources(vtkToonShading::NewResources())
{
  // The pattern projection needs the model coordinates as given (see ToonPattern.glsl).
  this->SetVBOShiftScaleMethod(vtkOpenGLVertexBufferObject::DISABLE_SHIFT_SCALE);
}

vtkToonPolyDataMapper::~vtkToonPolyDataMapper() = default;

void vtkToonPolyDataMapper::SetShading(vtkToonShading* shading)
{
  if (vtkToonShading::Assign(this, this->Shading, shading))
  {
    this->Modified();
  }
}

vtkMTimeType vtkToonPolyDataMapper::GetMTime()
{
  return std::max(this->Superclass::GetMTime(), this->Shading->GetEffectTime());
}

void vtkToonPolyDataMapper::ReplaceShaderValues(
  std::map<vtkShader::Type, vtkShader*> shaders, vtkRenderer* ren, vtkActor* actor)
{
  const bool triangles = this->LastBoundBO == &this->Primitives[PrimitiveTris];
  const bool withPattern = !(triangles && this->PatternPass);
  this->TrianglesWithPattern = triangles ? withPattern : this->TrianglesWithPattern;
  this->Shading->ReplaceShaderValues(shaders,
    this->PrimitiveInfo[this->LastBoundBO].LastLightComplexity > 0, withPattern,
    this->Shading->ProgramLights(*this->Resources, this->LastBoundBO, ren));
  this->Superclass::ReplaceShaderValues(shaders, ren, actor);
}

bool vtkToonPolyDataMapper::GetNeedToRebuildShaders(
  vtkOpenGLHelper& cellBO, vtkRenderer* ren, vtkActor* act)
{
  const bool vtkRebuilds = this->Superclass::GetNeedToRebuildShaders(cellBO, ren, act);
  return vtkRebuilds || vtkToonShading::LightsChanged(*this->Resources, cellBO, ren) ||
    (&cellBO == &this->Primitives[PrimitiveTris] &&
      this->TrianglesWithPattern == this->PatternPass);
}

void vtkToonPolyDataMapper::UpdateShaders(
  vtkOpenGLHelper& cellBO, vtkRenderer* ren, vtkActor* actor)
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

void vtkToonPolyDataMapper::RenderPieceDraw(vtkRenderer* ren, vtkActor* actor)
{
  if (this->Shading->GetShaderFallback() == vtkToonShading::NothingCompiles)
  {
    return;
  }
  this->Superclass::RenderPieceDraw(ren, actor);
  this->BufferBytes += vtkToonShading::DrawPatternPass(
    *this->Resources, ren, this->PatternPass, this->Primitives[PrimitiveTris].IBO,
    { { 0, this->VBOs->GetNumberOfTuples("vertexMC") } },
    [&](vtkOpenGLHelper& pass)
    {
      this->DrawingVertices = false; // VTK's loops leave them at their last primitive's
      this->DrawingSelection = false;
      this->UpdateShaders(pass, ren, actor);
      return pass.Program;
    },
    [](std::size_t, vtkShaderProgram*) { return true; });
}

void vtkToonPolyDataMapper::BuildIBO(vtkRenderer* ren, vtkActor* act, vtkPolyData* poly)
{
  vtkStateStorage& state = this->TempState;
  state.Clear();
  for (vtkCellArray* cells :
    { poly->GetVerts(), poly->GetLines(), poly->GetPolys(), poly->GetStrips() })
  {
    state.Append(cells, "cells");
    state.Append(cells->GetNumberOfCells() ? cells->GetMTime() : 0, "cells mtime");
  }
  vtkPoints* points = poly->GetPoints();
  state.Append(points, "points");
  state.Append(points ? points->GetMTime() : 0, "points mtime");
  vtkProperty* property = act->GetProperty();
  state.Append(property->GetRepresentation(), "representation");
  state.Append(property->GetVertexVisibility(), "vertex visibility");
  state.Append(property->GetEdgeVisibility(), "edge visibility");
  vtkDataArray* edgeFlags = poly->GetPointData()->GetAttribute(vtkDataSetAttributes::EDGEFLAG);
  state.Append(edgeFlags, "edge flags");
  state.Append(edgeFlags ? edgeFlags->GetMTime() : 0, "edge flags mtime");
  state.Append(this->LastSelectionState, "selection state");
  state.Append(this->PointPicking, "point picking");
  if (this->IndexBufferState != state)
  {
    this->IndexBufferState = state;
    this->Superclass::BuildIBO(ren, act, poly);
    this->BufferBytes += vtkToonShading::IndexBufferBytes(this->Primitives, PrimitiveEnd);
    vtkToonShading::InvalidatePatternPass(*this->Resources, { { poly, 0 } });
  }
}

void vtkToonPolyDataMapper::ComputeBounds()
{
  if (!vtkToonShading::SameGeometry(this->BoundsState, { this->GetInput() }, 0))
  {
    this->Superclass::ComputeBounds();
  }
}

bool vtkToonPolyDataMapper::GetNeedToRebuildBufferObjects(vtkRenderer* ren, vtkActor* act)
{
  return vtkToonShading::NeedToRebuildBuffers(
    this->Superclass::GetNeedToRebuildBufferObjects(ren, act), this->DrawnState, this, ren, act,
    { this->CurrentInput });
}

void vtkToonPolyDataMapper::BuildBufferObjects(vtkRenderer* ren, vtkActor* act)
{
  vtkTimeStamp start;
  start.Modified();
  this->Superclass::BuildBufferObjects(ren, act);
  this->BufferBytes += vtkToonShading::VertexBufferBytes(this->VBOs, start);
  ++this->BufferBuildCount;
}

void vtkToonPolyDataMapper::RenderPieceStart(vtkRenderer* ren, vtkActor* actor)
{
  this->Superclass::RenderPieceStart(ren, actor);
  this->Shading->StartRender(*this->Resources,
    vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow()), { { this->CurrentInput, 0 } });
  this->BufferBytes += vtkToonShading::GetUploadedBytes(*this->Resources);
  this->PatternPass =
    this->Shading->UsesPatternPass(ren, actor, this->HaveCellScalars || this->HaveCellNormals,
      static_cast<vtkIdType>(this->Primitives[PrimitiveTris].IBO->IndexCount / 3));
}

void vtkToonPolyDataMapper::RenderPieceFinish(vtkRenderer* ren, vtkActor* actor)
{
  this->Shading->FinishRender(*this->Resources);
  this->Superclass::RenderPieceFinish(ren, actor);
}

void vtkToonPolyDataMapper::SetMapperShaderParameters(
  vtkOpenGLHelper& cellBO, vtkRenderer* ren, vtkActor* actor)
{
  this->Superclass::SetMapperShaderParameters(cellBO, ren, actor);
  this->Shading->BindAttributes(*this->Resources, cellBO);
  this->Shading->SetUniforms(*this->Resources, cellBO.Program, ren, actor);
}

void vtkToonPolyDataMapper::ReleaseGraphicsResources(vtkWindow* window)
{
  this->IndexBufferState.Clear(); // the index buffers go with the context
  this->DrawnState.Clear();
  this->Shading->ReleaseGraphicsResources(*this->Resources, window);
  this->Superclass::ReleaseGraphicsResources(window);
}

void vtkToonPolyDataMapper::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Shading:\n";
  this->Shading->PrintSelf(os, indent.GetNextIndent());
}

vtkIdType vtkToonPolyDataMapper::GetPatternPassTriangles() const
{
  return vtkToonShading::GetPatternPassTriangles(*this->Resources);
}

int vtkToonPolyDataMapper::GetPatternPassReads() const
{
  return vtkToonShading::GetPatternPassReads(*this->Resources);
}

vtkTypeInt64 vtkToonPolyDataMapper::GetStateBytes() const
{
  return vtkToonShading::GetHeldBytes(*this->Resources);
}
