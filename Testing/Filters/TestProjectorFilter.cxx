// SPDX-License-Identifier: BSD-3-Clause
// vtkHighlightProjectorFilter on real meshes: VTK's vtkProjectedTexture as the oracle of the
// texture coordinates, invariance under scaling and moving, the pipeline's hard cases, and
// bad input.
#include "FilterTestUtilities.h"
#include "ToonScene.h"
#include "vtkHighlightClusterFilter.h"
#include "vtkHighlightProjectorFilter.h"
#include "vtkToonArrayChanges.h"

#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkIdTypeArray.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkLightKit.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkProjectedTexture.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkTransform.h"
#include "vtkTransformPolyDataFilter.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

namespace
{
const char* const ProjectorArrays[] = { "HighlightProjectorPosition", "HighlightProjectorLook",
  "HighlightProjectorUp", "HighlightProjectorRight", "HighlightProjectorMatrix",
  "HighlightDepthRange", "HighlightProjectorExtent" };

using Pipeline = toontest::FilterPipeline;

/// Every projector of `output` is finite and orthonormal to 1e-9.
void ExpectValidProjectors(vtkPolyData* output, const std::string& label)
{
  vtkFieldData* fd = output->GetFieldData();
  for (const char* name : ProjectorArrays)
  {
    vtkDataArray* array = fd->GetArray(name);
    ASSERT_NE(array, nullptr) << label << ": " << name;
    for (vtkIdType i = 0; i < array->GetNumberOfValues(); ++i)
    {
      ASSERT_TRUE(std::isfinite(array->GetComponent(
        i / array->GetNumberOfComponents(), static_cast<int>(i % array->GetNumberOfComponents()))))
        << label << ": " << name;
    }
  }
  vtkDataArray* look = fd->GetArray("HighlightProjectorLook");
  vtkDataArray* up = fd->GetArray("HighlightProjectorUp");
  vtkDataArray* right = fd->GetArray("HighlightProjectorRight");
  for (vtkIdType c = 0; c < look->GetNumberOfTuples(); ++c)
  {
    double l[3], u[3], r[3];
    look->GetTuple(c, l);
    up->GetTuple(c, u);
    right->GetTuple(c, r);
    EXPECT_LT(std::abs(vtkMath::Norm(l) - 1.0), 1e-9) << label;
    EXPECT_LT(std::abs(vtkMath::Norm(u) - 1.0), 1e-9) << label;
    EXPECT_LT(std::abs(vtkMath::Norm(r) - 1.0), 1e-9) << label;
    EXPECT_LT(std::abs(vtkMath::Dot(l, u)), 1e-9) << label;
    EXPECT_LT(std::abs(vtkMath::Dot(l, r)), 1e-9) << label;
    EXPECT_LT(std::abs(vtkMath::Dot(u, r)), 1e-9) << label;
  }
}
}

TEST(ProjectorFilter, TextureCoordinatesMatchVtkProjectedTexture)
{
  for (const char* name : { "elephant", "cow", "bunny00" })
  {
    vtkSmartPointer<vtkPolyData> mesh = toontest::LoadRealMesh(name);
    ASSERT_TRUE(mesh);
    Pipeline pipeline(mesh, 30.0, 15.0);
    pipeline.Projectors->SetProjectionModeToPerspective();
    pipeline.Projectors->SetPatternFitToCover(); // the frustum holds the whole cluster
    vtkPolyData* out = pipeline.Run();
    vtkFieldData* fd = out->GetFieldData();
    const vtkIdType k = fd->GetArray("HighlightProjectorMatrix")->GetNumberOfTuples();
    ASSERT_GT(k, 0) << name;
    vtkIdType compared = 0;
    for (vtkIdType c = 0; c < k; ++c)
    {
      double position[3], center[3], up[3], matrix[16], depth[2];
      fd->GetArray("HighlightProjectorPosition")->GetTuple(c, position);
      // The point it looks at: P_m, or where SupportShift moved the pattern.
      fd->GetArray("HighlightProjectorCenter")->GetTuple(c, center);
      fd->GetArray("HighlightProjectorUp")->GetTuple(c, up);
      fd->GetArray("HighlightProjectorMatrix")->GetTuple(c, matrix);
      fd->GetArray("HighlightDepthRange")->GetTuple(c, depth);
      const double extent = fd->GetArray("HighlightProjectorExtent")->GetTuple1(c);
      const double distance = std::sqrt(vtkMath::Distance2BetweenPoints(position, center));
      // The same pinhole in VTK's terms: width and height of the frustum at distance 1.
      vtkNew<vtkProjectedTexture> oracle;
      oracle->SetInputData(mesh);
      oracle->SetPosition(position);
      oracle->SetFocalPoint(center);
      oracle->SetUp(up);
      oracle->SetAspectRatio(2.0 * extent / distance, 2.0 * extent / distance, 1.0);
      oracle->Update();
      vtkDataArray* tcoords = oracle->GetOutput()->GetPointData()->GetTCoords();
      double look[3];
      vtkMath::Subtract(center, position, look);
      vtkMath::Normalize(look);
      for (vtkIdType p = 0; p < mesh->GetNumberOfPoints(); ++p)
      {
        const double* x = mesh->GetPoint(p);
        double diff[3];
        vtkMath::Subtract(x, position, diff);
        const double along = vtkMath::Dot(diff, look);
        const auto st = toontest::TextureCoordinates(matrix, x);
        // Where the pattern can land: inside the depth range and near the frustum.
        if (along < depth[0] || along > depth[1] || std::abs(st[0] - 0.5) > 1.0 ||
          std::abs(st[1] - 0.5) > 1.0)
        {
          continue;
        }
        EXPECT_NEAR(st[0], tcoords->GetComponent(p, 0), 1e-5) << name << " cluster " << c;
        EXPECT_NEAR(st[1], tcoords->GetComponent(p, 1), 1e-5) << name << " cluster " << c;
        ++compared;
      }
      // Each cluster's own vertices fall inside the pattern.
      vtkDataArray* ids = out->GetPointData()->GetArray("HighlightClusterId");
      for (vtkIdType p = 0; p < out->GetNumberOfPoints(); ++p)
      {
        if (ids->GetTuple1(p) == static_cast<double>(c))
        {
          const auto st = toontest::TextureCoordinates(matrix, out->GetPoint(p));
          EXPECT_TRUE(st[0] > 0.0 && st[0] < 1.0 && st[1] > 0.0 && st[1] < 1.0) << name;
        }
      }
    }
    EXPECT_GT(compared, k) << name;
  }
}

