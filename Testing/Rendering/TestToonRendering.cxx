// SPDX-License-Identifier: BSD-3-Clause
// Regression images of vtkToonPolyDataMapper (baselines in Testing/Baseline/, compared with
// vtkTesting), and quantitative checks that fail when the effect is wrong.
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
#include "vtkCommand.h"
#include "vtkCoordinate.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkImageData.h"
#include "vtkLight.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOutputWindow.h"
#include "vtkPNGWriter.h"
#include "vtkPlaneSource.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkPolyDataNormals.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkStringOutputWindow.h"
#include "vtkTesting.h"
#include "vtkUnsignedCharArray.h"
#include "vtkWindowToImageFilter.h"
#include "vtk_glew.h"

#include <gtest/gtest.h>

#include <array>
#include <cstdlib>
#include <set>

namespace
{
constexpr int Width = 320;
constexpr int Height = 320;
const double Background[3] = { 0.16, 0.18, 0.25 };

/// Counts errors raised by an object.
class ErrorCounter : public vtkCommand
{
public:
  static ErrorCounter* New() { return new ErrorCounter; }
  void Execute(vtkObject*, unsigned long, void* data) override
  {
    ++this->Count;
    this->Last = data ? static_cast<const char*>(data) : "";
  }
  int Count = 0;
  std::string Last;
};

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
  vtkNew<ErrorCounter> Errors;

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
    this->Light = toonscene::MakeKeyLight(camera);
    this->Renderer->AddLight(this->Light);

    this->Clusters->SetInputData(input);
    this->Clusters->SetCamera(camera);
    this->Clusters->SetLight(this->Light);
    this->Mapper->SetLight(this->Light);
    this->Clusters->SetProp3D(this->Actor);
    this->Clusters->SetSpecularThreshold(options.SpecularThreshold);
    this->Clusters->SetSpecularPower(options.SpecularPower);
    if (options.SecondLight)
    {
      vtkNew<vtkLight> second;
      second->SetFocalPoint(camera->GetFocalPoint());
      const double* p = camera->GetPosition();
      const double* f = camera->GetFocalPoint();
      // In this scene's camera frame (looking down -z, up +y): from (1.2, -0.8, 1).
      const double distance = std::sqrt(vtkMath::Distance2BetweenPoints(p, f));
      second->SetPosition(f[0] + 1.2 * distance, f[1] - 0.8 * distance, f[2] + distance);
      this->Renderer->AddLight(second);
      this->Clusters->AddLight(second);
      this->Mapper->AddLight(second);
    }
    this->Projectors->SetInputConnection(this->Clusters->GetOutputPort());
    this->Projectors->SetUpVectorMode(options.UpMode);
    this->Projectors->SetPatternScale(options.PatternScale);
    this->Mapper->SetInputConnection(this->Projectors->GetOutputPort());
    this->Mapper->AddObserver(vtkCommand::ErrorEvent, this->Errors);
    this->Mapper->GetShading()->AddObserver(vtkCommand::ErrorEvent, this->Errors);
    this->Mapper->SetPattern(options.Pattern);

    this->Mapper->SetMaterial(this->Clusters->GetAmbient(), this->Clusters->GetDiffuse(),
      this->Clusters->GetSpecular(), this->Clusters->GetSpecularPower());
    this->Mapper->SetSpecularThreshold(options.SpecularThreshold);
    this->Mapper->SetMaskMode(options.MaskMode);
    this->Mapper->SetHighlights(options.Highlights);
    this->Actor->SetMapper(this->Mapper);
    this->Actor->GetProperty()->SetDiffuseColor(0.95, 0.45, 0.2);
    this->Renderer->AddActor(this->Actor);
    this->Renderer->ResetCameraClippingRange();
  }

  /// Renders and returns the RGB pixels; fails the test on an OpenGL error.
  vtkSmartPointer<vtkImageData> Render()
  {
    this->Window->Render();
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
    vtkNew<vtkWindowToImageFilter> grab;
    grab->SetInput(this->Window);
    grab->SetInputBufferTypeToRGB();
    grab->ReadFrontBufferOff();
    grab->Update();
    auto image = vtkSmartPointer<vtkImageData>::New();
    image->DeepCopy(grab->GetOutput());
    return image;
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
    vtkNew<vtkTesting> testing;
    testing->AddArgument("-V");
    testing->AddArgument(baseline.c_str());
    testing->AddArgument("-T");
    testing->AddArgument(TOONHIGHLIGHTS_TEST_OUTPUT_DIR);
    testing->SetRenderWindow(this->Window);
    EXPECT_EQ(testing->RegressionTest(0.05), vtkTesting::PASSED)
      << name << ": differs from " << baseline << " (see " << TOONHIGHLIGHTS_TEST_OUTPUT_DIR
      << " for the .diff.png)";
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

/// Screen boxes (x0, y0, x1, y1) of each cluster's vertices, widened by `pad` pixels.
std::vector<std::array<double, 4>> ClusterFootprints(Scene& scene, double pad)
{
  vtkPolyData* out = scene.Projectors->GetOutput();
  vtkDataArray* ids = out->GetPointData()->GetArray("HighlightClusterId");
  const vtkIdType k = scene.Clusters->GetNumberOfClusters();
  std::vector<std::array<double, 4>> boxes(
    static_cast<std::size_t>(k), std::array<double, 4>{ 1e9, 1e9, -1e9, -1e9 });
  vtkNew<vtkCoordinate> coordinate;
  coordinate->SetCoordinateSystemToWorld();
  for (vtkIdType p = 0; p < out->GetNumberOfPoints(); ++p)
  {
    const auto c = static_cast<vtkIdType>(ids->GetTuple1(p));
    if (c < 0)
    {
      continue;
    }
    coordinate->SetValue(out->GetPoint(p));
    const double* display = coordinate->GetComputedDoubleDisplayValue(scene.Renderer);
    auto& box = boxes[static_cast<std::size_t>(c)];
    box = { std::min(box[0], display[0] - pad), std::min(box[1], display[1] - pad),
      std::max(box[2], display[0] + pad), std::max(box[3], display[1] + pad) };
  }
  return boxes;
}

/// Highlight pixels outside every cluster's footprint, and clusters with none inside.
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
  vtkDataArray* counts =
    scene.Clusters->GetOutput()->GetFieldData()->GetArray("HighlightVertexCount");
  vtkIdType biggest = 0;
  for (vtkIdType c = 1; c < counts->GetNumberOfTuples(); ++c)
  {
    biggest = counts->GetTuple1(c) > counts->GetTuple1(biggest) ? c : biggest;
  }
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
          EXPECT_EQ(scene.Mapper->GetShaderBuildCount(), 1);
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
  EXPECT_NE(scene.Errors->Last.find("/no/such/pattern.png"), std::string::npos);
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
    { "toon diffuse", "toonLN", false, vtkToonShading::VTKShadingFallback },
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
    EXPECT_NE(scene.Errors->Last.find("compile"), std::string::npos) << breakage.Name;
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
