// SPDX-License-Identifier: BSD-3-Clause
#include "vtkToonHighlightsRepresentation.h"

#include "vtkHighlightClusterFilter.h"
#include "vtkHighlightProjectorFilter.h"
#include "vtkToonCompositePolyDataMapper.h"
#include "vtkToonShading.h"

#include "vtkCompositeDataDisplayAttributes.h"
#include "vtkCompositePolyDataMapper2.h"
#include "vtkDataObject.h"
#include "vtkInformation.h"
#include "vtkLight.h"
#include "vtkObjectFactory.h"
#include "vtkPVLODActor.h"
#include "vtkPVRenderView.h"
#include "vtkPVView.h"

#include <array>

vtkStandardNewMacro(vtkToonHighlightsRepresentation);

namespace
{
/// The built-in patterns, by the index of the "Pattern" property (0: none).
const std::array<const char*, 7> PatternNames = { "", "star", "sparkle", "cross", "streak", "ring",
  "dots" };
}

struct vtkToonHighlightsRepresentation::Path
{
  vtkNew<vtkHighlightClusterFilter> Clusters;
  vtkNew<vtkHighlightProjectorFilter> Projectors;
  vtkNew<vtkToonCompositePolyDataMapper> Mapper;

  Path() { this->Projectors->SetInputConnection(this->Clusters->GetOutputPort()); }

  /// Feeds the delivered geometry in; without geometry the mapper has nothing to draw.
  void SetInput(vtkDataObject* data)
  {
    this->Clusters->SetInputDataObject(data);
    const bool connected = this->Mapper->GetNumberOfInputConnections(0) > 0;
    if (data && !connected)
    {
      this->Mapper->SetInputConnection(this->Projectors->GetOutputPort());
    }
    else if (!data && connected)
    {
      this->Mapper->RemoveAllInputConnections(0);
    }
  }
};

struct vtkToonHighlightsRepresentation::Internals
{
  Path Full;
  Path LevelOfDetail;
  vtkNew<vtkToonShading> Shading;
  vtkNew<vtkLight> KeyLight;
  int LightMode = 1;
  double Material[4] = { 0.1, 0.7, 0.5, 30.0 };
  int Pattern = 1;
  std::string PatternFile;
  int ToneColors = 0;
};

vtkToonHighlightsRepresentation::vtkToonHighlightsRepresentation()
  : Internal(new Internals)
{
  Internals& internal = *this->Internal;
  // The key light of toon-render: from the upper left, in front, in the camera's frame, so
  // it follows the view.
  internal.KeyLight->SetLightTypeToCameraLight();
  internal.KeyLight->PositionalOff();
  internal.KeyLight->SetPosition(-1.0, 1.0, 2.0);
  internal.KeyLight->SetFocalPoint(0.0, 0.0, 0.0);
  internal.Shading->SetPattern(PatternNames[internal.Pattern]);

  // The actor draws through the toon mappers; the superclass's mappers still receive the
  // delivered data and its block attributes, which the toon mappers share.
  auto* surface = vtkCompositePolyDataMapper2::SafeDownCast(this->Mapper);
  auto* surfaceLOD = vtkCompositePolyDataMapper2::SafeDownCast(this->LODMapper);
  if (surface)
  {
    internal.Full.Mapper->SetCompositeDataDisplayAttributes(
      surface->GetCompositeDataDisplayAttributes());
  }
  if (surfaceLOD)
  {
    internal.LevelOfDetail.Mapper->SetCompositeDataDisplayAttributes(
      surfaceLOD->GetCompositeDataDisplayAttributes());
  }
  this->ForEachPath(
    [&](Path& path)
    {
      path.Mapper->SetShading(internal.Shading);
      path.Mapper->ScalarVisibilityOff();
      path.Clusters->SetProp3D(this->Actor);
      path.Clusters->SetSearchModeToExact();
    });
  this->Actor->SetMapper(internal.Full.Mapper);
  this->Actor->SetLODMapper(internal.LevelOfDetail.Mapper);
  this->SetLightMode(internal.LightMode);
  this->SetBrightThreshold(0.5);
  this->SetSpecularThreshold(0.9);
  this->UpdateMaterial();
}

