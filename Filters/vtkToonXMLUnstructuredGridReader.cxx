// SPDX-License-Identifier: BSD-3-Clause
#include "vtkToonXMLUnstructuredGridReader.h"

#include "vtkObjectFactory.h"
#include "vtkToonXMLDataParser.h"

vtkStandardNewMacro(vtkToonXMLUnstructuredGridReader);

void vtkToonXMLUnstructuredGridReader::CreateXMLParser()
{
  if (this->XMLParser)
  {
    this->DestroyXMLParser();
  }
  this->XMLParser = vtkToonXMLDataParser::New();
}

void vtkToonXMLUnstructuredGridReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
