// SPDX-License-Identifier: BSD-3-Clause
// Regression images of vtkToonPolyDataMapper (baselines in Testing/Baseline/, compared pixel
// by pixel), and quantitative checks that fail when the effect is wrong.
#include "FilterTestUtilities.h"
#include "ToonScene.h"
#include "vtkHighlightClusterFilter.h"
#include "vtkHighlightProjectorFilter.h"
#include "vtkShaderProperty.h"
#include "vtkToonPolyDataMapper.h"
#include "vtkToonShading.h"

#include "vtkActor.h"
#include "vtkAppendPolyData.h"
#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkCellLocator.h"
#include "vtkCommand.h"
#include "vtkCoordinate.h"
#include "vtkDataArray.h"
#include "vtkElevationFilter.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIdList.h"
#include "vtkImageData.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkLookupTable.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOutputWindow.h"
#include "vtkPNGReader.h"
#include "vtkPNGWriter.h"
#include "vtkPlaneSource.h"
#include "vtkPointData.h"
#include "vtkPointDataToCellData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkPolyDataNormals.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkStringOutputWindow.h"
#include "vtkTexture.h"
#include "vtkTextureMapToSphere.h"
#include "vtkUnsignedCharArray.h"
#include "vtkWindowToImageFilter.h"
#include "vtk_glew.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <set>
#include <vector>

namespace
{
constexpr int Width = 320;
constexpr int Height = 320;
const double Background[3] = { 0.16, 0.18, 0.25 };

struct SceneOptions
{
  std::string Mesh; // empty: the sphere
  std::string Pattern = "star";
  int UpMode = vtkHighlightProjectorFilter::OBB;
  int MaskMode = vtkToonPolyDataMapper::VertexMask;
  bool Highlights = true;
  double Azimuth = 0.0;
  double Elevation = 0.0;
  double SpecularThreshold = 0.9;
  double SpecularPower = 30.0;
  double PatternScale = 1.0;
  bool SecondLight = false; // a second directional light from the lower right
};

/// The whole pipeline of the method in one window.
struct Scene
{
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkRenderWindow> Window;
  vtkNew<vtkHighlightClusterFilter> Clusters;
  vtkNew<vtkHighlightProjectorFilter> Projectors;
  vtkNew<vtkToonPolyDataMapper> Mapper;
  vtkNew<vtkActor> Actor;
  vtkSmartPointer<vtkLight> Light;
  vtkNew<toontest::EventCounter> Errors;

  explicit Scene(const SceneOptions& options, vtkPolyData* mesh = nullptr)
  {
    vtkSmartPointer<vtkPolyData> input = mesh;
    if (!input)
    {
      std::string error;
      input = options.Mesh.empty()
        ? toonscene::MakeSphere(5)
        : toonscene::ReadMesh(
            std::string(TOONHIGHLIGHTS_MESH_DIR) + "/" + options.Mesh + ".off", &error);
      EXPECT_TRUE(input) << error;
    }
    this->Window->SetSize(Width, Height);
    this->Window->SetMultiSamples(0);
    this->Window->SetOffScreenRendering(1);
    this->Window->AddRenderer(this->Renderer);
    this->Renderer->SetBackground(Background[0], Background[1], Background[2]);
    vtkSmartPointer<vtkCamera> camera =
      toonscene::MakeCamera(input, options.Azimuth, options.Elevation, 1.0);
    this->Renderer->SetActiveCamera(camera);
    this->Light = toonscene::MakeKeyLight();
    this->Renderer->AddLight(this->Light);

    // The look comes from VTK: the filter and the mapper read the renderer's lights and the
    // actor's property.
    this->Clusters->SetInputData(input);
    this->Clusters->SetRenderer(this->Renderer);
    this->Clusters->SetProp3D(this->Actor);
    this->Clusters->SetSpecularThreshold(options.SpecularThreshold);
    vtkProperty* property = this->Actor->GetProperty();
    property->SetAmbientColor(0.95, 0.45, 0.2); // the specular colour stays white
    property->SetDiffuseColor(0.95, 0.45, 0.2);
    property->SetAmbient(0.1);
    property->SetDiffuse(0.7);
    property->SetSpecular(0.5);
    property->SetSpecularPower(options.SpecularPower);
    if (options.SecondLight)
    {
      // A directional camera light from the lower right: (1.2, -0.8, 1) in the camera's frame.
      vtkNew<vtkLight> second;
      second->SetLightTypeToCameraLight();
      second->SetFocalPoint(0.0, 0.0, 0.0);
      second->SetPosition(1.2, -0.8, 1.0);
      this->Renderer->AddLight(second);
    }
    this->Projectors->SetInputConnection(this->Clusters->GetOutputPort());
    this->Projectors->SetUpVectorMode(options.UpMode);
    this->Projectors->SetPatternScale(options.PatternScale);
    this->Mapper->SetInputConnection(this->Projectors->GetOutputPort());
    this->Mapper->AddObserver(vtkCommand::ErrorEvent, this->Errors);
    this->Mapper->GetShading()->AddObserver(vtkCommand::ErrorEvent, this->Errors);
    this->Mapper->SetPattern(options.Pattern);

    this->Mapper->SetMaskMode(options.MaskMode);
    this->Mapper->SetHighlights(options.Highlights);
    this->Actor->SetMapper(this->Mapper);
    this->Renderer->AddActor(this->Actor);
    this->Renderer->ResetCameraClippingRange();
  }

  /// Renders and returns the RGB pixels; fails the test on an OpenGL error.
  vtkSmartPointer<vtkImageData> Render()
  {
    this->Window->Render();
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
    return toontest::WindowPixels(this->Window);
  }

  /// Compares the window with Testing/Baseline/<name>.png (or writes it when
  /// TOONHIGHLIGHTS_WRITE_BASELINES is set, for a person to look at before committing).
  void CompareWithBaseline(const std::string& name)
  {
    const std::string baseline = std::string(TOONHIGHLIGHTS_BASELINE_DIR) + "/" + name + ".png";
    if (std::getenv("TOONHIGHLIGHTS_WRITE_BASELINES"))
    {
      vtkNew<vtkWindowToImageFilter> grab;
      grab->SetInput(this->Window);
      vtkNew<vtkPNGWriter> writer;
      writer->SetInputConnection(grab->GetOutputPort());
      writer->SetFileName(baseline.c_str());
      writer->Write();
      return;
    }
    // VTK 9.2's vtkTesting::RegressionTest (vtkImageDifference) ignores colour differences
    // below a threshold of 105: it passes a red picture against a blue one. The comparison
    // here is per pixel: at most 0.3% of the pixels may differ by more than 32 in a channel
    // (rasterization differences between Mesa versions).
    vtkSmartPointer<vtkImageData> actual = this->Render();
    vtkNew<vtkPNGReader> reader;
    reader->SetFileName(baseline.c_str());
    reader->Update();
    vtkImageData* expected = reader->GetOutput();
    const int differing = toontest::DifferingPixels(expected, actual, 32);
    ASSERT_GE(differing, 0) << baseline << ": not an RGB picture of " << Width << "x" << Height;
    const int allowed = Width * Height * 3 / 1000;
    if (differing > allowed)
    {
      const std::string file = std::string(TOONHIGHLIGHTS_TEST_OUTPUT_DIR) + "/" + name + ".png";
      vtkNew<vtkPNGWriter> writer;
      writer->SetInputData(actual);
      writer->SetFileName(file.c_str());
      writer->Write();
    }
    EXPECT_LE(differing, allowed) << name << ": " << differing << " pixels differ from " << baseline
                                  << " (the picture is in " << TOONHIGHLIGHTS_TEST_OUTPUT_DIR
                                  << ")";
  }
};

std::array<int, 3> Pixel(vtkImageData* image, int x, int y)
{
  const auto* p = static_cast<unsigned char*>(image->GetScalarPointer(x, y, 0));
  return { p[0], p[1], p[2] };
}

bool IsBackground(const std::array<int, 3>& c)
{
  for (int k = 0; k < 3; ++k)
  {
    if (std::abs(c[k] - static_cast<int>(std::lround(Background[k] * 255.0))) > 1)
    {
      return false;
    }
  }
  return true;
}

/// A pixel of the highlight colour (white) or of a pattern blended almost to it.
bool IsHighlight(const std::array<int, 3>& c)
{
  return c[0] > 235 && c[1] > 235 && c[2] > 235;
}

/// A projector's square at P_m, read from the projector filter's field data.
struct ProjectorSquare
{
  ProjectorSquare(vtkFieldData* fd, vtkIdType c)
    : Extent(fd->GetArray("HighlightProjectorExtent")->GetTuple1(c))
  {
    fd->GetArray("HighlightProjectorCenter")->GetTuple(c, this->Center);
    fd->GetArray("HighlightProjectorUp")->GetTuple(c, this->Up);
    fd->GetArray("HighlightProjectorRight")->GetTuple(c, this->Right);
  }
  /// The world point `s` half-sizes along the right axis and `t` along the up axis.
  std::array<double, 3> At(double s, double t) const
  {
    std::array<double, 3> point{};
    for (std::size_t i = 0; i < 3; ++i)
    {
      point[i] = this->Center[i] + this->Extent * (s * this->Right[i] + t * this->Up[i]);
    }
    return point;
  }
  double Center[3];
  double Up[3];
  double Right[3];
  double Extent;
};

/// The cluster with the most vertices (the first of them).
vtkIdType LargestCluster(vtkFieldData* fd)
{
  vtkDataArray* counts = fd->GetArray("HighlightVertexCount");
  vtkIdType largest = 0;
  for (vtkIdType c = 1; c < counts->GetNumberOfTuples(); ++c)
  {
    largest = counts->GetTuple1(c) > counts->GetTuple1(largest) ? c : largest;
  }
  return largest;
}

/// Screen boxes (x0, y0, x1, y1) of each cluster's vertices and of its projector's square
/// at P_m (a pattern drawn whole reaches past its highlight), widened by `pad` pixels.
std::vector<std::array<double, 4>> ClusterFootprints(Scene& scene, double pad)
{
  vtkPolyData* out = scene.Projectors->GetOutput();
  vtkDataArray* ids = out->GetPointData()->GetArray("HighlightClusterId");
  const vtkIdType k = scene.Clusters->GetNumberOfClusters();
  std::vector<std::array<double, 4>> boxes(
    static_cast<std::size_t>(k), std::array<double, 4>{ 1e9, 1e9, -1e9, -1e9 });
  vtkNew<vtkCoordinate> coordinate;
  coordinate->SetCoordinateSystemToWorld();
  const auto widen = [&](vtkIdType c, const double* world)
  {
    coordinate->SetValue(world);
    const double* display = coordinate->GetComputedDoubleDisplayValue(scene.Renderer);
    auto& box = boxes[static_cast<std::size_t>(c)];
    box = { std::min(box[0], display[0] - pad), std::min(box[1], display[1] - pad),
      std::max(box[2], display[0] + pad), std::max(box[3], display[1] + pad) };
  };
  for (vtkIdType p = 0; p < out->GetNumberOfPoints(); ++p)
  {
    const auto c = static_cast<vtkIdType>(ids->GetTuple1(p));
    if (c >= 0)
    {
      widen(c, out->GetPoint(p));
    }
  }
  for (vtkIdType c = 0; c < k; ++c)
  {
    const ProjectorSquare square(out->GetFieldData(), c);
    for (const double su : { -1.0, 1.0 })
    {
      for (const double sr : { -1.0, 1.0 })
      {
        widen(c, square.At(sr, su).data());
      }
    }
  }
  return boxes;
}

/// Highlight pixels outside every cluster's footprint (its vertices and its projector's
/// square), and clusters with none inside.
void CheckPatternInsideFootprints(Scene& scene, vtkImageData* image, const std::string& label)
{
  const auto boxes = ClusterFootprints(scene, 6.0);
  std::vector<int> inside(boxes.size(), 0);
  int outside = 0;
  int total = 0;
  for (int y = 0; y < Height; ++y)
  {
    for (int x = 0; x < Width; ++x)
    {
      if (!IsHighlight(Pixel(image, x, y)))
      {
        continue;
      }
      ++total;
      bool found = false;
      for (std::size_t c = 0; c < boxes.size(); ++c)
      {
        if (x >= boxes[c][0] && x <= boxes[c][2] && y >= boxes[c][1] && y <= boxes[c][3])
        {
          ++inside[c];
          found = true;
        }
      }
      outside += found ? 0 : 1;
    }
  }
  EXPECT_GT(total, 0) << label << ": no pattern pixels at all";
  EXPECT_EQ(outside, 0) << label << ": pattern pixels outside every highlight";
  // The biggest cluster (the one facing the viewer most surely) shows its pattern.
  const vtkIdType biggest = LargestCluster(scene.Clusters->GetOutput()->GetFieldData());
  ASSERT_FALSE(inside.empty()) << label;
  EXPECT_GT(inside[static_cast<std::size_t>(biggest)], 0)
    << label << ": largest cluster has no pattern";
}
}

