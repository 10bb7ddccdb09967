// SPDX-License-Identifier: BSD-3-Clause
// Both filters at any scale and precision: float32 and double points, scales 1e-9..1e9 and
// offsets 0..1e12, every search mode and up-vector mode (no crash, finite outputs, Exact
// equal to Exhaustive, the frames of the unscaled mesh wherever the coordinates still resolve
// it), and memory bounded by the mesh's size on inputs that used to blow up (a float32 mesh
// collapsed onto a few positions, a fan of a million triangles around one point). Each TEST
// runs in a process of its own (gtest_discover_tests), so its peak memory is its own.
#include "FilterTestUtilities.h"
#include "ToonScene.h"
#include "vtkHighlightClusterFilter.h"
#include "vtkHighlightProjectorFilter.h"

#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIntArray.h"
#include "vtkLight.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSphereSource.h"
#include "vtkUnsignedCharArray.h"

#include <gtest/gtest.h>

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <string>

namespace
{
const int SearchModes[] = { vtkHighlightClusterFilter::Exhaustive, vtkHighlightClusterFilter::Exact,
  vtkHighlightClusterFilter::Randomized };
const int UpModes[] = { vtkHighlightProjectorFilter::OBB, vtkHighlightProjectorFilter::PCA,
  vtkHighlightProjectorFilter::MinRectangle, vtkHighlightProjectorFilter::Curvature };

/// `mesh` with every point p moved to scale * p + offset (each coordinate), in float32 or
/// double; the rest (cells, normals) shared.
vtkSmartPointer<vtkPolyData> Moved(vtkPolyData* mesh, double scale, double offset, bool single)
{
  vtkNew<vtkPoints> points;
  points->SetDataType(single ? VTK_FLOAT : VTK_DOUBLE);
  points->SetNumberOfPoints(mesh->GetNumberOfPoints());
  for (vtkIdType p = 0; p < mesh->GetNumberOfPoints(); ++p)
  {
    const double* x = mesh->GetPoint(p);
    points->SetPoint(p, scale * x[0] + offset, scale * x[1] + offset, scale * x[2] + offset);
  }
  auto moved = vtkSmartPointer<vtkPolyData>::New();
  moved->ShallowCopy(mesh);
  moved->SetPoints(points);
  return moved;
}

/// A camera and a positional light around the unit-size mesh, moved the same way.
struct View
{
  vtkNew<vtkCamera> Camera;
  vtkNew<vtkLight> Light;
  View(double scale, double offset)
  {
    const auto at = [&](double x, double y, double z, double out[3])
    {
      out[0] = scale * x + offset;
      out[1] = scale * y + offset;
      out[2] = scale * z + offset;
    };
    double position[3], focus[3], light[3];
    at(0.4, 0.3, 3.0, position);
    at(0.0, 0.0, 0.0, focus);
    at(-1.0, 1.5, 3.0, light);
    this->Camera->SetPosition(position);
    this->Camera->SetFocalPoint(focus);
    this->Camera->SetViewUp(0.0, 1.0, 0.0);
    this->Light->SetPositional(true);
    this->Light->SetPosition(light);
    this->Light->SetFocalPoint(focus);
  }
};

/// Whether the points' coordinates still resolve the mesh: the spacing of the number grid at
/// the largest coordinate below 1e-5 of the mesh's scaled edge length.
bool Resolves(double scale, double offset, bool single, double edge)
{
  const double epsilon =
    single ? std::numeric_limits<float>::epsilon() : std::numeric_limits<double>::epsilon();
  return epsilon * (std::abs(offset) + 2.0 * scale) < 1e-5 * scale * edge;
}

double MeanEdgeLength(vtkPolyData* mesh)
{
  double total = 0.0;
  vtkIdType edges = 0;
  vtkIdType size;
  const vtkIdType* ids;
  vtkCellArray* polys = mesh->GetPolys();
  for (polys->InitTraversal(); polys->GetNextCell(size, ids);)
  {
    for (vtkIdType k = 0; k < size; ++k)
    {
      double a[3], b[3];
      mesh->GetPoint(ids[k], a);
      mesh->GetPoint(ids[(k + 1) % size], b);
      total += std::sqrt(vtkMath::Distance2BetweenPoints(a, b));
      ++edges;
    }
  }
  return edges ? total / static_cast<double>(edges) : 0.0;
}

bool AllFinite(vtkDataArray* array)
{
  if (!array)
  {
    return false;
  }
  for (vtkIdType t = 0; t < array->GetNumberOfTuples(); ++t)
  {
    for (int c = 0; c < array->GetNumberOfComponents(); ++c)
    {
      if (!std::isfinite(array->GetComponent(t, c)))
      {
        return false;
      }
    }
  }
  return true;
}

double AngleDegrees(const double* a, const double* b)
{
  return vtkMath::DegreesFromRadians(
    std::acos(std::clamp(vtkMath::Dot(a, b) / (vtkMath::Norm(a) * vtkMath::Norm(b)), -1.0, 1.0)));
}

/// What a run of both filters gives, for comparisons between runs.
struct Frames
{
  vtkSmartPointer<vtkDataArray> Look;
  vtkSmartPointer<vtkDataArray> Up;
  vtkIdType Clusters = 0;
};

/**
 * Runs the cluster filter in every search mode and the projector filter in every up-vector
 * mode on `mesh` seen by `view`; checks finiteness, Exact == Exhaustive and orthonormal
 * frames; returns the frames per up-vector mode (from the Exhaustive clusters).
 */
std::vector<Frames> CheckEveryMode(vtkPolyData* mesh, View& view, const std::string& label)
{
  std::vector<Frames> frames;
  vtkNew<vtkHighlightClusterFilter> clusters;
  clusters->SetInputData(mesh);
  toontest::ToonView scene(clusters, view.Camera, { view.Light.Get() });
  clusters->SetSpecularThreshold(0.85);
  vtkSmartPointer<vtkIntArray> exhaustiveIds;
  vtkSmartPointer<vtkPolyData> exhaustive;
  vtkIdType exhaustiveClusters = 0;
  // Far enough out, even the double camera collapses onto its focal point: a clear error and
  // an empty output, not a crash.
  double position[3], focus[3];
  view.Camera->GetPosition(position);
  view.Camera->GetFocalPoint(focus);
  if (position[0] == focus[0] && position[1] == focus[1] && position[2] == focus[2])
  {
    vtkNew<toontest::EventCounter> errors;
    clusters->AddObserver(vtkCommand::ErrorEvent, errors);
    clusters->Update();
    EXPECT_GE(errors->Count, 1) << label;
    EXPECT_NE(
      errors->LastMessage.find("camera position and focal point coincide"), std::string::npos)
      << label;
    EXPECT_EQ(clusters->GetOutput()->GetNumberOfPoints(), 0) << label;
    return frames;
  }
  for (const int search : SearchModes)
  {
    clusters->SetSearchMode(search);
    clusters->Update();
    vtkPolyData* output = clusters->GetOutput();
    const std::string at = label + " search " + std::to_string(search);
    vtkDataArray* intensity = output->GetPointData()->GetArray("ToonIntensity");
    vtkDataArray* ids = output->GetPointData()->GetArray("HighlightClusterId");
    if (!intensity || !ids)
    {
      ADD_FAILURE() << at << ": no ToonIntensity or HighlightClusterId";
      return frames;
    }
    EXPECT_TRUE(AllFinite(intensity)) << at;
    EXPECT_TRUE(AllFinite(output->GetFieldData()->GetArray("HighlightCenter"))) << at;
    EXPECT_TRUE(AllFinite(output->GetFieldData()->GetArray("HighlightMeanNormal"))) << at;
    if (search == vtkHighlightClusterFilter::Exhaustive)
    {
      exhaustive = vtkSmartPointer<vtkPolyData>::New();
      exhaustive->DeepCopy(output);
      exhaustiveClusters = clusters->GetNumberOfClusters();
      exhaustiveIds =
        vtkIntArray::SafeDownCast(exhaustive->GetPointData()->GetArray("HighlightClusterId"));
    }
    else if (search == vtkHighlightClusterFilter::Exact)
    {
      EXPECT_TRUE(toontest::SameBytes(ids, exhaustiveIds))
        << at << ": Exact differs from Exhaustive";
    }
  }
  vtkNew<vtkHighlightProjectorFilter> projectors;
  projectors->SetInputData(exhaustive);
  for (const int up : UpModes)
  {
    projectors->SetUpVectorMode(up);
    projectors->Update();
    vtkFieldData* table = projectors->GetOutput()->GetFieldData();
    const std::string at = label + " up " + std::to_string(up);
    Frames frame;
    frame.Look = table->GetArray("HighlightProjectorLook");
    frame.Up = table->GetArray("HighlightProjectorUp");
    vtkDataArray* right = table->GetArray("HighlightProjectorRight");
    vtkDataArray* matrix = table->GetArray("HighlightProjectorMatrix");
    vtkDataArray* position = table->GetArray("HighlightProjectorPosition");
    if (!frame.Look || !frame.Up || !right || !matrix || !position)
    {
      ADD_FAILURE() << at << ": a projector array is missing";
      return frames;
    }
    frame.Clusters = frame.Look->GetNumberOfTuples();
    EXPECT_EQ(frame.Clusters, exhaustiveClusters) << at;
    EXPECT_TRUE(AllFinite(frame.Look) && AllFinite(frame.Up) && AllFinite(right) &&
      AllFinite(matrix) && AllFinite(position))
      << at;
    for (vtkIdType c = 0; c < frame.Clusters; ++c)
    {
      const double* look = frame.Look->GetTuple3(c);
      double u[3];
      frame.Up->GetTuple(c, u);
      EXPECT_NEAR(vtkMath::Norm(u), 1.0, 1e-9) << at;
      EXPECT_NEAR(vtkMath::Dot(u, look), 0.0, 1e-9) << at;
    }
    auto copy = [](vtkDataArray* a)
    {
      vtkSmartPointer<vtkDataArray> c = vtk::TakeSmartPointer(a->NewInstance());
      c->DeepCopy(a);
      return c;
    };
    frame.Look = copy(frame.Look);
    frame.Up = copy(frame.Up);
    frames.push_back(frame);
  }
  return frames;
}

/// Peak resident memory of this process so far, in bytes.
double PeakBytes()
{
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) * 1024.0;
}

