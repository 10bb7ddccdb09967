// SPDX-License-Identifier: BSD-3-Clause
#include "vtkToonShading.h"

#include "vtkHighlightClusterFilter.h"
#include "vtkToonPatternPass.h"
#include "vtkToonVertexAttributes.h"

#include "ToonDiffuse.h"
#include "ToonFragmentDec.h"
#include "ToonHighlightImpl.h"
#include "ToonHighlightPlain.h"
#include "ToonMaskEnd.h"
#include "ToonMaskFragment.h"
#include "ToonMaskVertex.h"
#include "ToonOutline.h"
#include "ToonOutlineDec.h"
#include "ToonPattern.h"
#include "ToonPatternDec.h"
#include "ToonVertexDec.h"
#include "ToonVertexImpl.h"

#include "vtkAbstractArray.h"
#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkMapper.h"
#include "vtkMath.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLHelper.h"
#include "vtkOpenGLIndexBufferObject.h"
#include "vtkOpenGLRenderPass.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLRenderer.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLState.h"
#include "vtkOpenGLVertexBufferObject.h"
#include "vtkOpenGLVertexBufferObjectGroup.h"
#include "vtkPNGReader.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"
#include "vtkShaderProgram.h"
#include "vtkSmartPointer.h"
#include "vtkStateStorage.h"
#include "vtkTexture.h"
#include "vtkTextureObject.h"
#include "vtkTimeStamp.h"
#include "vtk_glew.h"
#include "vtksys/SystemTools.hxx"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <iterator>
#include <utility>
#include <vector>

#ifndef TOONHIGHLIGHTS_TEXTURE_DIR
#define TOONHIGHLIGHTS_TEXTURE_DIR ""
#endif

vtkStandardNewMacro(vtkToonShading);

/// One mapper's textures: the projectors of the pieces it draws, and the pattern.
struct vtkToonShadingResources
{
  vtkNew<vtkTextureObject> ProjectorTexture;
  vtkNew<vtkTextureObject> PatternTexture;
  vtkNew<vtkTextureObject> PatternRimTexture; ///< the keyline's reach (PatternRim)
  /// The pieces and modification times the projector texture was made from.
  std::vector<std::pair<vtkPolyData*, vtkMTimeType>> Uploaded;
  std::map<vtkPolyData*, int> Offsets;
  int ProjectorCount = 0;
  /// The cluster filter's threshold, read from the pieces (for the fragment mask).
  double SpecularThreshold = 0.0;
  unsigned long PatternGeneration = 0;
  bool Active = false;
  vtkToonVertexAttributes Attributes; ///< toonLabel and toonProjector
  vtkToonPatternPass PatternPass;     ///< the pattern's own pass (UsesPatternPass)
  vtkIdType PatternPassTriangles = 0; ///< what it drew last
  vtkTypeInt64 UploadedBytes = 0;     ///< by the last StartRender
  /// The light layout each of the mapper's programs was built for (ProgramLights).
  std::map<const vtkOpenGLHelper*, std::uint32_t> Lights;
};

