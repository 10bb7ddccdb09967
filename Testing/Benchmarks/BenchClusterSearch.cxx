// SPDX-License-Identifier: BSD-3-Clause
// Per-frame cost of each stage against mesh size (the sphere and the refined libcgal-demo
// meshes, 10^3..10^7 points), one core and all cores, with the camera sweeping one degree
// per frame (Scene::SetSweepFrame) so caches and frame coherence work as in an animation; VTK's
// vtkPolyDataConnectivityFilter on the same specular mask as the peer.
//
//   Intensity/all/<mesh>/threads:N   Eq. (1) on every point in double (the reference)
//   Intensity/float/<mesh>/threads:N Eq. (1) on every point, the Exhaustive pass's float
//                                    pass (FastShading.h; its double re-shading included)
//   Search/<mode>/<mesh>/threads:N   the cluster filter's whole execution
//   Projectors/<up>/<mesh>           the projector filter alone (manual time)
//   Frame/<mode>+<up>/<mesh>         camera move + clusters + projectors
//   Frame/PassThrough/<mesh>         VTK's pipeline alone: two filters that pass the mesh on
//                                    and attach field arrays shaped like the two filters'
//                                    (the floor under Frame at the paper's mesh sizes)
//   Peer/<vtk filter>/<mesh>         VTK's connected regions of the same mask
//   TexCoords/<how>/<mesh>           texture coordinates of every point for the largest
//                                    cluster's projector: vtkProjectedTexture against our
//                                    projector matrix applied on the CPU (the mapper applies
//                                    it per fragment on the GPU, so per frame the CPU pays
//                                    nothing; this measures the same arithmetic)
#include "BenchCommon.h"

#include "FastShading.h"
#include "HighlightClusterSearch.h"
#include "ReflectionModel.h"

#include "vtkToonThreads.h"

#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkExtractEdges.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIdTypeArray.h"
#include "vtkInformationVector.h"
#include "vtkLogger.h"
#include "vtkMath.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyDataAlgorithm.h"
#include "vtkPolyDataConnectivityFilter.h"
#include "vtkProjectedTexture.h"
#include "vtkProperty.h"
#include "vtkSMPTools.h"

#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

