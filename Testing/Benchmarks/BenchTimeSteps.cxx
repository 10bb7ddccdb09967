// SPDX-License-Identifier: BSD-3-Clause
// A time series against camera moves, side by side in one run: a mesh whose points move
// every frame (a simulation's output; the same cells), in each search mode, clusters and
// projectors (MinRectangle), on one core and (the large meshes) on two. The time steps are made
// before the clock starts; the normals are the filter's (the steps carry none, as a deforming
// simulation mesh rarely does).
//
//   (each name ends in /threads:N: the vtkSMPTools threads)
//   CameraMove/<mode>/<mesh>        the still mesh, the camera one degree further each frame
//   CameraMove/LightKit/<mode>/<mesh>  the same under VTK's light kit (ParaView's default
//                                   lights: five searches merged), one core
//   TimeStep/points/<mode>/<mesh>   new coordinates written into the mesh's vtkPoints each
//                                   frame (a simulation in situ; the copy is not timed)
//   TimeStep/reader/<mode>/<mesh>   a time series (toonscene::TimeSeriesSource, the pipeline's
//                                   UPDATE_TIME_STEP): a new vtkPolyData each step with new
//                                   points and new cell arrays, the same connectivity
//   TimeStep/remesh/<mode>/<mesh>   the same series with the cells listed in another order at
//                                   each step: the rebuild a new topology costs
//   TimeStep/fixed/<mode>/<mesh>    a time series of a mesh that does not move, a field changing
//                                   over it (the common simulation output): each step new
//                                   points with the same values, new cell arrays of the same
//                                   connectivity and a new point scalar array
//   Floor/Read/<mesh>               the memory floor under a moving step: one pass that only
//                                   reads a step's new coordinates and every id of the cells
//                                   (what the normals of such a step need at least), one core
#include "BenchCommon.h"
#include "ToonScene.h"

#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkLightKit.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkRenderer.h"

#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

