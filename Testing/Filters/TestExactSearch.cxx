// SPDX-License-Identifier: BSD-3-Clause
// The exact search (normal-cone bounds over mesh patches) gives the Exhaustive partition and
// cluster table bit for bit, while shading a fraction of the mesh.
#include "FilterTestUtilities.h"
#include "ToonScene.h"
#include "vtkHighlightClusterFilter.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkLight.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"

#include <gtest/gtest.h>

#include <cmath>

#include <cstdio>
#include <cstring>

namespace
{
/// The material and thresholds of a comparison.
struct MaterialCase
{
  double Ambient = 0.1;
  double Diffuse = 0.7;
  double Specular = 0.5;
  double SpecularPower = 15.0;
  double LightIntensity = 1.0;
  double BrightThreshold = 0.5;
  double SpecularThreshold = 0.85;
};

/// Runs both modes on the same view and compares; returns the share of points shaded.
double CompareWithExhaustive(vtkPolyData* mesh, vtkCamera* camera, vtkLight* light, vtkActor* actor,
  const std::string& label, const MaterialCase& material = MaterialCase())
{
  vtkNew<vtkHighlightClusterFilter> exhaustive;
  vtkNew<vtkHighlightClusterFilter> exact;
  vtkSmartPointer<vtkRenderer> renderer = toonscene::MakeRenderer(camera, { light });
  light->SetIntensity(material.LightIntensity);
  vtkSmartPointer<vtkActor> material3D =
    actor ? vtkSmartPointer<vtkActor>(actor) : vtkSmartPointer<vtkActor>::New();
  vtkProperty* property = material3D->GetProperty();
  property->SetAmbient(material.Ambient);
  property->SetDiffuse(material.Diffuse);
  property->SetSpecular(material.Specular);
  property->SetSpecularPower(material.SpecularPower);
  for (vtkHighlightClusterFilter* f : { exhaustive.Get(), exact.Get() })
  {
    f->SetInputData(mesh);
    f->SetRenderer(renderer);
    f->SetProp3D(material3D);
    f->SetBrightThreshold(material.BrightThreshold);
    f->SetSpecularThreshold(material.SpecularThreshold);
  }
  exact->SetSearchModeToExact();
  exhaustive->Update();
  exact->Update();
  EXPECT_EQ(toontest::ClusterPartition(exact->GetOutput()),
    toontest::ClusterPartition(exhaustive->GetOutput()))
    << label;
  for (const char* name :
    { "HighlightVertexCount", "HighlightCenter", "HighlightMeanNormal", "HighlightPeakIntensity" })
  {
    vtkDataArray* x = exhaustive->GetOutput()->GetFieldData()->GetArray(name);
    vtkDataArray* y = exact->GetOutput()->GetFieldData()->GetArray(name);
    EXPECT_TRUE(toontest::SameBytes(x, y)) << label << ": " << name;
  }
  // No specular point is missed, and every point the exact search shaded (the others read
  // 0) carries the Exhaustive intensity and label.
  vtkPointData* all = exhaustive->GetOutput()->GetPointData();
  vtkPointData* some = exact->GetOutput()->GetPointData();
  vtkDataArray* a = all->GetArray("ToonLabel");
  vtkDataArray* b = some->GetArray("ToonLabel");
  vtkDataArray* intensityAll = all->GetArray("ToonIntensity");
  vtkDataArray* intensitySome = some->GetArray("ToonIntensity");
  vtkIdType missed = 0;
  vtkIdType differing = 0;
  for (vtkIdType p = 0; p < a->GetNumberOfTuples(); ++p)
  {
    missed += a->GetTuple1(p) == 2.0 && b->GetTuple1(p) != 2.0 ? 1 : 0;
    // Exhaustive's float pass (FastShading.h): specular points exactly, the others to float
    // precision.
    const double shaded = intensitySome->GetTuple1(p);
    const double reference = intensityAll->GetTuple1(p);
    const bool sameIntensity = a->GetTuple1(p) == 2.0
      ? shaded == reference
      : std::abs(shaded - reference) <= 1e-5 * (1.0 + std::abs(reference));
    differing += shaded != 0.0 && (!sameIntensity || b->GetTuple1(p) != a->GetTuple1(p)) ? 1 : 0;
  }
  EXPECT_EQ(missed, 0) << label << ": specular points missed";
  EXPECT_EQ(differing, 0) << label << ": shaded points unlike Exhaustive's";
  return double(exact->GetNumberOfShadedPoints()) / double(mesh->GetNumberOfPoints());
}
}

