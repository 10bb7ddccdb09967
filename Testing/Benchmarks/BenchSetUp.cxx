// SPDX-License-Identifier: BSD-3-Clause
// Set-up on a new mesh against its size, one core: the filters' first execution and each of
// our builders, next to VTK's own builders on the same mesh (a UV sphere of 10^4..10^7
// points without normals, its triangles in VTK's default 64-bit cell storage).
//
//   SetUp/Clusters/<mode>/<mesh>      a new cluster filter's first execution
//   SetUp/Projectors/<mesh>           a new projector filter's first execution (MinRectangle)
//   Build/MeshGraph/<mesh>            our welded graph (adjacency and welds)
//   Build/WeldedNormals/<mesh>        our area-weighted normals on it
//   Build/NormalConePatches/<mesh>    the exact search's patches and bounds
//   Build/PointGrid/<mesh>            our nearest-point grid
//   VTK/vtkStaticPointLocator/<mesh>  BuildLocator
//   VTK/vtkStaticCellLinks/<mesh>     BuildLinks
//   VTK/vtkTriangleMeshPointNormals/<mesh>
#include "BenchCommon.h"

#include "MeshGraph.h"
#include "NormalConePatches.h"
#include "PointGrid.h"
#include "vtkToonPolygons.h"

#include "vtkCellArray.h"
#include "vtkFloatArray.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkStaticCellLinks.h"
#include "vtkStaticPointLocator.h"
#include "vtkTriangleMeshPointNormals.h"

#include <benchmark/benchmark.h>

#include <string>
#include <vector>

namespace
{
/// The mesh without normals (so that every builder computes what it needs).
vtkSmartPointer<vtkPolyData> Bare(const bench::MeshCase& mesh)
{
  static std::string key;
  static vtkSmartPointer<vtkPolyData> bare;
  if (!bare || key != bench::MeshLabel(mesh))
  {
    bare = nullptr;
    bare = vtkSmartPointer<vtkPolyData>::New();
    bare->ShallowCopy(bench::LoadMesh(mesh));
    bare->GetPointData()->SetNormals(nullptr);
    key = bench::MeshLabel(mesh);
  }
  return bare;
}

std::vector<double> PointsOf(vtkPolyData* mesh)
{
  std::vector<double> xyz(3 * static_cast<std::size_t>(mesh->GetNumberOfPoints()));
  for (vtkIdType p = 0; p < mesh->GetNumberOfPoints(); ++p)
  {
    mesh->GetPoint(p, xyz.data() + 3 * p);
  }
  return xyz;
}

void Counters(benchmark::State& state, vtkPolyData* mesh)
{
  state.counters["points"] = static_cast<double>(mesh->GetNumberOfPoints());
}

void Clusters(benchmark::State& state, const bench::MeshCase& mesh, const std::string& mode)
{
  vtkSmartPointer<vtkPolyData> bare = Bare(mesh);
  bench::Scene scene(bare);
  double bytes = 0.0;
  for (auto _ : state)
  {
    vtkNew<vtkHighlightClusterFilter> filter;
    filter->SetInputData(bare);
    filter->SetRenderer(scene.Renderer);
    filter->SetProp3D(scene.Actor);
    filter->SetSpecularThreshold(1.0);
    if (mode == "Exact")
    {
      filter->SetSearchModeToExact();
    }
    filter->Update();
    bytes = static_cast<double>(filter->GetStateBytes());
  }
  Counters(state, bare);
  state.counters["bytes_per_point"] = bytes / static_cast<double>(bare->GetNumberOfPoints());
}

void Projectors(benchmark::State& state, const bench::MeshCase& mesh)
{
  vtkSmartPointer<vtkPolyData> bare = Bare(mesh);
  bench::Scene scene(bare);
  scene.Clusters->SetSearchModeToExact();
  scene.Clusters->Update();
  double bytes = 0.0;
  for (auto _ : state)
  {
    vtkNew<vtkHighlightProjectorFilter> filter;
    filter->SetInputConnection(scene.Clusters->GetOutputPort());
    filter->SetUpVectorModeToMinRectangle();
    filter->Update();
    bytes = static_cast<double>(filter->GetStateBytes());
  }
  Counters(state, bare);
  state.counters["bytes_per_point"] = bytes / static_cast<double>(bare->GetNumberOfPoints());
}

void Ours(benchmark::State& state, const bench::MeshCase& mesh, const std::string& what)
{
  vtkSmartPointer<vtkPolyData> bare = Bare(mesh);
  const std::vector<double> xyz = PointsOf(bare);
  vtkToonPolygons polygons;
  polygons.Collect(bare);
  const auto n = static_cast<std::int64_t>(bare->GetNumberOfPoints());
  toon::MeshGraph graph;
  std::string error;
  graph.Build(xyz.data(), n, polygons.List(), &error);
  std::vector<double> normals(xyz.size());
  graph.ComputeWeldedNormals(xyz.data(), polygons.List(), normals.data());
  for (auto _ : state)
  {
    if (what == "MeshGraph")
    {
      toon::MeshGraph built;
      built.Build(xyz.data(), n, polygons.List(), &error);
      benchmark::DoNotOptimize(built.NumberOfWeldedVertices());
    }
    else if (what == "WeldedNormals")
    {
      graph.ComputeWeldedNormals(xyz.data(), polygons.List(), normals.data());
      benchmark::DoNotOptimize(normals.data());
    }
    else if (what == "NormalConePatches")
    {
      toon::NormalConePatches patches;
      patches.Build(graph, xyz.data(), normals.data(),
        static_cast<std::int32_t>(std::clamp<std::int64_t>(n / 2048, 8, 64)));
      benchmark::DoNotOptimize(patches.NumberOfPatches());
    }
    else
    {
      toon::PointGrid grid;
      grid.Build(xyz.data(), n);
      benchmark::DoNotOptimize(grid.NumberOfPoints());
    }
  }
  Counters(state, bare);
}

void Vtk(benchmark::State& state, const bench::MeshCase& mesh, const std::string& what)
{
  vtkSmartPointer<vtkPolyData> bare = Bare(mesh);
  for (auto _ : state)
  {
    if (what == "vtkStaticPointLocator")
    {
      vtkNew<vtkStaticPointLocator> locator;
      locator->SetDataSet(bare);
      locator->BuildLocator();
    }
    else if (what == "vtkStaticCellLinks")
    {
      vtkNew<vtkStaticCellLinks> links;
      links->SetDataSet(bare);
      links->BuildLinks();
    }
    else
    {
      vtkNew<vtkTriangleMeshPointNormals> normals;
      normals->SetInputData(bare);
      normals->Update();
    }
  }
  Counters(state, bare);
}
}

