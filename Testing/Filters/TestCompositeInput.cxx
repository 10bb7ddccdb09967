// SPDX-License-Identifier: BSD-3-Clause
// Both filters on composite input (the ParaView representation's case): every block gives
// what the same pipeline gives on that block alone, and each block keeps its mesh state
// (graph, patches, coherence, OBB reuse) from one frame to the next.
#include "FilterTestUtilities.h"
#include "ToonScene.h"
#include "vtkHighlightClusterFilter.h"
#include "vtkHighlightProjectorFilter.h"

#include "vtkCamera.h"
#include "vtkFieldData.h"
#include "vtkLight.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <gtest/gtest.h>

#include <memory>

#include <string>
#include <vector>

namespace
{
const char* const PointArrays[] = { "ToonIntensity", "ToonLabel", "HighlightClusterId",
  "HighlightProjectorId" };
const char* const FieldArrays[] = { "HighlightCenter", "HighlightMemberIds", "HighlightTrackId",
  "HighlightTrackAge", "HighlightProjectorMatrix", "HighlightProjectorUp",
  "HighlightPatternOpacity", "HighlightProjectorTrackId" };

/// Cluster filter (Exact search) + projector filter (OBB up vectors) for one camera.
struct Pipeline
{
  vtkNew<vtkHighlightClusterFilter> Clusters;
  vtkNew<vtkHighlightProjectorFilter> Projectors;
  vtkNew<toontest::EventCounter> Errors;
  toontest::ToonView View;

  Pipeline(vtkDataObject* input, vtkCamera* camera, vtkLight* light)
    : View(this->Clusters, camera, { light }, 15.0)
  {
    this->Clusters->SetInputDataObject(input);
    this->Clusters->SetSpecularThreshold(0.85);
    this->Clusters->SetSearchModeToExact();
    this->Projectors->SetInputConnection(this->Clusters->GetOutputPort());
    this->Projectors->SetUpVectorMode(vtkHighlightProjectorFilter::OBB);
    this->Clusters->AddObserver(vtkCommand::ErrorEvent, this->Errors);
    this->Projectors->AddObserver(vtkCommand::ErrorEvent, this->Errors);
  }

  vtkDataObject* Run()
  {
    this->Projectors->Update();
    return this->Projectors->GetOutputDataObject(0);
  }
};
}

TEST(CompositeInput, EachBlockMatchesItsOwnPipelineAndKeepsItsMeshState)
{
  std::vector<vtkSmartPointer<vtkPolyData>> meshes = { toontest::LoadRealMesh("elephant"),
    toontest::LoadRealMesh("cow") };
  ASSERT_TRUE(meshes[0] && meshes[1]);
  vtkNew<vtkMultiBlockDataSet> blocks;
  blocks->SetNumberOfBlocks(2);
  for (unsigned int b = 0; b < 2; ++b)
  {
    blocks->SetBlock(b, meshes[b]);
  }
  vtkSmartPointer<vtkCamera> camera = toonscene::MakeCamera(meshes[0], 0.0, 0.0);
  vtkSmartPointer<vtkLight> light = toonscene::MakeKeyLight();
  Pipeline composite(blocks, camera, light);
  // Each block's own pipeline, kept across frames: tracking and temporal coherence keep
  // one history per block, the same as the block's own pipeline.
  std::vector<std::unique_ptr<Pipeline>> alone;
  for (unsigned int b = 0; b < 2; ++b)
  {
    alone.push_back(std::make_unique<Pipeline>(meshes[b], camera, light));
  }

  // Three frames: a turn, then a tiny move that keeps most clusters' vertex sets.
  for (double azimuth : { 0.0, 20.0, 0.05 })
  {
    camera->Azimuth(azimuth);
    auto* output = vtkMultiBlockDataSet::SafeDownCast(composite.Run());
    ASSERT_NE(output, nullptr);
    ASSERT_EQ(output->GetNumberOfBlocks(), 2U);
    for (unsigned int b = 0; b < 2; ++b)
    {
      const std::string label =
        "block " + std::to_string(b) + " at azimuth step " + std::to_string(azimuth);
      auto* block = vtkPolyData::SafeDownCast(output->GetBlock(b));
      ASSERT_NE(block, nullptr) << label;
      auto* expected = vtkPolyData::SafeDownCast(alone[b]->Run());
      EXPECT_GT(alone[b]->Clusters->GetNumberOfClusters(), 0) << label;
      for (const char* name : PointArrays)
      {
        EXPECT_TRUE(toontest::SameBytes(
          block->GetPointData()->GetArray(name), expected->GetPointData()->GetArray(name)))
          << label << ": " << name;
      }
      for (const char* name : FieldArrays)
      {
        EXPECT_TRUE(toontest::SameBytes(
          block->GetFieldData()->GetArray(name), expected->GetFieldData()->GetArray(name)))
          << label << ": " << name;
      }
    }
  }
  EXPECT_EQ(composite.Errors->Count, 0) << composite.Errors->LastMessage;
  // One mesh state per block, built once: the frames only moved the camera.
  EXPECT_EQ(composite.Clusters->GetMeshBuildCount(), 2);
  // The tiny move reused the last block's OBBs from its previous frame.
  EXPECT_GT(composite.Projectors->GetNumberOfReusedBoxes(), 0);

  // Moving one block's points (and telling the pipeline, through the multiblock) refits
  // that block's state only (the same cells); new cells rebuild it.
  meshes[0]->GetPoints()->Modified();
  blocks->Modified();
  composite.Run();
  EXPECT_EQ(composite.Clusters->GetMeshBuildCount(), 2);
  EXPECT_EQ(composite.Clusters->GetMeshRefitCount(), 1);
  meshes[0]->SetPolys(toontest::ShiftedCells(meshes[0]->GetPolys(), 1));
  blocks->Modified();
  composite.Run();
  EXPECT_EQ(composite.Clusters->GetMeshBuildCount(), 3);
}

