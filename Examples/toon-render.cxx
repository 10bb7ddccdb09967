// SPDX-License-Identifier: BSD-3-Clause
// toon-render: a cartoon picture or animation of a mesh in one command.
#include "ToonScene.h"
#include "vtkHighlightClusterFilter.h"
#include "vtkHighlightProjectorFilter.h"
#include "vtkToonPolyDataMapper.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkFFMPEGWriter.h"
#include "vtkFieldData.h"
#include "vtkImageAppend.h"
#include "vtkImageData.h"
#include "vtkImageShrink3D.h"
#include "vtkLight.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkTransform.h"
#include "vtkWindowToImageFilter.h"
#include "vtksys/SystemTools.hxx"

#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <iterator>
#include <string>
#include <vector>

namespace
{
constexpr int UsageError = 2;

const char* const Usage = R"(usage: toon-render [MESH] [options]

Renders MESH (OFF, PLY, OBJ, STL, VTP, VTU or VTK; default: the built-in subdivided sphere) with
toon tones and pattern highlights, as a PNG or as the frames of an orbit.

output:
  --out FILE.png              the picture (default: toon.png)
  --size WxH                  image size in pixels (default: 600x600)
  --stats                     print the cluster and projector table and per-stage milliseconds
look:
  --pattern NAME|FILE.png     star, sparkle, cross, streak, ring, dots, or a PNG with alpha
                              (default: star)
  --tones N                   flat diffuse tones, 1..16 (default: {tones})
  --light X,Y,Z[,1]           a light; repeatable, at most 8. X,Y,Z: directional, the
                              direction towards the light in the camera's frame (x right,
                              y up, z towards the viewer), a camera light that follows the
                              view; X,Y,Z,1: positional, at that world point
                              (default: one directional light from -1,1,2)
  --camera AZ,EL,ZOOM         camera azimuth and elevation in degrees and zoom around the
                              mesh (default: 0,0,1)
  --thresholds B,S            bright and specular thresholds, B < S (default: {thresholds})
  --material KA,KD,KS,N       the actor's vtkProperty: ambient, diffuse, specular, specular
                              power (default: VTK's, {material})
  --mask vertex|fragment      highlight mask: per-vertex labels (the paper) or Eq. (1) per
                              fragment (default: {mask})
  --outline                   draw silhouettes
  --softness S                the highlight's and the tones' edges from hard (0) to a soft
                              ramp (1), antialiased above 0 (default: {softness})
method:
  --search exhaustive|randomized|exact   cluster search (default: {search})
  --sample-fraction F         randomized: share of vertices sampled, (0, 1] (default: {fraction})
  --up obb|pca|minrect|curvature   projector up vector (default: {up})
  --fit contain|cover|screen|world   how the pattern is sized: inside the highlight on its
                              minor extent, covering the whole cluster (the paper), a size
                              in pixels or in world units (default: {fit})
  --pattern-size S            --fit screen: pixels across; --fit world: units across, > 0
                              (default: {patternsize})
  --clip-pattern              clip the pattern to the highlight mask (the paper; default:
                              the whole pattern is drawn over the highlight)
  --min-pattern-size PX       contain, cover: at least PX pixels across, >= 0
                              (default: {minpattern})
  --min-support S             a pattern drawn whole only where the surface covers S of its
                              central disc, in [0, 1]; 0: everywhere (default: {support})
  --support-shift F           a pattern short of that support may move by up to F of its
                              width to where the surface holds it, in [0, 0.125]; 0: it
                              stays at the highlight's centre (default: {shift})
  --view-facing F             turn the projectors from the highlights' normals (0, the
                              paper) toward the view (1), in [0, 1] (default: {facing})
  --min-cluster N             no pattern on highlights of fewer than N vertices, >= 1
                              (default: {mincluster})
  --max-patterns N            at most N patterns, the strongest highlights' (default: no
                              limit)
  --pattern-spacing S         no pattern closer to a stronger one than S times their
                              half-sizes, >= 0; 0: patterns may overlap (default: {spacing})
  --min-cluster-area PX       no pattern on highlights smaller than PX pixels on screen,
                              >= 0 (default: {minarea})
  --merge D                   one pattern for highlights whose centres are closer than D
                              (world units, chained), >= 0; 0: off (default: {merge})
  --smooth-normals K          group the highlights on normals averaged over K rings, 0..32:
                              a noisy scan's specks become one highlight (default: {smooth})
  --split N[,A]               up to N patterns along a highlight at least A patterns long
                              (A >= 1, default {aspect}), N in 1..64; 1: one pattern per
                              highlight (default: {split})
artist controls (on every pattern, after placement and smoothing):
  --pattern-offset DX,DY      move along the projector's right and up, in pattern half-sizes
  --pattern-rotate DEG        turn counter-clockwise about the projector's axis
  --pattern-scale SX[,SY]     scale the width and height, > 0
  --pattern-squash S          1 + S wider and as much flatter (area kept), in (-1, 1)
