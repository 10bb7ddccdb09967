// SPDX-License-Identifier: BSD-3-Clause
// vtkToonCompositePolyDataMapper against its oracle: the same blocks drawn by one
// vtkToonPolyDataMapper each must give the same picture. Two spheres of the same size in one
// vtkMultiBlockDataSet: one helper draws both, so the second block's projectors are found
// only through the per-block offset into the shared projector texture.
#include "FilterTestUtilities.h"
#include "ToonScene.h"
#include "vtkHighlightClusterFilter.h"
#include "vtkHighlightProjectorFilter.h"
#include "vtkToonCompositePolyDataMapper.h"
#include "vtkToonPolyDataMapper.h"
#include "vtkToonShading.h"

#include "vtkActor.h"
#include "vtkAppendPolyData.h"
#include "vtkCamera.h"
#include "vtkCompositeDataDisplayAttributes.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkLight.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkTransform.h"
#include "vtkTransformPolyDataFilter.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>

namespace
{
constexpr int Size = 360;

struct TwoSpheres
{
  vtkSmartPointer<vtkPolyData> Left = toonscene::MakeSphere(4);
  vtkSmartPointer<vtkPolyData> Right;
  vtkSmartPointer<vtkCamera> Camera;
  vtkSmartPointer<vtkLight> Light;

  TwoSpheres()
  {
    vtkNew<vtkTransform> shift;
    shift->Translate(2.6, 0.4, 0.0);
    vtkNew<vtkTransformPolyDataFilter> move;
    move->SetTransform(shift);
    move->SetInputData(this->Left);
    move->Update();
    this->Right = move->GetOutput();
    vtkNew<vtkAppendPolyData> both;
    both->AddInputData(this->Left);
    both->AddInputData(this->Right);
    both->Update();
    this->Camera = toonscene::MakeCamera(both->GetOutput(), 20.0, 10.0, 1.0);
    this->Light = toonscene::MakeKeyLight();
  }

  /// The filter reads the renderer's lights (see Render) and the actor's material.
  void Configure(vtkHighlightClusterFilter* clusters, vtkActor* actor, vtkRenderer* renderer) const
  {
    clusters->SetRenderer(renderer);
    clusters->SetProp3D(actor);
    clusters->SetSpecularThreshold(0.9);
    vtkProperty* property = actor->GetProperty();
    property->SetAmbientColor(0.95, 0.45, 0.2); // the specular colour stays white
    property->SetDiffuseColor(0.95, 0.45, 0.2);
    property->SetAmbient(0.1);
    property->SetDiffuse(0.7);
    property->SetSpecular(0.5);
    property->SetSpecularPower(30.0);
  }

  static void Configure(vtkToonShading* shading) { shading->SetPattern("star"); }
};

vtkSmartPointer<vtkRenderWindow> OffscreenWindow(vtkRenderer* renderer)
{
  auto window = vtkSmartPointer<vtkRenderWindow>::New();
  window->SetSize(Size, Size);
  window->SetMultiSamples(0);
  window->SetOffScreenRendering(1);
  window->AddRenderer(renderer);
  renderer->SetBackground(0.16, 0.18, 0.25);
  return window;
}

/// A window of its own for `renderer`, which gets the scene's camera and light.
vtkSmartPointer<vtkRenderWindow> SceneWindow(vtkRenderer* renderer, const TwoSpheres& scene)
{
  vtkSmartPointer<vtkRenderWindow> window = OffscreenWindow(renderer);
  renderer->SetActiveCamera(scene.Camera);
  renderer->AddLight(scene.Light);
  renderer->ResetCameraClippingRange();
  return window;
}

/// The two spheres as two blocks through both filters into a toon composite mapper (no
/// pattern: the test chooses), its actor in a renderer of its own.
struct TwoBlockPipeline
{
  vtkNew<vtkMultiBlockDataSet> Blocks;
  vtkNew<vtkActor> Actor;
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkHighlightClusterFilter> Clusters;
  vtkNew<vtkHighlightProjectorFilter> Projectors;
  vtkNew<vtkToonCompositePolyDataMapper> Composite;

