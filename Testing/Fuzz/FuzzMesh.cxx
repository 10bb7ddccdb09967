// SPDX-License-Identifier: BSD-3-Clause
// libFuzzer target: mesh bytes -> OFF reader -> welded mesh graph and normals -> Eq. (1) and
// the three cluster searches -> projectors in every up-vector mode. The plain C++ core of
// vtkToonMeshReader, vtkHighlightClusterFilter and vtkHighlightProjectorFilter, compiled
// here with coverage; the VTK classes around it are thin and are covered by the hostile
// corpus tests instead.
#include "HighlightClusterSearch.h"
#include "HighlightProjector.h"
#include "MeshGraph.h"
#include "NormalConePatches.h"
#include "OffFormat.h"

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

namespace
{
void Check(bool condition)
{
  if (!condition)
  {
    std::abort(); // a broken guarantee is a finding
  }
}

bool Finite(const toon::Vector3& v)
{
  return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]);
}
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  if (size > (1U << 20))
  {
    return 0;
  }
  const std::string text(reinterpret_cast<const char*>(data), size);
  toon::OffMesh mesh;
  std::string error;
  if (!toon::ParseOff(text, mesh, &error))
  {
    Check(!error.empty());
    return 0;
  }
  const auto n = static_cast<std::int64_t>(mesh.Points.size() / 3);
  const toon::PolygonList polygons{ mesh.FaceOffsets.data(), mesh.FaceIndices.data(),
    static_cast<std::int64_t>(mesh.FaceOffsets.size()) - 1 };
  toon::MeshGraph graph;
  if (!graph.Build(mesh.Points.data(), n, polygons, &error))
  {
    return 0;
  }
  std::vector<double> normals(mesh.Points.size());
  graph.ComputeWeldedNormals(mesh.Points.data(), polygons, normals.data());

  toon::Material material;
  toon::ViewSetup view;
  view.ViewParallel = (size % 2) == 0;
  view.LightPositional = (size % 3) == 0;
  view.EyeVector[0] = view.EyeVector[1] = 0.0;
  view.EyeVector[2] = view.ViewParallel ? 1.0 : 5.0;
  view.LightVector[0] = 0.3;
  view.LightVector[1] = 0.5;
  view.LightVector[2] = view.LightPositional ? 4.0 : 0.8;
  const toon::VertexShading shading(mesh.Points.data(), normals.data(), material, view);
  std::vector<float> intensity(static_cast<std::size_t>(n));
  std::vector<std::uint8_t> label(static_cast<std::size_t>(n));
  std::vector<std::int32_t> cluster(static_cast<std::size_t>(n));
  const toon::PointFields fields{ intensity.data(), label.data(), cluster.data() };
  toon::ClusterSearchParameters parameters;
  parameters.SpecularThreshold = 0.9;

  std::vector<toon::HighlightCluster> exhaustive;
  toon::ShadeRange(shading, 0.5, 0.9, 0, static_cast<toon::VertexId>(n), fields);
  toon::HighlightClusterSearch search;
  search.GroupExhaustive(graph, shading, fields, exhaustive);
  const std::vector<std::int32_t> truth = cluster;

  toon::NormalConePatches patches;
  patches.Build(graph, mesh.Points.data(), normals.data(), 16);
  std::vector<toon::HighlightCluster> exact;
  toon::HighlightClusterSearch exactSearch;
  exactSearch.SearchExact(
    graph, patches, shading, material, view, nullptr, parameters, fields, false, exact);
  Check(exact.size() == exhaustive.size() && cluster == truth); // the exact search is exact

  parameters.SampleFraction = 0.3;
  std::vector<toon::HighlightCluster> randomized;
  search.SearchRandomized(graph, shading, parameters, fields, false, randomized);
  Check(randomized.size() <= exhaustive.size());

  for (const toon::HighlightCluster& c : exhaustive)
  {
    Check(std::isfinite(c.Center[0]) && std::isfinite(c.MeanNormal[0]) && c.VertexCount > 0);
    toon::ClusterGeometry geometry;
    geometry.Center = { c.Center[0], c.Center[1], c.Center[2] };
    geometry.MeanNormal = { c.MeanNormal[0], c.MeanNormal[1], c.MeanNormal[2] };
    for (toon::VertexId p = 0; p < n && geometry.Points.size() < 200; ++p)
    {
      if (truth[p] == static_cast<std::int32_t>(&c - exhaustive.data()))
      {
        geometry.Points.push_back(
          { mesh.Points[3 * p], mesh.Points[3 * p + 1], mesh.Points[3 * p + 2] });
      }
    }
    geometry.Neighborhood = geometry.Points;
    for (int mode = 0; mode < 4; ++mode)
    {
      toon::ProjectorParameters projection;
      projection.UpMode = static_cast<toon::UpVectorMode>(mode);
      projection.ObbPointCap = 16;
      const toon::Projector projector = toon::ComputeProjector(geometry, projection);
      Check(Finite(projector.Up) && Finite(projector.Right) && Finite(projector.Look));
    }
  }
  return 0;
}