animation (frame coherence stays on from frame to frame):
  --orbit N                   N frames of a camera orbit
  --light-orbit N             N frames of the light(s) circling the view axis
  --step DEGREES              the turn per frame of either orbit, in (0, 360] (default:
                              360 / N, a whole turn)
  --out-dir DIR               where frames go (default: toon-frames), with contact-sheet.png
  --video FILE.mp4            also encode the frames as a video
  --no-tracking               place every frame's projectors afresh: no cluster tracking,
                              no smoothing, no fades (the paper)
  --compare                   render the animation with and without tracking (the second
                              run's frames in DIR/no-tracking) and write compare-sheet.png:
                              each pair of rows shows the same frames, with tracking on top
  --help                      this text
environment:
  TOONHIGHLIGHTS_HUGE_PAGES=0 do not run again with GLIBC_TUNABLES=glibc.malloc.hugetlb=1
                              (done where the kernel gives huge pages on request and
                              GLIBC_TUNABLES is unset: large meshes set up 2-3x faster)
)";

const char* const SearchNames[] = { "exhaustive", "randomized", "exact" };
const char* const UpNames[] = { "obb", "pca", "minrect", "curvature" };
const char* const MaskNames[] = { "vertex", "fragment" };
const char* const FitNames[] = { "cover", "contain", "screen", "world" };

int Fail(const std::string& message)
{
  std::cerr << "toon-render: " << message << "\n";
  return UsageError;
}

/// "a,b,c" into exactly `count` numbers (or, with `optional` > 0, that many more allowed).
bool ParseNumbers(
  const std::string& text, std::size_t count, std::vector<double>& out, std::size_t optional = 0)
{
  out.clear();
  std::size_t start = 0;
  while (start <= text.size())
  {
    const std::size_t comma = text.find(',', start);
    const std::string item =
      text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    char* end = nullptr;
    const double value = std::strtod(item.c_str(), &end);
    if (item.empty() || end != item.c_str() + item.size() || !std::isfinite(value))
    {
      return false;
    }
    out.push_back(value);
    if (comma == std::string::npos)
    {
      break;
    }
    start = comma + 1;
  }
  return out.size() >= count && out.size() <= count + optional;
}

/// The options. The look's defaults are the classes' own (and VTK's vtkProperty's), read
/// from fresh instances, so the tool cannot disagree with C++, Python or ParaView.
struct Options
{
  std::string Mesh;
  std::string Out = "toon.png";
  int Width = 600;
  int Height = 600;
  bool Stats = false;
  std::string Pattern = "star";
  int Tones = vtkNew<vtkToonPolyDataMapper>()->GetNumberOfTones();
  std::vector<std::vector<double>> Lights;
  double Azimuth = 0.0, Elevation = 0.0, Zoom = 1.0;
  double Bright = vtkNew<vtkHighlightClusterFilter>()->GetBrightThreshold();
  double Specular = vtkNew<vtkHighlightClusterFilter>()->GetSpecularThreshold();
  double Material[4];
  int Mask = vtkNew<vtkToonPolyDataMapper>()->GetMaskMode();
  bool Outline = false;
  double Softness = vtkNew<vtkToonPolyDataMapper>()->GetSoftness();
  int Search = vtkNew<vtkHighlightClusterFilter>()->GetSearchMode();
  double SampleFraction = vtkNew<vtkHighlightClusterFilter>()->GetSampleFraction();
  int Up = vtkNew<vtkHighlightProjectorFilter>()->GetUpVectorMode();
  int Fit = vtkNew<vtkHighlightProjectorFilter>()->GetPatternFit();
  double PatternSize = vtkNew<vtkHighlightProjectorFilter>()->GetPatternSize();
  bool ClipPattern = vtkNew<vtkHighlightProjectorFilter>()->GetClipPatternToHighlight();
  double MinimumPatternSize = vtkNew<vtkHighlightProjectorFilter>()->GetMinimumPatternSize();
  double ViewFacing = vtkNew<vtkHighlightProjectorFilter>()->GetViewFacing();
  double MinimumPatternSupport = vtkNew<vtkHighlightProjectorFilter>()->GetMinimumPatternSupport();
  double SupportShift = vtkNew<vtkHighlightProjectorFilter>()->GetSupportShift();
  int MinimumCluster = vtkNew<vtkHighlightProjectorFilter>()->GetMinimumClusterSize();
  int MaximumPatterns = vtkNew<vtkHighlightProjectorFilter>()->GetMaximumPatterns();
  double PatternSpacing = vtkNew<vtkHighlightProjectorFilter>()->GetPatternSpacing();
  double MinimumClusterArea = vtkNew<vtkHighlightProjectorFilter>()->GetMinimumClusterArea();
  double MergeDistance = vtkNew<vtkHighlightProjectorFilter>()->GetMergeDistance();
  int NormalSmoothing = vtkNew<vtkHighlightClusterFilter>()->GetNormalSmoothing();
  int Split = 1; ///< MaximumSplit; 1: SplitElongated off
  double SplitAspect = vtkNew<vtkHighlightProjectorFilter>()->GetSplitAspect();
  std::array<double, 2> PatternOffset{ 0.0, 0.0 };
  double PatternRotation = 0.0;
  std::array<double, 2> PatternAxisScale{ 1.0, 1.0 };
  double PatternSquash = 0.0;
  int Orbit = 0;
  int LightOrbit = 0;
  std::string OutDir = "toon-frames";
  std::string Video;
  bool Tracking = vtkNew<vtkHighlightProjectorFilter>()->GetTemporalCoherence();
  bool Compare = false;
  double Step = 0.0; ///< degrees per frame; 0: a whole turn over the frames

