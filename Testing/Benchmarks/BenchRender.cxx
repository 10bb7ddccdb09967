// SPDX-License-Identifier: BSD-3-Clause
// Frame time on this machine's software renderer (Mesa llvmpipe; run under Xvfb) and the
// accuracy of the rendered highlight mask.
//
//   Render/<mapper>/<mesh>   one frame (camera moving one degree a frame): VTK's own Phong
//                            vtkOpenGLPolyDataMapper against vtkToonPolyDataMapper with a
//                            star pattern, the toon frame including the filters' update
//                            (Exact search, MinRectangle up vectors) the mapper pulls
//   Mask/<mode>/<mesh>       plain highlights masked per vertex (the paper) or per fragment:
//                            intersection over union of the rendered highlight pixels with
//                            an image-space ground truth, Eq. (1) evaluated per pixel at the
//                            surface point and interpolated normal found by casting a ray
//                            through the pixel centre (vtkCellLocator), over three views
#include "BenchCommon.h"

#include "ReflectionModel.h"
#include "vtkToonPolyDataMapper.h"

#include "vtkActor.h"
#include "vtkCell.h"
#include "vtkCellLocator.h"
#include "vtkDataArray.h"
#include "vtkGenericCell.h"
#include "vtkImageData.h"
#include "vtkOpenGLPolyDataMapper.h"
#include "vtkPointData.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkUnsignedCharArray.h"
#include "vtkWindowToImageFilter.h"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

namespace
{
using bench::MeshCase;

int Size = 400; // window width and height in pixels

/// A window with one actor, the scene's camera and light, and either mapper.
struct View
{
  bench::Scene Scene;
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkRenderWindow> Window;
  vtkNew<vtkActor> Actor;
  vtkNew<vtkToonPolyDataMapper> Toon;
  vtkNew<vtkOpenGLPolyDataMapper> Phong;

  View(vtkPolyData* mesh, bool toon)
    : Scene(mesh)
  {
    this->Window->SetSize(Size, Size);
    this->Window->SetMultiSamples(0);
    this->Window->SetOffScreenRendering(1);
    this->Window->AddRenderer(this->Renderer);
    this->Renderer->SetBackground(0.0, 0.0, 0.0);
    this->Renderer->SetActiveCamera(this->Scene.Camera);
    this->Renderer->AddLight(this->Scene.Light);
    this->Scene.Clusters->SetSearchModeToExact();
    // This window's renderer and actor: the filter and the toon mapper read the same ones.
    this->Scene.Clusters->SetRenderer(this->Renderer);
    this->Scene.Clusters->SetProp3D(this->Actor);
    this->Actor->GetProperty()->DeepCopy(this->Scene.Actor->GetProperty());
    this->Actor->GetProperty()->SetDiffuseColor(0.95, 0.45, 0.2);
    vtkProperty* property = this->Actor->GetProperty();
    if (toon)
    {
      this->Toon->SetInputConnection(this->Scene.Projectors->GetOutputPort());
      this->Actor->SetMapper(this->Toon);
    }
    else
    {
      property->SetInterpolationToPhong();
      this->Phong->SetInputData(mesh);
      this->Actor->SetMapper(this->Phong);
    }
    this->Renderer->AddActor(this->Actor);
  }

  void Render()
  {
    this->Renderer->ResetCameraClippingRange();
    this->Window->Render();
    this->Window->WaitForCompletion();
  }

