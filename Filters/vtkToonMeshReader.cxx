// SPDX-License-Identifier: BSD-3-Clause
#include "vtkToonMeshReader.h"

#include "OffFormat.h"

#include "vtkCellArray.h"
#include "vtkCommand.h"
#include "vtkGeometryFilter.h"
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
#include "vtkToonXMLPolyDataReader.h"
#include "vtkToonXMLUnstructuredGridReader.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <fstream>
#include <sstream>
#include <utility>
#include <vector>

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

/**
 * VTK's PLY reader asserts or frees twice on a truncated file, so the header is checked here
 * first: the element counts must fit in what follows it (ASCII: a line per element;
 * binary: the fixed-size properties, and at least the count byte of each list).
 */
bool CheckPlyFits(const std::string& fileName, std::string& error)
{
  std::ifstream file(fileName, std::ios::binary);
  std::string line;
  bool ascii = true;
  std::vector<std::pair<long long, long long>> elements; // count, minimal bytes per element
  // Per element, its properties: (count size, item size); count size 0 for a scalar.
  std::vector<std::vector<std::pair<long long, long long>>> layouts;
  bool bigEndian = false;
  std::streamoff headerEnd = -1;
  const auto typeSize = [](const std::string& type) -> long long
  {
    if (type == "char" || type == "uchar" || type == "int8" || type == "uint8")
      return 1;
    if (type == "short" || type == "ushort" || type == "int16" || type == "uint16")
      return 2;
    if (type == "int" || type == "uint" || type == "float" || type == "int32" || type == "uint32" ||
      type == "float32")
      return 4;
    if (type == "double" || type == "float64")
      return 8;
    return -1;
  };
  while (std::getline(file, line))
  {
    std::istringstream words(line);
    std::string word;
    words >> word;
    if (word == "format")
    {
      std::string format;
      words >> format;
      ascii = format == "ascii";
      bigEndian = format == "binary_big_endian";
    }
    else if (word == "element")
    {
      std::string name;
      long long count = -1;
      words >> name >> count;
      if (count < 0)
      {
        error = "malformed PLY header: element '" + name + "' has no valid count";
        return false;
      }
      elements.emplace_back(count, 0);
      layouts.emplace_back();
    }
    else if (word == "property" && !elements.empty())
    {
      std::string type;
      words >> type;
      long long countSize = 0;
      if (type == "list")
      {
        std::string countType;
        words >> countType >> type;
        countSize = typeSize(countType);
      }
      const long long size = typeSize(type);
      if (size < 0 || countSize < 0)
      {
        error = "malformed PLY header: unknown property type in '" + line + "'";
        return false;
      }
      elements.back().second += countSize > 0 ? countSize : size; // a list: at least its count
      layouts.back().emplace_back(countSize, size);
    }
    else if (word == "end_header")
    {
      headerEnd = file.tellg();
      break;
    }
  }
  if (headerEnd < 0)
  {
    error = "not a PLY file (no end_header)";
    return false;
  }
  file.seekg(0, std::ios::end);
  const long long remaining = static_cast<long long>(file.tellg()) - headerEnd;
  long long needed = 0;
  for (const auto& element : elements)
  {
    const long long each = ascii ? 2 : std::max(1LL, element.second); // ASCII: "0\n"
    if (element.first > (remaining - needed) / each)
    {
      error = "the PLY header promises more elements than the file holds (truncated?)";
      return false;
    }
    needed += element.first * each;
  }
  if (!ascii)
  {
    // Walk the binary body with the declared layout: every list's count must leave room
    // for its items.
    file.clear();
    file.seekg(headerEnd);
    long long left = remaining;
    unsigned char bytes[8];
    for (std::size_t e = 0; e < elements.size(); ++e)
    {
      for (long long i = 0; i < elements[e].first; ++i)
      {
        for (const auto& property : layouts[e])
        {
          long long size = property.second;
          if (property.first > 0)
          {
            if (left < property.first || !file.read(reinterpret_cast<char*>(bytes), property.first))
            {
              error = "the PLY file ends inside element " + std::to_string(i) + " (truncated?)";
              return false;
            }
            left -= property.first;
            unsigned long long count = 0;
            for (long long b = 0; b < property.first; ++b)
            {
              const long long index = bigEndian ? b : property.first - 1 - b;
              count = (count << 8) | bytes[index];
            }
            size *= static_cast<long long>(count);
          }
          if (size > left)
          {
            error = "the PLY file ends inside element " + std::to_string(i) + " (truncated?)";
            return false;
          }
          file.seekg(size, std::ios::cur);
          left -= size;
        }
      }
    }
    return true;
  }
  {
    // Each element is a line: count them (the file is known to be small enough to scan).
    file.seekg(headerEnd);
    long long total = 0;
    for (const auto& element : elements)
    {
      total += element.first;
    }
    long long lines = 0;
    while (lines < total && std::getline(file, line))
    {
      lines += line.find_first_not_of(" \t\r") != std::string::npos ? 1 : 0;
    }
    if (lines < total)
    {
      error = "the PLY file ends after " + std::to_string(lines) + " of its " +
        std::to_string(total) + " elements (truncated?)";
      return false;
    }
  }
  return true;
}

