// SPDX-License-Identifier: BSD-3-Clause
// A time series (a deforming mesh: new points over the same cells, as a simulation or a
// reader delivers them): the filters keep the graph and the patches and refit the rest, and
// after every step their outputs are those of fresh filters on that step, bit for bit, in
// every search mode; changed connectivity rebuilds, and so do points that come together.
#include "FilterTestUtilities.h"
#include "ToonScene.h"
#include "vtkHighlightClusterFilter.h"
#include "vtkHighlightProjectorFilter.h"

#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkInformation.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSOADataArrayTemplate.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

namespace
{
const char* const PointArrays[] = { "ToonIntensity", "ToonLabel", "HighlightClusterId",
  "HighlightProjectorId", "Normals" };
const char* const FieldArrays[] = { "HighlightCenter", "HighlightMeanNormal",
  "HighlightVertexCount", "HighlightMemberIds", "HighlightProjectorMatrix", "HighlightProjectorUp",
  "HighlightPatternOpacity" };

enum class Delivery
{
  Points, ///< new coordinates written into the mesh's own vtkPoints (a simulation in situ)
  Reader, ///< a time series: each step new points and new cell arrays, the same connectivity
  Remesh, ///< a time series whose cells are listed in another order at each step
  Stamped ///< new data sets carrying their DATA_TIME_STEP, set as input data: no request
          ///< for a time (what ParaView's representations hand their filters)
};

/// Step `step` of `base`: every point moved along its distance from the centre by a
/// travelling wave (up to 4% of the size); no normals, so the filter computes them.
vtkSmartPointer<vtkPoints> Deformed(vtkPolyData* base, int step)
{
  double bounds[6];
  base->GetBounds(bounds);
  const double center[3] = { 0.5 * (bounds[0] + bounds[1]), 0.5 * (bounds[2] + bounds[3]),
    0.5 * (bounds[4] + bounds[5]) };
  const double size = bounds[3] - bounds[2];
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetNumberOfPoints(base->GetNumberOfPoints());
  for (vtkIdType p = 0; p < base->GetNumberOfPoints(); ++p)
  {
    double x[3];
    base->GetPoint(p, x);
    const double s = 1.0 + 0.04 * std::sin(0.9 * step + 7.0 * (x[1] - center[1]) / size);
    points->SetPoint(p, center[0] + s * (x[0] - center[0]), center[1] + s * (x[1] - center[1]),
      center[2] + s * (x[2] - center[2]));
  }
  return points;
}

void SetMode(vtkHighlightClusterFilter* filter, int mode)
{
  filter->SetSearchMode(mode);
  filter->SetSampleFraction(0.05);
  filter->SetRandomSeed(7);
  filter->SetFrameCoherence(false); // coherence carries across steps: not a fresh filter's
}

/// The persistent pipeline against fresh filters on every step (same camera and light).
void ExpectStepsLikeFreshFilters(vtkPolyData* base, Delivery delivery, int mode,
  const std::vector<vtkPoints*>& steps, vtkIdType kept = 0)
{
  vtkNew<vtkPolyData> mesh;
  mesh->DeepCopy(base);
  mesh->GetPointData()->SetNormals(nullptr);
  toontest::FilterPipeline running(mesh, 20.0, 15.0);
  SetMode(running.Clusters, mode);
  running.Projectors->SetUpVectorModeToMinRectangle();
  running.Projectors->SetTemporalCoherence(false);
  // The time series: step 0 the mesh itself, then one step per point set.
  std::vector<vtkSmartPointer<vtkPolyData>> series{ mesh.Get() };
  vtkNew<toonscene::TimeSeriesSource> source;
  if (delivery != Delivery::Points && delivery != Delivery::Stamped)
  {
    source->AddStep(mesh);
    for (std::size_t step = 0; step < steps.size(); ++step)
    {
      auto input = vtkSmartPointer<vtkPolyData>::New();
      input->SetPoints(steps[step]);
      input->SetPolys(toontest::ShiftedCells(
        base->GetPolys(), delivery == Delivery::Remesh ? static_cast<vtkIdType>(step) + 1 : 0));
      source->AddStep(input);
      series.push_back(input);
    }
    running.Clusters->SetInputConnection(source->GetOutputPort());
  }
  running.Projectors->UpdateTimeStep(0.0);
  for (std::size_t step = 0; step < steps.size(); ++step)
  {
    const std::string label = "mode " + std::to_string(mode) + ", delivery " +
      std::to_string(static_cast<int>(delivery)) + ", step " + std::to_string(step);
    vtkPolyData* input = mesh;
    if (delivery == Delivery::Points)
    {
      mesh->GetPoints()->DeepCopy(steps[step]);
      mesh->GetPoints()->Modified();
      running.Projectors->Update();
    }
    else if (delivery == Delivery::Stamped)
    {
      auto stamped = vtkSmartPointer<vtkPolyData>::New();
      stamped->SetPoints(steps[step]);
      stamped->SetPolys(toontest::ShiftedCells(base->GetPolys(), 0));
      stamped->GetInformation()->Set(vtkDataObject::DATA_TIME_STEP(), step + 1.0);
      series.push_back(stamped);
      input = stamped;
      running.Clusters->SetInputData(stamped);
      running.Projectors->Update();
    }
    else
    {
      input = series[step + 1];
      running.Projectors->UpdateTimeStep(static_cast<double>(step + 1));
    }
    vtkPolyData* output = running.Projectors->GetOutput();
    toontest::FilterPipeline fresh(input);
    fresh.Camera->DeepCopy(running.Camera);
    SetMode(fresh.Clusters, mode);
    fresh.Projectors->SetUpVectorModeToMinRectangle();
    fresh.Projectors->SetTemporalCoherence(false);
    vtkPolyData* expected = fresh.Run();
    EXPECT_GT(fresh.Clusters->GetNumberOfClusters(), 0) << label;
    for (const char* name : PointArrays)
    {
      EXPECT_TRUE(toontest::SameBytes(
        output->GetPointData()->GetArray(name), expected->GetPointData()->GetArray(name)))
        << label << ": " << name;
    }
    for (const char* name : FieldArrays)
    {
      EXPECT_TRUE(toontest::SameBytes(
        output->GetFieldData()->GetArray(name), expected->GetFieldData()->GetArray(name)))
        << label << ": " << name;
    }
    EXPECT_EQ(running.Errors->Count + fresh.Errors->Count, 0) << label;
  }
  const auto count = static_cast<vtkIdType>(steps.size());
  if (delivery == Delivery::Remesh)
  {
    EXPECT_EQ(running.Clusters->GetMeshBuildCount(), 1 + count);
    EXPECT_EQ(running.Clusters->GetMeshRefitCount(), 0);
  }
  else
  {
    EXPECT_EQ(running.Clusters->GetMeshBuildCount(), 1);
    EXPECT_EQ(running.Clusters->GetMeshRefitCount(), count - kept);
  }
  EXPECT_EQ(running.Clusters->GetMeshKeptCount(), kept);
}

/// A copy of `points` in new arrays (the same values, the same type).
vtkSmartPointer<vtkPoints> Copied(vtkPoints* points)
{
  auto copy = vtkSmartPointer<vtkPoints>::New();
  copy->SetDataType(points->GetDataType());
  copy->DeepCopy(points);
  return copy;
}
}