  /// The window's RGB pixels, bottom row first.
  std::vector<std::array<unsigned char, 3>> Pixels()
  {
    vtkNew<vtkWindowToImageFilter> grab;
    grab->SetInput(this->Window);
    grab->SetInputBufferTypeToRGB();
    grab->ReadFrontBufferOff();
    grab->Update();
    auto* scalars =
      vtkArrayDownCast<vtkUnsignedCharArray>(grab->GetOutput()->GetPointData()->GetScalars());
    std::vector<std::array<unsigned char, 3>> pixels(static_cast<std::size_t>(Size * Size));
    for (std::size_t i = 0; i < pixels.size(); ++i)
    {
      for (int k = 0; k < 3; ++k)
      {
        pixels[i][static_cast<std::size_t>(k)] =
          scalars->GetValue(static_cast<vtkIdType>(3 * i) + k);
      }
    }
    return pixels;
  }
};

void RenderFrame(benchmark::State& state, const MeshCase& mesh, const std::string& mapper)
{
  View view(bench::LoadMesh(mesh), mapper != "Phong");
  if (mapper == "Toon+star+fragment")
  {
    view.Toon->SetMaskMode(vtkToonPolyDataMapper::FragmentMask);
  }
  if (mapper != "Phong")
  {
    view.Toon->SetPattern("star");
  }
  view.Scene.SetSweepFrame(0);
  view.Render(); // shaders compiled, buffers uploaded, mesh graph built: not per frame
  const int builds = view.Toon->GetBufferBuildCount();
  const vtkTypeInt64 uploaded = view.Toon->GetUploadedBytes();
  std::int64_t frame = 0;
  for (auto _ : state)
  {
    view.Scene.SetSweepFrame(++frame);
    view.Render();
  }
  // Bytes the toon mapper sent to the GPU, all frames.
  const auto sent = static_cast<double>(view.Toon->GetUploadedBytes() - uploaded);
  state.counters["points"] = static_cast<double>(view.Scene.Mesh->GetNumberOfPoints());
  state.counters["pixels"] = static_cast<double>(Size * Size);
  if (mapper != "Phong")
  {
    // Per frame: the changed ranges of the toon attributes and the projectors; VTK's
    // buffers are rebuilt only when what VTK draws changes (never along the sweep).
    state.counters["bytes_per_frame"] =
      sent / static_cast<double>(std::max<std::int64_t>(frame, 1));
    state.counters["buffer_builds"] = view.Toon->GetBufferBuildCount() - builds;
    // What the toon mapper holds (its attributes' copies and buffers, its textures).
    state.counters["mapper_bytes"] = static_cast<double>(view.Toon->GetStateBytes());
  }
}

/// Eq. (1) >= the specular threshold at the visible surface point of every pixel.
std::vector<bool> GroundTruth(View& view)
{
  vtkHighlightClusterFilter* clusters = view.Scene.Clusters;
  clusters->Update();
  vtkPolyData* mesh = clusters->GetOutput();
  vtkDataArray* normals = mesh->GetPointData()->GetNormals();
  vtkNew<vtkCellLocator> locator;
  locator->SetDataSet(mesh);
  locator->BuildLocator();
  toon::ViewSetup setup;
  view.Scene.Camera->GetPosition(setup.EyeVector);
  std::vector<vtkHighlightClusterFilter::SceneLight> lights;
  std::string error;
  vtkHighlightClusterFilter::GetSceneLights(view.Renderer, view.Scene.Camera, lights, error);
  std::copy(lights[0].Vector, lights[0].Vector + 3, setup.LightVector);
  setup.LightPositional = lights[0].Positional;
  toon::Material material;
  vtkProperty* property = view.Actor->GetProperty();
  material.Ambient = property->GetAmbient();
  material.Diffuse = property->GetDiffuse();
  material.Specular = property->GetSpecular();
  material.SpecularPower = property->GetSpecularPower();
  material.AmbientIntensity = 1.0;
  material.LightIntensity = lights[0].Intensity;
  const double threshold = clusters->GetSpecularThreshold();
  vtkRenderer* renderer = view.Renderer;
  std::vector<bool> truth(static_cast<std::size_t>(Size * Size), false);
  vtkNew<vtkGenericCell> cell;
  std::vector<double> weights(64);
  for (int y = 0; y < Size; ++y)
  {
    for (int x = 0; x < Size; ++x)
    {
      double ends[2][3];
      for (int e = 0; e < 2; ++e)
      {
        renderer->SetDisplayPoint(x + 0.5, y + 0.5, e);
        renderer->DisplayToWorld();
        const double* w = renderer->GetWorldPoint();
        for (int k = 0; k < 3; ++k)
        {
          ends[e][k] = w[k] / w[3];
        }
      }
      double t = 0.0;
      double hit[3];
      double pcoords[3];
      int subId = 0;
      vtkIdType cellId = -1;
      if (!locator->IntersectWithLine(ends[0], ends[1], 0.0, t, hit, pcoords, subId, cellId, cell))
      {
        continue;
      }
      cell->InterpolateFunctions(pcoords, weights.data());
      double normal[3] = { 0.0, 0.0, 0.0 };
      for (vtkIdType j = 0; j < cell->GetNumberOfPoints(); ++j)
      {
        const double* n = normals->GetTuple3(cell->GetPointId(j));
        for (int k = 0; k < 3; ++k)
        {
          normal[k] += weights[static_cast<std::size_t>(j)] * n[k];
        }
      }
      const double length =
        std::sqrt(normal[0] * normal[0] + normal[1] * normal[1] + normal[2] * normal[2]);
      if (!(length > 0.0))
      {
        continue;
      }
      for (double& c : normal)
      {
        c /= length;
      }
      truth[static_cast<std::size_t>(y) * static_cast<std::size_t>(Size) +
        static_cast<std::size_t>(x)] =
        toon::EvaluateIntensity(material, setup, hit, normal) >= threshold;
    }
  }
  return truth;
}

void MaskAccuracy(benchmark::State& state, const MeshCase& mesh, int mode)
{
  View view(bench::LoadMesh(mesh), true);
  view.Toon->SetMaskMode(mode);
  std::int64_t both = 0;
  std::int64_t either = 0;
  std::int64_t rendered = 0;
  std::int64_t expected = 0;
  double worst = 1.0;
  for (double azimuth : { 0.0, 120.0, 240.0 })
  {
    view.Scene.SetAzimuth(azimuth);
    view.Render();
    const std::vector<bool> truth = GroundTruth(view);
    const auto pixels = view.Pixels();
    std::int64_t viewBoth = 0;
    std::int64_t viewEither = 0;
    for (std::size_t i = 0; i < truth.size(); ++i)
    {
      const bool highlight = pixels[i][0] > 235 && pixels[i][1] > 235 && pixels[i][2] > 235;
      viewBoth += highlight && truth[i] ? 1 : 0;
      viewEither += highlight || truth[i] ? 1 : 0;
      rendered += highlight ? 1 : 0;
      expected += truth[i] ? 1 : 0;
    }
    both += viewBoth;
    either += viewEither;
    if (viewEither > 0)
    {
      worst = std::min(worst, static_cast<double>(viewBoth) / static_cast<double>(viewEither));
    }
  }
  std::int64_t frame = 0;
  for (auto _ : state)
  {
    view.Scene.SetSweepFrame(++frame);
    view.Render();
  }
  if (mode == vtkToonPolyDataMapper::FragmentMask)
  {
    // The fragment mask is Eq. (1) per pixel: it must agree with the ray-cast truth up to
    // rasterization on the silhouette.
    bench::Claim(either > 0 && static_cast<double>(both) >= 0.95 * static_cast<double>(either),
      "fragment mask on " + bench::MeshLabel(mesh) + ": IoU >= 0.95 against the ray-cast truth");
  }
  state.counters["points"] = static_cast<double>(view.Scene.Mesh->GetNumberOfPoints());
  state.counters["iou"] =
    either > 0 ? static_cast<double>(both) / static_cast<double>(either) : 1.0;
  state.counters["worst_view_iou"] = worst;
  state.counters["highlight_pixels"] = static_cast<double>(rendered) / 3.0;
  state.counters["truth_pixels"] = static_cast<double>(expected) / 3.0;
}
}

