// SPDX-License-Identifier: BSD-3-Clause
#include "vtkToonPolyDataMapper.h"

#include "vtkHighlightClusterFilter.h"

#include "ToonDiffuse.h"
#include "ToonFragmentDec.h"
#include "ToonHighlightPlain.h"
#include "ToonMaskFragment.h"
#include "ToonMaskVertex.h"
#include "ToonOutline.h"
#include "ToonOutlineDec.h"
#include "ToonPattern.h"
#include "ToonPatternDec.h"
#include "ToonVertexDec.h"
#include "ToonVertexImpl.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkDataArray.h"
#include "vtkDataObject.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkLight.h"
#include "vtkMath.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLError.h"
#include "vtkOpenGLHelper.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLVertexBufferObject.h"
#include "vtkPNGReader.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"
#include "vtkShaderProgram.h"
#include "vtkSmartPointer.h"
#include "vtkTextureObject.h"
#include "vtkUnsignedCharArray.h"
#include "vtk_glew.h"
#include "vtksys/SystemTools.hxx"

#include <algorithm>
#include <array>
#include <cstdlib>
#include <vector>

#ifndef TOONHIGHLIGHTS_TEXTURE_DIR
#define TOONHIGHLIGHTS_TEXTURE_DIR ""
#endif

vtkStandardNewMacro(vtkToonPolyDataMapper);

namespace
{
constexpr int MaximumTones = 16;
constexpr std::size_t MaximumLights = 8; // the arrays in ToonFragmentDec.glsl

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
}

struct vtkToonPolyDataMapper::Internals
{
  std::array<std::array<double, 3>, MaximumTones> ToneColors{};
  std::array<bool, MaximumTones> ToneColorSet{};
  std::vector<vtkSmartPointer<vtkLight>> Lights;
  vtkNew<vtkTextureObject> ProjectorTexture;
  vtkNew<vtkTextureObject> PatternTexture;
  vtkSmartPointer<vtkImageData> PatternImage;
  vtkPolyData* UploadedInput = nullptr;
  vtkMTimeType UploadedTime = 0;
  bool PatternUploaded = false;
  int ProjectorCount = 0;
  bool TexturesActive = false;

  /// The effects compiled into the shader; a change rebuilds it.
  bool PatternEffect(const vtkToonPolyDataMapper* self) const
  {
    return self->Highlights && this->PatternImage != nullptr;
  }
};

vtkToonPolyDataMapper::vtkToonPolyDataMapper()
  : Internal(new Internals)
{
  // The pattern projection needs the model coordinates as given (see ToonPattern.glsl).
  this->SetVBOShiftScaleMethod(vtkOpenGLVertexBufferObject::DISABLE_SHIFT_SCALE);
  this->MapDataArrayToVertexAttribute(
    "toonLabel", "ToonLabel", vtkDataObject::FIELD_ASSOCIATION_POINTS, -1);
  this->MapDataArrayToVertexAttribute(
    "toonProjector", "HighlightProjectorId", vtkDataObject::FIELD_ASSOCIATION_POINTS, -1);
}

vtkToonPolyDataMapper::~vtkToonPolyDataMapper() = default;

std::string vtkToonPolyDataMapper::GetBuiltInPatternDirectory()
{
  const char* overridden = std::getenv("TOONHIGHLIGHTS_TEXTURE_DIR");
  return overridden && *overridden ? overridden : TOONHIGHLIGHTS_TEXTURE_DIR;
}

void vtkToonPolyDataMapper::SetNumberOfTones(int tones)
{
  tones = std::max(1, std::min(MaximumTones, tones));
  this->NumberOfTones = tones; // a uniform: no shader rebuild
}

void vtkToonPolyDataMapper::SetToneColor(int index, double r, double g, double b)
{
  if (index < 0 || index >= MaximumTones)
  {
    vtkErrorMacro("SetToneColor: index " << index << " outside 0.." << MaximumTones - 1);
    return;
  }
  this->Internal->ToneColors[index] = { r, g, b };
  this->Internal->ToneColorSet[index] = true;
}

void vtkToonPolyDataMapper::ClearToneColors()
{
  this->Internal->ToneColorSet.fill(false);
}

void vtkToonPolyDataMapper::SetHighlightColor(double r, double g, double b)
{
  this->HighlightColor[0] = r;
  this->HighlightColor[1] = g;
  this->HighlightColor[2] = b;
}

void vtkToonPolyDataMapper::SetOutlineColor(double r, double g, double b)
{
  this->OutlineColor[0] = r;
  this->OutlineColor[1] = g;
  this->OutlineColor[2] = b;
}

