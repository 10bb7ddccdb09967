// SPDX-License-Identifier: BSD-3-Clause
#include "FilterTestUtilities.h"

#include "ToonScene.h"
#include "vtkHighlightClusterFilter.h"

#include "vtkActor.h"
#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkExtractEdges.h"
#include "vtkIdTypeArray.h"
#include "vtkImageData.h"
#include "vtkLogger.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkPolyDataConnectivityFilter.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkWindowToImageFilter.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <map>

namespace toontest
{
ToonView::ToonView(vtkHighlightClusterFilter* filter, vtkCamera* camera,
  std::initializer_list<vtkLight*> lights, double power)
  : Renderer(toonscene::MakeRenderer(camera, lights))
  , Actor(toonscene::MakeActor(0.1, 0.7, 0.5, power))
{
  filter->SetRenderer(this->Renderer);
  filter->SetProp3D(this->Actor);
}

const std::vector<std::string>& RealMeshNames()
{
  static const std::vector<std::string> names = { "elephant", "cow", "bunny00", "fandisk", "knot1",
    "mushroom" };
  return names;
}

vtkSmartPointer<vtkPolyData> LoadRealMesh(const std::string& name)
{
  std::string error;
  auto mesh =
    toonscene::ReadMesh(std::string(TOONHIGHLIGHTS_MESH_DIR) + "/" + name + ".off", &error);
  EXPECT_TRUE(mesh) << error;
  return mesh;
}

vtkSmartPointer<vtkImageData> WindowPixels(vtkRenderWindow* window, bool rerender)
{
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->SetShouldRerender(rerender);
  grab->Update();
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->DeepCopy(grab->GetOutput());
  return image;
}

std::array<double, 2> TextureCoordinates(const double m[16], const double p[3])
{
  double clip[4];
  for (std::size_t r = 0; r < 4; ++r)
  {
    clip[r] = m[4 * r] * p[0] + m[4 * r + 1] * p[1] + m[4 * r + 2] * p[2] + m[4 * r + 3];
  }
  return { 0.5 * (clip[0] / clip[3] + 1.0), 0.5 * (clip[1] / clip[3] + 1.0) };
}

int DifferingPixels(vtkImageData* a, vtkImageData* b, int tolerance)
{
  int da[3];
  int db[3];
  a->GetDimensions(da);
  b->GetDimensions(db);
  if (da[0] != db[0] || da[1] != db[1] || a->GetNumberOfScalarComponents() < 3 ||
    b->GetNumberOfScalarComponents() < 3)
  {
    return -1;
  }
  int differing = 0;
  for (int y = 0; y < da[1]; ++y)
  {
    for (int x = 0; x < da[0]; ++x)
    {
      const auto* pa = static_cast<unsigned char*>(a->GetScalarPointer(x, y, 0));
      const auto* pb = static_cast<unsigned char*>(b->GetScalarPointer(x, y, 0));
      int worst = 0;
      for (int k = 0; k < 3; ++k)
      {
        worst = std::max(worst, std::abs(static_cast<int>(pa[k]) - static_cast<int>(pb[k])));
      }
      differing += worst > tolerance ? 1 : 0;
    }
  }
  return differing;
}

bool SameBytes(vtkDataArray* a, vtkDataArray* b)
{
  if (!a || !b || a->GetDataType() != b->GetDataType() || a->GetDataSize() != b->GetDataSize())
  {
    return false;
  }
  const auto bytes = static_cast<std::size_t>(a->GetDataSize() * a->GetDataTypeSize());
  return bytes == 0 || std::memcmp(a->GetVoidPointer(0), b->GetVoidPointer(0), bytes) == 0;
}

vtkSmartPointer<vtkCellArray> ShiftedCells(vtkCellArray* cells, vtkIdType shift)
{
  auto shifted = vtkSmartPointer<vtkCellArray>::New();
  const vtkIdType count = cells->GetNumberOfCells();
  for (vtkIdType c = 0; c < count; ++c)
  {
    vtkIdType size;
    const vtkIdType* ids;
    cells->GetCellAtId((c + shift) % count, size, ids);
    shifted->InsertNextCell(size, ids);
  }
  return shifted;
}

bool SameIntensities(vtkDataArray* a, vtkDataArray* b, vtkDataArray* labels)
{
  if (!a || !b || !labels || a->GetNumberOfTuples() != b->GetNumberOfTuples() ||
    labels->GetNumberOfTuples() != a->GetNumberOfTuples())
  {
    return false;
  }
  for (vtkIdType p = 0; p < a->GetNumberOfTuples(); ++p)
  {
    const double x = a->GetTuple1(p);
    const double y = b->GetTuple1(p);
    const bool specular = labels->GetTuple1(p) == 2.0;
    if (specular ? x != y : !(std::abs(x - y) <= 1e-5 * (1.0 + std::abs(x))))
    {
      return false;
    }
  }
  return true;
}

Partition ClusterPartition(vtkPolyData* output)
{
  vtkDataArray* ids = output->GetPointData()->GetArray("HighlightClusterId");
  EXPECT_NE(ids, nullptr);
  std::map<long long, std::set<long long>> clusters;
  for (vtkIdType p = 0; ids && p < ids->GetNumberOfTuples(); ++p)
  {
    const auto c = static_cast<long long>(ids->GetTuple1(p));
    if (c >= 0)
    {
      clusters[c].insert(p);
    }
  }
  Partition partition;
  for (auto& entry : clusters)
  {
    partition.insert(entry.second);
  }
  return partition;
}

Partition ConnectivityOraclePartition(vtkPolyData* labelledOutput)
{
  // vtkExtractEdges logs every execution at INFO level.
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_WARNING);
  // Carry the original point ids through VTK's filters, which may renumber points.
  vtkNew<vtkPolyData> mesh;
  mesh->CopyStructure(labelledOutput);
  vtkNew<vtkIdTypeArray> originalIds;
  originalIds->SetName("OriginalPointId");
  originalIds->SetNumberOfTuples(mesh->GetNumberOfPoints());
  for (vtkIdType p = 0; p < mesh->GetNumberOfPoints(); ++p)
  {
    originalIds->SetValue(p, p);
  }
  mesh->GetPointData()->AddArray(originalIds);
  vtkDataArray* labels = labelledOutput->GetPointData()->GetArray("ToonLabel");
  auto isSpecular = [labels](vtkIdType original) { return labels->GetTuple1(original) == 2.0; };