namespace
{
/// Uploads `texels` (RGBA floats, width x height) into `texture`, nearest sampling.
void UploadFloatTexture(vtkTextureObject* texture, vtkOpenGLRenderWindow* window,
  unsigned int width, unsigned int height, std::vector<float>& texels)
{
  texture->SetContext(window);
  texture->SetMinificationFilter(vtkTextureObject::Nearest);
  texture->SetMagnificationFilter(vtkTextureObject::Nearest);
  texture->SetWrapS(vtkTextureObject::ClampToEdge);
  texture->SetWrapT(vtkTextureObject::ClampToEdge);
  texture->Create2DFromRaw(width, height, 4, VTK_FLOAT, texels.data());
}

/// Uploads an 8-bit pattern image of `components` channels (dims[0] x dims[1]) into
/// `texture`, sampled bilinearly and clamped to its edge.
void UploadPatternTexture(vtkTextureObject* texture, vtkOpenGLRenderWindow* window,
  const int dims[3], int components, void* texels)
{
  texture->SetContext(window);
  texture->SetMinificationFilter(vtkTextureObject::Linear);
  texture->SetMagnificationFilter(vtkTextureObject::Linear);
  texture->SetWrapS(vtkTextureObject::ClampToEdge);
  texture->SetWrapT(vtkTextureObject::ClampToEdge);
  texture->Create2DFromRaw(static_cast<unsigned int>(dims[0]), static_cast<unsigned int>(dims[1]),
    components, VTK_UNSIGNED_CHAR, texels);
}

/// Texels per projector row: the four rows of its matrix, then its pattern opacity.
constexpr unsigned int ProjectorTexels = 5;

/// The projectors' HighlightPatternOpacity when it has one value per projector.
vtkDataArray* PatternOpacity(vtkPolyData* piece, int projectors)
{
  vtkDataArray* opacity = piece->GetFieldData()->GetArray("HighlightPatternOpacity");
  return opacity && opacity->GetNumberOfComponents() == 1 &&
      opacity->GetNumberOfTuples() == projectors
    ? opacity
    : nullptr;
}

/// 1 where the piece's patterns are clipped to the highlight mask (HighlightPatternClip,
/// the default without the array), 0 where they are drawn whole.
float PatternClip(vtkPolyData* piece)
{
  vtkDataArray* clip = piece->GetFieldData()->GetArray("HighlightPatternClip");
  return clip && clip->GetNumberOfTuples() > 0 && clip->GetTuple1(0) == 0.0 ? 0.0F : 1.0F;
}

/// Radius of the keyline around a pattern's shapes, in texture coordinates.
constexpr double KeylineRadius = 0.035;

/**
 * The keyline's reach: at each texel of an RGBA `pattern` (8 bits), the most alpha that
 * bilinear samples KeylineRadius away find in 8 directions (0-255). The fragment shader
 * reads it with one bilinear sample where it would otherwise take the 8 (a software
 * rasterizer runs them for every fragment, keyline or not).
 */
std::vector<unsigned char> PatternRim(vtkImageData* pattern)
{
  int dims[3];
  pattern->GetDimensions(dims);
  const int width = dims[0];
  const int height = dims[1];
  const auto* rgba = static_cast<const unsigned char*>(pattern->GetScalarPointer());
  const auto alpha = [&](int x, int y)
  {
    x = std::clamp(x, 0, width - 1);
    y = std::clamp(y, 0, height - 1);
    return static_cast<double>(rgba[4 * (static_cast<std::size_t>(y) * width + x) + 3]);
  };
  // Bilinear at texture coordinates (u, v), clamped to the edge as the texture samples.
  const auto sample = [&](double u, double v)
  {
    const double x = u * width - 0.5;
    const double y = v * height - 0.5;
    const double x0 = std::floor(x);
    const double y0 = std::floor(y);
    const double fx = x - x0;
    const double fy = y - y0;
    const int i = static_cast<int>(x0);
    const int j = static_cast<int>(y0);
    return (1.0 - fy) * ((1.0 - fx) * alpha(i, j) + fx * alpha(i + 1, j)) +
      fy * ((1.0 - fx) * alpha(i, j + 1) + fx * alpha(i + 1, j + 1));
  };
  std::array<std::array<double, 2>, 8> taps{};
  for (std::size_t tap = 0; tap < taps.size(); ++tap)
  {
    const double angle = vtkMath::Pi() / 4.0 * static_cast<double>(tap);
    taps[tap] = { KeylineRadius * std::cos(angle), KeylineRadius * std::sin(angle) };
  }
  std::vector<unsigned char> rim(static_cast<std::size_t>(width) * height);
  for (int y = 0; y < height; ++y)
  {
    for (int x = 0; x < width; ++x)
    {
      const double u = (x + 0.5) / width;
      const double v = (y + 0.5) / height;
      double most = 0.0;
      for (const std::array<double, 2>& tap : taps)
      {
        most = std::max(most, sample(u + tap[0], v + tap[1]));
      }
      rim[static_cast<std::size_t>(y) * width + x] =
        static_cast<unsigned char>(std::lround(std::clamp(most, 0.0, 255.0)));
    }
  }
  return rim;
}

vtkDataArray* ProjectorMatrices(vtkPolyData* piece)
{
  vtkDataArray* matrices =
    piece ? piece->GetFieldData()->GetArray("HighlightProjectorMatrix") : nullptr;
  return matrices && matrices->GetNumberOfComponents() == 16 ? matrices : nullptr;
}
}

struct vtkToonShading::Internals
{
  std::array<std::array<double, 3>, MaximumTones> ToneColors{};
  std::array<bool, MaximumTones> ToneColorSet{};
  /// The threshold of a cluster filter with its defaults, for input without one.
  double DefaultSpecularThreshold = vtkNew<vtkHighlightClusterFilter>()->GetSpecularThreshold();
  /// The last light error reported, so that a scene with too many lights says so once.
  std::string LastLightError;
  vtkSmartPointer<vtkImageData> PatternImage;
  std::vector<unsigned char> PatternRim; ///< PatternRim(PatternImage)
  /// Counts pattern changes, so each mapper's texture knows when it is stale.
  unsigned long PatternGeneration = 1;
  vtkTimeStamp EffectTime;

  bool PatternEffect(const vtkToonShading* self) const
  {
    return self->Highlights && this->PatternImage != nullptr;
  }

  /// Whether any tone has a colour of its own (the program's explicit tones).
  bool AnyToneColorSet() const
  {
    return std::find(this->ToneColorSet.begin(), this->ToneColorSet.end(), true) !=
      this->ToneColorSet.end();
  }
};

vtkToonShading::vtkToonShading()
  : Internal(new Internals)
{
  this->Internal->EffectTime.Modified();
}

vtkToonShading::~vtkToonShading() = default;

std::string vtkToonShading::GetBuiltInPatternDirectory()
{
  const char* overridden = std::getenv("TOONHIGHLIGHTS_TEXTURE_DIR");
  return overridden && *overridden ? overridden : TOONHIGHLIGHTS_TEXTURE_DIR;
}

vtkMTimeType vtkToonShading::GetEffectTime() const
{
  return this->Internal->EffectTime.GetMTime();
}

void vtkToonShading::SetNumberOfTones(int tones)
{
  tones = std::max(1, std::min<int>(MaximumTones, tones));
  if (tones != this->NumberOfTones)
  {
    this->NumberOfTones = tones; // a uniform: no shader rebuild
    this->Modified();
  }
}

void vtkToonShading::SetToneColor(int index, double r, double g, double b)
{
  if (index < 0 || index >= MaximumTones)
  {
    vtkErrorMacro("SetToneColor: index " << index << " outside 0.." << MaximumTones - 1);
    return;
  }
  if (!this->Internal->AnyToneColorSet())
  {
    this->Internal->EffectTime.Modified(); // the program's explicit tones (ReplaceShaderValues)
  }
  this->Internal->ToneColors[index] = { r, g, b };
  this->Internal->ToneColorSet[index] = true;
  this->Modified();
}

void vtkToonShading::ClearToneColors()
{
  if (this->Internal->AnyToneColorSet())
  {
    this->Internal->EffectTime.Modified();
  }
  this->Internal->ToneColorSet.fill(false);
  this->Modified();
}

