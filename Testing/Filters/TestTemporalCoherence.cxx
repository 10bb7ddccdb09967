// SPDX-License-Identifier: BSD-3-Clause
// Tracking and temporal coherence through the VTK filters, along camera and light orbits:
// track ids on a rotating sphere, determinism, a changed mesh and ResetTracking starting
// afresh, coherence off (and the first execution) reproducing the construction bit for bit,
// the up-vector turn per degree of orbit on a real mesh, monotonic fades, and settling once
// the view stops.
#include "FilterTestUtilities.h"
#include "ToonScene.h"
#include "vtkHighlightClusterFilter.h"
#include "vtkHighlightProjectorFilter.h"

#include "vtkCamera.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkRenderer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

namespace
{
const char* const ProjectorArrays[] = { "HighlightProjectorPosition", "HighlightProjectorUp",
  "HighlightProjectorRight", "HighlightProjectorMatrix", "HighlightDepthRange",
  "HighlightProjectorExtent" };

/// The shared pipeline with an up-vector mode, stepped along a camera orbit.
struct Pipeline : toontest::FilterPipeline
{
  explicit Pipeline(vtkPolyData* mesh, int mode = vtkHighlightProjectorFilter::OBB)
    : FilterPipeline(mesh)
  {
    this->Projectors->SetUpVectorMode(mode);
  }