vtkToonHighlightsRepresentation::~vtkToonHighlightsRepresentation()
{
  delete this->Internal;
}

template <typename Function>
void vtkToonHighlightsRepresentation::ForEachPath(Function function)
{
  function(this->Internal->Full);
  function(this->Internal->LevelOfDetail);
}

int vtkToonHighlightsRepresentation::ProcessViewRequest(
  vtkInformationRequestKey* request_type, vtkInformation* inInfo, vtkInformation* outInfo)
{
  if (!this->Superclass::ProcessViewRequest(request_type, inInfo, outInfo))
  {
    return 0;
  }
  if (request_type == vtkPVView::REQUEST_RENDER())
  {
    // Just before the render: the delivered geometry goes through the highlight filters,
    // which follow the view's camera. They execute only when the view (or the data) changed.
    auto* view = vtkPVRenderView::SafeDownCast(this->GetView());
    vtkCamera* camera = view ? view->GetActiveCamera() : nullptr;
    Internals& internal = *this->Internal;
    internal.Full.SetInput(vtkPVView::GetDeliveredPiece(inInfo, this));
    internal.LevelOfDetail.SetInput(vtkPVView::GetDeliveredPieceLOD(inInfo, this));
    this->ForEachPath([&](Path& path) { path.Clusters->SetCamera(camera); });
  }
  return 1;
}

void vtkToonHighlightsRepresentation::SetNumberOfTones(int tones)
{
  this->Internal->Shading->SetNumberOfTones(tones);
}

void vtkToonHighlightsRepresentation::AddToneColor(double r, double g, double b)
{
  this->Internal->Shading->SetToneColor(this->Internal->ToneColors++, r, g, b);
}

void vtkToonHighlightsRepresentation::ClearToneColors()
{
  this->Internal->ToneColors = 0;
  this->Internal->Shading->ClearToneColors();
}

void vtkToonHighlightsRepresentation::SetShowHighlights(bool show)
{
  this->Internal->Shading->SetHighlights(show);
}

void vtkToonHighlightsRepresentation::SetHighlightColor(double r, double g, double b)
{
  this->Internal->Shading->SetHighlightColor(r, g, b);
}

void vtkToonHighlightsRepresentation::SetPattern(int pattern)
{
  if (pattern < 0 || pattern >= static_cast<int>(PatternNames.size()))
  {
    vtkErrorMacro("Pattern must be 0 (none) to " << PatternNames.size() - 1 << ", got " << pattern);
    return;
  }
  this->Internal->Pattern = pattern;
  this->UpdatePattern();
}

void vtkToonHighlightsRepresentation::SetPatternFile(const char* file)
{
  this->Internal->PatternFile = file ? file : "";
  this->UpdatePattern();
}

void vtkToonHighlightsRepresentation::UpdatePattern()
{
  const Internals& internal = *this->Internal;
  const std::string pattern =
    internal.PatternFile.empty() ? PatternNames[internal.Pattern] : internal.PatternFile;
  if (pattern != internal.Shading->GetPattern())
  {
    internal.Shading->SetPattern(pattern);
  }
}

void vtkToonHighlightsRepresentation::SetMaskMode(int mode)
{
  this->Internal->Shading->SetMaskMode(mode);
}

void vtkToonHighlightsRepresentation::SetPatternScale(double scale)
{
  this->ForEachPath([&](Path& path) { path.Projectors->SetPatternScale(scale); });
}

void vtkToonHighlightsRepresentation::SetOutline(bool outline)
{
  this->Internal->Shading->SetOutline(outline);
}

void vtkToonHighlightsRepresentation::SetOutlineWidth(double width)
{
  this->Internal->Shading->SetOutlineWidth(width);
}

void vtkToonHighlightsRepresentation::SetOutlineColor(double r, double g, double b)
{
  this->Internal->Shading->SetOutlineColor(r, g, b);
}