void vtkToonShading::SetHighlightColor(double r, double g, double b)
{
  this->HighlightColor[0] = r;
  this->HighlightColor[1] = g;
  this->HighlightColor[2] = b;
  this->AutomaticHighlightColor = false;
  this->Modified();
}

void vtkToonShading::SetAutomaticHighlightColor(bool automatic)
{
  if (automatic != this->AutomaticHighlightColor)
  {
    this->AutomaticHighlightColor = automatic;
    this->Modified();
  }
}

void vtkToonShading::SetOutlineColor(double r, double g, double b)
{
  this->OutlineColor[0] = r;
  this->OutlineColor[1] = g;
  this->OutlineColor[2] = b;
  this->Modified();
}

void vtkToonShading::SetOutlineWidth(double width)
{
  this->OutlineWidth = width;
  this->Modified();
}

void vtkToonShading::SetSoftness(double softness)
{
  if (!(softness >= 0.0 && softness <= 1.0))
  {
    vtkErrorMacro("Softness must be in [0, 1], got " << softness);
    return;
  }
  if (softness != this->Softness)
  {
    if ((softness > 0.0) != (this->Softness > 0.0))
    {
      this->Internal->EffectTime.Modified(); // the program's soft edges (ReplaceShaderValues)
    }
    this->Softness = softness;
    this->Modified();
  }
}

void vtkToonShading::SetHighlights(bool enabled)
{
  if (enabled != this->Highlights)
  {
    this->Highlights = enabled;
    this->Internal->EffectTime.Modified();
    this->Modified();
  }
}

void vtkToonShading::SetMaskMode(int mode)
{
  if (mode != VertexMask && mode != FragmentMask)
  {
    vtkErrorMacro("MaskMode must be VertexMask (0) or FragmentMask (1), got " << mode);
    return;
  }
  if (mode != this->MaskMode)
  {
    this->MaskMode = mode;
    this->Internal->EffectTime.Modified();
    this->Modified();
  }
}

void vtkToonShading::SetSeparatePatternPass(bool separate)
{
  if (separate != this->SeparatePatternPass)
  {
    this->SeparatePatternPass = separate;
    this->Internal->EffectTime.Modified(); // the triangles' program changes
    this->Modified();
  }
}

void vtkToonShading::SetOutline(bool enabled)
{
  if (enabled != this->Outline)
  {
    this->Outline = enabled;
    this->Internal->EffectTime.Modified();
    this->Modified();
  }
}

bool vtkToonShading::GetPatternLoaded() const
{
  return this->Internal->PatternImage != nullptr;
}

void vtkToonShading::SetPattern(const std::string& nameOrFile)
{
  const bool hadPattern = this->Internal->PatternImage != nullptr;
  this->Pattern = nameOrFile;
  this->Internal->PatternImage = nullptr;
  ++this->Internal->PatternGeneration;
  if (!nameOrFile.empty())
  {
    std::string file = nameOrFile;
    if (vtksys::SystemTools::GetFilenameLastExtension(file).empty())
    {
      file = GetBuiltInPatternDirectory() + "/" + nameOrFile + ".png";
    }
    vtkNew<vtkPNGReader> reader;
    if (!vtksys::SystemTools::FileExists(file, true) || !reader->CanReadFile(file.c_str()))
    {
      vtkErrorMacro("pattern '" << nameOrFile << "': cannot read " << file
                                << " (rendering plain highlights instead)");
    }
    else
    {
      reader->SetFileName(file.c_str());
      reader->Update();
      vtkImageData* image = reader->GetOutput();
      vtkDataArray* scalars = image->GetPointData()->GetScalars();
      if (!scalars || scalars->GetNumberOfComponents() != 4 ||
        scalars->GetDataType() != VTK_UNSIGNED_CHAR)
      {
        vtkErrorMacro(
          "pattern '" << file << "': needs 8-bit RGBA (rendering plain highlights instead)");
      }
      else
      {
        this->Internal->PatternImage = vtkSmartPointer<vtkImageData>::New();
        this->Internal->PatternImage->ShallowCopy(image);
        this->Internal->PatternRim = PatternRim(image);
      }
    }
  }
  if (hadPattern != (this->Internal->PatternImage != nullptr))
  {
    this->Internal->EffectTime.Modified(); // the pattern effect appeared or went away
  }
  this->Modified();
}

bool vtkToonShading::GetDrawsPatterns() const
{
  return this->Internal->PatternEffect(this);
}

void vtkToonShading::ResourcesDeleter::operator()(vtkToonShadingResources* resources) const
{
  delete resources;
}

vtkToonShading::ResourcesPointer vtkToonShading::NewResources()
{
  return ResourcesPointer(new vtkToonShadingResources);
}

bool vtkToonShading::Assign(
  vtkObject* owner, vtkSmartPointer<vtkToonShading>& held, vtkToonShading* shading)
{
  if (!shading)
  {
    vtkErrorWithObjectMacro(owner, "SetShading: the shading cannot be null");
    return false;
  }
  if (shading == held)
  {
    return false;
  }
  held = shading;
  return true;
}

std::uint32_t vtkToonShading::LightLayout(vtkRenderer* renderer)
{
  std::vector<vtkHighlightClusterFilter::SceneLight> scene;
  std::string error; // SetUniforms reports it
  vtkHighlightClusterFilter::GetSceneLights(
    renderer, renderer ? renderer->GetActiveCamera() : nullptr, scene, error);
  std::uint32_t layout = static_cast<std::uint32_t>(scene.size()) << 16U;
  for (std::size_t l = 0; l < scene.size(); ++l)
  {
    layout |= scene[l].Positional ? 1U << l : 0U;
  }
  return layout;
}