namespace
{
using bench::MeshCase;

/// The scene of the mesh being measured, shared by its benchmarks (one at a time).
bench::Scene& SceneFor(const MeshCase& mesh)
{
  static std::string key;
  static std::unique_ptr<bench::Scene> scene;
  const std::string label =
    mesh.Name + "/" + std::to_string(mesh.Level) + "/" + std::to_string(mesh.Points);
  if (!scene || key != label)
  {
    scene.reset();
    scene = std::make_unique<bench::Scene>(bench::LoadMesh(mesh));
    scene->Clusters->Update(); // the mesh graph and normals are built once, not per frame
    key = label;
  }
  return *scene;
}

void Counters(benchmark::State& state, bench::Scene& scene)
{
  state.counters["points"] = static_cast<double>(scene.Mesh->GetNumberOfPoints());
  state.counters["clusters"] = static_cast<double>(scene.Clusters->GetNumberOfClusters());
  state.counters["shaded"] = static_cast<double>(scene.Clusters->GetNumberOfShadedPoints());
}

/// Eq. (1) on every point, as the Exhaustive pass runs it (`fast`: its float pass, else the
/// double reference), without the grouping.
void Intensity(benchmark::State& state, const MeshCase& mesh, int threads, bool fast)
{
  bench::Scene& scene = SceneFor(mesh);
  scene.SetSweepFrame(0);
  scene.Clusters->Update();
  vtkPolyData* labelled = scene.Clusters->GetOutput();
  const vtkIdType n = labelled->GetNumberOfPoints();
  std::vector<double> points(static_cast<std::size_t>(3 * n));
  std::vector<double> normals(static_cast<std::size_t>(3 * n));
  vtkDataArray* normalArray = labelled->GetPointData()->GetNormals();
  for (vtkIdType p = 0; p < n; ++p)
  {
    labelled->GetPoint(p, points.data() + 3 * p);
    normalArray->GetTuple(p, normals.data() + 3 * p);
  }
  toon::ViewSetup view;
  scene.Camera->GetPosition(view.EyeVector);
  std::vector<vtkHighlightClusterFilter::SceneLight> lights;
  std::string error;
  vtkHighlightClusterFilter::GetSceneLights(scene.Renderer, scene.Camera, lights, error);
  std::copy(lights[0].Vector, lights[0].Vector + 3, view.LightVector);
  view.LightPositional = lights[0].Positional;
  toon::Material material;
  vtkProperty* property = scene.Actor->GetProperty();
  material.Ambient = property->GetAmbient();
  material.Diffuse = property->GetDiffuse();
  material.Specular = property->GetSpecular();
  material.SpecularPower = property->GetSpecularPower();
  const toon::VertexShading shading(points.data(), normals.data(), material, view);
  std::vector<float> intensity(static_cast<std::size_t>(n));
  std::vector<std::uint8_t> label(static_cast<std::size_t>(n));
  std::vector<std::int32_t> cluster(static_cast<std::size_t>(n));
  const toon::PointFields fields{ intensity.data(), label.data(), cluster.data() };
  const double bright = scene.Clusters->GetBrightThreshold();
  const double specular = scene.Clusters->GetSpecularThreshold();
  toon::FloatShadingPoints floats;
  floats.Assign(points.data(), normals.data(), static_cast<toon::VertexId>(n));
  const toon::FastShadingPass pass(floats, shading, material, view, bright, specular);
  bench::SetThreads(threads);
  const auto shadeAll = [&]
  {
    // Split as the filter splits it (vtkToonThreads.h).
    vtkSMPTools::For(0, n, vtkToonGrainOf(n, vtkToonParallelPointsFrom),
      [&](vtkIdType begin, vtkIdType end)
      {
        if (fast)
        {
          pass.Shade(static_cast<toon::VertexId>(begin), static_cast<toon::VertexId>(end), fields);
        }
        else
        {
          toon::ShadeRange(shading, bright, specular, static_cast<toon::VertexId>(begin),
            static_cast<toon::VertexId>(end), fields);
        }
      });
  };
  // Once untimed: the filter runs the pass on every frame after a mesh's first, and the
  // first pass after the setting of the threads ran up to 1.5x slower on two threads
  // (sphere.10000000: 36 ms, then 23-29), a fifth of the 10M rows' five iterations.
  shadeAll();
  for (auto _ : state)
  {
    shadeAll();
    benchmark::DoNotOptimize(intensity.data());
  }
  bench::SetThreads(1);
  state.counters["points"] = static_cast<double>(n);
}

void Search(benchmark::State& state, const MeshCase& mesh, const std::string& mode, int threads)
{
  bench::Scene& scene = SceneFor(mesh);
  scene.SetSearch(mode);
  bench::SetThreads(threads);
  scene.SetSweepFrame(0);
  scene.Clusters->Update();
  std::int64_t frame = 0;
  for (auto _ : state)
  {
    scene.SetSweepFrame(++frame);
    scene.Clusters->Update();
  }
  bench::SetThreads(1);
  Counters(state, scene);
}

void SetUp(bench::Scene& scene, const std::string& up)
{
  if (up == "OBB")
  {
    scene.Projectors->SetUpVectorModeToOBB();
  }
  else
  {
    scene.Projectors->SetUpVectorModeToMinRectangle();
  }
}

/// The projector filter alone on each frame's clusters (found by Exact; manual time).
void Projectors(benchmark::State& state, const MeshCase& mesh, const std::string& up)
{
  bench::Scene& scene = SceneFor(mesh);
  scene.SetSearch("Exact");
  SetUp(scene, up);
  scene.SetSweepFrame(0);
  scene.Projectors->Update();
  std::int64_t frame = 0;
  for (auto _ : state)
  {
    scene.SetSweepFrame(++frame);
    scene.Clusters->Update();
    const auto start = std::chrono::steady_clock::now();
    scene.Projectors->Update();
    state.SetIterationTime(
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  Counters(state, scene);
}

void Frame(benchmark::State& state, const MeshCase& mesh, const std::string& mode,
  const std::string& up, int threads)
{
  bench::Scene& scene = SceneFor(mesh);
  scene.SetSearch(mode);
  SetUp(scene, up);
  bench::SetThreads(threads);
  scene.SetSweepFrame(0);
  scene.Projectors->Update();
  std::int64_t frame = 0;
  for (auto _ : state)
  {
    scene.SetSweepFrame(++frame);
    scene.Projectors->Update();
  }
  bench::SetThreads(1);
  Counters(state, scene);
}

/**
 * A filter that does nothing but what VTK's pipeline makes any filter do: passes its input
 * on (a shallow copy) and attaches a new array for each field array of `Shape` that its
 * input lacks, of the same type, name and size (as the toon filters make their cluster and
 * projector tables anew each execution).
 */
class vtkBenchPassThrough : public vtkPolyDataAlgorithm
{
public:
  static vtkBenchPassThrough* New();
  vtkTypeMacro(vtkBenchPassThrough, vtkPolyDataAlgorithm);
  vtkSmartPointer<vtkFieldData> Shape;

protected:
  vtkBenchPassThrough() = default;
  int RequestData(
    vtkInformation*, vtkInformationVector** inputs, vtkInformationVector* outputs) override
  {
    vtkPolyData* input = vtkPolyData::GetData(inputs[0]);
    vtkPolyData* output = vtkPolyData::GetData(outputs);
    output->ShallowCopy(input);
    for (int a = 0; this->Shape && a < this->Shape->GetNumberOfArrays(); ++a)
    {
      vtkAbstractArray* like = this->Shape->GetAbstractArray(a);
      if (input->GetFieldData()->HasArray(like->GetName()))
      {
        continue;
      }
      vtkSmartPointer<vtkAbstractArray> array;
      array.TakeReference(like->NewInstance());
      array->SetName(like->GetName());
      array->SetNumberOfComponents(like->GetNumberOfComponents());
      array->SetNumberOfTuples(like->GetNumberOfTuples());
      output->GetFieldData()->AddArray(array);
    }
    return 1;
  }
};
vtkStandardNewMacro(vtkBenchPassThrough);

/// VTK's pipeline under Frame/Exact+MinRectangle: two vtkBenchPassThrough filters on the
/// mesh, shaped like the cluster filter's and the projector filter's outputs, the first one
/// modified each frame as a camera move modifies the cluster filter.
void PassThrough(benchmark::State& state, const MeshCase& mesh)
{
  bench::Scene& scene = SceneFor(mesh);
  scene.SetSearch("Exact");
  SetUp(scene, "MinRectangle");
  scene.SetSweepFrame(0);
  scene.Projectors->Update();
  vtkNew<vtkBenchPassThrough> clusters;
  clusters->SetInputData(scene.Mesh);
  clusters->Shape = scene.Clusters->GetOutput()->GetFieldData();
  vtkNew<vtkBenchPassThrough> projectors;
  projectors->SetInputConnection(clusters->GetOutputPort());
  projectors->Shape = scene.Projectors->GetOutput()->GetFieldData();
  projectors->Update();
  for (auto _ : state)
  {
    clusters->Modified();
    projectors->Update();
  }
  Counters(state, scene);
  state.counters["field_arrays"] =
    static_cast<double>(projectors->GetOutput()->GetFieldData()->GetNumberOfArrays());
}

/// vtkPolyDataConnectivityFilter with scalar connectivity on ToonLabel in [1.5, 2.5]: joins
/// the cells that touch the mask (not quite our clusters, but what a VTK user would try).
void PeerScalarConnectivity(benchmark::State& state, const MeshCase& mesh)
{
  bench::Scene& scene = SceneFor(mesh);
  scene.SetSearch("Exhaustive");
  scene.SetSweepFrame(0);
  scene.Clusters->Update();
  vtkNew<vtkPolyData> labelled;
  labelled->ShallowCopy(scene.Clusters->GetOutput());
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
  Counters(state, scene);
  state.counters["regions"] = static_cast<double>(connectivity->GetNumberOfExtractedRegions());
}

/// The same clusters as ours with VTK's filters: the mesh's edges (vtkExtractEdges, once,
/// not timed), each frame the edges with both ends specular plus the specular points as
/// vertex cells, and vtkPolyDataConnectivityFilter on them (what the ClusterOracle test does).
void PeerEdgeConnectivity(benchmark::State& state, const MeshCase& mesh)
{
  bench::Scene& scene = SceneFor(mesh);
  scene.SetSearch("Exhaustive");
  scene.SetSweepFrame(0);
  scene.Clusters->Update();
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_WARNING);
  vtkNew<vtkPolyData> structure;
  structure->CopyStructure(scene.Mesh);
  vtkNew<vtkExtractEdges> extract;
  extract->SetInputData(structure);
  extract->UseAllPointsOn(); // keep the point numbering
  extract->Update();
  vtkCellArray* edges = extract->GetOutput()->GetLines();
  vtkDataArray* labels = scene.Clusters->GetOutput()->GetPointData()->GetArray("ToonLabel");
  vtkNew<vtkPolyData> mask;
  vtkNew<vtkPolyDataConnectivityFilter> connectivity;
  connectivity->SetInputData(mask);
  connectivity->SetExtractionModeToAllRegions();
  connectivity->ColorRegionsOn();
  for (auto _ : state)
  {
    vtkNew<vtkCellArray> lines;
    vtkNew<vtkCellArray> verts;
    for (vtkIdType p = 0; p < labels->GetNumberOfTuples(); ++p)
    {
      if (labels->GetTuple1(p) == 2.0)
      {
        verts->InsertNextCell(1, &p);
      }
    }
    vtkIdType size;
    const vtkIdType* ends;
    for (edges->InitTraversal(); edges->GetNextCell(size, ends);)
    {
      if (size == 2 && labels->GetTuple1(ends[0]) == 2.0 && labels->GetTuple1(ends[1]) == 2.0)
      {
        lines->InsertNextCell(2, ends);
      }
    }
    mask->Initialize();
    mask->SetPoints(extract->GetOutput()->GetPoints());
    mask->SetVerts(verts);
    mask->SetLines(lines);
    connectivity->Modified();
    connectivity->Update();
  }
  Counters(state, scene);
  state.counters["regions"] = static_cast<double>(connectivity->GetNumberOfExtractedRegions());
}

/// The largest cluster's perspective projector at the start view: position, centre, up,
/// extent and matrix.
struct LargestProjector
{
  double Position[3];
  double Center[3];
  double Up[3];
  double Extent = 1.0;
  double Matrix[16];
};

LargestProjector FindLargestProjector(bench::Scene& scene)
{
  scene.SetSearch("Exact");
  scene.Projectors->SetProjectionModeToPerspective();
  scene.SetSweepFrame(0);
  scene.Projectors->Update();
  vtkFieldData* fd = scene.Projectors->GetOutput()->GetFieldData();
  vtkDataArray* counts = fd->GetArray("HighlightVertexCount");
  LargestProjector projector{};
  vtkIdType best = -1;
  for (vtkIdType c = 0; c < counts->GetNumberOfTuples(); ++c)
  {
    if (best < 0 || counts->GetTuple1(c) > counts->GetTuple1(best))
    {
      best = c;
    }
  }
  if (best >= 0)
  {
    fd->GetArray("HighlightProjectorPosition")->GetTuple(best, projector.Position);
    fd->GetArray("HighlightCenter")->GetTuple(best, projector.Center);
    fd->GetArray("HighlightProjectorUp")->GetTuple(best, projector.Up);
    projector.Extent = fd->GetArray("HighlightProjectorExtent")->GetTuple1(best);
    fd->GetArray("HighlightProjectorMatrix")->GetTuple(best, projector.Matrix);
  }
  scene.Projectors->SetProjectionModeToOrthographic();
  return projector;
}

void TexCoordsVtk(benchmark::State& state, const MeshCase& mesh)
{
  bench::Scene& scene = SceneFor(mesh);
  LargestProjector projector = FindLargestProjector(scene);
  const double distance =
    std::sqrt(vtkMath::Distance2BetweenPoints(projector.Position, projector.Center));
  vtkNew<vtkProjectedTexture> peer;
  peer->SetInputData(scene.Mesh);
  peer->SetPosition(projector.Position);
  peer->SetFocalPoint(projector.Center);
  peer->SetUp(projector.Up);
  peer->SetAspectRatio(2.0 * projector.Extent / distance, 2.0 * projector.Extent / distance, 1.0);
  for (auto _ : state)
  {
    peer->Modified();
    peer->Update();
  }
  state.counters["points"] = static_cast<double>(scene.Mesh->GetNumberOfPoints());
}

void TexCoordsOurs(benchmark::State& state, const MeshCase& mesh)
{
  bench::Scene& scene = SceneFor(mesh);
  const LargestProjector projector = FindLargestProjector(scene);
  const double* m = projector.Matrix;
  vtkPoints* points = scene.Mesh->GetPoints();
  const vtkIdType n = points->GetNumberOfPoints();
  vtkNew<vtkFloatArray> tcoords;
  tcoords->SetNumberOfComponents(2);
  tcoords->SetNumberOfTuples(n);
  float* st = tcoords->GetPointer(0);
  for (auto _ : state)
  {
    for (vtkIdType p = 0; p < n; ++p)
    {
      double x[3];
      points->GetPoint(p, x);
      const double w = m[12] * x[0] + m[13] * x[1] + m[14] * x[2] + m[15];
      st[2 * p] =
        static_cast<float>(0.5 * ((m[0] * x[0] + m[1] * x[1] + m[2] * x[2] + m[3]) / w + 1.0));
      st[2 * p + 1] =
        static_cast<float>(0.5 * ((m[4] * x[0] + m[5] * x[1] + m[6] * x[2] + m[7]) / w + 1.0));
    }
    benchmark::DoNotOptimize(st);
  }
  state.counters["points"] = static_cast<double>(n);
}

void Tune(benchmark::internal::Benchmark* b, long points, bool slow = false)
{
  b->Unit(benchmark::kMillisecond);
  if (points >= 5'000'000L || (slow && points >= 500'000L))
  {
    b->Iterations(slow ? 1 : 5);
  }
  else if (slow && points >= 50'000L)
  {
    b->Iterations(3);
  }
}
}

int main(int argc, char** argv)
{
  const bench::Options options = bench::ParseOptions(argc, argv);
  const int cores = bench::AllCores();
  for (const bench::MeshCase& mesh : bench::Catalogue(options))
  {
    const std::string label = bench::MeshLabel(mesh);
    const long points = bench::EstimatedPoints(mesh);
    const bool paperMesh = mesh.Name == "sphere" || mesh.Name == "bunny00";
    for (int threads : { 1, cores })
    {
      for (const bool fast : { false, true })
      {
        Tune(benchmark::RegisterBenchmark(("Intensity/" + std::string(fast ? "float" : "all") +
                                            "/" + label + "/threads:" + std::to_string(threads))
                                            .c_str(),
               Intensity, mesh, threads, fast),
          points);
      }
      Tune(benchmark::RegisterBenchmark(
             ("Search/Exhaustive/" + label + "/threads:" + std::to_string(threads)).c_str(), Search,
             mesh, std::string("Exhaustive"), threads),
        points);
      Tune(benchmark::RegisterBenchmark(
             ("Frame/Exhaustive+MinRectangle/" + label + "/threads:" + std::to_string(threads))
               .c_str(),
             Frame, mesh, std::string("Exhaustive"), std::string("MinRectangle"), threads),
        points);
      if (cores == 1)
      {
        break;
      }
    }
    for (const char* mode : { "Randomized1%+coherence", "Randomized1%", "Exact" })
    {
      Tune(benchmark::RegisterBenchmark(
             ("Search/" + std::string(mode) + "/" + label + "/threads:1").c_str(), Search, mesh,
             std::string(mode), 1),
        points);
      Tune(benchmark::RegisterBenchmark(
             ("Frame/" + std::string(mode) + "+MinRectangle/" + label + "/threads:1").c_str(),
             Frame, mesh, std::string(mode), std::string("MinRectangle"), 1),
        points);
    }
    Tune(benchmark::RegisterBenchmark(("Frame/Exact+OBB/" + label + "/threads:1").c_str(), Frame,
           mesh, std::string("Exact"), std::string("OBB"), 1),
      points);
    Tune(benchmark::RegisterBenchmark(
           ("Frame/PassThrough/" + label + "/threads:1").c_str(), PassThrough, mesh),
      points);
    for (const char* up : { "MinRectangle", "OBB" })
    {
      Tune(benchmark::RegisterBenchmark(("Projectors/" + std::string(up) + "/" + label).c_str(),
             Projectors, mesh, std::string(up))
             ->UseManualTime(),
        points);
    }
    if (paperMesh)
    {
      Tune(benchmark::RegisterBenchmark(
             ("TexCoords/vtkProjectedTexture/" + label).c_str(), TexCoordsVtk, mesh),
        points);
      Tune(benchmark::RegisterBenchmark(
             ("TexCoords/ProjectorMatrix/" + label).c_str(), TexCoordsOurs, mesh),
        points);
    }
    // The peers take seconds per frame at 10^6 points: at most 2*10^6, and on the sphere and
    // the bunny only.
    if (paperMesh && points <= 2'000'000L)
    {
      Tune(benchmark::RegisterBenchmark(
             ("Peer/vtkPolyDataConnectivityFilter/" + label).c_str(), PeerScalarConnectivity, mesh),
        points, true);
      Tune(benchmark::RegisterBenchmark(
             ("Peer/vtkExtractEdges+vtkPolyDataConnectivityFilter/" + label).c_str(),
             PeerEdgeConnectivity, mesh),
        points, true);
    }
  }
  return bench::RunBenchmarks(argc, argv);
}