TEST(TimeSteps, EveryStepEqualsFreshFiltersInEveryMode)
{
  for (const char* name : { "elephant", "fandisk" })
  {
    vtkSmartPointer<vtkPolyData> base = toontest::LoadRealMesh(name);
    ASSERT_TRUE(base) << name;
    std::vector<vtkSmartPointer<vtkPoints>> kept;
    std::vector<vtkPoints*> steps;
    for (int step = 1; step <= 4; ++step)
    {
      kept.push_back(Deformed(base, step));
      steps.push_back(kept.back());
    }
    for (int mode : { vtkHighlightClusterFilter::Exhaustive, vtkHighlightClusterFilter::Exact,
           vtkHighlightClusterFilter::Randomized })
    {
      for (Delivery delivery :
        { Delivery::Points, Delivery::Reader, Delivery::Remesh, Delivery::Stamped })
      {
        SCOPED_TRACE(name);
        ExpectStepsLikeFreshFilters(base, delivery, mode, steps);
      }
    }
  }
}

TEST(TimeSteps, AMeshThatDoesNotMoveKeepsWhatItMade)
{
  // A reader's series of a fixed mesh (a field changing over it): each step new arrays with
  // the values of the step before. Those steps keep the graph, normals and patches as they
  // are (counted as kept, not refitted); a step that moves the points refits; a step that
  // rewrites the same vtkPoints in place is never taken for unchanged. Every step's output
  // is a fresh filter's on it, bit for bit.
  vtkSmartPointer<vtkPolyData> base = toontest::LoadRealMesh("elephant");
  ASSERT_TRUE(base);
  vtkSmartPointer<vtkPoints> moved = Deformed(base, 1);
  std::vector<vtkSmartPointer<vtkPoints>> kept = { Copied(base->GetPoints()),
    Copied(base->GetPoints()), moved, Copied(moved), Copied(base->GetPoints()) };
  std::vector<vtkPoints*> steps(kept.begin(), kept.end());
  for (int mode : { vtkHighlightClusterFilter::Exhaustive, vtkHighlightClusterFilter::Exact,
         vtkHighlightClusterFilter::Randomized })
  {
    // Kept: the two copies of the first points, the copy of the moved ones.
    ExpectStepsLikeFreshFilters(base, Delivery::Reader, mode, steps, 3);
    ExpectStepsLikeFreshFilters(base, Delivery::Stamped, mode, steps, 3);
    ExpectStepsLikeFreshFilters(base, Delivery::Points, mode, steps, 0);
  }
}

