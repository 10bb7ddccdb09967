// SPDX-License-Identifier: BSD-3-Clause
// vtkHighlightClusterFilter as a VTK filter: view inputs, pipeline behaviour, bad input.
#include "FilterTestUtilities.h"
#include "ToonScene.h"
#include "vtkHighlightClusterFilter.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkLightKit.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPlaneSource.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"
#include "vtkSphereSource.h"
#include "vtkStripper.h"
#include "vtkTransform.h"
#include "vtkTransformPolyDataFilter.h"
#include "vtkTriangleFilter.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <sstream>

namespace
{
vtkSmartPointer<vtkCamera> FrontCamera()
{
  auto camera = vtkSmartPointer<vtkCamera>::New();
  camera->SetPosition(0.0, 0.0, 5.0);
  camera->SetFocalPoint(0.0, 0.0, 0.0);
  camera->SetViewUp(0.0, 1.0, 0.0);
  return camera;
}

/// Runs a filter on `mesh` in a renderer with a headlight, on an actor with the shiny toon
/// material (ka 0.1, kd 0.7, ks 0.5, n 40) and specular threshold 1 (only the specular lobe
/// reaches it), and counts the errors raised.
struct FilterRun
{
  vtkNew<vtkHighlightClusterFilter> Filter;
  vtkNew<toontest::EventCounter> Errors;
  vtkSmartPointer<vtkCamera> Camera = FrontCamera();
  vtkSmartPointer<vtkRenderer> Renderer = toonscene::MakeRenderer(Camera);
  vtkSmartPointer<vtkActor> Actor = toonscene::MakeActor();

  explicit FilterRun(vtkPolyData* mesh)
  {
    this->Filter->SetInputData(mesh);
    this->Filter->SetRenderer(this->Renderer);
    this->Filter->SetProp3D(this->Actor);
    this->Filter->SetSpecularThreshold(1.0);
    this->Filter->AddObserver(vtkCommand::ErrorEvent, this->Errors);
  }
  /// `light` becomes the renderer's only light.
  void SetLight(vtkLight* light)
  {
    this->Renderer->RemoveAllLights();
    this->Renderer->AddLight(light);
  }
  void SetCamera(vtkCamera* camera)
  {
    this->Camera = camera;
    this->Renderer->SetActiveCamera(camera);
  }
  vtkPolyData* Output()
  {
    this->Filter->Update();
    return this->Filter->GetOutput();
  }
};

vtkDataArray* PointArray(vtkPolyData* data, const char* name)
{
  return data->GetPointData()->GetArray(name);
}

/// The sphere with its first few points or normals replaced by NaN / Inf.
vtkSmartPointer<vtkPolyData> Poisoned(bool points)
{
  vtkSmartPointer<vtkPolyData> sphere = toonscene::MakeSphere(4);
  auto copy = vtkSmartPointer<vtkPolyData>::New();
  copy->DeepCopy(sphere);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  for (vtkIdType p = 0; p < copy->GetNumberOfPoints(); p += 7)
  {
    const double bad[3] = { (p % 2) ? nan : inf, 0.0, 0.0 };
    if (points)
    {
      copy->GetPoints()->SetPoint(p, bad);
    }
    else
    {
      copy->GetPointData()->GetNormals()->SetTuple(p, bad);
    }
  }
  return copy;
}
}

TEST(ClusterFilter, OutputArraysAndFieldData)
{
  vtkSmartPointer<vtkPolyData> sphere = toonscene::MakeSphere(4);
  FilterRun run(sphere);
  vtkPolyData* out = run.Output();
  EXPECT_EQ(run.Errors->Count, 0);
  ASSERT_EQ(out->GetNumberOfPoints(), sphere->GetNumberOfPoints());
  ASSERT_NE(PointArray(out, "ToonIntensity"), nullptr);
  EXPECT_EQ(PointArray(out, "ToonIntensity")->GetDataType(), VTK_FLOAT);
  EXPECT_EQ(PointArray(out, "ToonLabel")->GetDataType(), VTK_UNSIGNED_CHAR);
  EXPECT_EQ(PointArray(out, "HighlightClusterId")->GetDataType(), VTK_INT);
  // A headlight on the unit sphere: one highlight facing the camera.
  ASSERT_EQ(run.Filter->GetNumberOfClusters(), 1);
  vtkFieldData* fd = out->GetFieldData();
  for (const char* name : { "HighlightVertexCount", "HighlightCenter", "HighlightMeanNormal",
         "HighlightPeakIntensity", "HighlightPeakPointId" })
  {
    ASSERT_NE(fd->GetArray(name), nullptr) << name;
    EXPECT_EQ(fd->GetArray(name)->GetNumberOfTuples(), 1) << name;
  }
  const double* normal = fd->GetArray("HighlightMeanNormal")->GetTuple3(0);
  EXPECT_NEAR(normal[2], 1.0, 1e-3);
  EXPECT_NEAR(vtkMath::Norm(normal), 1.0, 1e-12);
  // Peak by hand: the vertex facing the camera gets 0.1 + 0.7 + 0.5 up to the mesh's
  // sampling and the perspective eye.
  EXPECT_NEAR(fd->GetArray("HighlightPeakIntensity")->GetTuple1(0), 1.3, 5e-3);
  // The vertex count equals the number of points labelled specular.
  int specular = 0;
  for (vtkIdType p = 0; p < out->GetNumberOfPoints(); ++p)
  {
    specular += PointArray(out, "ToonLabel")->GetTuple1(p) == 2.0 ? 1 : 0;
  }
  EXPECT_EQ(fd->GetArray("HighlightVertexCount")->GetTuple1(0), specular);
  std::ostringstream printed;
  run.Filter->Print(printed);
  for (const char* property :
    { "Renderer", "Camera", "Prop3D", "BrightThreshold", "SpecularThreshold", "SearchMode",
      "SampleFraction", "RandomSeed", "FrameCoherence", "DeferDistributedExecution" })
  {
    EXPECT_NE(printed.str().find(property), std::string::npos) << property;
  }
}

