// SPDX-License-Identifier: BSD-3-Clause
// libFuzzer target: the VTK layer. The bytes become a vtkPolyData (float32 or double points,
// denormal, huge, collapsed or non-finite coordinates; polygons and strips whose indices may
// be out of range; normals that may be zero, NaN or not unit), a camera, a light and an
// actor matrix; both filters then run in every search mode and every up-vector mode. The
// guarantees: no crash, no sanitizer finding, and outputs that are either empty (an error
// was reported) or finite where the filters promise it.
#include "vtkHighlightClusterFilter.h"
#include "vtkHighlightProjectorFilter.h"

#include "vtkAssembly.h"
#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkLight.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkObject.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkRenderer.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace
{
void Check(bool condition, const char* what)
{
  if (!condition)
  {
    std::fprintf(stderr, "broken guarantee: %s\n", what);
    std::abort(); // a finding
  }
}

/// Reads the fuzzer's bytes in order; past the end it gives zeros.
class Bytes
{
public:
  Bytes(const std::uint8_t* data, std::size_t size)
    : Data(data)
    , Size(size)
  {
  }
  std::uint8_t Byte() { return this->Offset < this->Size ? this->Data[this->Offset++] : 0; }
  template <typename T>
  T Raw()
  {
    T value{};
    unsigned char buffer[sizeof(T)] = {};
    for (unsigned char& b : buffer)
    {
      b = this->Byte();
    }
    std::memcpy(&value, buffer, sizeof(T));
    return value;
  }
  /// A coordinate: mostly small grid values (so meshes have shape), sometimes a raw float or
  /// double (denormals, NaN, infinities, 1e300), sometimes huge or collapsed.
  double Coordinate(double scale, double offset)
  {
    switch (this->Byte() % 8)
    {
      case 0:
        return static_cast<double>(this->Raw<float>());
      case 1:
        return this->Raw<double>();
      default:
        return offset + scale * (static_cast<int>(this->Byte()) - 128) / 16.0;
    }
  }
  bool Done() const { return this->Offset >= this->Size; }

private:
  const std::uint8_t* Data;
  std::size_t Size;
  std::size_t Offset = 0;
};

bool FiniteArray(vtkDataArray* array)
{
  if (!array)
  {
    return true;
  }
  for (vtkIdType t = 0; t < array->GetNumberOfTuples(); ++t)
  {
    for (int c = 0; c < array->GetNumberOfComponents(); ++c)
    {
      if (!std::isfinite(array->GetComponent(t, c)))
      {
        return false;
      }
    }
  }
  return true;
}

/// On a finding: what the filters gave, for whoever fixes it.
void Describe(vtkFieldData* table)
{
  for (int a = 0; a < table->GetNumberOfArrays(); ++a)
  {
    vtkDataArray* array = table->GetArray(a);
    if (!array || array->GetNumberOfTuples() == 0)
    {
      continue;
    }
    std::fprintf(stderr, "%s[0]:", array->GetName());
    for (int c = 0; c < array->GetNumberOfComponents(); ++c)
    {
      std::fprintf(stderr, " %g", array->GetComponent(0, c));
    }
    std::fprintf(stderr, "\n");
  }
}

const double Scales[] = { 1e-9, 1e-3, 1.0, 1e3, 1e9 };
const double Offsets[] = { 0.0, 1.0, 1e4, 1e9, 1e12 };
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  if (size > 4096)
  {
    return 0;
  }
  vtkObject::GlobalWarningDisplayOff(); // errors on bad input are expected, not findings
  Bytes in(data, size);
  const std::uint8_t header = in.Byte();
  const bool single = (header & 1) != 0;
  const double scale = Scales[(header >> 1) % 5];
  const double offset = Offsets[(header >> 4) % 5];

  const int pointCount = 1 + in.Byte() % 96;
  vtkNew<vtkPoints> points;
  points->SetDataType(single ? VTK_FLOAT : VTK_DOUBLE);
  points->SetNumberOfPoints(pointCount);
  for (int p = 0; p < pointCount; ++p)
  {
    const double x = in.Coordinate(scale, offset);
    const double y = in.Coordinate(scale, offset);
    const double z = in.Coordinate(scale, offset);
    points->SetPoint(p, x, y, z);
  }
  vtkNew<vtkPolyData> mesh;
  mesh->SetPoints(points);

  // Polygons and strips: sizes 0..7, indices mostly in range, sometimes not.
  vtkNew<vtkCellArray> polys;
  vtkNew<vtkCellArray> strips;
  const int cellCount = in.Byte() % 128;
  for (int c = 0; c < cellCount && !in.Done(); ++c)
  {
    const std::uint8_t kind = in.Byte();
    const int cellSize = kind % 8;
    vtkIdType ids[8];
    for (int k = 0; k < cellSize; ++k)
    {
      const std::uint8_t index = in.Byte();
      ids[k] = index < 250 ? index % pointCount : (index == 250 ? -1 : pointCount + index);
    }
    ((kind & 0x80) ? strips.Get() : polys.Get())->InsertNextCell(cellSize, ids);
  }
  mesh->SetPolys(polys);
  mesh->SetStrips(strips);

  // Normals: none, computed by the filter; or given, possibly zero, NaN or not unit.
  const std::uint8_t normalKind = in.Byte();
  if (normalKind % 3 != 0)
  {
    vtkNew<vtkFloatArray> normals;
    normals->SetName("Normals");
    normals->SetNumberOfComponents(3);
    normals->SetNumberOfTuples(pointCount);
    for (int p = 0; p < pointCount; ++p)
    {
      const double n[3] = { in.Coordinate(1.0, 0.0), in.Coordinate(1.0, 0.0),
        in.Coordinate(1.0, 0.0) };
      normals->SetTuple(p, n);
    }
    mesh->GetPointData()->SetNormals(normals);
  }

  // Camera, light and actor matrix around the mesh's scale and offset.
  vtkNew<vtkCamera> camera;
  camera->SetPosition(in.Coordinate(scale, offset), in.Coordinate(scale, offset),
    offset + scale * (4.0 + in.Byte() % 8));
  camera->SetFocalPoint(offset, offset, offset);
  camera->SetParallelProjection((in.Byte() & 1) != 0);
  vtkNew<vtkLight> light;
  const std::uint8_t lightKind = in.Byte();
  light->SetPositional((lightKind & 1) != 0);
  light->SetPosition(
    in.Coordinate(scale, offset), in.Coordinate(scale, offset), in.Coordinate(scale, offset));
  light->SetFocalPoint(offset, offset, offset);
  vtkNew<vtkAssembly> actor; // a concrete vtkProp3D without a rendering backend
  if ((lightKind & 2) != 0)
  {
    vtkNew<vtkMatrix4x4> matrix;
    for (int k = 0; k < 12; ++k)
    {
      matrix->SetElement(k / 4, k % 4, in.Coordinate(1.0, 0.0));
    }
    actor->SetUserMatrix(matrix);
  }

  vtkNew<vtkRenderer> view; // the camera and the lights, as a renderer holds them
  view->SetActiveCamera(camera);
  if ((lightKind & 4) != 0)
  {
    view->AddLight(light);
  }
  vtkNew<vtkHighlightClusterFilter> clusters;
  clusters->SetInputData(mesh);
  clusters->SetRenderer(view);
  if ((lightKind & 8) != 0)
  {
    clusters->SetProp3D(actor);
  }
  clusters->SetSpecularThreshold(0.6 + 0.05 * (in.Byte() % 8));
  vtkNew<vtkHighlightProjectorFilter> projectors;
  projectors->SetInputConnection(clusters->GetOutputPort());
  const int searchModes[] = { vtkHighlightClusterFilter::Exhaustive,
    vtkHighlightClusterFilter::Exact, vtkHighlightClusterFilter::Randomized };
  for (const int search : searchModes)
  {
    clusters->SetSearchMode(search);
    for (int up = vtkHighlightProjectorFilter::OBB; up <= vtkHighlightProjectorFilter::Curvature;
         ++up)
    {
      projectors->SetUpVectorMode(up);
      projectors->SetProjectionMode(in.Byte() & 1);
      projectors->Update();
      vtkPolyData* output = projectors->GetOutput();
      vtkFieldData* table = output->GetFieldData();
      const bool finite = FiniteArray(table->GetArray("HighlightProjectorUp")) &&
        FiniteArray(table->GetArray("HighlightProjectorLook")) &&
        FiniteArray(table->GetArray("HighlightProjectorMatrix"));
      if (!finite)
      {
        Describe(table);
      }
      Check(FiniteArray(table->GetArray("HighlightProjectorUp")), "finite HighlightProjectorUp");
      Check(
        FiniteArray(table->GetArray("HighlightProjectorLook")), "finite HighlightProjectorLook");
      Check(FiniteArray(table->GetArray("HighlightProjectorMatrix")),
        "finite HighlightProjectorMatrix");
      Check(FiniteArray(output->GetPointData()->GetArray("ToonIntensity")), "finite ToonIntensity");
    }
  }
  return 0;
}