TEST(TimeSteps, AMeshThatDoesNotMoveKeepsItsBoxes)
{
  // OBB mode under temporal coherence: a step of new arrays with the same values keeps the
  // box history (every cluster's box reused, CGAL's optimizer not run again); a step that
  // moves the points does not reuse them.
  vtkSmartPointer<vtkPolyData> base = toontest::LoadRealMesh("elephant");
  ASSERT_TRUE(base);
  vtkNew<toonscene::TimeSeriesSource> source;
  std::vector<vtkSmartPointer<vtkPoints>> points = { Copied(base->GetPoints()),
    Copied(base->GetPoints()), Deformed(base, 2) };
  for (vtkPoints* step : points)
  {
    auto input = vtkSmartPointer<vtkPolyData>::New();
    input->SetPoints(step);
    input->SetPolys(toontest::ShiftedCells(base->GetPolys(), 0));
    source->AddStep(input);
  }
  vtkNew<vtkPolyData> mesh;
  mesh->DeepCopy(base);
  toontest::FilterPipeline running(mesh, 20.0, 15.0);
  running.Clusters->SetInputConnection(source->GetOutputPort());
  running.Clusters->SetSearchModeToExact();
  running.Projectors->SetUpVectorModeToOBB();
  running.Projectors->UpdateTimeStep(0.0);
  const vtkIdType clusters = running.Clusters->GetNumberOfClusters();
  ASSERT_GT(clusters, 0);
  EXPECT_EQ(running.Projectors->GetNumberOfReusedBoxes(), 0) << "the first step's boxes";
  running.Projectors->UpdateTimeStep(1.0);
  EXPECT_EQ(running.Clusters->GetMeshKeptCount(), 1);
  EXPECT_EQ(running.Projectors->GetNumberOfReusedBoxes(), clusters) << "the same values";
  running.Projectors->UpdateTimeStep(2.0);
  EXPECT_EQ(running.Clusters->GetMeshRefitCount(), 1);
  EXPECT_EQ(running.Projectors->GetNumberOfReusedBoxes(), 0) << "moved points";
  EXPECT_EQ(running.Errors->Count, 0);
}

TEST(TimeSteps, PointsThatComeTogetherOrApartReweldTheGraph)
{
  // A step that moves a point onto its neighbour welds the two (a fresh filter's graph
  // joins them); the next step parts them again. Both are refits with the graph's welds
  // made again, and the patches rebuilt on them.
  vtkSmartPointer<vtkPolyData> base = toontest::LoadRealMesh("elephant");
  ASSERT_TRUE(base);
  vtkSmartPointer<vtkPoints> joined = Deformed(base, 2);
  double onto[3];
  joined->GetPoint(1, onto);
  joined->SetPoint(0, onto);
  vtkSmartPointer<vtkPoints> parted = Deformed(base, 3);
  for (int mode : { vtkHighlightClusterFilter::Exhaustive, vtkHighlightClusterFilter::Exact })
  {
    ExpectStepsLikeFreshFilters(base, Delivery::Points, mode, { joined, parted, joined });
  }
}

