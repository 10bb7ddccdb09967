// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkToonHighlightsRepresentation
 * @brief   ParaView's "Toon Highlights" representation: toon tones and patterned highlights.
 *
 * A surface representation whose actor draws through vtkToonCompositePolyDataMapper. The
 * highlights depend on the view, and ParaView's filters never see the camera, so the
 * view-dependent work lives here: on every render (REQUEST_RENDER) the delivered geometry
 * goes through a vtkHighlightClusterFilter that follows the view's renderer (its active
 * camera and its lights: ParaView's light kit, or the lights of the Light Inspector) and the
 * actor's property (ParaView's Ambient, Diffuse, Specular and Specular Power, shared with
 * the Surface representation), and a vtkHighlightProjectorFilter, whose output the toon
 * mapper draws. The cluster filter's modification time follows what Eq. (1) reads, so
 * rotating the view recomputes the highlights and nothing else does.
 * The level-of-detail geometry ParaView renders during interaction with large data gets its
 * own pair of filters, so the highlights stay on while the view turns.
 *
 * The toon mappers colour as the Surface representation does (solid colour, Color By a
 * point or cell array through its lookup table, textures) and quantize the light into
 * tones; explicit tone colours override.
 */
#ifndef vtkToonHighlightsRepresentation_h
#define vtkToonHighlightsRepresentation_h

#include "ToonHighlightsParaViewModule.h" // for export macro
#include "vtkGeometryRepresentationWithFaces.h"
#include "vtkNew.h" // for vtkNew

#include <string> // for std::string

class vtkHighlightClusterFilter;
class vtkHighlightProjectorFilter;
class vtkToonCompositePolyDataMapper;
class vtkRenderer;
class vtkToonShading;