TEST(ClusterFilter, RerenderingWithNothingChangedExecutesNothing)
{
  vtkSmartPointer<vtkPolyData> sphere = toonscene::MakeSphere(3);
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetSize(64, 64);
  window->AddRenderer(renderer);
  vtkNew<vtkHighlightClusterFilter> filter;
  filter->SetInputData(sphere);
  filter->SetCamera(renderer->GetActiveCamera());
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(filter->GetOutputPort());
  mapper->SetScalarModeToUsePointFieldData();
  mapper->SelectColorArray("ToonLabel");
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  filter->SetProp3D(actor);
  renderer->AddActor(actor);
  renderer->ResetCamera();
  vtkNew<toontest::EventCounter> executions;
  filter->AddObserver(vtkCommand::StartEvent, executions);
  window->Render();
  window->Render();
  window->Render();
  EXPECT_EQ(executions->Count, 1);
  for (int step = 1; step <= 4; ++step)
  {
    renderer->GetActiveCamera()->Azimuth(15.0);
    window->Render();
    window->Render();
    EXPECT_EQ(executions->Count, 1 + step);
  }
  EXPECT_GT(filter->GetNumberOfClusters(), 0);
}

TEST(ToonRendering, SphereWithStar)
{
  Scene scene({});
  vtkSmartPointer<vtkImageData> image = scene.Render();
  EXPECT_EQ(scene.Errors->Count, 0);
  ASSERT_EQ(scene.Clusters->GetNumberOfClusters(), 1);
  CheckPatternInsideFootprints(scene, image, "sphere");
  scene.CompareWithBaseline("sphere-star");
}

TEST(ToonRendering, RealMeshesWithPatterns)
{
  struct Case
  {
    const char* Mesh;
    const char* Pattern;
    double Azimuth;
    double Elevation;
  };
  for (const Case& c : { Case{ "elephant", "cross", -30.0, 10.0 },
         Case{ "cow", "sparkle", 30.0, 15.0 }, Case{ "bunny00", "dots", 0.0, 0.0 } })
  {
    SceneOptions options;
    options.Mesh = c.Mesh;
    options.Pattern = c.Pattern;
    options.Azimuth = c.Azimuth;
    options.Elevation = c.Elevation;
    options.SpecularThreshold = 0.85;
    options.SpecularPower = 15.0;
    options.PatternScale = 1.5;
    Scene scene(options);
    vtkSmartPointer<vtkImageData> image = scene.Render();
    EXPECT_GT(scene.Clusters->GetNumberOfClusters(), 0) << c.Mesh;
    CheckPatternInsideFootprints(scene, image, c.Mesh);
    scene.CompareWithBaseline(std::string(c.Mesh) + "-" + c.Pattern);
  }
}

// The paper's projectors (Cover, clipped, no floor, along N_m, every cluster) reproduce the
// pictures from before the pattern fits existed: these baselines did not change.
TEST(ToonRendering, StreakFollowsEachUpVectorMode)
{
  const char* const names[] = { "obb", "pca", "minrect", "curvature" };
  for (int mode = 0; mode < 4; ++mode)
  {
    SceneOptions options;
    options.Mesh = "knot1";
    options.Pattern = "streak";
    options.UpMode = mode;
    options.SpecularThreshold = 0.85;
    options.SpecularPower = 15.0;
    options.PatternScale = 1.3;
    Scene scene(options);
    // A streak runs along its highlight: the paper's fit (Cover, clipped to the mask), the
    // baselines of before the fits, unchanged.
    scene.Projectors->SetPatternFitToCover();
    scene.Projectors->SetClipPatternToHighlight(true);
    scene.Projectors->SetMinimumPatternSize(0.0);
    scene.Projectors->SetViewFacing(0.0);
    scene.Projectors->SetPatternSpacing(0.0);
    vtkSmartPointer<vtkImageData> image = scene.Render();
    CheckPatternInsideFootprints(scene, image, names[mode]);
    scene.CompareWithBaseline(std::string("knot-streak-") + names[mode]);
  }
}

TEST(ToonRendering, TwoLightsGiveTwoHighlights)
{
  SceneOptions options;
  options.SecondLight = true;
  Scene scene(options);
  vtkSmartPointer<vtkImageData> image = scene.Render();
  ASSERT_EQ(scene.Clusters->GetNumberOfClusters(), 2);
  vtkDataArray* lights =
    scene.Clusters->GetOutput()->GetFieldData()->GetArray("HighlightLightIndex");
  ASSERT_NE(lights, nullptr);
  EXPECT_EQ(lights->GetTuple1(0), 0.0);
  EXPECT_EQ(lights->GetTuple1(1), 1.0);
  CheckPatternInsideFootprints(scene, image, "two lights");
  // Both highlights show their pattern, each inside its own footprint.
  const auto boxes = ClusterFootprints(scene, 2.0);
  for (std::size_t c = 0; c < boxes.size(); ++c)
  {
    int inside = 0;
    for (int y = std::max(0, int(boxes[c][1])); y <= std::min(Height - 1, int(boxes[c][3])); ++y)
    {
      for (int x = std::max(0, int(boxes[c][0])); x <= std::min(Width - 1, int(boxes[c][2])); ++x)
      {
        inside += IsHighlight(Pixel(image, x, y)) ? 1 : 0;
      }
    }
    EXPECT_GT(inside, 10) << "highlight of light " << c;
  }
  scene.CompareWithBaseline("sphere-two-lights");
}

TEST(ToonRendering, ToonOnlyLeavesTheToneColours)
{
  SceneOptions options;
  options.Highlights = false;
  Scene scene(options);
  vtkSmartPointer<vtkImageData> image = scene.Render();
  std::set<std::array<int, 3>> colours;
  for (int y = 0; y < Height; ++y)
  {
    for (int x = 0; x < Width; ++x)
    {
      const auto c = Pixel(image, x, y);
      if (!IsBackground(c))
      {
        colours.insert(c);
      }
    }
  }
  // Exactly the three tones: the sphere shows all of them, and nothing else.
  EXPECT_EQ(colours.size(), 3U);
  for (const auto& c : colours)
  {
    EXPECT_FALSE(IsHighlight(c));
  }
  scene.CompareWithBaseline("sphere-toon-only");
}

// Unlit: the property's Lighting off, or no light switched on. VTK then draws the flat
// colour, and its unlit shaders carry no normals; the toon mapper draws VTK's picture (no
// light: no tones, no highlights), with no compile error and no fallback, and its tones
// come back with the light. Oracle: VTK's own mapper on the same actor and renderer.
TEST(ToonRendering, UnlitSurfacesAreVTKsUnlitPictureAndTheTonesComeBackWithTheLight)
{
  for (const bool propertyUnlit : { true, false })
  {
    const char* label = propertyUnlit ? "the property's Lighting off" : "the light switched off";
    SceneOptions options;
    Scene scene(options);
    const vtkSmartPointer<vtkImageData> lit = scene.Render();
    const auto unlight = [&](bool off)
    {
      if (propertyUnlit)
      {
        scene.Actor->GetProperty()->SetLighting(!off);
      }
      else
      {
        scene.Light->SetSwitch(off ? 0 : 1);
        scene.Renderer->SetAutomaticLightCreation(off ? 0 : 1);
      }
    };
    unlight(true);
    const vtkSmartPointer<vtkImageData> toon = scene.Render();
    EXPECT_EQ(scene.Errors->Count, 0) << label << ": " << scene.Errors->LastMessage;
    EXPECT_EQ(scene.Mapper->GetShading()->GetShaderFallback(), vtkToonShading::NoFallback) << label;
    vtkNew<vtkPolyDataMapper> plain;
    plain->SetInputConnection(scene.Projectors->GetOutputPort());
    scene.Actor->SetMapper(plain);
    const vtkSmartPointer<vtkImageData> vtk = scene.Render();
    EXPECT_EQ(toontest::DifferingPixels(vtk, toon, 0), 0) << label;
    int covered = 0;
    std::set<std::array<int, 3>> colours;
    for (int y = 0; y < Height; ++y)
    {
      for (int x = 0; x < Width; ++x)
      {
        const auto c = Pixel(toon, x, y);
        covered += IsBackground(c) ? 0 : 1;
        colours.insert(c);
      }
    }
    EXPECT_GT(covered, Width * Height / 10) << label; // the sphere is drawn
    EXPECT_EQ(colours.size(), 2U) << label;           // flat: the background and one colour
    // With the light the toon picture comes back (the program rebuilt, no fallback; the
    // highlight, gone while unlit, fades in again over FadeFrames executions).
    scene.Actor->SetMapper(scene.Mapper);
    unlight(false);
    for (int frame = 0; frame < scene.Projectors->GetFadeFrames(); ++frame)
    {
      scene.Window->Render();
      scene.Clusters->Modified(); // a fade counts executions (the cluster's track age)
    }
    const vtkSmartPointer<vtkImageData> again = scene.Render();
    EXPECT_EQ(toontest::DifferingPixels(lit, again, 0), 0) << label;
    EXPECT_GT(toontest::DifferingPixels(lit, toon, 0), Width * Height / 10) << label;
    EXPECT_EQ(scene.Errors->Count, 0) << label;
  }
}

TEST(ToonRendering, FragmentMaskAgreesWithTheVertexMask)
{
  SceneOptions options;
  options.Pattern.clear(); // plain highlights: the mask itself is what shows
  Scene vertex(options);
  vtkSmartPointer<vtkImageData> a = vertex.Render();
  options.MaskMode = vtkToonPolyDataMapper::FragmentMask;
  Scene fragment(options);
  vtkSmartPointer<vtkImageData> b = fragment.Render();
  int inA = 0, inB = 0, both = 0;
  for (int y = 0; y < Height; ++y)
  {
    for (int x = 0; x < Width; ++x)
    {
      const bool ha = IsHighlight(Pixel(a, x, y));
      const bool hb = IsHighlight(Pixel(b, x, y));
      inA += ha ? 1 : 0;
      inB += hb ? 1 : 0;
      both += ha && hb ? 1 : 0;
    }
  }
  ASSERT_GT(inA, 50);
  ASSERT_GT(inB, 50);
  // The same Eq. (1): the two masks overlap almost entirely (IoU over 0.8).
  EXPECT_GT(double(both) / double(inA + inB - both), 0.8);
  fragment.CompareWithBaseline("sphere-fragment-mask");
}

