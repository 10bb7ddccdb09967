// SPDX-License-Identifier: BSD-3-Clause
// Highlights in motion, with and without tracking and temporal coherence (issue 14's
// measures), along three paths: a camera orbit of 1 degree per frame, one of 5 degrees, and
// the light circling the view axis by 5 degrees per frame (the camera still).
//
//   Temporal/<path>/<mode>/<coherent|fresh|untracked>/<mesh>   one whole path:
//     turn_mean, turn_p95, turn_max  the up vector's turn per frame (degrees, as lines) over
//                                    the tracks live in consecutive frames
//     lifetime_mean                  frames a track lives (tracks still alive at the end
//                                    counted up to the end)
//     births_per_frame, deaths_per_frame   tracks that appear / vanish per frame
//     cluster_ms, projector_ms       per frame, the two filters (tracking is in cluster_ms,
//                                    smoothing and fades in projector_ms); *_after_first
//                                    after the first frame, projector_ms_first that frame
//     (variant coherent2threads: OBB and MinRectangle on orbit1 with two vtkSMPTools
//     threads, where a new mesh's clusters that run CGAL's optimizer are constructed)
//     reused_share                   OBB: share of clusters whose box was reused
//     flicker_ratio (orbit1, OBB and MinRectangle)  |P_t xor P_t+1| / |P_t or P_t+1| of the
//                                    rendered pattern pixels, summed over the path, over the
//                                    same for the plain highlight mask: 1 means the pattern
//                                    changes no more than the highlight under it
//     motion_ratio (the same runs)     the same changes over the masks' boundary lengths
//                                    (pixels with a 4-neighbour outside, the mean of both
//                                    frames'): the mean distance the pattern's outline moves
//                                    per frame over the highlight's. A star has several
//                                    times a disc's outline for its area, so moving with its
//                                    highlight it changes a larger share of its pixels; this
//                                    compares how far the outlines move
//                                    (these runs give the filters the 300 x 300 window's
//                                    renderer, so the pixel-sized controls act as for a user)
//   ObbReuse/<path>/<mesh>  OBB with coherence, reusing and refining tracked boxes
//                           (ObbReuseOverlap 0.99, the default) against CGAL's optimizer for
//                           every changed vertex set (1.0): per-frame projector ms of both
//                           (after the first frame too), the angle between the up vectors
//                           the two constructions chose (HighlightConstructedUp: the box
//                           against a fresh OBB) and between their drawn up vectors, and
//                           the boxes' footprints: the largest face of each up vector's
//                           smallest box about it (its minimum rectangle across it), ours
//                           over the fresh one's, per cluster and frame (an angle between
//                           two boxes of the same footprint is a tie, not a worse box).
#include "BenchCommon.h"
#include "Geometry.h"
#include "HighlightProjector.h"

#include "vtkToonPolyDataMapper.h"
#include "vtkToonShading.h"

