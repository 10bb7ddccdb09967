// SPDX-License-Identifier: BSD-3-Clause
#include "vtkToonArrayChanges.h"

#include "vtkDataArray.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationIdTypeKey.h"
#include "vtkInformationObjectBaseKey.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"

vtkStandardNewMacro(vtkToonArrayChanges);

vtkInformationKeyMacro(vtkToonArrayChanges, SINCE, IdType);
vtkInformationKeyMacro(vtkToonArrayChanges, UNTIL, IdType);
vtkInformationKeyRestrictedMacro(vtkToonArrayChanges, INDICES, ObjectBase, "vtkIdTypeArray");

vtkIdTypeArray* vtkToonArrayChanges::Begin(
  vtkDataArray* array, vtkMTimeType since, std::size_t count)
{
  array->Modified();
  vtkInformation* information = array->GetInformation();
  vtkNew<vtkIdTypeArray> indices;
  indices->SetNumberOfValues(static_cast<vtkIdType>(count));
  information->Set(SINCE(), static_cast<vtkIdType>(since));
  information->Set(UNTIL(), static_cast<vtkIdType>(array->GetMTime()));
  information->Set(INDICES(), indices);
  return indices;
}

void vtkToonArrayChanges::RecordEverything(vtkDataArray* array)
{
  array->Modified();
  if (array->HasInformation())
  {
    vtkInformation* information = array->GetInformation();
    information->Remove(SINCE());
    information->Remove(UNTIL());
    information->Remove(INDICES());
  }
}

vtkIdTypeArray* vtkToonArrayChanges::Since(vtkDataArray* array, vtkMTimeType held)
{
  if (!array || !array->HasInformation())
  {
    return nullptr;
  }
  vtkInformation* information = array->GetInformation();
  if (!information->Has(SINCE()) || !information->Has(UNTIL()) ||
    static_cast<vtkMTimeType>(information->Get(SINCE())) != held ||
    static_cast<vtkMTimeType>(information->Get(UNTIL())) != array->GetMTime())
  {
    return nullptr;
  }
  return vtkIdTypeArray::SafeDownCast(information->Get(INDICES()));
}