TEST(ToonRendering, SurfaceBehindTheHighlightKeepsItsToonColours)
{
  // The paper's Fig. 4: a wall behind the sphere, right where the projector's frustum
  // continues past the highlight. Its points get texture coordinates inside the pattern
  // (the leak a projector without depth test has) but lie outside the depth range.
  vtkSmartPointer<vtkPolyData> sphere = toonscene::MakeSphere(5);
  vtkNew<vtkPlaneSource> wall;
  wall->SetOrigin(-4.0, -4.0, -6.0);
  wall->SetPoint1(4.0, -4.0, -6.0);
  wall->SetPoint2(-4.0, 4.0, -6.0);
  wall->SetResolution(80, 80);
  vtkNew<vtkPolyDataNormals> wallNormals;
  wallNormals->SetInputConnection(wall->GetOutputPort());
  vtkNew<vtkAppendPolyData> scene;
  scene->AddInputData(sphere);
  scene->AddInputConnection(wallNormals->GetOutputPort());
  scene->Update();
  SceneOptions options;
  options.Pattern = "star";
  options.PatternScale = 2.0;
  options.SpecularPower = 150.0; // a tight lobe: the wall itself has no highlight
  Scene view(options, scene->GetOutput());
  view.Renderer->GetActiveCamera()->SetPosition(0.0, 0.0, 9.0);
  view.Renderer->GetActiveCamera()->SetFocalPoint(0.0, 0.0, 0.0);
  view.Renderer->ResetCameraClippingRange();
  vtkSmartPointer<vtkImageData> image = view.Render();

  vtkPolyData* out = view.Projectors->GetOutput();
  ASSERT_EQ(view.Clusters->GetNumberOfClusters(), 1);
  double m[16];
  out->GetFieldData()->GetArray("HighlightProjectorMatrix")->GetTuple(0, m);
  int leaking = 0;
  const vtkIdType sphereCount = sphere->GetNumberOfPoints();
  for (vtkIdType p = sphereCount; p < out->GetNumberOfPoints(); ++p)
  {
    const double* x = out->GetPoint(p);
    double clip[4];
    for (std::size_t r = 0; r < 4; ++r)
    {
      clip[r] = m[4 * r] * x[0] + m[4 * r + 1] * x[1] + m[4 * r + 2] * x[2] + m[4 * r + 3];
    }
    const double s = clip[0] / clip[3], t = clip[1] / clip[3], z = clip[2] / clip[3];
    if (std::abs(s) <= 1.0 && std::abs(t) <= 1.0)
    {
      ++leaking;
      EXPECT_GT(std::abs(z), 1.0) << "wall point " << p << " inside the depth range";
    }
  }
  EXPECT_GT(leaking, 0) << "the wall is not behind the highlight: the scene tests nothing";
  // On screen: no pattern pixel outside the sphere's highlight.
  CheckPatternInsideFootprints(view, image, "fig4");
  view.CompareWithBaseline("fig4-depth-rejection");
}

TEST(ToonRendering, ShadersAreNotRebuiltAlongAnOrbit)
{
  Scene scene({});
  scene.Render();
  const int builds = scene.Mapper->GetShaderBuildCount();
  EXPECT_GE(builds, 1);
  vtkCamera* camera = scene.Renderer->GetActiveCamera();
  for (int step = 0; step < 12; ++step)
  {
    camera->Azimuth(30.0);
    scene.Mapper->SetNumberOfTones(3 + step % 3); // uniforms only
    scene.Render();
  }
  EXPECT_EQ(scene.Mapper->GetShaderBuildCount(), builds) << "rebuilt along the orbit";
  scene.Mapper->SetOutline(true); // a new effect: one rebuild
  scene.Render();
  EXPECT_GT(scene.Mapper->GetShaderBuildCount(), builds);
}

// The toon program is compiled for the renderer's lights: their number and which of them
// are positional are constants, so its loops over the lights unroll (vtkToonShading::
// LightLayout). VTK rebuilds its own program when the number of lights or the most complex
// light type changes, not when another light becomes the positional one; the toon mappers
// then rebuild theirs. The oracle: a fresh scene made with those lights, pixel for pixel.
TEST(ToonRendering, TheProgramFollowsWhichLightsArePositional)
{
  // Positional flags of the key light and the second light, in turn.
  const std::array<std::array<bool, 2>, 4> layouts = { { { false, false }, { true, false },
    { false, true }, { false, false } } };
  auto place = [](Scene& scene, const std::array<bool, 2>& positional)
  {
    scene.Projectors->SetTemporalCoherence(false); // no history: the same as a fresh scene's
    vtkLightCollection* lights = scene.Renderer->GetLights();
    ASSERT_EQ(lights->GetNumberOfItems(), 2);
    for (int l = 0; l < 2; ++l)
    {
      vtkLight::SafeDownCast(lights->GetItemAsObject(l))->SetPositional(positional[l]);
    }
  };
  for (const int mask : { vtkToonPolyDataMapper::VertexMask, vtkToonPolyDataMapper::FragmentMask })
  {
    SceneOptions options;
    options.SecondLight = true;
    options.MaskMode = mask;
    Scene scene(options);
    const std::string label = mask == vtkToonPolyDataMapper::VertexMask ? "vertex" : "fragment";
    for (std::size_t step = 0; step < layouts.size(); ++step)
    {
      place(scene, layouts[step]);
      const int builds = scene.Mapper->GetShaderBuildCount();
      vtkSmartPointer<vtkImageData> image = scene.Render();
      if (step == 2)
      {
        // The same number of lights, one of them positional as before: VTK alone keeps its
        // program.
        EXPECT_GT(scene.Mapper->GetShaderBuildCount(), builds) << label;
      }
      Scene fresh(options);
      place(fresh, layouts[step]);
      EXPECT_EQ(toontest::DifferingPixels(image, fresh.Render(), 0), 0) << label << " " << step;
      EXPECT_EQ(fresh.Errors->Count, 0) << label;
    }
    EXPECT_EQ(scene.Errors->Count, 0) << label;
  }
}

// Soft edges and explicit tone colours are compiled in only when used (vtkToonShading's
// program constants): turning them on or off after the first frame rebuilds the program,
// and the picture is a fresh scene's made with those settings, pixel for pixel.
TEST(ToonRendering, TheProgramFollowsSoftnessAndToneColours)
{
  struct Look
  {
    double Softness;
    bool Tones;
  };
  auto apply = [](Scene& scene, const Look& look)
  {
    scene.Projectors->SetTemporalCoherence(false); // no history: the same as a fresh scene's
    scene.Mapper->SetSoftness(look.Softness);
    scene.Mapper->ClearToneColors();
    if (look.Tones)
    {
      scene.Mapper->SetToneColor(1, 0.2, 0.5, 0.9);
    }
  };
  const Look looks[] = { { 0.0, false }, { 0.6, false }, { 0.3, true }, { 0.0, true },
    { 0.0, false } };
  SceneOptions options;
  Scene scene(options);
  for (const Look& look : looks)
  {
    apply(scene, look);
    vtkSmartPointer<vtkImageData> image = scene.Render();
    Scene fresh(options);
    apply(fresh, look);
    EXPECT_EQ(toontest::DifferingPixels(image, fresh.Render(), 0), 0)
      << "softness " << look.Softness << (look.Tones ? ", a tone colour" : "");
  }
  EXPECT_EQ(scene.Errors->Count, 0);
}

TEST(ToonRendering, IndexBuffersFollowTheCellsAndTheRepresentation)
{
  // The mapper keeps its index buffers while only point arrays change (every frame), and
  // must rebuild them when the cells or the representation change. The oracle: the same
  // scene drawn again after the mapper dropped all its graphics resources (nothing else
  // changed, so the filters do not run again).
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->DeepCopy(toonscene::MakeSphere(5));
  auto samePicture = [](Scene& scene, const std::string& label)
  {
    vtkSmartPointer<vtkImageData> image = scene.Render();
    scene.Mapper->ReleaseGraphicsResources(scene.Window);
    vtkSmartPointer<vtkImageData> expected = scene.Render();
    EXPECT_TRUE(toontest::SameBytes(
      image->GetPointData()->GetScalars(), expected->GetPointData()->GetScalars()))
      << label;
  };
  Scene scene({}, mesh);
  scene.Render();
  scene.Renderer->GetActiveCamera()->Azimuth(25.0); // new labels, same cells
  samePicture(scene, "after a camera move");

  // Half the triangles, in a new cell array.
  vtkNew<vtkCellArray> half;
  vtkCellArray* polys = mesh->GetPolys();
  for (vtkIdType c = 0; c < polys->GetNumberOfCells() / 2; ++c)
  {
    vtkNew<vtkIdList> ids;
    polys->GetCellAtId(c, ids);
    half->InsertNextCell(ids);
  }
  mesh->SetPolys(half);
  samePicture(scene, "after the cells were replaced");

  // The same cell array, edited in place: a quarter of its triangles collapsed to a point.
  for (vtkIdType c = 0; c < half->GetNumberOfCells() / 4; ++c)
  {
    vtkNew<vtkIdList> ids;
    half->GetCellAtId(c, ids);
    const vtkIdType collapsed[3] = { ids->GetId(0), ids->GetId(0), ids->GetId(0) };
    half->ReplaceCellAtId(c, 3, collapsed);
  }
  half->Modified();
  mesh->Modified();
  samePicture(scene, "after a cell was edited");

  scene.Actor->GetProperty()->SetRepresentationToWireframe();
  samePicture(scene, "as a wireframe");
  EXPECT_EQ(scene.Errors->Count, 0);
}

/// The scene's filter output drawn by a mapper built for this picture alone (sharing the
/// scene's shading, property, camera and light) in a window of its own: the oracle of the
/// mappers' partial uploads.
class FreshMapperView
{
public:
  explicit FreshMapperView(Scene& scene)
    : Source(scene)
  {
    this->Window->SetSize(Width, Height);
    this->Window->SetMultiSamples(0);
    this->Window->SetOffScreenRendering(1);
    this->Window->AddRenderer(this->Renderer);
    this->Renderer->SetBackground(Background[0], Background[1], Background[2]);
    this->Renderer->SetActiveCamera(scene.Renderer->GetActiveCamera());
    this->Renderer->AddLight(scene.Light);
  }

  vtkSmartPointer<vtkImageData> Render()
  {
    vtkNew<vtkToonPolyDataMapper> mapper;
    mapper->SetShading(this->Source.Mapper->GetShading());
    vtkToonPolyDataMapper* source = this->Source.Mapper;
    mapper->SetScalarMode(source->GetScalarMode());
    mapper->SetScalarVisibility(source->GetScalarVisibility());
    mapper->SelectColorArray(source->GetArrayName());
    mapper->SetLookupTable(source->GetLookupTable()); // made before the scene's first frame
    mapper->SetInputConnection(this->Source.Projectors->GetOutputPort());
    vtkNew<vtkActor> actor;
    actor->SetProperty(this->Source.Actor->GetProperty());
    actor->SetMapper(mapper);
    this->Renderer->AddActor(actor);
    this->Window->Render();
    vtkSmartPointer<vtkImageData> image = toontest::WindowPixels(this->Window);
    // Its buffers go with its own context, not whichever is current when it is deleted.
    this->Window->MakeCurrent();
    this->Renderer->RemoveActor(actor);
    return image;
  }

private:
  Scene& Source;
  vtkNew<vtkRenderWindow> Window;
  vtkNew<vtkRenderer> Renderer;
};

namespace
{
/// The scene's frame drawn with the pattern in a pass of its own, then in one pass from the
/// same filter output (the default, a pass of its own, is set again after).
struct BothWays
{
  vtkIdType Drawn;        ///< the triangles the pattern pass drew
  vtkIdType OnePassDrawn; ///< the same with the pass switched off (0)
  int Differing;          ///< pixels in which the two pictures differ
};
BothWays DrawBothWays(Scene& scene)
{
  vtkToonShading* shading = scene.Mapper->GetShading();
  shading->SetSeparatePatternPass(true);
  vtkSmartPointer<vtkImageData> two = scene.Render();
  const vtkIdType drawn = scene.Mapper->GetPatternPassTriangles();
  shading->SetSeparatePatternPass(false);
  vtkSmartPointer<vtkImageData> one = scene.Render();
  const vtkIdType oneDrawn = scene.Mapper->GetPatternPassTriangles();
  shading->SetSeparatePatternPass(true);
  return { drawn, oneDrawn, toontest::DifferingPixels(two, one, 0) };
}
}

