// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   pqToonSettlingQuery.h
 * @brief  Asks a shown Toon Highlights representation whether its patterns still settle
 *         (header only: used by the plugin's pqToonSettling and by ToonStudio, which waits
 *         for them before its window screenshot).
 */
#ifndef pqToonSettlingQuery_h
#define pqToonSettlingQuery_h

#include <pqRepresentation.h>
#include <pqServer.h>
#include <vtkClientServerStream.h>
#include <vtkPVSession.h>
#include <vtkSMProperty.h>
#include <vtkSMPropertyHelper.h>
#include <vtkSMProxy.h>
#include <vtkSMSession.h>

#include <cstring>

namespace toonhighlights
{
/// The Toon Highlights part of a shown representation (the subproxy of ParaView's
/// composite representations that the plugin's "Toon Highlights" type selects, which owns
/// the exposed ToonSettling property), or null.
inline vtkSMProxy* ToonPart(pqRepresentation* representation)
{
  vtkSMProxy* proxy = representation ? representation->getProxy() : nullptr;
  if (!proxy || !representation->isVisible() || !proxy->GetProperty("Representation"))
  {
    return nullptr;
  }
  const char* type = vtkSMPropertyHelper(proxy, "Representation").GetAsString();
  vtkSMProperty* settling = proxy->GetProperty("ToonSettling");
  return type && std::strcmp(type, "Toon Highlights") == 0 && settling ? settling->GetParent()
                                                                       : nullptr;
}

/**
 * Whether the patterns of `toon` (a ToonPart) settle, asked of the process that drew the
 * last frame: the client, or with a remote server its render root (the representation
 * answers only where it drew; ToonSettling, an information property, asks the client alone).
 */
inline bool Settles(vtkSMProxy* toon, bool remote)
{
  vtkClientServerStream ask;
  ask << vtkClientServerStream::Invoke << VTKOBJECT(toon) << "GetSettling"
      << vtkClientServerStream::End;
  vtkSMSession* session = toon->GetSession();
  const auto settlesAt = [&](vtkTypeUInt32 where)
  {
    session->ExecuteStream(where, ask, /*ignore_errors=*/false);
    bool settles = false;
    return session->GetLastResult(where).GetArgument(0, 0, &settles) && settles;
  };
  return settlesAt(vtkPVSession::CLIENT) || (remote && settlesAt(vtkPVSession::RENDER_SERVER_ROOT));
}

/// Settles() for a shown representation (false for any other kind).
inline bool Settles(pqRepresentation* representation)
{
  vtkSMProxy* toon = ToonPart(representation);
  return toon && Settles(toon, representation->getServer()->isRemote());
}
}

#endif
