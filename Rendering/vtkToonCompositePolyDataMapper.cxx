// SPDX-License-Identifier: BSD-3-Clause
#include "vtkToonCompositePolyDataMapper.h"

#include "vtkToonShading.h"

#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkHardwareSelector.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLHelper.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLVertexBufferObject.h"
#include "vtkOpenGLVertexBufferObjectGroup.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkRenderer.h"
#include "vtkShaderProgram.h"

// After vtkHardwareSelector.h (the helper's header uses it).
#include "vtkCompositeMapperHelper2.h"

#include <algorithm>
#include <vector>

namespace
{
/// The vertex attributes the toon shaders read, and the point arrays they come from.
struct ToonAttribute
{
  const char* Attribute;
  const char* Array;
  float Missing; // the value when a block lacks the array
};
constexpr ToonAttribute ToonAttributes[] = { { "toonLabel", "ToonLabel", 0.0F },
  { "toonProjector", "HighlightProjectorId", -1.0F } };
}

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
      this->Modified();
    }
  }

  vtkMTimeType GetMTime() override
  {
    const vtkMTimeType own = this->Superclass::GetMTime();
    return this->Shading ? std::max(own, this->Shading->GetEffectTime()) : own;
  }

  void ReleaseGraphicsResources(vtkWindow* window) override
  {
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
    this->Shading->ReplaceShaderValues(shaders);
    this->Superclass::ReplaceShaderValues(shaders, ren, actor);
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
    if (this->Shading->GetShaderFallback() != vtkToonShading::NothingCompiles)
    {
      this->Superclass::RenderPieceDraw(ren, actor);
    }
  }

  void BuildBufferObjects(vtkRenderer* ren, vtkActor* actor) override
  {
    this->Superclass::BuildBufferObjects(ren, actor);
    this->Fallbacks.clear(); // the VBOs are built: the placeholder arrays can go
  }

  void AppendOneBufferObject(vtkRenderer* ren, vtkActor* actor, vtkCompositeMapperHelperData* hdata,
    vtkIdType& flatIndex, std::vector<unsigned char>& colors, std::vector<float>& normals) override
  {
    // Every block contributes every attribute, so the blocks stay aligned in the VBOs.
    vtkPolyData* block = hdata->Data;
    for (const ToonAttribute& attribute : ToonAttributes)
    {
      vtkDataArray* array = block->GetPointData()->GetArray(attribute.Array);
      if (!array || array->GetNumberOfTuples() != block->GetNumberOfPoints() ||
        array->GetNumberOfComponents() != 1)
      {
        vtkNew<vtkFloatArray> missing;
        missing->SetNumberOfTuples(block->GetNumberOfPoints());
        missing->Fill(attribute.Missing);
        this->Fallbacks.emplace_back(missing);
        array = missing;
      }
      this->VBOs->AppendDataArray(attribute.Attribute, array, VTK_FLOAT);
    }
    this->Superclass::AppendOneBufferObject(ren, actor, hdata, flatIndex, colors, normals);
  }

  void RenderPieceStart(vtkRenderer* ren, vtkActor* actor) override
  {
    // The pattern projection needs the model coordinates as given (see ToonPattern.glsl).
    this->SetVBOShiftScaleMethod(vtkOpenGLVertexBufferObject::DISABLE_SHIFT_SCALE);
    this->Superclass::RenderPieceStart(ren, actor);
    std::vector<vtkPolyData*> blocks;
    blocks.reserve(this->Data.size());
    for (const auto& entry : this->Data)
    {
      blocks.push_back(entry.first);
    }
    this->Shading->StartRender(
      *this->Resources, vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow()), blocks);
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
  vtkToonShading::ResourcesPointer Resources;
  std::vector<vtkSmartPointer<vtkDataArray>> Fallbacks;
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