TEST(ToonRendering, APatternPassOfItsOwnDrawsTheOnePassPicture)
{
  // The pattern in a pass of its own (vtkToonShading::SeparatePatternPass, the default): the
  // mesh drawn with the tones alone, then the whole program over the triangles whose
  // provoking vertex has a projector. The oracle: the one-pass program's picture, pixel for
  // pixel, along an orbit of real meshes with two lights (a light jump at step 3 leaves old
  // highlights in view), with the vertex and the fragment mask and soft edges; the pass draws
  // a part of the mesh only. A translucent surface is drawn in one pass.
  struct Case
  {
    const char* Mesh;
    const char* Pattern;
    int MaskMode;
    double Softness;
  };
  for (const Case& c : { Case{ "bunny00", "star", vtkToonPolyDataMapper::VertexMask, 0.0 },
         Case{ "elephant", "cross", vtkToonPolyDataMapper::FragmentMask, 0.0 },
         Case{ "knot1", "streak", vtkToonPolyDataMapper::FragmentMask, 0.5 } })
  {
    SceneOptions options;
    options.Mesh = c.Mesh;
    options.Pattern = c.Pattern;
    options.MaskMode = c.MaskMode;
    options.SecondLight = true;
    options.SpecularThreshold = 0.85;
    options.SpecularPower = 15.0;
    Scene scene(options);
    scene.Mapper->SetSoftness(c.Softness);
    EXPECT_TRUE(scene.Mapper->GetShading()->GetSeparatePatternPass()) << "the default";
    vtkCamera* camera = scene.Renderer->GetActiveCamera();
    for (int step = 0; step < 6; ++step)
    {
      camera->Azimuth(12.0);
      camera->Elevation(step % 2 ? 5.0 : -4.0);
      camera->OrthogonalizeViewUp();
      if (step == 3)
      {
        scene.Light->SetPosition(1.0, -1.0, 2.0);
      }
      const BothWays drawn = DrawBothWays(scene);
      const vtkIdType triangles = scene.Projectors->GetOutput()->GetNumberOfPolys();
      EXPECT_GT(scene.Clusters->GetNumberOfClusters(), 0) << c.Mesh << " " << step;
      EXPECT_GT(drawn.Drawn, 0) << c.Mesh << " " << step;
      EXPECT_LT(drawn.Drawn, triangles / 3) << c.Mesh << " " << step;
      EXPECT_EQ(drawn.OnePassDrawn, 0) << c.Mesh << " " << step;
      EXPECT_EQ(drawn.Differing, 0) << c.Mesh << " " << step;
    }
    scene.Actor->GetProperty()->SetOpacity(0.6);
    const BothWays translucent = DrawBothWays(scene);
    EXPECT_EQ(translucent.Drawn, 0) << c.Mesh << " translucent";
    EXPECT_EQ(translucent.Differing, 0) << c.Mesh;
    EXPECT_EQ(scene.Errors->Count, 0) << c.Mesh;
  }
}

TEST(ToonRendering, APatternPassOnAMeshReadBackInChunks)
{
  // VTK's triangles are read back from its index buffer in chunks of 262,144: a sphere of
  // 327,680 triangles takes two. The oracle: the one-pass picture, along a whole orbit (the
  // highlight crosses triangles of both chunks).
  SceneOptions options;
  Scene scene(options, toonscene::MakeSphere(7));
  vtkCamera* camera = scene.Renderer->GetActiveCamera();
  ASSERT_GT(vtkPolyData::SafeDownCast(scene.Clusters->GetInput())->GetNumberOfPolys(), 262144);
  for (int step = 0; step < 8; ++step)
  {
    camera->Azimuth(45.0);
    camera->Elevation(step % 2 ? 30.0 : -30.0);
    camera->OrthogonalizeViewUp();
    const BothWays drawn = DrawBothWays(scene);
    EXPECT_GT(drawn.Drawn, 0) << step;
    EXPECT_EQ(drawn.Differing, 0) << step;
  }
  EXPECT_EQ(scene.Errors->Count, 0);
}

TEST(ToonRendering, APatternPassReadsVTKsTrianglesAgainOnlyWhenTheyChange)
{
  // VTK rebuilds its index buffer on new points; the pass reads it back only when the
  // polygons changed (or moved points of a polygon VTK triangulates by its coordinates).
  // Each step's picture is the one-pass picture.
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->DeepCopy(toonscene::MakeSphere(5));
  SceneOptions options;
  Scene scene(options, mesh);
  const auto samePicture = [&](const char* label)
  {
    const BothWays drawn = DrawBothWays(scene);
    EXPECT_GT(drawn.Drawn, 0) << label;
    EXPECT_EQ(drawn.Differing, 0) << label;
  };
  samePicture("first frame");
  EXPECT_EQ(scene.Mapper->GetPatternPassReads(), 1);
  scene.Renderer->GetActiveCamera()->Azimuth(15.0);
  samePicture("camera move");
  EXPECT_EQ(scene.Mapper->GetPatternPassReads(), 1) << "a camera move";
  vtkPoints* coordinates = mesh->GetPoints();
  for (vtkIdType p = 0; p < coordinates->GetNumberOfPoints(); ++p)
  {
    double x[3];
    coordinates->GetPoint(p, x);
    coordinates->SetPoint(p, 1.1 * x[0], x[1], 0.9 * x[2]);
  }
  coordinates->Modified();
  const int builds = scene.Mapper->GetBufferBuildCount();
  samePicture("new points");
  EXPECT_GT(scene.Mapper->GetBufferBuildCount(), builds) << "VTK's buffers follow the points";
  EXPECT_EQ(scene.Mapper->GetPatternPassReads(), 1) << "new points, the same triangles";
  // The triangles in the other order: VTK's index buffer changes and the pass follows.
  vtkNew<vtkCellArray> reversed;
  vtkCellArray* polygons = mesh->GetPolys();
  for (vtkIdType c = polygons->GetNumberOfCells() - 1; c >= 0; --c)
  {
    vtkNew<vtkIdList> ids;
    polygons->GetCellAtId(c, ids);
    reversed->InsertNextCell(ids);
  }
  mesh->SetPolys(reversed);
  samePicture("other cells");
  EXPECT_EQ(scene.Mapper->GetPatternPassReads(), 2) << "other cells";
  EXPECT_EQ(scene.Errors->Count, 0);
}

TEST(ToonRendering, APatternPassOnQuadsThatVTKTriangulates)
{
  // Quadrilaterals: VTK triangulates each polygon into its index buffer, so the pass takes
  // VTK's triangles (and their provoking vertices) from the buffer, and reads them again
  // when the points move (a polygon's triangulation depends on its coordinates). A bumpy
  // height field of 60 x 60 quads; the oracle: the one-pass picture.
  constexpr int N = 61;
  vtkNew<vtkPoints> points;
  for (int j = 0; j < N; ++j)
  {
    for (int i = 0; i < N; ++i)
    {
      const double x = -1.0 + 2.0 * i / (N - 1);
      const double y = -1.0 + 2.0 * j / (N - 1);
      points->InsertNextPoint(x, y, 0.2 * (std::cos(4.0 * x) + std::cos(4.0 * y)));
    }
  }
  vtkNew<vtkCellArray> quads;
  for (int j = 0; j + 1 < N; ++j)
  {
    for (int i = 0; i + 1 < N; ++i)
    {
      const vtkIdType a = j * N + i;
      const vtkIdType quad[4] = { a, a + 1, a + N + 1, a + N };
      quads->InsertNextCell(4, quad);
    }
  }
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->SetPoints(points);
  mesh->SetPolys(quads);
  SceneOptions options;
  options.Elevation = 35.0;
  options.SpecularThreshold = 0.8;
  Scene scene(options, mesh);
  for (int step = 0; step < 3; ++step)
  {
    if (step > 0)
    {
      for (vtkIdType p = 0; p < points->GetNumberOfPoints(); ++p)
      {
        double x[3];
        points->GetPoint(p, x);
        points->SetPoint(p, x[0], x[1], 1.2 * x[2]);
      }
      points->Modified();
    }
    const BothWays drawn = DrawBothWays(scene);
    EXPECT_GT(scene.Clusters->GetNumberOfClusters(), 0) << step;
    EXPECT_GT(drawn.Drawn, 0) << step;
    EXPECT_EQ(scene.Mapper->GetPatternPassReads(), step + 1) << step;
    EXPECT_EQ(drawn.Differing, 0) << step;
  }
  EXPECT_EQ(scene.Errors->Count, 0);
}

TEST(ToonRendering, PartialUploadsGiveAFreshMappersPictureAlongAnOrbit)
{
  // A camera move sends the toon attributes only where they changed (the filters' records,
  // vtkToonArrayChanges, in the sparse modes; a comparison with what the buffer holds in
  // Exhaustive) and rebuilds none of VTK's buffers; new point coordinates, or colouring by a
  // toon array, do rebuild them. The oracle after every frame: a mapper built fresh on the
  // same filter output draws the same pixels.
  // Plain highlights show a label left behind on the GPU, patterns a projector id.
  struct Case
  {
    int Mode;
    const char* Pattern;
    bool ColouredByIntensity;
  };
  for (const Case& run : { Case{ vtkHighlightClusterFilter::Exhaustive, "", false },
         Case{ vtkHighlightClusterFilter::Exhaustive, "star", false },
         Case{ vtkHighlightClusterFilter::Randomized, "", false },
         Case{ vtkHighlightClusterFilter::Randomized, "star", false },
         Case{ vtkHighlightClusterFilter::Exact, "", false },
         Case{ vtkHighlightClusterFilter::Exact, "star", false },
         Case{ vtkHighlightClusterFilter::Exact, "star", true } })
  {
    {
      const int mode = run.Mode;
      const bool colouredByIntensity = run.ColouredByIntensity;
      auto mesh = vtkSmartPointer<vtkPolyData>::New();
      mesh->DeepCopy(toonscene::MakeSphere(5));
      SceneOptions options;
      options.Pattern = run.Pattern;
      Scene scene(options, mesh);
      scene.Clusters->SetSearchMode(mode);
      if (colouredByIntensity)
      {
        scene.Mapper->SetScalarModeToUsePointFieldData();
        scene.Mapper->SelectColorArray("ToonIntensity");
        scene.Mapper->ScalarVisibilityOn();
      }
      scene.Mapper->GetLookupTable(); // made now: the oracle's mapper shares it
      FreshMapperView fresh(scene);
      scene.Render();
      const int builds = scene.Mapper->GetBufferBuildCount();
      const vtkIdType points = mesh->GetNumberOfPoints();
      const std::string label =
        std::to_string(mode) + " '" + run.Pattern + "'" + (colouredByIntensity ? " coloured" : "");
      for (int step = 1; step <= 10; ++step)
      {
        vtkCamera* camera = scene.Renderer->GetActiveCamera();
        camera->Azimuth(9.0);
        camera->Elevation(step % 2 ? 4.0 : -3.0);
        if (step == 5)
        {
          // A jump of the light from the upper left to the lower right: the old highlight
          // stays in view, so a label or projector id left behind on the GPU would show.
          scene.Light->SetPosition(1.0, -1.0, 2.0);
        }
        camera->OrthogonalizeViewUp();
        const vtkTypeInt64 before = scene.Mapper->GetUploadedBytes();
        scene.Window->Render();
        const vtkTypeInt64 sent = scene.Mapper->GetUploadedBytes() - before;
        const int expectedBuilds = builds + (colouredByIntensity ? step : 0);
        EXPECT_EQ(scene.Mapper->GetBufferBuildCount(), expectedBuilds) << label << " " << step;
        if (!colouredByIntensity)
        {
          // Less than one whole attribute (VTK's path sent both, 8 bytes per point).
          EXPECT_GT(sent, 0) << label << " " << step;
          EXPECT_LT(sent, 4 * points) << label << " " << step;
        }
        const vtkTypeInt64 drawn = scene.Mapper->GetUploadedBytes();
        vtkSmartPointer<vtkImageData> image = scene.Render(); // draws the same frame again
        EXPECT_EQ(scene.Mapper->GetUploadedBytes(), drawn) << label << " " << step;
        EXPECT_EQ(toontest::DifferingPixels(image, fresh.Render(), 0), 0) << label << " " << step;
      }
      // New coordinates in the same points object: VTK's buffers follow.
      const int rebuilds = scene.Mapper->GetBufferBuildCount();
      vtkPoints* coordinates = mesh->GetPoints();
      for (vtkIdType p = 0; p < points; ++p)
      {
        double x[3];
        coordinates->GetPoint(p, x);
        coordinates->SetPoint(p, 1.1 * x[0], 0.9 * x[1], x[2]);
      }
      coordinates->Modified();
      vtkSmartPointer<vtkImageData> image = scene.Render();
      EXPECT_EQ(scene.Mapper->GetBufferBuildCount(), rebuilds + 1) << label;
      // The bounds too (computed only when the points or cells change).
      double expected[6];
      mesh->GetBounds(expected);
      const double* bounds = scene.Mapper->GetBounds();
      for (int k = 0; k < 6; ++k)
      {
        EXPECT_DOUBLE_EQ(bounds[k], expected[k]) << label << " bound " << k;
      }
      EXPECT_EQ(toontest::DifferingPixels(image, fresh.Render(), 0), 0) << label << " moved";
      EXPECT_EQ(scene.Errors->Count, 0);
    }
  }
}

