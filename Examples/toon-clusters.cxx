// SPDX-License-Identifier: BSD-3-Clause
// toon-clusters: reads a mesh (or uses the built-in sphere), finds its highlight clusters and
// their projectors for the default camera and light, prints both tables and writes the
// labelled mesh.
#include "ToonScene.h"
#include "vtkHighlightClusterFilter.h"
#include "vtkHighlightProjectorFilter.h"

#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkLight.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkRenderer.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <iterator>
#include <string>

namespace
{
constexpr int UsageError = 2;

const char* const Usage = R"(usage: toon-clusters [MESH] [options]

Finds the highlight clusters of MESH (OFF, PLY, OBJ, STL, VTP, VTU or VTK; default: the
built-in subdivided sphere) for the default camera (looking down -z at the mesh), key
light (directional, from the upper left) and VTK's default material, and places a texture projector on each; prints
the cluster and projector tables and writes the mesh with its ToonIntensity, ToonLabel and
HighlightClusterId arrays and the cluster and projector field data.

options:
  --out FILE.vtp            output mesh (default: toon-clusters.vtp)
  --search MODE             exhaustive, randomized or exact (default: exhaustive)
  --sample-fraction F       randomized: share of vertices sampled, in (0, 1] (default: 0.05)
  --thresholds B,S          bright and specular thresholds, B < S (default: {thresholds})
  --headlight               light from the camera instead of the key light
  --up MODE                 projector up vector: obb, pca, minrect or curvature (default: obb)
  --projection MODE         projector frustum: orthographic or perspective (default: orthographic)
  --help                    this text
)";

int Fail(const std::string& message)
{
  std::cerr << "toon-clusters: " << message << "\n";
  return UsageError;
}

bool ParseDouble(const std::string& text, double& value)
{
  char* end = nullptr;
  value = std::strtod(text.c_str(), &end);
  return !text.empty() && end == text.c_str() + text.size();
}
}

