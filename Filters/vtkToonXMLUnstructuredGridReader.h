// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkToonXMLUnstructuredGridReader
 * @brief   vtkXMLUnstructuredGridReader reading .vtu files with any expat.
 *
 * VTK 9.2's reader fails on every file with appended data once the system's expat has reparse
 * deferral (Debian 12's current libexpat1); this one parses through vtkToonXMLDataParser
 * (expat's reparse deferral turned off) and is otherwise VTK's reader, properties and all.
 * vtkToonMeshReader and the ParaView plugin's reader use it.
 */
#ifndef vtkToonXMLUnstructuredGridReader_h
#define vtkToonXMLUnstructuredGridReader_h

#include "ToonHighlightsFiltersModule.h" // for export macro
#include "vtkXMLUnstructuredGridReader.h"

class TOONHIGHLIGHTSFILTERS_EXPORT vtkToonXMLUnstructuredGridReader
  : public vtkXMLUnstructuredGridReader
{
public:
  static vtkToonXMLUnstructuredGridReader* New();
  vtkTypeMacro(vtkToonXMLUnstructuredGridReader, vtkXMLUnstructuredGridReader);
  void PrintSelf(ostream& os, vtkIndent indent) override;

protected:
  vtkToonXMLUnstructuredGridReader() = default;
  ~vtkToonXMLUnstructuredGridReader() override = default;

  void CreateXMLParser() override;

private:
  vtkToonXMLUnstructuredGridReader(const vtkToonXMLUnstructuredGridReader&) = delete;
  void operator=(const vtkToonXMLUnstructuredGridReader&) = delete;
};

#endif