TEST(ClusterFilter, PipelineExecutesOnlyWhenSomethingChanged)
{
  vtkSmartPointer<vtkPolyData> sphere = toonscene::MakeSphere(3);
  FilterRun run(sphere);
  vtkNew<vtkLight> light;
  light->SetPosition(1.0, 1.0, 5.0);
  run.SetLight(light);
  vtkActor* actor = run.Actor;
  vtkNew<toontest::EventCounter> executions;
  run.Filter->AddObserver(vtkCommand::StartEvent, executions);
  run.Output();
  run.Output();
  EXPECT_EQ(executions->Count, 1);
  vtkDataArray* intensity = PointArray(run.Filter->GetOutput(), "ToonIntensity");
  run.Camera->Azimuth(10.0);
  run.Output();
  EXPECT_EQ(executions->Count, 2);
  // A camera move reuses the output arrays (no allocation proportional to the mesh).
  EXPECT_EQ(PointArray(run.Filter->GetOutput(), "ToonIntensity"), intensity);
  light->SetIntensity(0.9);
  run.Output();
  EXPECT_EQ(executions->Count, 3);
  actor->RotateX(5.0);
  run.Output();
  EXPECT_EQ(executions->Count, 4);
  run.Filter->SetSpecularThreshold(run.Filter->GetSpecularThreshold()); // same value
  run.Output();
  EXPECT_EQ(executions->Count, 4);
  run.Filter->SetSpecularThreshold(0.95);
  run.Output();
  EXPECT_EQ(executions->Count, 5);
  // What Eq. (1) does not read leaves the output alone: the actor's colour, the camera's
  // clipping range, the same material set again.
  actor->GetProperty()->SetColor(0.2, 0.4, 0.6);
  run.Camera->SetClippingRange(0.5, 50.0);
  actor->GetProperty()->SetSpecular(actor->GetProperty()->GetSpecular());
  run.Output();
  EXPECT_EQ(executions->Count, 5);
  // The material does: a property change alone re-executes.
  actor->GetProperty()->SetSpecularPower(20.0);
  run.Output();
  EXPECT_EQ(executions->Count, 6);
  // So do the renderer's lights: one more, one switched off.
  vtkNew<vtkLight> second;
  run.Renderer->AddLight(second);
  run.Output();
  EXPECT_EQ(executions->Count, 7);
  second->SwitchOff();
  run.Output();
  EXPECT_EQ(executions->Count, 8);
}

TEST(ClusterFilter, ParallelProjectionHasOneViewDirection)
{
  // A flat plane under a directional light: with a parallel camera every vertex sees the
  // same L, V and N, so every vertex has the same intensity; with a perspective one not.
  vtkNew<vtkPlaneSource> plane;
  plane->SetResolution(20, 20);
  plane->Update();
  vtkNew<vtkLight> light;
  light->SetPosition(0.3, 0.2, 1.0);
  light->SetFocalPoint(0.0, 0.0, 0.0);
  for (int parallel = 0; parallel < 2; ++parallel)
  {
    FilterRun run(plane->GetOutput());
    run.Camera->SetPosition(0.0, 0.0, 1.5);
    run.Camera->SetParallelProjection(parallel);
    run.SetLight(light);
    vtkDataArray* intensity = PointArray(run.Output(), "ToonIntensity");
    double range[2];
    intensity->GetRange(range);
    if (parallel)
    {
      EXPECT_NEAR(range[1] - range[0], 0.0, 1e-6);
    }
    else
    {
      EXPECT_GT(range[1] - range[0], 0.05);
    }
  }
}