std::uint32_t vtkToonShading::ProgramLights(
  vtkToonShadingResources& resources, const vtkOpenGLHelper* cell, vtkRenderer* renderer) const
{
  const std::uint32_t layout = LightLayout(renderer);
  if (!this->CheckingProgram)
  {
    // VTK's own build, which it then uses (after CheckProgram's trial build, VTK must still
    // find the lights changed and build again).
    resources.Lights[cell] = layout;
  }
  return layout;
}

bool vtkToonShading::LightsChanged(
  const vtkToonShadingResources& resources, const vtkOpenGLHelper& cell, vtkRenderer* renderer)
{
  const auto built = resources.Lights.find(&cell);
  return built != resources.Lights.end() && built->second != LightLayout(renderer);
}

void vtkToonShading::ReplaceShaderValues(
  std::map<vtkShader::Type, vtkShader*>& shaders, bool lit, bool withPattern, std::uint32_t lights)
{
  if (!this->CheckingProgram)
  {
    ++this->ShaderBuildCount;
  }
  if (this->ShaderFallback >= VTKShadingFallback || !lit)
  {
    return; // VTK's own lighting
  }
  const bool plain = this->ShaderFallback == PlainToonFallback;
  const bool pattern = !plain && this->Internal->PatternEffect(this);
  // The first of two passes draws the tones alone (outside the pattern the whole program
  // draws the tone too: no plain highlight).
  const bool drawnPattern = pattern && withPattern;
  const bool outline = !plain && this->Outline;
  std::string vs = shaders[vtkShader::Vertex]->GetSource();
  vtkShaderProgram::Substitute(vs, "//VTK::Light::Dec", ToonVertexDec);
  vtkShaderProgram::Substitute(vs, "//VTK::Light::Impl", ToonVertexImpl);
  shaders[vtkShader::Vertex]->SetSource(vs);

  std::string fs = shaders[vtkShader::Fragment]->GetSource();
  std::string declarations = ToonFragmentDec;
  vtkShaderProgram::Substitute(declarations, "//TOON::Constants",
    "const int toonLightCount = " + std::to_string(lights >> 16U) +
      ";\nconst int toonLightPositional = " + std::to_string(lights & 0xffffU) +
      ";\nconst bool toonSoftEdges = " + (this->Softness > 0.0 ? "true" : "false") +
      ";\nconst bool toonExplicitTones = " +
      (this->Internal->AnyToneColorSet() ? "true" : "false") + ";\n");
  if (drawnPattern)
  {
    declarations += ToonPatternDec;
  }
  if (outline)
  {
    declarations += ToonOutlineDec;
  }
  // The tones replace VTK's lighting; the highlights follow VTK's textures. The mask only
  // where a highlight is drawn: the tones' pass under a pattern has none (outside the
  // pattern the tone is drawn there too), so its program carries no unread mask code (Mesa
  // drops such code itself: the same frame time, a shorter program).
  const bool drawnHighlight = this->Highlights && (drawnPattern || !pattern);
  std::string tones = ToonDiffuse;
  std::string mask =
    drawnHighlight ? (this->MaskMode == FragmentMask ? ToonMaskFragment : ToonMaskVertex) : "";
  vtkShaderProgram::Substitute(mask, "//TOON::MaskEnd", ToonMaskEnd);
  vtkShaderProgram::Substitute(tones, "//TOON::Mask", mask);
  std::string highlights = ToonHighlightImpl;
  vtkShaderProgram::Substitute(highlights, "//TOON::Highlight",
    drawnHighlight ? (drawnPattern ? ToonPattern : ToonHighlightPlain) : "");
  vtkShaderProgram::Substitute(highlights, "//TOON::Outline", outline ? ToonOutline : "");
  vtkShaderProgram::Substitute(fs, "//VTK::Light::Dec", declarations);
  vtkShaderProgram::Substitute(fs, "//VTK::Light::Impl", tones);
  vtkShaderProgram::Substitute(fs, "//VTK::TCoord::Impl", highlights);
  shaders[vtkShader::Fragment]->SetSource(fs);
}

bool vtkToonShading::CheckProgram(
  vtkRenderer* renderer, const std::function<void(std::map<vtkShader::Type, vtkShader*>&)>& build)
{
  auto* window = vtkOpenGLRenderWindow::SafeDownCast(renderer->GetRenderWindow());
  while (window && this->ShaderFallback != NothingCompiles)
  {
    vtkNew<vtkShader> vertex;
    vtkNew<vtkShader> geometry;
    vtkNew<vtkShader> fragment;
    vertex->SetType(vtkShader::Vertex);
    geometry->SetType(vtkShader::Geometry);
    fragment->SetType(vtkShader::Fragment);
    std::map<vtkShader::Type, vtkShader*> shaders = { { vtkShader::Vertex, vertex },
      { vtkShader::Geometry, geometry }, { vtkShader::Fragment, fragment } };
    this->CheckingProgram = true;
    build(shaders);
    this->CheckingProgram = false;
    // Compiled and cached: VTK's own UpdateShaders finds the same program by its source.
    if (window->GetShaderCache()->ReadyShaderProgram(shaders))
    {
      return true;
    }
    ++this->ShaderFallback;
    switch (this->ShaderFallback)
    {
      case PlainToonFallback:
        vtkErrorMacro("the toon shader program failed to compile (the compiler's message is "
                      "above); going on with toon tones and plain highlights");
        break;
      case VTKShadingFallback:
        vtkErrorMacro("the plain toon shader program failed to compile too; going on with "
                      "VTK's own shading");
        break;
      default:
        vtkErrorMacro("even VTK's own shader program fails to compile (a custom shader "
                      "replacement on the actor?); the toon mapper draws nothing");
        break;
    }
    this->Internal->EffectTime.Modified(); // other mappers sharing it rebuild theirs too
    this->Modified();
  }
  return this->ShaderFallback != NothingCompiles;
}