  explicit TwoBlockPipeline(const TwoSpheres& scene)
  {
    this->Blocks->SetNumberOfBlocks(2);
    this->Blocks->SetBlock(0, scene.Left);
    this->Blocks->SetBlock(1, scene.Right);
    this->Clusters->SetInputData(this->Blocks);
    scene.Configure(this->Clusters, this->Actor, this->Renderer);
    this->Projectors->SetInputConnection(this->Clusters->GetOutputPort());
    this->Composite->SetInputConnection(this->Projectors->GetOutputPort());
    this->Actor->SetMapper(this->Composite);
    this->Renderer->AddActor(this->Actor);
  }
};

vtkSmartPointer<vtkImageData> Render(vtkRenderer* renderer, const TwoSpheres& scene)
{
  vtkSmartPointer<vtkRenderWindow> window = SceneWindow(renderer, scene);
  window->Render();
  vtkSmartPointer<vtkImageData> image = toontest::WindowPixels(window);
  renderer->ReleaseGraphicsResources(window);
  return image;
}

/// Near-white pattern pixels in columns [x0, x1).
int PatternPixels(vtkImageData* image, int x0, int x1)
{
  int count = 0;
  for (int y = 0; y < Size; ++y)
  {
    for (int x = x0; x < x1; ++x)
    {
      const auto* p = static_cast<unsigned char*>(image->GetScalarPointer(x, y, 0));
      count += (p[0] > 230 && p[1] > 230 && p[2] > 230) ? 1 : 0;
    }
  }
  return count;
}
}

TEST(ToonComposite, MultiBlockMatchesOneMapperPerBlock)
{
  const TwoSpheres scene;

  // Composite: the filters run block by block, one actor, one composite mapper.
  TwoBlockPipeline pipeline(scene);
  vtkHighlightProjectorFilter* projectors = pipeline.Projectors;
  vtkToonCompositePolyDataMapper* composite = pipeline.Composite;
  scene.Configure(composite->GetShading());
  vtkSmartPointer<vtkImageData> image = Render(pipeline.Renderer, scene);

  // Each block has its own clusters and projectors, numbered from 0.
  auto* output = vtkMultiBlockDataSet::SafeDownCast(projectors->GetOutputDataObject(0));
  ASSERT_NE(output, nullptr);
  ASSERT_EQ(output->GetNumberOfBlocks(), 2U);
  for (unsigned int b = 0; b < 2; ++b)
  {
    auto* block = vtkPolyData::SafeDownCast(output->GetBlock(b));
    ASSERT_NE(block, nullptr);
    vtkDataArray* matrices = block->GetFieldData()->GetArray("HighlightProjectorMatrix");
    ASSERT_NE(matrices, nullptr) << "block " << b;
    EXPECT_GE(matrices->GetNumberOfTuples(), 1) << "block " << b;
  }
  // The blocks' outputs do not share arrays (the filters reuse arrays only for one mesh).
  EXPECT_NE(vtkPolyData::SafeDownCast(output->GetBlock(0))->GetPointData()->GetArray("ToonLabel"),
    vtkPolyData::SafeDownCast(output->GetBlock(1))->GetPointData()->GetArray("ToonLabel"));

  // The oracle: one pipeline and one vtkToonPolyDataMapper per sphere.
  vtkNew<vtkRenderer> referenceRenderer;
  vtkNew<vtkToonShading> shared;
  scene.Configure(shared);
  std::vector<vtkSmartPointer<vtkHighlightClusterFilter>> keep;
  for (vtkPolyData* sphere : { scene.Left.Get(), scene.Right.Get() })
  {
    vtkNew<vtkActor> actor;
    auto one = vtkSmartPointer<vtkHighlightClusterFilter>::New();
    one->SetInputData(sphere);
    scene.Configure(one, actor, referenceRenderer);
    vtkNew<vtkHighlightProjectorFilter> oneProjectors;
    oneProjectors->SetInputConnection(one->GetOutputPort());
    vtkNew<vtkToonPolyDataMapper> mapper;
    mapper->SetShading(shared);
    mapper->SetInputConnection(oneProjectors->GetOutputPort());
    actor->SetMapper(mapper);
    referenceRenderer->AddActor(actor);
    keep.push_back(one);
  }
  vtkSmartPointer<vtkImageData> reference = Render(referenceRenderer, scene);

  const int differing = toontest::DifferingPixels(image, reference, 24);
  EXPECT_LE(differing, Size * Size / 500) << "composite and per-block pictures differ";

  // Both spheres show their pattern (the left one is in the left half of the picture).
  const int left = PatternPixels(image, 0, Size / 2);
  const int right = PatternPixels(image, Size / 2, Size);
  EXPECT_GT(left, 20);
  EXPECT_GT(right, 20);
  EXPECT_GT(PatternPixels(reference, Size / 2, Size), 20);
  // The blocks' triangles without the pattern and the pattern's own pass: two programs.
  EXPECT_EQ(composite->GetShading()->GetShaderBuildCount(), 2);
}