TEST(ExactSearch, EqualsExhaustiveOnRealMeshesAndTheSphere)
{
  std::vector<std::pair<std::string, vtkSmartPointer<vtkPolyData>>> meshes = { { "sphere",
    toonscene::MakeSphere(6) } };
  for (const std::string& name : toontest::RealMeshNames())
  {
    meshes.emplace_back(name, toontest::LoadRealMesh(name));
  }
  std::printf("%10s %8s %14s\n", "mesh", "view", "shaded share");
  for (auto& entry : meshes)
  {
    ASSERT_TRUE(entry.second);
    for (int view = 0; view < 4; ++view)
    {
      vtkSmartPointer<vtkCamera> camera =
        toonscene::MakeCamera(entry.second, 70.0 * view, 20.0 * (view - 1));
      camera->SetParallelProjection(view == 3);
      vtkNew<vtkLight> light;
      if (view == 2)
      {
        // Positional, close to the surface: the light directions spread over each patch.
        light->SetPositional(true);
        const double* b = entry.second->GetBounds();
        light->SetPosition(b[1] * 1.1, b[3] * 1.1, b[5] * 1.1);
      }
      else
      {
        light->SetPosition(-1.0, 1.0, 2.0);
        light->SetFocalPoint(0.0, 0.0, 0.0);
      }
      const double share = CompareWithExhaustive(
        entry.second, camera, light, nullptr, entry.first + " view " + std::to_string(view));
      std::printf("%10s %8d %14.3f\n", entry.first.c_str(), view, share);
    }
  }
}

TEST(ExactSearch, EqualsExhaustiveForEveryMaterial)
{
  // The per-vertex test inside lit patches solves Eq. (1) for the widest N.H a specular
  // point can have: every term of the material takes part. Shiny and dull, integer and
  // fractional powers, a dim light, and diffuse light alone reaching the threshold.
  const MaterialCase cases[] = {
    { 0.1, 0.7, 0.5, 15.0, 1.0, 0.5, 0.85 }, { 0.1, 0.7, 0.5, 200.0, 1.0, 0.5, 0.9 },
    { 0.05, 0.3, 1.2, 2.5, 1.0, 0.3, 1.1 }, { 0.2, 0.6, 0.6, 40.0, 0.8, 0.4, 0.75 },
    { 0.1, 0.9, 0.3, 10.0, 1.0, 0.5, 0.85 }, // kd alone reaches 0.85: no per-vertex test
    { 0.0, 0.0, 1.0, 1.0, 1.0, 0.2, 0.6 },   // specular only, n = 1: a wide highlight
  };
  vtkSmartPointer<vtkPolyData> bunny = toontest::LoadRealMesh("bunny00");
  ASSERT_TRUE(bunny);
  vtkSmartPointer<vtkPolyData> sphere = toonscene::MakeSphere(5);
  vtkSmartPointer<vtkCamera> camera = toonscene::MakeCamera(bunny, 30.0, 15.0);
  vtkSmartPointer<vtkLight> light = toonscene::MakeKeyLight();
  vtkNew<vtkActor> actor;
  actor->RotateX(25.0);
  actor->SetScale(0.7);
  for (std::size_t c = 0; c < sizeof(cases) / sizeof(cases[0]); ++c)
  {
    const std::string label = "material " + std::to_string(c);
    CompareWithExhaustive(bunny, camera, light, nullptr, label + " on bunny00", cases[c]);
    CompareWithExhaustive(bunny, camera, light, actor, label + " on bunny00, moved", cases[c]);
    CompareWithExhaustive(sphere, camera, light, nullptr, label + " on the sphere", cases[c]);
  }
}

