// SPDX-License-Identifier: BSD-3-Clause
// What accuracy costs in time, knob by knob, along a 72-step camera orbit (5 degrees a step,
// one full turn): each benchmark iteration is one frame, timed by hand (manual time), and
// compared, untimed, with the Exhaustive answer of the same frame.
//
//   Accuracy/Search/<variant>/<mesh>     recall and precision of specular vertices and of
//                                        clusters against Exhaustive: Exact, Exhaustive,
//                                        Randomized at sample fractions 1e-4..1, coherence
//                                        on and off
//   Accuracy/UpVector/<variant>/<mesh>   the projector filter alone: angle of each up-vector
//                                        mode (and OBB point cap) to the OBB mode's (cap 64;
//                                        the caps against the uncapped OBB), and how far the
//                                        up vector turns between consecutive frames
#include "BenchCommon.h"

#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkPointData.h"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace
{
using bench::MeshCase;

int Frames(const bench::Options& options)
{
  return options.Smoke ? 4 : 72;
}

int OrbitFrames = 72;

double Azimuth(std::int64_t frame)
{
  return 360.0 * static_cast<double>(frame) / static_cast<double>(OrbitFrames);
}

double Seconds(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

/// The scene of one mesh and Exhaustive's clusters for every frame of the orbit (computed
/// once, untimed); the search variants share the scene's cluster filter, so the mesh graph
/// and the patches are built once per mesh.
struct SearchScene
{
  std::unique_ptr<bench::Scene> Scene;
  std::vector<bench::Reference> References;
};

SearchScene& SearchSceneFor(const MeshCase& mesh)
{
  static std::string key;
  static SearchScene shared;
  const std::string label = bench::MeshLabel(mesh);
  if (key != label)
  {
    shared.Scene.reset();
    shared.References.clear();
    shared.Scene = std::make_unique<bench::Scene>(bench::LoadMesh(mesh));
    for (int f = 0; f < OrbitFrames; ++f)
    {
      shared.Scene->SetAzimuth(Azimuth(f));
      shared.Scene->Clusters->Update();
      shared.References.push_back(bench::MakeReference(shared.Scene->Clusters->GetOutput()));
    }
    key = label;
  }
  return shared;
}

struct SearchVariant
{
  std::string Name;
  int Mode = vtkHighlightClusterFilter::Exhaustive;
  double Fraction = 1.0;
  bool Coherence = false;
};

void SearchAccuracy(benchmark::State& state, const MeshCase& mesh, const SearchVariant& variant)
{
  SearchScene& shared = SearchSceneFor(mesh);
  const std::vector<bench::Reference>& references = shared.References;
  bench::Scene& scene = *shared.Scene;
  scene.Clusters->SetSearchMode(variant.Mode);
  scene.Clusters->SetSampleFraction(variant.Fraction);
  scene.Clusters->SetFrameCoherence(variant.Coherence);
  scene.Clusters->SetRandomSeed(42);
  scene.Clusters->ResetCoherence();
  // One frame before the orbit starts, as in an animation under way (and the patches of
  // the exact search are built then, once per mesh, as in an application).
  scene.SetAzimuth(-Azimuth(1));
  scene.Clusters->Update();
  bench::Agreement agreement;
  double shaded = 0.0;
  std::int64_t frame = 0;
  for (auto _ : state)
  {
    scene.SetAzimuth(Azimuth(frame));
    const auto start = std::chrono::steady_clock::now();
    scene.Clusters->Update();
    state.SetIterationTime(Seconds(start));
    agreement.Add(references[static_cast<std::size_t>(frame % OrbitFrames)],
      bench::MakeReference(scene.Clusters->GetOutput()));
    shaded += static_cast<double>(scene.Clusters->GetNumberOfShadedPoints());
    ++frame;
  }
  const std::string label = variant.Name + " on " + bench::MeshLabel(mesh);
  const bool complete = agreement.VertexRecall() == 1.0 && agreement.VertexPrecision() == 1.0 &&
    agreement.ClusterRecall() == 1.0 && agreement.ClusterPrecision() == 1.0;
  if (variant.Mode != vtkHighlightClusterFilter::Randomized || variant.Fraction == 1.0)
  {
    bench::Claim(complete, label + ": recall and precision 1 against Exhaustive");
  }
  else
  {
    // Randomized shades only what it finds: never a wrong vertex or cluster.
    bench::Claim(agreement.VertexPrecision() == 1.0 && agreement.ClusterPrecision() == 1.0,
      label + ": precision 1");
  }
  state.counters["points"] = static_cast<double>(scene.Mesh->GetNumberOfPoints());
  state.counters["fraction"] = variant.Fraction;
  state.counters["coherence"] = variant.Coherence ? 1.0 : 0.0;
  state.counters["vertex_recall"] = agreement.VertexRecall();
  state.counters["vertex_precision"] = agreement.VertexPrecision();
  state.counters["cluster_recall"] = agreement.ClusterRecall();
  state.counters["cluster_precision"] = agreement.ClusterPrecision();
  state.counters["worst_frame_vertex_recall"] = agreement.WorstVertexRecall;
  state.counters["shaded_per_frame"] =
    shaded / static_cast<double>(std::max<std::int64_t>(frame, 1));
  state.counters["clusters_per_frame"] = static_cast<double>(agreement.ReferenceClusters) /
    static_cast<double>(std::max<std::int64_t>(frame, 1));
}

struct UpVariant
{
  std::string Name;
  int Mode = vtkHighlightProjectorFilter::OBB;
  int Cap = 64;
};

/// Per frame: each cluster's up vector and its point ids' cluster array.
struct UpRun
{
  std::vector<std::vector<std::array<double, 3>>> Ups;
  std::vector<std::vector<std::int32_t>> ClusterIds;
  double Seconds = 0.0;
};

UpRun RunUpVectors(const MeshCase& mesh, const UpVariant& variant)
{
  UpRun run;
  bench::Scene scene(bench::LoadMesh(mesh));
  scene.Projectors->SetUpVectorMode(variant.Mode);
  scene.Projectors->SetObbPointCap(variant.Cap);
  for (std::int64_t frame = 0; frame < OrbitFrames; ++frame)
  {
    scene.SetAzimuth(Azimuth(frame));
    scene.Clusters->Update();
    const auto start = std::chrono::steady_clock::now();
    scene.Projectors->Update();
    run.Seconds += Seconds(start);
    vtkPolyData* out = scene.Projectors->GetOutput();
    vtkDataArray* up = out->GetFieldData()->GetArray("HighlightProjectorUp");
    std::vector<std::array<double, 3>> ups(static_cast<std::size_t>(up->GetNumberOfTuples()));
    for (vtkIdType c = 0; c < up->GetNumberOfTuples(); ++c)
    {
      up->GetTuple(c, ups[static_cast<std::size_t>(c)].data());
    }
    run.Ups.push_back(ups);
    run.ClusterIds.push_back(bench::MakeReference(out).ClusterId);
  }
  return run;
}

/// The reference runs (OBB cap 64, OBB uncapped), kept per mesh.
const UpRun& ReferenceUps(const MeshCase& mesh, int cap)
{
  static std::map<std::string, UpRun> runs;
  const std::string key = bench::MeshLabel(mesh) + "/" + std::to_string(cap);
  auto it = runs.find(key);
  if (it == runs.end())
  {
    it =
      runs.emplace(key, RunUpVectors(mesh, { "OBB", vtkHighlightProjectorFilter::OBB, cap })).first;
  }
  return it->second;
}

struct Spread
{
  std::vector<double> Values;
  double Mean() const
  {
    double sum = 0.0;
    for (double v : this->Values)
    {
      sum += v;
    }
    return this->Values.empty() ? 0.0 : sum / static_cast<double>(this->Values.size());
  }
  double Quantile(double q)
  {
    if (this->Values.empty())
    {
      return 0.0;
    }
    std::sort(this->Values.begin(), this->Values.end());
    return this->Values[static_cast<std::size_t>(q * static_cast<double>(this->Values.size() - 1))];
  }
};

void UpVectorAccuracy(
  benchmark::State& state, const MeshCase& mesh, const UpVariant& variant, int referenceCap)
{
  const UpRun& reference = ReferenceUps(mesh, referenceCap);
  UpRun run;
  for (auto _ : state)
  {
    run = RunUpVectors(mesh, variant);
    state.SetIterationTime(run.Seconds / static_cast<double>(OrbitFrames)); // per frame
  }
  Spread toReference;
  Spread turn;
  std::int64_t clusters = 0;
  for (std::size_t f = 0; f < run.Ups.size(); ++f)
  {
    clusters += static_cast<std::int64_t>(run.Ups[f].size());
    for (std::size_t c = 0; c < run.Ups[f].size() && c < reference.Ups[f].size(); ++c)
    {
      toReference.Values.push_back(
        bench::LineAngleDegrees(run.Ups[f][c].data(), reference.Ups[f][c].data()));
    }
    if (f == 0)
    {
      continue;
    }
    // Cluster c now follows the cluster of the previous frame it shares most points with.
    std::vector<std::map<std::int32_t, int>> overlap(run.Ups[f].size());
    const std::vector<std::int32_t>& now = run.ClusterIds[f];
    const std::vector<std::int32_t>& before = run.ClusterIds[f - 1];
    for (std::size_t p = 0; p < now.size(); ++p)
    {
      if (now[p] >= 0 && before[p] >= 0)
      {
        ++overlap[static_cast<std::size_t>(now[p])][before[p]];
      }
    }
    for (std::size_t c = 0; c < overlap.size(); ++c)
    {
      if (overlap[c].empty())
      {
        continue;
      }
      const auto best = std::max_element(overlap[c].begin(), overlap[c].end(),
        [](const auto& a, const auto& b) { return a.second < b.second; });
      turn.Values.push_back(bench::LineAngleDegrees(
        run.Ups[f][c].data(), run.Ups[f - 1][static_cast<std::size_t>(best->first)].data()));
    }
  }
  if (variant.Mode == vtkHighlightProjectorFilter::OBB && variant.Cap == referenceCap)
  {
    bench::Claim(toReference.Quantile(1.0) == 0.0,
      "OBB against itself on " + bench::MeshLabel(mesh) + ": angle 0 (deterministic)");
  }
  state.counters["points"] = static_cast<double>(bench::LoadMesh(mesh)->GetNumberOfPoints());
  state.counters["cap"] = variant.Mode == vtkHighlightProjectorFilter::OBB ? variant.Cap : 0;
  state.counters["reference_cap"] = referenceCap;
  state.counters["angle_to_reference_mean"] = toReference.Mean();
  state.counters["angle_to_reference_p95"] = toReference.Quantile(0.95);
  state.counters["turn_mean"] = turn.Mean();
  state.counters["turn_p95"] = turn.Quantile(0.95);
  state.counters["turn_max"] = turn.Quantile(1.0);
  state.counters["clusters_per_frame"] =
    static_cast<double>(clusters) / static_cast<double>(std::max<std::size_t>(run.Ups.size(), 1));
  state.counters["ms_per_frame"] =
    1e3 * run.Seconds / static_cast<double>(std::max<std::size_t>(run.Ups.size(), 1));
}
}

int main(int argc, char** argv)
{
  const bench::Options options = bench::ParseOptions(argc, argv);
  OrbitFrames = Frames(options);
  std::vector<MeshCase> searchMeshes;
  std::vector<MeshCase> upMeshes;
  if (options.Smoke)
  {
    searchMeshes = { { "elephant", 0, 0 } };
    upMeshes = { { "elephant", 0, 0 } };
  }
  else
  {
    searchMeshes = { { "elephant", 0, 0 }, { "bunny00", 0, 0 }, { "sphere", 0, 1000000 },
      { "bunny00", 2, 0 }, { "elephant", 4, 0 } };
    upMeshes = { { "elephant", 0, 0 }, { "bunny00", 0, 0 } };
  }
  std::vector<SearchVariant> searches = { { "Exhaustive", vtkHighlightClusterFilter::Exhaustive },
    { "Exact", vtkHighlightClusterFilter::Exact } };
  const std::vector<double> fractions = options.Smoke
    ? std::vector<double>{ 0.01, 1.0 }
    : std::vector<double>{ 1e-4, 3e-4, 1e-3, 3e-3, 1e-2, 3e-2, 0.1, 0.3, 1.0 };
  for (bool coherence : { true, false })
  {
    for (double fraction : fractions)
    {
      char name[64];
      std::snprintf(name, sizeof(name), "Randomized%g%s", fraction, coherence ? "+coherence" : "");
      searches.push_back({ name, vtkHighlightClusterFilter::Randomized, fraction, coherence });
    }
  }
  for (const MeshCase& mesh : searchMeshes)
  {
    if (bench::EstimatedPoints(mesh) > options.MaxPoints)
    {
      continue;
    }
    for (const SearchVariant& variant : searches)
    {
      benchmark::RegisterBenchmark(
        ("Accuracy/Search/" + variant.Name + "/" + bench::MeshLabel(mesh)).c_str(), SearchAccuracy,
        mesh, variant)
        ->Iterations(OrbitFrames)
        ->UseManualTime()
        ->Unit(benchmark::kMillisecond);
    }
  }
  const std::vector<UpVariant> ups = { { "OBB", vtkHighlightProjectorFilter::OBB, 64 },
    { "PCA", vtkHighlightProjectorFilter::PCA, 64 },
    { "MinRectangle", vtkHighlightProjectorFilter::MinRectangle, 64 },
    { "Curvature", vtkHighlightProjectorFilter::Curvature, 64 } };
  const std::vector<int> caps =
    options.Smoke ? std::vector<int>{ 8 } : std::vector<int>{ 8, 16, 32, 64, 128, 256 };
  for (const MeshCase& mesh : upMeshes)
  {
    for (const UpVariant& variant : ups)
    {
      benchmark::RegisterBenchmark(
        ("Accuracy/UpVector/" + variant.Name + "/" + bench::MeshLabel(mesh)).c_str(),
        UpVectorAccuracy, mesh, variant, 64)
        ->Iterations(1)
        ->UseManualTime()
        ->Unit(benchmark::kMillisecond);
    }
    // The cap against CGAL's optimizer on the whole hull (1 << 30: no cap).
    for (int cap : caps)
    {
      benchmark::RegisterBenchmark(
        ("Accuracy/ObbCap/" + std::to_string(cap) + "/" + bench::MeshLabel(mesh)).c_str(),
        UpVectorAccuracy, mesh, UpVariant{ "OBB", vtkHighlightProjectorFilter::OBB, cap }, 1 << 30)
        ->Iterations(1)
        ->UseManualTime()
        ->Unit(benchmark::kMillisecond);
    }
  }
  return bench::RunBenchmarks(argc, argv);
}
