// SPDX-License-Identifier: BSD-3-Clause
#include "ToonScene.h"

#include "vtkHighlightClusterFilter.h"
#include "vtkToonMeshReader.h"
#include "vtkToonPolyDataMapper.h"
#include "vtkToonSphereSource.h"

#include "vtkCamera.h"
#include "vtkLight.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkXMLPolyDataWriter.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace toonscene
{

vtkSmartPointer<vtkPolyData> MakeSphere(int levels)
{
  vtkNew<vtkToonSphereSource> source;
  source->SetSubdivisionLevels(levels);
  source->Update();
  return source->GetOutput();
}

vtkSmartPointer<vtkPolyData> ReadMesh(const std::string& fileName, std::string* error)
{
  vtkNew<vtkToonMeshReader> reader;
  reader->SetFileName(fileName.c_str());
  reader->Update();
  if (*reader->GetErrorMessage())
  {
    if (error)
    {
      *error = reader->GetErrorMessage();
    }
    return nullptr;
  }
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->ShallowCopy(reader->GetOutput());
  return mesh;
}

vtkSmartPointer<vtkCamera> MakeCamera(
  vtkPolyData* mesh, double azimuth, double elevation, double zoom)
{
  // Bounds of the finite points only: one NaN or Inf must not throw the camera away.
  double bounds[6] = { VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX, VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX,
    VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX };
  for (vtkIdType p = 0; p < mesh->GetNumberOfPoints(); ++p)
  {
    const double* x = mesh->GetPoint(p);
    if (std::isfinite(x[0]) && std::isfinite(x[1]) && std::isfinite(x[2]))
    {
      for (std::size_t k = 0; k < 3; ++k)
      {
        bounds[2 * k] = std::min(bounds[2 * k], x[k]);
        bounds[2 * k + 1] = std::max(bounds[2 * k + 1], x[k]);
      }
    }
  }
  if (bounds[0] > bounds[1])
  {
    for (std::size_t k = 0; k < 3; ++k)
    {
      bounds[2 * k] = -1.0;
      bounds[2 * k + 1] = 1.0;
    }
  }
  const double center[3] = { 0.5 * (bounds[0] + bounds[1]), 0.5 * (bounds[2] + bounds[3]),
    0.5 * (bounds[4] + bounds[5]) };
  const double radius = 0.5 *
    std::sqrt((bounds[1] - bounds[0]) * (bounds[1] - bounds[0]) +
      (bounds[3] - bounds[2]) * (bounds[3] - bounds[2]) +
      (bounds[5] - bounds[4]) * (bounds[5] - bounds[4]));
  auto camera = vtkSmartPointer<vtkCamera>::New();
  camera->SetFocalPoint(center);
  camera->SetViewUp(0.0, 1.0, 0.0);
  // Frames the bounding sphere in the 30-degree view angle, as vtkRenderer::ResetCamera.
  const double distance =
    (radius > 0.0 ? radius : 1.0) / std::sin(vtkMath::RadiansFromDegrees(15.0));
  camera->SetPosition(center[0], center[1], center[2] + distance);
  camera->Azimuth(azimuth);
  camera->Elevation(elevation);
  camera->OrthogonalizeViewUp();
  camera->Zoom(zoom);
  return camera;
}

vtkSmartPointer<vtkLight> MakeKeyLight(vtkCamera* camera)
{
  auto light = vtkSmartPointer<vtkLight>::New();
  light->SetLightTypeToSceneLight();
  light->SetPositional(false);
  // From the upper left, in front: (-1, 1, 2) in the camera's frame, turned into world.
  double position[3];
  double focus[3];
  double up[3];
  double right[3];
  double back[3];
  camera->GetPosition(position);
  camera->GetFocalPoint(focus);
  camera->GetViewUp(up);
  vtkMath::Subtract(position, focus, back);
  vtkMath::Normalize(back);
  vtkMath::Cross(up, back, right);
  vtkMath::Normalize(right);
  // Scaled with the scene, so the position stays distinct from the focus in floating point
  // for meshes far from the origin or very large.
  const double distance = std::sqrt(vtkMath::Distance2BetweenPoints(position, focus));
  double direction[3];
  for (int k = 0; k < 3; ++k)
  {
    direction[k] = distance * (-right[k] + up[k] + 2.0 * back[k]);
  }
  light->SetFocalPoint(focus);
  light->SetPosition(focus[0] + direction[0], focus[1] + direction[1], focus[2] + direction[2]);
  return light;
}

void MatchMapperToFilter(vtkToonPolyDataMapper* mapper, vtkHighlightClusterFilter* clusters)
{
  mapper->SetMaterial(clusters->GetAmbient(), clusters->GetDiffuse(), clusters->GetSpecular(),
    clusters->GetSpecularPower());
  mapper->SetIntensities(clusters->GetAmbientIntensity(), clusters->GetLightIntensity());
  mapper->SetSpecularThreshold(clusters->GetSpecularThreshold());
  mapper->RemoveAllLights();
  for (int l = 0; l < clusters->GetNumberOfLights(); ++l)
  {
    mapper->AddLight(clusters->GetLight(l));
  }
}

bool WriteMeshAtomically(vtkPolyData* mesh, const std::string& fileName, std::string* error)
{
  const std::string temporary = fileName + ".part";
  vtkNew<vtkXMLPolyDataWriter> writer;
  writer->SetInputData(mesh);
  writer->SetFileName(temporary.c_str());
  writer->SetDataModeToBinary();
  if (!writer->Write() || writer->GetErrorCode() != 0)
  {
    std::remove(temporary.c_str());
    if (error)
    {
      *error = fileName + ": cannot write the file";
    }
    return false;
  }
  if (std::rename(temporary.c_str(), fileName.c_str()) != 0)
  {
    std::remove(temporary.c_str());
    if (error)
    {
      *error = fileName + ": cannot rename the temporary file into place";
    }
    return false;
  }
  return true;
}

}