TEST(ClusterFilter, LightsAndHeadlight)
{
  vtkSmartPointer<vtkPolyData> sphere = toonscene::MakeSphere(4);
  FilterRun headlight(sphere);
  headlight.Output();
  // A camera light at the camera's origin looking down its axis is the headlight.
  FilterRun cameraLight(sphere);
  vtkNew<vtkLight> light;
  light->SetLightTypeToCameraLight();
  light->SetPosition(0.0, 0.0, 1.0);
  light->SetFocalPoint(0.0, 0.0, 0.0);
  cameraLight.SetLight(light);
  cameraLight.Output();
  EXPECT_EQ(toontest::ClusterPartition(headlight.Filter->GetOutput()),
    toontest::ClusterPartition(cameraLight.Filter->GetOutput()));
  // A scene light from +x moves the highlight to the +x side (between L and V).
  FilterRun side(sphere);
  vtkNew<vtkLight> sceneLight;
  sceneLight->SetPosition(10.0, 0.0, 0.0);
  sceneLight->SetFocalPoint(0.0, 0.0, 0.0);
  side.SetLight(sceneLight);
  vtkPolyData* out = side.Output();
  ASSERT_EQ(side.Filter->GetNumberOfClusters(), 1);
  const double* center = out->GetFieldData()->GetArray("HighlightCenter")->GetTuple3(0);
  EXPECT_NEAR(center[0] / center[2], 1.0, 0.15); // H is halfway: 45 degrees
  // Switched off: as in VTK's renderer, a headlight takes its place when the renderer
  // creates lights automatically (the default), and no light lights nothing otherwise.
  sceneLight->SwitchOff();
  EXPECT_EQ(toontest::ClusterPartition(side.Output()),
    toontest::ClusterPartition(headlight.Filter->GetOutput()));
  side.Renderer->AutomaticLightCreationOff();
  side.Output();
  EXPECT_EQ(side.Filter->GetNumberOfClusters(), 0);
  // The property's Lighting off: VTK draws it unlit, so no light reaches Eq. (1) either
  // (every point dark), and the highlight comes back with it.
  sceneLight->SwitchOn();
  side.Output();
  ASSERT_EQ(side.Filter->GetNumberOfClusters(), 1);
  side.Actor->GetProperty()->LightingOff();
  vtkPolyData* unlit = side.Output();
  EXPECT_EQ(side.Filter->GetNumberOfClusters(), 0);
  vtkDataArray* labels = unlit->GetPointData()->GetArray("ToonLabel");
  ASSERT_NE(labels, nullptr);
  EXPECT_EQ(labels->GetRange()[1], 0.0); // ToonLabel 0: dark
  side.Actor->GetProperty()->LightingOn();
  side.Output();
  EXPECT_EQ(side.Filter->GetNumberOfClusters(), 1);
}

TEST(ClusterFilter, WithoutFindHighlightsNothingIsSearchedAndTheViewDoesNotReExecute)
{
  vtkSmartPointer<vtkPolyData> sphere = toonscene::MakeSphere(4);
  FilterRun run(sphere);
  vtkNew<vtkPolyData> lit;
  lit->DeepCopy(run.Output());
  ASSERT_EQ(run.Filter->GetNumberOfClusters(), 1);
  run.Filter->FindHighlightsOff();
  vtkPolyData* off = run.Output();
  EXPECT_EQ(run.Filter->GetNumberOfClusters(), 0);
  ASSERT_NE(PointArray(off, "ToonLabel"), nullptr);
  EXPECT_EQ(PointArray(off, "ToonLabel")->GetRange()[1], 0.0); // every point dark
  EXPECT_EQ(PointArray(off, "HighlightClusterId")->GetRange()[1], -1.0);
  // The normals the tones are drawn from, as with the search.
  vtkDataArray* normals = off->GetPointData()->GetNormals();
  ASSERT_NE(normals, nullptr);
  vtkDataArray* litNormals = lit->GetPointData()->GetNormals();
  ASSERT_EQ(normals->GetNumberOfValues(), litNormals->GetNumberOfValues());
  for (vtkIdType v = 0; v < normals->GetNumberOfValues(); ++v)
  {
    ASSERT_EQ(normals->GetComponent(v / 3, static_cast<int>(v % 3)),
      litNormals->GetComponent(v / 3, static_cast<int>(v % 3)))
      << v;
  }
  // The view turns, the lights change: no execution.
  const vtkMTimeType executed = off->GetMTime();
  run.Camera->Azimuth(40.0);
  run.Actor->GetProperty()->SetSpecular(0.7);
  run.Output();
  EXPECT_EQ(run.Filter->GetOutput()->GetMTime(), executed);
  // Back on: the highlight where the turned view puts it (a fresh filter's).
  run.Filter->FindHighlightsOn();
  run.Output();
  FilterRun fresh(sphere);
  fresh.Camera->Azimuth(40.0);
  fresh.Actor->GetProperty()->SetSpecular(0.7);
  fresh.Output();
  EXPECT_EQ(run.Filter->GetNumberOfClusters(), 1);
  EXPECT_EQ(toontest::ClusterPartition(run.Filter->GetOutput()),
    toontest::ClusterPartition(fresh.Filter->GetOutput()));
  EXPECT_EQ(run.Errors->Count, 0);
}