/**
 * A binary STL header gives its triangle count; VTK's reader allocates for it before reading,
 * so a count the file cannot hold is refused here (ASCII STL, starting with "solid" and
 * not matching the binary size, is left to VTK).
 */
bool CheckStlFits(const std::string& fileName, std::string& error)
{
  std::ifstream file(fileName, std::ios::binary);
  char header[84] = {};
  file.read(header, sizeof(header));
  const std::streamsize got = file.gcount();
  file.seekg(0, std::ios::end);
  const long long size = static_cast<long long>(file.tellg());
  if (got < 84)
  {
    return true; // too short for binary: VTK's ASCII path reports it
  }
  const std::uint32_t count = static_cast<std::uint32_t>(static_cast<unsigned char>(header[80])) |
    (static_cast<std::uint32_t>(static_cast<unsigned char>(header[81])) << 8) |
    (static_cast<std::uint32_t>(static_cast<unsigned char>(header[82])) << 16) |
    (static_cast<std::uint32_t>(static_cast<unsigned char>(header[83])) << 24);
  const long long binarySize = 84 + 50LL * count;
  const bool looksAscii = std::string(header, 5) == "solid" && binarySize != size;
  if (!looksAscii && binarySize > size)
  {
    error = "the STL header promises " + std::to_string(count) +
      " triangles, more than the file holds (truncated?)";
    return false;
  }
  return true;
}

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
  vtkDataObject* data = reader->GetOutputDataObject(0);
  if (auto* polyData = vtkPolyData::SafeDownCast(data))
  {
    output->ShallowCopy(polyData);
    return true;
  }
  // A volume mesh (.vtu): its boundary surface, as ParaView's Extract Surface gives it.
  vtkNew<vtkGeometryFilter> surface;
  surface->SetInputData(data);
  surface->Update();
  output->ShallowCopy(surface->GetOutput());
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
    extension == "vtp" || extension == "vtu" || extension == "vtk";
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
      "unknown mesh format '." + extension + "' (expected off, ply, obj, stl, vtp, vtu or vtk)");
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
    read =
      CheckPlyFits(this->FileName, error) && ReadWithVTK<vtkPLYReader>(this->FileName, mesh, error);
  }
  else if (extension == "obj")
  {
    read = ReadWithVTK<vtkOBJReader>(this->FileName, mesh, error);
  }
  else if (extension == "stl")
  {
    read =
      CheckStlFits(this->FileName, error) && ReadWithVTK<vtkSTLReader>(this->FileName, mesh, error);
  }
  else if (extension == "vtp")
  {
    read = ReadWithVTK<vtkToonXMLPolyDataReader>(this->FileName, mesh, error);
  }
  else if (extension == "vtu")
  {
    read = ReadWithVTK<vtkToonXMLUnstructuredGridReader>(this->FileName, mesh, error);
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
