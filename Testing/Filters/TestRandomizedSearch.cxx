// SPDX-License-Identifier: BSD-3-Clause
// Randomized search against Exhaustive along a 36-step camera orbit: recall is measured and
// printed; only what must hold is asserted.
#include "FilterTestUtilities.h"
#include "ToonScene.h"
#include "vtkHighlightClusterFilter.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkUnsignedCharArray.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>

namespace
{
struct Recall
{
  double Vertices = 0.0;
  double Clusters = 0.0;
};

/// Recall of `found` against `truth`: specular vertices found, and truth clusters found whole.
Recall Measure(const toontest::Partition& truth, const toontest::Partition& found)
{
  std::size_t truthVertices = 0;
  std::size_t foundVertices = 0;
  std::size_t foundClusters = 0;
  for (const auto& cluster : truth)
  {
    truthVertices += cluster.size();
    if (found.count(cluster))
    {
      ++foundClusters;
    }
  }
  for (const auto& cluster : found)
  {
    foundVertices += cluster.size();
  }
  Recall recall;
  recall.Vertices = truthVertices ? double(foundVertices) / double(truthVertices) : 1.0;
  recall.Clusters = truth.empty() ? 1.0 : double(foundClusters) / double(truth.size());
  return recall;
}

/// The headlight of `camera` on an actor with specular power 15 (kept for the whole test).
void Configure(vtkHighlightClusterFilter* filter, vtkPolyData* mesh, vtkCamera* camera)
{
  static const vtkSmartPointer<vtkActor> actor = toonscene::MakeActor(0.1, 0.7, 0.5, 15.0);
  filter->SetInputData(mesh);
  filter->SetCamera(camera);
  filter->SetProp3D(actor);
  filter->SetSpecularThreshold(0.85);
}
}

TEST(RandomizedSearch, RecallAlongAnOrbit)
{
  for (const std::string& name : { std::string("elephant"), std::string("bunny00") })
  {
    vtkSmartPointer<vtkPolyData> mesh = toontest::LoadRealMesh(name);
    ASSERT_TRUE(mesh);
    std::printf("%s (%lld vertices): recall of Randomized against Exhaustive, 36-step orbit\n",
      name.c_str(), static_cast<long long>(mesh->GetNumberOfPoints()));
    std::printf("%10s %10s %14s %14s %12s\n", "fraction", "coherence", "vertex recall",
      "cluster recall", "shaded/frame");
    for (double fraction : { 0.002, 0.01, 0.05, 0.2 })
    {
      double meanVertexRecall[2] = { 0.0, 0.0 };
      double meanClusterRecall[2] = { 0.0, 0.0 };
      double meanShaded[2] = { 0.0, 0.0 };
      for (int coherent = 0; coherent < 2; ++coherent)
      {
        vtkSmartPointer<vtkCamera> camera = toonscene::MakeCamera(mesh);
        vtkNew<vtkHighlightClusterFilter> exhaustive;
        Configure(exhaustive, mesh, camera);
        vtkNew<vtkHighlightClusterFilter> randomized;
        Configure(randomized, mesh, camera);
        randomized->SetSearchModeToRandomized();
        randomized->SetSampleFraction(fraction);
        randomized->SetFrameCoherence(coherent != 0);
        randomized->SetRandomSeed(42);
        for (int step = 0; step < 36; ++step)
        {
          camera->Azimuth(10.0);
          exhaustive->Update();
          randomized->Update();
          const Recall recall = Measure(toontest::ClusterPartition(exhaustive->GetOutput()),
            toontest::ClusterPartition(randomized->GetOutput()));
          meanVertexRecall[coherent] += recall.Vertices / 36.0;
          meanClusterRecall[coherent] += recall.Clusters / 36.0;
          meanShaded[coherent] += double(randomized->GetNumberOfShadedPoints()) / 36.0;
        }
        std::printf("%10g %10s %14.3f %14.3f %12.0f\n", fraction, coherent ? "on" : "off",
          meanVertexRecall[coherent], meanClusterRecall[coherent], meanShaded[coherent]);
      }
      // The coherent run tries a superset of the seeds of the non-coherent one.
      EXPECT_GE(meanVertexRecall[1], meanVertexRecall[0]) << name << " fraction " << fraction;
      EXPECT_GE(meanClusterRecall[1], meanClusterRecall[0]) << name << " fraction " << fraction;
    }
  }
}