TEST(ClusterFilter, AnExecutionWhileTheViewIsHeldReadsTheViewAsItIs)
{
  vtkSmartPointer<vtkPolyData> sphere = toonscene::MakeSphere(4);
  FilterRun run(sphere);
  run.Output();
  // Held, a camera move alone executes nothing; released, it does.
  run.Filter->SetHoldView(true);
  run.Camera->Azimuth(30.0);
  const vtkMTimeType before = run.Output()->GetMTime();
  EXPECT_EQ(run.Filter->GetOutput()->GetMTime(), before);
  run.Filter->SetHoldView(false);
  EXPECT_GT(run.Output()->GetMTime(), before);
  // Held, a camera move and a parameter change: one execution, at the moved view (a fresh
  // filter's clusters), and released, no second one.
  run.Filter->SetHoldView(true);
  run.Camera->Azimuth(30.0);
  run.Filter->SetBrightThreshold(0.4);
  const vtkMTimeType held = run.Output()->GetMTime();
  run.Filter->SetHoldView(false);
  EXPECT_EQ(run.Output()->GetMTime(), held);
  FilterRun fresh(sphere);
  fresh.Camera->Azimuth(60.0);
  fresh.Filter->SetBrightThreshold(0.4);
  fresh.Output();
  ASSERT_EQ(run.Filter->GetNumberOfClusters(), 1);
  EXPECT_EQ(toontest::ClusterPartition(run.Filter->GetOutput()),
    toontest::ClusterPartition(fresh.Filter->GetOutput()));
  EXPECT_EQ(run.Errors->Count, 0);
}

TEST(ClusterFilter, ActorTransformMatchesTransformedGeometry)
{
  // Oracle: vtkTransformPolyDataFilter moves points and normals; the filter with the same
  // matrix on the actor must give the same intensities.
  vtkSmartPointer<vtkPolyData> mesh = toontest::LoadRealMesh("bunny00");
  ASSERT_TRUE(mesh);
  vtkNew<vtkTransform> transform;
  transform->Translate(0.2, -0.1, 0.3);
  transform->RotateY(35.0);
  transform->RotateX(-20.0);
  transform->Scale(1.5, 0.7, 1.0); // non-uniform: normals need the inverse transpose
  FilterRun moved(mesh);
  moved.Actor->SetUserTransform(transform);
  vtkSmartPointer<vtkCamera> camera = toonscene::MakeCamera(mesh, 20.0, 10.0);
  moved.SetCamera(camera);
  moved.SetLight(toonscene::MakeKeyLight());
  vtkPolyData* viaActor = moved.Output();

  // The bunny has no normals: give both runs the normals the filter computes.
  vtkNew<vtkPolyData> withNormals;
  withNormals->ShallowCopy(mesh);
  withNormals->GetPointData()->SetNormals(viaActor->GetPointData()->GetNormals());
  vtkNew<vtkTransformPolyDataFilter> transformed;
  transformed->SetInputData(withNormals);
  transformed->SetTransform(transform);
  transformed->Update();
  FilterRun direct(transformed->GetOutput());
  direct.SetCamera(camera);
  direct.SetLight(toonscene::MakeKeyLight());
  vtkPolyData* viaGeometry = direct.Output();

  vtkDataArray* a = PointArray(viaActor, "ToonIntensity");
  vtkDataArray* b = PointArray(viaGeometry, "ToonIntensity");
  double worst = 0.0;
  for (vtkIdType p = 0; p < a->GetNumberOfTuples(); ++p)
  {
    worst = std::max(worst, std::abs(a->GetTuple1(p) - b->GetTuple1(p)));
  }
  EXPECT_LT(worst, 1e-4);
  EXPECT_GT(moved.Filter->GetNumberOfClusters(), 0);
}