TEST(ToonRendering, EveryEffectCombinationCompiles)
{
  // Shader compile or link errors go through vtkOutputWindow (with the numbered source);
  // none may appear for any combination of the effects.
  vtkNew<vtkStringOutputWindow> log;
  vtkSmartPointer<vtkOutputWindow> previous = vtkOutputWindow::GetInstance();
  vtkOutputWindow::SetInstance(log);
  int combinations = 0;
  for (bool highlights : { true, false })
  {
    for (int mask : { vtkToonPolyDataMapper::VertexMask, vtkToonPolyDataMapper::FragmentMask })
    {
      for (const char* pattern : { "", "ring" })
      {
        for (bool outline : { false, true })
        {
          SceneOptions options;
          options.Highlights = highlights;
          options.MaskMode = mask;
          options.Pattern = pattern;
          Scene scene(options);
          scene.Mapper->SetOutline(outline);
          scene.Render();
          // A pattern is drawn in a pass of its own: the triangles' program without it,
          // then the pattern pass's.
          EXPECT_EQ(scene.Mapper->GetShaderBuildCount(), highlights && *pattern ? 2 : 1);
          ++combinations;
        }
      }
    }
  }
  vtkOutputWindow::SetInstance(previous);
  EXPECT_EQ(combinations, 16);
  EXPECT_EQ(log->GetOutput(), std::string()) << log->GetOutput();
}

TEST(ToonRendering, MissingPatternIsAnErrorAndStillRenders)
{
  SceneOptions options;
  options.Pattern = "/no/such/pattern.png";
  Scene scene(options);
  EXPECT_GE(scene.Errors->Count, 1);
  EXPECT_NE(scene.Errors->LastMessage.find("/no/such/pattern.png"), std::string::npos);
  EXPECT_FALSE(scene.Mapper->GetPatternLoaded());
  vtkSmartPointer<vtkImageData> image = scene.Render();
  // Plain toon highlights instead.
  CheckPatternInsideFootprints(scene, image, "plain");
}

// VTK 9.2 crashes after a shader fails to compile. The toon mappers compile the program
// first, report the error and fall back: plain toon highlights when the pattern code breaks,
// VTK's own shading when the toon code breaks, nothing drawn when even VTK's shaders break.
// The breakage comes from the actor's own shader replacements, as a user's would.
TEST(ToonRendering, ShaderThatFailsToCompileIsAnErrorAndFallsBack)
{
  struct Breakage
  {
    const char* Name;
    const char* Target; // replaced by code that does not compile
    bool BeforeToon;    // a replacement VTK applies before the mapper's (ReplaceFirst)
    int Fallback;
  };
  const Breakage breakages[] = {
    { "pattern code", "toonProjectorId", false, vtkToonShading::PlainToonFallback },
    { "toon diffuse", "toonDiffuseLight", false, vtkToonShading::VTKShadingFallback },
    { "VTK's lighting", "//VTK::Light::Impl", true, vtkToonShading::NothingCompiles },
  };
  for (const Breakage& breakage : breakages)
  {
    vtkNew<vtkStringOutputWindow> log; // the compiler's messages
    vtkSmartPointer<vtkOutputWindow> previous = vtkOutputWindow::GetInstance();
    vtkOutputWindow::SetInstance(log);
    SceneOptions options;
    Scene scene(options);
    scene.Actor->GetShaderProperty()->AddFragmentShaderReplacement(
      breakage.Target, breakage.BeforeToon, "this is not GLSL;", true);
    scene.Window->Render();
    scene.Window->Render(); // the fallback program is reused, nothing crashes
    while (glGetError() != GL_NO_ERROR)
    {
    }
    vtkOutputWindow::SetInstance(previous);
    EXPECT_EQ(scene.Mapper->GetShading()->GetShaderFallback(), breakage.Fallback) << breakage.Name;
    EXPECT_GE(scene.Errors->Count, 1) << breakage.Name;
    EXPECT_NE(scene.Errors->LastMessage.find("compile"), std::string::npos) << breakage.Name;
    EXPECT_NE(log->GetOutput().find("this is not GLSL"), std::string::npos) << breakage.Name;
    vtkNew<vtkWindowToImageFilter> grab;
    grab->SetInput(scene.Window);
    grab->SetInputBufferTypeToRGB();
    grab->ReadFrontBufferOff();
    grab->Update();
    vtkImageData* image = grab->GetOutput();
    int covered = 0;
    for (int y = 0; y < Height; ++y)
    {
      for (int x = 0; x < Width; ++x)
      {
        covered += IsBackground(Pixel(image, x, y)) ? 0 : 1;
      }
    }
    // The sphere is drawn by every fallback but the last.
    if (breakage.Fallback == vtkToonShading::NothingCompiles)
    {
      EXPECT_EQ(covered, 0) << breakage.Name;
    }
    else
    {
      EXPECT_GT(covered, Width * Height / 10) << breakage.Name;
    }
  }
}

namespace
{
/// Surface pixels whose colour is none of the tones of `colors` (the colours VTK computed):
/// level x colour for the three tone levels, within `tolerance` in a channel. Pixels of the
/// background, of a highlight (white) and inside the clusters' footprints are not judged.
int PixelsOffTheTones(Scene& scene, vtkImageData* image,
  const std::vector<std::array<double, 3>>& colors, int tolerance, int* judged)
{
  const auto boxes = ClusterFootprints(scene, 3.0);
  const double levels[3] = { 0.35, 0.675, 1.0 };
  int off = 0;
  *judged = 0;
  for (int y = 0; y < Height; ++y)
  {
    for (int x = 0; x < Width; ++x)
    {
      const std::array<int, 3> c = Pixel(image, x, y);
      bool inside = false;
      for (const auto& box : boxes)
      {
        inside = inside || (x >= box[0] && x <= box[2] && y >= box[1] && y <= box[3]);
      }
      if (IsBackground(c) || IsHighlight(c) || inside)
      {
        continue;
      }
      ++*judged;
      bool found = false;
      for (const auto& color : colors)
      {
        for (double level : levels)
        {
          int worst = 0;
          for (int k = 0; k < 3; ++k)
          {
            worst = std::max(worst, std::abs(c[k] - static_cast<int>(255.0 * level * color[k])));
          }
          found = found || worst <= tolerance;
        }
      }
      off += found ? 0 : 1;
    }
  }
  return off;
}

/// Pixels with a bluish and with a reddish hue (a colour map from blue to red in use).
std::array<int, 2> BlueAndRedPixels(vtkImageData* image)
{
  std::array<int, 2> counts{};
  for (int y = 0; y < Height; ++y)
  {
    for (int x = 0; x < Width; ++x)
    {
      const std::array<int, 3> c = Pixel(image, x, y);
      counts[0] += c[2] > c[0] + 40 && !IsBackground(c) ? 1 : 0;
      counts[1] += c[0] > c[2] + 40 ? 1 : 0;
    }
  }
  return counts;
}

int HighlightPixels(vtkImageData* image)
{
  int count = 0;
  for (int y = 0; y < Height; ++y)
  {
    for (int x = 0; x < Width; ++x)
    {
      count += IsHighlight(Pixel(image, x, y)) ? 1 : 0;
    }
  }
  return count;
}
}

// Without a pattern the mapper reads no projector, so a pipeline may leave the projector
// filter out (the ParaView representation does): fed from the cluster filter directly it
// draws the same picture, pixel for pixel. GetDrawsPatterns says when: highlights on and a
// pattern loaded.
TEST(ToonRendering, WithoutAPatternTheClustersAloneDrawTheSamePicture)
{
  SceneOptions options;
  Scene scene(options);
  vtkToonShading* shading = scene.Mapper->GetShading();
  EXPECT_TRUE(shading->GetDrawsPatterns());
  shading->SetHighlights(false);
  EXPECT_FALSE(shading->GetDrawsPatterns());
  shading->SetHighlights(true);
  for (const char* pattern : { "", "no-such-pattern.png" })
  {
    scene.Mapper->SetPattern(pattern);
    EXPECT_FALSE(shading->GetDrawsPatterns()) << pattern;
    scene.Mapper->SetInputConnection(scene.Projectors->GetOutputPort());
    const vtkSmartPointer<vtkImageData> through = scene.Render();
    scene.Mapper->SetInputConnection(scene.Clusters->GetOutputPort());
    const vtkSmartPointer<vtkImageData> direct = scene.Render();
    EXPECT_EQ(toontest::DifferingPixels(through, direct, 0), 0) << pattern;
    EXPECT_GT(HighlightPixels(direct), 100) << pattern; // the plain highlight is drawn
  }
  EXPECT_EQ(scene.Errors->Count, 1); // the missing pattern, once
  scene.Mapper->SetPattern("star");
  EXPECT_TRUE(shading->GetDrawsPatterns());
}

// Colour by data: VTK's own colouring (the lookup table) runs first and the tones quantize
// only the light, so every surface pixel is a lookup-table colour at one of the tone levels.
// The oracle is the lookup table itself (ambient 0, diffuse 1: a tone is level x colour).
TEST(ToonRendering, PointAndCellScalarsThroughTheLookupTableAreTheTones)
{
  vtkNew<vtkElevationFilter> elevation;
  elevation->SetInputData(toonscene::MakeSphere(5));
  elevation->SetLowPoint(0.0, -1.0, 0.0);
  elevation->SetHighPoint(0.0, 1.0, 0.0);
  vtkNew<vtkPointDataToCellData> toCells;
  toCells->SetInputConnection(elevation->GetOutputPort());
  toCells->PassPointDataOff();
  vtkNew<vtkLookupTable> table;
  table->SetHueRange(0.667, 0.0);
  table->SetTableRange(0.0, 1.0);
  table->SetNumberOfTableValues(64);
  table->Build();
  std::vector<std::array<double, 3>> colors;
  for (vtkIdType i = 0; i < table->GetNumberOfTableValues(); ++i)
  {
    double rgba[4];
    table->GetTableValue(i, rgba);
    colors.push_back({ rgba[0], rgba[1], rgba[2] });
  }
  for (const bool cells : { false, true })
  {
    vtkAlgorithm* source = cells ? static_cast<vtkAlgorithm*>(toCells) : elevation;
    source->Update();
    Scene scene({}, vtkPolyData::SafeDownCast(source->GetOutputDataObject(0)));
    scene.Actor->GetProperty()->SetAmbient(0.0);
    scene.Actor->GetProperty()->SetDiffuse(1.0);
    scene.Mapper->ScalarVisibilityOn();
    scene.Mapper->SetLookupTable(table);
    scene.Mapper->UseLookupTableScalarRangeOn();
    scene.Mapper->SetScalarMode(
      cells ? VTK_SCALAR_MODE_USE_CELL_FIELD_DATA : VTK_SCALAR_MODE_USE_POINT_FIELD_DATA);
    scene.Mapper->SelectColorArray("Elevation");
    scene.Mapper->InterpolateScalarsBeforeMappingOn(); // the table's own colours per fragment
    vtkSmartPointer<vtkImageData> image = scene.Render();
    const std::string label = cells ? "cell scalars" : "point scalars";
    EXPECT_EQ(scene.Errors->Count, 0) << label;
    int judged = 0;
    const int off = PixelsOffTheTones(scene, image, colors, 4, &judged);
    EXPECT_GT(judged, 10000) << label;
    EXPECT_LE(off, judged / 200) << label << ": " << off << " of " << judged
                                 << " surface pixels are no lookup-table colour at a tone level";
    const std::array<int, 2> hues = BlueAndRedPixels(image);
    EXPECT_GT(hues[0], 1000) << label << ": the blue end of the table";
    EXPECT_GT(hues[1], 1000) << label << ": the red end of the table";
    EXPECT_GT(HighlightPixels(image), 100) << label << ": the highlights on top of the colours";
  }
}

