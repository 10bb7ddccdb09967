// SPDX-License-Identifier: BSD-3-Clause
#include "ToonStudioWindow.h"

#include "pqToonSettlingQuery.h" // from the plugin's sources

#include <pqActiveObjects.h>
#include <pqApplicationCore.h>
#include <pqCoreConfiguration.h>
#include <pqDataRepresentation.h>
#include <pqLoadDataReaction.h>
#include <pqObjectBuilder.h>
#include <pqOutputPort.h>
#include <pqParaViewBehaviors.h>
#include <pqParaViewMenuBuilders.h>
#include <pqPipelineBrowserWidget.h>
#include <pqPipelineSource.h>
#include <pqPropertiesPanel.h>
#include <pqServer.h>
#include <pqServerManagerModel.h>
#include <pqTabbedMultiViewWidget.h>
#include <pqView.h>
#include <vtkSMPVRepresentationProxy.h>
#include <vtkSMPropertyHelper.h>
#include <vtkSMProxy.h>

#include <vtkNew.h>
#include <vtkPVGeneralSettings.h>
#include <vtkPVPluginLoader.h>
#include <vtkRemotingCoreConfiguration.h>
#include <vtkSMViewProxy.h>

#include <QCoreApplication>
#include <QDir>
#include <QDockWidget>
#include <QMenuBar>
#include <QPixmap>
#include <QPointer>
#include <QTimer>

#include <cstdlib>
#include <iostream>
#include <string>

namespace
{
constexpr int MaximumAttempts = 200; // of 50 ms: the server and first view come up in ~1 s

/// Loads the ToonHighlights plugin: TOONSTUDIO_PLUGIN if set, else the one beside the
/// executable (<prefix>/lib/paraview-plugins/ToonHighlights/, the build tree's layout too).
bool LoadToonHighlightsPlugin()
{
  const char* overridden = std::getenv("TOONSTUDIO_PLUGIN");
  const QString path = overridden && *overridden
    ? QString::fromLocal8Bit(overridden)
    : QDir(QCoreApplication::applicationDirPath())
        .filePath("../lib/paraview-plugins/ToonHighlights/ToonHighlights.so");
  vtkNew<vtkPVPluginLoader> loader;
  if (!loader->LoadPlugin(QDir::cleanPath(path).toLocal8Bit().data()))
  {
    std::cerr << "toonstudio: cannot load the ToonHighlights plugin from "
              << QDir::cleanPath(path).toLocal8Bit().data() << ": "
              << (loader->GetErrorString() ? loader->GetErrorString() : "unknown error")
              << " (set TOONSTUDIO_PLUGIN to its path)\n";
    return false;
  }
  return true;
}
}