TEST(ClusterFilter, MaterialIsTheActorsPropertyAndVTKsDefaultWithoutOne)
{
  // Oracle: Eq. (1) by hand at the vertex facing the camera and the headlight (N = L = V):
  // I = ka + kd + ks.
  vtkSmartPointer<vtkPolyData> sphere = toonscene::MakeSphere(4);
  FilterRun run(sphere);
  vtkProperty* property = run.Actor->GetProperty();
  property->SetAmbient(0.2);
  property->SetDiffuse(0.3);
  property->SetSpecular(0.4);
  property->SetSpecularPower(12.0);
  run.Filter->SetSpecularThreshold(0.8);
  vtkPolyData* out = run.Output();
  ASSERT_EQ(run.Filter->GetNumberOfClusters(), 1);
  EXPECT_NEAR(out->GetFieldData()->GetArray("HighlightPeakIntensity")->GetTuple1(0), 0.9, 5e-3);
  EXPECT_EQ(out->GetFieldData()->GetArray("ToonSpecularThreshold")->GetTuple1(0), 0.8);
  // Without an actor: VTK's default vtkProperty (ka 0, kd 1, ks 0): the peak is 1.
  run.Filter->SetProp3D(nullptr);
  out = run.Output();
  ASSERT_EQ(run.Filter->GetNumberOfClusters(), 1);
  EXPECT_NEAR(out->GetFieldData()->GetArray("HighlightPeakIntensity")->GetTuple1(0), 1.0, 5e-3);
}

TEST(ClusterFilter, SeveralLightsAlongASweepEqualFreshFilters)
{
  // The lights after the first share one scratch set of fields and, in sparse searches,
  // touch only what they shade: along a sweep under VTK's light kit (ParaView's default,
  // five lights; the fill light switched off and on again), the outputs equal a fresh
  // filter's on every view, bit for bit, in every mode.
  vtkSmartPointer<vtkPolyData> mesh = toontest::LoadRealMesh("elephant");
  ASSERT_TRUE(mesh);
  const char* const arrays[] = { "ToonIntensity", "ToonLabel", "HighlightClusterId" };
  const char* const table[] = { "HighlightMemberIds", "HighlightMemberOffset",
    "HighlightLightIndex", "HighlightCenter" };
  for (const int mode : { vtkHighlightClusterFilter::Exhaustive,
         vtkHighlightClusterFilter::Randomized, vtkHighlightClusterFilter::Exact })
  {
    toontest::FilterPipeline running(mesh, 20.0, 10.0);
    running.Clusters->SetSearchMode(mode);
    running.Clusters->SetFrameCoherence(false); // a fresh filter has none
    running.View.Renderer->RemoveAllLights();
    vtkNew<vtkLightKit> kit;
    kit->AddLightsToRenderer(running.View.Renderer);
    vtkLightCollection* lights = running.View.Renderer->GetLights();
    ASSERT_EQ(lights->GetNumberOfItems(), 5);
    double lastLight = 0.0;
    for (int step = 0; step < 10; ++step)
    {
      running.Camera->Azimuth(6.0);
      if (step == 3 || step == 7)
      {
        vtkLight::SafeDownCast(lights->GetItemAsObject(1))->SetSwitch(step == 7);
      }
      running.Clusters->Update();
      vtkPolyData* output = running.Clusters->GetOutput();
      toontest::FilterPipeline fresh(mesh);
      fresh.Camera->DeepCopy(running.Camera);
      fresh.Clusters->SetSearchMode(mode);
      fresh.Clusters->SetFrameCoherence(false);
      fresh.View.Renderer->RemoveAllLights();
      for (int l = 0; l < lights->GetNumberOfItems(); ++l)
      {
        fresh.View.Renderer->AddLight(vtkLight::SafeDownCast(lights->GetItemAsObject(l)));
      }
      fresh.Clusters->Update();
      vtkPolyData* expected = fresh.Clusters->GetOutput();
      const std::string label = "mode " + std::to_string(mode) + ", step " + std::to_string(step);
      for (const char* name : arrays)
      {
        EXPECT_TRUE(toontest::SameBytes(PointArray(output, name), PointArray(expected, name)))
          << name << ", " << label;
      }
      for (const char* name : table)
      {
        EXPECT_TRUE(toontest::SameBytes(
          output->GetFieldData()->GetArray(name), expected->GetFieldData()->GetArray(name)))
          << name << ", " << label;
      }
      lastLight =
        std::max(lastLight, output->GetFieldData()->GetArray("HighlightLightIndex")->GetRange()[1]);
    }
    EXPECT_GT(lastLight, 0.0) << "only the first light had highlights, mode " << mode;
    EXPECT_EQ(running.Errors->Count, 0) << running.Errors->LastMessage;
  }
}