TEST(ProjectorFilter, EveryModeOnRealMeshesIsValidAndDeterministic)
{
  for (const std::string& name : toontest::RealMeshNames())
  {
    vtkSmartPointer<vtkPolyData> mesh = toontest::LoadRealMesh(name);
    ASSERT_TRUE(mesh);
    for (int mode = 0; mode < 4; ++mode)
    {
      Pipeline first(mesh, 50.0, 20.0);
      Pipeline second(mesh, 50.0, 20.0);
      first.Projectors->SetUpVectorMode(mode);
      second.Projectors->SetUpVectorMode(mode);
      vtkPolyData* a = first.Run();
      vtkPolyData* b = second.Run();
      const std::string label = name + " mode " + std::to_string(mode);
      ExpectValidProjectors(a, label);
      EXPECT_EQ(first.Errors->Count, 0) << label;
      for (const char* array : ProjectorArrays)
      {
        vtkDataArray* x = a->GetFieldData()->GetArray(array);
        vtkDataArray* y = b->GetFieldData()->GetArray(array);
        EXPECT_TRUE(toontest::SameBytes(x, y)) << label << " " << array;
      }
    }
  }
}

TEST(ProjectorFilter, ScaledAndMovedMeshesGiveTheSameProjectors)
{
  // The bunny scaled by 1e-6 and 1e6 and moved by 1e7, camera and light moved with it:
  // after undoing the transform, positions agree to 1e-6 of the mesh size and directions
  // to 1e-6 (1e7 leaves a double about 9 significant digits for a mesh of size 0.2).
  vtkSmartPointer<vtkPolyData> mesh = toontest::LoadRealMesh("bunny00");
  ASSERT_TRUE(mesh);
  Pipeline reference(mesh, 20.0, 10.0);
  vtkPolyData* expected = reference.Run();
  const vtkIdType k = reference.Clusters->GetNumberOfClusters();
  ASSERT_GT(k, 0);
  const double size = mesh->GetLength();
  struct Similarity
  {
    double Scale;
    double Shift;
  };
  for (const Similarity s :
    { Similarity{ 1e-6, 0.0 }, Similarity{ 1e6, 0.0 }, Similarity{ 1.0, 1e7 } })
  {
    vtkNew<vtkTransform> transform;
    transform->Translate(s.Shift, s.Shift, s.Shift);
    transform->Scale(s.Scale, s.Scale, s.Scale);
    vtkNew<vtkPolyData> withNormals;
    withNormals->ShallowCopy(mesh);
    withNormals->GetPointData()->SetNormals(expected->GetPointData()->GetNormals());
    vtkNew<vtkTransformPolyDataFilter> moved;
    moved->SetInputData(withNormals);
    moved->SetTransform(transform);
    moved->SetOutputPointsPrecision(vtkAlgorithm::DOUBLE_PRECISION);
    moved->Update();
    vtkNew<vtkCamera> camera;
    double p[3], f[3];
    transform->TransformPoint(reference.Camera->GetPosition(), p);
    transform->TransformPoint(reference.Camera->GetFocalPoint(), f);
    camera->SetPosition(p);
    camera->SetFocalPoint(f);
    Pipeline transformed(moved->GetOutput());
    transformed.View.Renderer->SetActiveCamera(camera); // its key light turns with it
    vtkPolyData* actual = transformed.Run();
    ASSERT_EQ(transformed.Clusters->GetNumberOfClusters(), k) << s.Scale << " " << s.Shift;
    ExpectValidProjectors(actual, "similarity");
    for (vtkIdType c = 0; c < k; ++c)
    {
      double a[3], b[3];
      expected->GetFieldData()->GetArray("HighlightProjectorPosition")->GetTuple(c, a);
      actual->GetFieldData()->GetArray("HighlightProjectorPosition")->GetTuple(c, b);
      for (int j = 0; j < 3; ++j)
      {
        EXPECT_NEAR((b[j] - s.Shift) / s.Scale, a[j], 1e-6 * size) << s.Scale << " " << s.Shift;
      }
      for (const char* direction : { "HighlightProjectorUp", "HighlightProjectorRight" })
      {
        expected->GetFieldData()->GetArray(direction)->GetTuple(c, a);
        actual->GetFieldData()->GetArray(direction)->GetTuple(c, b);
        for (int j = 0; j < 3; ++j)
        {
          EXPECT_NEAR(a[j], b[j], 1e-6) << direction << " " << s.Scale << " " << s.Shift;
        }
      }
    }
  }
}

TEST(ProjectorFilter, ExtremeShininessAndViewsOnTheSurface)
{
  vtkSmartPointer<vtkPolyData> mesh = toontest::LoadRealMesh("cow");
  ASSERT_TRUE(mesh);
  for (int mode = 0; mode < 4; ++mode)
  {
    for (double power : { 0.0, 1e4 })
    {
      Pipeline pipeline(mesh);
      pipeline.Projectors->SetUpVectorMode(mode);
      pipeline.View.Actor->GetProperty()->SetSpecularPower(power); // vtkProperty: n <= 128
      // n = 0 makes every lit vertex specular (huge clusters); with n = 1e4 a threshold
      // just under the brightest vertex leaves clusters of one or a few vertices.
      pipeline.Clusters->SetSpecularThreshold(0.95);
      if (power > 0.0)
      {
        pipeline.Clusters->Update();
        double range[2];
        pipeline.Clusters->GetOutput()->GetPointData()->GetArray("ToonIntensity")->GetRange(range);
        pipeline.Clusters->SetSpecularThreshold(range[1] - 1e-6);
      }
      ExpectValidProjectors(pipeline.Run(), "n=" + std::to_string(power));
      EXPECT_GT(pipeline.Clusters->GetNumberOfClusters(), 0) << power;
    }
    // The camera and a positional light sitting on a vertex of the mesh.
    Pipeline onSurface(mesh);
    onSurface.Projectors->SetUpVectorMode(mode);
    onSurface.Camera->SetPosition(mesh->GetPoint(10));
    onSurface.Camera->SetFocalPoint(0.0, 0.0, 0.0);
    vtkNew<vtkLight> light;
    light->SetPositional(true);
    light->SetPosition(mesh->GetPoint(20));
    onSurface.View.Renderer->RemoveAllLights();
    onSurface.View.Renderer->AddLight(light);
    ExpectValidProjectors(onSurface.Run(), "on the surface");
    EXPECT_EQ(onSurface.Errors->Count, 0);
  }
}

