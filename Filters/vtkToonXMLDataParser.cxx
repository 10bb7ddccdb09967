// SPDX-License-Identifier: BSD-3-Clause
#include "vtkToonXMLDataParser.h"

#include "vtkObjectFactory.h"

#include <dlfcn.h>

vtkStandardNewMacro(vtkToonXMLDataParser);

namespace
{
/// XML_Bool XML_SetReparseDeferralEnabled(XML_Parser, XML_Bool) of expat >= 2.6.
using SetReparseDeferral = unsigned char (*)(void*, unsigned char);

SetReparseDeferral FindSetReparseDeferral()
{
  // The expat VTK links (Debian's ParaView: the system's libexpat.so.1) is already loaded:
  // RTLD_NOLOAD finds it without loading another copy. RTLD_DEFAULT covers a process that has
  // it in its global scope under another name. A VTK with its own mangled expat (VTK 9.2
  // bundles 2.4) has no deferral, and neither lookup finds one.
  void* symbol = nullptr;
  if (void* expat = dlopen("libexpat.so.1", RTLD_LAZY | RTLD_NOLOAD))
  {
    symbol = dlsym(expat, "XML_SetReparseDeferralEnabled");
    dlclose(expat);
  }
  if (!symbol)
  {
    symbol = dlsym(RTLD_DEFAULT, "XML_SetReparseDeferralEnabled");
  }
  return reinterpret_cast<SetReparseDeferral>(symbol);
}

SetReparseDeferral ReparseDeferralSwitch()
{
  static const SetReparseDeferral function = FindSetReparseDeferral();
  return function;
}
}

bool vtkToonXMLDataParser::ExpatHasReparseDeferral()
{
  return ReparseDeferralSwitch() != nullptr;
}

int vtkToonXMLDataParser::CreateParser()
{
  if (!this->Superclass::CreateParser())
  {
    return 0;
  }
  if (const SetReparseDeferral disable = ReparseDeferralSwitch())
  {
    disable(this->Parser, 0);
  }
  return 1;
}

void vtkToonXMLDataParser::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ExpatHasReparseDeferral: " << (ExpatHasReparseDeferral() ? "yes" : "no") << "\n";
}