  Options()
  {
    vtkNew<vtkProperty> property;
    const double material[4] = { property->GetAmbient(), property->GetDiffuse(),
      property->GetSpecular(), property->GetSpecularPower() };
    std::copy(material, material + 4, this->Material);
  }
};

std::string Number(double value)
{
  char text[32];
  std::snprintf(text, sizeof(text), "%g", value);
  return text;
}

/// The usage text with the defaults filled in.
std::string UsageText()
{
  const Options o;
  std::string text = Usage;
  const std::pair<const char*, std::string> values[] = { { "{tones}", Number(o.Tones) },
    { "{thresholds}", Number(o.Bright) + "," + Number(o.Specular) },
    { "{material}",
      Number(o.Material[0]) + "," + Number(o.Material[1]) + "," + Number(o.Material[2]) + "," +
        Number(o.Material[3]) },
    { "{mask}", MaskNames[o.Mask] }, { "{search}", SearchNames[o.Search] },
    { "{fraction}", Number(o.SampleFraction) }, { "{up}", UpNames[o.Up] },
    { "{fit}", FitNames[o.Fit] }, { "{patternsize}", Number(o.PatternSize) },
    { "{softness}", Number(o.Softness) }, { "{minpattern}", Number(o.MinimumPatternSize) },
    { "{facing}", Number(o.ViewFacing) }, { "{support}", Number(o.MinimumPatternSupport) },
    { "{shift}", Number(o.SupportShift) }, { "{mincluster}", Number(o.MinimumCluster) },
    { "{spacing}", Number(o.PatternSpacing) }, { "{minarea}", Number(o.MinimumClusterArea) },
    { "{merge}", Number(o.MergeDistance) }, { "{smooth}", Number(o.NormalSmoothing) },
    { "{split}", Number(o.Split) }, { "{aspect}", Number(o.SplitAspect) } };
  for (const auto& value : values)
  {
    const std::size_t at = text.find(value.first);
    text.replace(at, std::string(value.first).size(), value.second);
  }
  return text;
}

/// The index of `text` in `names`, or -1.
int Pick(const std::string* text, std::initializer_list<const char*> names)
{
  int index = 0;
  for (const char* name : names)
  {
    if (text && *text == name)
    {
      return index;
    }
    ++index;
  }
  return -1;
}