TEST(CompositeInput, MoreBlocksThanTheCacheHoldsStayCorrect)
{
  // 20 blocks (the cache keeps 16): the states are evicted and rebuilt, never mixed up.
  vtkSmartPointer<vtkPolyData> sphere = toonscene::MakeSphere(3);
  vtkNew<vtkMultiBlockDataSet> blocks;
  blocks->SetNumberOfBlocks(20);
  std::vector<vtkSmartPointer<vtkPolyData>> meshes;
  for (unsigned int b = 0; b < 20; ++b)
  {
    auto mesh = vtkSmartPointer<vtkPolyData>::New();
    mesh->DeepCopy(sphere);
    // Each block a little different: scaled by 1 + b / 10.
    vtkPoints* points = mesh->GetPoints();
    for (vtkIdType p = 0; p < points->GetNumberOfPoints(); ++p)
    {
      double x[3];
      points->GetPoint(p, x);
      const double s = 1.0 + 0.1 * b;
      points->SetPoint(p, s * x[0], s * x[1], s * x[2]);
    }
    meshes.push_back(mesh);
    blocks->SetBlock(b, mesh);
  }
  vtkSmartPointer<vtkCamera> camera = toonscene::MakeCamera(sphere, 0.0, 0.0);
  vtkSmartPointer<vtkLight> light = toonscene::MakeKeyLight();
  Pipeline composite(blocks, camera, light);
  for (int frame = 0; frame < 2; ++frame)
  {
    camera->Azimuth(15.0);
    auto* output = vtkMultiBlockDataSet::SafeDownCast(composite.Run());
    ASSERT_NE(output, nullptr);
    for (unsigned int b = 0; b < 20; ++b)
    {
      auto* block = vtkPolyData::SafeDownCast(output->GetBlock(b));
      ASSERT_NE(block, nullptr);
      Pipeline alone(meshes[b], camera, light);
      auto* expected = vtkPolyData::SafeDownCast(alone.Run());
      for (const char* name : PointArrays)
      {
        EXPECT_TRUE(toontest::SameBytes(
          block->GetPointData()->GetArray(name), expected->GetPointData()->GetArray(name)))
          << "block " << b << ", frame " << frame << ": " << name;
      }
    }
  }
  EXPECT_EQ(composite.Errors->Count, 0) << composite.Errors->LastMessage;
  // Each frame visits the 20 blocks in order, so with 16 kept every visit is a rebuild.
  EXPECT_EQ(composite.Clusters->GetMeshBuildCount(), 40);
}