TEST(ProjectorFilter, ZeroAndNonUnitInputNormals)
{
  vtkSmartPointer<vtkPolyData> sphere = toonscene::MakeSphere(4);
  vtkNew<vtkPolyData> mesh;
  mesh->DeepCopy(sphere);
  vtkDataArray* normals = mesh->GetPointData()->GetNormals();
  for (vtkIdType p = 0; p < normals->GetNumberOfTuples(); ++p)
  {
    double n[3];
    normals->GetTuple(p, n);
    const double scale = p % 5 == 0 ? 0.0 : 3.0 + p % 7;
    normals->SetTuple3(p, n[0] * scale, n[1] * scale, n[2] * scale);
  }
  for (int mode = 0; mode < 4; ++mode)
  {
    Pipeline pipeline(mesh);
    pipeline.Projectors->SetUpVectorMode(mode);
    ExpectValidProjectors(pipeline.Run(), "normals");
    EXPECT_GT(pipeline.Clusters->GetNumberOfClusters(), 0);
  }
}

TEST(ProjectorFilter, ObbIsReusedForAnUnchangedVertexSet)
{
  vtkSmartPointer<vtkPolyData> mesh = toontest::LoadRealMesh("elephant");
  ASSERT_TRUE(mesh);
  Pipeline moving(mesh);
  moving.Projectors->TemporalCoherenceOff(); // the construction alone, compared bit for bit
  moving.Run();
  const vtkIdType k = moving.Clusters->GetNumberOfClusters();
  ASSERT_GT(k, 0);
  EXPECT_EQ(moving.Projectors->GetNumberOfReusedBoxes(), 0);
  moving.Camera->Azimuth(0.05); // a tiny move: most clusters keep their vertex sets
  vtkPolyData* reused = moving.Run();
  EXPECT_GT(moving.Projectors->GetNumberOfReusedBoxes(), 0);
  // Reuse changes nothing: a fresh filter on the same view gives the same bits.
  Pipeline fresh(mesh);
  fresh.Camera->Azimuth(0.05);
  vtkPolyData* computed = fresh.Run();
  for (const char* array : ProjectorArrays)
  {
    vtkDataArray* x = reused->GetFieldData()->GetArray(array);
    vtkDataArray* y = computed->GetFieldData()->GetArray(array);
    EXPECT_TRUE(toontest::SameBytes(x, y)) << array;
  }
}

TEST(ProjectorFilter, BadParametersAndMissingArrays)
{
  vtkSmartPointer<vtkPolyData> sphere = toonscene::MakeSphere(3);
  struct Case
  {
    const char* Parameter;
    void (*Apply)(vtkHighlightProjectorFilter*);
  };
  const Case cases[] = {
    { "Distance", [](vtkHighlightProjectorFilter* f) { f->SetDistance(-1.0); } },
    { "Margin", [](vtkHighlightProjectorFilter* f) { f->SetMargin(0.0); } },
    { "PatternScale", [](vtkHighlightProjectorFilter* f) { f->SetPatternScale(0.0); } },
    { "UpVectorMode", [](vtkHighlightProjectorFilter* f) { f->SetUpVectorMode(7); } },
    { "ProjectionMode", [](vtkHighlightProjectorFilter* f) { f->SetProjectionMode(-1); } },
    { "DistanceMode", [](vtkHighlightProjectorFilter* f) { f->SetDistanceMode(3); } },
    { "ObbPointCap", [](vtkHighlightProjectorFilter* f) { f->SetObbPointCap(2); } },
    { "CurvatureNeighbors", [](vtkHighlightProjectorFilter* f) { f->SetCurvatureNeighbors(3); } },
    { "IsotropyTolerance", [](vtkHighlightProjectorFilter* f) { f->SetIsotropyTolerance(1.0); } },
    { "SmoothingTime", [](vtkHighlightProjectorFilter* f) { f->SetSmoothingTime(-1.0); } },
    { "MaximumTurn", [](vtkHighlightProjectorFilter* f) { f->SetMaximumTurn(0.0); } },
    { "FadeFrames", [](vtkHighlightProjectorFilter* f) { f->SetFadeFrames(-1); } },
    { "ObbReuseOverlap", [](vtkHighlightProjectorFilter* f) { f->SetObbReuseOverlap(1.5); } },
    { "PatternFit", [](vtkHighlightProjectorFilter* f) { f->SetPatternFit(7); } },
    { "PatternSize", [](vtkHighlightProjectorFilter* f) { f->SetPatternSize(0.0); } },
    { "MinimumPatternSize",
      [](vtkHighlightProjectorFilter* f) { f->SetMinimumPatternSize(-1.0); } },
    { "ViewFacing", [](vtkHighlightProjectorFilter* f) { f->SetViewFacing(1.5); } },
    { "MinimumClusterSize", [](vtkHighlightProjectorFilter* f) { f->SetMinimumClusterSize(0); } },
    { "PatternSpacing", [](vtkHighlightProjectorFilter* f) { f->SetPatternSpacing(-1.0); } },
    { "MergeDistance", [](vtkHighlightProjectorFilter* f) { f->SetMergeDistance(-1.0); } },
    { "MinimumClusterArea",
      [](vtkHighlightProjectorFilter* f) { f->SetMinimumClusterArea(-1.0); } },
    { "SplitAspect", [](vtkHighlightProjectorFilter* f) { f->SetSplitAspect(0.5); } },
    { "MaximumSplit", [](vtkHighlightProjectorFilter* f) { f->SetMaximumSplit(0); } },
    { "PatternAxisScale",
      [](vtkHighlightProjectorFilter* f) { f->SetPatternAxisScale(1.0, 0.0); } },
    { "PatternSquash", [](vtkHighlightProjectorFilter* f) { f->SetPatternSquash(1.0); } },
    { "PatternRotation",
      [](vtkHighlightProjectorFilter* f)
      { f->SetPatternRotation(std::numeric_limits<double>::infinity()); } },
    { "light 2",
      [](vtkHighlightProjectorFilter* f)
      { f->SetLightPatternTransform(2, 0.0, 0.0, 0.0, -1.0, 1.0, 0.0); } },
    { "track 5",
      [](vtkHighlightProjectorFilter* f)
      { f->SetTrackPatternTransform(5, std::nan(""), 0.0, 0.0, 1.0, 1.0, 0.0); } },
  };
  for (const Case& c : cases)
  {
    Pipeline pipeline(sphere);
    c.Apply(pipeline.Projectors);
    vtkPolyData* out = pipeline.Run();
    EXPECT_GE(pipeline.Errors->Count, 1) << c.Parameter;
    EXPECT_NE(pipeline.Errors->LastMessage.find(c.Parameter), std::string::npos)
      << pipeline.Errors->LastMessage;
    EXPECT_EQ(out->GetNumberOfPoints(), 0) << c.Parameter;
  }
  // A mesh that did not go through the cluster filter.
  vtkNew<vtkHighlightProjectorFilter> alone;
  vtkNew<toontest::EventCounter> errors;
  alone->AddObserver(vtkCommand::ErrorEvent, errors);
  alone->SetInputData(sphere);
  alone->Update();
  EXPECT_NE(errors->LastMessage.find("HighlightClusterId"), std::string::npos)
    << errors->LastMessage;
  EXPECT_NE(errors->LastMessage.find("vtkHighlightClusterFilter"), std::string::npos);
  EXPECT_EQ(alone->GetOutput()->GetNumberOfPoints(), 0);
  // The cluster filter's output with a HighlightClusterId of the wrong length: an error
  // naming it, not a read past its end.
  {
    Pipeline labelled(sphere);
    labelled.Clusters->Update();
    vtkNew<vtkPolyData> cut;
    cut->DeepCopy(labelled.Clusters->GetOutput());
    vtkDataArray* ids = cut->GetPointData()->GetArray("HighlightClusterId");
    ASSERT_NE(ids, nullptr);
    ids->SetNumberOfTuples(ids->GetNumberOfTuples() / 2);
    alone->SetInputData(cut);
    errors->Count = 0;
    alone->Update();
    EXPECT_EQ(errors->Count, 1);
    EXPECT_NE(errors->LastMessage.find("HighlightClusterId has"), std::string::npos)
      << errors->LastMessage;
    EXPECT_EQ(alone->GetOutput()->GetNumberOfPoints(), 0);
  }
  // Empty input: empty output, no error.
  vtkNew<vtkPolyData> empty;
  alone->SetInputData(empty);
  errors->Count = 0;
  alone->Update();
  EXPECT_EQ(errors->Count, 0);
}