int main(int argc, char** argv)
{
  const bench::Options options = bench::ParseOptions(argc, argv);
  std::vector<MeshCase> meshes;
  if (options.Smoke)
  {
    Size = 120;
    meshes = { { "sphere", 0, 1000 } };
  }
  else
  {
    meshes = { { "sphere", 0, 10000 }, { "sphere", 0, 100000 }, { "sphere", 0, 1000000 },
      { "bunny00", 0, 0 }, { "bunny00", 2, 0 }, { "elephant", 0, 0 } };
  }
  for (const MeshCase& mesh : meshes)
  {
    if (bench::EstimatedPoints(mesh) > options.MaxPoints)
    {
      continue;
    }
    const std::string label = bench::MeshLabel(mesh);
    for (const char* mapper : { "Phong", "Toon+star", "Toon+star+fragment" })
    {
      auto* b =
        benchmark::RegisterBenchmark(("Render/" + std::string(mapper) + "/" + label).c_str(),
          RenderFrame, mesh, std::string(mapper));
      b->Unit(benchmark::kMillisecond);
      if (options.Smoke)
      {
        b->Iterations(2);
      }
    }
    for (int mode : { vtkToonPolyDataMapper::VertexMask, vtkToonPolyDataMapper::FragmentMask })
    {
      auto* b = benchmark::RegisterBenchmark(
        ("Mask/" + std::string(mode == vtkToonPolyDataMapper::VertexMask ? "Vertex" : "Fragment") +
          "/" + label)
          .c_str(),
        MaskAccuracy, mesh, mode);
      b->Unit(benchmark::kMillisecond);
      if (options.Smoke)
      {
        b->Iterations(2);
      }
    }
  }
  return bench::RunBenchmarks(argc, argv);
}