/// Resident memory now, in bytes.
double ResidentBytes()
{
  std::ifstream statm("/proc/self/statm");
  double size = 0.0;
  double resident = 0.0;
  statm >> size >> resident;
  return resident * static_cast<double>(sysconf(_SC_PAGESIZE));
}

#if defined(__SANITIZE_ADDRESS__)
constexpr double MemoryAllowance = 4.0; // AddressSanitizer's redzones and shadow memory
#else
constexpr double MemoryAllowance = 1.0;
#endif
/// The bound the docs state: a run of both filters needs at most this many bytes per point
/// and per polygon corner of its input, beyond the input itself (measured: 64 on the collapsed
/// sphere, 78 on the fan; the code before the weld walk needed 14,000 on the sphere).
constexpr double BytesPerElement = 250.0;
}

TEST(ScaleSweep, EveryModeAtEveryScaleAndPrecision)
{
  struct Case
  {
    std::string Name;
    vtkSmartPointer<vtkPolyData> Mesh;
  };
  vtkSmartPointer<vtkPolyData> elephant = toontest::LoadRealMesh("elephant");
  ASSERT_TRUE(elephant);
  // The elephant to unit size around the origin, as the sphere is.
  double bounds[6];
  elephant->GetBounds(bounds);
  const double size =
    std::max({ bounds[1] - bounds[0], bounds[3] - bounds[2], bounds[5] - bounds[4] });
  vtkNew<vtkPolyData> unit;
  {
    vtkSmartPointer<vtkPolyData> centred = Moved(elephant, 2.0 / size, 0.0, false);
    double c[6];
    centred->GetBounds(c);
    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();
    for (vtkIdType p = 0; p < centred->GetNumberOfPoints(); ++p)
    {
      const double* x = centred->GetPoint(p);
      points->InsertNextPoint(
        x[0] - 0.5 * (c[0] + c[1]), x[1] - 0.5 * (c[2] + c[3]), x[2] - 0.5 * (c[4] + c[5]));
    }
    unit->ShallowCopy(centred);
    unit->SetPoints(points);
  }
  const Case cases[] = { { "sphere", toonscene::MakeSphere(3) }, { "elephant", unit } };
  constexpr double LookTolerance = 0.05; // degrees, where the coordinates resolve the mesh
  constexpr double UpTolerance = 1.0;    // degrees
  int compared = 0;
  for (const Case& item : cases)
  {
    View reference(1.0, 0.0);
    const std::vector<Frames> expected = CheckEveryMode(item.Mesh, reference, item.Name);
    ASSERT_GE(expected.front().Clusters, 1) << item.Name;
    const double edge = MeanEdgeLength(item.Mesh);
    for (const bool single : { true, false })
    {
      for (int scaleExponent = -9; scaleExponent <= 9; scaleExponent += 3)
      {
        for (const double offset : { 0.0, 1e3, 1e6, 1e9, 1e12 })
        {
          const double scale = std::pow(10.0, scaleExponent);
          const std::string label = item.Name + (single ? " float" : " double") + " scale 1e" +
            std::to_string(scaleExponent) + " offset " + std::to_string(offset);
          vtkSmartPointer<vtkPolyData> mesh = Moved(item.Mesh, scale, offset, single);
          View view(scale, offset);
          const std::vector<Frames> frames = CheckEveryMode(mesh, view, label);
          if (!Resolves(scale, offset, single, edge) || frames.size() != expected.size())
          {
            continue;
          }
          for (std::size_t mode = 0; mode < frames.size(); ++mode)
          {
            const std::string at = label + " up " + std::to_string(UpModes[mode]);
            ASSERT_EQ(frames[mode].Clusters, expected[mode].Clusters) << at;
            for (vtkIdType c = 0; c < frames[mode].Clusters; ++c)
            {
              EXPECT_LE(
                AngleDegrees(frames[mode].Look->GetTuple3(c), expected[mode].Look->GetTuple3(c)),
                LookTolerance)
                << at << " cluster " << c;
              double up[3];
              frames[mode].Up->GetTuple(c, up);
              EXPECT_LE(AngleDegrees(up, expected[mode].Up->GetTuple3(c)), UpTolerance)
                << at << " cluster " << c;
              ++compared;
            }
          }
        }
      }
    }
  }
  // The grid must include resolved cases, or the frame comparison would test nothing.
  EXPECT_GE(compared, 100);
  std::cout << "frames compared with the unscaled mesh: " << compared << std::endl;
}