// A texture multiplies the tones as it multiplies VTK's lighting; the highlights and their
// patterns stay on top (white, not tinted by the texture).
TEST(ToonRendering, TexturedMeshKeepsItsTextureInTheTonesAndPatternsOnTop)
{
  vtkNew<vtkTextureMapToSphere> map;
  map->SetInputData(toonscene::MakeSphere(5));
  map->PreventSeamOff();
  map->Update();
  vtkNew<vtkImageData> stripes;
  stripes->SetDimensions(8, 8, 1);
  stripes->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  const std::array<double, 3> red = { 220 / 255.0, 40 / 255.0, 40 / 255.0 };
  const std::array<double, 3> green = { 40 / 255.0, 200 / 255.0, 40 / 255.0 };
  for (int y = 0; y < 8; ++y)
  {
    for (int x = 0; x < 8; ++x)
    {
      auto* p = static_cast<unsigned char*>(stripes->GetScalarPointer(x, y, 0));
      const std::array<double, 3>& c = x % 2 == 0 ? red : green;
      for (int k = 0; k < 3; ++k)
      {
        p[k] = static_cast<unsigned char>(std::lround(255.0 * c[k]));
      }
    }
  }
  vtkNew<vtkTexture> texture;
  texture->SetInputData(stripes);
  texture->InterpolateOff();
  Scene scene({}, vtkPolyData::SafeDownCast(map->GetOutput()));
  vtkProperty* property = scene.Actor->GetProperty();
  property->SetAmbient(0.0);
  property->SetDiffuse(1.0);
  property->SetAmbientColor(1.0, 1.0, 1.0);
  property->SetDiffuseColor(1.0, 1.0, 1.0);
  scene.Actor->SetTexture(texture);
  vtkSmartPointer<vtkImageData> image = scene.Render();
  EXPECT_EQ(scene.Errors->Count, 0);
  int judged = 0;
  const int off = PixelsOffTheTones(scene, image, { red, green }, 4, &judged);
  EXPECT_GT(judged, 10000);
  EXPECT_LE(off, judged / 100) << off << " of " << judged
                               << " surface pixels are neither texture colour at a tone level";
  EXPECT_GT(HighlightPixels(image), 100) << "the white pattern on top of the texture";
  CheckPatternInsideFootprints(scene, image, "textured");
}

// One source of truth: the actor's property alone (no call on the filter or the mapper)
// moves the clusters and the picture the same way, in both masks; a light added to the
// renderer appears in both.
TEST(ToonRendering, PropertyAndRendererLightsAloneMoveClustersAndPicture)
{
  for (const int mask : { vtkToonPolyDataMapper::VertexMask, vtkToonPolyDataMapper::FragmentMask })
  {
    SceneOptions options;
    options.Pattern = ""; // plain highlights: their pixels are the highlight region
    options.MaskMode = mask;
    Scene scene(options);
    const std::string label = mask == vtkToonPolyDataMapper::VertexMask ? "vertex" : "fragment";
    auto specularVertices = [&]()
    {
      vtkDataArray* labels = scene.Clusters->GetOutput()->GetPointData()->GetArray("ToonLabel");
      int count = 0;
      for (vtkIdType p = 0; p < labels->GetNumberOfTuples(); ++p)
      {
        count += labels->GetTuple1(p) == 2.0 ? 1 : 0;
      }
      return count;
    };
    const int pixels = HighlightPixels(scene.Render());
    const int vertices = specularVertices();
    ASSERT_GT(vertices, 0) << label;
    ASSERT_GT(pixels, 0) << label;
    // A broader lobe: more specular vertices and more highlight pixels.
    scene.Actor->GetProperty()->SetSpecularPower(10.0);
    const int broaderPixels = HighlightPixels(scene.Render());
    const int broaderVertices = specularVertices();
    EXPECT_GT(broaderVertices, vertices * 3 / 2) << label;
    EXPECT_GT(broaderPixels, pixels * 3 / 2) << label;
    // Less specular and less diffuse: fewer of both.
    scene.Actor->GetProperty()->SetSpecular(0.3);
    scene.Actor->GetProperty()->SetDiffuse(0.6);
    const int dimmerPixels = HighlightPixels(scene.Render());
    const int dimmerVertices = specularVertices();
    EXPECT_LT(dimmerVertices, broaderVertices) << label;
    EXPECT_LT(dimmerPixels, broaderPixels) << label;
    // The picture and the labels agree about the region's size: the highlight pixels per
    // specular vertex stay within a factor of two over the three looks.
    const double ratios[3] = { double(pixels) / vertices, double(broaderPixels) / broaderVertices,
      double(dimmerPixels) / std::max(1, dimmerVertices) };
    EXPECT_LT(*std::max_element(ratios, ratios + 3), 2.0 * *std::min_element(ratios, ratios + 3))
      << label;
    // A second light in the renderer: its own highlight in the clusters and in the picture.
    vtkNew<vtkLight> second;
    second->SetLightTypeToCameraLight();
    second->SetPosition(1.2, -0.8, 1.0);
    second->SetFocalPoint(0.0, 0.0, 0.0);
    scene.Renderer->AddLight(second);
    const int twoLightPixels = HighlightPixels(scene.Render());
    vtkDataArray* lightIndex =
      scene.Clusters->GetOutput()->GetFieldData()->GetArray("HighlightLightIndex");
    double range[2];
    lightIndex->GetRange(range);
    EXPECT_EQ(range[1], 1.0) << label << ": a cluster of the second light";
    EXPECT_GT(twoLightPixels, dimmerPixels) << label;
    EXPECT_EQ(scene.Errors->Count, 0) << label;
  }
}

// Visible by default: on a white mesh the automatic highlight colour (the white specular
// colour) would vanish in the brightest tone; a keyline (a dark shade of the tone) outlines
// the pattern there, in colours no tone has. An explicit colour draws no keyline.
TEST(ToonRendering, WhiteMeshShowsItsPatternsWithAKeyline)
{
  for (const bool automatic : { true, false })
  {
    Scene scene({});
    scene.Actor->GetProperty()->SetAmbientColor(1.0, 1.0, 1.0);
    scene.Actor->GetProperty()->SetDiffuseColor(1.0, 1.0, 1.0);
    if (!automatic)
    {
      scene.Mapper->SetHighlightColor(1.0, 1.0, 1.0);
    }
    EXPECT_EQ(scene.Mapper->GetAutomaticHighlightColor(), automatic);
    vtkSmartPointer<vtkImageData> image = scene.Render();
    // The tones: 0.1 + 0.7 x level of white.
    std::vector<int> tones;
    for (double level : { 0.35, 0.675, 1.0 })
    {
      tones.push_back(static_cast<int>(255.0 * (0.1 + 0.7 * level)));
    }
    const auto boxes = ClusterFootprints(scene, 3.0);
    ASSERT_EQ(boxes.size(), 1U);
    std::vector<std::array<int, 2>> keylinePixels;
    std::vector<std::array<int, 2>> patternPixels; // the white pattern, above every tone
    for (int y = 0; y < Height; ++y)
    {
      for (int x = 0; x < Width; ++x)
      {
        const std::array<int, 3> c = Pixel(image, x, y);
        const auto& box = boxes[0];
        if (IsBackground(c) || x < box[0] || x > box[2] || y < box[1] || y > box[3])
        {
          continue;
        }
        int nearest = 255;
        for (int tone : tones)
        {
          nearest = std::min(nearest, std::abs(c[0] - tone));
        }
        if (nearest > 40 && c[0] < tones[0])
        {
          keylinePixels.push_back({ x, y });
        }
        if (c[0] > tones.back() + 30)
        {
          patternPixels.push_back({ x, y });
        }
      }
    }
    const auto keyline = static_cast<int>(keylinePixels.size());
    if (automatic)
    {
      EXPECT_GT(keyline, 40) << "the pattern's keyline, darker than every tone";
      // It outlines the pattern's shapes: it hugs them (the reach is 3.5% of the pattern's
      // side, a few pixels here) and is thinner than what it outlines.
      int hugging = 0;
      for (const auto& k : keylinePixels)
      {
        hugging += std::any_of(patternPixels.begin(), patternPixels.end(),
                     [&](const std::array<int, 2>& q)
                     { return std::abs(q[0] - k[0]) <= 5 && std::abs(q[1] - k[1]) <= 5; })
          ? 1
          : 0;
      }
      EXPECT_GE(hugging, 0.95 * keyline) << "the keyline lies along the pattern";
      EXPECT_LT(keyline, 2 * static_cast<int>(patternPixels.size()))
        << "the keyline is an outline, not an area";
    }
    else
    {
      EXPECT_EQ(keyline, 0) << "an explicit highlight colour draws no keyline";
    }
  }
}

// One light limit, where lights enter: a renderer with nine lights is an error for both the
// filter and the mapper (once), and both use the same first eight.
TEST(ToonRendering, NineLightsAreAnErrorOnceAndTheFirstEightAreDrawn)
{
  Scene scene({});
  std::vector<vtkSmartPointer<vtkLight>> lights;
  for (int l = 0; l < 8; ++l)
  {
    lights.push_back(vtkSmartPointer<vtkLight>::New());
    lights.back()->SetLightTypeToCameraLight();
    lights.back()->SetPosition(std::cos(0.8 * l), std::sin(0.8 * l), 1.5);
    lights.back()->SetIntensity(0.3);
    scene.Renderer->AddLight(lights.back());
  }
  vtkNew<toontest::EventCounter> filterErrors;
  scene.Clusters->AddObserver(vtkCommand::ErrorEvent, filterErrors);
  scene.Render();
  scene.Render();
  EXPECT_EQ(scene.Errors->Count, 1) << scene.Errors->LastMessage;
  EXPECT_NE(scene.Errors->LastMessage.find("at most 8"), std::string::npos)
    << scene.Errors->LastMessage;
  EXPECT_GE(filterErrors->Count, 1);
  EXPECT_NE(filterErrors->LastMessage.find("at most 8"), std::string::npos);
}

namespace
{
/// A gently curved cylindrical patch (radius 4, height 3, 40 degrees around), its axis along
/// y, facing +z: under the key light its highlight is a band along the axis, long and thin.
vtkSmartPointer<vtkPolyData> CylinderPatch()
{
  constexpr int Around = 72;
  constexpr int Along = 120;
  constexpr double Radius = 4.0;
  vtkNew<vtkPoints> points;
  vtkNew<vtkFloatArray> normals;
  normals->SetNumberOfComponents(3);
  for (int j = 0; j <= Along; ++j)
  {
    for (int i = 0; i <= Around; ++i)
    {
      const double theta = vtkMath::RadiansFromDegrees(-20.0 + 40.0 * i / Around);
      points->InsertNextPoint(
        Radius * std::sin(theta), -1.5 + 3.0 * j / Along, Radius * (std::cos(theta) - 1.0));
      normals->InsertNextTuple3(std::sin(theta), 0.0, std::cos(theta));
    }
  }
  vtkNew<vtkCellArray> triangles;
  for (int j = 0; j < Along; ++j)
  {
    for (int i = 0; i < Around; ++i)
    {
      const vtkIdType a = j * (Around + 1) + i;
      const vtkIdType b = a + 1;
      const vtkIdType c = a + Around + 1;
      const vtkIdType d = c + 1;
      const vtkIdType first[3] = { a, b, d };
      const vtkIdType second[3] = { a, d, c };
      triangles->InsertNextCell(3, first);
      triangles->InsertNextCell(3, second);
    }
  }
  auto patch = vtkSmartPointer<vtkPolyData>::New();
  patch->SetPoints(points);
  patch->SetPolys(triangles);
  patch->GetPointData()->SetNormals(normals);
  return patch;
}

/// How many of the star's five arm tips (at 0.33 of the texture from its centre, the first
/// arm along the projector's up vector) show the highlight colour, each looked for in the
/// 3 x 3 pixels around the tip's screen position; the projector of the largest cluster by
/// default.
int VisibleStarTips(Scene& scene, vtkImageData* image, vtkIdType projector = -1)
{
  vtkFieldData* fd = scene.Projectors->GetOutput()->GetFieldData();
  const ProjectorSquare square(fd, projector >= 0 ? projector : LargestCluster(fd));
  vtkNew<vtkCoordinate> coordinate;
  coordinate->SetCoordinateSystemToWorld();
  int visible = 0;
  for (int arm = 0; arm < 5; ++arm)
  {
    const double angle = vtkMath::Pi() / 2.0 + arm * 2.0 * vtkMath::Pi() / 5.0;
    // Texture offset 0.33 of the whole width: 0.66 of the half-size.
    const std::array<double, 3> tip = square.At(0.66 * std::cos(angle), 0.66 * std::sin(angle));
    coordinate->SetValue(tip.data());
    const int* display = coordinate->GetComputedDisplayValue(scene.Renderer);
    bool found = false;
    for (int dy = -1; dy <= 1 && !found; ++dy)
    {
      for (int dx = -1; dx <= 1 && !found; ++dx)
      {
        const int x = std::clamp(display[0] + dx, 0, Width - 1);
        const int y = std::clamp(display[1] + dy, 0, Height - 1);
        found = IsHighlight(Pixel(image, x, y));
      }
    }
    visible += found ? 1 : 0;
  }
  return visible;
}
}

