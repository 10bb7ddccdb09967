// SPDX-License-Identifier: BSD-3-Clause
// vtkToonMeshReader: every supported format gives the same mesh and the same clusters.
#include "FilterTestUtilities.h"
#include "ToonScene.h"
#include "vtkHighlightClusterFilter.h"
#include "vtkToonMeshReader.h"

#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkNew.h"
#include "vtkOBJWriter.h"
#include "vtkPLYWriter.h"
#include "vtkPolyData.h"
#include "vtkPolyDataWriter.h"
#include "vtkSTLWriter.h"
#include "vtkXMLPolyDataWriter.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

namespace
{
template <typename WriterT>
void Write(vtkPolyData* mesh, const std::string& fileName)
{
  vtkNew<WriterT> writer;
  writer->SetInputData(mesh);
  writer->SetFileName(fileName.c_str());
  ASSERT_EQ(writer->Write(), 1) << fileName;
}

vtkIdType CountClusters(vtkPolyData* mesh)
{
  vtkNew<vtkHighlightClusterFilter> filter;
  filter->SetInputData(mesh);
  filter->SetCamera(toonscene::MakeCamera(mesh, 20.0, 30.0));
  filter->Update();
  return filter->GetNumberOfClusters();
}
}

TEST(MeshReader, EveryFormatGivesTheSameClusters)
{
  vtkSmartPointer<vtkPolyData> sphere = toonscene::MakeSphere(3);
  const std::string base = "reader-sphere";
  Write<vtkSTLWriter>(sphere, base + ".stl");
  Write<vtkPLYWriter>(sphere, base + ".ply");
  Write<vtkOBJWriter>(sphere, base + ".obj");
  Write<vtkXMLPolyDataWriter>(sphere, base + ".vtp");
  Write<vtkPolyDataWriter>(sphere, base + ".vtk");
  {
    // OFF by hand, with upper-case extension.
    std::ofstream off(base + ".OFF");
    off << "OFF\n" << sphere->GetNumberOfPoints() << " " << sphere->GetNumberOfPolys() << " 0\n";
    off.precision(17);
    for (vtkIdType p = 0; p < sphere->GetNumberOfPoints(); ++p)
    {
      const double* x = sphere->GetPoint(p);
      off << x[0] << " " << x[1] << " " << x[2] << "\n";
    }
    vtkIdType size;
    const vtkIdType* ids;
    vtkCellArray* polys = sphere->GetPolys();
    for (polys->InitTraversal(); polys->GetNextCell(size, ids);)
    {
      off << size << " " << ids[0] << " " << ids[1] << " " << ids[2] << "\n";
    }
  }
  const vtkIdType expected = CountClusters(sphere);
  ASSERT_GE(expected, 1);
  for (const char* extension : { ".stl", ".ply", ".obj", ".vtp", ".vtk", ".OFF" })
  {
    std::string error;
    vtkSmartPointer<vtkPolyData> mesh = toonscene::ReadMesh(base + extension, &error);
    ASSERT_TRUE(mesh) << extension << ": " << error;
    // STL stores a triangle soup: the filter welds it, so the count is the same.
    EXPECT_EQ(mesh->GetNumberOfPolys(), sphere->GetNumberOfPolys()) << extension;
    EXPECT_EQ(CountClusters(mesh), expected) << extension;
  }
}

TEST(MeshReader, ErrorsNameTheFileAndTheProblem)
{
  vtkNew<vtkToonMeshReader> reader;
  vtkNew<toontest::EventCounter> errors;
  reader->AddObserver(vtkCommand::ErrorEvent, errors);
  reader->SetFileName("does-not-exist.ply");
  reader->Update();
  EXPECT_NE(std::string(reader->GetErrorMessage()).find("does-not-exist.ply: cannot open"),
    std::string::npos);
  EXPECT_EQ(reader->GetOutput()->GetNumberOfPoints(), 0);
  {
    std::ofstream bad("reader-bad.stl");
    bad << "solid nothing\n facet normal 0 0 1\n outer loop\n vertex 0 0\n";
  }
  reader->SetFileName("reader-bad.stl");
  reader->Update();
  EXPECT_NE(std::string(reader->GetErrorMessage()).find("reader-bad.stl: "), std::string::npos);
  EXPECT_EQ(reader->GetOutput()->GetNumberOfPoints(), 0);
  reader->SetFileName("mesh.xyz");
  reader->Update();
  EXPECT_NE(std::string(reader->GetErrorMessage()).find("unknown mesh format"), std::string::npos);
  EXPECT_GE(errors->Count, 3);
}
