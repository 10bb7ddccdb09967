// SPDX-License-Identifier: BSD-3-Clause
#include "BenchCommon.h"

#include "ToonScene.h"

#include "vtkCleanPolyData.h"
#include "vtkDataArray.h"
#include "vtkLoopSubdivisionFilter.h"
#include "vtkMath.h"
#include "vtkPointData.h"
#include "vtkSMPTools.h"
#include "vtkSphereSource.h"
#include "vtkTriangleFilter.h"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <thread>
#include <unordered_map>

namespace bench
{

namespace
{
bool& CheckClaims()
{
  static bool check = false;
  return check;
}

std::vector<std::string>& FailedClaims()
{
  static std::vector<std::string> failed;
  return failed;
}
}

void Claim(bool holds, const std::string& what)
{
  if (CheckClaims() && !holds)
  {
    FailedClaims().push_back(what);
  }
}

int RunBenchmarks(int& argc, char** argv)
{
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv))
  {
    return 2;
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  for (const std::string& what : FailedClaims())
  {
    std::fprintf(stderr, "claim failed: %s\n", what.c_str());
  }
  return FailedClaims().empty() ? 0 : 1;
}

Options ParseOptions(int& argc, char** argv)
{
  // The benchmarks choose the threads themselves (SetThreads): the filters must not.
  vtkHighlightClusterFilter::SetAutomaticThreading(false);
  Options options;
  int kept = 1;
  for (int a = 1; a < argc; ++a)
  {
    const char* arg = argv[a];
    if (std::strcmp(arg, "--smoke") == 0)
    {
      options.Smoke = true;
    }
    else if (std::strcmp(arg, "--check") == 0)
    {
      options.Check = true;
      CheckClaims() = true;
    }
    else if (std::strncmp(arg, "--max-points=", 13) == 0)
    {
      char* end = nullptr;
      options.MaxPoints = std::strtol(arg + 13, &end, 10);
      if (*end != '\0' || options.MaxPoints <= 0)
      {
        std::fprintf(
          stderr, "%s: --max-points wants a positive integer, got '%s'\n", argv[0], arg + 13);
        std::exit(2);
      }
    }
    else
    {
      argv[kept++] = argv[a];
    }
  }
  argc = kept;
  return options;
}

long EstimatedPoints(const MeshCase& mesh)
{
  // The originals' sizes; Loop subdivision multiplies the points by about 4 per level.
  static const std::unordered_map<std::string, long> base = { { "bunny00", 37706 },
    { "elephant", 2775 }, { "fandisk", 6475 }, { "cow", 2904 } };
  const auto it = base.find(mesh.Name);
  return it == base.end() ? mesh.Points : it->second << (2 * mesh.Level);
}

std::vector<MeshCase> Catalogue(const Options& options)
{
  std::vector<MeshCase> meshes;
  if (options.Smoke)
  {
    meshes = { { "sphere", 0, 1000 }, { "elephant", 0, 0 } };
  }
  else
  {
    for (long points : { 1000L, 10000L, 100000L, 1000000L, 10000000L })
    {
      meshes.push_back({ "sphere", 0, points });
    }
    // bunny00 has 37,706 points: 4 levels reach 9.6M. The small meshes (2.8k-6.5k) are
    // refined to about 10^5 and 10^6.
    for (int level : { 0, 1, 2, 3, 4 })
    {
      meshes.push_back({ "bunny00", level, 0 });
    }
    for (const char* name : { "elephant", "fandisk", "cow" })
    {
      for (int level : { 0, 2, 4 })
      {
        meshes.push_back({ name, level, 0 });
      }
    }
  }
  std::vector<MeshCase> kept;
  for (const MeshCase& mesh : meshes)
  {
    if (EstimatedPoints(mesh) <= options.MaxPoints)
    {
      kept.push_back(mesh);
    }
  }
  return kept;
}

