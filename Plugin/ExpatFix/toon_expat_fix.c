// SPDX-License-Identifier: BSD-3-Clause
/*
 * libToonExpatFix.so: a preload library that makes ParaView 5.11's own XML readers work with
 * Debian 12's expat.
 *
 * Debian 12's libexpat1 (2.5.0-1+deb12u2 and later) backports expat 2.6's reparse deferral,
 * which VTK 9.2's vtkXMLDataParser does not expect: every VTK XML file or stream with
 * appended data fails to parse ("not well-formed (invalid token)"). That includes the
 * pieces ParaView's RedistributeDataSet sends between MPI ranks, so on such a machine the
 * receiving ranks get nothing. The plugin's own readers turn deferral off on their parsers
 * (vtkToonXMLDataParser); ParaView's create theirs directly. Preloaded, this library wraps
 * the expat functions that create parsers and turns deferral off on each new parser:
 *
 *   LD_PRELOAD=/path/to/libToonExpatFix.so mpiexec -np 4 pvbatch script.py
 *
 * With an expat without reparse deferral (older, or VTK's own copy) it changes nothing.
 */
#include <dlfcn.h>
#include <stdio.h>
#include <stdlib.h>

typedef void* XML_Parser;
typedef unsigned char XML_Bool;
typedef char XML_Char;

/* The real expat function `name`: the next definition after this library, else in the
 * expat already loaded (a library dlopen'ed without RTLD_GLOBAL is not "next"), else the
 * system's expat (whoever calls a parser constructor expects expat). */
static void* RealExpatFunction(const char* name)
{
  void* symbol = dlsym(RTLD_NEXT, name);
  if (!symbol)
  {
    void* expat = dlopen("libexpat.so.1", RTLD_LAZY | RTLD_NOLOAD);
    if (!expat)
    {
      expat = dlopen("libexpat.so.1", RTLD_LAZY);
    }
    symbol = expat ? dlsym(expat, name) : NULL;
  }
  if (!symbol)
  {
    fprintf(stderr, "libToonExpatFix: expat's %s was not found\n", name);
    abort();
  }
  return symbol;
}

static XML_Parser WithoutReparseDeferral(XML_Parser parser)
{
  typedef XML_Bool (*SetReparseDeferral)(XML_Parser, XML_Bool);
  static SetReparseDeferral disable = NULL;
  static int looked = 0;
  if (!looked)
  {
    /* Absent before expat 2.6 and its backports: then there is no deferral to turn off. */
    disable = (SetReparseDeferral)dlsym(RTLD_NEXT, "XML_SetReparseDeferralEnabled");
    looked = 1;
  }
  if (parser && disable)
  {
    disable(parser, 0);
  }
  return parser;
}

XML_Parser XML_ParserCreate(const XML_Char* encoding)
{
  typedef XML_Parser (*Create)(const XML_Char*);
  static Create create = NULL;
  if (!create)
  {
    create = (Create)RealExpatFunction("XML_ParserCreate");
  }
  return WithoutReparseDeferral(create(encoding));
}

XML_Parser XML_ParserCreateNS(const XML_Char* encoding, XML_Char separator)
{
  typedef XML_Parser (*Create)(const XML_Char*, XML_Char);
  static Create create = NULL;
  if (!create)
  {
    create = (Create)RealExpatFunction("XML_ParserCreateNS");
  }
  return WithoutReparseDeferral(create(encoding, separator));
}