// A triangle soup (an STL file) repeats each position at every triangle around it. Jet
// fitting and the vertex spacing take the nearest *distinct* positions, so Curvature mode and
// the extents on the soup are those of the indexed mesh: the same construction (source), the
// same up vector to 1 degree (before, the 24 nearest points held about 4 positions and the
// fit fell back).
TEST(ProjectorFilter, TriangleSoupGivesTheIndexedMeshsProjectors)
{
  vtkSmartPointer<vtkPolyData> mesh = toontest::LoadRealMesh("knot1");
  ASSERT_TRUE(mesh);
  vtkNew<vtkPoints> soupPoints;
  soupPoints->SetDataTypeToDouble();
  vtkNew<vtkCellArray> soupPolys;
  vtkIdType size;
  const vtkIdType* ids;
  vtkCellArray* polys = mesh->GetPolys();
  for (polys->InitTraversal(); polys->GetNextCell(size, ids);)
  {
    soupPolys->InsertNextCell(size);
    for (vtkIdType k = 0; k < size; ++k)
    {
      soupPolys->InsertCellPoint(soupPoints->InsertNextPoint(mesh->GetPoint(ids[k])));
    }
  }
  vtkNew<vtkPolyData> soup;
  soup->SetPoints(soupPoints);
  soup->SetPolys(soupPolys);
  Pipeline indexed(mesh, 20.0, 10.0);
  Pipeline welded(soup, 20.0, 10.0);
  welded.View.Renderer->SetActiveCamera(indexed.Camera); // the soup's bounds are the mesh's
  for (const int up : { vtkHighlightProjectorFilter::Curvature, vtkHighlightProjectorFilter::PCA })
  {
    indexed.Projectors->SetUpVectorMode(up);
    welded.Projectors->SetUpVectorMode(up);
    vtkFieldData* expected = indexed.Run()->GetFieldData();
    vtkFieldData* got = welded.Run()->GetFieldData();
    const std::string label = "up mode " + std::to_string(up);
    vtkDataArray* expectedUp = expected->GetArray("HighlightProjectorUp");
    vtkDataArray* gotUp = got->GetArray("HighlightProjectorUp");
    ASSERT_TRUE(expectedUp && gotUp) << label;
    ASSERT_GE(expectedUp->GetNumberOfTuples(), 1) << label;
    ASSERT_EQ(gotUp->GetNumberOfTuples(), expectedUp->GetNumberOfTuples()) << label;
    vtkDataArray* expectedSource = expected->GetArray("HighlightUpVectorSource");
    vtkDataArray* gotSource = got->GetArray("HighlightUpVectorSource");
    vtkDataArray* expectedExtent = expected->GetArray("HighlightProjectorExtent");
    vtkDataArray* gotExtent = got->GetArray("HighlightProjectorExtent");
    for (vtkIdType c = 0; c < gotUp->GetNumberOfTuples(); ++c)
    {
      double a[3], b[3];
      expectedUp->GetTuple(c, a);
      gotUp->GetTuple(c, b);
      // P_m is the mean over the cluster's points, and the soup counts each position once per
      // triangle: the frames agree closely, not to the bit.
      EXPECT_GT(vtkMath::Dot(a, b), std::cos(vtkMath::RadiansFromDegrees(1.0)))
        << label << " cluster " << c;
      EXPECT_EQ(gotSource->GetTuple1(c), expectedSource->GetTuple1(c)) << label;
      EXPECT_NEAR(
        gotExtent->GetTuple1(c), expectedExtent->GetTuple1(c), 0.01 * expectedExtent->GetTuple1(c))
        << label;
    }
  }
}

namespace
{
/// Whether `p` is in the frustum of the row-major world -> clip matrix `m` (|ndc| <= 1).
bool InFrustum(const double m[16], const double p[3])
{
  double clip[4];
  for (std::size_t r = 0; r < 4; ++r)
  {
    clip[r] = m[4 * r] * p[0] + m[4 * r + 1] * p[1] + m[4 * r + 2] * p[2] + m[4 * r + 3];
  }
  return clip[3] > 0.0 && std::abs(clip[0]) <= clip[3] && std::abs(clip[1]) <= clip[3] &&
    std::abs(clip[2]) <= clip[3];
}

std::vector<double> Extents(vtkPolyData* output)
{
  vtkDataArray* extent = output->GetFieldData()->GetArray("HighlightProjectorExtent");
  std::vector<double> values;
  for (vtkIdType c = 0; c < extent->GetNumberOfTuples(); ++c)
  {
    values.push_back(extent->GetTuple1(c));
  }
  return values;
}
}