namespace
{
/// A window that draws `input` with a toon composite mapper made for the one picture.
vtkSmartPointer<vtkImageData> FreshCompositePicture(
  vtkRenderWindow* window, vtkRenderer* renderer, vtkAlgorithm* input, vtkActor* like)
{
  vtkNew<vtkToonCompositePolyDataMapper> mapper;
  mapper->SetShading(vtkToonCompositePolyDataMapper::SafeDownCast(like->GetMapper())->GetShading());
  mapper->SetInputConnection(input->GetOutputPort());
  vtkNew<vtkActor> actor;
  actor->SetProperty(like->GetProperty());
  actor->SetMapper(mapper);
  renderer->AddActor(actor);
  window->Render();
  vtkSmartPointer<vtkImageData> image = toontest::WindowPixels(window, false);
  window->MakeCurrent(); // its buffers go with its own context
  renderer->RemoveActor(actor);
  return image;
}

}

TEST(ToonComposite, CameraMovesSendOnlyTheChangedToonAttributes)
{
  // ParaView's path: VTK's composite helper rebuilt every buffer of every block whenever a
  // block changed, i.e. after each camera move. Now a camera move sends only the toon
  // attributes' changed ranges and the projectors, VTK's buffers stay, and the picture after
  // every frame is a composite mapper's built fresh on the same filter output.
  for (const char* pattern : { "", "star" })
  {
    const TwoSpheres scene;
    TwoBlockPipeline pipeline(scene);
    pipeline.Clusters->SetSearchMode(vtkHighlightClusterFilter::Exact);
    vtkActor* actor = pipeline.Actor;
    vtkRenderer* renderer = pipeline.Renderer;
    vtkHighlightProjectorFilter* projectors = pipeline.Projectors;
    vtkToonCompositePolyDataMapper* composite = pipeline.Composite;
    composite->GetShading()->SetPattern(pattern);
    vtkSmartPointer<vtkRenderWindow> window = SceneWindow(renderer, scene);
    vtkNew<vtkRenderer> freshRenderer;
    vtkSmartPointer<vtkRenderWindow> freshWindow = OffscreenWindow(freshRenderer);
    freshRenderer->SetActiveCamera(scene.Camera);
    freshRenderer->AddLight(scene.Light);

    window->Render();
    const int builds = composite->GetBufferBuildCount();
    EXPECT_GE(builds, 1);
    const vtkIdType points = scene.Left->GetNumberOfPoints() + scene.Right->GetNumberOfPoints();
    for (int step = 1; step <= 8; ++step)
    {
      scene.Camera->Azimuth(6.0);
      if (step == 4)
      {
        scene.Light->SetPosition(1.0, -1.0, 2.0); // the old highlights stay in view
      }
      const vtkTypeInt64 before = composite->GetUploadedBytes();
      window->Render();
      const vtkTypeInt64 sent = composite->GetUploadedBytes() - before;
      EXPECT_EQ(composite->GetBufferBuildCount(), builds) << pattern << " " << step;
      EXPECT_GT(sent, 0) << pattern << " " << step;
      EXPECT_LT(sent, 4 * points) << pattern << " " << step;
      EXPECT_EQ(toontest::DifferingPixels(toontest::WindowPixels(window, false),
                  FreshCompositePicture(freshWindow, freshRenderer, projectors, actor), 0),
        0)
        << pattern << " " << step;
    }
    // New coordinates in one block: VTK's buffers follow.
    vtkPoints* coordinates = scene.Right->GetPoints();
    for (vtkIdType p = 0; p < coordinates->GetNumberOfPoints(); ++p)
    {
      double x[3];
      coordinates->GetPoint(p, x);
      coordinates->SetPoint(p, x[0], 1.2 * x[1], x[2]);
    }
    coordinates->Modified();
    window->Render();
    EXPECT_EQ(composite->GetBufferBuildCount(), builds + 1) << pattern;
    // The bounds follow (computed only when points, cells or block visibility change).
    double left[6];
    double right[6];
    scene.Left->GetBounds(left);
    scene.Right->GetBounds(right);
    const double* bounds = composite->GetBounds();
    for (std::size_t k = 0; k < 3; ++k)
    {
      EXPECT_DOUBLE_EQ(bounds[2 * k], std::min(left[2 * k], right[2 * k])) << pattern << " " << k;
      EXPECT_DOUBLE_EQ(bounds[2 * k + 1], std::max(left[2 * k + 1], right[2 * k + 1]))
        << pattern << " " << k;
    }
    EXPECT_EQ(toontest::DifferingPixels(toontest::WindowPixels(window, false),
                FreshCompositePicture(freshWindow, freshRenderer, projectors, actor), 0),
      0)
      << pattern << " moved";
    window->MakeCurrent();
    renderer->ReleaseGraphicsResources(window);
  }
}

