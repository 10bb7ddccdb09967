// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkToonPolyDataMapper
 * @brief   Toon diffuse shading and projected pattern highlights.
 *
 * A vtkOpenGLPolyDataMapper whose fragment shader replaces VTK's lighting with:
 * - toon diffuse after Lake et al.: NumberOfTones flat tones from L.N (colours set with
 *   SetToneColor, or by default shades of the actor's diffuse colour from 35% to 100%);
 * - highlights: the highlight region (from the per-vertex `ToonLabel` interpolated, the
 *   paper, or Eq. (1) per fragment against SpecularThreshold) drawn in HighlightColor, or,
 *   with a pattern, the pattern texture projected by each cluster's projector (the field
 *   arrays of vtkHighlightProjectorFilter) and drawn with its alpha on the highlight region
 *   only, and only inside the projector's frustum and depth range;
 * - an optional outline where N.V is below OutlineWidth (off by default).
 *
 * The input is the output of vtkHighlightProjectorFilter (or of the cluster filter alone
 * for plain highlights). Eq. (1) uses the mapper's own coefficients and light, which should
 * be the cluster filter's (SetMaterialFromClusterFilter-style copying is left to the
 * application; toon-render does it), so CPU labels and GPU pixels agree.
 *
 * Only enabled effects are compiled into the shader, and the shader is rebuilt only when
 * the set of effects changes (pattern on/off, mask mode, outline on/off): tones, colours,
 * coefficients, the light and the projectors are uniforms and a texture, so a camera orbit
 * (new clusters and projectors every frame) never rebuilds it. GetShaderBuildCount()
 * counts the builds. Projectors live in a float texture with one row per projector, so
 * their number is limited only by the OpenGL maximum texture size (16,384 on llvmpipe);
 * clusters past that limit get plain highlights and a warning.
 */
#ifndef vtkToonPolyDataMapper_h
#define vtkToonPolyDataMapper_h

#include "ToonHighlightsRenderingModule.h" // for export macro
#include "vtkOpenGLPolyDataMapper.h"

#include <memory> // for std::unique_ptr
#include <string> // for std::string

class vtkLight;

class TOONHIGHLIGHTSRENDERING_EXPORT vtkToonPolyDataMapper : public vtkOpenGLPolyDataMapper
{
public:
  static vtkToonPolyDataMapper* New();
  vtkTypeMacro(vtkToonPolyDataMapper, vtkOpenGLPolyDataMapper);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum MaskModes
  {
    VertexMask = 0,
    FragmentMask = 1
  };

  ///@{
  /// Number of flat diffuse tones, 1..16 (default 3).
  void SetNumberOfTones(int tones);
  int GetNumberOfTones() const { return this->NumberOfTones; }
  ///@}

  ///@{
  /// Explicit colour of tone `index` (0 the darkest). Tones never set follow the actor's
  /// diffuse colour.
  void SetToneColor(int index, double r, double g, double b);
  void ClearToneColors();
  ///@}

  ///@{
  /// Colour of the highlight and of the pattern (default white).
  void SetHighlightColor(double r, double g, double b);
  const double* GetHighlightColor() const { return this->HighlightColor; }
  ///@}

  ///@{
  /// Draw highlights at all (default on). Off: toon tones only.
  void SetHighlights(bool enabled);
  bool GetHighlights() const { return this->Highlights; }
  ///@}

  ///@{
  /// VertexMask (the paper, default) or FragmentMask.
  void SetMaskMode(int mode);
  int GetMaskMode() const { return this->MaskMode; }
  ///@}

  ///@{
  /// Optional outline (default off), its width in |N.V| and its colour.
  void SetOutline(bool enabled);
  bool GetOutline() const { return this->Outline; }
  void SetOutlineWidth(double width) { this->OutlineWidth = width; }
  double GetOutlineWidth() const { return this->OutlineWidth; }
  void SetOutlineColor(double r, double g, double b);
  ///@}

  ///@{
  /// The pattern: a built-in name (star, sparkle, cross, streak, ring, dots) or a PNG file
  /// with alpha. Empty (default): plain highlights. A missing or unreadable file is an error
  /// and the object renders with plain highlights.
  void SetPattern(const std::string& nameOrFile);
  const char* GetPattern() const { return this->Pattern.c_str(); }
  /// Where the built-in patterns are (set at build time; TOONHIGHLIGHTS_TEXTURE_DIR overrides).
  static std::string GetBuiltInPatternDirectory();
  ///@}

  ///@{
  /// Eq. (1) coefficients and threshold for the fragment mask; keep them equal to the
  /// cluster filter's.
  void SetMaterial(double ka, double kd, double ks, double power);
  void SetIntensities(double ambient, double light);
  void SetSpecularThreshold(double threshold) { this->SpecularThreshold = threshold; }
  double GetSpecularThreshold() const { return this->SpecularThreshold; }
  ///@}

  ///@{
  /// The lights of the tones and the fragment mask, as in vtkHighlightClusterFilter: SetLight
  /// makes `light` the only one, AddLight adds another (at most 8); none (default): a
  /// headlight. The tone follows the light that lights a fragment most.
  void SetLight(vtkLight* light);
  void AddLight(vtkLight* light);
  void RemoveAllLights();
  int GetNumberOfLights() const;
  vtkLight* GetLight(int index = 0) const;
  ///@}

  /// Shader programs built so far by this mapper.
  int GetShaderBuildCount() const { return this->ShaderBuildCount; }

  /// True when a pattern is set and its texture could be read.
  bool GetPatternLoaded() const;

  void ReleaseGraphicsResources(vtkWindow* window) override;

protected:
  vtkToonPolyDataMapper();
  ~vtkToonPolyDataMapper() override;

  void ReplaceShaderValues(
    std::map<vtkShader::Type, vtkShader*> shaders, vtkRenderer* ren, vtkActor* actor) override;
  void SetMapperShaderParameters(
    vtkOpenGLHelper& cellBO, vtkRenderer* ren, vtkActor* actor) override;
  void RenderPieceStart(vtkRenderer* ren, vtkActor* actor) override;
  void RenderPieceFinish(vtkRenderer* ren, vtkActor* actor) override;

  int NumberOfTones = 3;
  double HighlightColor[3] = { 1.0, 1.0, 1.0 };
  bool Highlights = true;
  int MaskMode = VertexMask;
  bool Outline = false;
  double OutlineWidth = 0.2;
  double OutlineColor[3] = { 0.05, 0.05, 0.05 };
  std::string Pattern;
  double Ambient = 0.1;
  double Diffuse = 0.7;
  double Specular = 0.5;
  double SpecularPower = 40.0;
  double AmbientIntensity = 1.0;
  double LightIntensity = 1.0;
  double SpecularThreshold = 1.0;
  int ShaderBuildCount = 0;

private:
  vtkToonPolyDataMapper(const vtkToonPolyDataMapper&) = delete;
  void operator=(const vtkToonPolyDataMapper&) = delete;

  struct Internals;
  std::unique_ptr<Internals> Internal;
};

#endif