TEST(ProjectorFilter, PatternFitsSizeThePatternAsDocumented)
{
  vtkSmartPointer<vtkPolyData> mesh = toontest::LoadRealMesh("elephant");
  ASSERT_TRUE(mesh);
  Pipeline pipeline(mesh, 30.0, 10.0);
  // A window of 400 x 300 pixels gives the cluster filter the pixel size at each centre.
  vtkNew<vtkRenderWindow> window;
  window->SetSize(400, 300);
  window->AddRenderer(pipeline.View.Renderer);
  pipeline.Projectors->SetTemporalCoherence(false);
  pipeline.Projectors->SetMinimumPatternSize(0.0); // the sizes of the fits alone first
  pipeline.Projectors->SetPatternFitToCover();
  const std::vector<double> cover = Extents(pipeline.Run());
  ASSERT_GT(cover.size(), 2U);
  vtkFieldData* clusters = pipeline.Clusters->GetOutput()->GetFieldData();
  vtkDataArray* pixel = clusters->GetArray("HighlightPixelSize");
  ASSERT_NE(pixel, nullptr);
  ASSERT_EQ(pixel->GetNumberOfTuples(), static_cast<vtkIdType>(cover.size()));
  // By hand: 2 tan(view angle / 2) times the depth along the view direction, over 300.
  vtkCamera* camera = pipeline.Camera;
  for (vtkIdType c = 0; c < pixel->GetNumberOfTuples(); ++c)
  {
    double center[3];
    clusters->GetArray("HighlightCenter")->GetTuple(c, center);
    double toCenter[3];
    vtkMath::Subtract(center, camera->GetPosition(), toCenter);
    const double depth = vtkMath::Dot(toCenter, camera->GetDirectionOfProjection());
    const double expected =
      2.0 * std::tan(vtkMath::RadiansFromDegrees(camera->GetViewAngle()) / 2.0) * depth / 300.0;
    EXPECT_NEAR(pixel->GetTuple1(c), expected, 1e-12 * expected) << c;
  }

  // Contain: never larger than the square that holds the cluster (Cover without its margin).
  pipeline.Projectors->SetPatternFitToContain();
  const std::vector<double> contain = Extents(pipeline.Run());
  ASSERT_EQ(contain.size(), cover.size());
  int smaller = 0;
  for (std::size_t c = 0; c < cover.size(); ++c)
  {
    EXPECT_LE(contain[c], cover[c] / 1.25 * (1.0 + 1e-12)) << c;
    smaller += contain[c] < 0.75 * cover[c] / 1.25 ? 1 : 0;
  }
  EXPECT_GT(smaller, 0) << "no cluster of a real mesh is elongated";

  // The floor: Contain and Cover at least 40 pixels across (20 each side of the centre).
  pipeline.Projectors->SetMinimumPatternSize(40.0);
  for (int fit : { vtkHighlightProjectorFilter::Contain, vtkHighlightProjectorFilter::Cover })
  {
    pipeline.Projectors->SetPatternFit(fit);
    const std::vector<double> floored = Extents(pipeline.Run());
    for (std::size_t c = 0; c < floored.size(); ++c)
    {
      const double least = 20.0 * pixel->GetTuple1(static_cast<vtkIdType>(c));
      EXPECT_GE(floored[c], least * (1.0 - 1e-12)) << c;
      EXPECT_EQ(floored[c],
        std::max(fit == vtkHighlightProjectorFilter::Cover ? cover[c] : contain[c], least))
        << c;
    }
  }
  pipeline.Projectors->SetMinimumPatternSize(0.0);

  // ScreenSize: 24 pixels across at each centre, times the pattern scale.
  pipeline.Projectors->SetPatternFitToScreenSize();
  pipeline.Projectors->SetPatternSize(24.0);
  pipeline.Projectors->SetPatternScale(1.5);
  const std::vector<double> screen = Extents(pipeline.Run());
  for (std::size_t c = 0; c < screen.size(); ++c)
  {
    const double expected = 12.0 * 1.5 * pixel->GetTuple1(static_cast<vtkIdType>(c));
    EXPECT_NEAR(screen[c], expected, 1e-12 * expected) << c;
  }
  // WorldSize: 0.1 across.
  pipeline.Projectors->SetPatternFitToWorldSize();
  pipeline.Projectors->SetPatternSize(0.1);
  pipeline.Projectors->SetPatternScale(1.0);
  for (double extent : Extents(pipeline.Run()))
  {
    EXPECT_NEAR(extent, 0.05, 1e-15);
  }
  // No window: no pixel size, and ScreenSize falls back to Contain.
  window->RemoveRenderer(pipeline.View.Renderer);
  pipeline.Projectors->SetPatternFitToScreenSize();
  pipeline.Clusters->Modified();
  EXPECT_EQ(Extents(pipeline.Run()), contain);
  EXPECT_EQ(
    pipeline.Clusters->GetOutput()->GetFieldData()->GetArray("HighlightPixelSize"), nullptr);
  EXPECT_EQ(pipeline.Errors->Count, 0) << pipeline.Errors->LastMessage;
}

