// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkToonPolyDataMapper
 * @brief   Toon diffuse shading and projected pattern highlights.
 *
 * A vtkOpenGLPolyDataMapper whose fragment shader replaces VTK's lighting with the toon
 * look of its vtkToonShading (see there: tones, highlight masks, projected patterns,
 * outline). The setters below are that shading object's, for convenience; GetShading()
 * gives the object itself, which other toon mappers (vtkToonCompositePolyDataMapper) may
 * share.
 *
 * The input is the output of vtkHighlightProjectorFilter (or of the cluster filter alone
 * for plain highlights). The look comes from VTK: the colour from the mapper's usual
 * colouring (solid colour, scalars through the lookup table, textures), Eq. (1) from the
 * actor's vtkProperty and the renderer's lights, as the cluster filter reads them (give it
 * the same actor and renderer), so CPU labels and GPU pixels agree.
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
#include "vtkSmartPointer.h" // for vtkSmartPointer
#include "vtkStateStorage.h" // for vtkStateStorage
#include "vtkToonShading.h"  // for the shading's API

#include <string> // for std::string

class TOONHIGHLIGHTSRENDERING_EXPORT vtkToonPolyDataMapper : public vtkOpenGLPolyDataMapper
{
public:
  static vtkToonPolyDataMapper* New();
  vtkTypeMacro(vtkToonPolyDataMapper, vtkOpenGLPolyDataMapper);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum MaskModes
  {
    VertexMask = vtkToonShading::VertexMask,
    FragmentMask = vtkToonShading::FragmentMask
  };

  ///@{
  /// The toon look (never null). Setting one shares it with other mappers.
  void SetShading(vtkToonShading* shading);
  vtkToonShading* GetShading() const { return this->Shading; }
  ///@}

  ///@{
  /// The shading's parameters (see vtkToonShading).
  void SetNumberOfTones(int tones) { this->Shading->SetNumberOfTones(tones); }
  int GetNumberOfTones() const { return this->Shading->GetNumberOfTones(); }
  void SetToneColor(int index, double r, double g, double b)
  {
    this->Shading->SetToneColor(index, r, g, b);
  }
  void ClearToneColors() { this->Shading->ClearToneColors(); }
  void SetHighlightColor(double r, double g, double b)
  {
    this->Shading->SetHighlightColor(r, g, b);
  }
  double* GetHighlightColor() VTK_SIZEHINT(3) { return this->Shading->GetHighlightColor(); }
  void SetAutomaticHighlightColor(bool automatic)
  {
    this->Shading->SetAutomaticHighlightColor(automatic);
  }
  bool GetAutomaticHighlightColor() const { return this->Shading->GetAutomaticHighlightColor(); }
  void SetHighlights(bool enabled) { this->Shading->SetHighlights(enabled); }
  bool GetHighlights() const { return this->Shading->GetHighlights(); }
  void SetMaskMode(int mode) { this->Shading->SetMaskMode(mode); }
  int GetMaskMode() const { return this->Shading->GetMaskMode(); }
  void SetOutline(bool enabled) { this->Shading->SetOutline(enabled); }
  bool GetOutline() const { return this->Shading->GetOutline(); }
  void SetOutlineWidth(double width) { this->Shading->SetOutlineWidth(width); }
  void SetSoftness(double softness) { this->Shading->SetSoftness(softness); }
  double GetSoftness() const { return this->Shading->GetSoftness(); }
  double GetOutlineWidth() const { return this->Shading->GetOutlineWidth(); }
  void SetOutlineColor(double r, double g, double b) { this->Shading->SetOutlineColor(r, g, b); }
  void SetPattern(const std::string& nameOrFile) { this->Shading->SetPattern(nameOrFile); }
  const char* GetPattern() const { return this->Shading->GetPattern(); }
  bool GetPatternLoaded() const { return this->Shading->GetPatternLoaded(); }
  static std::string GetBuiltInPatternDirectory()
  {
    return vtkToonShading::GetBuiltInPatternDirectory();
  }
  int GetShaderBuildCount() const { return this->Shading->GetShaderBuildCount(); }
  ///@}

  /// Includes the shading's effect time: a changed effect rebuilds the shader.
  vtkMTimeType GetMTime() override;