/// Parses argv into `options`; returns an error message, empty when all is well, or "help".
std::string Parse(int argc, char* argv[], Options& o)
{
  toonscene::CommandLine line;
  std::string problem = toonscene::ParseCommandLine(argc, argv,
    { "--out", "--size", "--pattern", "--tones", "--light", "--camera", "--thresholds",
      "--material", "--mask", "--search", "--sample-fraction", "--up", "--orbit", "--light-orbit",
      "--out-dir", "--video", "--step", "--fit", "--pattern-size", "--min-pattern-size",
      "--view-facing", "--min-cluster", "--max-patterns", "--pattern-spacing", "--softness",
      "--min-cluster-area", "--min-support", "--support-shift", "--merge", "--smooth-normals",
      "--split", "--pattern-offset", "--pattern-rotate", "--pattern-scale", "--pattern-squash" },
    { "--help", "-h", "--stats", "--outline", "--no-tracking", "--compare", "--clip-pattern" },
    line);
  if (line.Flags.count("--help") || line.Flags.count("-h"))
  {
    return "help";
  }
  if (!problem.empty())
  {
    return problem;
  }
  if (line.Positional.size() > 1)
  {
    return "unknown option or extra argument '" + line.Positional[1] + "' (see --help)";
  }
  if (!line.Positional.empty())
  {
    o.Mesh = line.Positional[0];
  }
  o.Stats = line.Flags.count("--stats") > 0;
  o.Outline = line.Flags.count("--outline") > 0;
  o.Tracking = o.Tracking && line.Flags.count("--no-tracking") == 0;
  o.Compare = line.Flags.count("--compare") > 0;
  o.ClipPattern = o.ClipPattern || line.Flags.count("--clip-pattern") > 0;
  std::vector<double> numbers;
  if (const std::string* text = line.Last("--out"))
  {
    if (text->empty())
      return "--out needs a file name";
    o.Out = *text;
  }
  if (const std::string* text = line.Last("--size"))
  {
    int w = 0, h = 0;
    char tail = 0;
    if (std::sscanf(text->c_str(), "%dx%d%c", &w, &h, &tail) != 2 || w < 16 || h < 16 || w > 8192 ||
      h > 8192)
      return "--size must be WxH with 16 <= W, H <= 8192";
    o.Width = w;
    o.Height = h;
  }
  if (const std::string* text = line.Last("--pattern"))
  {
    if (text->empty())
      return "--pattern needs a name or a PNG file";
    o.Pattern = *text;
  }
  if (const std::string* text = line.Last("--tones"))
  {
    if (!ParseNumbers(*text, 1, numbers) || numbers[0] != std::floor(numbers[0]) ||
      numbers[0] < 1 || numbers[0] > 16)
      return "--tones must be an integer in 1..16";
    o.Tones = static_cast<int>(numbers[0]);
  }
  for (const std::string& text : line.Values["--light"])
  {
    if (!ParseNumbers(text, 3, numbers, 1) || (numbers.size() == 4 && numbers[3] != 1.0) ||
      (numbers.size() == 3 && numbers[0] == 0 && numbers[1] == 0 && numbers[2] == 0))
      return "--light must be X,Y,Z (a non-zero direction) or X,Y,Z,1 (a position)";
    if (o.Lights.size() == vtkHighlightClusterFilter::MaximumLights)
      return "--light: at most " + std::to_string(vtkHighlightClusterFilter::MaximumLights) +
        " lights";
    o.Lights.push_back(numbers);
  }
  if (const std::string* text = line.Last("--camera"))
  {
    if (!ParseNumbers(*text, 3, numbers) || !(numbers[2] > 0.0))
      return "--camera must be AZIMUTH,ELEVATION,ZOOM with ZOOM > 0";
    o.Azimuth = numbers[0];
    o.Elevation = numbers[1];
    o.Zoom = numbers[2];
  }
  if (const std::string* text = line.Last("--thresholds"))
  {
    if (!ParseNumbers(*text, 2, numbers) || !(numbers[0] < numbers[1]))
      return "--thresholds must be BRIGHT,SPECULAR with BRIGHT < SPECULAR";
    o.Bright = numbers[0];
    o.Specular = numbers[1];
  }
  if (const std::string* text = line.Last("--material"))
  {
    if (!ParseNumbers(*text, 4, numbers) ||
      std::any_of(numbers.begin(), numbers.end(), [](double v) { return v < 0.0; }))
      return "--material must be KA,KD,KS,N, all >= 0";
    std::copy(numbers.begin(), numbers.end(), o.Material);
  }
  if (const std::string* text = line.Last("--mask"))
  {
    if ((o.Mask = Pick(text, { "vertex", "fragment" })) < 0)
      return "--mask must be vertex or fragment";
  }
  if (const std::string* text = line.Last("--search"))
  {
    if ((o.Search = Pick(text, { "exhaustive", "randomized", "exact" })) < 0)
      return "--search must be exhaustive, randomized or exact";
  }
  if (const std::string* text = line.Last("--sample-fraction"))
  {
    if (!ParseNumbers(*text, 1, numbers) || !(numbers[0] > 0.0 && numbers[0] <= 1.0))
      return "--sample-fraction must be a number in (0, 1]";
    o.SampleFraction = numbers[0];
  }
  if (const std::string* text = line.Last("--up"))
  {
    if ((o.Up = Pick(text, { "obb", "pca", "minrect", "curvature" })) < 0)
      return "--up must be obb, pca, minrect or curvature";
  }
  if (const std::string* text = line.Last("--fit"))
  {
    if ((o.Fit = Pick(text, { "cover", "contain", "screen", "world" })) < 0)
      return "--fit must be contain, cover, screen or world";
  }
  if (const std::string* text = line.Last("--pattern-size"))
  {
    if (!ParseNumbers(*text, 1, numbers) || !(numbers[0] > 0.0))
      return "--pattern-size must be a number > 0";
    o.PatternSize = numbers[0];
  }
  if (const std::string* text = line.Last("--min-pattern-size"))
  {
    if (!ParseNumbers(*text, 1, numbers) || !(numbers[0] >= 0.0))
      return "--min-pattern-size must be a number of pixels >= 0";
    o.MinimumPatternSize = numbers[0];
  }
  if (const std::string* text = line.Last("--softness"))
  {
    if (!ParseNumbers(*text, 1, numbers) || !(numbers[0] >= 0.0 && numbers[0] <= 1.0))
      return "--softness must be a number in [0, 1]";
    o.Softness = numbers[0];
  }
  if (const std::string* text = line.Last("--view-facing"))
  {
    if (!ParseNumbers(*text, 1, numbers) || !(numbers[0] >= 0.0 && numbers[0] <= 1.0))
      return "--view-facing must be a number in [0, 1]";
    o.ViewFacing = numbers[0];
  }
  for (const char* option : { "--min-cluster", "--max-patterns" })
  {
    if (const std::string* text = line.Last(option))
    {
      const bool minimum = std::string(option) == "--min-cluster";
      if (!ParseNumbers(*text, 1, numbers) || numbers[0] != std::floor(numbers[0]) ||
        numbers[0] < (minimum ? 1 : 0) || numbers[0] > 1e9)
        return std::string(option) +
          (minimum ? " must be an integer >= 1" : " must be an integer >= 0");
      (minimum ? o.MinimumCluster : o.MaximumPatterns) = static_cast<int>(numbers[0]);
    }
  }
  if (const std::string* text = line.Last("--pattern-spacing"))
  {
    if (!ParseNumbers(*text, 1, numbers) || !(numbers[0] >= 0.0))
      return "--pattern-spacing must be a number >= 0";
    o.PatternSpacing = numbers[0];
  }
  if (const std::string* text = line.Last("--min-support"))
  {
    if (!ParseNumbers(*text, 1, numbers) || !(numbers[0] >= 0.0 && numbers[0] <= 1.0))
      return "--min-support must be a number in [0, 1]";
    o.MinimumPatternSupport = numbers[0];
  }
  if (const std::string* text = line.Last("--support-shift"))
  {
    if (!ParseNumbers(*text, 1, numbers) || !(numbers[0] >= 0.0 && numbers[0] <= 0.125))
      return "--support-shift must be a number in [0, 0.125]";
    o.SupportShift = numbers[0];
  }
  if (const std::string* text = line.Last("--min-cluster-area"))
  {
    if (!ParseNumbers(*text, 1, numbers) || !(numbers[0] >= 0.0))
      return "--min-cluster-area must be a number of pixels >= 0";
    o.MinimumClusterArea = numbers[0];
  }
  if (const std::string* text = line.Last("--merge"))
  {
    if (!ParseNumbers(*text, 1, numbers) || !(numbers[0] >= 0.0))
      return "--merge must be a distance >= 0";
    o.MergeDistance = numbers[0];
  }
  if (const std::string* text = line.Last("--smooth-normals"))
  {
    if (!ParseNumbers(*text, 1, numbers) || numbers[0] != std::floor(numbers[0]) ||
      numbers[0] < 0 || numbers[0] > 32)
      return "--smooth-normals must be an integer in 0..32";
    o.NormalSmoothing = static_cast<int>(numbers[0]);
  }
  if (const std::string* text = line.Last("--split"))
  {
    if (!ParseNumbers(*text, 1, numbers, 1) || numbers[0] != std::floor(numbers[0]) ||
      numbers[0] < 1 || numbers[0] > 64 || !(numbers.back() >= 1.0 || numbers.size() == 1))
      return "--split must be N or N,A with N an integer in 1..64 and A >= 1";
    o.Split = static_cast<int>(numbers[0]);
    o.SplitAspect = numbers.size() > 1 ? numbers[1] : o.SplitAspect;
  }
  if (const std::string* text = line.Last("--pattern-offset"))
  {
    if (!ParseNumbers(*text, 2, numbers))
      return "--pattern-offset must be DX,DY";
    o.PatternOffset = { numbers[0], numbers[1] };
  }
  if (const std::string* text = line.Last("--pattern-rotate"))
  {
    if (!ParseNumbers(*text, 1, numbers))
      return "--pattern-rotate must be a number of degrees";
    o.PatternRotation = numbers[0];
  }
  if (const std::string* text = line.Last("--pattern-scale"))
  {
    if (!ParseNumbers(*text, 1, numbers, 1) || !(numbers[0] > 0.0) || !(numbers.back() > 0.0))
      return "--pattern-scale must be SX or SX,SY, each > 0";
    o.PatternAxisScale = { numbers[0], numbers.back() };
  }
  if (const std::string* text = line.Last("--pattern-squash"))
  {
    if (!ParseNumbers(*text, 1, numbers) || !(numbers[0] > -1.0 && numbers[0] < 1.0))
      return "--pattern-squash must be a number in (-1, 1)";
    o.PatternSquash = numbers[0];
  }
  for (const char* option : { "--orbit", "--light-orbit" })
  {
    if (const std::string* text = line.Last(option))
    {
      if (!ParseNumbers(*text, 1, numbers) || numbers[0] != std::floor(numbers[0]) ||
        numbers[0] < 1 || numbers[0] > 10000)
        return std::string(option) + " must be a frame count in 1..10000";
      (std::string(option) == "--orbit" ? o.Orbit : o.LightOrbit) = static_cast<int>(numbers[0]);
    }
  }
  if (const std::string* text = line.Last("--out-dir"))
  {
    if (text->empty())
      return "--out-dir needs a folder";
    o.OutDir = *text;
  }
  if (const std::string* text = line.Last("--video"))
  {
    if (text->empty())
      return "--video needs a file name";
    o.Video = *text;
  }
  if (o.Orbit && o.LightOrbit)
    return "--orbit and --light-orbit cannot be combined";
  if (!o.Video.empty() && !o.Orbit && !o.LightOrbit)
    return "--video needs --orbit or --light-orbit";
  if (const std::string* text = line.Last("--step"))
  {
    std::vector<double> numbers;
    if (!ParseNumbers(*text, 1, numbers) || !(numbers[0] > 0.0 && numbers[0] <= 360.0))
      return "--step must be a number of degrees in (0, 360]";
    if (!o.Orbit && !o.LightOrbit)
      return "--step needs --orbit or --light-orbit";
    o.Step = numbers[0];
  }
  if (o.Compare && !o.Orbit && !o.LightOrbit)
    return "--compare needs --orbit or --light-orbit";
  if (o.Compare && !o.Tracking)
    return "--compare already renders without tracking: drop --no-tracking";
  return {};
}