void vtkToonShading::ResetShaderFallback()
{
  if (this->ShaderFallback != NoFallback)
  {
    this->ShaderFallback = NoFallback;
    this->Internal->EffectTime.Modified();
    this->Modified();
  }
}

void vtkToonShading::StartRender(vtkToonShadingResources& resources, vtkOpenGLRenderWindow* window,
  const std::vector<Piece>& drawn) const
{
  std::vector<Piece> present;
  present.reserve(drawn.size());
  std::copy_if(drawn.begin(), drawn.end(), std::back_inserter(present),
    [](const Piece& piece) { return piece.Data != nullptr; });
  resources.UploadedBytes = 0;
  resources.SpecularThreshold = this->Internal->DefaultSpecularThreshold;
  for (const Piece& piece : present)
  {
    vtkDataArray* threshold = piece.Data->GetFieldData()->GetArray("ToonSpecularThreshold");
    if (threshold && threshold->GetNumberOfTuples() > 0)
    {
      resources.SpecularThreshold = threshold->GetTuple1(0);
      break;
    }
  }
  if (!window)
  {
    return;
  }
  resources.UploadedBytes += resources.Attributes.Update(present);
  if (!this->Internal->PatternEffect(this))
  {
    return;
  }
  // Projector matrices: re-uploaded when a piece changed (a new frame's projectors).
  std::vector<std::pair<vtkPolyData*, vtkMTimeType>> current;
  current.reserve(present.size());
  for (const Piece& piece : present)
  {
    current.emplace_back(piece.Data, piece.Data->GetMTime());
  }
  if (current != resources.Uploaded || !resources.ProjectorTexture->GetHandle())
  {
    int maximum = 0;
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &maximum);
    std::vector<float> texels;
    resources.Offsets.clear();
    int count = 0;
    for (const Piece& drawnPiece : present)
    {
      vtkPolyData* piece = drawnPiece.Data;
      resources.Offsets[piece] = count;
      vtkDataArray* matrices = ProjectorMatrices(piece);
      const int available = matrices ? static_cast<int>(matrices->GetNumberOfTuples()) : 0;
      const int taken = std::min(available, maximum - count);
      if (taken < available)
      {
        vtkWarningMacro(<< count + available << " projectors but the texture holds " << maximum
                        << ": the others get plain highlights");
      }
      vtkDataArray* opacity = PatternOpacity(piece, available);
      const float clip = PatternClip(piece);
      for (int c = 0; c < taken; ++c)
      {
        double m[16];
        matrices->GetTuple(c, m);
        texels.insert(texels.end(), m, m + 16);
        // The fifth texel: the pattern's opacity (fades), 1 without the array, and whether
        // it is clipped to the highlight mask.
        const double alpha = opacity ? std::clamp(opacity->GetTuple1(c), 0.0, 1.0) : 1.0;
        texels.insert(texels.end(), { static_cast<float>(alpha), clip, 0.0F, 0.0F });
      }
      count += taken;
    }
    texels.resize(
      std::size_t{ ProjectorTexels } * 4 * static_cast<std::size_t>(std::max(count, 1)), 0.0F);
    UploadFloatTexture(resources.ProjectorTexture, window, ProjectorTexels,
      static_cast<unsigned int>(std::max(count, 1)), texels);
    resources.UploadedBytes += static_cast<vtkTypeInt64>(texels.size() * sizeof(float));
    resources.ProjectorCount = count;
    resources.Uploaded = std::move(current);
  }
  if (resources.PatternGeneration != this->Internal->PatternGeneration ||
    !resources.PatternTexture->GetHandle())
  {
    vtkImageData* image = this->Internal->PatternImage;
    int dims[3];
    image->GetDimensions(dims);
    UploadPatternTexture(resources.PatternTexture, window, dims, 4, image->GetScalarPointer());
    UploadPatternTexture(
      resources.PatternRimTexture, window, dims, 1, this->Internal->PatternRim.data());
    resources.PatternGeneration = this->Internal->PatternGeneration;
  }
  resources.ProjectorTexture->Activate();
  resources.PatternTexture->Activate();
  resources.PatternRimTexture->Activate();
  resources.Active = true;
}

bool vtkToonShading::UsesPatternPass(
  vtkRenderer* renderer, vtkActor* actor, bool cellTextures, vtkIdType triangles) const
{
  vtkProperty* property = actor->GetProperty();
  vtkInformation* keys = actor->GetPropertyKeys();
  // One pass where two would blend twice (translucency), where a render pass rewrites the
  // shaders, where ids are drawn (picking) or cells are looked up by primitive id (the
  // pass's primitives are not VTK's), and where the surface is not drawn as one.
  return this->SeparatePatternPass && this->ShaderFallback == NoFallback &&
    this->Internal->PatternEffect(this) && !cellTextures && !renderer->GetSelector() &&
    !actor->IsRenderingTranslucentPolygonalGeometry() && property->GetOpacity() >= 1.0 &&
    property->GetRepresentation() == VTK_SURFACE && !property->GetEdgeVisibility() &&
    !property->GetVertexVisibility() && !(keys && keys->Has(vtkOpenGLRenderPass::RenderPasses())) &&
    triangles > 0 && triangles <= vtkToonPatternPass::MaximumTriangles;
}

vtkIdType vtkToonShading::GetPatternPassTriangles(const vtkToonShadingResources& resources)
{
  return resources.PatternPassTriangles;
}

int vtkToonShading::GetPatternPassReads(const vtkToonShadingResources& resources)
{
  return resources.PatternPass.GetReadCount();
}

