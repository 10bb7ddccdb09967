// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file ToonScene.h
 * @brief The built-in default scene shared by the command-line tools and the tests:
 *        a subdivided icosahedron on the unit sphere, a camera framing a mesh, a light.
 */
#ifndef ToonHighlights_ToonScene_h
#define ToonHighlights_ToonScene_h

#include "vtkCommand.h"
#include "vtkPolyDataAlgorithm.h"
#include "vtkSmartPointer.h"

#include <functional>
#include <initializer_list>
#include <map>
#include <set>
#include <string>
#include <vector>

class vtkActor;
class vtkCamera;
class vtkImageData;
class vtkLight;
class vtkPolyData;
class vtkRenderer;

namespace toonscene
{

/// An icosahedron subdivided `levels` times (Loop), points pushed onto the unit sphere,
/// with exact sphere normals. Level 4 has 2,562 vertices, like the paper's sphere.
vtkSmartPointer<vtkPolyData> MakeSphere(int levels = 4);

/// Reads a mesh file; on failure returns nullptr and sets `error` to one line.
vtkSmartPointer<vtkPolyData> ReadMesh(const std::string& fileName, std::string* error);

/// A perspective camera looking at the mesh's bounding sphere from +z (rotated by
/// azimuth/elevation degrees), at a distance that frames it.
vtkSmartPointer<vtkCamera> MakeCamera(
  vtkPolyData* mesh, double azimuth = 0.0, double elevation = 0.0, double zoom = 1.0);

/// The default key light: a directional camera light from the upper left in front of the
/// camera, (-1, 1, 2) in the camera's frame, so it follows the view.
vtkSmartPointer<vtkLight> MakeKeyLight();

/// A renderer (without a window) whose active camera is `camera` and whose lights are
/// `lights` (none: the headlight VTK creates), for the cluster filter's SetRenderer.
vtkSmartPointer<vtkRenderer> MakeRenderer(
  vtkCamera* camera, std::initializer_list<vtkLight*> lights = {});

/// An actor whose vtkProperty is a shiny toon material: ambient `ka`, diffuse `kd`,
/// specular `ks`, specular power `n` (the scene of the tests and benchmarks).
vtkSmartPointer<vtkActor> MakeActor(
  double ka = 0.1, double kd = 0.7, double ks = 0.5, double n = 40.0);

/// The command line as vtksys::CommandLineArguments parsed it for ParseCommandLine.
struct CommandLine
{
  /// Each valued option's values in order (an option given twice has two).
  std::map<std::string, std::vector<std::string>> Values;
  std::set<std::string> Flags;
  /// The arguments that are no option (the mesh).
  std::vector<std::string> Positional;
  /// The last value of `option`, or nullptr when it was not given.
  const std::string* Last(const std::string& option) const;
};

/// Parses argv with vtksys::CommandLineArguments: the `valued` options take the next
/// argument (repeatable), the `flags` none. Returns an error line, or empty: the option at
/// the end without its value, or an unknown option.
std::string ParseCommandLine(int argc, char* argv[], const std::vector<std::string>& valued,
  const std::vector<std::string>& flags, CommandLine& line);

/// Writes `fileName` through `write(temporary)` into `temporary` (`fileName` + ".part" +
/// its extension) and a rename, so a failure leaves nothing half-written. Returns false and
/// sets `error` (one line) when `write` fails or the rename does.
bool WriteAtomically(const std::string& fileName,
  const std::function<bool(const std::string& temporary)>& write, std::string* error);

/// Writes `mesh` as VTP with WriteAtomically.
bool WriteMeshAtomically(vtkPolyData* mesh, const std::string& fileName, std::string* error);

/// Writes `image` as PNG with WriteAtomically.
bool WritePNGAtomically(vtkImageData* image, const std::string& fileName, std::string* error);

/**
 * Where the kernel gives transparent huge pages only on request
 * (/sys/kernel/mm/transparent_hugepage/enabled is `[madvise]`, as on Debian 12) and the
 * environment names no GLIBC_TUNABLES, runs this program again (the same arguments) with
 * GLIBC_TUNABLES=glibc.malloc.hugetlb=1, so that glibc (2.35 and later) asks for huge pages
 * for large allocations. A mesh's first execution is mostly first touches of new arrays:
 * with 2 MB pages instead of 4 KB ones it takes a third of the time at 10^7 points. Returns
 * when there is nothing to do or the new image cannot be started; does not return
 * otherwise. Call it first in main(). TOONHIGHLIGHTS_HUGE_PAGES=0 turns it off.
 */
void UseHugePages(char* argv[]);

/**
 * Observes events and keeps what they say: an object's ErrorEvents (the messages) or an
 * algorithm's StartEvents (how often it executed). The command-line tools report the first
 * error in one line (FirstLine); the tests count and read the last message.
 */
class EventRecorder : public vtkCommand
{
public:
  static EventRecorder* New() { return new EventRecorder; }
  void Execute(vtkObject*, unsigned long, void* callData) override;
  /// The last line of the first message (VTK's messages start with the file and line).
  std::string FirstLine() const;
  int Count = 0;
  std::string FirstMessage;
  std::string LastMessage;
};

/**
 * A time series as a reader delivers it: step k (time k) is the k-th mesh given, passed on
 * by a shallow copy (the pipeline's UPDATE_TIME_STEP picks it, as in ParaView's animation).
 * For the tests and benchmarks of deforming meshes.
 */
class TimeSeriesSource : public vtkPolyDataAlgorithm
{
public:
  static TimeSeriesSource* New();
  vtkTypeMacro(TimeSeriesSource, vtkPolyDataAlgorithm);

  /// Appends a step (time = its index).
  void AddStep(vtkPolyData* mesh);

protected:
  TimeSeriesSource();
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  std::vector<vtkSmartPointer<vtkPolyData>> Steps;
};

}

#endif