ToonStudioWindow::ToonStudioWindow(QWidget* parent, Qt::WindowFlags flags)
  : Superclass(parent, flags)
{
  this->setWindowTitle("ToonStudio");
  LoadToonHighlightsPlugin();
  this->resize(1280, 860);
  this->setCorner(Qt::BottomLeftCorner, Qt::LeftDockWidgetArea);

  // The render views in the middle, ParaView's pipeline browser and properties on the left.
  auto* views = new pqTabbedMultiViewWidget(this);
  this->setCentralWidget(views);
  auto* pipelineDock = new QDockWidget("Pipeline Browser", this);
  pipelineDock->setObjectName("pipelineBrowserDock");
  auto* pipelineBrowser = new pqPipelineBrowserWidget(pipelineDock);
  pipelineDock->setWidget(pipelineBrowser);
  this->addDockWidget(Qt::LeftDockWidgetArea, pipelineDock);
  auto* propertiesDock = new QDockWidget("Properties", this);
  propertiesDock->setObjectName("propertiesDock");
  auto* properties = new pqPropertiesPanel(propertiesDock);
  propertiesDock->setWidget(properties);
  this->addDockWidget(Qt::LeftDockWidgetArea, propertiesDock);
  this->PipelineDock = pipelineDock;
  this->PropertiesDock = propertiesDock;

  // ParaView's menus, toolbars and behaviours.
  pqParaViewMenuBuilders::buildFileMenu(*this->menuBar()->addMenu("&File"));
  pqParaViewMenuBuilders::buildEditMenu(*this->menuBar()->addMenu("&Edit"), properties);
  pqParaViewMenuBuilders::buildViewMenu(*this->menuBar()->addMenu("&View"), *this);
  pqParaViewMenuBuilders::buildSourcesMenu(*this->menuBar()->addMenu("&Sources"), this);
  pqParaViewMenuBuilders::buildFiltersMenu(*this->menuBar()->addMenu("Fi&lters"), this);
  pqParaViewMenuBuilders::buildToolsMenu(*this->menuBar()->addMenu("&Tools"));
  pqParaViewMenuBuilders::buildHelpMenu(*this->menuBar()->addMenu("&Help"));
  pqParaViewMenuBuilders::buildPipelineBrowserContextMenu(*pipelineBrowser->contextMenu(), this);
  pqParaViewMenuBuilders::buildToolbars(*this);
  new pqParaViewBehaviors(this, this);

  // A toon application: what is opened is applied at once and surfaces come up with the
  // Toon Highlights representation (plain ParaView with the plugin keeps its defaults).
  vtkPVGeneralSettings::GetInstance()->SetAutoApply(true);
  QObject::connect(pqApplicationCore::instance()->getServerManagerModel(),
    &pqServerManagerModel::representationAdded, this,
    [this](pqRepresentation* representation)
    {
      // After ParaView has chosen the type (the representation is registered first).
      QPointer<pqDataRepresentation> added(qobject_cast<pqDataRepresentation*>(representation));
      QTimer::singleShot(0, this, [this, added]() { this->showToon(added); });
    });

  this->SceneTimer.setSingleShot(true);
  QObject::connect(&this->SceneTimer, &QTimer::timeout, this, &ToonStudioWindow::openDefaultScene);
  this->ScreenshotTimer.setSingleShot(true);
  QObject::connect(
    &this->ScreenshotTimer, &QTimer::timeout, this, &ToonStudioWindow::saveWindowScreenshot);

  if (pqCoreConfiguration::instance()->dataFileNames().empty())
  {
    this->SceneTimer.start(0);
  }
}

void ToonStudioWindow::openDefaultScene()
{
  pqServer* server = pqActiveObjects::instance().activeServer();
  pqView* view = pqActiveObjects::instance().activeView();
  // With a server on the command line (--url, --server) the built-in session comes up first
  // and is replaced once the connection is made: a scene opened there would be applied on a
  // session that is gone (ParaView's Auto Apply then crashed ToonStudio).
  const auto* configuration = vtkRemotingCoreConfiguration::GetInstance();
  const std::string& url = configuration->GetServerURL();
  const bool remote = (!url.empty() && url.rfind("builtin:", 0) != 0) ||
    !configuration->GetServerResourceName().empty();
  if (!server || !view || (remote && !server->isRemote()))
  {
    if (++this->Attempts < MaximumAttempts)
    {
      this->SceneTimer.start(50);
    }
    else
    {
      std::cerr << "toonstudio: no render view came up; the default scene is not shown\n";
    }
    return;
  }
  pqObjectBuilder* builder = pqApplicationCore::instance()->getObjectBuilder();
  pqPipelineSource* sphere = builder->createSource("sources", "ToonSphere", server);
  if (!sphere)
  {
    std::cerr << "toonstudio: the ToonHighlights plugin is not loaded (no Toon Sphere source)\n";
    return;
  }
  pqDataRepresentation* display = builder->createDataRepresentation(sphere->getOutputPort(0), view);
  auto* proxy = display ? vtkSMPVRepresentationProxy::SafeDownCast(display->getProxy()) : nullptr;
  if (!proxy || !proxy->SetRepresentationType("Toon Highlights"))
  {
    std::cerr << "toonstudio: the Toon Highlights representation is not available\n";
    return;
  }
  const double orange[3] = { 0.95, 0.45, 0.2 };
  vtkSMPropertyHelper(proxy, "DiffuseColor").Set(orange, 3);
  proxy->UpdateVTKObjects();
  sphere->setModifiedState(pqProxy::UNMODIFIED); // shown as applied, like a loaded state
  pqActiveObjects::instance().setActiveSource(sphere);
  view->resetDisplay();
  view->render();
  this->startScreenshot();
}