// The report's reproduction: a 200 x 200 vtkSphereSource scaled by 1e-3 and moved to
// (1e4, 1e4, 1e4) in float32 has its 39,602 points on 7 positions; Exact allocated more than
// 4 GB (weld groups of thousands of points linked pairwise). Now: Exact equal to Exhaustive,
// every up-vector mode finite, memory within the stated bound.
TEST(BoundedMemory, SphereCollapsedOntoAFewPositions)
{
  vtkNew<vtkSphereSource> source;
  source->SetThetaResolution(200);
  source->SetPhiResolution(200);
  source->Update();
  vtkSmartPointer<vtkPolyData> mesh = Moved(source->GetOutput(), 1e-3, 1e4, true);
  const double before = ResidentBytes();
  View view(1e-3, 1e4);
  CheckEveryMode(mesh, view, "collapsed sphere");
  const double elements = static_cast<double>(mesh->GetNumberOfPoints()) +
    static_cast<double>(mesh->GetPolys()->GetNumberOfConnectivityIds());
  const double used = PeakBytes() - before;
  std::cout << "peak beyond the input: " << used / 1e6 << " MB, " << used / elements
            << " bytes per point and corner" << std::endl;
  EXPECT_LE(used, MemoryAllowance * BytesPerElement * elements);
}