TEST(ToonComposite, TheProgramFollowsWhichLightsArePositional)
{
  // As for vtkToonPolyDataMapper: each program is compiled for the lights (their number and
  // which are positional); another light becoming the positional one rebuilds it although
  // VTK would keep its own. The oracle: a composite mapper built fresh on the same output.
  const TwoSpheres scene;
  TwoBlockPipeline pipeline(scene);
  vtkToonCompositePolyDataMapper* composite = pipeline.Composite;
  TwoSpheres::Configure(composite->GetShading());
  vtkRenderer* renderer = pipeline.Renderer;
  vtkSmartPointer<vtkRenderWindow> window = SceneWindow(renderer, scene);
  vtkNew<vtkLight> second;
  second->SetLightTypeToCameraLight();
  second->SetPosition(1.2, -0.8, 1.0);
  second->SetFocalPoint(0.0, 0.0, 0.0);
  renderer->AddLight(second);
  vtkNew<vtkRenderer> freshRenderer;
  vtkSmartPointer<vtkRenderWindow> freshWindow = OffscreenWindow(freshRenderer);
  freshRenderer->SetActiveCamera(scene.Camera);
  freshRenderer->AddLight(scene.Light);
  freshRenderer->AddLight(second);
  const bool layouts[4][2] = { { false, false }, { true, false }, { false, true },
    { false, false } };
  for (int step = 0; step < 4; ++step)
  {
    scene.Light->SetPositional(layouts[step][0]);
    second->SetPositional(layouts[step][1]);
    const int builds = composite->GetShading()->GetShaderBuildCount();
    window->Render();
    if (step == 2)
    {
      EXPECT_GT(composite->GetShading()->GetShaderBuildCount(), builds);
    }
    EXPECT_EQ(
      toontest::DifferingPixels(toontest::WindowPixels(window, false),
        FreshCompositePicture(freshWindow, freshRenderer, pipeline.Projectors, pipeline.Actor), 0),
      0)
      << step;
  }
  window->MakeCurrent();
  renderer->ReleaseGraphicsResources(window);
}

TEST(ToonComposite, APatternPassOfItsOwnDrawsTheOnePassPictureBlockByBlock)
{
  // ParaView's path with the pattern in a pass of its own (see vtkToonShading::
  // SetSeparatePatternPass): each block's footprint triangles with its own projector offset
  // and colours. The oracle: the one-pass picture, pixel for pixel, along an orbit, with a
  // block of its own colour and with one block hidden.
  const TwoSpheres scene;
  TwoBlockPipeline pipeline(scene);
  vtkToonCompositePolyDataMapper* composite = pipeline.Composite;
  TwoSpheres::Configure(composite->GetShading());
  vtkNew<vtkCompositeDataDisplayAttributes> attributes;
  composite->SetCompositeDataDisplayAttributes(attributes);
  vtkRenderer* renderer = pipeline.Renderer;
  vtkSmartPointer<vtkRenderWindow> window = SceneWindow(renderer, scene);
  vtkToonShading* shading = composite->GetShading();
  const vtkIdType triangles = scene.Left->GetNumberOfPolys() + scene.Right->GetNumberOfPolys();
  for (int step = 0; step < 7; ++step)
  {
    scene.Camera->Azimuth(7.0);
    if (step == 3)
    {
      const double green[3] = { 0.3, 0.8, 0.35 };
      composite->SetBlockColor(2, green); // the right sphere's own colour (flat index 2)
    }
    if (step == 5)
    {
      composite->SetBlockVisibility(1, false); // the left sphere's block (flat index 1)
    }
    shading->SetSeparatePatternPass(true);
    window->Render();
    vtkSmartPointer<vtkImageData> two = toontest::WindowPixels(window, false);
    const vtkIdType drawn = composite->GetPatternPassTriangles();
    EXPECT_GT(drawn, 0) << step;
    EXPECT_LT(drawn, triangles / 3) << step;
    shading->SetSeparatePatternPass(false);
    window->Render();
    EXPECT_EQ(composite->GetPatternPassTriangles(), 0) << step;
    EXPECT_EQ(toontest::DifferingPixels(two, toontest::WindowPixels(window, false), 0), 0) << step;
  }
  window->MakeCurrent();
  renderer->ReleaseGraphicsResources(window);
}

