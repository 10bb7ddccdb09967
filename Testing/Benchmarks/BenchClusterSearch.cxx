// SPDX-License-Identifier: BSD-3-Clause
// Per-frame cost of the cluster search modes against mesh size, with the camera moving one
// degree per frame (so coherence and caches work as in an animation), and VTK's
// vtkPolyDataConnectivityFilter on the same specular mask as the peer.
#include "ToonScene.h"
#include "vtkHighlightClusterFilter.h"
#include "vtkHighlightProjectorFilter.h"

#include "vtkCamera.h"
#include "vtkLight.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkPolyDataConnectivityFilter.h"
#include "vtkSMPTools.h"
#include "vtkSphereSource.h"

#include <benchmark/benchmark.h>

#include <cmath>
#include <map>

namespace
{
/// A UV sphere with about `points` points (and exact normals), cached per size.
vtkPolyData* Sphere(long points)
{
  static std::map<long, vtkSmartPointer<vtkPolyData>> cache;
  auto& mesh = cache[points];
  if (!mesh)
  {
    const int resolution = static_cast<int>(std::sqrt(static_cast<double>(points)));
    vtkNew<vtkSphereSource> source;
    source->SetThetaResolution(resolution);
    source->SetPhiResolution(resolution);
    source->Update();
    mesh = source->GetOutput();
  }
  return mesh;
}

struct Setup
{
  vtkSmartPointer<vtkCamera> Camera;
  vtkSmartPointer<vtkLight> Light;
  vtkNew<vtkHighlightClusterFilter> Clusters;

  Setup(vtkPolyData* mesh, int mode, int threads)
  {
    vtkSMPTools::Initialize(threads);
    this->Camera = toonscene::MakeCamera(mesh);
    this->Light = toonscene::MakeKeyLight(this->Camera);
    this->Light->SetLightTypeToCameraLight(); // moves with the camera
    this->Light->SetPosition(-1.0, 1.0, 2.0);
    this->Light->SetFocalPoint(0.0, 0.0, 0.0);
    this->Clusters->SetInputData(mesh);
    this->Clusters->SetCamera(this->Camera);
    this->Clusters->SetLight(this->Light);
    this->Clusters->SetSearchMode(mode);
    this->Clusters->SetSampleFraction(0.01);
    this->Clusters->Update(); // the mesh graph and patches are built once, not per frame
  }
};

void Search(benchmark::State& state)
{
  vtkPolyData* mesh = Sphere(state.range(0));
  Setup setup(mesh, static_cast<int>(state.range(1)), static_cast<int>(state.range(2)));
  for (auto _ : state)
  {
    setup.Camera->Azimuth(1.0);
    setup.Clusters->Update();
  }
  state.counters["points"] = static_cast<double>(mesh->GetNumberOfPoints());
  state.counters["clusters"] = static_cast<double>(setup.Clusters->GetNumberOfClusters());
  state.counters["shaded"] = static_cast<double>(setup.Clusters->GetNumberOfShadedPoints());
}

/// The whole per-frame update: clusters and projectors (MinRectangle up vectors).
void Update(benchmark::State& state)
{
  vtkPolyData* mesh = Sphere(state.range(0));
  Setup setup(mesh, static_cast<int>(state.range(1)), 1);
  vtkNew<vtkHighlightProjectorFilter> projectors;
  projectors->SetInputConnection(setup.Clusters->GetOutputPort());
  projectors->SetUpVectorModeToMinRectangle();
  projectors->Update();
  for (auto _ : state)
  {
    setup.Camera->Azimuth(1.0);
    projectors->Update();
  }
  state.counters["points"] = static_cast<double>(mesh->GetNumberOfPoints());
}

/// VTK's peer: connected regions of the specular mask with scalar connectivity.
void VtkConnectivity(benchmark::State& state)
{
  vtkPolyData* mesh = Sphere(state.range(0));
  Setup setup(mesh, vtkHighlightClusterFilter::Exhaustive, 1);
  vtkNew<vtkPolyData> labelled;
  labelled->ShallowCopy(setup.Clusters->GetOutput());
  labelled->GetPointData()->SetActiveScalars("ToonLabel");
  vtkNew<vtkPolyDataConnectivityFilter> connectivity;
  connectivity->SetInputData(labelled);
  connectivity->ScalarConnectivityOn();
  connectivity->SetScalarRange(1.5, 2.5);
  connectivity->SetExtractionModeToAllRegions();
  connectivity->ColorRegionsOn();
  for (auto _ : state)
  {
    connectivity->Modified();
    connectivity->Update();
  }
  state.counters["points"] = static_cast<double>(mesh->GetNumberOfPoints());
  state.counters["regions"] = static_cast<double>(connectivity->GetNumberOfExtractedRegions());
}
}

// Arguments: points, mode (0 Exhaustive, 1 Randomized 1% + coherence, 2 Exact), threads.
BENCHMARK(Search)
  ->ArgsProduct({ { 10000, 100000, 1000000 }, { 0, 1, 2 }, { 1 } })
  ->Args({ 1000000, 0, 2 })
  ->Unit(benchmark::kMillisecond);
BENCHMARK(Update)->ArgsProduct({ { 1000000 }, { 0, 1, 2 } })->Unit(benchmark::kMillisecond);
BENCHMARK(VtkConnectivity)->Arg(10000)->Arg(100000)->Arg(1000000)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