// One vertex of valence a million: a fan of 1M triangles around the origin (a cone).
TEST(BoundedMemory, FanOfAMillionTrianglesAroundOnePoint)
{
  constexpr vtkIdType Rim = 1000000;
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(Rim + 1);
  points->SetPoint(0, 0.0, 0.0, 0.2);
  for (vtkIdType k = 0; k < Rim; ++k)
  {
    const double angle = 2.0 * vtkMath::Pi() * static_cast<double>(k) / Rim;
    points->SetPoint(k + 1, std::cos(angle), std::sin(angle), 0.0);
  }
  vtkNew<vtkCellArray> polys;
  polys->AllocateExact(Rim, 3 * Rim);
  for (vtkIdType k = 0; k < Rim; ++k)
  {
    const vtkIdType triangle[3] = { 0, k + 1, (k + 1) % Rim + 1 };
    polys->InsertNextCell(3, triangle);
  }
  vtkNew<vtkPolyData> fan;
  fan->SetPoints(points);
  fan->SetPolys(polys);
  const double before = ResidentBytes();
  View view(1.0, 0.0);
  vtkNew<vtkHighlightClusterFilter> clusters;
  clusters->SetInputData(fan);
  toontest::ToonView scene(clusters, view.Camera, { view.Light.Get() });
  clusters->SetSpecularThreshold(0.7); // the cone is nearly flat: a wide highlight
  vtkNew<vtkHighlightProjectorFilter> projectors;
  projectors->SetInputConnection(clusters->GetOutputPort());
  vtkSmartPointer<vtkDataArray> exhaustive;
  for (const int search : SearchModes)
  {
    clusters->SetSearchMode(search);
    for (const int up : UpModes)
    {
      projectors->SetUpVectorMode(up);
      projectors->Update();
      EXPECT_TRUE(
        AllFinite(projectors->GetOutput()->GetFieldData()->GetArray("HighlightProjectorUp")));
    }
    vtkDataArray* ids = clusters->GetOutput()->GetPointData()->GetArray("HighlightClusterId");
    if (search == vtkHighlightClusterFilter::Exhaustive)
    {
      exhaustive = vtk::TakeSmartPointer(ids->NewInstance());
      exhaustive->DeepCopy(ids);
      EXPECT_GE(clusters->GetNumberOfClusters(), 1);
    }
    else if (search == vtkHighlightClusterFilter::Exact)
    {
      EXPECT_TRUE(toontest::SameBytes(ids, exhaustive));
    }
  }
  const double elements = static_cast<double>(Rim + 1) + 3.0 * static_cast<double>(Rim);
  const double used = PeakBytes() - before;
  std::cout << "peak beyond the input: " << used / 1e6 << " MB, " << used / elements
            << " bytes per point and corner" << std::endl;
  EXPECT_LE(used, MemoryAllowance * BytesPerElement * elements);
}
