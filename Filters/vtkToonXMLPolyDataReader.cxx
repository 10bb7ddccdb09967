// SPDX-License-Identifier: BSD-3-Clause
#include "vtkToonXMLPolyDataReader.h"

#include "vtkObjectFactory.h"
#include "vtkToonXMLDataParser.h"

vtkStandardNewMacro(vtkToonXMLPolyDataReader);

void vtkToonXMLPolyDataReader::CreateXMLParser()
{
  if (this->XMLParser)
  {
    this->DestroyXMLParser();
  }
  this->XMLParser = vtkToonXMLDataParser::New();
}

void vtkToonXMLPolyDataReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
