// SPDX-License-Identifier: BSD-3-Clause
#include "vtkToonMeshReader.h"

#include "OffFormat.h"

#include "vtkCellArray.h"
#include "vtkCommand.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkOBJReader.h"
#include "vtkObjectFactory.h"
#include "vtkPLYReader.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataReader.h"
#include "vtkSTLReader.h"
#include "vtkXMLPolyDataReader.h"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <sstream>

vtkStandardNewMacro(vtkToonMeshReader);

namespace
{
std::string LowerExtension(const std::string& fileName)
{
  const auto slash = fileName.find_last_of("/\\");
  const auto dot = fileName.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash))
  {
    return {};
  }
  std::string extension = fileName.substr(dot + 1);
  std::transform(extension.begin(), extension.end(), extension.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension;
}

/// Collects the error messages a wrapped VTK reader raises instead of printing them.
class ErrorCollector : public vtkCommand
{
public:
  static ErrorCollector* New() { return new ErrorCollector; }
  void Execute(vtkObject*, unsigned long, void* callData) override
  {
    if (this->Message.empty() && callData)
    {
      this->Message = static_cast<const char*>(callData);
      // VTK's messages span lines; keep the first line that says what went wrong.
      const auto end = this->Message.find_last_not_of("\n ");
      this->Message = this->Message.substr(0, end + 1);
      const auto newline = this->Message.rfind('\n');
      if (newline != std::string::npos)
      {
        this->Message = this->Message.substr(newline + 1);
      }
    }
  }
  std::string Message;
};

template <typename ReaderT>
bool ReadWithVTK(const std::string& fileName, vtkPolyData* output, std::string& error)
{
  vtkNew<ReaderT> reader;
  vtkNew<ErrorCollector> errors;
  reader->AddObserver(vtkCommand::ErrorEvent, errors);
  reader->AddObserver(vtkCommand::WarningEvent, errors);
  reader->SetFileName(fileName.c_str());
  reader->Update();
  if (!errors->Message.empty() || reader->GetErrorCode() != 0)
  {
    error = errors->Message.empty() ? "the reader could not parse it" : errors->Message;
    return false;
  }
  output->ShallowCopy(reader->GetOutput());
  return true;
}
}

vtkToonMeshReader::vtkToonMeshReader()
{
  this->SetNumberOfInputPorts(0);
}

bool vtkToonMeshReader::CanReadFileExtension(const char* fileName)
{
  const std::string extension = LowerExtension(fileName ? fileName : "");
  return extension == "off" || extension == "ply" || extension == "obj" || extension == "stl" ||
    extension == "vtp" || extension == "vtk";
}

bool vtkToonMeshReader::Fail(const std::string& message)
{
  this->ErrorMessage = this->FileName + ": " + message;
  vtkErrorMacro(<< this->ErrorMessage);
  return false;
}

int vtkToonMeshReader::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  output->Initialize();
  this->ErrorMessage.clear();
  if (this->FileName.empty())
  {
    this->ErrorMessage = "no file name given";
    vtkErrorMacro(<< this->ErrorMessage);
    return 0;
  }
  const std::string extension = LowerExtension(this->FileName);
  if (!CanReadFileExtension(this->FileName.c_str()))
  {
    this->Fail(
      "unknown mesh format '." + extension + "' (expected off, ply, obj, stl, vtp or vtk)");
    return 0;
  }
  std::ifstream file(this->FileName, std::ios::binary);
  if (!file)
  {
    this->Fail("cannot open the file (missing or unreadable)");
    return 0;
  }
  std::string error;
  vtkNew<vtkPolyData> mesh;
  bool read = false;
  if (extension == "off")
  {
    std::ostringstream content;
    content << file.rdbuf();
    toon::OffMesh off;
    read = toon::ParseOff(content.str(), off, &error);
    if (read)
    {
      vtkNew<vtkPoints> points;
      points->SetDataTypeToDouble();
      points->SetNumberOfPoints(static_cast<vtkIdType>(off.Points.size() / 3));
      for (vtkIdType p = 0; p < points->GetNumberOfPoints(); ++p)
      {
        points->SetPoint(p, off.Points.data() + 3 * p);
      }
      vtkNew<vtkIdTypeArray> offsets;
      vtkNew<vtkIdTypeArray> connectivity;
      offsets->SetNumberOfValues(static_cast<vtkIdType>(off.FaceOffsets.size()));
      std::copy(off.FaceOffsets.begin(), off.FaceOffsets.end(), offsets->GetPointer(0));
      connectivity->SetNumberOfValues(static_cast<vtkIdType>(off.FaceIndices.size()));
      std::copy(off.FaceIndices.begin(), off.FaceIndices.end(), connectivity->GetPointer(0));
      vtkNew<vtkCellArray> polys;
      polys->SetData(offsets, connectivity);
      mesh->SetPoints(points);
      mesh->SetPolys(polys);
    }
  }
  else if (extension == "ply")
  {
    read = ReadWithVTK<vtkPLYReader>(this->FileName, mesh, error);
  }
  else if (extension == "obj")
  {
    read = ReadWithVTK<vtkOBJReader>(this->FileName, mesh, error);
  }
  else if (extension == "stl")
  {
    read = ReadWithVTK<vtkSTLReader>(this->FileName, mesh, error);
  }
  else if (extension == "vtp")
  {
    read = ReadWithVTK<vtkXMLPolyDataReader>(this->FileName, mesh, error);
  }
  else
  {
    read = ReadWithVTK<vtkPolyDataReader>(this->FileName, mesh, error);
  }
  if (!read)
  {
    this->Fail(error);
    return 0;
  }
  output->ShallowCopy(mesh);
  return 1;
}

void vtkToonMeshReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << this->FileName << "\n";
  os << indent << "ErrorMessage: " << this->ErrorMessage << "\n";
}
