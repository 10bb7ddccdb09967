// SPDX-License-Identifier: BSD-3-Clause
// Helpers shared by the filter tests: meshes, views, partitions and the VTK oracle.
#ifndef ToonHighlights_FilterTestUtilities_h
#define ToonHighlights_FilterTestUtilities_h

#include "ToonScene.h" // for toonscene::EventRecorder
#include "vtkCamera.h"
#include "vtkHighlightClusterFilter.h"
#include "vtkHighlightProjectorFilter.h"
#include "vtkLight.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <array>
#include <initializer_list>
#include <set>
#include <string>
#include <vector>

class vtkActor;
class vtkCamera;
class vtkCellArray;
class vtkRenderWindow;
class vtkRenderer;
class vtkDataArray;
class vtkImageData;
class vtkHighlightClusterFilter;
class vtkLight;
class vtkPolyData;

namespace toontest
{
/// The six libcgal-demo meshes the tests use, extracted into the build tree.
const std::vector<std::string>& RealMeshNames();

/// Reads `name`.off from the build tree's mesh directory; fails the test when missing.
vtkSmartPointer<vtkPolyData> LoadRealMesh(const std::string& name);

using Partition = std::set<std::set<long long>>;

/// The partition in the filter's HighlightClusterId array, as sets of point ids.
Partition ClusterPartition(vtkPolyData* output);

/**
 * The oracle: VTK's own edge extraction and connectivity. Builds the mesh's edges with
 * vtkExtractEdges, keeps those whose two ends are labelled specular (plus a vertex cell
 * for each specular point) and lets vtkPolyDataConnectivityFilter colour the regions.
 */
Partition ConnectivityOraclePartition(vtkPolyData* labelledOutput);

/// A new cell array of the cells of `cells` listed from cell `shift` on (wrapping round):
/// another connectivity for the same surface, or (shift 0) a copy of the same one.
vtkSmartPointer<vtkCellArray> ShiftedCells(vtkCellArray* cells, vtkIdType shift);

/// True when both arrays exist and hold the same bytes (empty arrays included).
bool SameBytes(vtkDataArray* a, vtkDataArray* b);

/**
 * True when two ToonIntensity arrays agree as Eq. (1) promises across search modes
 * (FastShading.h): exactly on the points `labels` (ToonLabel) marks specular, within float
 * precision (1e-5 relative) elsewhere; the Exhaustive pass computes in float what the
 * sparse searches compute in double.
 */
bool SameIntensities(vtkDataArray* a, vtkDataArray* b, vtkDataArray* labels);

/// (s, t) of `p` through a row-major world -> clip matrix (HighlightProjectorMatrix).
std::array<double, 2> TextureCoordinates(const double m[16], const double p[3]);

/// Pixels of two RGB(A) images of the same size that differ by more than `tolerance` in a
/// channel (-1 when the sizes differ).
int DifferingPixels(vtkImageData* a, vtkImageData* b, int tolerance);

/// The window's RGB pixels from its back buffer (a copy), drawn again first unless
/// `rerender` is false (the frame just rendered is the one wanted).
vtkSmartPointer<vtkImageData> WindowPixels(vtkRenderWindow* window, bool rerender = true);

/**
 * What a test gives a cluster filter in place of a rendered scene: a renderer whose active
 * camera is `camera` and whose lights are `lights` (none: VTK's headlight), and an actor
 * with the shiny toon material ka 0.1, kd 0.7, ks 0.5 and specular power `power`. It sets
 * both on `filter` and keeps them alive (the filter does not).
 */
struct ToonView
{
  ToonView(vtkHighlightClusterFilter* filter, vtkCamera* camera,
    std::initializer_list<vtkLight*> lights = {}, double power = 40.0);
  vtkSmartPointer<vtkRenderer> Renderer;
  vtkSmartPointer<vtkActor> Actor;
};

/// Counts an object's errors (and keeps their messages) or an algorithm's executions.
using EventCounter = toonscene::EventRecorder;

/**
 * Cluster filter + projector filter on `mesh`, seen from MakeCamera(mesh, azimuth,
 * elevation) under the key light with specular power 15 and specular threshold 0.85; both
 * filters' errors counted in Errors.
 */
struct FilterPipeline
{
  vtkNew<vtkHighlightClusterFilter> Clusters;
  vtkNew<vtkHighlightProjectorFilter> Projectors;
  vtkNew<EventCounter> Errors;
  vtkSmartPointer<vtkCamera> Camera;
  ToonView View;

  explicit FilterPipeline(vtkPolyData* mesh, double azimuth = 0.0, double elevation = 0.0)
    : Camera(toonscene::MakeCamera(mesh, azimuth, elevation))
    , View(this->Clusters, this->Camera, { toonscene::MakeKeyLight().Get() }, 15.0)
  {
    this->Clusters->SetInputData(mesh);
    this->Clusters->SetSpecularThreshold(0.85);
    this->Projectors->SetInputConnection(this->Clusters->GetOutputPort());
    this->Clusters->AddObserver(vtkCommand::ErrorEvent, this->Errors);
    this->Projectors->AddObserver(vtkCommand::ErrorEvent, this->Errors);
  }

  vtkPolyData* Run()
  {
    this->Projectors->Update();
    return this->Projectors->GetOutput();
  }
};
}

#endif
