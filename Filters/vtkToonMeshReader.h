// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkToonMeshReader
 * @brief   Reads a surface mesh from OFF, PLY, OBJ, STL, VTP, VTU or legacy VTK by extension.
 *
 * OFF (CGAL's data sets) is parsed here; the other formats go to VTK's readers, VTK's XML
 * files through vtkToonXMLPolyDataReader / vtkToonXMLUnstructuredGridReader, which read them
 * with any expat (VTK 9.2's own readers fail on appended data with Debian 12's current one);
 * a .vtu gives its boundary surface (vtkGeometryFilter). Failures
 * (missing or unreadable file, unknown extension, malformed content) leave an empty output,
 * raise vtkErrorMacro and keep a one-line description in GetErrorMessage(), which the
 * command-line tools print as is.
 */
#ifndef vtkToonMeshReader_h
#define vtkToonMeshReader_h

#include "ToonHighlightsFiltersModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

#include <string> // for std::string

class TOONHIGHLIGHTSFILTERS_EXPORT vtkToonMeshReader : public vtkPolyDataAlgorithm
{
public:
  static vtkToonMeshReader* New();
  vtkTypeMacro(vtkToonMeshReader, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The mesh file; its extension (case-insensitive) picks the format.
  vtkSetStdStringFromCharMacro(FileName);
  vtkGetCharFromStdStringMacro(FileName);
  ///@}

  /// The last failure, or an empty string after a successful read.
  const char* GetErrorMessage() const { return this->ErrorMessage.c_str(); }

  /// True when the extension of `fileName` is one this reader handles.
  static bool CanReadFileExtension(const char* fileName);

protected:
  vtkToonMeshReader();
  ~vtkToonMeshReader() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  std::string FileName;
  std::string ErrorMessage;

private:
  vtkToonMeshReader(const vtkToonMeshReader&) = delete;
  void operator=(const vtkToonMeshReader&) = delete;

  bool Fail(const std::string& message);
};

#endif
