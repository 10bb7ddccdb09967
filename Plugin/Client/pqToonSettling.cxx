// SPDX-License-Identifier: BSD-3-Clause
#include "pqToonSettling.h"

#include "pqToonSettlingQuery.h"

#include <pqApplicationCore.h>
#include <pqRenderView.h>
#include <pqRepresentation.h>
#include <pqServer.h>
#include <pqServerManagerModel.h>
#include <pqView.h>
#include <vtkPVLogger.h>
#include <vtkSMProxy.h>

#include <QGuiApplication>
#include <QTimer>

#include <map>

struct pqToonSettling::Watched
{
  struct View
  {
    QTimer* Timer = nullptr; ///< a child of the view: gone with it
    int Frames = 0;          ///< settle frames drawn in a row
    bool Requested = false;  ///< the next render is a settle frame
  };
  std::map<pqView*, View> Views;
};

pqToonSettling::pqToonSettling(QObject* parent)
  : Superclass(parent)
  , Internal(new Watched)
{
}

pqToonSettling::~pqToonSettling()
{
  delete this->Internal;
}

void pqToonSettling::startup()
{
  pqServerManagerModel* model = pqApplicationCore::instance()->getServerManagerModel();
  QObject::connect(model, &pqServerManagerModel::viewAdded, this, &pqToonSettling::watch);
  for (pqView* view : model->findItems<pqView*>())
  {
    this->watch(view);
  }
}

void pqToonSettling::shutdown()
{
  for (auto& watched : this->Internal->Views)
  {
    QObject::disconnect(watched.first, nullptr, this, nullptr);
    delete watched.second.Timer;
  }
  this->Internal->Views.clear();
}

void pqToonSettling::watch(pqView* view)
{
  if (!qobject_cast<pqRenderView*>(view) || this->Internal->Views.count(view) != 0)
  {
    return;
  }
  Watched::View& watched = this->Internal->Views[view];
  watched.Timer = new QTimer(view);
  watched.Timer->setSingleShot(true);
  QObject::connect(watched.Timer, &QTimer::timeout, this, [this, view]() { this->settle(view); });
  QObject::connect(view, &pqView::endRender, this, [this, view]() { this->rendered(view); });
  QObject::connect(
    view, &QObject::destroyed, this, [this, view]() { this->Internal->Views.erase(view); });
}

void pqToonSettling::rendered(pqView* view)
{
  auto found = this->Internal->Views.find(view);
  if (found == this->Internal->Views.end())
  {
    return;
  }
  Watched::View& watched = found->second;
  // A render someone else asked for (a drag, a changed property) starts a new count.
  watched.Frames = watched.Requested ? watched.Frames : 0;
  watched.Requested = false;
  watched.Timer->start(watched.Frames > 0 ? FramePause : RenderPause);
}

void pqToonSettling::settle(pqView* view)
{
  auto found = this->Internal->Views.find(view);
  if (found == this->Internal->Views.end())
  {
    return;
  }
  Watched::View& watched = found->second;
  if (QGuiApplication::mouseButtons() != Qt::NoButton)
  {
    // A drag that paused: settle frames would be full renders in the middle of it (the
    // level-of-detail geometry, ParaView's interactive renders, is for drags).
    watched.Timer->start(RenderPause);
    return;
  }
  bool settling = false;
  for (pqRepresentation* representation : view->getRepresentations())
  {
    vtkSMProxy* toon = toonhighlights::ToonPart(representation);
    if (toon && toonhighlights::Settles(toon, representation->getServer()->isRemote()))
    {
      toon->InvokeCommand("ToonSettleFrame");
      settling = true;
    }
  }
  if (settling && watched.Frames < MaximumFrames)
  {
    ++watched.Frames;
    watched.Requested = true;
    view->render();
    return;
  }
  if (watched.Frames > 0)
  {
    vtkVLogF(PARAVIEW_LOG_RENDERING_VERBOSITY(), "Toon Highlights: patterns %s after %d frames",
      settling ? "still moving" : "settled", watched.Frames);
  }
  watched.Frames = 0;
}
