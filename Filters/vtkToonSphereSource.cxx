// SPDX-License-Identifier: BSD-3-Clause
#include "vtkToonSphereSource.h"

#include "vtkFloatArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkLoopSubdivisionFilter.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPlatonicSolidSource.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkReverseSense.h"

vtkStandardNewMacro(vtkToonSphereSource);

vtkToonSphereSource::vtkToonSphereSource()
{
  this->SetNumberOfInputPorts(0);
}

int vtkToonSphereSource::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  vtkNew<vtkPlatonicSolidSource> icosahedron;
  icosahedron->SetSolidTypeToIcosahedron();
  // VTK's icosahedron winds its faces inward; turn them outward to match the normals.
  vtkNew<vtkReverseSense> outward;
  outward->SetInputConnection(icosahedron->GetOutputPort());
  outward->ReverseCellsOn();
  vtkNew<vtkLoopSubdivisionFilter> subdivide;
  subdivide->SetInputConnection(outward->GetOutputPort());
  subdivide->SetNumberOfSubdivisions(this->SubdivisionLevels);
  subdivide->Update();
  output->CopyStructure(subdivide->GetOutput());
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkFloatArray> normals;
  normals->SetName("Normals");
  normals->SetNumberOfComponents(3);
  const vtkIdType n = output->GetNumberOfPoints();
  points->SetNumberOfPoints(n);
  normals->SetNumberOfTuples(n);
  for (vtkIdType p = 0; p < n; ++p)
  {
    double x[3];
    output->GetPoint(p, x);
    vtkMath::Normalize(x);
    points->SetPoint(p, x);
    normals->SetTuple(p, x);
  }
  output->SetPoints(points);
  output->GetPointData()->SetNormals(normals);
  return 1;
}

void vtkToonSphereSource::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "SubdivisionLevels: " << this->SubdivisionLevels << "\n";
}