namespace
{
std::string Key(const MeshCase& mesh)
{
  return mesh.Name + "/" + std::to_string(mesh.Level) + "/" + std::to_string(mesh.Points);
}

vtkSmartPointer<vtkPolyData> BuildMesh(const MeshCase& mesh)
{
  if (mesh.Name == "sphere")
  {
    const int resolution = static_cast<int>(std::sqrt(static_cast<double>(mesh.Points)));
    vtkNew<vtkSphereSource> source;
    source->SetThetaResolution(resolution);
    source->SetPhiResolution(resolution);
    source->Update();
    return source->GetOutput();
  }
  std::string error;
  vtkSmartPointer<vtkPolyData> original =
    toonscene::ReadMesh(std::string(TOONHIGHLIGHTS_MESH_DIR) + "/" + mesh.Name + ".off", &error);
  if (!original)
  {
    std::fprintf(stderr, "benchmark mesh: %s\n", error.c_str());
    std::exit(1);
  }
  if (mesh.Level == 0)
  {
    return original;
  }
  // Loop subdivision wants one triangle mesh without duplicate points.
  vtkNew<vtkCleanPolyData> clean;
  clean->SetInputData(original);
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputConnection(clean->GetOutputPort());
  vtkNew<vtkLoopSubdivisionFilter> subdivide;
  subdivide->SetInputConnection(triangles->GetOutputPort());
  subdivide->SetNumberOfSubdivisions(mesh.Level);
  subdivide->Update();
  vtkSmartPointer<vtkPolyData> refined = subdivide->GetOutput();
  if (refined->GetNumberOfPoints() == 0)
  {
    std::fprintf(stderr, "benchmark mesh: subdividing %s failed\n", mesh.Name.c_str());
    std::exit(1);
  }
  return refined;
}
}

vtkPolyData* LoadMesh(const MeshCase& mesh)
{
  static std::string cachedKey;
  static vtkSmartPointer<vtkPolyData> cached;
  const std::string key = Key(mesh);
  if (key != cachedKey)
  {
    cached = nullptr; // free the previous (possibly 10^7-point) mesh first
    cached = BuildMesh(mesh);
    cachedKey = key;
  }
  return cached;
}

std::string MeshLabel(const MeshCase& mesh)
{
  return mesh.Name == "sphere" ? "sphere." + std::to_string(mesh.Points)
                               : mesh.Name + ".L" + std::to_string(mesh.Level);
}

void SetThreads(int threads)
{
  if (threads <= 1)
  {
    vtkSMPTools::SetBackend("Sequential");
    return;
  }
  if (!vtkSMPTools::SetBackend("STDThread"))
  {
    std::fprintf(stderr, "vtkSMPTools has no STDThread backend: threaded runs are sequential\n");
  }
  vtkSMPTools::Initialize(threads);
}

int AllCores()
{
  return std::max(1U, std::thread::hardware_concurrency());
}

Scene::Scene(vtkPolyData* mesh)
  : Mesh(mesh)
{
  this->Camera = toonscene::MakeCamera(mesh, 20.0, 15.0);
  this->Camera->GetPosition(this->StartPosition);
  this->Camera->GetViewUp(this->StartViewUp);
  this->Light = vtkSmartPointer<vtkLight>::New();
  this->Light->SetLightTypeToCameraLight();
  this->Light->SetPositional(false);
  this->Light->SetPosition(-1.0, 1.0, 2.0);
  this->Light->SetFocalPoint(0.0, 0.0, 0.0);
  this->Renderer = toonscene::MakeRenderer(this->Camera, { this->Light.Get() });
  this->Actor = toonscene::MakeActor(0.1, 0.7, 0.5, 40.0);
  this->Clusters->SetInputData(mesh);
  this->Clusters->SetRenderer(this->Renderer);
  this->Clusters->SetProp3D(this->Actor);
  this->Clusters->SetSpecularThreshold(1.0);
  this->Clusters->SetSampleFraction(0.01);
  this->Projectors->SetInputConnection(this->Clusters->GetOutputPort());
  this->Projectors->SetUpVectorModeToMinRectangle();
}

void Scene::SetAzimuth(double degrees)
{
  this->Camera->SetPosition(this->StartPosition);
  this->Camera->SetViewUp(this->StartViewUp);
  this->Camera->Azimuth(degrees);
}

