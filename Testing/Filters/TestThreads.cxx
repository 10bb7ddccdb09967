// SPDX-License-Identifier: BSD-3-Clause
// Threads: the filters switch VTK's Sequential default to STDThread unless told not to
// (each test is its own process under ctest, so each sees the process's first execution),
// and their outputs are the same bytes on one thread and on two, in every search mode (the
// projectors of a new mesh constructed on the threads in OBB mode included).
#include "FilterTestUtilities.h"
#include "vtkHighlightClusterFilter.h"
#include "vtkHighlightProjectorFilter.h"
#include "vtkToonPolygons.h"

#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkSphereSource.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <string>
#include <vector>

namespace
{
/// Every array of `output` (point and field data), deep-copied.
std::vector<vtkSmartPointer<vtkDataArray>> ArraysOf(vtkPolyData* output)
{
  std::vector<vtkSmartPointer<vtkDataArray>> arrays;
  for (vtkFieldData* data :
    { static_cast<vtkFieldData*>(output->GetPointData()), output->GetFieldData() })
  {
    for (int a = 0; a < data->GetNumberOfArrays(); ++a)
    {
      if (vtkDataArray* array = data->GetArray(a))
      {
        auto copy = vtk::TakeSmartPointer(array->NewInstance());
        copy->DeepCopy(array);
        arrays.emplace_back(copy);
      }
    }
  }
  return arrays;
}

/// The outputs of three frames; `parallel` (when given) gets the projectors constructed on
/// vtkSMPTools' threads over them.
std::vector<vtkSmartPointer<vtkDataArray>> Outputs(
  vtkPolyData* mesh, int mode, vtkIdType* parallel = nullptr)
{
  toontest::FilterPipeline pipeline(mesh, 20.0, 15.0);
  pipeline.Clusters->SetSearchMode(mode);
  pipeline.Clusters->SetSampleFraction(0.05);
  std::vector<vtkSmartPointer<vtkDataArray>> all;
  for (int frame = 0; frame < 3; ++frame)
  {
    pipeline.Camera->Azimuth(7.0);
    for (const auto& array : ArraysOf(pipeline.Run()))
    {
      all.push_back(array);
    }
    if (parallel)
    {
      *parallel += pipeline.Projectors->GetNumberOfParallelConstructions();
    }
  }
  EXPECT_EQ(pipeline.Errors->Count, 0) << pipeline.Errors->LastMessage;
  return all;
}
}

TEST(Threads, TheFirstExecutionSwitchesSequentialToThreads)
{
  if (const char* chosen = std::getenv("VTK_SMP_BACKEND_IN_USE"); chosen && *chosen)
  {
    GTEST_SKIP() << "the environment chose a backend";
  }
  ASSERT_TRUE(vtkSMPTools::SetBackend("Sequential"));
  ASSERT_TRUE(vtkHighlightClusterFilter::GetAutomaticThreading());
  vtkSmartPointer<vtkPolyData> mesh = toontest::LoadRealMesh("elephant");
  ASSERT_TRUE(mesh);
  Outputs(mesh, vtkHighlightClusterFilter::Exact);
  EXPECT_EQ(std::string(vtkSMPTools::GetBackend()), "STDThread");
}

TEST(Threads, OffKeepsTheApplicationsBackend)
{
  ASSERT_TRUE(vtkSMPTools::SetBackend("Sequential"));
  vtkHighlightClusterFilter::SetAutomaticThreading(false);
  vtkSmartPointer<vtkPolyData> mesh = toontest::LoadRealMesh("elephant");
  ASSERT_TRUE(mesh);
  Outputs(mesh, vtkHighlightClusterFilter::Exact);
  EXPECT_EQ(std::string(vtkSMPTools::GetBackend()), "Sequential");
}

TEST(Threads, OneAndTwoThreadsGiveTheSameBytes)
{
  vtkSmartPointer<vtkPolyData> mesh = toontest::LoadRealMesh("bunny00");
  ASSERT_TRUE(mesh);
  for (int mode : { vtkHighlightClusterFilter::Exhaustive, vtkHighlightClusterFilter::Exact,
         vtkHighlightClusterFilter::Randomized })
  {
    ASSERT_TRUE(vtkSMPTools::SetBackend("Sequential"));
    const auto one = Outputs(mesh, mode);
    ASSERT_TRUE(vtkSMPTools::SetBackend("STDThread"));
    vtkSMPTools::Initialize(2);
    vtkIdType parallel = 0;
    const auto two = Outputs(mesh, mode, &parallel);
    // The first frame's clusters each run CGAL's optimizer (OBB, the default): on threads.
    EXPECT_GT(parallel, 0) << "mode " << mode;
    ASSERT_EQ(one.size(), two.size()) << "mode " << mode;
    ASSERT_FALSE(one.empty());
    for (std::size_t a = 0; a < one.size(); ++a)
    {
      EXPECT_TRUE(toontest::SameBytes(one[a], two[a]))
        << "mode " << mode << ": " << (one[a]->GetName() ? one[a]->GetName() : "?");
    }
  }
}

TEST(Threads, TheConnectivityFingerprintIsTheSameOnOneAndTwoThreads)
{
  // Hashed on the threads in fixed chunks (a mesh of more than eight): the same value on
  // one thread and on two, for other arrays of the same cells; other cells differ.
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(300);
  sphere->SetPhiResolution(300);
  sphere->Update();
  vtkPolyData* mesh = sphere->GetOutput();
  ASSERT_GT(mesh->GetPolys()->GetNumberOfConnectivityIds(), 8 * 65536);
  const auto copied = [mesh]
  {
    auto copy = vtkSmartPointer<vtkPolyData>::New();
    copy->DeepCopy(mesh); // new cell arrays: not a remembered fingerprint
    return copy;
  };
  ASSERT_TRUE(vtkSMPTools::SetBackend("Sequential"));
  const std::uint64_t one = vtkToonPolygons::Fingerprint(copied());
  ASSERT_TRUE(vtkSMPTools::SetBackend("STDThread"));
  vtkSMPTools::Initialize(2);
  vtkSmartPointer<vtkPolyData> other = copied();
  EXPECT_EQ(vtkToonPolygons::Fingerprint(other), one);
  vtkIdType size = 0;
  const vtkIdType* ids = nullptr;
  other->GetPolys()->GetCellAtId(1000, size, ids);
  const std::vector<vtkIdType> turned = { ids[1], ids[2], ids[0] };
  other->GetPolys()->ReplaceCellAtId(1000, size, turned.data());
  other->GetPolys()->Modified(); // VTK's rule: who changes data says so (else remembered)
  EXPECT_NE(vtkToonPolygons::Fingerprint(other), one) << "a cell's ids turned";
}