TEST(ClusterFilter, TooManyLightsIsAnErrorAndTheFirstOnesAreUsed)
{
  vtkSmartPointer<vtkPolyData> sphere = toonscene::MakeSphere(3);
  FilterRun run(sphere);
  std::vector<vtkSmartPointer<vtkLight>> lights;
  for (int l = 0; l < vtkHighlightClusterFilter::MaximumLights + 1; ++l)
  {
    lights.push_back(vtkSmartPointer<vtkLight>::New());
    lights.back()->SetPosition(std::cos(0.7 * l), std::sin(0.7 * l), 2.0);
    run.Renderer->AddLight(lights.back());
  }
  vtkPolyData* out = run.Output();
  EXPECT_GE(run.Errors->Count, 1);
  EXPECT_NE(run.Errors->LastMessage.find("at most 8"), std::string::npos)
    << run.Errors->LastMessage;
  vtkDataArray* lightIndex = out->GetFieldData()->GetArray("HighlightLightIndex");
  ASSERT_NE(lightIndex, nullptr);
  double range[2];
  lightIndex->GetRange(range);
  EXPECT_LE(range[1], vtkHighlightClusterFilter::MaximumLights - 1);
  EXPECT_GE(run.Filter->GetNumberOfClusters(), 1);
}

TEST(ClusterFilter, EmptyInputGivesEmptyOutputWithoutError)
{
  vtkNew<vtkPolyData> empty;
  FilterRun run(empty);
  EXPECT_EQ(run.Output()->GetNumberOfPoints(), 0);
  EXPECT_EQ(run.Errors->Count, 0);
  EXPECT_EQ(run.Filter->GetNumberOfClusters(), 0);
}

TEST(ClusterFilter, BadParametersAreNamedAndGiveNoOutput)
{
  vtkSmartPointer<vtkPolyData> sphere = toonscene::MakeSphere(2);
  struct Case
  {
    const char* Parameter;
    void (*Apply)(vtkHighlightClusterFilter*);
  };
  const Case cases[] = {
    { "BrightThreshold", [](vtkHighlightClusterFilter* f) { f->SetBrightThreshold(1.0); } },
    { "BrightThreshold", [](vtkHighlightClusterFilter* f) { f->SetBrightThreshold(2.0); } },
    // vtkProperty clamps negative coefficients itself; NaN passes its clamp.
    { "Diffuse",
      [](vtkHighlightClusterFilter* f)
      { vtkActor::SafeDownCast(f->GetProp3D())->GetProperty()->SetDiffuse(std::nan("")); } },
    { "Ambient",
      [](vtkHighlightClusterFilter* f)
      { vtkActor::SafeDownCast(f->GetProp3D())->GetProperty()->SetAmbient(std::nan("")); } },
    { "Specular",
      [](vtkHighlightClusterFilter* f)
      { vtkActor::SafeDownCast(f->GetProp3D())->GetProperty()->SetSpecular(std::nan("")); } },
    { "SpecularPower",
      [](vtkHighlightClusterFilter* f)
      { vtkActor::SafeDownCast(f->GetProp3D())->GetProperty()->SetSpecularPower(std::nan("")); } },
    { "intensity",
      [](vtkHighlightClusterFilter* f)
      {
        vtkNew<vtkLight> light;
        light->SetIntensity(-1.0);
        f->GetRenderer()->AddLight(light);
      } },
    { "SampleFraction",
      [](vtkHighlightClusterFilter* f)
      {
        f->SetSearchModeToRandomized();
        f->SetSampleFraction(0.0);
      } },
    { "SampleFraction",
      [](vtkHighlightClusterFilter* f)
      {
        f->SetSearchModeToRandomized();
        f->SetSampleFraction(1.5);
      } },
    { "SetCamera",
      [](vtkHighlightClusterFilter* f)
      {
        f->SetRenderer(nullptr);
        f->SetCamera(nullptr);
      } },
    { "NormalSmoothing", [](vtkHighlightClusterFilter* f) { f->SetNormalSmoothing(33); } },
  };
  for (const Case& c : cases)
  {
    FilterRun run(sphere);
    c.Apply(run.Filter);
    vtkPolyData* out = run.Output();
    EXPECT_GE(run.Errors->Count, 1) << c.Parameter;
    EXPECT_NE(run.Errors->LastMessage.find(c.Parameter), std::string::npos)
      << "message: " << run.Errors->LastMessage;
    EXPECT_EQ(out->GetNumberOfPoints(), 0) << c.Parameter;
  }
}