namespace
{
constexpr int Steps = 8;

/// The mesh without normals, and `Steps` time steps of it: each point moved along its
/// distance from the centre by a travelling wave (up to 3% of the size).
struct Series
{
  vtkSmartPointer<vtkPolyData> Base;
  vtkNew<vtkPoints> Original; ///< Base's points as loaded (the "points" steps overwrite them)
  std::vector<vtkSmartPointer<vtkPoints>> Points;
  vtkNew<toonscene::TimeSeriesSource> Read;     ///< new cells, same connectivity
  vtkNew<toonscene::TimeSeriesSource> Remeshed; ///< cells in another order
  vtkNew<toonscene::TimeSeriesSource> Fixed;    ///< the same values in new arrays, a new field
  std::unique_ptr<bench::Scene> Scene;
};

Series& SeriesFor(const bench::MeshCase& mesh)
{
  static std::string key;
  static std::unique_ptr<Series> series;
  const std::string label = bench::MeshLabel(mesh);
  if (series && key == label)
  {
    return *series;
  }
  series.reset();
  series = std::make_unique<Series>();
  vtkPolyData* source = bench::LoadMesh(mesh);
  series->Base = vtkSmartPointer<vtkPolyData>::New();
  series->Base->DeepCopy(source);
  series->Base->GetPointData()->SetNormals(nullptr);
  series->Original->DeepCopy(series->Base->GetPoints());
  double bounds[6];
  series->Base->GetBounds(bounds);
  const double center[3] = { 0.5 * (bounds[0] + bounds[1]), 0.5 * (bounds[2] + bounds[3]),
    0.5 * (bounds[4] + bounds[5]) };
  const double size =
    std::max({ bounds[1] - bounds[0], bounds[3] - bounds[2], bounds[5] - bounds[4] });
  vtkPoints* base = series->Base->GetPoints();
  const vtkIdType n = base->GetNumberOfPoints();
  for (int step = 0; step < Steps; ++step)
  {
    auto points = vtkSmartPointer<vtkPoints>::New();
    points->SetDataTypeToFloat();
    points->SetNumberOfPoints(n);
    const double phase = 2.0 * 3.14159265358979 * step / Steps;
    for (vtkIdType p = 0; p < n; ++p)
    {
      double x[3];
      base->GetPoint(p, x);
      const double s = 1.0 + 0.03 * std::sin(phase + 8.0 * (x[1] - center[1]) / size);
      points->SetPoint(p, center[0] + s * (x[0] - center[0]), center[1] + s * (x[1] - center[1]),
        center[2] + s * (x[2] - center[2]));
    }
    series->Points.push_back(points);
    auto read = vtkSmartPointer<vtkPolyData>::New();
    read->SetPoints(points);
    vtkNew<vtkCellArray> polys;
    polys->DeepCopy(series->Base->GetPolys());
    read->SetPolys(polys);
    series->Read->AddStep(read);
    // The same triangles listed from another one on: another connectivity.
    auto remeshed = vtkSmartPointer<vtkPolyData>::New();
    remeshed->SetPoints(points);
    vtkNew<vtkCellArray> rotated;
    vtkCellArray* cells = series->Base->GetPolys();
    const vtkIdType count = cells->GetNumberOfCells();
    rotated->AllocateEstimate(count, 3);
    for (vtkIdType c = 0; c < count; ++c)
    {
      vtkIdType size;
      const vtkIdType* ids;
      cells->GetCellAtId((c + step + 1) % count, size, ids);
      rotated->InsertNextCell(size, ids);
    }
    remeshed->SetPolys(rotated);
    series->Remeshed->AddStep(remeshed);
    // The mesh as loaded in new arrays, with a field of this step.
    auto fixed = vtkSmartPointer<vtkPolyData>::New();
    vtkNew<vtkPoints> same;
    same->DeepCopy(series->Original);
    fixed->SetPoints(same);
    vtkNew<vtkCellArray> sameCells;
    sameCells->DeepCopy(series->Base->GetPolys());
    fixed->SetPolys(sameCells);
    vtkNew<vtkFloatArray> field;
    field->SetName("Pressure");
    field->SetNumberOfTuples(n);
    for (vtkIdType p = 0; p < n; ++p)
    {
      double x[3];
      series->Original->GetPoint(p, x);
      field->SetValue(p, static_cast<float>(std::sin(phase + 8.0 * (x[1] - center[1]) / size)));
    }
    fixed->GetPointData()->SetScalars(field);
    series->Fixed->AddStep(fixed);
  }
  series->Scene = std::make_unique<bench::Scene>(series->Base);
  key = label;
  return *series;
}

void Counters(benchmark::State& state, bench::Scene& scene)
{
  state.counters["points"] = static_cast<double>(scene.Clusters->GetOutput()->GetNumberOfPoints());
  state.counters["clusters"] = static_cast<double>(scene.Clusters->GetNumberOfClusters());
  state.counters["builds"] = static_cast<double>(scene.Clusters->GetMeshBuildCount());
  state.counters["refits"] = static_cast<double>(scene.Clusters->GetMeshRefitCount());
  state.counters["kept"] = static_cast<double>(scene.Clusters->GetMeshKeptCount());
}

/// VTK's light kit (ParaView's default lights: five) or the scene's one key light.
void UseLights(bench::Scene& scene, bool lightKit)
{
  scene.Renderer->RemoveAllLights();
  if (lightKit)
  {
    vtkNew<vtkLightKit> kit;
    kit->AddLightsToRenderer(scene.Renderer);
  }
  else
  {
    scene.Renderer->AddLight(scene.Light);
  }
}

void CameraMove(benchmark::State& state, const bench::MeshCase& mesh, const std::string& mode,
  int threads, bool lightKit)
{
  bench::SetThreads(threads);
  Series& series = SeriesFor(mesh);
  bench::Scene& scene = *series.Scene;
  UseLights(scene, lightKit);
  // The still mesh as loaded: an earlier "points" run left its last step in Base.
  series.Base->GetPoints()->DeepCopy(series.Original);
  series.Base->GetPoints()->Modified();
  scene.Clusters->SetInputData(series.Base);
  scene.SetSearch(mode);
  scene.SetSweepFrame(0);
  scene.Projectors->Update();
  std::int64_t frame = 0;
  for (auto _ : state)
  {
    scene.SetSweepFrame(++frame);
    scene.Projectors->Update();
  }
  Counters(state, scene);
  bench::SetThreads(1);
}

void TimeStep(benchmark::State& state, const bench::MeshCase& mesh, const std::string& how,
  const std::string& mode, int threads)
{
  bench::SetThreads(threads);
  Series& series = SeriesFor(mesh);
  bench::Scene& scene = *series.Scene;
  UseLights(scene, false);
  scene.SetSearch(mode);
  scene.SetSweepFrame(0);
  vtkPoints* own = series.Base->GetPoints();
  auto apply = [&](int step, bool timed)
  {
    if (how == "points")
    {
      if (timed)
      {
        state.PauseTiming();
      }
      own->DeepCopy(series.Points[step]);
      own->Modified();
      if (timed)
      {
        state.ResumeTiming();
      }
      scene.Projectors->Update();
    }
    else
    {
      scene.Projectors->UpdateTimeStep(static_cast<double>(step));
    }
  };
  if (how == "points")
  {
    scene.Clusters->SetInputData(series.Base);
  }
  else
  {
    toonscene::TimeSeriesSource* source = series.Remeshed;
    if (how == "reader")
    {
      source = series.Read;
    }
    else if (how == "fixed")
    {
      source = series.Fixed;
    }
    scene.Clusters->SetInputConnection(source->GetOutputPort());
  }
  apply(0, false);
  int step = 0;
  for (auto _ : state)
  {
    step = (step + 1) % Steps;
    apply(step, true);
  }
  Counters(state, scene);
  bench::SetThreads(1);
}

/// The sum of the 64-bit words of `bytes` bytes at `data` (a tail of fewer than 8 bytes left
/// out): a read of the memory that vectorizes, so that nothing but the reading is timed.
std::uint64_t SumWords(const void* data, std::size_t bytes)
{
  const auto* at = static_cast<const unsigned char*>(data);
  std::uint64_t sums[4] = { 0, 0, 0, 0 };
  std::size_t k = 0;
  for (; k + 32 <= bytes; k += 32)
  {
    std::uint64_t words[4];
    std::memcpy(words, at + k, sizeof(words));
    for (int i = 0; i < 4; ++i)
    {
      sums[i] += words[i];
    }
  }
  for (; k + 8 <= bytes; k += 8)
  {
    std::uint64_t word;
    std::memcpy(&word, at + k, sizeof(word));
    sums[0] += word;
  }
  return sums[0] + sums[1] + sums[2] + sums[3];
}

std::size_t BytesOf(vtkDataArray* array)
{
  return static_cast<std::size_t>(array->GetDataSize()) *
    static_cast<std::size_t>(array->GetDataTypeSize());
}

/// Floor/Read: each iteration reads another step's coordinates and the cells' ids (on the 1M
/// sphere the eight steps and the cells are 144 MB, more than a last-level cache holds, so a
/// step's points come mostly from memory, as a new step's do).
void ReadFloor(benchmark::State& state, const bench::MeshCase& mesh)
{
  bench::SetThreads(1);
  Series& series = SeriesFor(mesh);
  vtkDataArray* ids = series.Base->GetPolys()->GetConnectivityArray();
  const std::size_t idBytes = BytesOf(ids);
  std::size_t pointBytes = 0;
  int step = 0;
  for (auto _ : state)
  {
    step = (step + 1) % Steps;
    vtkDataArray* xyz = series.Points[static_cast<std::size_t>(step)]->GetData();
    pointBytes = BytesOf(xyz);
    benchmark::DoNotOptimize(
      SumWords(xyz->GetVoidPointer(0), pointBytes) + SumWords(ids->GetVoidPointer(0), idBytes));
  }
  state.counters["points"] = static_cast<double>(series.Base->GetNumberOfPoints());
  state.counters["bytes"] = static_cast<double>(pointBytes + idBytes);
}
}

