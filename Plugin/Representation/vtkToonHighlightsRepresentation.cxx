// SPDX-License-Identifier: BSD-3-Clause
#include "vtkToonHighlightsRepresentation.h"

#include "vtkHighlightClusterFilter.h"
#include "vtkHighlightProjectorFilter.h"
#include "vtkToonCompositePolyDataMapper.h"
#include "vtkToonShading.h"

#include "vtkCallbackCommand.h"
#include "vtkCompositeDataDisplayAttributes.h"
#include "vtkCompositePolyDataMapper2.h"
#include "vtkDataObject.h"
#include "vtkInformation.h"
#include "vtkObjectFactory.h"
#include "vtkPVLODActor.h"
#include "vtkPVRenderView.h"
#include "vtkPVView.h"
#include "vtkProcessModule.h"
#include "vtkRenderer.h"
#include "vtkWeakPointer.h"

#include <array>
#include <cmath>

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

  /**
   * Feeds the delivered geometry in; without geometry the mapper has nothing to draw. The
   * mapper reads the projectors only when it draws patterns (`patterns`); otherwise it
   * draws from the clusters and the projector filter does not execute at all. Back in the
   * path, the projectors start afresh (a history frames old would make them glide in).
   */
  void SetInput(vtkDataObject* data, bool patterns)
  {
    this->Clusters->SetInputDataObject(data);
    vtkAlgorithmOutput* source =
      patterns ? this->Projectors->GetOutputPort() : this->Clusters->GetOutputPort();
    if (!data)
    {
      this->Mapper->RemoveAllInputConnections(0);
    }
    else if (this->Mapper->GetNumberOfInputConnections(0) == 0 ||
      this->Mapper->GetInputConnection(0, 0) != source)
    {
      if (patterns)
      {
        this->Projectors->ResetCoherence();
      }
      this->Mapper->SetInputConnection(source);
    }
  }

  /// The projector filter feeds the mapper.
  bool DrawsProjectors() const
  {
    return this->Mapper->GetNumberOfInputConnections(0) > 0 &&
      this->Mapper->GetInputConnection(0, 0) == this->Projectors->GetOutputPort();
  }
};

struct vtkToonHighlightsRepresentation::Internals
{
  Path Full;
  Path LevelOfDetail;
  vtkWeakPointer<vtkRenderer> Observed; ///< the renderer whose renders release the view
  unsigned long StartTag = 0;
  unsigned long EndTag = 0;
  vtkNew<vtkToonShading> Shading;
  bool AutomaticHighlightColor = true;
  int Pattern = 1;
  std::string PatternFile;
  int ToneColors = 0;
  bool RenderedLevelOfDetail = false; ///< the actor's last render drew the LOD geometry
};

vtkToonHighlightsRepresentation::vtkToonHighlightsRepresentation()
  : Internal(new Internals)
{
  Internals& internal = *this->Internal;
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
      path.Clusters->SetProp3D(this->Actor);
      path.Clusters->SetSearchModeToExact();
    });
  this->Actor->SetMapper(internal.Full.Mapper);
  this->Actor->SetLODMapper(internal.LevelOfDetail.Mapper);
  // vtkPVLODActor hands its shader property to the actor that draws on every render, null
  // until someone asks for it; the drawing actor then makes a new one for the mapper, newer
  // than the last shader build, so VTK rebuilt (and looked up) both toon programs every
  // frame. Asked once here, the drawing actor keeps this one.
  this->Actor->GetShaderProperty();
}

vtkToonHighlightsRepresentation::~vtkToonHighlightsRepresentation()
{
  this->HoldViewOutsideRenders(nullptr); // the renderer may outlive the representation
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
    // which follow the view's renderer (its camera and lights) and the actor's property.
    // They execute only when what Eq. (1) reads from them (or the data) changed. The toon
    // mappers colour as the surface mappers ParaView configured (Color By, lookup table).
    auto* view = vtkPVRenderView::SafeDownCast(this->GetView());
    vtkRenderer* renderer = view ? view->GetRenderer() : nullptr;
    Internals& internal = *this->Internal;
    const bool patterns = internal.Shading->GetDrawsPatterns();
    internal.Full.SetInput(vtkPVView::GetDeliveredPiece(inInfo, this), patterns);
    internal.LevelOfDetail.SetInput(vtkPVView::GetDeliveredPieceLOD(inInfo, this), patterns);
    internal.Full.Mapper->vtkMapper::ShallowCopy(this->Mapper);
    internal.LevelOfDetail.Mapper->vtkMapper::ShallowCopy(this->LODMapper);
    this->ForEachPath([&](Path& path) { path.Clusters->SetRenderer(renderer); });
    this->HoldViewOutsideRenders(renderer);
  }
  return 1;
}

