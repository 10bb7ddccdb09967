// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkToonXMLDataParser
 * @brief   VTK's XML data parser with expat's reparse deferral turned off.
 *
 * Expat 2.6 (and Debian 12's libexpat1 from 2.5.0-1+deb12u2 on, which backports it) may hold
 * back the events of a token until more input arrives ("reparse deferral", against
 * CVE-2023-52425). VTK 9.2's vtkXMLDataParser feeds the opening tag of <AppendedData> one
 * byte at a time and stops reading once it has seen it, so with deferral the tag's event never
 * comes, the parser runs on into the binary data and every .vtp/.vtu with appended data fails
 * ("not well-formed (invalid token)"). This parser turns deferral off on each expat parser it
 * creates, which gives back the behaviour VTK was written for.
 *
 * The switch, XML_SetReparseDeferralEnabled, is looked up at run time in the expat that VTK
 * uses, so the same build works with an expat that has it and with one that does not (there
 * nothing needs to change).
 */
#ifndef vtkToonXMLDataParser_h
#define vtkToonXMLDataParser_h

#include "ToonHighlightsFiltersModule.h" // for export macro
#include "vtkXMLDataParser.h"

class TOONHIGHLIGHTSFILTERS_EXPORT vtkToonXMLDataParser : public vtkXMLDataParser
{
public:
  static vtkToonXMLDataParser* New();
  vtkTypeMacro(vtkToonXMLDataParser, vtkXMLDataParser);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// True when the process's expat has reparse deferral (and so needs it turned off).
  static bool ExpatHasReparseDeferral();

protected:
  vtkToonXMLDataParser() = default;
  ~vtkToonXMLDataParser() override = default;

  int CreateParser() override;

private:
  vtkToonXMLDataParser(const vtkToonXMLDataParser&) = delete;
  void operator=(const vtkToonXMLDataParser&) = delete;
};

#endif