void vtkToonPolyDataMapper::SetHighlights(bool enabled)
{
  if (enabled != this->Highlights)
  {
    this->Highlights = enabled;
    this->Modified(); // an effect: rebuild
  }
}

void vtkToonPolyDataMapper::SetMaskMode(int mode)
{
  if (mode != VertexMask && mode != FragmentMask)
  {
    vtkErrorMacro("MaskMode must be VertexMask (0) or FragmentMask (1), got " << mode);
    return;
  }
  if (mode != this->MaskMode)
  {
    this->MaskMode = mode;
    this->Modified();
  }
}

void vtkToonPolyDataMapper::SetOutline(bool enabled)
{
  if (enabled != this->Outline)
  {
    this->Outline = enabled;
    this->Modified();
  }
}

void vtkToonPolyDataMapper::SetMaterial(double ka, double kd, double ks, double power)
{
  this->Ambient = ka;
  this->Diffuse = kd;
  this->Specular = ks;
  this->SpecularPower = power;
}

void vtkToonPolyDataMapper::SetIntensities(double ambient, double light)
{
  this->AmbientIntensity = ambient;
  this->LightIntensity = light;
}

void vtkToonPolyDataMapper::SetLight(vtkLight* light)
{
  this->Internal->Lights.clear();
  this->AddLight(light);
}

void vtkToonPolyDataMapper::AddLight(vtkLight* light)
{
  if (!light)
  {
    return;
  }
  if (this->Internal->Lights.size() >= MaximumLights)
  {
    vtkErrorMacro("AddLight: at most " << MaximumLights << " lights");
    return;
  }
  this->Internal->Lights.emplace_back(light);
}

void vtkToonPolyDataMapper::RemoveAllLights()
{
  this->Internal->Lights.clear();
}

int vtkToonPolyDataMapper::GetNumberOfLights() const
{
  return static_cast<int>(this->Internal->Lights.size());
}

vtkLight* vtkToonPolyDataMapper::GetLight(int index) const
{
  return index >= 0 && index < this->GetNumberOfLights() ? this->Internal->Lights[index].Get()
                                                         : nullptr;
}

bool vtkToonPolyDataMapper::GetPatternLoaded() const
{
  return this->Internal->PatternImage != nullptr;
}

void vtkToonPolyDataMapper::SetPattern(const std::string& nameOrFile)
{
  const bool hadPattern = this->Internal->PatternImage != nullptr;
  this->Pattern = nameOrFile;
  this->Internal->PatternImage = nullptr;
  this->Internal->PatternUploaded = false;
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
      }
    }
  }
  if (hadPattern != (this->Internal->PatternImage != nullptr))
  {
    this->Modified(); // the pattern effect appeared or went away: rebuild
  }
}

void vtkToonPolyDataMapper::ReplaceShaderValues(
  std::map<vtkShader::Type, vtkShader*> shaders, vtkRenderer* ren, vtkActor* actor)
{
  ++this->ShaderBuildCount;
  const bool pattern = this->Internal->PatternEffect(this);
  std::string vs = shaders[vtkShader::Vertex]->GetSource();
  vtkShaderProgram::Substitute(vs, "//VTK::Light::Dec", ToonVertexDec);
  vtkShaderProgram::Substitute(vs, "//VTK::Light::Impl", ToonVertexImpl);
  shaders[vtkShader::Vertex]->SetSource(vs);

  std::string fs = shaders[vtkShader::Fragment]->GetSource();
  std::string declarations = ToonFragmentDec;
  if (pattern)
  {
    declarations += ToonPatternDec;
  }
  if (this->Outline)
  {
    declarations += ToonOutlineDec;
  }
  std::string implementation = ToonDiffuse;
  vtkShaderProgram::Substitute(implementation, "//TOON::Mask",
    this->Highlights ? (this->MaskMode == FragmentMask ? ToonMaskFragment : ToonMaskVertex) : "");
  vtkShaderProgram::Substitute(implementation, "//TOON::Highlight",
    this->Highlights ? (pattern ? ToonPattern : ToonHighlightPlain) : "");
  vtkShaderProgram::Substitute(implementation, "//TOON::Outline", this->Outline ? ToonOutline : "");
  vtkShaderProgram::Substitute(fs, "//VTK::Light::Dec", declarations);
  vtkShaderProgram::Substitute(fs, "//VTK::Light::Impl", implementation);
  shaders[vtkShader::Fragment]->SetSource(fs);

  this->Superclass::ReplaceShaderValues(shaders, ren, actor);
}