void vtkToonShading::InvalidatePatternPass(
  vtkToonShadingResources& resources, const std::vector<Piece>& drawn)
{
  std::vector<Piece> pieces = drawn;
  std::sort(pieces.begin(), pieces.end(),
    [](const Piece& a, const Piece& b) { return a.StartVertex < b.StartVertex; });
  vtkStateStorage triangles;
  for (const Piece& piece : pieces)
  {
    vtkCellArray* polygons = piece.Data ? piece.Data->GetPolys() : nullptr;
    triangles.Append(piece.StartVertex, "start");
    triangles.Append(piece.Data ? piece.Data->GetNumberOfPoints() : 0, "points");
    triangles.Append(polygons, "polygons");
    triangles.Append(polygons ? polygons->GetMTime() : 0, "polygons mtime");
    if (polygons && polygons->GetNumberOfCells() > 0 && polygons->IsHomogeneous() != 3)
    {
      vtkPoints* points = piece.Data->GetPoints();
      triangles.Append(points, "coordinates");
      triangles.Append(points ? points->GetMTime() : 0, "coordinates mtime");
    }
  }
  resources.PatternPass.Invalidate(triangles);
}

vtkTypeInt64 vtkToonShading::DrawPatternPass(vtkToonShadingResources& resources,
  vtkRenderer* renderer, bool draw, vtkOpenGLIndexBufferObject* triangles,
  const std::vector<std::pair<vtkIdType, vtkIdType>>& pieces,
  const std::function<vtkShaderProgram*(vtkOpenGLHelper&)>& ready,
  const std::function<bool(std::size_t, vtkShaderProgram*)>& piece)
{
  resources.PatternPassTriangles = 0;
  if (!draw)
  {
    return 0;
  }
  std::vector<std::pair<vtkIdType, vtkIdType>> ranges;
  const vtkTypeInt64 bytes =
    resources.PatternPass.Update(triangles, resources.Attributes, pieces, ranges);
  vtkOpenGLHelper& pass = resources.PatternPass.GetHelper();
  vtkShaderProgram* program = pass.IBO->IndexCount > 0 ? ready(pass) : nullptr;
  if (!program)
  {
    return bytes;
  }
  vtkOpenGLState* state = static_cast<vtkOpenGLRenderer*>(renderer)->GetState();
  vtkOpenGLState::ScopedglDepthFunc depthFunction(state);
  state->vtkglDepthFunc(GL_LEQUAL); // the first pass's depth, drawn again
  pass.IBO->Bind();
  for (std::size_t p = 0; p < pieces.size(); ++p)
  {
    const auto [begin, end] = ranges[p];
    if (end <= begin || !piece(p, program))
    {
      continue;
    }
    const auto [first, next] = pieces[p];
    glDrawRangeElements(GL_TRIANGLES, static_cast<GLuint>(first),
      static_cast<GLuint>(next > first ? next - 1 : first), static_cast<GLsizei>(end - begin),
      GL_UNSIGNED_INT,
      // NOLINTNEXTLINE(performance-no-int-to-ptr): OpenGL takes the byte offset as a pointer
      reinterpret_cast<const GLvoid*>(static_cast<std::uintptr_t>(begin) * sizeof(GLuint)));
    resources.PatternPassTriangles += (end - begin) / 3;
  }
  pass.IBO->Release();
  return bytes;
}

int vtkToonShading::GetProjectorOffset(
  const vtkToonShadingResources& resources, vtkPolyData* piece) const
{
  const auto found = resources.Offsets.find(piece);
  return found != resources.Offsets.end() ? found->second : 0;
}

void vtkToonShading::BindAttributes(vtkToonShadingResources& resources, vtkOpenGLHelper& cell) const
{
  resources.Attributes.Bind(cell.Program, cell.VAO);
}

vtkTypeInt64 vtkToonShading::GetUploadedBytes(const vtkToonShadingResources& resources)
{
  return resources.UploadedBytes;
}

vtkTypeInt64 vtkToonShading::GetHeldBytes(const vtkToonShadingResources& resources)
{
  vtkTypeInt64 bytes = resources.Attributes.GetHeldBytes() + resources.PatternPass.GetHeldBytes();
  for (vtkTextureObject* texture : { resources.ProjectorTexture.Get(),
         resources.PatternTexture.Get(), resources.PatternRimTexture.Get() })
  {
    if (texture->GetHandle() != 0)
    {
      bytes += static_cast<vtkTypeInt64>(texture->GetTuples()) * texture->GetComponents() *
        vtkAbstractArray::GetDataTypeSize(texture->GetVTKDataType());
    }
  }
  return bytes;
}