// Drawn whole (ClipPatternToHighlight off), a pattern reaches the surface around its
// highlight inside its frustum: every point that the mesh's cells connect to the cluster
// without leaving the frustum (found here with VTK's own point-cell links) names a shown
// projector; clipped, only the clusters and their rings do.
TEST(ProjectorFilter, UnclippedPatternsReachTheSurfaceAroundTheirHighlight)
{
  vtkSmartPointer<vtkPolyData> mesh = toontest::LoadRealMesh("elephant");
  ASSERT_TRUE(mesh);
  for (int fit : { vtkHighlightProjectorFilter::Cover, vtkHighlightProjectorFilter::Contain })
  {
    Pipeline pipeline(mesh, 30.0, 10.0);
    pipeline.Projectors->SetPatternFit(fit);
    std::array<vtkIdType, 2> labelled{};
    for (bool clip : { true, false })
    {
      pipeline.Projectors->SetClipPatternToHighlight(clip);
      vtkPolyData* out = pipeline.Run();
      vtkFieldData* fd = out->GetFieldData();
      vtkDataArray* flag = fd->GetArray("HighlightPatternClip");
      ASSERT_NE(flag, nullptr);
      EXPECT_EQ(flag->GetTuple1(0), clip ? 1.0 : 0.0);
      vtkDataArray* ids = out->GetPointData()->GetArray("HighlightProjectorId");
      vtkDataArray* clusters = out->GetPointData()->GetArray("HighlightClusterId");
      vtkDataArray* matrices = fd->GetArray("HighlightProjectorMatrix");
      vtkDataArray* opacity = fd->GetArray("HighlightPatternOpacity");
      for (vtkIdType p = 0; p < out->GetNumberOfPoints(); ++p)
      {
        labelled[clip ? 0 : 1] += ids->GetTuple1(p) >= 0.0 ? 1 : 0;
      }
      if (clip)
      {
        continue;
      }
      vtkNew<vtkPolyData> links;
      links->ShallowCopy(out);
      links->BuildLinks();
      vtkIdType reached = 0;
      for (vtkIdType c = 0; c < pipeline.Clusters->GetNumberOfClusters(); ++c)
      {
        if (!(opacity->GetTuple1(c) > 0.0))
        {
          continue;
        }
        double m[16];
        matrices->GetTuple(c, m);
        std::vector<vtkIdType> front;
        std::vector<char> seen(static_cast<std::size_t>(out->GetNumberOfPoints()), 0);
        for (vtkIdType p = 0; p < out->GetNumberOfPoints(); ++p)
        {
          if (clusters->GetTuple1(p) == static_cast<double>(c))
          {
            front.push_back(p);
            seen[static_cast<std::size_t>(p)] = 1;
          }
        }
        vtkNew<vtkIdList> cells;
        while (!front.empty())
        {
          const vtkIdType p = front.back();
          front.pop_back();
          links->GetPointCells(p, cells);
          for (vtkIdType j = 0; j < cells->GetNumberOfIds(); ++j)
          {
            vtkIdType count = 0;
            const vtkIdType* cellPoints = nullptr;
            links->GetCellPoints(cells->GetId(j), count, cellPoints);
            for (vtkIdType i = 0; i < count; ++i)
            {
              const vtkIdType q = cellPoints[i];
              if (!seen[static_cast<std::size_t>(q)] && InFrustum(m, out->GetPoint(q)))
              {
                seen[static_cast<std::size_t>(q)] = 1;
                front.push_back(q);
                ++reached;
                EXPECT_GE(ids->GetTuple1(q), 0.0) << "fit " << fit << " cluster " << c;
              }
            }
          }
        }
      }
      EXPECT_GT(reached, 0) << "fit " << fit;
    }
    // Clipped: only the clusters and their rings; whole: the surface around them too.
    EXPECT_LT(labelled[0], labelled[1]) << "fit " << fit;
    EXPECT_EQ(pipeline.Errors->Count, 0) << pipeline.Errors->LastMessage;
  }
}

TEST(ProjectorFilter, PatternSelectionIsObeyedExactly)
{
  vtkSmartPointer<vtkPolyData> mesh = toontest::LoadRealMesh("cow");
  ASSERT_TRUE(mesh);
  Pipeline pipeline(mesh, 30.0, 10.0);
  pipeline.Projectors->SetPatternSpacing(0.0);
  pipeline.Projectors->SetMinimumPatternSupport(0.0); // every cluster eligible
  vtkPolyData* all = pipeline.Run();
  const vtkIdType k = pipeline.Clusters->GetNumberOfClusters();
  ASSERT_GT(k, 4);
  vtkDataArray* counts = all->GetFieldData()->GetArray("HighlightVertexCount");
  struct Case
  {
    int Minimum;
    int Maximum;
  };
  for (const Case& c : { Case{ 1, 3 }, Case{ 5, -1 }, Case{ 5, 2 }, Case{ 1, 0 } })
  {
    pipeline.Projectors->SetMinimumClusterSize(c.Minimum);
    pipeline.Projectors->SetMaximumPatterns(c.Maximum);
    vtkPolyData* out = pipeline.Run();
    vtkDataArray* opacity = out->GetFieldData()->GetArray("HighlightPatternOpacity");
    vtkDataArray* ids = out->GetPointData()->GetArray("HighlightProjectorId");
    vtkDataArray* clusters = out->GetPointData()->GetArray("HighlightClusterId");
    vtkIdType eligible = 0;
    vtkIdType shown = 0;
    for (vtkIdType j = 0; j < k; ++j)
    {
      const bool big = counts->GetTuple1(j) >= c.Minimum;
      eligible += big ? 1 : 0;
      if (opacity->GetTuple1(j) > 0.0)
      {
        ++shown;
        EXPECT_TRUE(big) << "cluster " << j << " has " << counts->GetTuple1(j) << " vertices";
      }
    }
    const vtkIdType expected = c.Maximum < 0 ? eligible : std::min<vtkIdType>(eligible, c.Maximum);
    EXPECT_EQ(shown, expected) << c.Minimum << " " << c.Maximum;
    // A hidden cluster's points draw no pattern (the first frame: nothing fades out).
    for (vtkIdType p = 0; p < out->GetNumberOfPoints(); ++p)
    {
      const auto cluster = static_cast<vtkIdType>(clusters->GetTuple1(p));
      if (cluster >= 0 && !(opacity->GetTuple1(cluster) > 0.0))
      {
        const auto id = static_cast<vtkIdType>(ids->GetTuple1(p));
        EXPECT_TRUE(id < 0 || opacity->GetTuple1(id) > 0.0) << "point " << p;
      }
    }
    pipeline.Projectors->SetTemporalCoherence(false); // every case from the first frame
  }
  EXPECT_EQ(pipeline.Errors->Count, 0) << pipeline.Errors->LastMessage;
}