void vtkToonHighlightsRepresentation::HoldViews(bool hold)
{
  // Outside renders the view is held, and distributed, what else would execute the filters
  // (a changed property, input or connection) waits for the render too: the bounds pass
  // before it pulls the pipeline on the root alone.
  this->ForEachPath(
    [hold](Path& path)
    {
      path.Clusters->SetHoldView(hold);
      path.Clusters->SetDeferDistributedExecution(hold);
      path.Projectors->SetDeferDistributedExecution(hold);
    });
}

void vtkToonHighlightsRepresentation::HoldViewOutsideRenders(vtkRenderer* renderer)
{
  // The view reaches the filters only while `renderer` renders: after its start (ParaView's
  // synchronized renderers give every rank the root's camera there, at a higher priority)
  // and until its end. So on ParaView's MPI engine every rank's filters see a moved camera
  // together, and their collective steps match (the view's bounds pass before the render
  // would run them on the root alone).
  Internals& internal = *this->Internal;
  if (renderer == internal.Observed.Get())
  {
    return;
  }
  if (vtkRenderer* previous = internal.Observed)
  {
    previous->RemoveObserver(internal.StartTag);
    previous->RemoveObserver(internal.EndTag);
  }
  internal.Observed = renderer;
  this->HoldViews(renderer != nullptr);
  if (!renderer)
  {
    return;
  }
  vtkNew<vtkCallbackCommand> start;
  start->SetClientData(this);
  start->SetCallback([](vtkObject*, unsigned long, void* self, void*)
    { static_cast<vtkToonHighlightsRepresentation*>(self)->HoldViews(false); });
  vtkNew<vtkCallbackCommand> end;
  end->SetClientData(this);
  end->SetCallback(
    [](vtkObject*, unsigned long, void* self, void*)
    {
      auto* representation = static_cast<vtkToonHighlightsRepresentation*>(self);
      representation->HoldViews(true);
      representation->Internal->RenderedLevelOfDetail = representation->Actor->GetEnableLOD() != 0;
    });
  internal.StartTag = renderer->AddObserver(vtkCommand::StartEvent, start, -10.0F);
  internal.EndTag = renderer->AddObserver(vtkCommand::EndEvent, end, -10.0F);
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
  // Without highlights only the normals are drawn from: no search, and no execution as the
  // view moves.
  this->ForEachPath([show](Path& path) { path.Clusters->SetFindHighlights(show); });
}

void vtkToonHighlightsRepresentation::SetHighlightColor(double r, double g, double b)
{
  // ParaView sets the properties in any order: the colour keeps the automatic choice.
  this->Internal->Shading->SetHighlightColor(r, g, b);
  this->Internal->Shading->SetAutomaticHighlightColor(this->Internal->AutomaticHighlightColor);
}

