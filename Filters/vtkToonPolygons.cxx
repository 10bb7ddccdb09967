// SPDX-License-Identifier: BSD-3-Clause
#include "vtkToonPolygons.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

void vtkToonPolygons::Collect(vtkPolyData* mesh)
{
  this->Offsets.assign(1, 0);
  this->Connectivity.clear();
  auto polys = vtk::TakeSmartPointer(mesh->GetPolys()->NewIterator());
  for (polys->GoToFirstCell(); !polys->IsDoneWithTraversal(); polys->GoToNextCell())
  {
    vtkIdType size;
    const vtkIdType* ids;
    polys->GetCurrentCell(size, ids);
    this->Connectivity.insert(this->Connectivity.end(), ids, ids + size);
    this->Offsets.push_back(static_cast<std::int64_t>(this->Connectivity.size()));
  }
  auto strips = vtk::TakeSmartPointer(mesh->GetStrips()->NewIterator());
  for (strips->GoToFirstCell(); !strips->IsDoneWithTraversal(); strips->GoToNextCell())
  {
    vtkIdType size;
    const vtkIdType* ids;
    strips->GetCurrentCell(size, ids);
    for (vtkIdType k = 0; k + 2 < size; ++k)
    {
      const bool odd = (k % 2) != 0;
      this->Connectivity.push_back(ids[k]);
      this->Connectivity.push_back(ids[odd ? k + 2 : k + 1]);
      this->Connectivity.push_back(ids[odd ? k + 1 : k + 2]);
      this->Offsets.push_back(static_cast<std::int64_t>(this->Connectivity.size()));
    }
  }
}