void Progress(int done, int total)
{
  if (isatty(STDERR_FILENO))
  {
    const int width = 30;
    const int filled = width * done / total;
    std::fprintf(stderr, "\r[%s%s] %d/%d",
      std::string(static_cast<std::size_t>(filled), '#').c_str(),
      std::string(static_cast<std::size_t>(width - filled), ' ').c_str(), done, total);
    if (done == total)
    {
      std::fputc('\n', stderr);
    }
  }
  else
  {
    std::fprintf(stderr, "frame %d/%d\n", done, total);
  }
}

using Thumbnails = std::vector<vtkSmartPointer<vtkImageData>>;

/**
 * The thumbnails of one or more runs of the same frames, up to 8 per row, top to bottom:
 * frames 0-7 of each run (one row per run), then frames 8-15 of each run, and so on.
 */
vtkSmartPointer<vtkImageData> ContactSheet(const std::vector<const Thumbnails*>& runs)
{
  const int frames = static_cast<int>(runs.front()->size());
  const int columns = std::min(frames, 8);
  const int chunks = (frames + columns - 1) / columns;
  // VTK images grow upwards, so the first row is appended last.
  vtkNew<vtkImageAppend> sheet;
  sheet->SetAppendAxis(1);
  for (int r = chunks * static_cast<int>(runs.size()) - 1; r >= 0; --r)
  {
    const Thumbnails& run = *runs[static_cast<std::size_t>(r) % runs.size()];
    const int chunk = r / static_cast<int>(runs.size());
    vtkNew<vtkImageAppend> row;
    row->SetAppendAxis(0);
    for (int c = 0; c < columns; ++c)
    {
      row->AddInputData(run[static_cast<std::size_t>(std::min(chunk * columns + c, frames - 1))]);
    }
    row->Update();
    auto copy = vtkSmartPointer<vtkImageData>::New();
    copy->DeepCopy(row->GetOutput());
    sheet->AddInputData(copy);
  }
  sheet->Update();
  vtkSmartPointer<vtkImageData> image = sheet->GetOutput();
  return image;
}