#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkPointData.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkUnsignedCharArray.h"
#include "vtkWindowToImageFilter.h"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace
{
using bench::MeshCase;

struct PathCase
{
  std::string Name;
  double Step = 1.0;  ///< degrees per frame
  bool Light = false; ///< the light turns, not the camera
  int Frames = 90;
};

struct Variant
{
  std::string Name;
  bool Tracking = true;
  bool Coherence = true;
  int Threads = 1; ///< vtkSMPTools threads (bench::SetThreads)
};

double Seconds(std::chrono::steady_clock::time_point since)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

double Quantile(std::vector<double> values, double q)
{
  if (values.empty())
  {
    return 0.0;
  }
  std::sort(values.begin(), values.end());
  return values[static_cast<std::size_t>(q * static_cast<double>(values.size() - 1))];
}

/// Moves the scene to frame `f` of `path`.
void Move(bench::Scene& scene, const PathCase& path, int f)
{
  if (path.Light)
  {
    const double turn = path.Step * f * M_PI / 180.0;
    scene.Light->SetPosition(
      -std::cos(turn) - std::sin(turn), std::cos(turn) - std::sin(turn), 2.0);
  }
  else
  {
    scene.SetAzimuth(path.Step * f);
  }
}

/// Three renderings of the scene's projector output with the scene's camera and light: the
/// pattern, plain highlights, and no highlights, to tell pattern and highlight pixels apart.
struct Masks
{
  static constexpr int Size = 300;
  struct Window
  {
    vtkNew<vtkRenderer> Renderer;
    vtkNew<vtkRenderWindow> Render;
    vtkNew<vtkActor> Actor;
    vtkNew<vtkToonPolyDataMapper> Mapper;
    vtkNew<vtkWindowToImageFilter> Grab;
  };
  std::array<Window, 3> Windows;
  std::vector<std::uint8_t> Pattern, Highlight; // this frame's masks
  double PatternChanged = 0, PatternUnion = 0, HighlightChanged = 0, HighlightUnion = 0;
  double PatternOutline = 0, HighlightOutline = 0; // boundary pixels, both frames' mean
  double LastPatternOutline = 0, LastHighlightOutline = 0;

  explicit Masks(bench::Scene& scene)
  {
    for (int w = 0; w < 3; ++w)
    {
      Window& window = this->Windows[static_cast<std::size_t>(w)];
      window.Render->SetSize(Size, Size);
      window.Render->SetMultiSamples(0);
      window.Render->SetOffScreenRendering(1);
      window.Render->AddRenderer(window.Renderer);
      window.Renderer->SetActiveCamera(scene.Camera);
      window.Renderer->AddLight(scene.Light);
      window.Actor->GetProperty()->DeepCopy(scene.Actor->GetProperty());
      window.Actor->GetProperty()->SetDiffuseColor(0.95, 0.45, 0.2);
      window.Mapper->SetInputConnection(scene.Projectors->GetOutputPort());
      window.Mapper->SetPattern(w == 0 ? "star" : "");
      window.Mapper->GetShading()->SetHighlights(w < 2);
      window.Actor->SetMapper(window.Mapper);
      window.Renderer->AddActor(window.Actor);
      window.Grab->SetInput(window.Render);
      window.Grab->ReadFrontBufferOff();
    }
    // The filters see the window the pattern is drawn in: its pixel size, for the pattern
    // size floor and the support check.
    scene.Clusters->SetRenderer(this->Windows[0].Renderer);
  }

  /// Renders the frame and adds its change against the previous frame.
  void Add(bool first)
  {
    std::array<vtkUnsignedCharArray*, 3> rgb{};
    for (std::size_t w = 0; w < 3; ++w)
    {
      Window& window = this->Windows[w];
      window.Renderer->ResetCameraClippingRange();
      window.Render->Render();
      window.Grab->Modified();
      window.Grab->Update();
      rgb[w] = vtkArrayDownCast<vtkUnsignedCharArray>(
        window.Grab->GetOutput()->GetPointData()->GetScalars());
    }
    const vtkIdType n = rgb[0]->GetNumberOfTuples();
    const int components = rgb[0]->GetNumberOfComponents();
    std::vector<std::uint8_t> pattern(static_cast<std::size_t>(n)), highlight(pattern.size());
    for (vtkIdType p = 0; p < n; ++p)
    {
      int toPattern = 0, toHighlight = 0;
      for (int k = 0; k < 3; ++k)
      {
        const int none = rgb[2]->GetValue(p * components + k);
        toPattern = std::max(toPattern, std::abs(rgb[0]->GetValue(p * components + k) - none));
        toHighlight = std::max(toHighlight, std::abs(rgb[1]->GetValue(p * components + k) - none));
      }
      pattern[static_cast<std::size_t>(p)] = toPattern > 40;
      highlight[static_cast<std::size_t>(p)] = toHighlight > 40;
    }
    const double patternOutline = Outline(pattern), highlightOutline = Outline(highlight);
    if (!first)
    {
      this->PatternOutline += 0.5 * (patternOutline + this->LastPatternOutline);
      this->HighlightOutline += 0.5 * (highlightOutline + this->LastHighlightOutline);
      for (std::size_t p = 0; p < pattern.size(); ++p)
      {
        this->PatternChanged += pattern[p] != this->Pattern[p];
        this->PatternUnion += pattern[p] || this->Pattern[p];
        this->HighlightChanged += highlight[p] != this->Highlight[p];
        this->HighlightUnion += highlight[p] || this->Highlight[p];
      }
    }
    this->Pattern.swap(pattern);
    this->Highlight.swap(highlight);
    this->LastPatternOutline = patternOutline;
    this->LastHighlightOutline = highlightOutline;
  }

  /// Pixels of `mask` with a 4-neighbour outside it (or at the image's edge).
  static double Outline(const std::vector<std::uint8_t>& mask)
  {
    double count = 0;
    for (int y = 0; y < Size; ++y)
    {
      for (int x = 0; x < Size; ++x)
      {
        const auto at = [&](int i, int j)
        { return i >= 0 && j >= 0 && i < Size && j < Size && mask[j * Size + i]; };
        count += at(x, y) && !(at(x - 1, y) && at(x + 1, y) && at(x, y - 1) && at(x, y + 1));
      }
    }
    return count;
  }

  double MotionRatio() const
  {
    const double pattern =
      this->PatternOutline > 0 ? this->PatternChanged / this->PatternOutline : 0;
    const double highlight =
      this->HighlightOutline > 0 ? this->HighlightChanged / this->HighlightOutline : 0;
    return highlight > 0 ? pattern / highlight : 0.0;
  }

  double Ratio() const
  {
    const double pattern = this->PatternUnion > 0 ? this->PatternChanged / this->PatternUnion : 0;
    const double highlight =
      this->HighlightUnion > 0 ? this->HighlightChanged / this->HighlightUnion : 0;
    return highlight > 0 ? pattern / highlight : 0.0;
  }
};

/// Each live projector's up vector (or `array`) by track (or by `key`: HighlightPatternId
/// follows a pattern that a merged cluster continues under another track).
std::map<int, std::array<double, 3>> UpsByTrack(vtkPolyData* out, vtkIdType clusters,
  const char* array = "HighlightProjectorUp", const char* key = "HighlightProjectorTrackId")
{
  std::map<int, std::array<double, 3>> ups;
  vtkFieldData* field = out->GetFieldData();
  vtkDataArray* tracks = field->GetArray(key);
  vtkDataArray* up = field->GetArray(array);
  for (vtkIdType c = 0; tracks && c < clusters; ++c)
  {
    std::array<double, 3> u;
    up->GetTuple(c, u.data());
    ups[static_cast<int>(tracks->GetTuple1(c))] = u;
  }
  return ups;
}

void Temporal(benchmark::State& state, const MeshCase& mesh, const PathCase& path, int mode,
  const Variant& variant, bool flicker)
{
  std::vector<double> turns;
  std::map<int, int> born, last; // track -> first and last frame seen
  double clusterSeconds = 0.0, projectorSeconds = 0.0, firstProjectorSeconds = 0.0;
  double firstClusterSeconds = 0.0;
  std::int64_t clusters = 0, reused = 0, births = 0, deaths = 0;
  double ratio = 0.0, motion = 0.0;
  bench::SetThreads(variant.Threads);
  for (auto _ : state)
  {
    bench::Scene scene(bench::LoadMesh(mesh));
    scene.Projectors->SetUpVectorMode(mode);
    scene.Clusters->SetTrackClusters(variant.Tracking);
    scene.Projectors->SetTemporalCoherence(variant.Coherence);
    std::unique_ptr<Masks> masks = flicker ? std::make_unique<Masks>(scene) : nullptr;
    std::map<int, std::array<double, 3>> before, beforePatterns;
    for (int f = 0; f < path.Frames; ++f)
    {
      Move(scene, path, f);
      auto start = std::chrono::steady_clock::now();
      scene.Clusters->Update();
      clusterSeconds += Seconds(start);
      start = std::chrono::steady_clock::now();
      scene.Projectors->Update();
      projectorSeconds += Seconds(start);
      if (f == 0)
      {
        firstClusterSeconds = clusterSeconds;
        firstProjectorSeconds = projectorSeconds;
      }
      const vtkIdType k = scene.Clusters->GetNumberOfClusters();
      clusters += k;
      reused += scene.Projectors->GetNumberOfReusedBoxes();
      // The turns of what is drawn: by pattern.
      const auto patterns =
        UpsByTrack(scene.Projectors->GetOutput(), k, "HighlightProjectorUp", "HighlightPatternId");
      for (const auto& entry : patterns)
      {
        const auto previous = beforePatterns.find(entry.first);
        if (previous != beforePatterns.end())
        {
          turns.push_back(bench::LineAngleDegrees(entry.second.data(), previous->second.data()));
        }
      }
      beforePatterns = patterns;
      const auto now = UpsByTrack(scene.Projectors->GetOutput(), k);
      for (const auto& entry : now)
      {
        if (f > 0 && before.count(entry.first) == 0)
        {
          ++births;
        }
        born.emplace(entry.first, f);
        last[entry.first] = f;
      }
      for (const auto& entry : before)
      {
        deaths += now.count(entry.first) == 0;
      }
      before = now;
      if (masks)
      {
        masks->Add(f == 0);
      }
    }
    ratio = masks ? masks->Ratio() : 0.0;
    motion = masks ? masks->MotionRatio() : 0.0;
    state.SetIterationTime((clusterSeconds + projectorSeconds) / path.Frames);
  }
  bench::SetThreads(1);
  double lifetime = 0.0;
  for (const auto& entry : born)
  {
    lifetime += static_cast<double>(last[entry.first] - entry.second + 1);
  }
  double mean = 0.0;
  for (double t : turns)
  {
    mean += t / static_cast<double>(turns.size());
  }
  const double frames = path.Frames;
  state.counters["points"] = static_cast<double>(bench::LoadMesh(mesh)->GetNumberOfPoints());
  if (variant.Tracking) // without tracks there is nothing to follow
  {
    state.counters["turn_mean"] = mean;
    state.counters["turn_p95"] = Quantile(turns, 0.95);
    state.counters["turn_max"] = Quantile(turns, 1.0);
    state.counters["lifetime_mean"] =
      born.empty() ? 0.0 : lifetime / static_cast<double>(born.size());
    state.counters["births_per_frame"] = static_cast<double>(births) / (frames - 1);
    state.counters["deaths_per_frame"] = static_cast<double>(deaths) / (frames - 1);
  }
  state.counters["clusters_per_frame"] = static_cast<double>(clusters) / frames;
  state.counters["cluster_ms"] = 1e3 * clusterSeconds / frames;
  state.counters["projector_ms"] = 1e3 * projectorSeconds / frames;
  // After the first frame, which builds the mesh's graph and normals.
  state.counters["cluster_ms_after_first"] =
    1e3 * (clusterSeconds - firstClusterSeconds) / (frames - 1);
  // After the first frame, whose projectors are all new (OBB: one CGAL optimization each).
  state.counters["projector_ms_after_first"] =
    1e3 * (projectorSeconds - firstProjectorSeconds) / (frames - 1);
  state.counters["projector_ms_first"] = 1e3 * firstProjectorSeconds;
  state.counters["reused_share"] =
    clusters ? static_cast<double>(reused) / static_cast<double>(clusters) : 0.0;
  if (flicker)
  {
    state.counters["flicker_ratio"] = ratio;
    state.counters["motion_ratio"] = motion;
  }
}

/// The area of the largest face (the two longest extents) of the smallest box of `points`
/// with `axis` as one of its axes (the minimum rectangle across it), NaN when there is none:
/// the footprint a pattern along `axis` is fitted to. Not the volume: a flat cluster's
/// thinnest extent is noise that a hundredth of a degree of tilt doubles.
double BoxAbout(const std::vector<toon::Vector3>& points, const std::array<double, 3>& axis)
{
  toon::Vector3 u = axis;
  toon::Vector3 across{ 0, 0, 0 };
  if (!toon::Normalize3(u) || points.size() < 4 || !toon::MinRectangleAxis(points, axis, across))
  {
    return std::numeric_limits<double>::quiet_NaN();
  }
  toon::Vector3 v = toon::Sub(across, toon::Scaled(u, toon::Dot(across, u)));
  if (!toon::Normalize3(v))
  {
    return std::numeric_limits<double>::quiet_NaN();
  }
  std::array<double, 3> extents{};
  std::size_t k = 0;
  for (const toon::Vector3& axisOfBox : { u, v, toon::Cross(u, v) })
  {
    double low = std::numeric_limits<double>::infinity();
    double high = -low;
    for (const toon::Vector3& q : points)
    {
      const double d = toon::Dot(q, axisOfBox);
      low = std::min(low, d);
      high = std::max(high, d);
    }
    extents[k++] = high - low;
  }
  std::sort(extents.begin(), extents.end());
  return extents[2] * extents[1];
}

/// Each live cluster's points about their mean, by cluster index (HighlightClusterId).
std::vector<std::vector<toon::Vector3>> ClusterPoints(vtkPolyData* clustered, vtkIdType clusters)
{
  std::vector<std::vector<toon::Vector3>> points(static_cast<std::size_t>(clusters));
  vtkDataArray* ids = clustered->GetPointData()->GetArray("HighlightClusterId");
  for (vtkIdType i = 0; ids && i < clustered->GetNumberOfPoints(); ++i)
  {
    const auto c = static_cast<vtkIdType>(ids->GetTuple1(i));
    if (c >= 0 && c < clusters)
    {
      double x[3];
      clustered->GetPoint(i, x);
      points[static_cast<std::size_t>(c)].push_back({ x[0], x[1], x[2] });
    }
  }
  for (std::vector<toon::Vector3>& list : points)
  {
    toon::Vector3 mean{ 0, 0, 0 };
    for (const toon::Vector3& p : list)
    {
      for (std::size_t k = 0; k < 3; ++k)
      {
        mean[k] += p[k] / static_cast<double>(list.size());
      }
    }
    for (toon::Vector3& p : list)
    {
      p = { p[0] - mean[0], p[1] - mean[1], p[2] - mean[2] };
    }
  }
  return points;
}

/// OBB with coherence: reusing tracked boxes against recomputing every changed vertex set.
void ObbReuse(benchmark::State& state, const MeshCase& mesh, const PathCase& path)
{
  std::vector<double> angles, constructed, footprints;
  double reusing = 0.0, recomputing = 0.0, firstReusing = 0.0, firstRecomputing = 0.0;
  for (auto _ : state)
  {
    bench::Scene scene(bench::LoadMesh(mesh));
    scene.Projectors->SetUpVectorModeToOBB();
    vtkNew<vtkHighlightProjectorFilter> fresh;
    fresh->SetInputConnection(scene.Clusters->GetOutputPort());
    fresh->SetUpVectorModeToOBB();
    fresh->SetObbReuseOverlap(1.0);
    for (int f = 0; f < path.Frames; ++f)
    {
      Move(scene, path, f);
      scene.Clusters->Update();
      auto start = std::chrono::steady_clock::now();
      scene.Projectors->Update();
      reusing += Seconds(start);
      start = std::chrono::steady_clock::now();
      fresh->Update();
      recomputing += Seconds(start);
      if (f == 0)
      {
        firstReusing = reusing;
        firstRecomputing = recomputing;
      }
      const vtkIdType k = scene.Clusters->GetNumberOfClusters();
      const auto a = UpsByTrack(scene.Projectors->GetOutput(), k);
      const auto b = UpsByTrack(fresh->GetOutput(), k);
      for (const auto& entry : a)
      {
        angles.push_back(bench::LineAngleDegrees(entry.second.data(), b.at(entry.first).data()));
      }
      const auto boxes = UpsByTrack(scene.Projectors->GetOutput(), k, "HighlightConstructedUp");
      const auto freshBoxes = UpsByTrack(fresh->GetOutput(), k, "HighlightConstructedUp");
      for (const auto& entry : boxes)
      {
        constructed.push_back(
          bench::LineAngleDegrees(entry.second.data(), freshBoxes.at(entry.first).data()));
      }
      // The boxes' footprints, by cluster index (both filters read the same clusters).
      vtkDataArray* ours =
        scene.Projectors->GetOutput()->GetFieldData()->GetArray("HighlightConstructedUp");
      vtkDataArray* theirs = fresh->GetOutput()->GetFieldData()->GetArray("HighlightConstructedUp");
      const auto points = ClusterPoints(scene.Clusters->GetOutput(), k);
      for (vtkIdType c = 0; ours && theirs && c < k; ++c)
      {
        std::array<double, 3> a{}, b{};
        ours->GetTuple(c, a.data());
        theirs->GetTuple(c, b.data());
        const double mine = BoxAbout(points[static_cast<std::size_t>(c)], a);
        const double best = BoxAbout(points[static_cast<std::size_t>(c)], b);
        if (std::isfinite(mine) && std::isfinite(best) && best > 0.0)
        {
          footprints.push_back(mine / best);
        }
      }
    }
    state.SetIterationTime(reusing / path.Frames);
  }
  double mean = 0.0;
  for (double a : angles)
  {
    mean += a / static_cast<double>(angles.size());
  }
  state.counters["points"] = static_cast<double>(bench::LoadMesh(mesh)->GetNumberOfPoints());
  state.counters["reusing_ms"] = 1e3 * reusing / path.Frames;
  state.counters["recomputing_ms"] = 1e3 * recomputing / path.Frames;
  state.counters["reusing_ms_after_first"] = 1e3 * (reusing - firstReusing) / (path.Frames - 1);
  state.counters["recomputing_ms_after_first"] =
    1e3 * (recomputing - firstRecomputing) / (path.Frames - 1);
  state.counters["angle_mean"] = mean;
  state.counters["angle_p95"] = Quantile(angles, 0.95);
  double constructedMean = 0.0;
  for (double a : constructed)
  {
    constructedMean += a / static_cast<double>(constructed.size());
  }
  state.counters["box_angle_mean"] = constructedMean;
  state.counters["box_angle_p50"] = Quantile(constructed, 0.5);
  state.counters["box_angle_p95"] = Quantile(constructed, 0.95);
  state.counters["box_angle_p99"] = Quantile(constructed, 0.99);
  if (!footprints.empty())
  {
    state.counters["box_footprint_p50"] = Quantile(footprints, 0.5);
    state.counters["box_footprint_p95"] = Quantile(footprints, 0.95);
    state.counters["box_footprint_max"] = *std::max_element(footprints.begin(), footprints.end());
  }
}
}

