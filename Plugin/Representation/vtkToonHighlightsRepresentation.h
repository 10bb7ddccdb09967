// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkToonHighlightsRepresentation
 * @brief   ParaView's "Toon Highlights" representation: toon tones and patterned highlights.
 *
 * A surface representation whose actor draws through vtkToonCompositePolyDataMapper. The
 * highlights depend on the view, and ParaView's filters never see the camera, so the
 * view-dependent work lives here: on every render (REQUEST_RENDER) the delivered geometry
 * goes through a vtkHighlightClusterFilter that follows the view's active camera and a
 * vtkHighlightProjectorFilter, whose output the toon mapper draws. The cluster filter's
 * modification time follows the view (camera position, focal point, up, projection and the
 * actor's matrix), so rotating the view recomputes the highlights and nothing else does.
 * The level-of-detail geometry ParaView renders during interaction with large data gets its
 * own pair of filters, so the highlights stay on while the view turns.
 *
 * The toon tones come from the representation's solid colour (or explicit tone colours):
 * colouring by a data array does not apply to this representation.
 */
#ifndef vtkToonHighlightsRepresentation_h
#define vtkToonHighlightsRepresentation_h

#include "ToonHighlightsParaViewModule.h" // for export macro
#include "vtkGeometryRepresentationWithFaces.h"
#include "vtkNew.h" // for vtkNew

#include <string> // for std::string

class vtkHighlightClusterFilter;
class vtkHighlightProjectorFilter;
class vtkLight;
class vtkToonCompositePolyDataMapper;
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
  void SetPattern(int pattern);
  void SetPatternFile(const char* file);
  void SetMaskMode(int mode);
  void SetPatternScale(double scale);
  ///@}

  ///@{
  /// Outline where the surface turns away from the view.
  void SetOutline(bool outline);
  void SetOutlineWidth(double width);
  void SetOutlineColor(double r, double g, double b);
  ///@}

  ///@{
  /// Eq. (1): material, thresholds and light (0 headlight, 1 key light from the upper left
  /// of the view, following the camera). Used by the clusters and the shader alike.
  void SetToonAmbient(double ka);
  void SetToonDiffuse(double kd);
  void SetToonSpecular(double ks);
  void SetToonSpecularPower(double power);
  void SetBrightThreshold(double threshold);
  void SetSpecularThreshold(double threshold);
  void SetLightMode(int mode);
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
  /// The filters and the shading, for tests and for inspection (the level-of-detail
  /// geometry has its own cluster filter).
  vtkHighlightClusterFilter* GetClusterFilter() const;
  vtkHighlightClusterFilter* GetLevelOfDetailClusterFilter() const;
  vtkHighlightProjectorFilter* GetProjectorFilter() const;
  vtkToonShading* GetShading() const;
  ///@}

protected:
  vtkToonHighlightsRepresentation();
  ~vtkToonHighlightsRepresentation() override;

private:
  vtkToonHighlightsRepresentation(const vtkToonHighlightsRepresentation&) = delete;
  void operator=(const vtkToonHighlightsRepresentation&) = delete;

  /// One pipeline from delivered geometry to pixels (full resolution, or level of detail).
  struct Path;
  template <typename Function>
  void ForEachPath(Function function);
  void UpdateMaterial();
  void UpdatePattern();

  struct Internals;
  Internals* Internal;
};

#endif