double Milliseconds(std::chrono::steady_clock::time_point since)
{
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - since)
    .count();
}
}

int main(int argc, char* argv[])
{
  toonscene::UseHugePages(argv);        // a large mesh's first frame: a third of the time
  vtkObject::GlobalWarningDisplayOff(); // errors are reported here, one line each
  Options o;
  const std::string problem = Parse(argc, argv, o);
  if (problem == "help")
  {
    std::cout << UsageText();
    return 0;
  }
  if (!problem.empty())
  {
    return Fail(problem);
  }

  vtkNew<vtkToonPolyDataMapper> mapper;
  mapper->SetPattern(o.Pattern);
  if (!mapper->GetPatternLoaded())
  {
    return Fail("--pattern '" + o.Pattern + "': not a built-in pattern or a readable RGBA PNG");
  }
  vtkSmartPointer<vtkPolyData> mesh;
  if (o.Mesh.empty())
  {
    mesh = toonscene::MakeSphere();
  }
  else
  {
    std::string error;
    mesh = toonscene::ReadMesh(o.Mesh, &error);
    if (!mesh)
    {
      return Fail(error);
    }
    if (mesh->GetNumberOfPolys() + mesh->GetNumberOfStrips() == 0)
    {
      return Fail(o.Mesh + ": the mesh has no faces");
    }
  }
  const bool animated = o.Orbit > 0 || o.LightOrbit > 0;
  if (animated && !vtksys::SystemTools::MakeDirectory(o.OutDir))
  {
    return Fail(o.OutDir + ": cannot create the folder");
  }

  vtkSmartPointer<vtkCamera> camera = toonscene::MakeCamera(mesh, o.Azimuth, o.Elevation, o.Zoom);
  if (o.Lights.empty())
  {
    o.Lights.push_back({ -1.0, 1.0, 2.0 });
  }
  // The lights are the renderer's, which the cluster filter and the mapper both read.
  // Directional ones are camera lights, so they follow the view.
  std::vector<vtkSmartPointer<vtkLight>> directional;
  std::vector<std::array<double, 3>> directions; // in the camera's frame
  vtkNew<vtkRenderer> renderer;
  renderer->SetActiveCamera(camera);
  for (const std::vector<double>& spec : o.Lights)
  {
    auto light = vtkSmartPointer<vtkLight>::New();
    if (spec.size() == 4)
    {
      light->SetLightTypeToSceneLight();
      light->SetPositional(true);
      light->SetConeAngle(180.0);
      light->SetPosition(spec[0], spec[1], spec[2]);
      light->SetFocalPoint(camera->GetFocalPoint());
    }
    else
    {
      light->SetLightTypeToCameraLight();
      light->SetFocalPoint(0.0, 0.0, 0.0);
      directional.push_back(light);
      directions.push_back({ spec[0], spec[1], spec[2] });
    }
    renderer->AddLight(light);
  }
  auto turnLights = [&](double turn)
  {
    // The light orbit: the directional lights turned by `turn` degrees about the view axis.
    const double c = std::cos(vtkMath::RadiansFromDegrees(turn));
    const double s = std::sin(vtkMath::RadiansFromDegrees(turn));
    for (std::size_t l = 0; l < directional.size(); ++l)
    {
      const std::array<double, 3>& d = directions[l];
      directional[l]->SetPosition(c * d[0] - s * d[1], s * d[0] + c * d[1], d[2]);
    }
  };
  turnLights(0.0);

  vtkNew<vtkHighlightClusterFilter> clusters;
  vtkNew<toonscene::EventRecorder> errors;
  clusters->AddObserver(vtkCommand::ErrorEvent, errors);
  clusters->SetInputData(mesh);
  clusters->SetRenderer(renderer);
  clusters->SetBrightThreshold(o.Bright);
  clusters->SetSpecularThreshold(o.Specular);
  clusters->SetSearchMode(o.Search);
  clusters->SetSampleFraction(o.SampleFraction);
  vtkNew<vtkHighlightProjectorFilter> projectors;
  projectors->AddObserver(vtkCommand::ErrorEvent, errors);
  projectors->SetInputConnection(clusters->GetOutputPort());
  projectors->SetUpVectorMode(o.Up);
  projectors->SetPatternFit(o.Fit);
  projectors->SetPatternSize(o.PatternSize);
  projectors->SetClipPatternToHighlight(o.ClipPattern);
  projectors->SetMinimumPatternSize(o.MinimumPatternSize);
  projectors->SetViewFacing(o.ViewFacing);
  projectors->SetMinimumClusterSize(o.MinimumCluster);
  projectors->SetMaximumPatterns(o.MaximumPatterns);
  projectors->SetPatternSpacing(o.PatternSpacing);
  projectors->SetMinimumClusterArea(o.MinimumClusterArea);
  projectors->SetMinimumPatternSupport(o.MinimumPatternSupport);
  projectors->SetSupportShift(o.SupportShift);
  projectors->SetMergeDistance(o.MergeDistance);
  clusters->SetNormalSmoothing(o.NormalSmoothing);
  projectors->SetSplitElongated(o.Split > 1);
  projectors->SetMaximumSplit(o.Split);
  projectors->SetSplitAspect(o.SplitAspect);
  projectors->SetPatternOffset(o.PatternOffset.data());
  projectors->SetPatternRotation(o.PatternRotation);
  projectors->SetPatternAxisScale(o.PatternAxisScale.data());
  projectors->SetPatternSquash(o.PatternSquash);
  clusters->SetTrackClusters(o.Tracking);
  projectors->SetTemporalCoherence(o.Tracking);
  mapper->SetInputConnection(projectors->GetOutputPort());
  mapper->SetNumberOfTones(o.Tones);
  mapper->SetMaskMode(o.Mask);
  mapper->SetOutline(o.Outline);
  mapper->SetSoftness(o.Softness);

  renderer->SetBackground(0.16, 0.18, 0.25);
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);
  window->SetSize(o.Width, o.Height);
  window->AddRenderer(renderer);
  vtkNew<vtkActor> actor;
  actor->GetProperty()->SetDiffuseColor(0.95, 0.45, 0.2);
  actor->GetProperty()->SetAmbient(o.Material[0]);
  actor->GetProperty()->SetDiffuse(o.Material[1]);
  actor->GetProperty()->SetSpecular(o.Material[2]);
  actor->GetProperty()->SetSpecularPower(o.Material[3]);
  actor->SetMapper(mapper);
  clusters->SetProp3D(actor);
  renderer->AddActor(actor);

  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->ReadFrontBufferOff();
  grab->ShouldRerenderOff();

  double clusterMs = 0.0, projectorMs = 0.0, renderMs = 0.0;
  auto renderFrame = [&]()
  {
    auto start = std::chrono::steady_clock::now();
    clusters->Update();
    clusterMs = Milliseconds(start);
    start = std::chrono::steady_clock::now();
    projectors->Update();
    projectorMs = Milliseconds(start);
    start = std::chrono::steady_clock::now();
    renderer->ResetCameraClippingRange();
    window->Render();
    renderMs = Milliseconds(start);
    grab->Modified();
    grab->Update();
  };

  if (!animated)
  {
    renderFrame();
    if (projectors->GetOutput()->GetNumberOfPoints() != mesh->GetNumberOfPoints())
    {
      return Fail("the cluster or projector filter failed" +
        (errors->Count == 0 ? std::string() : ": " + errors->FirstLine()));
    }
    std::string error;
    if (!toonscene::WritePNGAtomically(grab->GetOutput(), o.Out, &error))
    {
      return Fail(error);
    }
  }
  else
  {
    const int frames = std::max(o.Orbit, o.LightOrbit);
    vtkNew<vtkCamera> start;
    start->DeepCopy(camera);
    // One run of the animation: its frames into `dir` (and the video), a thumbnail a
    // quarter of the size of each frame into `thumbnails`. Returns an error, empty if none.
    auto animate = [&](const std::string& dir, bool withVideo, Thumbnails& thumbnails)
    {
      vtkNew<vtkFFMPEGWriter> video;
      const std::string videoTemporary = o.Video + ".part.mp4";
      if (withVideo)
      {
        video->SetInputConnection(grab->GetOutputPort());
        video->SetFileName(videoTemporary.c_str());
        video->SetRate(24);
        video->SetBitRate(4000000);
        video->Start();
      }
      for (int f = 0; f < frames; ++f)
      {
        const double step = o.Step > 0.0 ? o.Step : 360.0 / frames;
        if (o.Orbit)
        {
          camera->Azimuth(f == 0 ? 0.0 : step);
          camera->OrthogonalizeViewUp();
        }
        else
        {
          turnLights(step * f);
        }
        renderFrame();
        char name[32];
        std::snprintf(name, sizeof(name), "frame-%04d.png", f);
        std::string error;
        if (!toonscene::WritePNGAtomically(grab->GetOutput(), dir + "/" + name, &error))
        {
          return error;
        }
        if (withVideo)
        {
          video->Write();
        }
        vtkNew<vtkImageShrink3D> small;
        small->SetInputData(grab->GetOutput());
        small->SetShrinkFactors(4, 4, 1);
        small->AveragingOn();
        small->Update();
        auto thumbnail = vtkSmartPointer<vtkImageData>::New();
        thumbnail->DeepCopy(small->GetOutput());
        thumbnails.push_back(thumbnail);
        Progress(f + 1, frames);
      }
      if (withVideo)
      {
        video->End();
        if (video->GetError() || std::rename(videoTemporary.c_str(), o.Video.c_str()) != 0)
        {
          std::remove(videoTemporary.c_str());
          return o.Video + ": cannot write the video";
        }
      }
      return std::string();
    };
    Thumbnails tracked;
    std::string error = animate(o.OutDir, !o.Video.empty(), tracked);
    const std::string sheetFile = o.OutDir + "/contact-sheet.png";
    if (!error.empty() ||
      !toonscene::WritePNGAtomically(ContactSheet({ &tracked }), sheetFile, &error))
    {
      return Fail(error);
    }
    std::printf("%d frames in %s, contact sheet %s\n", frames, o.OutDir.c_str(), sheetFile.c_str());
    if (!o.Video.empty())
    {
      std::printf("video %s\n", o.Video.c_str());
    }
    if (o.Compare)
    {
      // The same animation from the same start, every projector placed afresh.
      camera->DeepCopy(start);
      turnLights(0.0);
      clusters->TrackClustersOff();
      clusters->ResetTracking();
      projectors->TemporalCoherenceOff();
      const std::string plainDir = o.OutDir + "/no-tracking";
      if (!vtksys::SystemTools::MakeDirectory(plainDir))
      {
        return Fail(plainDir + ": cannot create the folder");
      }
      Thumbnails plain;
      error = animate(plainDir, false, plain);
      const std::string compareFile = o.OutDir + "/compare-sheet.png";
      if (!error.empty() ||
        !toonscene::WritePNGAtomically(ContactSheet({ &tracked, &plain }), compareFile, &error))
      {
        return Fail(error);
      }
      std::printf(
        "without tracking: frames in %s, comparison %s\n", plainDir.c_str(), compareFile.c_str());
    }
  }

  if (o.Stats)
  {
    vtkFieldData* fd = projectors->GetOutput()->GetFieldData();
    vtkDataArray* count = fd->GetArray("HighlightVertexCount");
    vtkDataArray* center = fd->GetArray("HighlightCenter");
    vtkDataArray* up = fd->GetArray("HighlightProjectorUp");
    vtkDataArray* light = fd->GetArray("HighlightLightIndex");
    std::printf("%lld points, %lld shaded, %lld clusters\n",
      static_cast<long long>(mesh->GetNumberOfPoints()),
      static_cast<long long>(clusters->GetNumberOfShadedPoints()),
      static_cast<long long>(clusters->GetNumberOfClusters()));
    std::printf("%7s %5s %9s %33s %27s\n", "cluster", "light", "vertices", "center", "up");
    for (vtkIdType c = 0; c < clusters->GetNumberOfClusters(); ++c)
    {
      double p[3], u[3];
      center->GetTuple(c, p);
      up->GetTuple(c, u);
      std::printf("%7lld %5d %9d %10.4g %10.4g %10.4g   %8.4f %8.4f %8.4f\n",
        static_cast<long long>(c), static_cast<int>(light->GetTuple1(c)),
        static_cast<int>(count->GetTuple1(c)), p[0], p[1], p[2], u[0], u[1], u[2]);
    }
    std::printf("last frame: clusters %.2f ms, projectors %.2f ms, render %.2f ms\n", clusterMs,
      projectorMs, renderMs);
    const char* tunables = std::getenv("GLIBC_TUNABLES");
    std::printf(
      "memory: GLIBC_TUNABLES %s%s\n", tunables ? "=" : "unset", tunables ? tunables : "");
  }
  if (!animated)
  {
    std::printf("wrote %s\n", o.Out.c_str());
  }
  return 0;
}