  vtkNew<vtkExtractEdges> extractEdges;
  extractEdges->SetInputData(mesh);
  extractEdges->Update();
  vtkPolyData* edges = extractEdges->GetOutput();
  vtkDataArray* edgeIds = edges->GetPointData()->GetArray("OriginalPointId");

  vtkNew<vtkPolyData> mask;
  mask->SetPoints(edges->GetPoints());
  mask->GetPointData()->AddArray(edgeIds);
  vtkNew<vtkCellArray> lines;
  vtkNew<vtkCellArray> verts;
  for (vtkIdType p = 0; p < edges->GetNumberOfPoints(); ++p)
  {
    if (isSpecular(static_cast<vtkIdType>(edgeIds->GetTuple1(p))))
    {
      verts->InsertNextCell(1, &p);
    }
  }
  vtkCellArray* edgeCells = edges->GetLines();
  vtkIdType size;
  const vtkIdType* ends;
  for (edgeCells->InitTraversal(); edgeCells->GetNextCell(size, ends);)
  {
    if (size == 2 && isSpecular(static_cast<vtkIdType>(edgeIds->GetTuple1(ends[0]))) &&
      isSpecular(static_cast<vtkIdType>(edgeIds->GetTuple1(ends[1]))))
    {
      lines->InsertNextCell(2, ends);
    }
  }
  mask->SetVerts(verts);
  mask->SetLines(lines);

  vtkNew<vtkPolyDataConnectivityFilter> connectivity;
  connectivity->SetInputData(mask);
  connectivity->SetExtractionModeToAllRegions();
  connectivity->ColorRegionsOn();
  connectivity->Update();
  vtkPolyData* regions = connectivity->GetOutput();
  vtkDataArray* regionIds = regions->GetPointData()->GetArray("RegionId");
  vtkDataArray* ids = regions->GetPointData()->GetArray("OriginalPointId");
  std::map<long long, std::set<long long>> clusters;
  for (vtkIdType p = 0; regionIds && p < regions->GetNumberOfPoints(); ++p)
  {
    const auto original = static_cast<vtkIdType>(ids->GetTuple1(p));
    if (isSpecular(original))
    {
      clusters[static_cast<long long>(regionIds->GetTuple1(p))].insert(original);
    }
  }
  Partition partition;
  for (auto& entry : clusters)
  {
    partition.insert(entry.second);
  }
  return partition;
}
}