void ToonStudioWindow::startScreenshot()
{
  if (std::getenv("TOONSTUDIO_WINDOW_SCREENSHOT") && !this->ScreenshotTimer.isActive())
  {
    // A fixed layout, then the picture once every panel has been laid out and painted.
    this->resize(1280, 860);
    this->resizeDocks({ this->PipelineDock, this->PropertiesDock }, { 170, 590 }, Qt::Vertical);
    this->PropertiesDock->setMinimumWidth(380);
    this->ScreenshotTimer.start(2000);
  }
}

void ToonStudioWindow::showToon(pqDataRepresentation* representation)
{
  auto* proxy =
    representation ? vtkSMPVRepresentationProxy::SafeDownCast(representation->getProxy()) : nullptr;
  if (!proxy || !proxy->GetProperty("Representation") ||
    std::string(vtkSMPropertyHelper(proxy, "Representation").GetAsString()) != "Surface")
  {
    return; // not a surface (outlines of large data, volumes, charts)
  }
  if (!proxy->SetRepresentationType("Toon Highlights"))
  {
    return; // no Toon Highlights for this view or data
  }
  proxy->UpdateVTKObjects();
  if (pqView* view = representation->getView())
  {
    view->render();
  }
  pqPipelineSource* source = representation->getInput();
  std::cout << "toonstudio: showing " << (source ? source->getSMName().toLocal8Bit().data() : "?")
            << " with Toon Highlights"
            << (source && source->modifiedState() != pqProxy::UNMODIFIED ? " (not applied)" : "")
            << std::endl;
  if (!pqCoreConfiguration::instance()->dataFileNames().empty())
  {
    this->startScreenshot(); // the files given on the command line are shown
  }
}

bool ToonStudioWindow::patternsSettling()
{
  // The plugin's pqToonSettling draws frames while a representation says so.
  for (pqDataRepresentation* representation :
    pqApplicationCore::instance()->getServerManagerModel()->findItems<pqDataRepresentation*>())
  {
    if (toonhighlights::Settles(representation))
    {
      return true;
    }
  }
  return false;
}

void ToonStudioWindow::saveWindowScreenshot()
{
  // The picture shows the patterns once they settled: no representation settles at two
  // checks in a row (the plugin's behaviour then has had its last look too).
  const bool settling = this->patternsSettling();
  if ((settling || !this->SettledOnce) && ++this->SettleWaits < MaximumAttempts)
  {
    this->SettledOnce = !settling;
    this->ScreenshotTimer.start(50);
    return;
  }
  const char* path = std::getenv("TOONSTUDIO_WINDOW_SCREENSHOT");
  if (!this->grab().save(QString::fromLocal8Bit(path), "PNG"))
  {
    std::cerr << "toonstudio: cannot write the window screenshot to " << path << "\n";
    QCoreApplication::exit(1);
    return;
  }
  std::cout << "toonstudio: saved the window to " << path << std::endl;
  for (pqPipelineSource* source :
    pqApplicationCore::instance()->getServerManagerModel()->findItems<pqPipelineSource*>())
  {
    std::cout << "toonstudio: " << source->getSMName().toLocal8Bit().data()
              << (source->modifiedState() == pqProxy::UNMODIFIED ? " applied" : " not applied")
              << std::endl;
  }
  QCoreApplication::exit(0); // screenshot mode ends here
}
