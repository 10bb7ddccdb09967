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
#include "vtkToonXMLDataParser.h"
#include "vtkUnstructuredGrid.h"
#include "vtkXMLPolyDataWriter.h"
#include "vtkXMLUnstructuredGridWriter.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>

namespace
{
/// `name` in the test's temporary directory (not the working directory, which may be the
/// source tree).
std::string Scratch(const std::string& name)
{
  return ::testing::TempDir() + name;
}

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
  const std::string base = Scratch("reader-sphere");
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

namespace
{
/// One way VTK's XML writers store data.
struct XmlMode
{
  const char* Name;
  int DataMode; ///< vtkXMLWriter::Ascii, Binary or Appended
  bool EncodeAppended;
  bool Compressed;
};

void ConfigureWriter(vtkXMLWriter* writer, const XmlMode& mode)
{
  writer->SetDataMode(mode.DataMode);
  writer->SetEncodeAppendedData(mode.EncodeAppended);
  if (mode.Compressed)
  {
    writer->SetCompressorTypeToZLib();
  }
  else
  {
    writer->SetCompressorTypeToNone();
  }
}

double LargestPointDifference(vtkPolyData* a, vtkPolyData* b)
{
  double largest = 0.0;
  for (vtkIdType p = 0; p < a->GetNumberOfPoints(); ++p)
  {
    const double* x = a->GetPoint(p);
    const double* y = b->GetPoint(p);
    for (int k = 0; k < 3; ++k)
    {
      largest = std::max(largest, std::abs(x[k] - y[k]));
    }
  }
  return largest;
}
}

// Every data mode of VTK's XML files reads back through vtkToonMeshReader, whatever the
// system's expat: VTK 9.2's own reader fails on appended data with an expat that defers
// reparsing (Debian 12's libexpat1 from 2.5.0-1+deb12u2 on).
TEST(MeshReader, XmlFilesInEveryDataModeReadBack)
{
  const XmlMode modes[] = {
    { "ascii", vtkXMLWriter::Ascii, false, false },
    { "binary", vtkXMLWriter::Binary, false, false },
    { "binary-zlib", vtkXMLWriter::Binary, false, true },
    { "appended-raw", vtkXMLWriter::Appended, false, false },
    { "appended-raw-zlib", vtkXMLWriter::Appended, false, true },
    { "appended-base64", vtkXMLWriter::Appended, true, false },
    { "appended-base64-zlib", vtkXMLWriter::Appended, true, true },
  };
  vtkSmartPointer<vtkPolyData> sphere = toonscene::MakeSphere(3);
  vtkNew<vtkUnstructuredGrid> grid;
  grid->SetPoints(sphere->GetPoints());
  grid->SetCells(VTK_TRIANGLE, sphere->GetPolys()); // MakeSphere gives triangles
  const vtkIdType expected = CountClusters(sphere);
  ASSERT_GE(expected, 1);
  std::cout << "expat with reparse deferral: "
            << (vtkToonXMLDataParser::ExpatHasReparseDeferral() ? "yes" : "no") << std::endl;
  for (const XmlMode& mode : modes)
  {
    const std::string base = Scratch(std::string("reader-xml-") + mode.Name);
    vtkNew<vtkXMLPolyDataWriter> polyWriter;
    ConfigureWriter(polyWriter, mode);
    polyWriter->SetInputData(sphere);
    polyWriter->SetFileName((base + ".vtp").c_str());
    ASSERT_EQ(polyWriter->Write(), 1) << base;
    vtkNew<vtkXMLUnstructuredGridWriter> gridWriter;
    ConfigureWriter(gridWriter, mode);
    gridWriter->SetInputData(grid);
    gridWriter->SetFileName((base + ".vtu").c_str());
    ASSERT_EQ(gridWriter->Write(), 1) << base;
    for (const char* extension : { ".vtp", ".vtu" })
    {
      std::string error;
      vtkSmartPointer<vtkPolyData> mesh = toonscene::ReadMesh(base + extension, &error);
      ASSERT_TRUE(mesh) << base << extension << ": " << error;
      ASSERT_EQ(mesh->GetNumberOfPoints(), sphere->GetNumberOfPoints()) << base << extension;
      EXPECT_EQ(mesh->GetNumberOfPolys(), sphere->GetNumberOfPolys()) << base << extension;
      // Binary data is exact; ASCII prints doubles with enough digits for 1e-12 here.
      EXPECT_LE(LargestPointDifference(mesh, sphere), 1e-12) << base << extension;
      EXPECT_EQ(CountClusters(mesh), expected) << base << extension;
    }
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
    std::ofstream bad(Scratch("reader-bad.stl"));
    bad << "solid nothing\n facet normal 0 0 1\n outer loop\n vertex 0 0\n";
  }
  reader->SetFileName(Scratch("reader-bad.stl").c_str());
  reader->Update();
  EXPECT_NE(std::string(reader->GetErrorMessage()).find("reader-bad.stl: "), std::string::npos);
  EXPECT_EQ(reader->GetOutput()->GetNumberOfPoints(), 0);
  reader->SetFileName("mesh.xyz");
  reader->Update();
  EXPECT_NE(std::string(reader->GetErrorMessage()).find("unknown mesh format"), std::string::npos);
  EXPECT_GE(errors->Count, 3);
}