// The artist's controls on the filter: global, per light and per track, composed in that
// order, against the untransformed projectors (the core test checks the construction).
TEST(ProjectorFilter, PatternTransformsApplyGloballyPerLightAndPerTrack)
{
  vtkSmartPointer<vtkPolyData> sphere = toonscene::MakeSphere(4);
  Pipeline pipeline(sphere);
  pipeline.Projectors->SetTemporalCoherence(false);
  const auto frame = [&]()
  {
    vtkFieldData* fd = pipeline.Run()->GetFieldData();
    std::array<double, 13> f{};
    fd->GetArray("HighlightProjectorPosition")->GetTuple(0, f.data());
    fd->GetArray("HighlightProjectorUp")->GetTuple(0, f.data() + 3);
    fd->GetArray("HighlightProjectorRight")->GetTuple(0, f.data() + 6);
    fd->GetArray("HighlightProjectorLook")->GetTuple(0, f.data() + 9);
    f[12] = fd->GetArray("HighlightProjectorExtent")->GetTuple1(0);
    return f;
  };
  const std::array<double, 13> plain = frame();
  ASSERT_EQ(pipeline.Clusters->GetNumberOfClusters(), 1);
  const double e = plain[12];
  const auto expectNear = [](const double* a, const double* b, double scale, const char* what)
  {
    for (int k = 0; k < 3; ++k)
    {
      EXPECT_NEAR(a[k], scale * b[k], 1e-9) << what;
    }
  };
  // Global: a quarter turn, twice as wide.
  pipeline.Projectors->SetPatternRotation(90.0);
  pipeline.Projectors->SetPatternAxisScale(2.0, 1.0);
  std::array<double, 13> f = frame();
  expectNear(f.data() + 3, plain.data() + 6, -1.0, "up = -old right");
  expectNear(f.data() + 6, plain.data() + 3, 1.0, "right = old up");
  expectNear(f.data() + 9, plain.data() + 9, 1.0, "the look is kept");
  EXPECT_NEAR(f[12], 2.0 * e, 1e-9);
  // The key light's (light 0) turns it back; the track's moves it by one extent along the
  // old up axis (the right axis after the global and the light's turns: +90 - 90).
  pipeline.Projectors->SetLightPatternTransform(0, 0.0, 0.0, -90.0, 0.5, 1.0, 0.0);
  pipeline.Projectors->SetTrackPatternTransform(0, 1.0, 0.0, 0.0, 1.0, 1.0, 0.0);
  f = frame();
  expectNear(f.data() + 3, plain.data() + 3, 1.0, "up back");
  EXPECT_NEAR(f[12], e, 1e-9);
  for (int k = 0; k < 3; ++k)
  {
    EXPECT_NEAR(f[k], plain[k] + e * plain[6 + k], 1e-9) << "moved along right";
  }
  // Another light's or track's transform leaves this one alone; removing them all leaves
  // the global one.
  pipeline.Projectors->RemoveTrackPatternTransform(0);
  pipeline.Projectors->SetTrackPatternTransform(7, 5.0, 5.0, 45.0, 3.0, 3.0, 0.5);
  pipeline.Projectors->SetLightPatternTransform(3, 5.0, 5.0, 45.0, 3.0, 3.0, 0.5);
  f = frame();
  expectNear(f.data(), plain.data(), 1.0, "back in place");
  pipeline.Projectors->RemoveAllPatternTransforms();
  f = frame();
  expectNear(f.data() + 3, plain.data() + 6, -1.0, "the global quarter turn");
  EXPECT_EQ(pipeline.Errors->Count, 0) << pipeline.Errors->LastMessage;
}

// MergeDistance on a real mesh's many highlights: one pattern per group of clusters chained
// closer than the distance (the groups found here by a breadth-first search over the
// centres), on the group's largest cluster, whose projector id covers the whole group.
TEST(ProjectorFilter, MergeDistanceGivesOnePatternPerGroup)
{
  vtkSmartPointer<vtkPolyData> mesh = toontest::LoadRealMesh("cow");
  ASSERT_TRUE(mesh);
  Pipeline pipeline(mesh, 30.0, 10.0);
  pipeline.Projectors->SetPatternSpacing(0.0);
  pipeline.Projectors->SetMinimumPatternSupport(0.0); // every cluster eligible
  vtkPolyData* out = pipeline.Run();
  const vtkIdType k = pipeline.Clusters->GetNumberOfClusters();
  ASSERT_GT(k, 4);
  vtkDataArray* centers = out->GetFieldData()->GetArray("HighlightCenter");
  vtkDataArray* counts = out->GetFieldData()->GetArray("HighlightVertexCount");
  double bounds[6];
  mesh->GetBounds(bounds);
  const double diagonal = std::sqrt((bounds[1] - bounds[0]) * (bounds[1] - bounds[0]) +
    (bounds[3] - bounds[2]) * (bounds[3] - bounds[2]) +
    (bounds[5] - bounds[4]) * (bounds[5] - bounds[4]));
  for (double fraction : { 0.0, 0.05, 0.15, 10.0 })
  {
    const double distance = fraction * diagonal;
    // The groups: connected components of "centres closer than the distance".
    std::vector<int> group(static_cast<std::size_t>(k), -1);
    int groups = 0;
    for (vtkIdType seed = 0; seed < k; ++seed)
    {
      if (group[static_cast<std::size_t>(seed)] >= 0)
      {
        continue;
      }
      std::vector<vtkIdType> front = { seed };
      group[static_cast<std::size_t>(seed)] = groups;
      while (!front.empty())
      {
        const vtkIdType a = front.back();
        front.pop_back();
        for (vtkIdType b = 0; b < k; ++b)
        {
          double pa[3], pb[3];
          centers->GetTuple(a, pa);
          centers->GetTuple(b, pb);
          if (group[static_cast<std::size_t>(b)] < 0 &&
            std::sqrt(vtkMath::Distance2BetweenPoints(pa, pb)) < distance)
          {
            group[static_cast<std::size_t>(b)] = groups;
            front.push_back(b);
          }
        }
      }
      ++groups;
    }
    if (fraction == 0.0 || fraction == 10.0)
    {
      EXPECT_EQ(groups, fraction == 0.0 ? k : 1); // off, and everything in one group
    }
    else
    {
      EXPECT_LT(groups, k) << "the case merges some clusters";
    }
    pipeline.Projectors->SetMergeDistance(distance);
    out = pipeline.Run();
    vtkDataArray* opacity = out->GetFieldData()->GetArray("HighlightPatternOpacity");
    vtkDataArray* ids = out->GetPointData()->GetArray("HighlightProjectorId");
    vtkDataArray* clusterIds = out->GetPointData()->GetArray("HighlightClusterId");
    std::vector<vtkIdType> shownIn(static_cast<std::size_t>(groups), -1);
    int shown = 0;
    for (vtkIdType c = 0; c < k; ++c)
    {
      if (opacity->GetTuple1(c) > 0.0)
      {
        ++shown;
        shownIn[static_cast<std::size_t>(group[static_cast<std::size_t>(c)])] = c;
      }
    }
    EXPECT_EQ(shown, groups) << "distance " << distance;
    for (vtkIdType c = 0; c < k; ++c)
    {
      const vtkIdType r = shownIn[static_cast<std::size_t>(group[static_cast<std::size_t>(c)])];
      ASSERT_GE(r, 0);
      EXPECT_GE(counts->GetTuple1(r), counts->GetTuple1(c)) << "the largest keeps the pattern";
    }
    for (vtkIdType p = 0; p < out->GetNumberOfPoints(); ++p)
    {
      const auto c = static_cast<vtkIdType>(clusterIds->GetTuple1(p));
      if (c >= 0)
      {
        EXPECT_EQ(static_cast<vtkIdType>(ids->GetTuple1(p)),
          shownIn[static_cast<std::size_t>(group[static_cast<std::size_t>(c)])])
          << "point " << p << " at distance " << distance;
      }
    }
    pipeline.Projectors->SetTemporalCoherence(false); // every case from the first frame
  }
  EXPECT_EQ(pipeline.Errors->Count, 0) << pipeline.Errors->LastMessage;
}