int main(int argc, char** argv)
{
  const bench::Options options = bench::ParseOptions(argc, argv);
  std::vector<bench::MeshCase> meshes;
  if (options.Smoke)
  {
    meshes = { { "sphere", 0, 1000 } };
  }
  else
  {
    for (long points : { 10000L, 100000L, 1000000L, 10000000L })
    {
      meshes.push_back({ "sphere", 0, points });
    }
  }
  bench::SetThreads(1);
  for (const bench::MeshCase& mesh : meshes)
  {
    const std::string label = bench::MeshLabel(mesh);
    const bool large = mesh.Points >= 5'000'000L;
    auto tune = [large](benchmark::internal::Benchmark* b)
    {
      b->Unit(benchmark::kMillisecond);
      if (large)
      {
        b->Iterations(2);
      }
    };
    for (const char* mode : { "Exhaustive", "Exact" })
    {
      tune(
        benchmark::RegisterBenchmark(("SetUp/Clusters/" + std::string(mode) + "/" + label).c_str(),
          Clusters, mesh, std::string(mode)));
    }
    tune(benchmark::RegisterBenchmark(("SetUp/Projectors/" + label).c_str(), Projectors, mesh));
    for (const char* what : { "MeshGraph", "WeldedNormals", "NormalConePatches", "PointGrid" })
    {
      tune(benchmark::RegisterBenchmark(
        ("Build/" + std::string(what) + "/" + label).c_str(), Ours, mesh, std::string(what)));
    }
    for (const char* what :
      { "vtkStaticPointLocator", "vtkStaticCellLinks", "vtkTriangleMeshPointNormals" })
    {
      tune(benchmark::RegisterBenchmark(
        ("VTK/" + std::string(what) + "/" + label).c_str(), Vtk, mesh, std::string(what)));
    }
  }
  return bench::RunBenchmarks(argc, argv);
}