void Scene::SetSearch(const std::string& mode)
{
  if (mode == "Exhaustive")
  {
    this->Clusters->SetSearchModeToExhaustive();
  }
  else if (mode == "Exact")
  {
    this->Clusters->SetSearchModeToExact();
  }
  else
  {
    this->Clusters->SetSearchModeToRandomized();
    this->Clusters->SetSampleFraction(0.01);
    this->Clusters->SetFrameCoherence(mode == "Randomized1%+coherence");
  }
}

void Scene::SetSweepFrame(std::int64_t frame)
{
  const std::int64_t t = frame % 40;
  this->SetAzimuth(static_cast<double>(t < 20 ? t - 10 : 30 - t));
}

Reference MakeReference(vtkPolyData* clusterOutput)
{
  Reference reference;
  vtkDataArray* ids = clusterOutput->GetPointData()->GetArray("HighlightClusterId");
  const vtkIdType n = ids ? ids->GetNumberOfTuples() : 0;
  reference.ClusterId.resize(static_cast<std::size_t>(n));
  for (vtkIdType p = 0; p < n; ++p)
  {
    const auto c = static_cast<std::int32_t>(ids->GetTuple1(p));
    reference.ClusterId[static_cast<std::size_t>(p)] = c;
    if (c >= 0)
    {
      if (static_cast<std::size_t>(c) >= reference.ClusterSize.size())
      {
        reference.ClusterSize.resize(static_cast<std::size_t>(c) + 1, 0);
      }
      ++reference.ClusterSize[static_cast<std::size_t>(c)];
      ++reference.Specular;
    }
  }
  return reference;
}

void Agreement::Add(const Reference& reference, const Reference& found)
{
  const std::size_t n = std::min(reference.ClusterId.size(), found.ClusterId.size());
  std::int64_t common = 0;
  // Found cluster c matches reference cluster r when every point of c is in r and the
  // sizes agree: -1 not yet seen, -2 broken.
  std::vector<std::int64_t> match(found.ClusterSize.size(), -1);
  for (std::size_t p = 0; p < n; ++p)
  {
    const std::int32_t r = reference.ClusterId[p];
    const std::int32_t c = found.ClusterId[p];
    if (c < 0)
    {
      continue;
    }
    common += r >= 0 ? 1 : 0;
    std::int64_t& m = match[static_cast<std::size_t>(c)];
    m = (r < 0 || (m != -1 && m != r)) ? -2 : r;
  }
  std::int64_t matched = 0;
  for (std::size_t c = 0; c < match.size(); ++c)
  {
    if (match[c] >= 0 &&
      reference.ClusterSize[static_cast<std::size_t>(match[c])] == found.ClusterSize[c])
    {
      ++matched;
    }
  }
  this->ReferenceVertices += reference.Specular;
  this->FoundVertices += found.Specular;
  this->CommonVertices += common;
  this->ReferenceClusters += static_cast<std::int64_t>(reference.ClusterSize.size());
  this->FoundClusters += static_cast<std::int64_t>(found.ClusterSize.size());
  this->MatchedClusters += matched;
  if (reference.Specular > 0)
  {
    this->WorstVertexRecall = std::min(this->WorstVertexRecall,
      static_cast<double>(common) / static_cast<double>(reference.Specular));
  }
}

namespace
{
double Ratio(std::int64_t a, std::int64_t b)
{
  return b > 0 ? static_cast<double>(a) / static_cast<double>(b) : 1.0;
}
}

double Agreement::VertexRecall() const
{
  return Ratio(this->CommonVertices, this->ReferenceVertices);
}

double Agreement::VertexPrecision() const
{
  return Ratio(this->CommonVertices, this->FoundVertices);
}

double Agreement::ClusterRecall() const
{
  return Ratio(this->MatchedClusters, this->ReferenceClusters);
}

double Agreement::ClusterPrecision() const
{
  return Ratio(this->MatchedClusters, this->FoundClusters);
}

double LineAngleDegrees(const double* a, const double* b)
{
  const double la = vtkMath::Norm(a);
  const double lb = vtkMath::Norm(b);
  if (!(la > 0.0) || !(lb > 0.0))
  {
    return 90.0;
  }
  double cross[3];
  vtkMath::Cross(a, b, cross);
  return vtkMath::DegreesFromRadians(
    std::atan2(vtkMath::Norm(cross), std::abs(vtkMath::Dot(a, b))));
}

}