int main(int argc, char* argv[])
{
  toonscene::UseHugePages(argv);        // a large mesh's first frame: a third of the time
  vtkObject::GlobalWarningDisplayOff(); // errors are reported here, one line each
  std::string meshFile;
  std::string outFile = "toon-clusters.vtp";
  vtkNew<vtkHighlightClusterFilter> filter;
  vtkNew<vtkHighlightProjectorFilter> projectors;
  toonscene::CommandLine line;
  const std::string problem = toonscene::ParseCommandLine(argc, argv,
    { "--out", "--search", "--sample-fraction", "--thresholds", "--up", "--projection" },
    { "--help", "-h", "--headlight" }, line);
  if (line.Flags.count("--help") || line.Flags.count("-h"))
  {
    std::string text = Usage;
    vtkNew<vtkHighlightClusterFilter> defaults;
    char thresholds[64];
    std::snprintf(thresholds, sizeof(thresholds), "%g,%g", defaults->GetBrightThreshold(),
      defaults->GetSpecularThreshold());
    text.replace(text.find("{thresholds}"), 12, thresholds);
    std::cout << text;
    return 0;
  }
  if (!problem.empty())
  {
    return Fail(problem);
  }
  if (line.Positional.size() > 1)
  {
    return Fail("unknown option or extra argument '" + line.Positional[1] + "' (see --help)");
  }
  if (!line.Positional.empty())
  {
    meshFile = line.Positional[0];
  }
  const bool headlight = line.Flags.count("--headlight") > 0;
  if (const std::string* text = line.Last("--out"))
  {
    if (text->empty())
    {
      return Fail("--out needs a file name");
    }
    outFile = *text;
  }
  if (const std::string* text = line.Last("--search"))
  {
    const char* const modes[] = { "exhaustive", "randomized", "exact" };
    const auto* mode = std::find(std::begin(modes), std::end(modes), *text);
    if (mode == std::end(modes))
    {
      return Fail("--search must be exhaustive, randomized or exact");
    }
    filter->SetSearchMode(static_cast<int>(mode - std::begin(modes)));
  }
  if (const std::string* text = line.Last("--sample-fraction"))
  {
    double fraction = 0.0;
    if (!ParseDouble(*text, fraction) || !(fraction > 0.0 && fraction <= 1.0))
    {
      return Fail("--sample-fraction must be a number in (0, 1]");
    }
    filter->SetSampleFraction(fraction);
  }
  if (const std::string* text = line.Last("--thresholds"))
  {
    double bright = 0.0;
    double specular = 0.0;
    const std::size_t comma = text->find(',');
    if (comma == std::string::npos || !ParseDouble(text->substr(0, comma), bright) ||
      !ParseDouble(text->substr(comma + 1), specular) || !(bright < specular))
    {
      return Fail("--thresholds must be BRIGHT,SPECULAR with BRIGHT < SPECULAR");
    }
    filter->SetBrightThreshold(bright);
    filter->SetSpecularThreshold(specular);
  }
  if (const std::string* text = line.Last("--up"))
  {
    const char* const modes[] = { "obb", "pca", "minrect", "curvature" };
    const auto* mode = std::find(std::begin(modes), std::end(modes), *text);
    if (mode == std::end(modes))
    {
      return Fail("--up must be obb, pca, minrect or curvature");
    }
    projectors->SetUpVectorMode(static_cast<int>(mode - std::begin(modes)));
  }
  if (const std::string* text = line.Last("--projection"))
  {
    if (*text != "orthographic" && *text != "perspective")
    {
      return Fail("--projection must be orthographic or perspective");
    }
    projectors->SetProjectionMode(*text == "orthographic"
        ? vtkHighlightProjectorFilter::Orthographic
        : vtkHighlightProjectorFilter::Perspective);
  }

  vtkSmartPointer<vtkPolyData> mesh;
  if (meshFile.empty())
  {
    mesh = toonscene::MakeSphere();
  }
  else
  {
    std::string error;
    mesh = toonscene::ReadMesh(meshFile, &error);
    if (!mesh)
    {
      return Fail(error);
    }
    if (mesh->GetNumberOfPolys() + mesh->GetNumberOfStrips() == 0)
    {
      return Fail(meshFile + ": the mesh has no faces");
    }
  }

  vtkSmartPointer<vtkCamera> camera = toonscene::MakeCamera(mesh);
  vtkSmartPointer<vtkLight> light = toonscene::MakeKeyLight();
  // The view as a renderer would hold it; the material is VTK's default vtkProperty.
  vtkSmartPointer<vtkRenderer> renderer =
    headlight ? toonscene::MakeRenderer(camera) : toonscene::MakeRenderer(camera, { light.Get() });
  filter->SetInputData(mesh);
  filter->SetRenderer(renderer);
  projectors->SetInputConnection(filter->GetOutputPort());
  projectors->Update();
  vtkPolyData* output = projectors->GetOutput();
  if (output->GetNumberOfPoints() != mesh->GetNumberOfPoints())
  {
    return Fail(
      "the cluster or projector filter failed on " + (meshFile.empty() ? "the sphere" : meshFile));
  }

  std::string error;
  if (!toonscene::WriteMeshAtomically(output, outFile, &error))
  {
    return Fail(error);
  }

  vtkFieldData* clusters = output->GetFieldData();
  vtkDataArray* count = clusters->GetArray("HighlightVertexCount");
  vtkDataArray* center = clusters->GetArray("HighlightCenter");
  vtkDataArray* normal = clusters->GetArray("HighlightMeanNormal");
  vtkDataArray* peak = clusters->GetArray("HighlightPeakIntensity");
  std::printf("%s: %lld points, %lld shaded, %lld clusters\n",
    meshFile.empty() ? "sphere" : meshFile.c_str(),
    static_cast<long long>(mesh->GetNumberOfPoints()),
    static_cast<long long>(filter->GetNumberOfShadedPoints()),
    static_cast<long long>(filter->GetNumberOfClusters()));
  std::printf("%7s %9s %33s %27s %9s\n", "cluster", "vertices", "center", "mean normal", "peak");
  for (vtkIdType c = 0; c < filter->GetNumberOfClusters(); ++c)
  {
    double p[3];
    double n[3];
    center->GetTuple(c, p);
    normal->GetTuple(c, n);
    std::printf("%7lld %9d %10.4g %10.4g %10.4g   %8.4f %8.4f %8.4f %9.4f\n",
      static_cast<long long>(c), static_cast<int>(count->GetTuple1(c)), p[0], p[1], p[2], n[0],
      n[1], n[2], peak->GetTuple1(c));
  }
  vtkDataArray* position = clusters->GetArray("HighlightProjectorPosition");
  vtkDataArray* up = clusters->GetArray("HighlightProjectorUp");
  vtkDataArray* extent = clusters->GetArray("HighlightProjectorExtent");
  vtkDataArray* depth = clusters->GetArray("HighlightDepthRange");
  vtkDataArray* source = clusters->GetArray("HighlightUpVectorSource");
  static const char* const sources[] = { "mode", "pca-fallback", "reference", "reused" };
  std::printf("\n%9s %33s %27s %9s %19s %s\n", "projector", "position", "up", "extent",
    "depth range", "up from");
  for (vtkIdType c = 0; c < filter->GetNumberOfClusters(); ++c)
  {
    double p[3];
    double u[3];
    double range[2];
    position->GetTuple(c, p);
    up->GetTuple(c, u);
    depth->GetTuple(c, range);
    std::printf("%9lld %10.4g %10.4g %10.4g   %8.4f %8.4f %8.4f %9.3g %9.3g %9.3g %s\n",
      static_cast<long long>(c), p[0], p[1], p[2], u[0], u[1], u[2], extent->GetTuple1(c), range[0],
      range[1], sources[static_cast<int>(source->GetTuple1(c)) & 3]);
  }
  std::printf("wrote %s\n", outFile.c_str());
  return 0;
}