TEST(TimeSteps, StateBytesCountWhatTheFiltersHold)
{
  // The memory report: at least what every mode keeps (the normals it computed, in double
  // and as the output's float array; the graph's adjacency, the output arrays; the mesh's
  // own double points are read in place), more with the exact search's patches, and a
  // refit holds no more than the build.
  vtkSmartPointer<vtkPolyData> base = toontest::LoadRealMesh("bunny00");
  ASSERT_TRUE(base);
  vtkNew<vtkPolyData> mesh;
  mesh->DeepCopy(base);
  toontest::FilterPipeline running(mesh, 20.0, 15.0);
  running.Clusters->SetSearchModeToExhaustive();
  running.Run();
  const double n = static_cast<double>(mesh->GetNumberOfPoints());
  const double exhaustive = static_cast<double>(running.Clusters->GetStateBytes()) / n;
  // 36 (normals) + 9 (outputs) + 25 (float pass) + 4 (welds) + 6 x 4 (neighbours).
  EXPECT_GE(exhaustive, 36.0 + 9.0 + 25.0 + 4.0 + 24.0);
  EXPECT_LE(exhaustive, 400.0);
  running.Clusters->SetSearchModeToExact();
  running.Run();
  const double exact = static_cast<double>(running.Clusters->GetStateBytes()) / n;
  // The patches: each point's patch and its place in the patch order (8), the bounds; the
  // growth walks the mesh graph itself, so no copy of its neighbour lists (24 a point on
  // this mesh, 56 with their offsets and weld lists, as the patches held them before).
  EXPECT_GE(exact, exhaustive + 8.0) << "the patches (members, bounds)";
  EXPECT_LT(exact, exhaustive + 24.0) << "no copy of the graph";
  // The projector filter links points to the polygons around them and views the mesh's own
  // polygons: less than one copy of them (VTK's 64-bit offsets and ids).
  const double polygons = 8.0 *
    static_cast<double>(
      mesh->GetPolys()->GetNumberOfConnectivityIds() + mesh->GetPolys()->GetNumberOfCells() + 1) /
    n;
  const double projectors = static_cast<double>(running.Projectors->GetStateBytes()) / n;
  EXPECT_GT(projectors, 4.0 * 6.0) << "the links: one polygon id per corner";
  EXPECT_LT(projectors, polygons) << projectors;
  mesh->GetPoints()->DeepCopy(Deformed(base, 1));
  mesh->GetPoints()->Modified();
  running.Run();
  EXPECT_EQ(running.Clusters->GetMeshRefitCount(), 1);
  EXPECT_LE(static_cast<double>(running.Clusters->GetStateBytes()) / n, exact * 1.01);
}

namespace
{
enum class Storage
{
  Float,  ///< vtkFloatArray points and normals: read in place
  Double, ///< vtkDoubleArray: read in place
  Split   ///< one array per coordinate (vtkSOADataArrayTemplate): copied to double
};

/// `values` (3 components) in a new array of `storage`.
vtkSmartPointer<vtkDataArray> StoredAs(vtkDataArray* values, Storage storage)
{
  vtkSmartPointer<vtkDataArray> array;
  if (storage == Storage::Float)
  {
    array = vtkSmartPointer<vtkFloatArray>::New();
  }
  else if (storage == Storage::Double)
  {
    array = vtkSmartPointer<vtkDoubleArray>::New();
  }
  else
  {
    array = vtkSmartPointer<vtkSOADataArrayTemplate<double>>::New();
  }
  array->SetNumberOfComponents(3);
  array->SetNumberOfTuples(values->GetNumberOfTuples());
  for (vtkIdType t = 0; t < values->GetNumberOfTuples(); ++t)
  {
    array->SetTuple(t, values->GetTuple(t));
  }
  array->SetName(values->GetName());
  return array;
}
}