int main(int argc, char** argv)
{
  const bench::Options options = bench::ParseOptions(argc, argv);
  std::vector<MeshCase> meshes;
  std::vector<PathCase> paths;
  if (options.Smoke)
  {
    meshes = { { "bunny00", 0, 0 } };
    paths = { { "orbit1", 1.0, false, 6 } };
  }
  else
  {
    meshes = { { "elephant", 0, 0 }, { "bunny00", 0, 0 }, { "cow", 0, 0 }, { "fandisk", 0, 0 },
      { "knot1", 0, 0 }, { "mushroom", 0, 0 }, { "sphere", 0, 20000 } };
    paths = { { "orbit1", 1.0, false, 60 }, { "orbit5", 5.0, false, 72 },
      { "light5", 5.0, true, 72 } };
  }
  const char* const modeNames[] = { "OBB", "PCA", "MinRectangle", "Curvature" };
  const std::vector<Variant> variants = { { "coherent", true, true }, { "fresh", true, false } };
  for (const MeshCase& mesh : meshes)
  {
    for (const PathCase& path : paths)
    {
      for (int mode = 0; mode < 4; ++mode)
      {
        for (const Variant& variant : variants)
        {
          const bool flicker = path.Name == "orbit1" && (mode == 0 || mode == 2);
          benchmark::RegisterBenchmark(("Temporal/" + path.Name + "/" + modeNames[mode] + "/" +
                                         variant.Name + "/" + bench::MeshLabel(mesh))
                                         .c_str(),
            Temporal, mesh, path, mode, variant, flicker)
            ->Iterations(1)
            ->UseManualTime()
            ->Unit(benchmark::kMillisecond);
        }
      }
      if (path.Name == "orbit1")
      {
        // The cost of tracking itself: the same orbit with no tracks at all (rendered as
        // the others are, so that the filters run with the same caches around them).
        benchmark::RegisterBenchmark(
          ("Temporal/" + path.Name + "/MinRectangle/untracked/" + bench::MeshLabel(mesh)).c_str(),
          Temporal, mesh, path, 2, Variant{ "untracked", false, false }, true)
          ->Iterations(1)
          ->UseManualTime()
          ->Unit(benchmark::kMillisecond);
        // OBB and MinRectangle on two threads: a new mesh's clusters that run CGAL's
        // optimizer are constructed on them (the first frame). Rendered as the coherent
        // runs are (the filters see the window: the pixel-sized controls act the same).
        for (int mode : { 0, 2 })
        {
          benchmark::RegisterBenchmark(("Temporal/" + path.Name + "/" + modeNames[mode] +
                                         "/coherent2threads/" + bench::MeshLabel(mesh))
                                         .c_str(),
            Temporal, mesh, path, mode, Variant{ "coherent2threads", true, true, 2 }, true)
            ->Iterations(1)
            ->UseManualTime()
            ->Unit(benchmark::kMillisecond);
        }
      }
      benchmark::RegisterBenchmark(
        ("ObbReuse/" + path.Name + "/" + bench::MeshLabel(mesh)).c_str(), ObbReuse, mesh, path)
        ->Iterations(1)
        ->UseManualTime()
        ->Unit(benchmark::kMillisecond);
    }
  }
  return bench::RunBenchmarks(argc, argv);
}