void vtkToonHighlightsRepresentation::SetToonAmbient(double ka)
{
  this->Internal->Material[0] = ka;
  this->UpdateMaterial();
}

void vtkToonHighlightsRepresentation::SetToonDiffuse(double kd)
{
  this->Internal->Material[1] = kd;
  this->UpdateMaterial();
}

void vtkToonHighlightsRepresentation::SetToonSpecular(double ks)
{
  this->Internal->Material[2] = ks;
  this->UpdateMaterial();
}

void vtkToonHighlightsRepresentation::SetToonSpecularPower(double power)
{
  this->Internal->Material[3] = power;
  this->UpdateMaterial();
}

void vtkToonHighlightsRepresentation::UpdateMaterial()
{
  const double* m = this->Internal->Material;
  this->Internal->Shading->SetMaterial(m[0], m[1], m[2], m[3]);
  this->ForEachPath(
    [&](Path& path)
    {
      path.Clusters->SetAmbient(m[0]);
      path.Clusters->SetDiffuse(m[1]);
      path.Clusters->SetSpecular(m[2]);
      path.Clusters->SetSpecularPower(m[3]);
    });
}

void vtkToonHighlightsRepresentation::SetBrightThreshold(double threshold)
{
  this->ForEachPath([&](Path& path) { path.Clusters->SetBrightThreshold(threshold); });
}

void vtkToonHighlightsRepresentation::SetSpecularThreshold(double threshold)
{
  this->Internal->Shading->SetSpecularThreshold(threshold);
  this->ForEachPath([&](Path& path) { path.Clusters->SetSpecularThreshold(threshold); });
}

void vtkToonHighlightsRepresentation::SetLightMode(int mode)
{
  if (mode != 0 && mode != 1)
  {
    vtkErrorMacro("LightMode must be 0 (headlight) or 1 (key light), got " << mode);
    return;
  }
  Internals& internal = *this->Internal;
  internal.LightMode = mode;
  vtkLight* light = mode == 1 ? internal.KeyLight.Get() : nullptr;
  internal.Shading->SetLight(light);
  this->ForEachPath([&](Path& path) { path.Clusters->SetLight(light); });
}

void vtkToonHighlightsRepresentation::SetSearchMode(int mode)
{
  this->ForEachPath([&](Path& path) { path.Clusters->SetSearchMode(mode); });
}

void vtkToonHighlightsRepresentation::SetSampleFraction(double fraction)
{
  this->ForEachPath([&](Path& path) { path.Clusters->SetSampleFraction(fraction); });
}

void vtkToonHighlightsRepresentation::SetFrameCoherence(bool coherence)
{
  this->ForEachPath([&](Path& path) { path.Clusters->SetFrameCoherence(coherence); });
}

void vtkToonHighlightsRepresentation::SetUpVectorMode(int mode)
{
  this->ForEachPath([&](Path& path) { path.Projectors->SetUpVectorMode(mode); });
}

void vtkToonHighlightsRepresentation::SetProjectionMode(int mode)
{
  this->ForEachPath([&](Path& path) { path.Projectors->SetProjectionMode(mode); });
}

vtkHighlightClusterFilter* vtkToonHighlightsRepresentation::GetClusterFilter() const
{
  return this->Internal->Full.Clusters;
}

vtkHighlightClusterFilter* vtkToonHighlightsRepresentation::GetLevelOfDetailClusterFilter() const
{
  return this->Internal->LevelOfDetail.Clusters;
}

vtkHighlightProjectorFilter* vtkToonHighlightsRepresentation::GetProjectorFilter() const
{
  return this->Internal->Full.Projectors;
}

vtkToonShading* vtkToonHighlightsRepresentation::GetShading() const
{
  return this->Internal->Shading;
}

void vtkToonHighlightsRepresentation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "LightMode: " << (this->Internal->LightMode == 1 ? "key light" : "headlight")
     << "\n";
  os << indent << "Shading:\n";
  this->Internal->Shading->PrintSelf(os, indent.GetNextIndent());
}