TEST(ToonRendering, WholeStarOnAnElongatedHighlightUnlessClipped)
{
  // Contain (the default) and Cover, each with the pattern clipped to the highlight mask
  // (the paper) and drawn whole: a thin band along the patch shows all five arms of the star
  // except when a star as large as the band is long (Cover) is clipped to it.
  struct Case
  {
    int Fit;
    bool Clip;
    double Scale;
    int Tips; // how many of the five tips show; -1: at most two (the mask cuts the others)
    const char* Name;
  };
  // Cover's star is scaled down to stay on the patch.
  const Case cases[] = { { vtkHighlightProjectorFilter::Contain, false, 1.0, 5, "contain" },
    { vtkHighlightProjectorFilter::Cover, false, 0.5, 5, "cover" },
    { vtkHighlightProjectorFilter::Cover, true, 0.5, -1, "cover-clip" } };
  SceneOptions options;
  options.SpecularThreshold = 1.1; // the shiny peak of a specular power of 200 only
  options.SpecularPower = 200.0;
  for (const Case& c : cases)
  {
    Scene scene(options, CylinderPatch());
    // A parallel view and a light from the front: the highlight runs down the middle of the
    // patch, its whole height.
    scene.Renderer->GetActiveCamera()->ParallelProjectionOn();
    scene.Renderer->GetActiveCamera()->SetParallelScale(1.7);
    scene.Light->SetPosition(-0.2, 0.0, 2.0);
    // A still: the projector where the construction puts it, not smoothed from the
    // perspective view the scene was made with.
    scene.Projectors->SetTemporalCoherence(false);
    scene.Projectors->SetPatternFit(c.Fit);
    scene.Projectors->SetClipPatternToHighlight(c.Clip);
    scene.Projectors->SetPatternScale(c.Scale);
    vtkSmartPointer<vtkImageData> image = scene.Render();
    const std::string file =
      std::string(TOONHIGHLIGHTS_TEST_OUTPUT_DIR) + "/elongated-" + c.Name + ".png";
    vtkNew<vtkPNGWriter> writer;
    writer->SetInputData(image);
    writer->SetFileName(file.c_str());
    writer->Write();
    ASSERT_EQ(scene.Clusters->GetNumberOfClusters(), 1) << c.Name << " (picture: " << file << ")";
    // The band is elongated: its projector's anisotropy is far from round.
    const int tips = VisibleStarTips(scene, image);
    if (c.Tips >= 0)
    {
      EXPECT_EQ(tips, c.Tips) << c.Name << " (picture: " << file << ")";
    }
    else
    {
      EXPECT_LE(tips, 2) << c.Name << ": the mask should cut the arms across the band (" << file
                         << ")";
    }
  }
}

// A script's first picture after vtkRenderer::ResetCamera (which runs the pipeline for the
// bounds, with the camera of before): the executions before the view's first frame do not
// count as frames, so the first picture's projectors are those of its own view: the
// construction alone (to 1e-9: the camera turned away and back differs in its last bits),
// every pattern opaque (they were smoothed from the other camera and faded in from it). After the
// first frame, the executions are frames again.
TEST(ToonRendering, ExecutionsBeforeTheFirstFrameAreNotFrames)
{
  SceneOptions options;
  options.Mesh = "cow";
  // (OBB would reuse or refine the unseen executions' boxes: an up vector within a degree
  // of the optimizer's, not the same bits.)
  options.UpMode = vtkHighlightProjectorFilter::MinRectangle;
  Scene scene(options);
  vtkCamera* camera = scene.Renderer->GetActiveCamera();
  camera->Azimuth(-50.0); // the camera the pipeline sees first
  scene.Projectors->Update();
  camera->Azimuth(50.0);
  scene.Projectors->Update(); // ResetCameraClippingRange and the like: another unseen one
  camera->Azimuth(3.0);
  scene.Render();
  vtkFieldData* shown = scene.Projectors->GetOutput()->GetFieldData();
  ASSERT_NE(shown->GetArray("HighlightViewRendered"), nullptr);
  EXPECT_EQ(shown->GetArray("HighlightViewRendered")->GetTuple1(0), 0.0);
  // The same view from a fresh pipeline, without coherence: the construction alone.
  Scene fresh(options);
  fresh.Renderer->GetActiveCamera()->Azimuth(3.0);
  fresh.Projectors->SetTemporalCoherence(false);
  fresh.Render();
  vtkFieldData* alone = fresh.Projectors->GetOutput()->GetFieldData();
  vtkDataArray* opacity = shown->GetArray("HighlightPatternOpacity");
  ASSERT_EQ(
    opacity->GetNumberOfTuples(), alone->GetArray("HighlightPatternOpacity")->GetNumberOfTuples());
  ASSERT_GT(opacity->GetNumberOfTuples(), 0);
  for (const char* name : { "HighlightProjectorMatrix", "HighlightPatternOpacity" })
  {
    vtkDataArray* a = shown->GetArray(name);
    vtkDataArray* b = alone->GetArray(name);
    for (vtkIdType i = 0; i < a->GetNumberOfValues(); ++i)
    {
      ASSERT_NEAR(a->GetComponent(i / a->GetNumberOfComponents(),
                    static_cast<int>(i % a->GetNumberOfComponents())),
        b->GetComponent(
          i / b->GetNumberOfComponents(), static_cast<int>(i % b->GetNumberOfComponents())),
        1e-9)
        << name << " " << i;
    }
  }
  for (vtkIdType c = 0; c < opacity->GetNumberOfTuples(); ++c)
  {
    EXPECT_TRUE(opacity->GetTuple1(c) == 0.0 || opacity->GetTuple1(c) == 1.0) << c;
  }
  // The next frames follow the first: a camera step smooths from it (no jump to the
  // construction), and the view now counts as rendered.
  camera->Azimuth(10.0);
  scene.Render();
  vtkFieldData* next = scene.Projectors->GetOutput()->GetFieldData();
  EXPECT_EQ(next->GetArray("HighlightViewRendered")->GetTuple1(0), 1.0);
  bool fading = false;
  vtkDataArray* after = next->GetArray("HighlightPatternOpacity");
  for (vtkIdType c = 0; c < after->GetNumberOfTuples(); ++c)
  {
    fading = fading || (after->GetTuple1(c) > 0.0 && after->GetTuple1(c) < 1.0);
  }
  EXPECT_TRUE(fading) << "a 10 degree step starts some fade: the frames are followed again";
}

// MinimumPatternSupport by hand: the patch spans 2 x 4 sin(20 deg) = 2.74 across and 3 along,
// its highlight centred; a pattern P across drawn whole needs 90% of its central disc of
// radius 0.35 P on the surface: P = 4 (radius 1.4, a sliver past the sides) fits, P = 5
// (radius 1.75: the disc holds 9.6, the patch at most 8.2 of it, 85%) does not, unless the
// check is off. The picture agrees: no highlight colour when the pattern is hidden. The patch
// is finer than the support raster (a footprint of thousands of points), so both ways through
// the check run: P = 4 is decided by the seed polygons alone (those around the point nearest
// each raster cell's centre), P = 5 by the scan of every polygon after them.
TEST(ToonRendering, APatternIsShownOnlyWhereTheSurfaceHoldsItWhole)
{
  SceneOptions options;
  options.SpecularThreshold = 1.1;
  options.SpecularPower = 200.0;
  struct Case
  {
    double Size;
    double Support;
    bool Shown;
  };
  for (const Case& c : { Case{ 4.0, 0.9, true }, Case{ 5.0, 0.9, false }, Case{ 5.0, 0.0, true } })
  {
    Scene scene(options, CylinderPatch());
    scene.Renderer->GetActiveCamera()->ParallelProjectionOn();
    scene.Renderer->GetActiveCamera()->SetParallelScale(3.0);
    scene.Light->SetPosition(0.0, 0.0, 2.0);
    scene.Projectors->SetTemporalCoherence(false);
    scene.Projectors->SetPatternFitToWorldSize();
    scene.Projectors->SetPatternSize(c.Size);
    scene.Projectors->SetMinimumPatternSupport(c.Support);
    vtkSmartPointer<vtkImageData> image = scene.Render();
    ASSERT_EQ(scene.Clusters->GetNumberOfClusters(), 1);
    vtkFieldData* fd = scene.Projectors->GetOutput()->GetFieldData();
    EXPECT_EQ(fd->GetArray("HighlightPatternOpacity")->GetTuple1(0) > 0.0, c.Shown)
      << "size " << c.Size << ", support " << c.Support;
    const int lit = HighlightPixels(image);
    EXPECT_EQ(lit > 0, c.Shown) << lit << " highlight pixels, size " << c.Size;
  }
}

namespace
{
/// The share of the central disc (radius 0.35 of the texture) of projector `c` in `fd` that
/// lies over `mesh`: points of the plane through its centre normal to its look, kept where
/// HighlightProjectorMatrix puts them in the disc, each cast along the look onto the mesh.
double RayCastSupport(vtkFieldData* fd, vtkIdType c, vtkPolyData* mesh)
{
  vtkNew<vtkCellLocator> locator;
  locator->SetDataSet(mesh);
  locator->BuildLocator();
  double center[3];
  double look[3];
  double up[3];
  double right[3];
  double m[16];
  fd->GetArray("HighlightProjectorCenter")->GetTuple(c, center);
  fd->GetArray("HighlightProjectorLook")->GetTuple(c, look);
  fd->GetArray("HighlightProjectorUp")->GetTuple(c, up);
  fd->GetArray("HighlightProjectorRight")->GetTuple(c, right);
  fd->GetArray("HighlightProjectorMatrix")->GetTuple(c, m);
  const double extent = fd->GetArray("HighlightProjectorExtent")->GetTuple1(c);
  int inDisc = 0;
  int held = 0;
  constexpr int Steps = 60;
  for (int j = 0; j < Steps; ++j)
  {
    for (int i = 0; i < Steps; ++i)
    {
      const double a = extent * (2.0 * (i + 0.5) / Steps - 1.0);
      const double b = extent * (2.0 * (j + 0.5) / Steps - 1.0);
      double q[3];
      for (int k = 0; k < 3; ++k)
      {
        q[k] = center[k] + a * right[k] + b * up[k];
      }
      const std::array<double, 2> st = toontest::TextureCoordinates(m, q);
      if ((st[0] - 0.5) * (st[0] - 0.5) + (st[1] - 0.5) * (st[1] - 0.5) > 0.35 * 0.35)
      {
        continue;
      }
      ++inDisc;
      double from[3];
      double to[3];
      for (int k = 0; k < 3; ++k)
      {
        from[k] = q[k] - 10.0 * look[k];
        to[k] = q[k] + 10.0 * look[k];
      }
      double t = 0.0;
      double x[3];
      double pcoords[3];
      int sub = 0;
      held += locator->IntersectWithLine(from, to, 1e-9, t, x, pcoords, sub) != 0 ? 1 : 0;
    }
  }
  return inDisc > 0 ? static_cast<double>(held) / inDisc : 0.0;
}
}

