// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkToonXMLPolyDataReader
 * @brief   vtkXMLPolyDataReader reading .vtp files with any expat.
 *
 * VTK 9.2's reader fails on every file with appended data once the system's expat has reparse
 * deferral (Debian 12's current libexpat1); this one parses through vtkToonXMLDataParser
 * (expat's reparse deferral turned off) and is otherwise VTK's reader, properties and all.
 * vtkToonMeshReader and the ParaView plugin's reader use it.
 */
#ifndef vtkToonXMLPolyDataReader_h
#define vtkToonXMLPolyDataReader_h

#include "ToonHighlightsFiltersModule.h" // for export macro
#include "vtkXMLPolyDataReader.h"

class TOONHIGHLIGHTSFILTERS_EXPORT vtkToonXMLPolyDataReader : public vtkXMLPolyDataReader
{
public:
  static vtkToonXMLPolyDataReader* New();
  vtkTypeMacro(vtkToonXMLPolyDataReader, vtkXMLPolyDataReader);
  void PrintSelf(ostream& os, vtkIndent indent) override;

protected:
  vtkToonXMLPolyDataReader() = default;
  ~vtkToonXMLPolyDataReader() override = default;

  void CreateXMLParser() override;

private:
  vtkToonXMLPolyDataReader(const vtkToonXMLPolyDataReader&) = delete;
  void operator=(const vtkToonXMLPolyDataReader&) = delete;
};

#endif