TEST(ExactSearch, FollowsTheActorAndFallsBackForNonSimilarities)
{
  vtkSmartPointer<vtkPolyData> mesh = toontest::LoadRealMesh("bunny00");
  ASSERT_TRUE(mesh);
  vtkSmartPointer<vtkCamera> camera = toonscene::MakeCamera(mesh, 20.0, 10.0);
  vtkSmartPointer<vtkLight> light = toonscene::MakeKeyLight();
  vtkNew<vtkActor> actor;
  actor->RotateY(30.0);
  actor->SetScale(1.3);
  actor->SetPosition(0.01, -0.02, 0.0);
  EXPECT_LT(CompareWithExhaustive(mesh, camera, light, actor, "similarity"), 0.5);
  actor->SetScale(1.3, 0.8, 1.0); // not a similarity: Exhaustive, still equal
  CompareWithExhaustive(mesh, camera, light, actor, "non-uniform scale");
}

TEST(ExactSearch, ShadesLittleOfALargeMeshAlongAnOrbit)
{
  vtkSmartPointer<vtkPolyData> sphere = toonscene::MakeSphere(7); // 163,842 points
  vtkSmartPointer<vtkCamera> camera = toonscene::MakeCamera(sphere);
  vtkSmartPointer<vtkLight> light = toonscene::MakeKeyLight();
  double largest = 0.0;
  for (int step = 0; step < 6; ++step)
  {
    camera->Azimuth(60.0);
    largest = std::max(largest,
      CompareWithExhaustive(sphere, camera, light, nullptr, "orbit step " + std::to_string(step)));
  }
  std::printf("largest share of the sphere shaded by the exact search: %.4f\n", largest);
  EXPECT_LT(largest, 0.1); // a highlight covers a few percent of a sphere
}

TEST(ExactSearch, SwitchingModesLeavesNoStaleLabels)
{
  // Exact, then Exhaustive (which writes every point), then Exact again: the last output must
  // be that of a fresh Exact filter, not carry the Exhaustive labels on unshaded points.
  vtkSmartPointer<vtkPolyData> mesh = toontest::LoadRealMesh("elephant");
  ASSERT_TRUE(mesh);
  vtkSmartPointer<vtkCamera> camera = toonscene::MakeCamera(mesh, 30.0, 10.0);
  vtkSmartPointer<vtkLight> light = toonscene::MakeKeyLight();
  vtkNew<vtkHighlightClusterFilter> switching;
  vtkNew<vtkHighlightClusterFilter> fresh;
  toontest::ToonView switchingView(switching, camera, { light });
  toontest::ToonView freshView(fresh, camera, { light });
  for (vtkHighlightClusterFilter* f : { switching.Get(), fresh.Get() })
  {
    f->SetInputData(mesh);
    f->SetSpecularThreshold(0.85);
    f->SetSearchModeToExact();
  }
  for (int mode : { vtkHighlightClusterFilter::Exact, vtkHighlightClusterFilter::Exhaustive,
         vtkHighlightClusterFilter::Randomized, vtkHighlightClusterFilter::Exhaustive,
         vtkHighlightClusterFilter::Exact })
  {
    switching->SetSearchMode(mode);
    switching->Update();
  }
  fresh->Update();
  ASSERT_LT(switching->GetNumberOfShadedPoints(), mesh->GetNumberOfPoints());
  for (const char* name : { "ToonIntensity", "ToonLabel", "HighlightClusterId" })
  {
    EXPECT_TRUE(toontest::SameBytes(switching->GetOutput()->GetPointData()->GetArray(name),
      fresh->GetOutput()->GetPointData()->GetArray(name)))
      << name;
  }
}
