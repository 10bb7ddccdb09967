// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkToonShading
 * @brief   The toon look shared by vtkToonPolyDataMapper and vtkToonCompositePolyDataMapper.
 *
 * Holds the parameters of the toon shading and does the work every toon mapper needs, so
 * the single-block mapper and the composite mapper (ParaView's representations render
 * through a vtkCompositePolyDataMapper2) draw the same pixels from the same code:
 * - toon diffuse after Lake et al.: VTK computes the surface colour as usual (the actor's
 *   solid colour, point or cell scalars through the mapper's lookup table, colour textures)
 *   and the toon code lights it in NumberOfTones flat tones instead of smoothly: the diffuse
 *   light sum(Il max(L.N, 0)) over the renderer's lights, clamped to 1, picks the tone,
 *   whose colour is ambient colour + diffuse colour x level x the colour of the brightest
 *   light, the levels from 35% to 100%.
 *   A tone given a colour with SetToneColor replaces that (ParaView's Tone Colors). Actor
 *   textures multiply the tones as they multiply VTK's lighting;
 * - highlights on top: the highlight region (the per-vertex `ToonLabel` interpolated, the
 *   paper, or Eq. (1) per fragment against the cluster filter's SpecularThreshold) drawn in
 *   the highlight colour, or, with a pattern, the pattern texture projected by each
 *   cluster's projector (the field arrays of vtkHighlightProjectorFilter) and drawn with its
 *   alpha on the highlight region only, and only inside the projector's frustum and depth
 *   range;
 * - an optional outline where N.V is below OutlineWidth (off by default).
 *
 * The highlight colour is automatic by default: the actor's specular colour (VTK's default
 * white), with a keyline (a dark shade of the tone, about 1.5 pixels, around the pattern's
 * shapes or inside the plain highlight's border) wherever that colour's luminance is within
 * 0.4 of the tone's, so a white, light grey or yellow mesh still shows its patterns.
 * SetHighlightColor gives an explicit colour instead (no keyline).
 *
 * Eq. (1) reads what vtkHighlightClusterFilter reads, so CPU labels and GPU pixels agree:
 * the material is the actor's vtkProperty (VTK's own uniforms), the lights are the
 * renderer's (vtkHighlightClusterFilter::GetSceneLights) and the threshold of the fragment
 * mask is the one the filter wrote into its output (`ToonSpecularThreshold`; without it the
 * filter's default).
 *
 * Only enabled effects are compiled into the shader: GetEffectTime() changes only when the
 * set of effects changes (highlights on/off, pattern on/off, mask mode, outline on/off,
 * soft edges on/off, tone colours set or none), and the mappers rebuild their shaders only
 * then, or when the renderer's lights change in number or in which are positional (each
 * program is compiled for them: LightLayout). Tones, colours, coefficients, the lights'
 * directions and intensities and the projectors are uniforms and textures, so a camera orbit
 * never rebuilds a shader.
 * Several mappers may share one vtkToonShading (vtkToonPolyDataMapper::SetShading).
 */
#ifndef vtkToonShading_h
#define vtkToonShading_h

#include "ToonHighlightsRenderingModule.h" // for export macro
#include "vtkObject.h"
#include "vtkShader.h"       // for vtkShader::Type
#include "vtkSmartPointer.h" // for vtkSmartPointer

#include <cstdint>    // for std::uint32_t
#include <functional> // for std::function
#include <map>        // for std::map
#include <memory>     // for std::unique_ptr
#include <string>     // for std::string
#include <utility>    // for std::pair
#include <vector>     // for std::vector

class vtkActor;
class vtkMapper;
class vtkOpenGLHelper;
class vtkOpenGLIndexBufferObject;
class vtkOpenGLRenderWindow;
class vtkOpenGLVertexBufferObjectGroup;
class vtkPolyData;
class vtkRenderer;
class vtkShaderProgram;
class vtkStateStorage;
class vtkTimeStamp;
class vtkWindow;
struct vtkToonShadingResources;

class TOONHIGHLIGHTSRENDERING_EXPORT vtkToonShading : public vtkObject
{
public:
  static vtkToonShading* New();
  vtkTypeMacro(vtkToonShading, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum MaskModes
  {
    VertexMask = 0,
    FragmentMask = 1
  };

  /// Largest NumberOfTones (the arrays in ToonFragmentDec.glsl).
  enum Limits
  {
    MaximumTones = 16
  };

  ///@{
  /// Number of flat diffuse tones, 1..16 (default 3).
  void SetNumberOfTones(int tones);
  int GetNumberOfTones() const { return this->NumberOfTones; }
  ///@}

  ///@{
  /// Explicit colour of tone `index` (0 the darkest). Tones never set are VTK's colour lit
  /// by the tone's level.
  void SetToneColor(int index, double r, double g, double b);
  void ClearToneColors();
  ///@}

  ///@{
  /// The colour of the highlight and of the pattern. SetHighlightColor gives an explicit one
  /// and turns AutomaticHighlightColor off; AutomaticHighlightColor on (default): the
  /// actor's specular colour with a keyline where it does not stand out (see above).
  void SetHighlightColor(double r, double g, double b);
  vtkGetVector3Macro(HighlightColor, double);
  void SetAutomaticHighlightColor(bool automatic);
  bool GetAutomaticHighlightColor() const { return this->AutomaticHighlightColor; }
  void AutomaticHighlightColorOn() { this->SetAutomaticHighlightColor(true); }
  void AutomaticHighlightColorOff() { this->SetAutomaticHighlightColor(false); }
  ///@}

  ///@{
  /// Draw highlights at all (default on). Off: toon tones only.
  void SetHighlights(bool enabled);
  bool GetHighlights() const { return this->Highlights; }
  ///@}

  /// Whether patterns are drawn: highlights on and a pattern loaded. Without, the mappers
  /// read no projector (a pipeline may leave vtkHighlightProjectorFilter out).
  bool GetDrawsPatterns() const;

  ///@{
  /// VertexMask (the paper, default) or FragmentMask.
  void SetMaskMode(int mode);
  int GetMaskMode() const { return this->MaskMode; }
  ///@}

  ///@{
  /**
   * Softness of the highlight mask's and the tone bands' edges, in [0, 1] (default 0: the
   * paper's hard edges, every picture as before). Above 0 each edge ramps over half a pixel
   * each side (antialiased, from the derivative of the masked quantity) plus Softness times
   * a quarter of the specular threshold (the mask) or half a band (the tones); a clipped
   * pattern fades with the mask. Like Unity Toon Shader's Hard/Soft or Blender's Toon BSDF
   * Smooth. A value outside [0, 1] is an error and is not applied.
   */
  void SetSoftness(double softness);
  double GetSoftness() const { return this->Softness; }
  ///@}

  ///@{
  /**
   * Whether an opaque surface's pattern is drawn in a pass of its own (default on): the mesh
   * with the tones alone, then the whole program over the triangles that can show a pattern
   * (see vtkToonPatternPass). The same pixels as one pass; on a software renderer (Mesa's
   * llvmpipe), which runs the pattern's code for every fragment of a one-pass program, the
   * pattern then costs only where it can appear. Translucent surfaces, picking, cell colours
   * or normals, edges, vertices, non-surface representations and meshes of more than 2^22
   * triangles are drawn in one pass.
   */
  void SetSeparatePatternPass(bool separate);
  bool GetSeparatePatternPass() const { return this->SeparatePatternPass; }
  ///@}

  ///@{
  /// Optional outline (default off), its width in |N.V| and its colour.
  void SetOutline(bool enabled);
  bool GetOutline() const { return this->Outline; }
  void SetOutlineWidth(double width);
  double GetOutlineWidth() const { return this->OutlineWidth; }
  void SetOutlineColor(double r, double g, double b);
  vtkGetVector3Macro(OutlineColor, double);
  ///@}

  ///@{
  /// The pattern: a built-in name (star, sparkle, cross, streak, ring, dots) or a PNG file
  /// with alpha. Empty (default): plain highlights. A missing or unreadable file is an error
  /// and the object renders with plain highlights.
  void SetPattern(const std::string& nameOrFile);
  const char* GetPattern() const { return this->Pattern.c_str(); }
  /// True when a pattern is set and its texture could be read.
  bool GetPatternLoaded() const;
  /// Where the built-in patterns are (set at build time; TOONHIGHLIGHTS_TEXTURE_DIR overrides).
  static std::string GetBuiltInPatternDirectory();
  ///@}

  /// Changes only when the effects compiled into the shader change.
  vtkMTimeType GetEffectTime() const;

  /// Shader programs built so far with this shading (all mappers that share it).
  int GetShaderBuildCount() const { return this->ShaderBuildCount; }

  /**
   * What the mappers fell back to after a shader program failed to compile (VTK 9.2 crashes
   * when it uses a program that did not): the toon program is compiled once before VTK uses
   * it; if it fails, the error is reported (vtkErrorMacro) and the mappers go on with toon
   * tones and plain highlights (no pattern, no outline), then with VTK's own shading, and
   * draw nothing only when even that fails (a broken custom shader replacement on the actor).
   * The fallback stays until ResetShaderFallback().
   */
  enum ShaderFallbacks
  {
    NoFallback = 0,
    PlainToonFallback = 1,
    VTKShadingFallback = 2,
    NothingCompiles = 3
  };
  int GetShaderFallback() const { return this->ShaderFallback; }
  void ResetShaderFallback();

#ifndef __VTK_WRAP__
  ///@{
  /// For the toon mappers. Each mapper (or composite helper) owns a resource object (its
  /// projector and pattern textures); NewResources makes one.
  struct ResourcesDeleter
  {
    void operator()(vtkToonShadingResources* resources) const;
  };
  using ResourcesPointer = std::unique_ptr<vtkToonShadingResources, ResourcesDeleter>;
  static ResourcesPointer NewResources();
  /// A mapper's SetShading: `shading` into `held` (null is an error reported on `owner`);
  /// true when `held` changed.
  static bool Assign(
    vtkObject* owner, vtkSmartPointer<vtkToonShading>& held, vtkToonShading* shading);
  /**
   * Replaces VTK's lighting in the vertex and fragment shaders by the enabled effects.
   * `lit`: VTK lights the primitive (its light complexity is above 0). An unlit one (the
   * property's Lighting off, no light switched on) keeps VTK's own unlit shading: no light
   * makes no tones and no highlights, and VTK's unlit shaders carry no normals to make them.
   * `lights`: LightLayout() of the renderer the program is for.
   */
  void ReplaceShaderValues(std::map<vtkShader::Type, vtkShader*>& shaders, bool lit,
    bool withPattern, std::uint32_t lights);
  /**
   * The renderer's lights as the toon program is compiled for them (the lights of
   * vtkHighlightClusterFilter::GetSceneLights): their number (bits 16 and up) and which are
   * positional (bit l: light l). A program is built for one layout, its loops over the
   * lights unrolled; the mappers rebuild it when the layout changes.
   */
  static std::uint32_t LightLayout(vtkRenderer* renderer);
  /// The mappers' ReplaceShaderValues: the LightLayout the program of `cell` is built for
  /// (noted in `resources` when VTK builds it, not on CheckProgram's trial build).
  std::uint32_t ProgramLights(
    vtkToonShadingResources& resources, const vtkOpenGLHelper* cell, vtkRenderer* renderer) const;
  /// The mappers' GetNeedToRebuildShaders: the program of `cell` was built for other lights.
  static bool LightsChanged(
    const vtkToonShadingResources& resources, const vtkOpenGLHelper& cell, vtkRenderer* renderer);
  /// A piece the mapper draws and where its points start in the mapper's buffers.
  struct Piece
  {
    vtkPolyData* Data;
    vtkIdType StartVertex;
  };
  /**
   * Whether the mapper draws this frame's pattern in a pass of its own
   * (SetSeparatePatternPass): its triangles' program then leaves the pattern out
   * (ReplaceShaderValues's `withPattern` false) and, after VTK's draw, the mapper calls
   * DrawPatternPass. `cellTextures`: the mapper reads cell colours or normals by primitive
   * id; `triangles`: what it draws (past 2^22 triangles, one pass: the pass's grouping would
   * hold about 10 bytes a triangle for a saving bounded by the view's pixels).
   */
  bool UsesPatternPass(
    vtkRenderer* renderer, vtkActor* actor, bool cellTextures, vtkIdType triangles) const;
  /**
   * After VTK's draw, the pattern pass when `draw` (UsesPatternPass; otherwise it only notes
   * that none was drawn): the footprint triangles of each of `pieces` ([first, next) vertex
   * in the buffers, ascending) of VTK's triangle index buffer `triangles`, at depth
   * GL_LEQUAL. `ready` readies the given helper's program as the mapper readies its own
   * (its UpdateShaders) and returns it; `piece(i, program)` sets piece i's values and says
   * whether to draw it. Returns the bytes read back and sent.
   */
  static vtkTypeInt64 DrawPatternPass(vtkToonShadingResources& resources, vtkRenderer* renderer,
    bool draw, vtkOpenGLIndexBufferObject* triangles,
    const std::vector<std::pair<vtkIdType, vtkIdType>>& pieces,
    const std::function<vtkShaderProgram*(vtkOpenGLHelper&)>& ready,
    const std::function<bool(std::size_t, vtkShaderProgram*)>& piece);
  /// Triangles the last pattern pass drew (0 when the mapper drew in one pass).
  static vtkIdType GetPatternPassTriangles(const vtkToonShadingResources& resources);
  /// Times the pass read VTK's triangles back (once per change of what they are made of).
  static int GetPatternPassReads(const vtkToonShadingResources& resources);
  /**
   * VTK rebuilt the mapper's triangle index buffer from `pieces`: the pass reads it again
   * unless it is made of what it was (the same polygons at the same places in the buffers,
   * and the same points where a polygon has more than three, which VTK triangulates by
   * their coordinates): a time step that brings new points only is not read back.
   */
  static void InvalidatePatternPass(
    vtkToonShadingResources& resources, const std::vector<Piece>& pieces);
  /**
   * Compiles the program `build` makes (the mapper's BuildShaders) before VTK uses it and
   * falls back along ShaderFallbacks until one compiles. False when nothing does: the mapper
   * must then not draw.
   */
  bool CheckProgram(vtkRenderer* renderer,
    const std::function<void(std::map<vtkShader::Type, vtkShader*>&)>& build);
  /// A piece a mapper draws, and where its points start in the mapper's vertex buffers.
  /**
   * Before drawing: reads the fragment mask's threshold from `pieces`; sends their toon
   * vertex attributes (label, projector id) to buffers of the mapper's own, only the ranges
   * that changed (see BindAttributes); uploads their projectors (one texture, the pieces'
   * projectors one after another, re-uploaded only when a piece changed) and the pattern,
   * and activates both textures.
   */
  void StartRender(vtkToonShadingResources& resources, vtkOpenGLRenderWindow* window,
    const std::vector<Piece>& pieces) const;
  /// Adds the toon vertex attributes to the vertex array object of `cell` (its program
  /// bound: the mappers' SetMapperShaderParameters).
  void BindAttributes(vtkToonShadingResources& resources, vtkOpenGLHelper& cell) const;
  /// Bytes the last StartRender sent to the GPU: toon attributes and projector texture.
  static vtkTypeInt64 GetUploadedBytes(const vtkToonShadingResources& resources);
  /**
   * Bytes the toon state of a mapper holds (the mappers' GetStateBytes): its vertex
   * attributes' copies and buffers (8 + 8 bytes a vertex), the projector texture (80 bytes a
   * projector), the pattern's textures and, once a pattern pass was drawn, its triangles
   * grouped by provoking vertex (about 20 bytes a vertex) and its index buffer. VTK's own
   * vertex and index buffers, which any VTK mapper of the mesh holds, are not counted.
   */
  static vtkTypeInt64 GetHeldBytes(const vtkToonShadingResources& resources);
  /**
   * For the mappers' GetNeedToRebuildBufferObjects. VTK rebuilds a mapper's vertex and index
   * buffers whenever a piece's modification time changes, and the toon filters' outputs
   * change on every frame in their own arrays alone (their toon attributes are not VTK's
   * buffers). Given VTK's answer `vtkRebuilds`, true only when something VTK draws changed
   * since the last call that returned true: a piece's points, cells, the other point and
   * cell arrays (the toon arrays too when the mapper colours by one), the field data when
   * it colours by field data, the mapper, the property, the texture or picking. `drawn`
   * holds the mapper's state between calls; `pieces` come in the same order every time (a
   * composite mapper's by flat index), and new piece objects around the same points, cells
   * and arrays count as the same pieces.
   */
  static bool NeedToRebuildBuffers(bool vtkRebuilds, vtkStateStorage& drawn, vtkMapper* mapper,
    vtkRenderer* renderer, vtkActor* actor, const std::vector<vtkPolyData*>& pieces);
  /**
   * For the mappers' ComputeBounds. VTK 9.2's OpenGL mappers compute the bounds of the
   * points the cells use (a pass over the mesh, with an allocation) whenever the input's
   * time changes: on every frame for the toon filters' output, whose points and cells do not
   * change. True when `pieces` have the points and cells (and `other`, e.g. the block
   * visibilities' time) of the last call that returned false; `held` keeps them.
   */
  static bool SameGeometry(
    vtkStateStorage& held, const std::vector<vtkPolyData*>& pieces, vtkMTimeType other);
  /// Bytes of VTK's vertex buffers in `buffers` (vertexMC, normalMC, tcoord, scalarColor)
  /// uploaded after `since`, and of the index buffers of `primitives` (count of them).
  static vtkTypeInt64 VertexBufferBytes(
    vtkOpenGLVertexBufferObjectGroup* buffers, const vtkTimeStamp& since);
  static vtkTypeInt64 IndexBufferBytes(const vtkOpenGLHelper* primitives, int count);
  /// Where the projectors of `piece` start in the texture of the last StartRender.
  int GetProjectorOffset(const vtkToonShadingResources& resources, vtkPolyData* piece) const;
  void FinishRender(vtkToonShadingResources& resources) const;
  /// Sets the uniforms of a program built by ReplaceShaderValues.
  void SetUniforms(const vtkToonShadingResources& resources, vtkShaderProgram* program,
    vtkRenderer* ren, vtkActor* actor) const;
  void ReleaseGraphicsResources(vtkToonShadingResources& resources, vtkWindow* window) const;
  ///@}
#endif

protected:
  vtkToonShading();
  ~vtkToonShading() override;

  int NumberOfTones = 3;
  double HighlightColor[3] = { 1.0, 1.0, 1.0 };
  bool AutomaticHighlightColor = true;
  bool Highlights = true;
  int MaskMode = VertexMask;
  bool Outline = false;
  bool SeparatePatternPass = true;
  double OutlineWidth = 0.2;
  double Softness = 0.0;
  double OutlineColor[3] = { 0.05, 0.05, 0.05 };
  std::string Pattern;
  int ShaderBuildCount = 0;
  int ShaderFallback = NoFallback;
  bool CheckingProgram = false; ///< CheckProgram's build is not counted in ShaderBuildCount

private:
  vtkToonShading(const vtkToonShading&) = delete;
  void operator=(const vtkToonShading&) = delete;

  struct Internals;
  std::unique_ptr<Internals> Internal;
};

#endif