namespace
{
/// Whether VTK's buffers hold `array` of `attributes`: every array but the toon filters'
/// own, and those too when the mapper colours by them.
bool DrawnByVTK(vtkMapper* mapper, vtkDataSetAttributes* attributes, vtkAbstractArray* array)
{
  static const char* const toonArrays[] = { "ToonLabel", "HighlightProjectorId", "ToonIntensity",
    "HighlightClusterId" };
  const char* name = array->GetName();
  const bool toon = name &&
    std::any_of(std::begin(toonArrays), std::end(toonArrays),
      [name](const char* toonName) { return std::strcmp(name, toonName) == 0; });
  if (!toon)
  {
    return true;
  }
  const char* coloured = mapper->GetArrayName();
  return mapper->GetScalarVisibility() &&
    (array == attributes->GetScalars() || (coloured && std::strcmp(coloured, name) == 0));
}

/// A piece's points and cells (not the piece's own pointer: a composite pipeline makes new
/// blocks around the same points and cells on every execution).
void AppendGeometry(vtkStateStorage& state, vtkPolyData* piece)
{
  state.Append(piece != nullptr, "piece");
  if (!piece)
  {
    return;
  }
  vtkPoints* points = piece->GetPoints();
  state.Append(points, "points");
  state.Append(points ? points->GetMTime() : 0, "points mtime");
  for (vtkCellArray* cells :
    { piece->GetVerts(), piece->GetLines(), piece->GetPolys(), piece->GetStrips() })
  {
    state.Append(cells, "cells");
    state.Append(cells && cells->GetNumberOfCells() ? cells->GetMTime() : 0, "cells mtime");
  }
}

void AppendArrays(vtkStateStorage& state, vtkMapper* mapper, vtkDataSetAttributes* attributes)
{
  int indices[vtkDataSetAttributes::NUM_ATTRIBUTES];
  attributes->GetAttributeIndices(indices);
  for (const int index : indices)
  {
    state.Append(index, "attribute");
  }
  for (int a = 0; a < attributes->GetNumberOfArrays(); ++a)
  {
    vtkAbstractArray* array = attributes->GetAbstractArray(a);
    if (array && DrawnByVTK(mapper, attributes, array))
    {
      state.Append(array, "array");
      state.Append(array->GetMTime(), "array mtime");
    }
  }
}
}

bool vtkToonShading::NeedToRebuildBuffers(bool vtkRebuilds, vtkStateStorage& drawn,
  vtkMapper* mapper, vtkRenderer* renderer, vtkActor* actor,
  const std::vector<vtkPolyData*>& pieces)
{
  if (!vtkRebuilds)
  {
    return false;
  }
  vtkStateStorage state;
  state.Append(mapper->GetMTime(), "mapper mtime");
  state.Append(actor->GetProperty()->GetMTime(), "property mtime");
  state.Append(actor->GetTexture() ? actor->GetTexture()->GetMTime() : 0, "texture mtime");
  state.Append(renderer->GetSelector() != nullptr, "picking");
  for (vtkPolyData* piece : pieces)
  {
    // Not the piece's own pointer: a composite pipeline makes new blocks around the same
    // arrays on every execution.
    AppendGeometry(state, piece);
    if (!piece)
    {
      continue;
    }
    AppendArrays(state, mapper, piece->GetPointData());
    AppendArrays(state, mapper, piece->GetCellData());
    if (mapper->GetScalarMode() == VTK_SCALAR_MODE_USE_FIELD_DATA)
    {
      state.Append(piece->GetFieldData()->GetMTime(), "field data mtime");
    }
  }
  if (!(state != drawn))
  {
    return false;
  }
  drawn = state;
  return true;
}

bool vtkToonShading::SameGeometry(
  vtkStateStorage& held, const std::vector<vtkPolyData*>& pieces, vtkMTimeType other)
{
  vtkStateStorage state;
  state.Append(other, "other");
  for (vtkPolyData* piece : pieces)
  {
    AppendGeometry(state, piece);
  }
  if (!(state != held))
  {
    return true;
  }
  held = state;
  return false;
}

vtkTypeInt64 vtkToonShading::VertexBufferBytes(
  vtkOpenGLVertexBufferObjectGroup* buffers, const vtkTimeStamp& since)
{
  vtkTypeInt64 bytes = 0;
  for (const char* name : { "vertexMC", "normalMC", "tcoord", "scalarColor" })
  {
    vtkOpenGLVertexBufferObject* buffer = buffers->GetVBO(name);
    if (buffer && buffer->GetUploadTime() > since)
    {
      bytes += vtkTypeInt64{ buffer->GetNumberOfTuples() } * buffer->GetStride();
    }
  }
  return bytes;
}

vtkTypeInt64 vtkToonShading::IndexBufferBytes(const vtkOpenGLHelper* primitives, int count)
{
  vtkTypeInt64 bytes = 0;
  for (int i = 0; i < count; ++i)
  {
    bytes += static_cast<vtkTypeInt64>(primitives[i].IBO->IndexCount * sizeof(unsigned int));
  }
  return bytes;
}

void vtkToonShading::FinishRender(vtkToonShadingResources& resources) const
{
  if (resources.Active)
  {
    resources.ProjectorTexture->Deactivate();
    resources.PatternTexture->Deactivate();
    resources.PatternRimTexture->Deactivate();
    resources.Active = false;
  }
}