TEST(ClusterFilter, NonFinitePointsAndNormalsAreDarkAndTheRestIsCorrect)
{
  vtkSmartPointer<vtkPolyData> sphere = toonscene::MakeSphere(4);
  FilterRun clean(sphere);
  vtkPolyData* reference = clean.Output();
  for (bool points : { true, false })
  {
    vtkSmartPointer<vtkPolyData> poisoned = Poisoned(points);
    FilterRun run(poisoned);
    vtkPolyData* out = run.Output();
    EXPECT_EQ(run.Errors->Count, 0);
    vtkDataArray* intensity = PointArray(out, "ToonIntensity");
    vtkDataArray* label = PointArray(out, "ToonLabel");
    vtkDataArray* cluster = PointArray(out, "HighlightClusterId");
    for (vtkIdType p = 0; p < out->GetNumberOfPoints(); ++p)
    {
      ASSERT_TRUE(std::isfinite(intensity->GetTuple1(p)));
      if (p % 7 == 0)
      {
        EXPECT_EQ(label->GetTuple1(p), 0.0);
        EXPECT_EQ(cluster->GetTuple1(p), -1.0);
      }
      else
      {
        EXPECT_EQ(intensity->GetTuple1(p), PointArray(reference, "ToonIntensity")->GetTuple1(p));
      }
    }
    vtkDataArray* centers = out->GetFieldData()->GetArray("HighlightCenter");
    for (vtkIdType c = 0; c < centers->GetNumberOfTuples(); ++c)
    {
      EXPECT_TRUE(std::isfinite(centers->GetComponent(c, 0)));
    }
  }
}

TEST(ClusterFilter, StripsEqualTrianglesAndLinesAreIgnored)
{
  vtkNew<vtkSphereSource> source;
  source->SetThetaResolution(40);
  source->SetPhiResolution(40);
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputConnection(source->GetOutputPort());
  triangles->Update();
  vtkNew<vtkStripper> stripper;
  stripper->SetInputConnection(triangles->GetOutputPort());
  stripper->Update();
  ASSERT_GT(stripper->GetOutput()->GetNumberOfStrips(), 0);
  FilterRun fromTriangles(triangles->GetOutput());
  FilterRun fromStrips(stripper->GetOutput());
  EXPECT_EQ(toontest::ClusterPartition(fromTriangles.Output()),
    toontest::ClusterPartition(fromStrips.Output()));
  EXPECT_EQ(fromStrips.Filter->GetNumberOfClusters(), 1);

  // Two lit spots on a quad plane joined by a line cell and with vertex cells: still two.
  vtkNew<vtkPlaneSource> plane;
  plane->SetResolution(30, 30);
  plane->Update();
  vtkNew<vtkPolyData> mesh;
  mesh->DeepCopy(plane->GetOutput());
  const vtkIdType a = 5 * 31 + 5;
  const vtkIdType b = 25 * 31 + 25;
  vtkNew<vtkCellArray> lines;
  const vtkIdType line[2] = { a, b };
  lines->InsertNextCell(2, line);
  mesh->SetLines(lines);
  vtkNew<vtkCellArray> verts;
  verts->InsertNextCell(1, &a);
  mesh->SetVerts(verts);
  // Per-vertex normals: up, except two bumps that face the camera head on.
  vtkNew<vtkFloatArray> normals;
  normals->SetNumberOfComponents(3);
  normals->SetNumberOfTuples(mesh->GetNumberOfPoints());
  for (vtkIdType p = 0; p < mesh->GetNumberOfPoints(); ++p)
  {
    const bool bump = p == a || p == a + 1 || p == b || p == b + 1;
    const float tilted[3] = { 0.6F, 0.0F, 0.8F };
    const float up[3] = { 0.0F, 0.0F, 1.0F };
    normals->SetTypedTuple(p, bump ? up : tilted);
  }
  mesh->GetPointData()->SetNormals(normals);
  FilterRun spots(mesh);
  spots.Camera->SetParallelProjection(1);
  spots.Output();
  EXPECT_EQ(spots.Filter->GetNumberOfClusters(), 2);
}

TEST(ClusterFilter, SplitVerticesAreWelded)
{
  // The sphere as a triangle soup (every triangle its own points, as STL stores it) has
  // the same clusters as the welded sphere, point for point by position.
  vtkSmartPointer<vtkPolyData> sphere = toonscene::MakeSphere(4);
  vtkNew<vtkPolyData> soup;
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkFloatArray> normals;
  normals->SetNumberOfComponents(3);
  vtkNew<vtkCellArray> cells;
  std::vector<vtkIdType> sourceOf;
  vtkIdType size;
  const vtkIdType* ids;
  vtkCellArray* polys = sphere->GetPolys();
  for (polys->InitTraversal(); polys->GetNextCell(size, ids);)
  {
    vtkIdType triangle[3];
    for (vtkIdType k = 0; k < size; ++k)
    {
      triangle[k] = points->InsertNextPoint(sphere->GetPoint(ids[k]));
      normals->InsertNextTuple(sphere->GetPointData()->GetNormals()->GetTuple(ids[k]));
      sourceOf.push_back(ids[k]);
    }
    cells->InsertNextCell(3, triangle);
  }
  soup->SetPoints(points);
  soup->SetPolys(cells);
  soup->GetPointData()->SetNormals(normals);

  FilterRun welded(sphere);
  FilterRun split(soup);
  vtkSmartPointer<vtkLight> light = vtkSmartPointer<vtkLight>::New();
  light->SetPosition(-2.0, 3.0, 4.0);
  welded.SetLight(light);
  split.SetLight(light);
  toontest::Partition expected = toontest::ClusterPartition(welded.Output());
  toontest::Partition mapped;
  for (const auto& cluster : toontest::ClusterPartition(split.Output()))
  {
    std::set<long long> sources;
    for (long long p : cluster)
    {
      sources.insert(sourceOf[p]);
    }
    mapped.insert(sources);
  }
  ASSERT_GE(expected.size(), 1U);
  EXPECT_EQ(mapped, expected);
  EXPECT_EQ(split.Filter->GetNumberOfClusters(), welded.Filter->GetNumberOfClusters());
}