void vtkToonPolyDataMapper::RenderPieceStart(vtkRenderer* ren, vtkActor* actor)
{
  this->Superclass::RenderPieceStart(ren, actor);
  auto* window = vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow());
  Internals& internal = *this->Internal;
  if (!internal.PatternEffect(this) || !window)
  {
    return;
  }
  // Projector matrices: re-uploaded when the input changed (a new frame's projectors).
  vtkPolyData* input = this->CurrentInput;
  if (input != internal.UploadedInput || input->GetMTime() != internal.UploadedTime ||
    !internal.ProjectorTexture->GetHandle())
  {
    vtkDataArray* matrices = input->GetFieldData()->GetArray("HighlightProjectorMatrix");
    int count = matrices && matrices->GetNumberOfComponents() == 16
      ? static_cast<int>(matrices->GetNumberOfTuples())
      : 0;
    int maximum = 0;
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &maximum);
    if (count > maximum)
    {
      vtkWarningMacro(<< count << " projectors but the texture holds " << maximum
                      << ": the others get plain highlights");
      count = maximum;
    }
    std::vector<float> texels(16 * static_cast<std::size_t>(std::max(count, 1)), 0.0F);
    for (int c = 0; c < count; ++c)
    {
      double m[16];
      matrices->GetTuple(c, m);
      std::copy(m, m + 16, texels.begin() + 16 * static_cast<std::ptrdiff_t>(c));
    }
    UploadFloatTexture(
      internal.ProjectorTexture, window, 4, static_cast<unsigned int>(std::max(count, 1)), texels);
    internal.ProjectorCount = count;
    internal.UploadedInput = input;
    internal.UploadedTime = input->GetMTime();
  }
  if (!internal.PatternUploaded || !internal.PatternTexture->GetHandle())
  {
    vtkImageData* image = internal.PatternImage;
    int dims[3];
    image->GetDimensions(dims);
    internal.PatternTexture->SetContext(window);
    internal.PatternTexture->SetMinificationFilter(vtkTextureObject::Linear);
    internal.PatternTexture->SetMagnificationFilter(vtkTextureObject::Linear);
    internal.PatternTexture->SetWrapS(vtkTextureObject::ClampToEdge);
    internal.PatternTexture->SetWrapT(vtkTextureObject::ClampToEdge);
    internal.PatternTexture->Create2DFromRaw(static_cast<unsigned int>(dims[0]),
      static_cast<unsigned int>(dims[1]), 4, VTK_UNSIGNED_CHAR, image->GetScalarPointer());
    internal.PatternUploaded = true;
  }
  internal.ProjectorTexture->Activate();
  internal.PatternTexture->Activate();
  internal.TexturesActive = true;
}

void vtkToonPolyDataMapper::RenderPieceFinish(vtkRenderer* ren, vtkActor* actor)
{
  if (this->Internal->TexturesActive)
  {
    this->Internal->ProjectorTexture->Deactivate();
    this->Internal->PatternTexture->Deactivate();
    this->Internal->TexturesActive = false;
  }
  this->Superclass::RenderPieceFinish(ren, actor);
}