void vtkToonShading::SetUniforms(const vtkToonShadingResources& resources,
  vtkShaderProgram* program, vtkRenderer* ren, vtkActor* actor) const
{
  if (!program->IsUniformUsed("toonToneCount"))
  {
    return; // lines or points drawn without lighting
  }
  Internals& internal = *this->Internal;

  // The renderer's lights in view coordinates, as vtkHighlightClusterFilter sees them in
  // world ones.
  vtkCamera* camera = ren->GetActiveCamera();
  vtkMatrix4x4* view = camera->GetViewTransformMatrix();
  std::vector<vtkHighlightClusterFilter::SceneLight> scene;
  std::string error;
  if (!vtkHighlightClusterFilter::GetSceneLights(ren, camera, scene, error) &&
    error != internal.LastLightError)
  {
    vtkErrorMacro(<< error); // once, not on every frame
  }
  internal.LastLightError = error;
  constexpr int maximumLights = vtkHighlightClusterFilter::MaximumLights;
  float lights[3 * maximumLights] = {};
  float tint[3] = { 1.0F, 1.0F, 1.0F };
  double brightest = -1.0;
  float intensities[maximumLights] = {};
  const int count = std::max(1, static_cast<int>(scene.size()));
  for (int l = 0; l < static_cast<int>(scene.size()); ++l)
  {
    const vtkHighlightClusterFilter::SceneLight& light = scene[l];
    // World to view coordinates: a position as a point, a direction as a vector.
    const double homogeneous[4] = { light.Vector[0], light.Vector[1], light.Vector[2],
      light.Positional ? 1.0 : 0.0 };
    double transformed[4];
    view->MultiplyPoint(homogeneous, transformed);
    for (int k = 0; k < 3; ++k)
    {
      lights[3 * l + k] = static_cast<float>(transformed[k]);
    }
    intensities[l] = static_cast<float>(light.Intensity);
    if (light.Intensity > brightest)
    {
      brightest = light.Intensity;
      std::copy(light.Color, light.Color + 3, tint);
    }
  }
  program->SetUniform3fv("toonLightVC", count, lights);
  program->SetUniform3f("toonLightTint", tint);
  program->SetUniform1fv("toonIl", count, intensities);
  program->SetUniformi("toonViewParallel", camera->GetParallelProjection());

  // Tones: VTK's colour at the tone's level, or an explicit colour.
  float tones[3 * MaximumTones] = {};
  float levels[MaximumTones] = {};
  int set[MaximumTones] = {};
  for (int t = 0; t < this->NumberOfTones; ++t)
  {
    levels[t] = static_cast<float>(
      this->NumberOfTones > 1 ? 0.35 + 0.65 * t / (this->NumberOfTones - 1.0) : 1.0);
    set[t] = internal.ToneColorSet[t] ? 1 : 0;
    for (int k = 0; k < 3; ++k)
    {
      tones[3 * t + k] = static_cast<float>(internal.ToneColors[t][k]);
    }
  }
  program->SetUniform3fv("toonTones", this->NumberOfTones, tones);
  program->SetUniform1fv("toonToneLevels", this->NumberOfTones, levels);
  program->SetUniform1iv("toonToneSet", this->NumberOfTones, set);
  program->SetUniformi("toonToneCount", this->NumberOfTones);
  const double* color =
    this->AutomaticHighlightColor ? actor->GetProperty()->GetSpecularColor() : this->HighlightColor;
  const float highlight[3] = { static_cast<float>(color[0]), static_cast<float>(color[1]),
    static_cast<float>(color[2]) };
  program->SetUniform3f("toonHighlightColor", highlight);
  program->SetUniformi("toonHighlightAutomatic", this->AutomaticHighlightColor ? 1 : 0);
  program->SetUniformf("toonSpecularThreshold", static_cast<float>(resources.SpecularThreshold));
  program->SetUniformf("toonSoftness", static_cast<float>(this->Softness));
  if (program->IsUniformUsed("toonProjectors"))
  {
    program->SetUniformi("toonProjectors", resources.ProjectorTexture->GetTextureUnit());
    program->SetUniformi("toonPattern", resources.PatternTexture->GetTextureUnit());
    program->SetUniformi("toonPatternRim", resources.PatternRimTexture->GetTextureUnit());
    program->SetUniformi("toonProjectorCount", resources.ProjectorCount);
    program->SetUniformi("toonProjectorOffset", 0);
    // The pattern keeps its aspect ratio: its longer side spans the square frustum.
    int dims[3] = { 1, 1, 1 };
    if (this->Internal->PatternImage)
    {
      this->Internal->PatternImage->GetDimensions(dims);
    }
    const float width = static_cast<float>(std::max(dims[0], 1));
    const float height = static_cast<float>(std::max(dims[1], 1));
    const float aspect[2] = { std::max(height / width, 1.0F), std::max(width / height, 1.0F) };
    program->SetUniform2f("toonPatternAspect", aspect);
  }
  if (program->IsUniformUsed("toonOutlineWidth"))
  {
    program->SetUniformf("toonOutlineWidth", static_cast<float>(this->OutlineWidth));
    const float outline[3] = { static_cast<float>(this->OutlineColor[0]),
      static_cast<float>(this->OutlineColor[1]), static_cast<float>(this->OutlineColor[2]) };
    program->SetUniform3f("toonOutlineColor", outline);
  }
}

void vtkToonShading::ReleaseGraphicsResources(
  vtkToonShadingResources& resources, vtkWindow* window) const
{
  resources.ProjectorTexture->ReleaseGraphicsResources(window);
  resources.PatternTexture->ReleaseGraphicsResources(window);
  resources.PatternRimTexture->ReleaseGraphicsResources(window);
  resources.Attributes.ReleaseGraphicsResources(window);
  resources.PatternPass.ReleaseGraphicsResources(window);
  resources.PatternGeneration = 0;
  resources.Uploaded.clear();
}

void vtkToonShading::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfTones: " << this->NumberOfTones << "\n";
  os << indent << "ShaderFallback: " << this->ShaderFallback << "\n";
  os << indent << "HighlightColor: " << this->HighlightColor[0] << " " << this->HighlightColor[1]
     << " " << this->HighlightColor[2] << "\n";
  os << indent << "Highlights: " << (this->Highlights ? "On" : "Off") << "\n";
  os << indent << "MaskMode: " << (this->MaskMode == FragmentMask ? "Fragment" : "Vertex") << "\n";
  os << indent << "Softness: " << this->Softness << "\n";
  os << indent << "SeparatePatternPass: " << (this->SeparatePatternPass ? "On" : "Off") << "\n";
  os << indent << "Outline: " << (this->Outline ? "On" : "Off") << " width " << this->OutlineWidth
     << "\n";
  os << indent << "Pattern: " << this->Pattern << (this->GetPatternLoaded() ? "" : " (not loaded)")
     << "\n";
  os << indent << "AutomaticHighlightColor: " << (this->AutomaticHighlightColor ? "On" : "Off")
     << "\n";
  os << indent << "ShaderBuildCount: " << this->ShaderBuildCount << "\n";
}