// vtkToonArrayChanges, the mappers' partial uploads: after every execution along an orbit
// (and a jump of the light), every entry of ToonLabel and HighlightProjectorId that differs
// from the previous execution's is among the recorded indices. The oracle: the arrays'
// previous contents, compared entry by entry. Exhaustive rewrites every label: no record.
// With one light, and with VTK's light kit (ParaView's default: five lights, one of them
// switched off and on again along the orbit), whose lights merge into the same arrays.
TEST(ProjectorFilter, RecordedChangesCoverEveryChangedEntry)
{
  for (const bool kit : { false, true })
  {
    // The kit's five lights light most of the small elephant: a larger mesh under them.
    vtkSmartPointer<vtkPolyData> mesh = toontest::LoadRealMesh(kit ? "bunny00" : "elephant");
    ASSERT_TRUE(mesh);
    for (const int mode : { vtkHighlightClusterFilter::Exhaustive,
           vtkHighlightClusterFilter::Randomized, vtkHighlightClusterFilter::Exact })
    {
      Pipeline pipeline(mesh, 20.0, 10.0);
      pipeline.Clusters->SetSearchMode(mode);
      vtkNew<vtkLightKit> lightKit;
      if (kit)
      {
        pipeline.View.Renderer->RemoveAllLights();
        lightKit->AddLightsToRenderer(pipeline.View.Renderer);
        ASSERT_EQ(pipeline.View.Renderer->GetLights()->GetNumberOfItems(), 5);
      }
      struct Held
      {
        const char* Name;
        vtkDataArray* Array = nullptr;
        vtkMTimeType Time = 0;
        std::vector<double> Values;
      };
      Held held[] = { { "ToonLabel" }, { "HighlightProjectorId" } };
      vtkIdType covered = 0;
      for (int step = 0; step < 12; ++step)
      {
        pipeline.Camera->Azimuth(7.0);
        auto* light =
          vtkLight::SafeDownCast(pipeline.View.Renderer->GetLights()->GetItemAsObject(0));
        ASSERT_NE(light, nullptr);
        if (step == 6)
        {
          light->SetPosition(1.0, -1.0, 2.0);
        }
        if (kit && (step == 3 || step == 8))
        {
          auto* fill =
            vtkLight::SafeDownCast(pipeline.View.Renderer->GetLights()->GetItemAsObject(1));
          ASSERT_NE(fill, nullptr);
          fill->SetSwitch(step == 8);
        }
        vtkPolyData* output = pipeline.Run();
        for (Held& entry : held)
        {
          vtkDataArray* array = output->GetPointData()->GetArray(entry.Name);
          ASSERT_NE(array, nullptr) << entry.Name;
          if (array == entry.Array)
          {
            vtkIdTypeArray* recorded = vtkToonArrayChanges::Since(array, entry.Time);
            const bool everything = mode == vtkHighlightClusterFilter::Exhaustive &&
              std::strcmp(entry.Name, "ToonLabel") == 0;
            EXPECT_EQ(recorded == nullptr, everything)
              << entry.Name << " mode " << mode << " kit " << kit;
            if (recorded)
            {
              std::vector<char> listed(static_cast<std::size_t>(array->GetNumberOfTuples()), 0);
              for (vtkIdType j = 0; j < recorded->GetNumberOfValues(); ++j)
              {
                const vtkIdType index = recorded->GetValue(j);
                ASSERT_GE(index, 0);
                ASSERT_LT(index, array->GetNumberOfTuples());
                listed[static_cast<std::size_t>(index)] = 1;
              }
              for (vtkIdType i = 0; i < array->GetNumberOfTuples(); ++i)
              {
                if (array->GetTuple1(i) != entry.Values[static_cast<std::size_t>(i)])
                {
                  ASSERT_TRUE(listed[static_cast<std::size_t>(i)])
                    << entry.Name << " entry " << i << " changed, not recorded; mode " << mode
                    << " kit " << kit << " step " << step;
                  ++covered;
                }
              }
              // A record that lists the whole mesh would pass the above and save nothing.
              // (The kit's five lights' highlights and patterns cover much of the bunny:
              // there, less than all of it.)
              const auto distinct = std::count(listed.begin(), listed.end(), 1);
              EXPECT_LT(distinct, array->GetNumberOfTuples() / (kit ? 1 : 2))
                << entry.Name << " mode " << mode << " kit " << kit << " listed "
                << recorded->GetNumberOfValues();
            }
          }
          entry.Array = array;
          entry.Time = array->GetMTime();
          entry.Values.resize(static_cast<std::size_t>(array->GetNumberOfTuples()));
          for (vtkIdType i = 0; i < array->GetNumberOfTuples(); ++i)
          {
            entry.Values[static_cast<std::size_t>(i)] = array->GetTuple1(i);
          }
        }
      }
      EXPECT_GT(covered, 0) << "nothing changed along the orbit, mode " << mode;
      if (kit)
      {
        vtkDataArray* lights = pipeline.Run()->GetFieldData()->GetArray("HighlightLightIndex");
        ASSERT_NE(lights, nullptr);
        EXPECT_GT(lights->GetRange()[1], 0.0) << "only the first light had highlights";
      }
      // Someone else's modification invalidates the record.
      vtkDataArray* ids = pipeline.Run()->GetPointData()->GetArray("HighlightProjectorId");
      const vtkMTimeType before = held[1].Time;
      ids->Modified();
      EXPECT_EQ(vtkToonArrayChanges::Since(ids, before), nullptr);
      EXPECT_EQ(pipeline.Errors->Count, 0);
    }
  }
}
