// SPDX-License-Identifier: BSD-3-Clause
// The Exhaustive partition equals the connected components VTK's own filters find on the
// same specular mask, compared as sets of vertex sets, on real meshes and the sphere.
#include "FilterTestUtilities.h"
#include "ToonScene.h"
#include "vtkHighlightClusterFilter.h"

#include "vtkCamera.h"
#include "vtkLight.h"
#include "vtkNew.h"
#include "vtkPolyData.h"

#include <gtest/gtest.h>

namespace
{
struct ViewCase
{
  const char* Name;
  double Azimuth;
  double Elevation;
  enum
  {
    KeyLight,
    Headlight,
    PositionalLight
  } LightKind;
  bool Parallel;
};

const ViewCase ViewCases[] = {
  { "front-key", 0.0, 0.0, ViewCase::KeyLight, false },
  { "side-headlight", 110.0, 20.0, ViewCase::Headlight, false },
  { "back-positional", 200.0, -35.0, ViewCase::PositionalLight, false },
  { "top-parallel", 45.0, 60.0, ViewCase::KeyLight, true },
};

void CheckAgainstOracle(const std::string& label, vtkPolyData* mesh)
{
  long long totalClusters = 0;
  for (const ViewCase& view : ViewCases)
  {
    vtkSmartPointer<vtkCamera> camera = toonscene::MakeCamera(mesh, view.Azimuth, view.Elevation);
    camera->SetParallelProjection(view.Parallel);
    vtkNew<vtkHighlightClusterFilter> filter;
    filter->SetInputData(mesh);
    // A lower threshold and a broader lobe than the defaults: many clusters to compare.
    filter->SetSpecularThreshold(0.85);
    vtkSmartPointer<vtkLight> light;
    if (view.LightKind == ViewCase::KeyLight)
    {
      light = toonscene::MakeKeyLight();
    }
    else if (view.LightKind == ViewCase::PositionalLight)
    {
      light = vtkSmartPointer<vtkLight>::New();
      light->SetPositional(true);
      double position[3];
      camera->GetPosition(position);
      light->SetPosition(position[0] + 0.3, position[1] + 0.6, position[2]);
      light->SetFocalPoint(camera->GetFocalPoint());
    }
    toontest::ToonView scene = light ? toontest::ToonView(filter, camera, { light.Get() }, 15.0)
                                     : toontest::ToonView(filter, camera, {}, 15.0);
    filter->Update();
    vtkPolyData* output = filter->GetOutput();
    const toontest::Partition ours = toontest::ClusterPartition(output);
    const toontest::Partition oracle = toontest::ConnectivityOraclePartition(output);
    EXPECT_EQ(ours.size(), static_cast<std::size_t>(filter->GetNumberOfClusters()));
    EXPECT_EQ(ours, oracle) << label << " / " << view.Name << ": " << ours.size()
                            << " clusters vs the oracle's " << oracle.size();
    totalClusters += static_cast<long long>(ours.size());
    std::cout << label << " / " << view.Name << ": " << ours.size() << " clusters\n";
  }
  // Not vacuous: the set-ups do produce highlights on every mesh.
  EXPECT_GE(totalClusters, 2) << label;
}
}

TEST(ClusterOracle, Sphere)
{
  CheckAgainstOracle("sphere", toonscene::MakeSphere(5));
}

TEST(ClusterOracle, RealMeshes)
{
  for (const std::string& name : toontest::RealMeshNames())
  {
    vtkSmartPointer<vtkPolyData> mesh = toontest::LoadRealMesh(name);
    ASSERT_TRUE(mesh);
    ASSERT_GT(mesh->GetNumberOfPolys(), 0) << name;
    CheckAgainstOracle(name, mesh);
  }
}