class TOONHIGHLIGHTSPARAVIEW_EXPORT vtkToonHighlightsRepresentation
  : public vtkGeometryRepresentationWithFaces
{
public:
  static vtkToonHighlightsRepresentation* New();
  vtkTypeMacro(vtkToonHighlightsRepresentation, vtkGeometryRepresentationWithFaces);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  int ProcessViewRequest(vtkInformationRequestKey* request_type, vtkInformation* inInfo,
    vtkInformation* outInfo) override;

  ///@{
  /// Toon tones: their number and, optionally, their colours (darkest first; tones without
  /// a colour follow the solid colour).
  void SetNumberOfTones(int tones);
  void AddToneColor(double r, double g, double b);
  void ClearToneColors();
  ///@}

  ///@{
  /// Highlights: on/off, colour, pattern (0 none, 1 star, 2 sparkle, 3 cross, 4 streak,
  /// 5 ring, 6 dots) or a PNG file with alpha (overrides the built-in pattern when set), the
  /// mask (0 per vertex as in the paper, 1 per fragment) and the pattern's size.
  void SetShowHighlights(bool show);
  void SetHighlightColor(double r, double g, double b);
  void SetAutomaticHighlightColor(bool automatic);
  void SetPattern(int pattern);
  void SetPatternFile(const char* file);
  void SetMaskMode(int mode);
  void SetPatternScale(double scale);
  void SetPatternFit(int fit);
  void SetPatternSize(double size);
  void SetClipPatternToHighlight(bool clip);
  void SetMinimumPatternSize(double pixels);
  void SetViewFacing(double facing);
  void SetMinimumClusterSize(int vertices);
  void SetMaximumPatterns(int patterns);
  void SetPatternSpacing(double spacing);
  void SetMinimumClusterArea(double pixels);
  void SetMinimumPatternSupport(double share);
  void SetSupportShift(double share);
  void SetMergeDistance(double distance);
  void SetNormalSmoothing(int rings);
  void SetSplitElongated(bool split);
  void SetSplitAspect(double aspect);
  void SetMaximumSplit(int pieces);
  ///@}

  ///@{
  /// The artist's controls on every pattern (vtkHighlightProjectorFilter's PatternOffset,
  /// PatternRotation, PatternAxisScale, PatternSquash).
  void SetPatternOffset(double right, double up);
  void SetPatternRotation(double degrees);
  void SetPatternAxisScale(double x, double y);
  void SetPatternSquash(double squash);
  /// Per light and per tracked highlight (ParaView's repeated properties: seven values
  /// each, the light index or track id first, a whole number passed as a double like the
  /// rest; see vtkHighlightProjectorFilter).
  void SetLightPatternTransform(double light, double offsetRight, double offsetUp, double rotation,
    double scaleX, double scaleY, double squash);
  void RemoveAllLightPatternTransforms();
  void SetTrackPatternTransform(double track, double offsetRight, double offsetUp, double rotation,
    double scaleX, double scaleY, double squash);
  void RemoveAllTrackPatternTransforms();
  ///@}

  ///@{
  /// Outline where the surface turns away from the view.
  void SetOutline(bool outline);
  void SetOutlineWidth(double width);
  void SetSoftness(double softness);
  void SetOutlineColor(double r, double g, double b);
  ///@}

  ///@{
  /// The labels' thresholds on Eq. (1) (the material is the representation's own Ambient,
  /// Diffuse, Specular and Specular Power; the lights are the view's).
  void SetBrightThreshold(double threshold);
  void SetSpecularThreshold(double threshold);
  ///@}

  ///@{
  /// The cluster search (vtkHighlightClusterFilter) and the projectors' up vector and
  /// projection (vtkHighlightProjectorFilter).
  void SetSearchMode(int mode);
  void SetSampleFraction(double fraction);
  void SetFrameCoherence(bool coherence);
  void SetUpVectorMode(int mode);
  void SetProjectionMode(int mode);
  ///@}

  ///@{
  /// Motion: tracked clusters (vtkHighlightClusterFilter::TrackClusters), projectors that
  /// follow them (vtkHighlightProjectorFilter::TemporalCoherence) and pattern fades.
  void SetTrackHighlights(bool track);
  void SetSmoothProjectors(bool smooth);
  void SetFadeFrames(int frames);
  ///@}

  ///@{
  /**
   * Patterns that still move after the view stopped. Fades and smoothing advance by frames
   * (vtkHighlightProjectorFilter::GetSettling), so when a drag ends with a pattern half faded
   * the application draws a few more frames: while GetSettling() is true (the projectors of
   * the path that rendered last, full resolution or level of detail, in the process that
   * rendered it: the client, or the server when the view renders remotely), call
   * SettleFrame() and render. SettleFrame makes the next render a new frame of the same
   * view (the cluster filter executes again); every rank of ParaView's MPI engine gets the
   * command, so their filters execute together (the root rank's GetSettling decides for
   * all: a pattern on another rank can stop before it settled). The plugin's client
   * behaviour does this in ParaView and ToonStudio, asking the client and the render
   * server; pvpython and pvbatch scripts can use the ToonSettling and ToonSettleFrame
   * properties (ToonSettling is the client's answer: right in builtin sessions, pvbatch and
   * local rendering).
   */
  bool GetSettling();
  void SettleFrame();
  ///@}

  ///@{
  /// The filters and the shading, for tests and for inspection (the level-of-detail
  /// geometry has its own cluster filter).
  vtkHighlightClusterFilter* GetClusterFilter() const;
  vtkHighlightClusterFilter* GetLevelOfDetailClusterFilter() const;
  vtkHighlightProjectorFilter* GetProjectorFilter() const;
  vtkHighlightProjectorFilter* GetLevelOfDetailProjectorFilter() const;
  vtkToonShading* GetShading() const;
  /// The full-resolution mapper (vtkToonCompositePolyDataMapper::GetUploadedBytes, ...).
  vtkToonCompositePolyDataMapper* GetMapper() const;
  ///@}

protected:
  vtkToonHighlightsRepresentation();
  ~vtkToonHighlightsRepresentation() override;

private:
  vtkToonHighlightsRepresentation(const vtkToonHighlightsRepresentation&) = delete;
  void operator=(const vtkToonHighlightsRepresentation&) = delete;

  /// One pipeline from delivered geometry to pixels (full resolution, or level of detail).
  struct Path;
  /// The path the actor drew last (level of detail or full resolution).
  Path& RenderedPath() const;
  template <typename Function>
  void ForEachPath(Function function);
  void UpdatePattern();
  void HoldViewOutsideRenders(vtkRenderer* renderer);
  /// Every path's cluster filter holds (or follows) the view.
  void HoldViews(bool hold);

  struct Internals;
  Internals* Internal;
};

#endif