  /**
   * Bytes sent to the GPU so far (take differences for a frame; a view may draw several
   * times per frame): VTK's vertex and index buffers when they were rebuilt (only when what
   * VTK draws changed, see vtkToonShading::NeedToRebuildBuffers), the ranges of the toon
   * attributes that changed, the projector texture when it did, and the pattern pass's
   * index buffer when its footprint changed (with VTK's triangles, read back once per build
   * of VTK's index buffer).
   */
  vtkTypeInt64 GetUploadedBytes() const { return this->BufferBytes; }
  /// Times VTK's vertex buffers were built.
  int GetBufferBuildCount() const { return this->BufferBuildCount; }
  /// Triangles the last frame's pattern pass drew (vtkToonShading::SetSeparatePatternPass;
  /// 0 when the frame was drawn in one pass).
  vtkIdType GetPatternPassTriangles() const;
  /// Times the pattern pass read VTK's triangles back: when VTK rebuilt its index buffer
  /// from other cells (a time step of new points alone is not read again).
  int GetPatternPassReads() const;
  /// Bytes the toon state holds on the CPU and in GPU buffers and textures, for the memory
  /// report (see vtkToonShading::GetHeldBytes; VTK's own buffers are not counted).
  vtkTypeInt64 GetStateBytes() const;

  void ReleaseGraphicsResources(vtkWindow* window) override;

protected:
  vtkToonPolyDataMapper();
  ~vtkToonPolyDataMapper() override;

  void ReplaceShaderValues(
    std::map<vtkShader::Type, vtkShader*> shaders, vtkRenderer* ren, vtkActor* actor) override;
  void SetMapperShaderParameters(
    vtkOpenGLHelper& cellBO, vtkRenderer* ren, vtkActor* actor) override;
  /// Checks the program compiles before VTK uses it (see vtkToonShading::CheckProgram).
  void UpdateShaders(vtkOpenGLHelper& cellBO, vtkRenderer* ren, vtkActor* actor) override;
  /// Also when the triangles' program must change between one pass and two, and when the
  /// renderer's lights are not those a program was built for (vtkToonShading::LightLayout).
  bool GetNeedToRebuildShaders(vtkOpenGLHelper& cellBO, vtkRenderer* ren, vtkActor* act) override;
  /// Draws nothing when no program compiles (VTK 9.2 would crash on it); after VTK's draw,
  /// the pattern's own pass (vtkToonShading::UsesPatternPass).
  void RenderPieceDraw(vtkRenderer* ren, vtkActor* actor) override;
  void RenderPieceStart(vtkRenderer* ren, vtkActor* actor) override;
  void RenderPieceFinish(vtkRenderer* ren, vtkActor* actor) override;

  /**
   * Rebuilds the index buffers only when what they are made of changed: the cells, the
   * points (polygons are triangulated), the representation and what the property draws
   * (vertices, edges, edge flags). VTK 9.2 rebuilds them whenever the input's modification
   * time changes, and the toon input changes every frame in its point arrays alone (labels
   * and projector ids): rebuilding was half of a frame at a million points.
   */
  void BuildIBO(vtkRenderer* ren, vtkActor* act, vtkPolyData* poly) override;
  /// Only when what VTK draws changed (vtkToonShading::NeedToRebuildBuffers): the toon
  /// attributes have buffers of their own, updated where they changed.
  bool GetNeedToRebuildBufferObjects(vtkRenderer* ren, vtkActor* act) override;
  /// Only when the points or cells changed (vtkToonShading::SameGeometry), not on every frame.
  void ComputeBounds() override;
  void BuildBufferObjects(vtkRenderer* ren, vtkActor* act) override;

  vtkSmartPointer<vtkToonShading> Shading;

private:
  vtkToonPolyDataMapper(const vtkToonPolyDataMapper&) = delete;
  void operator=(const vtkToonPolyDataMapper&) = delete;

  vtkToonShading::ResourcesPointer Resources;
  vtkStateStorage IndexBufferState; ///< what the index buffers were last built from
  vtkStateStorage DrawnState;       ///< what the vertex buffers were last built from
  vtkStateStorage BoundsState;      ///< the geometry the bounds were computed from
  vtkTypeInt64 BufferBytes = 0;     ///< sent so far
  int BufferBuildCount = 0;
  bool PatternPass = false;         ///< this frame draws the pattern in a pass of its own
  bool TrianglesWithPattern = true; ///< the triangles' program holds the pattern
};

#endif