// SupportShift against a ray-cast oracle: the highlight's band lies 0.54 from the patch's
// side (the light puts it at 12 degrees round the cylinder), a pattern 2.4 across has a disc
// of radius 0.84 there, 0.30 of it past the side: about 88% of the disc on the surface, short
// of 0.9. Kept at P_m (SupportShift 0) it is hidden; by default it moves inward by at most
// 0.125 of its width (0.3) to where the oracle finds at least 90% of its disc over the
// mesh, and shows. A pattern that fits already (2.0 across) does not move.
TEST(ToonRendering, APatternShortOfSupportMovesToWhereTheSurfaceHoldsIt)
{
  SceneOptions options;
  options.SpecularThreshold = 1.1;
  options.SpecularPower = 200.0;
  struct Case
  {
    double Size;
    double Shift;
    bool Shown;
    bool Moved;
  };
  std::array<double, 3> still{ 0.0, 0.0, 0.0 };
  for (const Case& c : { Case{ 2.4, 0.0, false, false }, Case{ 2.4, 0.125, true, true },
         Case{ 2.0, 0.125, true, false } })
  {
    vtkSmartPointer<vtkPolyData> patch = CylinderPatch();
    Scene scene(options, patch);
    scene.Renderer->GetActiveCamera()->ParallelProjectionOn();
    scene.Renderer->GetActiveCamera()->SetParallelScale(2.0);
    const double angle = vtkMath::RadiansFromDegrees(24.0);
    scene.Light->SetPosition(2.0 * std::sin(angle), 0.0, 2.0 * std::cos(angle));
    scene.Projectors->SetTemporalCoherence(false);
    scene.Projectors->SetPatternFitToWorldSize();
    scene.Projectors->SetPatternSize(c.Size);
    scene.Projectors->SetSupportShift(c.Shift);
    vtkSmartPointer<vtkImageData> image = scene.Render();
    ASSERT_EQ(scene.Clusters->GetNumberOfClusters(), 1);
    vtkFieldData* fd = scene.Projectors->GetOutput()->GetFieldData();
    const bool shown = fd->GetArray("HighlightPatternOpacity")->GetTuple1(0) > 0.0;
    EXPECT_EQ(shown, c.Shown) << "size " << c.Size << ", shift " << c.Shift;
    EXPECT_EQ(scene.Projectors->GetNumberOfShiftedPatterns(), c.Moved ? 1 : 0) << c.Size;
    std::array<double, 3> at{};
    fd->GetArray("HighlightProjectorCenter")->GetTuple(0, at.data());
    const double support = RayCastSupport(fd, 0, patch);
    if (c.Shift == 0.0)
    {
      // The oracle agrees that the pattern is short at P_m, near the band's 12 degrees.
      EXPECT_LT(support, 0.9);
      EXPECT_GT(support, 0.8);
      EXPECT_NEAR(at[0], 4.0 * std::sin(vtkMath::RadiansFromDegrees(12.0)), 0.1);
      still = at;
    }
    else if (c.Moved)
    {
      EXPECT_GE(support, 0.9) << "the oracle's share where the pattern moved";
      const double moved = std::hypot(at[0] - still[0], at[1] - still[1]);
      EXPECT_LT(at[0], still[0]) << "inward, away from the side at x = 1.37";
      EXPECT_GT(moved, 0.0);
      EXPECT_LE(moved, 0.125 * c.Size * std::sqrt(2.0) + 1e-9);
    }
    else
    {
      EXPECT_GE(support, 0.9);
      EXPECT_NEAR(at[0], still[0], 1e-9) << "a pattern the surface holds stays at P_m";
    }
    const int lit = HighlightPixels(image);
    EXPECT_EQ(lit > 0, c.Shown) << lit << " highlight pixels, size " << c.Size;
  }
}

// SplitElongated and the artist's rotation, in image space: on the band along the cylinder
// patch, split, every piece shows a whole star (all five tips where its own projector puts
// them); turned by 36 degrees, the tips move to where the unturned star had its gaps.
TEST(ToonRendering, SplitBandShowsAWholeStarPerPieceAndRotationTurnsIt)
{
  SceneOptions options;
  options.SpecularThreshold = 1.1;
  options.SpecularPower = 200.0;
  struct Case
  {
    bool Split;
    double Rotation;
    const char* Name;
  };
  for (const Case& c : { Case{ true, 0.0, "split" }, Case{ false, 36.0, "rotated" } })
  {
    Scene scene(options, CylinderPatch());
    scene.Renderer->GetActiveCamera()->ParallelProjectionOn();
    scene.Renderer->GetActiveCamera()->SetParallelScale(1.7);
    scene.Light->SetPosition(-0.2, 0.0, 2.0);
    scene.Projectors->SetTemporalCoherence(false);
    scene.Projectors->SetSplitElongated(c.Split);
    scene.Projectors->SetMaximumSplit(3);
    scene.Projectors->SetPatternRotation(c.Rotation);
    vtkSmartPointer<vtkImageData> image = scene.Render();
    const std::string file =
      std::string(TOONHIGHLIGHTS_TEST_OUTPUT_DIR) + "/elongated-" + c.Name + ".png";
    vtkNew<vtkPNGWriter> writer;
    writer->SetInputData(image);
    writer->SetFileName(file.c_str());
    writer->Write();
    ASSERT_EQ(scene.Clusters->GetNumberOfClusters(), 1) << c.Name;
    vtkFieldData* fd = scene.Projectors->GetOutput()->GetFieldData();
    vtkDataArray* parents = fd->GetArray("HighlightProjectorParent");
    ASSERT_NE(parents, nullptr);
    const vtkIdType projectors = parents->GetNumberOfTuples();
    EXPECT_EQ(projectors, c.Split ? 3 : 1) << c.Name << " (picture: " << file << ")";
    for (vtkIdType p = 0; p < projectors; ++p)
    {
      EXPECT_EQ(parents->GetTuple1(p), 0.0);
      EXPECT_EQ(VisibleStarTips(scene, image, p), 5)
        << c.Name << ": piece " << p << " (picture: " << file << ")";
    }
    if (!c.Split)
    {
      // Where the unturned star's tips would be, half-way between the turned one's arms:
      // the star's gaps (at most one tip's 3 x 3 search may graze an arm's edge).
      scene.Projectors->SetPatternRotation(0.0);
      scene.Projectors->Update();
      EXPECT_LE(VisibleStarTips(scene, image, 0), 1) << "the turned star's gaps (" << file << ")";
    }
  }
}

namespace
{
/// Pixels of `image` farther than 2 in some channel from every colour of `palette`'s
/// pixels (the flat colours of a hard-edged picture of the same scene).
int PixelsOffThePalette(vtkImageData* palette, vtkImageData* image)
{
  std::set<std::array<int, 3>> colours;
  for (int y = 0; y < Height; ++y)
  {
    for (int x = 0; x < Width; ++x)
    {
      colours.insert(Pixel(palette, x, y));
    }
  }
  int off = 0;
  for (int y = 0; y < Height; ++y)
  {
    for (int x = 0; x < Width; ++x)
    {
      const std::array<int, 3> c = Pixel(image, x, y);
      const bool near = std::any_of(colours.begin(), colours.end(),
        [&](const std::array<int, 3>& p) {
          return std::abs(p[0] - c[0]) <= 2 && std::abs(p[1] - c[1]) <= 2 &&
            std::abs(p[2] - c[2]) <= 2;
        });
      off += near ? 0 : 1;
    }
  }
  return off;
}

/// Mean absolute difference per channel between `image` (Width x Height) and `large`
/// (4 Width x 4 Height) averaged down over 4 x 4 blocks, the supersampled reference, over
/// the pixels inside the surface (no background in the block or next to it: the mesh's own
/// silhouette is not antialiased by the toon shader).
double DistanceToSupersampled(vtkImageData* image, vtkImageData* large)
{
  double sum = 0.0;
  int counted = 0;
  for (int y = 1; y + 1 < Height; ++y)
  {
    for (int x = 1; x + 1 < Width; ++x)
    {
      bool inside = true;
      for (int dy = -4; dy < 8 && inside; ++dy)
      {
        for (int dx = -4; dx < 8 && inside; ++dx)
        {
          inside = !IsBackground(Pixel(large, 4 * x + dx, 4 * y + dy));
        }
      }
      if (!inside)
      {
        continue;
      }
      ++counted;
      const std::array<int, 3> c = Pixel(image, x, y);
      for (int k = 0; k < 3; ++k)
      {
        double mean = 0.0;
        for (int dy = 0; dy < 4; ++dy)
        {
          for (int dx = 0; dx < 4; ++dx)
          {
            mean += Pixel(large, 4 * x + dx, 4 * y + dy)[static_cast<std::size_t>(k)];
          }
        }
        sum += std::abs(mean / 16.0 - c[static_cast<std::size_t>(k)]);
      }
    }
  }
  return counted > 0 ? sum / (3.0 * counted) : 0.0;
}
}

TEST(ToonRendering, SoftEdgesRampWithSoftnessAndAntialias)
{
  // Plain highlights on the sphere, both masks: Softness 0 is the hard picture (the
  // baselines above); above 0 the mask's and the tones' edges take colours between the
  // flat ones, over a width that grows with the softness.
  for (int mask : { vtkToonPolyDataMapper::VertexMask, vtkToonPolyDataMapper::FragmentMask })
  {
    SceneOptions options;
    options.Pattern = "";
    options.MaskMode = mask;
    Scene scene(options);
    vtkSmartPointer<vtkImageData> hard = scene.Render();
    std::vector<int> off;
    for (double softness : { 0.0, 0.2, 1.0 })
    {
      scene.Mapper->SetSoftness(softness);
      vtkSmartPointer<vtkImageData> image = scene.Render();
      off.push_back(PixelsOffThePalette(hard, image));
    }
    EXPECT_EQ(off[0], 0) << "mask " << mask;
    EXPECT_GT(off[1], 0) << "mask " << mask;
    EXPECT_GT(off[2], 2 * off[1]) << "mask " << mask << ": the ramp does not widen";
    EXPECT_EQ(scene.Errors->Count, 0) << scene.Errors->LastMessage;
  }

  // Antialiasing on a thin slanted band (the patch's highlight, the view rolled by 20
  // degrees): the smallest softness brings the picture closer to the 4 x 4 supersampled hard
  // picture than the hard one is (the stairs are gone).
  SceneOptions options;
  options.Pattern = "";
  options.MaskMode = vtkToonPolyDataMapper::FragmentMask;
  options.SpecularThreshold = 1.1;
  options.SpecularPower = 200.0;
  Scene scene(options, CylinderPatch());
  vtkCamera* camera = scene.Renderer->GetActiveCamera();
  camera->ParallelProjectionOn();
  camera->SetParallelScale(1.7);
  camera->Roll(20.0);
  scene.Light->SetPosition(-0.2, 0.0, 2.0);
  vtkSmartPointer<vtkImageData> hard = scene.Render();
  scene.Mapper->SetSoftness(1e-4); // the antialiasing ramp alone: about a pixel
  vtkSmartPointer<vtkImageData> soft = scene.Render();
  scene.Mapper->SetSoftness(0.0);
  scene.Window->SetSize(4 * Width, 4 * Height);
  scene.Render(); // the first frame after a resize may read back a stale framebuffer
  vtkSmartPointer<vtkImageData> large = scene.Render();
  scene.Window->SetSize(Width, Height);
  scene.Mapper->SetSoftness(1e-4);
  const double hardDistance = DistanceToSupersampled(hard, large);
  const double softDistance = DistanceToSupersampled(soft, large);
  EXPECT_LT(softDistance, 0.8 * hardDistance)
    << "soft " << softDistance << " hard " << hardDistance;
  // A value outside [0, 1] is an error and leaves the softness as it was.
  scene.Mapper->SetSoftness(2.0);
  EXPECT_EQ(scene.Mapper->GetSoftness(), 1e-4);
  EXPECT_GE(scene.Errors->Count, 1);
  EXPECT_NE(scene.Errors->LastMessage.find("Softness"), std::string::npos);
}