int main(int argc, char** argv)
{
  const bench::Options options = bench::ParseOptions(argc, argv);
  std::vector<bench::MeshCase> meshes;
  if (options.Smoke)
  {
    meshes = { { "sphere", 0, 1000 }, { "elephant", 0, 0 } };
  }
  else
  {
    // A 1M sphere, a real mesh refined to ~700k, and two at the paper's model sizes.
    meshes = { { "sphere", 0, 1000000 }, { "elephant", 4, 0 }, { "elephant", 0, 0 },
      { "cow", 0, 0 } };
  }
  for (const bench::MeshCase& mesh : meshes)
  {
    const std::string label = bench::MeshLabel(mesh);
    const bool large = !options.Smoke && (mesh.Points >= 100000 || mesh.Level >= 3);
    benchmark::RegisterBenchmark(("Floor/Read/" + label + "/threads:1").c_str(), ReadFloor, mesh)
      ->Unit(benchmark::kMillisecond)
      ->UseRealTime();
    for (const int threads : large ? std::vector<int>{ 1, 2 } : std::vector<int>{ 1 })
    {
      const std::string suffix = "/threads:" + std::to_string(threads);
      for (const char* mode : { "Exhaustive", "Exact", "Randomized1%+coherence" })
      {
        const std::string tail = std::string(mode).append("/").append(label).append(suffix);
        benchmark::RegisterBenchmark(
          ("CameraMove/" + tail).c_str(), CameraMove, mesh, std::string(mode), threads, false)
          ->Unit(benchmark::kMillisecond)
          ->UseRealTime();
        if (threads == 1)
        {
          benchmark::RegisterBenchmark(("CameraMove/LightKit/" + tail).c_str(), CameraMove, mesh,
            std::string(mode), threads, true)
            ->Unit(benchmark::kMillisecond)
            ->UseRealTime();
        }
        for (const char* how : { "points", "reader", "remesh", "fixed" })
        {
          auto* b = benchmark::RegisterBenchmark(
            std::string("TimeStep/").append(how).append("/").append(tail).c_str(), TimeStep, mesh,
            std::string(how), std::string(mode), threads);
          b->Unit(benchmark::kMillisecond)->UseRealTime();
          if (std::string(how) == "remesh" && !options.Smoke)
          {
            b->Iterations(3);
          }
        }
      }
    }
  }
  return bench::RunBenchmarks(argc, argv);
}