TEST(ToonComposite, StateBytesCountTheToonAttributesAndTextures)
{
  // The memory report: a toon mapper holds its two vertex attributes (a float a vertex each,
  // a copy and its buffer: 16 bytes a vertex), with a pattern also the projector texture
  // (5 RGBA float texels a projector) and the pattern's own textures; the composite mapper
  // the sum over its blocks. VTK's own buffers are not counted.
  const TwoSpheres scene;
  const vtkIdType left = scene.Left->GetNumberOfPoints();
  const vtkIdType both = left + scene.Right->GetNumberOfPoints();
  for (const char* pattern : { "", "star" })
  {
    vtkNew<vtkMultiBlockDataSet> blocks;
    blocks->SetNumberOfBlocks(2);
    blocks->SetBlock(0, scene.Left);
    blocks->SetBlock(1, scene.Right);
    for (const bool composite : { false, true })
    {
      vtkNew<vtkActor> actor;
      vtkNew<vtkRenderer> renderer;
      vtkNew<vtkHighlightClusterFilter> clusters;
      if (composite)
      {
        clusters->SetInputData(blocks);
      }
      else
      {
        clusters->SetInputData(scene.Left);
      }
      scene.Configure(clusters, actor, renderer);
      vtkNew<vtkHighlightProjectorFilter> projectors;
      projectors->SetInputConnection(clusters->GetOutputPort());
      vtkNew<vtkToonCompositePolyDataMapper> blocksMapper;
      vtkNew<vtkToonPolyDataMapper> meshMapper;
      vtkToonShading* shading = composite ? blocksMapper->GetShading() : meshMapper->GetShading();
      shading->SetPattern(pattern);
      if (composite)
      {
        blocksMapper->SetInputConnection(projectors->GetOutputPort());
        actor->SetMapper(blocksMapper);
      }
      else
      {
        meshMapper->SetInputConnection(projectors->GetOutputPort());
        actor->SetMapper(meshMapper);
      }
      EXPECT_EQ(composite ? blocksMapper->GetStateBytes() : meshMapper->GetStateBytes(), 0)
        << "nothing before the first render";
      renderer->AddActor(actor);
      vtkSmartPointer<vtkRenderWindow> window = OffscreenWindow(renderer);
      renderer->SetActiveCamera(scene.Camera);
      renderer->AddLight(scene.Light);
      renderer->ResetCameraClippingRange();
      window->Render();
      const vtkTypeInt64 bytes =
        composite ? blocksMapper->GetStateBytes() : meshMapper->GetStateBytes();
      const vtkTypeInt64 attributes = 16 * (composite ? both : left);
      const std::string label = std::string(pattern) + (composite ? ", composite" : ", one mesh");
      if (*pattern == '\0')
      {
        EXPECT_EQ(bytes, attributes) << label;
      }
      else
      {
        vtkIdType count = 0; // the projectors drawn
        for (unsigned int b = 0; b < (composite ? 2U : 1U); ++b)
        {
          vtkDataObject* out = projectors->GetOutputDataObject(0);
          auto* mesh = composite
            ? vtkPolyData::SafeDownCast(vtkMultiBlockDataSet::SafeDownCast(out)->GetBlock(b))
            : vtkPolyData::SafeDownCast(out);
          ASSERT_NE(mesh, nullptr) << label;
          count += mesh->GetFieldData()->GetArray("HighlightProjectorMatrix")->GetNumberOfTuples();
        }
        ASSERT_GT(count, 0) << label;
        constexpr vtkTypeInt64 SmallestPattern = vtkTypeInt64{ 64 } * 64; // one 8-bit channel
        constexpr vtkTypeInt64 LargestPattern = 8 << 20;
        // The pattern pass's triangles by provoking vertex: two indices a triangle, one
        // offset a vertex.
        const vtkIdType triangles =
          scene.Left->GetNumberOfPolys() + (composite ? scene.Right->GetNumberOfPolys() : 0);
        const vtkTypeInt64 pass = 8 * triangles + 4 * (composite ? both : left);
        EXPECT_GE(bytes, attributes + 80 * count + SmallestPattern + pass)
          << label << " (textures, the pattern pass)";
        EXPECT_LT(bytes, attributes + 80 * count + LargestPattern + 2 * pass) << label;
      }
      renderer->ReleaseGraphicsResources(window);
    }
  }
}