  vtkPolyData* Step(double azimuth)
  {
    this->Camera->Azimuth(azimuth);
    this->Camera->OrthogonalizeViewUp();
    return this->Run();
  }
};

std::vector<int> Ints(vtkPolyData* output, const char* name)
{
  std::vector<int> values;
  vtkDataArray* array = output->GetFieldData()->GetArray(name);
  for (vtkIdType i = 0; array && i < array->GetNumberOfTuples(); ++i)
  {
    values.push_back(static_cast<int>(array->GetTuple1(i)));
  }
  return values;
}

/// Each cluster's points (HighlightMemberOffset / HighlightMemberIds), in cluster order.
std::vector<std::vector<int>> Members(vtkPolyData* output)
{
  const std::vector<int> offsets = Ints(output, "HighlightMemberOffset");
  const std::vector<int> ids = Ints(output, "HighlightMemberIds");
  std::vector<std::vector<int>> members;
  for (std::size_t c = 0; c < offsets.size(); ++c)
  {
    const int end = c + 1 < offsets.size() ? offsets[c + 1] : static_cast<int>(ids.size());
    members.emplace_back(ids.begin() + offsets[c], ids.begin() + end);
  }
  return members;
}

/// A whole pattern (opacity 1): the track drawing it and its pieces (one unless
/// SplitElongated split it), each its centre and extent.
struct WholePattern
{
  int Track = -1;
  std::vector<std::array<double, 4>> Pieces;
};

/// The whole patterns of an output by HighlightPatternId (tracked ones only).
std::map<int, WholePattern> WholePatterns(vtkPolyData* output)
{
  std::map<int, WholePattern> found;
  vtkFieldData* fd = output->GetFieldData();
  const std::vector<int> ids = Ints(output, "HighlightPatternId");
  const std::vector<int> tracks = Ints(output, "HighlightProjectorTrackId");
  vtkDataArray* centers = fd->GetArray("HighlightProjectorCenter");
  vtkDataArray* extents = fd->GetArray("HighlightProjectorExtent");
  vtkDataArray* opacity = fd->GetArray("HighlightPatternOpacity");
  for (std::size_t p = 0; p < ids.size(); ++p)
  {
    const auto id = static_cast<vtkIdType>(p);
    if (ids[p] >= 0 && opacity->GetTuple1(id) >= 1.0)
    {
      std::array<double, 4> piece{};
      centers->GetTuple(id, piece.data());
      piece[3] = extents->GetTuple1(id);
      found[ids[p]].Track = tracks[p];
      found[ids[p]].Pieces.push_back(piece);
    }
  }
  return found;
}

/// The distance between two pieces' centres.
double CenterDistance(const std::array<double, 4>& a, const std::array<double, 4>& b)
{
  return std::sqrt(
    (a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}

/// Each live projector's up vector by pattern id (the first NumberOfClusters projectors;
/// a merged cluster continues another track's pattern), those whose pattern is shown
/// (opacity > 0: the pattern selection hides the others).
std::map<int, std::array<double, 3>> UpByPattern(vtkPolyData* output, vtkIdType clusters)
{
  std::map<int, std::array<double, 3>> ups;
  vtkDataArray* tracks = output->GetFieldData()->GetArray("HighlightPatternId");
  vtkDataArray* up = output->GetFieldData()->GetArray("HighlightProjectorUp");
  vtkDataArray* opacity = output->GetFieldData()->GetArray("HighlightPatternOpacity");
  for (vtkIdType c = 0; c < clusters; ++c)
  {
    if (!(opacity->GetTuple1(c) > 0.0))
    {
      continue;
    }
    std::array<double, 3> u;
    up->GetTuple(c, u.data());
    ups[static_cast<int>(tracks->GetTuple1(c))] = u;
  }
  return ups;
}

double Degrees(const std::array<double, 3>& a, const std::array<double, 3>& b)
{
  const double dot = a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
  return std::acos(std::clamp(dot, -1.0, 1.0)) * 180.0 / M_PI;
}

/// Per-step turns (degrees) of the up vectors of tracks live in consecutive frames.
std::vector<double> OrbitTurns(vtkPolyData* mesh, int mode, bool coherence, int frames, double step)
{
  Pipeline pipeline(mesh, mode);
  pipeline.Projectors->SetTemporalCoherence(coherence);
  std::map<int, std::array<double, 3>> before;
  std::vector<double> turns;
  for (int f = 0; f < frames; ++f)
  {
    vtkPolyData* out = pipeline.Step(f == 0 ? 0.0 : step);
    const auto now = UpByPattern(out, pipeline.Clusters->GetNumberOfClusters());
    for (const auto& entry : now)
    {
      const auto previous = before.find(entry.first);
      if (previous != before.end())
      {
        const double d = Degrees(entry.second, previous->second);
        turns.push_back(std::min(d, 180.0 - d)); // as lines, as the issue measures it
      }
    }
    before = now;
  }
  std::sort(turns.begin(), turns.end());
  return turns;
}

double Quantile(const std::vector<double>& sorted, double q)
{
  return sorted.empty()
    ? 0.0
    : sorted[static_cast<std::size_t>(q * static_cast<double>(sorted.size() - 1))];
}
}

TEST(TemporalCoherence, ARotatingSphereKeepsTrackZero)
{
  vtkSmartPointer<vtkPolyData> sphere = toonscene::MakeSphere();
  Pipeline pipeline(sphere);
  for (int f = 0; f < 72; ++f)
  {
    vtkPolyData* out = pipeline.Step(f == 0 ? 0.0 : 5.0);
    ASSERT_EQ(pipeline.Clusters->GetNumberOfClusters(), 1) << "frame " << f;
    EXPECT_EQ(Ints(out, "HighlightTrackId"), std::vector<int>{ 0 }) << "frame " << f;
    EXPECT_EQ(Ints(out, "HighlightTrackAge"), std::vector<int>{ f }) << "frame " << f;
    EXPECT_EQ(Ints(out, "HighlightProjectorTrackId"), std::vector<int>{ 0 }) << "frame " << f;
  }
  EXPECT_EQ(pipeline.Errors->Count, 0);
}

TEST(TemporalCoherence, TrackIdsAreDeterministicAndResetStartsAfresh)
{
  vtkSmartPointer<vtkPolyData> mesh = toontest::LoadRealMesh("elephant");
  ASSERT_TRUE(mesh);
  Pipeline first(mesh);
  Pipeline second(mesh);
  int largest = 0;
  for (int f = 0; f < 30; ++f)
  {
    const std::vector<int> a = Ints(first.Step(f == 0 ? 0.0 : 3.0), "HighlightTrackId");
    const std::vector<int> b = Ints(second.Step(f == 0 ? 0.0 : 3.0), "HighlightTrackId");
    EXPECT_EQ(a, b) << "frame " << f;
    ASSERT_FALSE(a.empty());
    largest = std::max(largest, *std::max_element(a.begin(), a.end()));
  }
  EXPECT_GT(largest, static_cast<int>(first.Clusters->GetNumberOfClusters()))
    << "30 frames of orbit make new tracks: the ids are not cluster indices";
  // ResetTracking: ids from 0 again, every track new.
  first.Clusters->ResetTracking();
  first.Clusters->Modified();
  vtkPolyData* out = first.Step(0.0);
  std::vector<int> ids = Ints(out, "HighlightTrackId");
  std::vector<int> expected(ids.size());
  for (std::size_t i = 0; i < expected.size(); ++i)
  {
    expected[i] = static_cast<int>(i);
  }
  std::sort(ids.begin(), ids.end());
  EXPECT_EQ(ids, expected);
  for (int age : Ints(out, "HighlightTrackAge"))
  {
    EXPECT_EQ(age, 0);
  }
  // A changed mesh (new cells) starts afresh too; moved points over the same cells are a
  // time step, whose tracks go on (TestTimeSteps).
  second.Step(3.0);
  mesh->SetPolys(toontest::ShiftedCells(mesh->GetPolys(), 1));
  out = second.Step(0.0);
  ids = Ints(out, "HighlightTrackId");
  std::sort(ids.begin(), ids.end());
  expected.resize(ids.size());
  for (std::size_t i = 0; i < expected.size(); ++i)
  {
    expected[i] = static_cast<int>(i);
  }
  EXPECT_EQ(ids, expected);
}

TEST(TemporalCoherence, CoherenceOffAndTheFirstExecutionAreTheConstructionBitForBit)
{
  vtkSmartPointer<vtkPolyData> mesh = toontest::LoadRealMesh("bunny00");
  ASSERT_TRUE(mesh);
  for (int mode : { vtkHighlightProjectorFilter::OBB, vtkHighlightProjectorFilter::MinRectangle })
  {
    Pipeline coherent(mesh, mode);
    Pipeline off(mesh, mode);
    off.Projectors->TemporalCoherenceOff();
    Pipeline untracked(mesh, mode);
    untracked.Clusters->TrackClustersOff();
    for (int f = 0; f < 12; ++f)
    {
      const double step = f == 0 ? 0.0 : 2.0;
      vtkPolyData* a = coherent.Step(step);
      vtkPolyData* b = off.Step(step);
      vtkPolyData* c = untracked.Step(step);
      // A fresh pipeline at the same view: the construction alone.
      Pipeline fresh(mesh, mode);
      fresh.Camera->DeepCopy(off.Camera);
      fresh.Projectors->TemporalCoherenceOff();
      vtkPolyData* d = fresh.Step(0.0);
      for (const char* name : ProjectorArrays)
      {
        EXPECT_TRUE(
          toontest::SameBytes(b->GetFieldData()->GetArray(name), d->GetFieldData()->GetArray(name)))
          << "mode " << mode << " frame " << f << ": " << name;
        EXPECT_TRUE(
          toontest::SameBytes(c->GetFieldData()->GetArray(name), d->GetFieldData()->GetArray(name)))
          << "untracked, mode " << mode << " frame " << f << ": " << name;
        if (f == 0)
        {
          EXPECT_TRUE(toontest::SameBytes(
            a->GetFieldData()->GetArray(name), d->GetFieldData()->GetArray(name)))
            << "first execution, mode " << mode << ": " << name;
        }
      }
      EXPECT_EQ(c->GetFieldData()->GetArray("HighlightTrackId"), nullptr);
    }
  }
}

// The turn per 1-degree step of the orbit, over tracks live in consecutive frames: the bound
// documented in docs/temporal.md, against the construction alone on the same orbit.
TEST(TemporalCoherence, TheUpVectorTurnsLittleAlongARealOrbit)
{
  vtkSmartPointer<vtkPolyData> mesh = toontest::LoadRealMesh("elephant");
  ASSERT_TRUE(mesh);
  for (int mode : { vtkHighlightProjectorFilter::OBB, vtkHighlightProjectorFilter::MinRectangle })
  {
    const std::vector<double> smooth = OrbitTurns(mesh, mode, true, 60, 1.0);
    const std::vector<double> fresh = OrbitTurns(mesh, mode, false, 60, 1.0);
    ASSERT_GT(smooth.size(), 100U);
    std::printf("mode %d, turn per step: coherent p95 %.2f max %.2f, construction alone p95 %.2f "
                "max %.2f (degrees, %zu turns)\n",
      mode, Quantile(smooth, 0.95), Quantile(smooth, 1.0), Quantile(fresh, 0.95),
      Quantile(fresh, 1.0), smooth.size());
    EXPECT_LE(Quantile(smooth, 0.95), 2.0) << "mode " << mode;
    EXPECT_LE(Quantile(smooth, 1.0), 10.0) << "mode " << mode;
    EXPECT_GT(Quantile(fresh, 1.0), Quantile(smooth, 1.0)) << "mode " << mode;
  }
}

// Along a light orbit clusters appear and vanish: each track's opacity changes by at most
// one fade step per frame while it lives (in, or out while the pattern selection hides it)
// and falls once it has vanished, never leaving (0, 1], and a fading projector is one whose
// track no cluster has.
TEST(TemporalCoherence, FadesAreMonotonic)
{
  vtkSmartPointer<vtkPolyData> mesh = toontest::LoadRealMesh("cow");
  ASSERT_TRUE(mesh);
  Pipeline pipeline(mesh, vtkHighlightProjectorFilter::MinRectangle);
  vtkLightCollection* lights = pipeline.View.Renderer->GetLights();
  lights->InitTraversal();
  vtkLight* light = lights->GetNextItem();
  ASSERT_NE(light, nullptr);
  std::map<int, double> last; // opacity by track at the previous frame
  std::map<int, bool> wasFading;
  int fades = 0;
  int faded = 0;
  for (int f = 0; f < 48; ++f)
  {
    const double turn = 7.5 * f * M_PI / 180.0;
    light->SetPosition(std::cos(turn), std::sin(turn), 1.0);
    vtkPolyData* out = pipeline.Step(1.0);
    const std::vector<int> tracks = Ints(out, "HighlightProjectorTrackId");
    vtkDataArray* opacity = out->GetFieldData()->GetArray("HighlightPatternOpacity");
    ASSERT_TRUE(opacity);
    ASSERT_EQ(static_cast<std::size_t>(opacity->GetNumberOfTuples()), tracks.size());
    const auto live = static_cast<std::size_t>(pipeline.Clusters->GetNumberOfClusters());
    std::map<int, double> now;
    for (std::size_t j = 0; j < tracks.size(); ++j)
    {
      const double o = opacity->GetTuple1(static_cast<vtkIdType>(j));
      const int track = tracks[j];
      const bool fading = j >= live;
      if (!fading && o == 0.0)
      {
        continue; // a cluster the pattern selection gives no pattern
      }
      EXPECT_GT(o, 0.0);
      EXPECT_LE(o, 1.0);
      if (fading)
      {
        ++faded;
        EXPECT_EQ(std::count(tracks.begin(), tracks.begin() + static_cast<long>(live), track), 0);
      }
      const auto previous = last.find(track);
      if (previous != last.end())
      {
        if (fading)
        {
          EXPECT_LT(o, previous->second) << "track " << track << " frame " << f;
        }
        else if (!wasFading[track])
        {
          // A live cluster's pattern fades in, or out while the selection hides it: never
          // by more than one fade step (FadeFrames 4) per frame.
          EXPECT_LE(std::abs(o - previous->second), 0.25 + 1e-12)
            << "track " << track << " frame " << f;
        }
      }
      if (o < 1.0 && !fading)
      {
        ++fades;
      }
      now[track] = o;
      wasFading[track] = fading;
    }
    last = now;
  }
  EXPECT_GT(fades, 0) << "no cluster faded in: the test saw nothing";
  EXPECT_GT(faded, 0) << "no cluster faded out: the test saw nothing";
  EXPECT_EQ(pipeline.Errors->Count, 0);
}

// GetSettling: while the view moves, patterns fade and up vectors lag their construction;
// once it stops, executing the filters again (the cluster filter Modified, as the interactive
// examples do on a timer) moves them on until every pattern is whole or gone and one more
// frame moves no projector visibly, and then GetSettling is false. Without coherence nothing
// settles.
TEST(TemporalCoherence, SettlingEndsOnceTheViewStops)
{
  vtkSmartPointer<vtkPolyData> mesh = toontest::LoadRealMesh("cow");
  ASSERT_TRUE(mesh);
  for (const bool coherence : { true, false })
  {
    Pipeline pipeline(mesh, vtkHighlightProjectorFilter::MinRectangle);
    pipeline.Projectors->SetTemporalCoherence(coherence);
    vtkLightCollection* lights = pipeline.View.Renderer->GetLights();
    lights->InitTraversal();
    vtkLight* light = lights->GetNextItem();
    ASSERT_NE(light, nullptr);
    int settlingFrames = 0;
    for (int f = 0; f < 16; ++f)
    {
      const double turn = 7.5 * f * M_PI / 180.0;
      light->SetPosition(std::cos(turn), std::sin(turn), 1.0);
      pipeline.Step(3.0);
      settlingFrames += pipeline.Projectors->GetSettling() ? 1 : 0;
    }
    if (!coherence)
    {
      EXPECT_EQ(settlingFrames, 0);
      continue;
    }
    ASSERT_GT(settlingFrames, 0) << "nothing faded or lagged: the test saw nothing";
    ASSERT_TRUE(pipeline.Projectors->GetSettling()) << "the orbit ended settled: no test";
    int executions = 0;
    std::vector<double> before;
    bool moved = false;
    while (pipeline.Projectors->GetSettling() && executions < 200)
    {
      pipeline.Clusters->Modified(); // a new frame of the same view
      vtkPolyData* out = pipeline.Run();
      ++executions;
      std::vector<double> now;
      for (const char* name : { "HighlightPatternOpacity", "HighlightProjectorUp" })
      {
        vtkDataArray* array = out->GetFieldData()->GetArray(name);
        ASSERT_TRUE(array);
        for (vtkIdType i = 0; i < array->GetNumberOfValues(); ++i)
        {
          now.push_back(array->GetComponent(i / array->GetNumberOfComponents(),
            static_cast<int>(i % array->GetNumberOfComponents())));
        }
      }
      moved = moved || (executions > 1 && now != before);
      before = now;
    }
    EXPECT_FALSE(pipeline.Projectors->GetSettling()) << "still settling after 200 executions";
    EXPECT_TRUE(moved) << "executing again changed nothing";
    // Settled: every pattern whole or gone, and one more frame moves nothing visibly.
    vtkNew<vtkPolyData> settled;
    settled->DeepCopy(pipeline.Projectors->GetOutput());
    pipeline.Clusters->Modified();
    vtkPolyData* out = pipeline.Run();
    vtkDataArray* opacity = out->GetFieldData()->GetArray("HighlightPatternOpacity");
    vtkDataArray* settledOpacity = settled->GetFieldData()->GetArray("HighlightPatternOpacity");
    ASSERT_EQ(opacity->GetNumberOfTuples(), settledOpacity->GetNumberOfTuples());
    for (vtkIdType c = 0; c < opacity->GetNumberOfTuples(); ++c)
    {
      const double o = opacity->GetTuple1(c);
      EXPECT_TRUE(o == 0.0 || o == 1.0) << "projector " << c << " opacity " << o;
      EXPECT_EQ(o, settledOpacity->GetTuple1(c)) << "projector " << c;
      if (o > 0.0)
      {
        std::array<double, 3> a;
        std::array<double, 3> b;
        out->GetFieldData()->GetArray("HighlightProjectorUp")->GetTuple(c, a.data());
        settled->GetFieldData()->GetArray("HighlightProjectorUp")->GetTuple(c, b.data());
        EXPECT_LE(Degrees(a, b), 0.05 + 1e-9) << "projector " << c;
        const double extent =
          out->GetFieldData()->GetArray("HighlightProjectorExtent")->GetTuple1(c);
        const double before =
          settled->GetFieldData()->GetArray("HighlightProjectorExtent")->GetTuple1(c);
        EXPECT_NEAR(extent, before, 2e-3 * before) << "projector " << c;
      }
    }
    EXPECT_EQ(pipeline.Errors->Count, 0);
  }
}

// OBB with tracking: after the first execution, clusters whose vertex set changed refine a
// box (their previous one, or their principal axes when new) instead of running CGAL's
// optimizer (HighlightUpVectorSource 4); without coherence, or with ObbReuseOverlap 1,
// every changed vertex set runs the optimizer (0) as the paper does.
TEST(TemporalCoherence, ObbRefinesBoxesOnlyWhileFollowingTracks)
{
  vtkSmartPointer<vtkPolyData> mesh = toontest::LoadRealMesh("bunny00");
  ASSERT_TRUE(mesh);
  const auto sources = [&](bool coherence, double overlap)
  {
    Pipeline pipeline(mesh, vtkHighlightProjectorFilter::OBB);
    pipeline.Projectors->SetTemporalCoherence(coherence);
    pipeline.Projectors->SetObbReuseOverlap(overlap);
    std::map<int, int> count;
    for (int f = 0; f < 8; ++f)
    {
      vtkPolyData* out = pipeline.Step(f == 0 ? 0.0 : 1.0);
      const std::vector<int> used = Ints(out, "HighlightUpVectorSource");
      for (std::size_t c = 0;
           c < static_cast<std::size_t>(pipeline.Clusters->GetNumberOfClusters()); ++c)
      {
        ++count[f == 0 ? -used[c] - 1 : used[c]]; // the first frame's apart, as -source - 1
      }
    }
    return count;
  };
  std::map<int, int> followed = sources(true, 0.8);
  EXPECT_GT(followed[4], 0) << "refined boxes";
  EXPECT_EQ(followed[-5], 0) << "the first execution refines nothing";
  for (const auto& plain : { sources(false, 0.8), sources(true, 1.0) })
  {
    const auto refined = plain.find(4);
    EXPECT_TRUE(refined == plain.end() || refined->second == 0);
    EXPECT_GT(plain.count(0) ? plain.at(0) : 0, 0) << "CGAL's optimizer on changed sets";
  }
}

// HighlightConstructedUp is the construction's up vector before coherence follows it: with
// coherence it is what a filter without coherence draws on the same clusters (MinRectangle:
// the construction has no history), and without coherence it is the drawn up vector.
TEST(TemporalCoherence, ConstructedUpIsTheUpBeforeFollowing)
{
  vtkSmartPointer<vtkPolyData> mesh = toontest::LoadRealMesh("cow");
  ASSERT_TRUE(mesh);
  for (int mode : { vtkHighlightProjectorFilter::MinRectangle, vtkHighlightProjectorFilter::OBB })
  {
    Pipeline pipeline(mesh, mode);
    vtkNew<vtkHighlightProjectorFilter> plain;
    plain->SetInputConnection(pipeline.Clusters->GetOutputPort());
    plain->SetUpVectorMode(mode);
    plain->SetTemporalCoherence(false);
    int followed = 0;
    for (int f = 0; f < 12; ++f)
    {
      vtkPolyData* out = pipeline.Step(f == 0 ? 0.0 : 2.0);
      plain->Update();
      vtkDataArray* constructed = out->GetFieldData()->GetArray("HighlightConstructedUp");
      vtkDataArray* drawn = out->GetFieldData()->GetArray("HighlightProjectorUp");
      vtkFieldData* fresh = plain->GetOutput()->GetFieldData();
      ASSERT_TRUE(constructed && fresh->GetArray("HighlightConstructedUp"));
      for (vtkIdType c = 0; c < pipeline.Clusters->GetNumberOfClusters(); ++c)
      {
        std::array<double, 3> a{}, d{}, p{}, q{};
        constructed->GetTuple(c, a.data());
        drawn->GetTuple(c, d.data());
        fresh->GetArray("HighlightProjectorUp")->GetTuple(c, p.data());
        fresh->GetArray("HighlightConstructedUp")->GetTuple(c, q.data());
        EXPECT_EQ(p, q) << "without coherence the drawn up is the constructed one";
        if (mode == vtkHighlightProjectorFilter::MinRectangle)
        {
          for (std::size_t k = 0; k < 3; ++k)
          {
            EXPECT_NEAR(a[k], p[k], 1e-12) << "frame " << f << " cluster " << c;
          }
        }
        followed += std::abs(a[0] * d[0] + a[1] * d[1] + a[2] * d[2]) < 1.0 - 1e-9;
      }
    }
    EXPECT_GT(followed, 0) << "coherence never drew another up vector: the test shows nothing";
  }
}

// A parameter of the projector filter changed with the input as it was (a ParaView user
// changing the projector's distance or the pattern's fit between two frames): the execution
// replaces the last frame instead of following it, so no pattern fades in again and no smoothing
// step is taken twice; changing the parameter back gives the last frame's projectors bit for bit.
TEST(TemporalCoherence, AParameterChangeReplacesTheFrame)
{
  vtkSmartPointer<vtkPolyData> mesh = toontest::LoadRealMesh("elephant");
  ASSERT_TRUE(mesh);
  Pipeline pipeline(mesh, vtkHighlightProjectorFilter::MinRectangle);
  pipeline.Step(0.0);
  pipeline.Step(3.0);
  vtkNew<vtkPolyData> last;
  last->DeepCopy(pipeline.Step(3.0));
  const vtkIdType clusters = pipeline.Clusters->GetNumberOfClusters();
  ASSERT_GT(clusters, 0);
  for (int repeat = 0; repeat < 3; ++repeat)
  {
    pipeline.Projectors->SetDistance(3.0 + repeat);
    vtkPolyData* out = pipeline.Run();
    EXPECT_EQ(Ints(out, "HighlightProjectorTrackId"), Ints(last, "HighlightProjectorTrackId"));
    vtkDataArray* before = last->GetFieldData()->GetArray("HighlightPatternOpacity");
    vtkDataArray* after = out->GetFieldData()->GetArray("HighlightPatternOpacity");
    for (vtkIdType j = 0; j < before->GetNumberOfTuples(); ++j)
    {
      EXPECT_EQ(after->GetTuple1(j), before->GetTuple1(j)) << j;
    }
  }
  pipeline.Projectors->SetDistance(2.0);
  vtkPolyData* back = pipeline.Run();
  for (const char* name : ProjectorArrays)
  {
    EXPECT_TRUE(toontest::SameBytes(
      back->GetFieldData()->GetArray(name), last->GetFieldData()->GetArray(name)))
      << name;
  }
  // The next camera move is a frame again: the smoothing goes on from the last frame.
  pipeline.Step(3.0);
  EXPECT_EQ(pipeline.Errors->Count, 0);
}

// SplitElongated under motion: along a 1-degree orbit of the knot (its tubes' highlights
// hold several patterns), each piece of a tracked cluster (its track, its place among the
// cluster's pieces) moves from frame to frame, while the piece count holds, no more than the
// cluster's own unsplit pattern does (the same orbit, SplitElongated off) plus a fifth of
// its pattern's half-width: the pieces ride on the cluster's smoothed projector. The count
// holds in most frames (its hysteresis).
TEST(TemporalCoherence, SplitPiecesFollowTheirCluster)
{
  vtkSmartPointer<vtkPolyData> mesh = toontest::LoadRealMesh("knot1");
  ASSERT_TRUE(mesh);
  Pipeline pipeline(mesh, vtkHighlightProjectorFilter::MinRectangle);
  Pipeline whole(mesh, vtkHighlightProjectorFilter::MinRectangle);
  for (Pipeline* p : { &pipeline, &whole })
  {
    p->Projectors->SetSplitElongated(p == &pipeline);
    p->Projectors->SetSplitAspect(1.5);
    p->Projectors->SetMaximumSplit(6);
    p->Projectors->SetPatternSpacing(0.0);
    p->Projectors->SetMinimumPatternSupport(0.0);
  }
  // By pattern: a merged cluster continues another's pieces.
  using Pieces = std::map<int, WholePattern>;
  Pieces before = WholePatterns(pipeline.Run());
  Pieces wholeBefore = WholePatterns(whole.Run());
  int compared = 0;
  int split = 0;
  int held = 0;
  int changed = 0;
  for (int f = 0; f < 40; ++f)
  {
    Pieces now = WholePatterns(pipeline.Step(1.0));
    Pieces wholeNow = WholePatterns(whole.Step(1.0));
    for (const auto& entry : now)
    {
      const auto last = before.find(entry.first);
      const auto cluster = wholeNow.find(entry.first);
      const auto clusterBefore = wholeBefore.find(entry.first);
      if (last == before.end() || cluster == wholeNow.end() || clusterBefore == wholeBefore.end())
      {
        continue;
      }
      const std::vector<std::array<double, 4>>& pieces = entry.second.Pieces;
      if (last->second.Pieces.size() != pieces.size())
      {
        ++changed;
        continue;
      }
      ++held;
      split += pieces.size() > 1 ? 1 : 0;
      const double own = CenterDistance(cluster->second.Pieces[0], clusterBefore->second.Pieces[0]);
      for (std::size_t k = 0; k < pieces.size(); ++k)
      {
        const double moved = CenterDistance(last->second.Pieces[k], pieces[k]);
        EXPECT_LE(moved, own + 0.2 * pieces[k][3])
          << "pattern " << entry.first << " piece " << k << " frame " << f;
        ++compared;
      }
    }
    before = std::move(now);
    wholeBefore = std::move(wholeNow);
  }
  EXPECT_GT(split, 20) << "the orbit keeps split clusters";
  EXPECT_GT(compared, 0);
  EXPECT_LE(changed, held / 10) << "piece counts changed " << changed << " times, held " << held;
  EXPECT_EQ(pipeline.Errors->Count + whole.Errors->Count, 0) << pipeline.Errors->LastMessage;
}

// A fading pattern shows wherever a live one cannot draw: when a highlight merges into
// another (or the light leaves a sliver of it in another cluster), its projector fades in
// place, and the points of its last cluster (followed by HighlightPatternId: on a merge the
// fading pattern may be the one the merged cluster's track drew) that a live cluster now
// holds go to the fading projector unless they lie within the live projector's frustum
// widened by a quarter (normalized device coordinates within +-1.25, tested here from
// HighlightProjectorMatrix).
// Before, every such point stayed the live cluster's and the fading pattern vanished.
TEST(TemporalCoherence, AFadingPatternShowsWhereLiveOnesCannotDraw)
{
  vtkSmartPointer<vtkPolyData> mesh = toontest::LoadRealMesh("cow");
  ASSERT_TRUE(mesh);
  const auto within = [](const double* m, const double* x)
  {
    double clip[4];
    for (std::size_t r = 0; r < 4; ++r)
    {
      clip[r] = m[4 * r] * x[0] + m[4 * r + 1] * x[1] + m[4 * r + 2] * x[2] + m[4 * r + 3];
    }
    return clip[3] > 0.0 && std::abs(clip[0]) <= 1.25 * clip[3] &&
      std::abs(clip[1]) <= 1.25 * clip[3] && std::abs(clip[2]) <= 1.25 * clip[3];
  };
  int checked = 0; // points of a vanished cluster that a live cluster holds
  int taken = 0;   // of those, the ones the fading projector draws
  int kept = 0;    // of those, the ones the live projector keeps (its frustum reaches them)
  for (const bool orbit : { true, false })
  {
    Pipeline pipeline(mesh, vtkHighlightProjectorFilter::MinRectangle);
    vtkLightCollection* lights = pipeline.View.Renderer->GetLights();
    lights->InitTraversal();
    vtkLight* light = lights->GetNextItem();
    ASSERT_NE(light, nullptr);
    std::map<int, std::vector<vtkIdType>> membersBefore; // by pattern
    for (int f = 0; f < 60; ++f)
    {
      if (!orbit)
      {
        const double turn = 7.5 * f * M_PI / 180.0;
        light->SetPosition(std::cos(turn), std::sin(turn), 1.0);
      }
      vtkPolyData* out = pipeline.Step(f == 0 || !orbit ? 0.0 : 2.0);
      vtkFieldData* fd = out->GetFieldData();
      const std::vector<int> patterns = Ints(out, "HighlightPatternId");
      const std::vector<std::vector<int>> members = Members(out);
      vtkDataArray* matrices = fd->GetArray("HighlightProjectorMatrix");
      vtkDataArray* opacity = fd->GetArray("HighlightPatternOpacity");
      vtkDataArray* labels = out->GetPointData()->GetArray("HighlightProjectorId");
      ASSERT_TRUE(matrices && opacity && labels);
      const std::size_t live = members.size();
      for (std::size_t j = live; j < patterns.size(); ++j)
      {
        const auto last = membersBefore.find(patterns[j]);
        if (!(opacity->GetTuple1(static_cast<vtkIdType>(j)) > 0.0) || last == membersBefore.end())
        {
          continue;
        }
        for (const vtkIdType p : last->second)
        {
          const auto label = static_cast<int>(labels->GetTuple1(p));
          double x[3];
          out->GetPoint(p, x);
          if (label >= 0 && static_cast<std::size_t>(label) < live)
          {
            ++checked;
            ++kept;
            double m[16];
            matrices->GetTuple(label, m);
            EXPECT_TRUE(within(m, x))
              << "frame " << f << ": point " << p << " of fading pattern " << patterns[j]
              << " drawn by live projector " << label << ", whose frustum it lies outside";
          }
          else if (static_cast<std::size_t>(label) == j)
          {
            // Taken from a live cluster, or simply left by them.
            const bool held = std::any_of(members.begin(), members.end(),
              [p](const std::vector<int>& list)
              { return std::find(list.begin(), list.end(), static_cast<int>(p)) != list.end(); });
            if (held)
            {
              ++checked;
              ++taken;
            }
          }
        }
      }
      membersBefore.clear();
      for (std::size_t c = 0; c < live; ++c)
      {
        membersBefore[patterns[c]].assign(members[c].begin(), members[c].end());
      }
    }
    EXPECT_EQ(pipeline.Errors->Count, 0) << pipeline.Errors->LastMessage;
  }
  std::printf("points of vanished clusters a live cluster holds: %d, the fading pattern's %d, "
              "the live pattern's %d\n",
    checked, taken, kept);
  EXPECT_GT(taken, 20) << "no fading pattern met a live cluster: the test saw nothing";
}

// Where highlights merge, the merged cluster continues the pattern nearest its new centre,
// which glides there, and the others fade out in place (toon::ProjectorCoherence::Inherit).
// Along the cow's camera and light orbits, at every merge (tracks end with most of their
// points in a cluster of an older track, the patterns whole the frame before): the merged
// cluster's pattern starts from one of the merging patterns and moves at most half the way
// to the merged cluster's centre, and the others fade out exactly where they were.
// Before, the oldest track's pattern leapt to within a quarter of its size of that centre,
// and the other's faded out under the merged cluster's points, unseen.
TEST(TemporalCoherence, AMergedPatternGlidesInsteadOfLeaping)
{
  vtkSmartPointer<vtkPolyData> mesh = toontest::LoadRealMesh("cow");
  ASSERT_TRUE(mesh);
  using Point = std::array<double, 3>;
  const auto distance = [](const Point& a, const Point& b)
  {
    return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
      (a[2] - b[2]) * (a[2] - b[2]));
  };
  struct Frame
  {
    std::map<int, Point> Patterns;           // whole patterns of live clusters, by track
    std::map<int, std::vector<int>> Members; // live clusters' points, by track
    std::map<int, Point> Centers;            // live clusters' centres, by track
    std::map<int, Point> Fading;             // fading patterns, by track
  };
  const auto read = [](vtkPolyData* out, vtkIdType live)
  {
    Frame frame;
    vtkFieldData* fd = out->GetFieldData();
    const std::vector<int> tracks = Ints(out, "HighlightProjectorTrackId");
    const std::vector<int> clusterTracks = Ints(out, "HighlightTrackId");
    const std::vector<std::vector<int>> members = Members(out);
    vtkDataArray* centers = fd->GetArray("HighlightProjectorCenter");
    vtkDataArray* clusterCenters = fd->GetArray("HighlightCenter");
    vtkDataArray* opacity = fd->GetArray("HighlightPatternOpacity");
    for (std::size_t j = 0; j < tracks.size(); ++j)
    {
      const auto id = static_cast<vtkIdType>(j);
      Point center;
      centers->GetTuple(id, center.data());
      if (id >= live)
      {
        frame.Fading[tracks[j]] = center;
      }
      else if (opacity->GetTuple1(id) >= 1.0)
      {
        frame.Patterns[tracks[j]] = center;
      }
    }
    for (std::size_t c = 0; c < clusterTracks.size(); ++c)
    {
      frame.Members[clusterTracks[c]] = members[c];
      clusterCenters->GetTuple(static_cast<vtkIdType>(c), frame.Centers[clusterTracks[c]].data());
    }
    return frame;
  };
  int merges = 0;
  for (const bool orbit : { true, false })
  {
    for (const int mode :
      { vtkHighlightProjectorFilter::OBB, vtkHighlightProjectorFilter::MinRectangle })
    {
      Pipeline pipeline(mesh, mode);
      vtkLightCollection* lights = pipeline.View.Renderer->GetLights();
      lights->InitTraversal();
      vtkLight* light = lights->GetNextItem();
      ASSERT_NE(light, nullptr);
      Frame before;
      for (int f = 0; f < 60; ++f)
      {
        if (!orbit)
        {
          const double turn = 7.5 * f * M_PI / 180.0;
          light->SetPosition(std::cos(turn), std::sin(turn), 1.0);
        }
        vtkPolyData* out = pipeline.Step(f == 0 || !orbit ? 0.0 : 2.0);
        Frame now = read(out, pipeline.Clusters->GetNumberOfClusters());
        for (const auto& cluster : now.Members)
        {
          const int t = cluster.first;
          std::vector<int> sources = { t }; // its pattern, and those of the tracks it took in
          for (const auto& ended : before.Patterns)
          {
            const int u = ended.first;
            const std::vector<int>& was = before.Members[u];
            const auto inside = std::count_if(was.begin(), was.end(),
              [&](int p) {
                return std::find(cluster.second.begin(), cluster.second.end(), p) !=
                  cluster.second.end();
              });
            if (u > t && now.Members.count(u) == 0 && 2 * inside > static_cast<long>(was.size()))
            {
              sources.push_back(u);
            }
          }
          if (sources.size() == 1 || before.Patterns.count(t) == 0 || now.Patterns.count(t) == 0)
          {
            continue; // no merge into an older track, or a pattern not whole
          }
          ++merges;
          const std::string where = std::string(orbit ? "orbit" : "light orbit") + ", mode " +
            std::to_string(mode) + ", frame " + std::to_string(f) + ": into track " +
            std::to_string(t) + " merged " + std::to_string(sources.size() - 1);
          const Point& drawn = now.Patterns[t];
          const Point& centre = now.Centers[t];
          std::vector<Point> fading; // where the merged tracks' patterns fade
          for (std::size_t k = 1; k < sources.size(); ++k)
          {
            ASSERT_EQ(now.Fading.count(sources[k]), 1U) << where;
            fading.push_back(now.Fading[sources[k]]);
          }
          std::sort(fading.begin(), fading.end());
          bool glides = false;
          for (const int from : sources)
          {
            const Point& start = before.Patterns[from];
            if (distance(drawn, start) <= 0.5 * distance(centre, start) + 1e-12)
            {
              glides = true;
              // The others fade out where they were (under the ended tracks' ids).
              std::vector<Point> others;
              for (const int other : sources)
              {
                if (other != from)
                {
                  others.push_back(before.Patterns[other]);
                }
              }
              std::sort(others.begin(), others.end());
              EXPECT_EQ(fading, others) << where;
            }
          }
          EXPECT_TRUE(glides) << where << ": the merged pattern leapt "
                              << distance(drawn, before.Patterns[t]) << " from its own, "
                              << distance(drawn, centre) << " from the merged centre";
        }
        before = std::move(now);
      }
      EXPECT_EQ(pipeline.Errors->Count, 0) << pipeline.Errors->LastMessage;
    }
  }
  std::printf("%d merges of whole patterns\n", merges);
  EXPECT_GT(merges, 3) << "the orbits saw too few merges";
}

// SplitElongated across merges: a merged cluster that continues another track's pattern
// continues that pattern's pieces (their count and places, kept per track, trade with the
// states). Along the cow's 2-degree orbit a split pattern passes to another track once;
// it keeps its piece count there (without the trade it took the other track's memory and
// changed it), and each piece moves no more than the unsplit pattern does (the same orbit,
// SplitElongated off) plus half its half-width.
TEST(TemporalCoherence, SplitPiecesFollowTheirPatternAcrossMerges)
{
  vtkSmartPointer<vtkPolyData> mesh = toontest::LoadRealMesh("cow");
  ASSERT_TRUE(mesh);
  Pipeline pipeline(mesh, vtkHighlightProjectorFilter::MinRectangle);
  Pipeline whole(mesh, vtkHighlightProjectorFilter::MinRectangle);
  for (Pipeline* p : { &pipeline, &whole })
  {
    p->Projectors->SetSplitElongated(p == &pipeline);
    p->Projectors->SetSplitAspect(1.5);
  }
  std::map<int, WholePattern> before = WholePatterns(pipeline.Run());
  std::map<int, WholePattern> wholeBefore = WholePatterns(whole.Run());
  int handed = 0;
  for (int f = 0; f < 60; ++f)
  {
    std::map<int, WholePattern> now = WholePatterns(pipeline.Step(2.0));
    std::map<int, WholePattern> wholeNow = WholePatterns(whole.Step(2.0));
    for (const auto& entry : now)
    {
      const auto last = before.find(entry.first);
      const auto own = wholeNow.find(entry.first);
      const auto ownBefore = wholeBefore.find(entry.first);
      if (last == before.end() || own == wholeNow.end() || ownBefore == wholeBefore.end() ||
        last->second.Track == entry.second.Track || last->second.Pieces.size() < 2)
      {
        continue; // not a split pattern handed to another track
      }
      ++handed;
      const std::vector<std::array<double, 4>>& pieces = entry.second.Pieces;
      ASSERT_EQ(pieces.size(), last->second.Pieces.size())
        << "pattern " << entry.first << " frame " << f << ": the piece count changed";
      const double moved = CenterDistance(own->second.Pieces[0], ownBefore->second.Pieces[0]);
      for (std::size_t k = 0; k < pieces.size(); ++k)
      {
        EXPECT_LE(CenterDistance(last->second.Pieces[k], pieces[k]), moved + 0.5 * pieces[k][3])
          << "pattern " << entry.first << " piece " << k << " frame " << f << ", track "
          << last->second.Track << " -> " << entry.second.Track;
      }
    }
    before = std::move(now);
    wholeBefore = std::move(wholeNow);
  }
  EXPECT_GT(handed, 0) << "no merge of a split pattern: the test saw nothing";
  EXPECT_EQ(pipeline.Errors->Count + whole.Errors->Count, 0) << pipeline.Errors->LastMessage;
}