TEST(ClusterFilter, MissingNormalsAreComputedOnTheWeldedMesh)
{
  vtkSmartPointer<vtkPolyData> sphere = toonscene::MakeSphere(4);
  vtkNew<vtkPolyData> bare;
  bare->CopyStructure(sphere);
  FilterRun run(bare);
  vtkPolyData* out = run.Output();
  vtkDataArray* normals = out->GetPointData()->GetNormals();
  ASSERT_NE(normals, nullptr);
  double worst = 0.0;
  for (vtkIdType p = 0; p < out->GetNumberOfPoints(); ++p)
  {
    double exact[3];
    out->GetPoint(p, exact); // on the unit sphere the normal is the position
    double n[3];
    normals->GetTuple(p, n);
    worst = std::max(worst, std::acos(std::min(1.0, vtkMath::Dot(exact, n))));
  }
  EXPECT_LT(vtkMath::DegreesFromRadians(worst), 3.0);
  EXPECT_EQ(run.Filter->GetNumberOfClusters(), 1);
}

// NormalSmoothing on a noisy sphere (its normals jittered): the clean sphere's one highlight
// shatters into specks on the true normals and is one cluster again on the smoothed field,
// in every search mode, the exact search giving Exhaustive's labels (its patches bound the
// smoothed normals).
TEST(ClusterFilter, NormalSmoothingGathersANoisyHighlight)
{
  vtkSmartPointer<vtkPolyData> sphere = toonscene::MakeSphere(5);
  FilterRun clean(sphere);
  clean.Output();
  ASSERT_EQ(clean.Filter->GetNumberOfClusters(), 1);
  auto noisy = vtkSmartPointer<vtkPolyData>::New();
  noisy->DeepCopy(sphere);
  vtkDataArray* normals = noisy->GetPointData()->GetNormals();
  std::mt19937 random(3);
  std::uniform_real_distribution<double> jitter(-0.12, 0.12);
  for (vtkIdType p = 0; p < normals->GetNumberOfTuples(); ++p)
  {
    double n[3];
    normals->GetTuple(p, n);
    for (double& v : n)
    {
      v += jitter(random);
    }
    vtkMath::Normalize(n);
    normals->SetTuple(p, n);
  }
  FilterRun run(noisy);
  run.Output();
  const vtkIdType specks = run.Filter->GetNumberOfClusters();
  EXPECT_GT(specks, 5);
  std::vector<unsigned char> exhaustive;
  for (int mode : { vtkHighlightClusterFilter::Exhaustive, vtkHighlightClusterFilter::Exact,
         vtkHighlightClusterFilter::Randomized })
  {
    run.Filter->SetSearchMode(mode);
    run.Filter->SetNormalSmoothing(4);
    run.Filter->SetSampleFraction(0.2);
    vtkPolyData* out = run.Output();
    EXPECT_EQ(run.Filter->GetNumberOfClusters(), 1)
      << "mode " << mode << ", " << specks << " clusters without smoothing";
    vtkDataArray* labels = PointArray(out, "ToonLabel");
    if (mode == vtkHighlightClusterFilter::Exhaustive)
    {
      for (vtkIdType p = 0; p < labels->GetNumberOfTuples(); ++p)
      {
        exhaustive.push_back(static_cast<unsigned char>(labels->GetTuple1(p)));
      }
    }
    else if (mode == vtkHighlightClusterFilter::Exact)
    {
      for (vtkIdType p = 0; p < labels->GetNumberOfTuples(); ++p)
      {
        const auto label = static_cast<unsigned char>(labels->GetTuple1(p));
        ASSERT_TRUE(label == exhaustive[static_cast<std::size_t>(p)] ||
          (label != 2 && exhaustive[static_cast<std::size_t>(p)] != 2))
          << "point " << p; // the exact search labels specular points exactly
      }
    }
  }
  // Back to the true normals: the specks again.
  run.Filter->SetSearchModeToExhaustive();
  run.Filter->SetNormalSmoothing(0);
  run.Output();
  EXPECT_EQ(run.Filter->GetNumberOfClusters(), specks);
  EXPECT_EQ(run.Errors->Count, 0) << run.Errors->LastMessage;
}