TEST(RandomizedSearch, FractionOneEqualsExhaustiveBitForBit)
{
  vtkSmartPointer<vtkPolyData> mesh = toontest::LoadRealMesh("cow");
  ASSERT_TRUE(mesh);
  vtkSmartPointer<vtkCamera> camera = toonscene::MakeCamera(mesh, 30.0, 10.0);
  vtkNew<vtkHighlightClusterFilter> exhaustive;
  Configure(exhaustive, mesh, camera);
  vtkNew<vtkHighlightClusterFilter> randomized;
  Configure(randomized, mesh, camera);
  randomized->SetSearchModeToRandomized();
  randomized->SetSampleFraction(1.0);
  for (int step = 0; step < 3; ++step)
  {
    camera->Azimuth(25.0);
    exhaustive->Update();
    randomized->Update();
    vtkPolyData* a = exhaustive->GetOutput();
    vtkPolyData* b = randomized->GetOutput();
    ASSERT_GT(exhaustive->GetNumberOfClusters(), 0);
    for (const char* array : { "ToonLabel", "HighlightClusterId" })
    {
      vtkDataArray* x = a->GetPointData()->GetArray(array);
      vtkDataArray* y = b->GetPointData()->GetArray(array);
      EXPECT_TRUE(toontest::SameBytes(x, y)) << array;
    }
    // Exhaustive's float pass: the same intensities to float precision, the specular
    // points' exactly.
    EXPECT_TRUE(toontest::SameIntensities(a->GetPointData()->GetArray("ToonIntensity"),
      b->GetPointData()->GetArray("ToonIntensity"), a->GetPointData()->GetArray("ToonLabel")));
    for (const char* array : { "HighlightVertexCount", "HighlightCenter", "HighlightMeanNormal",
           "HighlightPeakIntensity" })
    {
      vtkDataArray* x = a->GetFieldData()->GetArray(array);
      vtkDataArray* y = b->GetFieldData()->GetArray(array);
      EXPECT_TRUE(toontest::SameBytes(x, y)) << array;
    }
  }
}

TEST(RandomizedSearch, SameSeedSameResult)
{
  vtkSmartPointer<vtkPolyData> mesh = toontest::LoadRealMesh("fandisk");
  ASSERT_TRUE(mesh);
  vtkSmartPointer<vtkCamera> camera = toonscene::MakeCamera(mesh);
  vtkNew<vtkHighlightClusterFilter> first;
  vtkNew<vtkHighlightClusterFilter> second;
  vtkNew<vtkHighlightClusterFilter> otherSeed;
  for (vtkHighlightClusterFilter* filter : { first.Get(), second.Get(), otherSeed.Get() })
  {
    Configure(filter, mesh, camera);
    filter->SetSearchModeToRandomized();
    filter->SetSampleFraction(0.02);
    filter->SetRandomSeed(filter == otherSeed.Get() ? 8 : 7);
  }
  bool seedsDiffer = false;
  for (int step = 0; step < 12; ++step)
  {
    camera->Azimuth(30.0);
    first->Update();
    second->Update();
    otherSeed->Update();
    for (const char* array : { "ToonIntensity", "ToonLabel", "HighlightClusterId" })
    {
      vtkDataArray* x = first->GetOutput()->GetPointData()->GetArray(array);
      vtkDataArray* y = second->GetOutput()->GetPointData()->GetArray(array);
      vtkDataArray* z = otherSeed->GetOutput()->GetPointData()->GetArray(array);
      EXPECT_TRUE(toontest::SameBytes(x, y)) << array;
      seedsDiffer = seedsDiffer || !toontest::SameBytes(x, z);
    }
  }
  EXPECT_TRUE(seedsDiffer) << "the seed has no effect on the samples";
}
