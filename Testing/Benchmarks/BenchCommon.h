// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file BenchCommon.h
 * @brief What the benchmarks share: the meshes (a UV sphere of 10^3..10^7 points and the
 *        libcgal-demo meshes refined with VTK's Loop subdivision), the scene (camera, camera
 *        light, the cluster and projector filters), the SMP thread setting, benchmark names
 *        the report generator parses, and the accuracy measures against Exhaustive.
 *
 * Benchmark names are `Stage/variant/mesh` plus `/threads:N` where it matters; the
 * report generator (scripts/bench_report.py) reads them back, so keep that shape.
 */
#ifndef ToonHighlights_BenchCommon_h
#define ToonHighlights_BenchCommon_h

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkHighlightClusterFilter.h"
#include "vtkHighlightProjectorFilter.h"
#include "vtkLight.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"

#include <cstdint>
#include <string>
#include <vector>

namespace bench
{

/// One mesh of the catalogue: `sphere` with about `Points` points, or a libcgal-demo mesh
/// refined `Level` times by vtkLoopSubdivisionFilter (about 4^Level times its points).
struct MeshCase
{
  std::string Name;
  int Level = 0;
  long Points = 0; ///< the sphere's requested size; for real meshes filled in once loaded
};

/// Options every benchmark binary takes before Google Benchmark's own flags.
struct Options
{
  bool Smoke = false;           ///< --smoke: tiny meshes only, so ctest can run it in seconds
  long MaxPoints = 20'000'000L; ///< --max-points=N: leave out larger meshes
  bool Check = false;           ///< --check: the accuracy claims (see Claim) fail the run
};

/// Parses and removes --smoke, --check and --max-points=N from argv. Exits with a message
/// on a bad value.
Options ParseOptions(int& argc, char** argv);

/**
 * An accuracy claim the report makes (say, "Exact has recall 1"): with --check a false one
 * is printed and makes FinishClaims return 1, so the smoke runs in ctest assert them.
 */
void Claim(bool holds, const std::string& what);

/// Runs the registered benchmarks (Google Benchmark's own arguments), then prints the
/// claims that failed (with --check); the process's exit code (2: an unknown argument).
int RunBenchmarks(int& argc, char** argv);

/// About how many points the mesh has, without building it.
long EstimatedPoints(const MeshCase& mesh);

/// The meshes of a full run (or of a smoke run), smallest first within each family.
std::vector<MeshCase> Catalogue(const Options& options);

/// The mesh, built on first use; only the most recent one is kept (the 10^7 meshes are big).
vtkPolyData* LoadMesh(const MeshCase& mesh);

/// The mesh's name in benchmark names: `sphere.1000000` (requested size) or `bunny00.L2`
/// (refinement level); the real number of points is each benchmark's `points` counter.
std::string MeshLabel(const MeshCase& mesh);

/// Sets vtkSMPTools to `threads` threads: 1 is the Sequential backend, more is STDThread
/// (ParaView 5.11's VTK defaults to Sequential, where Initialize(n) changes nothing).
void SetThreads(int threads);

/// Number of cores of the machine.
int AllCores();

/// A camera framing the mesh, a camera light from the upper left (it follows the camera as
/// in an interactive view) in a renderer, an actor with the round-1 material (ka 0.1,
/// kd 0.7, ks 0.5, n 40), and the two filters on the mesh with specular threshold 1.0 (the
/// figures in docs/ were measured so) and MinRectangle up vectors.
struct Scene
{
  vtkSmartPointer<vtkPolyData> Mesh;
  vtkSmartPointer<vtkCamera> Camera;
  vtkSmartPointer<vtkLight> Light;
  vtkSmartPointer<vtkRenderer> Renderer;
  vtkSmartPointer<vtkActor> Actor;
  vtkNew<vtkHighlightClusterFilter> Clusters;
  vtkNew<vtkHighlightProjectorFilter> Projectors;

  explicit Scene(vtkPolyData* mesh);
  /// The camera turned `degrees` around the mesh's vertical axis from the start view.
  void SetAzimuth(double degrees);
  /// Frame `frame` of the timing sweep: the azimuth goes -10..10 degrees and back in one
  /// degree steps (a period of 40 frames), so every benchmark of a mesh sees the same views
  /// in the same order however many iterations it runs, and coherence works as in an
  /// animation.
  void SetSweepFrame(std::int64_t frame);
  /// The cluster filter's search by its benchmark name: `Exhaustive`, `Exact`,
  /// `Randomized1%` or `Randomized1%+coherence` (sample fraction 0.01).
  void SetSearch(const std::string& mode);

private:
  double StartPosition[3];
  double StartViewUp[3];
};

/// Exhaustive's answer for one view, kept to compare other searches with.
struct Reference
{
  std::vector<std::int32_t> ClusterId; ///< per point, -1 outside clusters
  std::vector<std::int64_t> ClusterSize;
  std::int64_t Specular = 0;
};

/// The reference from a cluster filter's output (any mode; Exhaustive for ground truth).
Reference MakeReference(vtkPolyData* clusterOutput);

/// Sums over frames of what a search found against the reference.
struct Agreement
{
  std::int64_t ReferenceVertices = 0;
  std::int64_t FoundVertices = 0;
  std::int64_t CommonVertices = 0;
  std::int64_t ReferenceClusters = 0;
  std::int64_t FoundClusters = 0;
  std::int64_t MatchedClusters = 0; ///< found clusters with exactly a reference cluster's points
  double WorstVertexRecall = 1.0;   ///< over the frames with any reference vertex

  /// Adds one frame: `found` against `reference` (both from MakeReference).
  void Add(const Reference& reference, const Reference& found);

  double VertexRecall() const;
  double VertexPrecision() const;
  double ClusterRecall() const;
  double ClusterPrecision() const;
};

/// Angle in degrees between two directions taken as lines (the sign of an up vector does
/// not change a symmetric pattern's look): in [0, 90].
double LineAngleDegrees(const double* a, const double* b);

}

#endif
