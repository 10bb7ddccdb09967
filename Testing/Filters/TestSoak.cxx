// SPDX-License-Identifier: BSD-3-Clause
// 10,000 consecutive executions over a moving camera and light on a real mesh: memory at the
// start and at the end, and results identical to fresh executions at checkpoints.
#include "FilterTestUtilities.h"
#include "ToonScene.h"
#include "vtkHighlightClusterFilter.h"
#include "vtkHighlightProjectorFilter.h"

#include "vtkCamera.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkLight.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>
#include <fstream>

#if defined(__SANITIZE_ADDRESS__)
// From the AddressSanitizer runtime (sanitizer/allocator_interface.h, not shipped by every
// compiler package).
extern "C" std::size_t __sanitizer_get_current_allocated_bytes();
#endif

namespace
{
/// Memory in use, in KiB: the resident set size from /proc/self/statm, or under
/// AddressSanitizer (whose quarantine keeps freed memory resident) the live heap.
long ResidentKiB()
{
#if defined(__SANITIZE_ADDRESS__)
  return static_cast<long>(__sanitizer_get_current_allocated_bytes() / 1024);
#else
  std::ifstream statm("/proc/self/statm");
  long size = 0;
  long resident = 0;
  statm >> size >> resident;
  return resident * 4; // 4 KiB pages
#endif
}

/// The filter's input, search mode and thresholds; the view and the material are `view`'s.
void Configure(vtkHighlightClusterFilter* clusters, vtkPolyData* mesh, int mode)
{
  clusters->SetInputData(mesh);
  clusters->SetSpecularThreshold(0.85);
  clusters->SetSearchMode(mode);
}
}

TEST(Soak, TenThousandExecutions)
{
  vtkSmartPointer<vtkPolyData> mesh = toontest::LoadRealMesh("cow");
  ASSERT_TRUE(mesh);
  vtkSmartPointer<vtkCamera> camera = toonscene::MakeCamera(mesh);
  vtkNew<vtkLight> light;
  light->SetFocalPoint(camera->GetFocalPoint());
  // Exhaustive (the result must not depend on history) with the exact search alternating.
  vtkNew<vtkHighlightClusterFilter> clusters;
  toontest::ToonView view(clusters, camera, { light }, 15.0);
  Configure(clusters, mesh, vtkHighlightClusterFilter::Exhaustive);
  // Without temporal coherence the projectors must not depend on history either; a second
  // projector filter follows the tracks (its state must not grow).
  vtkNew<vtkHighlightProjectorFilter> projectors;
  projectors->SetInputConnection(clusters->GetOutputPort());
  projectors->SetUpVectorModeToMinRectangle();
  projectors->TemporalCoherenceOff();
  vtkNew<vtkHighlightProjectorFilter> followers;
  followers->SetInputConnection(clusters->GetOutputPort());
  followers->SetUpVectorModeToMinRectangle();
  constexpr int executions = 10000;
  long startKiB = 0;
  int checkpoints = 0;
  for (int i = 0; i < executions; ++i)
  {
    camera->Azimuth(0.7);
    const double angle = 0.013 * i;
    light->SetPosition(camera->GetFocalPoint()[0] + std::cos(angle),
      camera->GetFocalPoint()[1] + 1.0, camera->GetFocalPoint()[2] + std::sin(angle) + 1.5);
    clusters->SetSearchMode(
      i % 2 == 0 ? vtkHighlightClusterFilter::Exhaustive : vtkHighlightClusterFilter::Exact);
    projectors->Update();
    followers->Update();
    if (i == 100)
    {
      startKiB = ResidentKiB(); // after the caches and allocator pools have settled
    }
    if (i % 2500 == 0 || i == executions - 1)
    {
      vtkNew<vtkHighlightClusterFilter> fresh;
      fresh->SetRenderer(view.Renderer);
      fresh->SetProp3D(view.Actor);
      Configure(fresh, mesh, clusters->GetSearchMode());
      vtkNew<vtkHighlightProjectorFilter> freshProjectors;
      freshProjectors->SetInputConnection(fresh->GetOutputPort());
      freshProjectors->SetUpVectorModeToMinRectangle();
      freshProjectors->TemporalCoherenceOff();
      freshProjectors->Update();
      // The followed projectors: every cluster has one, and each is a unit frame.
      vtkFieldData* followed = followers->GetOutput()->GetFieldData();
      vtkDataArray* up = followed->GetArray("HighlightProjectorUp");
      vtkDataArray* look = followed->GetArray("HighlightProjectorLook");
      ASSERT_TRUE(up && look);
      EXPECT_GE(up->GetNumberOfTuples(), clusters->GetNumberOfClusters());
      for (vtkIdType c = 0; c < up->GetNumberOfTuples(); ++c)
      {
        const double* u = up->GetTuple3(c);
        const double norm = u[0] * u[0] + u[1] * u[1] + u[2] * u[2];
        EXPECT_NEAR(norm, 1.0, 1e-9) << "execution " << i;
      }
      vtkPolyData* a = projectors->GetOutput();
      vtkPolyData* b = freshProjectors->GetOutput();
      EXPECT_TRUE(toontest::SameBytes(a->GetPointData()->GetArray("HighlightClusterId"),
        b->GetPointData()->GetArray("HighlightClusterId")))
        << "execution " << i;
      for (const char* name :
        { "HighlightCenter", "HighlightProjectorMatrix", "HighlightDepthRange" })
      {
        EXPECT_TRUE(
          toontest::SameBytes(a->GetFieldData()->GetArray(name), b->GetFieldData()->GetArray(name)))
          << "execution " << i << ": " << name;
      }
      ++checkpoints;
    }
  }
  const long endKiB = ResidentKiB();
  std::printf("resident memory after 100 executions %ld KiB, after %d: %ld KiB\n", startKiB,
    executions, endKiB);
  EXPECT_EQ(checkpoints, 5);
  // The bound: 2 MiB of growth over 9,900 executions (about 200 bytes per execution would
  // already exceed it), while one execution on the cow touches about 300 KiB.
  EXPECT_LT(endKiB - startKiB, 2048) << "memory grew by " << (endKiB - startKiB) << " KiB";
}