void vtkToonHighlightsRepresentation::SetAutomaticHighlightColor(bool automatic)
{
  this->Internal->AutomaticHighlightColor = automatic;
  this->Internal->Shading->SetAutomaticHighlightColor(automatic);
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

void vtkToonHighlightsRepresentation::SetPatternFit(int fit)
{
  this->ForEachPath([&](Path& path) { path.Projectors->SetPatternFit(fit); });
}

void vtkToonHighlightsRepresentation::SetPatternSize(double size)
{
  this->ForEachPath([&](Path& path) { path.Projectors->SetPatternSize(size); });
}

void vtkToonHighlightsRepresentation::SetClipPatternToHighlight(bool clip)
{
  this->ForEachPath([&](Path& path) { path.Projectors->SetClipPatternToHighlight(clip); });
}

void vtkToonHighlightsRepresentation::SetMinimumPatternSize(double pixels)
{
  this->ForEachPath([&](Path& path) { path.Projectors->SetMinimumPatternSize(pixels); });
}

void vtkToonHighlightsRepresentation::SetViewFacing(double facing)
{
  this->ForEachPath([&](Path& path) { path.Projectors->SetViewFacing(facing); });
}

void vtkToonHighlightsRepresentation::SetMinimumClusterSize(int vertices)
{
  this->ForEachPath([&](Path& path) { path.Projectors->SetMinimumClusterSize(vertices); });
}

void vtkToonHighlightsRepresentation::SetMaximumPatterns(int patterns)
{
  this->ForEachPath([&](Path& path) { path.Projectors->SetMaximumPatterns(patterns); });
}

void vtkToonHighlightsRepresentation::SetPatternSpacing(double spacing)
{
  this->ForEachPath([&](Path& path) { path.Projectors->SetPatternSpacing(spacing); });
}

void vtkToonHighlightsRepresentation::SetMinimumClusterArea(double pixels)
{
  this->ForEachPath([&](Path& path) { path.Projectors->SetMinimumClusterArea(pixels); });
}

void vtkToonHighlightsRepresentation::SetMinimumPatternSupport(double share)
{
  this->ForEachPath([&](Path& path) { path.Projectors->SetMinimumPatternSupport(share); });
}

void vtkToonHighlightsRepresentation::SetSupportShift(double share)
{
  this->ForEachPath([&](Path& path) { path.Projectors->SetSupportShift(share); });
}

void vtkToonHighlightsRepresentation::SetMergeDistance(double distance)
{
  this->ForEachPath([&](Path& path) { path.Projectors->SetMergeDistance(distance); });
}

void vtkToonHighlightsRepresentation::SetNormalSmoothing(int rings)
{
  this->ForEachPath([&](Path& path) { path.Clusters->SetNormalSmoothing(rings); });
}

void vtkToonHighlightsRepresentation::SetSplitElongated(bool split)
{
  this->ForEachPath([&](Path& path) { path.Projectors->SetSplitElongated(split); });
}

void vtkToonHighlightsRepresentation::SetSplitAspect(double aspect)
{
  this->ForEachPath([&](Path& path) { path.Projectors->SetSplitAspect(aspect); });
}

void vtkToonHighlightsRepresentation::SetMaximumSplit(int pieces)
{
  this->ForEachPath([&](Path& path) { path.Projectors->SetMaximumSplit(pieces); });
}

void vtkToonHighlightsRepresentation::SetPatternOffset(double right, double up)
{
  this->ForEachPath([&](Path& path) { path.Projectors->SetPatternOffset(right, up); });
}

void vtkToonHighlightsRepresentation::SetPatternRotation(double degrees)
{
  this->ForEachPath([&](Path& path) { path.Projectors->SetPatternRotation(degrees); });
}

void vtkToonHighlightsRepresentation::SetPatternAxisScale(double x, double y)
{
  this->ForEachPath([&](Path& path) { path.Projectors->SetPatternAxisScale(x, y); });
}

void vtkToonHighlightsRepresentation::SetPatternSquash(double squash)
{
  this->ForEachPath([&](Path& path) { path.Projectors->SetPatternSquash(squash); });
}

void vtkToonHighlightsRepresentation::SetLightPatternTransform(double light, double offsetRight,
  double offsetUp, double rotation, double scaleX, double scaleY, double squash)
{
  this->ForEachPath(
    [&](Path& path)
    {
      path.Projectors->SetLightPatternTransform(static_cast<int>(std::lround(light)), offsetRight,
        offsetUp, rotation, scaleX, scaleY, squash);
    });
}

void vtkToonHighlightsRepresentation::RemoveAllLightPatternTransforms()
{
  this->ForEachPath([&](Path& path) { path.Projectors->RemoveAllLightPatternTransforms(); });
}

void vtkToonHighlightsRepresentation::SetTrackPatternTransform(double track, double offsetRight,
  double offsetUp, double rotation, double scaleX, double scaleY, double squash)
{
  this->ForEachPath(
    [&](Path& path)
    {
      path.Projectors->SetTrackPatternTransform(static_cast<int>(std::lround(track)), offsetRight,
        offsetUp, rotation, scaleX, scaleY, squash);
    });
}

void vtkToonHighlightsRepresentation::RemoveAllTrackPatternTransforms()
{
  this->ForEachPath([&](Path& path) { path.Projectors->RemoveAllTrackPatternTransforms(); });
}

void vtkToonHighlightsRepresentation::SetOutline(bool outline)
{
  this->Internal->Shading->SetOutline(outline);
}

void vtkToonHighlightsRepresentation::SetSoftness(double softness)
{
  this->Internal->Shading->SetSoftness(softness);
}

void vtkToonHighlightsRepresentation::SetOutlineWidth(double width)
{
  this->Internal->Shading->SetOutlineWidth(width);
}

void vtkToonHighlightsRepresentation::SetOutlineColor(double r, double g, double b)
{
  this->Internal->Shading->SetOutlineColor(r, g, b);
}

void vtkToonHighlightsRepresentation::SetBrightThreshold(double threshold)
{
  this->ForEachPath([&](Path& path) { path.Clusters->SetBrightThreshold(threshold); });
}

void vtkToonHighlightsRepresentation::SetSpecularThreshold(double threshold)
{
  this->ForEachPath([&](Path& path) { path.Clusters->SetSpecularThreshold(threshold); });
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

void vtkToonHighlightsRepresentation::SetTrackHighlights(bool track)
{
  this->ForEachPath([&](Path& path) { path.Clusters->SetTrackClusters(track); });
}

void vtkToonHighlightsRepresentation::SetSmoothProjectors(bool smooth)
{
  this->ForEachPath([&](Path& path) { path.Projectors->SetTemporalCoherence(smooth); });
}

void vtkToonHighlightsRepresentation::SetFadeFrames(int frames)
{
  this->ForEachPath([&](Path& path) { path.Projectors->SetFadeFrames(frames); });
}

vtkToonHighlightsRepresentation::Path& vtkToonHighlightsRepresentation::RenderedPath() const
{
  Internals& internal = *this->Internal;
  return internal.RenderedLevelOfDetail ? internal.LevelOfDetail : internal.Full;
}

bool vtkToonHighlightsRepresentation::GetSettling()
{
  // Only the path drawn last, and only where it was drawn: the other path's state, or this
  // process's when the last render happened elsewhere, is that of an older view, and
  // asking it to settle would draw frames no one sees. A client draws unless the view
  // renders remotely (distributed rendering), a server only then; pvbatch always.
  const Internals& internal = *this->Internal;
  auto* view = vtkPVRenderView::SafeDownCast(this->GetView());
  bool drawnHere = true;
  if (view && vtkProcessModule::GetProcessType() != vtkProcessModule::PROCESS_BATCH)
  {
    const bool remote = internal.RenderedLevelOfDetail
      ? view->GetUseDistributedRenderingForLODRender()
      : view->GetUseDistributedRenderingForRender();
    drawnHere = (vtkProcessModule::GetProcessType() == vtkProcessModule::PROCESS_CLIENT) != remote;
  }
  const Path& path = this->RenderedPath();
  return drawnHere && this->GetVisibility() && path.DrawsProjectors() &&
    path.Projectors->GetSettling();
}

void vtkToonHighlightsRepresentation::SettleFrame()
{
  this->RenderedPath().Clusters->Modified();
}

vtkHighlightClusterFilter* vtkToonHighlightsRepresentation::GetClusterFilter() const
{
  return this->Internal->Full.Clusters;
}

vtkHighlightClusterFilter* vtkToonHighlightsRepresentation::GetLevelOfDetailClusterFilter() const
{
  return this->Internal->LevelOfDetail.Clusters;
}

vtkHighlightProjectorFilter* vtkToonHighlightsRepresentation::GetLevelOfDetailProjectorFilter()
  const
{
  return this->Internal->LevelOfDetail.Projectors;
}

vtkHighlightProjectorFilter* vtkToonHighlightsRepresentation::GetProjectorFilter() const
{
  return this->Internal->Full.Projectors;
}

vtkToonShading* vtkToonHighlightsRepresentation::GetShading() const
{
  return this->Internal->Shading;
}

vtkToonCompositePolyDataMapper* vtkToonHighlightsRepresentation::GetMapper() const
{
  return this->Internal->Full.Mapper;
}

void vtkToonHighlightsRepresentation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Shading:\n";
  this->Internal->Shading->PrintSelf(os, indent.GetNextIndent());
}