TEST(TimeSteps, FloatAndDoubleArraysAreReadInPlace)
{
  // The cluster filter reads a mesh's float or double points and normals where they are:
  // its state holds no copy of them (a copy in double is 48 bytes a point with the normals)
  // and gives what a copy gives, bit for bit, also after a step written into the same arrays.
  vtkSmartPointer<vtkPolyData> base = toontest::LoadRealMesh("bunny00");
  ASSERT_TRUE(base);
  toontest::FilterPipeline normals(base);
  normals.Run();
  vtkSmartPointer<vtkDataArray> floats =
    StoredAs(normals.Clusters->GetOutput()->GetPoints()->GetData(), Storage::Float);
  vtkDataArray* computed = normals.Clusters->GetOutput()->GetPointData()->GetNormals();
  ASSERT_NE(computed, nullptr);
  const Storage storages[] = { Storage::Float, Storage::Double, Storage::Split };
  std::vector<vtkSmartPointer<vtkPolyData>> meshes;
  std::vector<std::unique_ptr<toontest::FilterPipeline>> pipelines;
  for (const Storage storage : storages)
  {
    auto mesh = vtkSmartPointer<vtkPolyData>::New();
    vtkNew<vtkPoints> points;
    points->SetData(StoredAs(floats, storage));
    mesh->SetPoints(points);
    mesh->SetPolys(base->GetPolys());
    mesh->GetPointData()->SetNormals(StoredAs(computed, storage));
    meshes.push_back(mesh);
    pipelines.push_back(std::make_unique<toontest::FilterPipeline>(mesh, 20.0, 15.0));
    pipelines.back()->Clusters->SetSearchModeToExact();
    pipelines.back()->Projectors->SetUpVectorModeToMinRectangle();
  }
  const auto expectTheSame = [&](const std::string& label)
  {
    for (const auto& pipeline : pipelines)
    {
      pipeline->Run();
      EXPECT_EQ(pipeline->Errors->Count, 0) << label;
    }
    vtkPolyData* split = pipelines.back()->Projectors->GetOutput();
    ASSERT_GT(pipelines.back()->Clusters->GetNumberOfClusters(), 0) << label;
    for (std::size_t k = 0; k + 1 < pipelines.size(); ++k)
    {
      vtkPolyData* output = pipelines[k]->Projectors->GetOutput();
      for (const char* name : PointArrays)
      {
        if (std::string(name) != "Normals") // each mesh's own, in its storage
        {
          EXPECT_TRUE(toontest::SameBytes(
            output->GetPointData()->GetArray(name), split->GetPointData()->GetArray(name)))
            << label << ", storage " << k << ": " << name;
        }
      }
      for (const char* name : FieldArrays)
      {
        EXPECT_TRUE(toontest::SameBytes(
          output->GetFieldData()->GetArray(name), split->GetFieldData()->GetArray(name)))
          << label << ", storage " << k << ": " << name;
      }
    }
  };
  expectTheSame("first execution");
  const double n = static_cast<double>(base->GetNumberOfPoints());
  const auto bytes = [&](std::size_t k)
  { return static_cast<double>(pipelines[k]->Clusters->GetStateBytes()) / n; };
  EXPECT_EQ(bytes(0), bytes(1)) << "float and double are both read in place";
  EXPECT_GE(bytes(2) - bytes(0), 48.0) << "the copies of the split arrays' points and normals";
  EXPECT_LT(bytes(2) - bytes(0), 49.0);
  // A time step written into each mesh's own arrays (their values, not new arrays).
  vtkSmartPointer<vtkPoints> step = Deformed(meshes.front(), 1);
  for (const auto& mesh : meshes)
  {
    vtkDataArray* points = mesh->GetPoints()->GetData();
    for (vtkIdType p = 0; p < step->GetNumberOfPoints(); ++p)
    {
      // Through float first, so that every storage holds the same values.
      double x[3];
      step->GetPoint(p, x);
      const float rounded[3] = { static_cast<float>(x[0]), static_cast<float>(x[1]),
        static_cast<float>(x[2]) };
      const double widened[3] = { rounded[0], rounded[1], rounded[2] };
      points->SetTuple(p, widened);
    }
    points->Modified();
  }
  expectTheSame("after a step in place");
  for (const auto& pipeline : pipelines)
  {
    EXPECT_EQ(pipeline->Clusters->GetMeshRefitCount(), 1);
  }
}

TEST(TimeSteps, TracksCarryOnAcrossSteps)
{
  // A small step keeps the highlights where they were: their tracks go on (a fresh filter
  // would start new ones), so patterns do not pop at every step.
  vtkSmartPointer<vtkPolyData> base = toontest::LoadRealMesh("elephant");
  ASSERT_TRUE(base);
  vtkNew<vtkPolyData> mesh;
  mesh->ShallowCopy(base);
  toontest::FilterPipeline running(mesh, 20.0, 15.0);
  running.Clusters->SetSearchModeToExact();
  running.Run();
  vtkDataArray* first =
    running.Clusters->GetOutput()->GetFieldData()->GetArray("HighlightTrackAge");
  ASSERT_NE(first, nullptr);
  ASSERT_GT(first->GetNumberOfTuples(), 0);
  vtkNew<vtkPoints> moved;
  moved->DeepCopy(base->GetPoints());
  mesh->SetPoints(moved);
  running.Run();
  EXPECT_EQ(running.Clusters->GetMeshBuildCount(), 2) << "new vtkPoints, no time: another mesh";
  double x[3];
  moved->GetPoint(0, x);
  moved->SetPoint(0, x[0] * 1.001, x[1], x[2]);
  moved->Modified();
  running.Run();
  EXPECT_EQ(running.Clusters->GetMeshRefitCount(), 1);
  vtkDataArray* ages = running.Clusters->GetOutput()->GetFieldData()->GetArray("HighlightTrackAge");
  ASSERT_NE(ages, nullptr);
  double oldest = 0.0;
  for (vtkIdType c = 0; c < ages->GetNumberOfTuples(); ++c)
  {
    oldest = std::max(oldest, ages->GetTuple1(c));
  }
  EXPECT_GE(oldest, 1.0) << "no track lived on through the step";
}