void vtkToonPolyDataMapper::SetMapperShaderParameters(
  vtkOpenGLHelper& cellBO, vtkRenderer* ren, vtkActor* actor)
{
  this->Superclass::SetMapperShaderParameters(cellBO, ren, actor);
  vtkShaderProgram* program = cellBO.Program;
  if (!program->IsUniformUsed("toonToneCount"))
  {
    return; // lines or points drawn without lighting
  }
  Internals& internal = *this->Internal;

  // The lights in view coordinates, as vtkHighlightClusterFilter sees them in world ones.
  vtkCamera* camera = ren->GetActiveCamera();
  vtkMatrix4x4* view = camera->GetViewTransformMatrix();
  float lights[3 * MaximumLights] = {};
  int positional[MaximumLights] = {};
  float intensities[MaximumLights] = {};
  const std::size_t count = std::max<std::size_t>(1, internal.Lights.size());
  for (std::size_t l = 0; l < count; ++l)
  {
    vtkLight* source = l < internal.Lights.size() ? internal.Lights[l].Get() : nullptr;
    double world[3] = { 0.0, 0.0, 1.0 };
    bool isPositional = false;
    double scale = 1.0;
    if (!vtkHighlightClusterFilter::GetLightVector(source, camera, world, isPositional, scale))
    {
      scale = 0.0; // a directional light without a direction lights nothing (the filter errs)
    }
    // World to view coordinates: a position as a point, a direction as a vector.
    const double homogeneous[4] = { world[0], world[1], world[2], isPositional ? 1.0 : 0.0 };
    double transformed[4];
    view->MultiplyPoint(homogeneous, transformed);
    double vector[3] = { transformed[0], transformed[1], transformed[2] };
    positional[l] = isPositional ? 1 : 0;
    for (int k = 0; k < 3; ++k)
    {
      lights[3 * l + k] = static_cast<float>(vector[k]);
    }
    intensities[l] = static_cast<float>(this->LightIntensity * scale);
  }
  program->SetUniform3fv("toonLightVC", static_cast<int>(count), lights);
  program->SetUniform1iv("toonLightPositional", static_cast<int>(count), positional);
  program->SetUniform1fv("toonIl", static_cast<int>(count), intensities);
  program->SetUniformi("toonLightCount", static_cast<int>(count));
  program->SetUniformi("toonViewParallel", camera->GetParallelProjection());

  // Tones: explicit colours, or the actor's diffuse colour from 35% to 100%.
  const double* base = actor->GetProperty()->GetDiffuseColor();
  float tones[3 * MaximumTones];
  for (int t = 0; t < this->NumberOfTones; ++t)
  {
    const double level =
      this->NumberOfTones > 1 ? 0.35 + 0.65 * t / (this->NumberOfTones - 1.0) : 1.0;
    for (int k = 0; k < 3; ++k)
    {
      tones[3 * t + k] =
        static_cast<float>(internal.ToneColorSet[t] ? internal.ToneColors[t][k] : base[k] * level);
    }
  }
  program->SetUniform3fv("toonTones", this->NumberOfTones, tones);
  program->SetUniformi("toonToneCount", this->NumberOfTones);
  const float highlight[3] = { static_cast<float>(this->HighlightColor[0]),
    static_cast<float>(this->HighlightColor[1]), static_cast<float>(this->HighlightColor[2]) };
  program->SetUniform3f("toonHighlightColor", highlight);
  program->SetUniformf("toonKa", static_cast<float>(this->Ambient));
  program->SetUniformf("toonKd", static_cast<float>(this->Diffuse));
  program->SetUniformf("toonKs", static_cast<float>(this->Specular));
  program->SetUniformf("toonPower", static_cast<float>(this->SpecularPower));
  program->SetUniformf("toonIa", static_cast<float>(this->AmbientIntensity));
  program->SetUniformf("toonSpecularThreshold", static_cast<float>(this->SpecularThreshold));
  if (program->IsUniformUsed("toonProjectors"))
  {
    program->SetUniformi("toonProjectors", internal.ProjectorTexture->GetTextureUnit());
    program->SetUniformi("toonPattern", internal.PatternTexture->GetTextureUnit());
    program->SetUniformi("toonProjectorCount", internal.ProjectorCount);
  }
  if (program->IsUniformUsed("toonOutlineWidth"))
  {
    program->SetUniformf("toonOutlineWidth", static_cast<float>(this->OutlineWidth));
    const float outline[3] = { static_cast<float>(this->OutlineColor[0]),
      static_cast<float>(this->OutlineColor[1]), static_cast<float>(this->OutlineColor[2]) };
    program->SetUniform3f("toonOutlineColor", outline);
  }
}

void vtkToonPolyDataMapper::ReleaseGraphicsResources(vtkWindow* window)
{
  this->Internal->ProjectorTexture->ReleaseGraphicsResources(window);
  this->Internal->PatternTexture->ReleaseGraphicsResources(window);
  this->Internal->PatternUploaded = false;
  this->Internal->UploadedInput = nullptr;
  this->Superclass::ReleaseGraphicsResources(window);
}

void vtkToonPolyDataMapper::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfTones: " << this->NumberOfTones << "\n";
  os << indent << "HighlightColor: " << this->HighlightColor[0] << " " << this->HighlightColor[1]
     << " " << this->HighlightColor[2] << "\n";
  os << indent << "Highlights: " << (this->Highlights ? "On" : "Off") << "\n";
  os << indent << "MaskMode: " << (this->MaskMode == FragmentMask ? "Fragment" : "Vertex") << "\n";
  os << indent << "Outline: " << (this->Outline ? "On" : "Off") << " width " << this->OutlineWidth
     << "\n";
  os << indent << "Pattern: " << this->Pattern << (this->GetPatternLoaded() ? "" : " (not loaded)")
     << "\n";
  os << indent << "Material: " << this->Ambient << " " << this->Diffuse << " " << this->Specular
     << " " << this->SpecularPower << "\n";
  os << indent << "SpecularThreshold: " << this->SpecularThreshold << "\n";
  os << indent << "Lights: " << this->Internal->Lights.size() << "\n";
  os << indent << "ShaderBuildCount: " << this->ShaderBuildCount << "\n";
}
