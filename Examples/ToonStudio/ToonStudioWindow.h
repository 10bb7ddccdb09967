// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   ToonStudioWindow
 * @brief   ToonStudio's main window: ParaView's pipeline browser, properties panel, menus and
 *          render views, opening the default toon scene at start.
 *
 * At start it shows the default scene of toon-render (the Toon Sphere source) with the
 * "Toon Highlights" representation in the first render view, unless data files were given on
 * the command line (they open as in ParaView). File > Open opens any file ParaView or the
 * plugin reads (.off included). With TOONSTUDIO_WINDOW_SCREENSHOT set to a .png path, the
 * window takes a fixed size, is saved there two seconds after the scene has rendered (and
 * once its patterns settled, see pqToonSettling), and the application quits (used by the
 * tests and for the README's picture).
 */
#ifndef ToonStudioWindow_h
#define ToonStudioWindow_h

#include <QMainWindow>
#include <QTimer>

class QDockWidget;
class pqDataRepresentation;

class ToonStudioWindow : public QMainWindow
{
  Q_OBJECT
  using Superclass = QMainWindow;

public:
  ToonStudioWindow(QWidget* parent = nullptr, Qt::WindowFlags flags = Qt::WindowFlags());
  ~ToonStudioWindow() override = default;

private:
  /// Opens the default scene once the built-in server and the first view exist.
  void openDefaultScene();
  /// A new surface representation becomes Toon Highlights.
  void showToon(pqDataRepresentation* representation);
  /// In screenshot mode (TOONSTUDIO_WINDOW_SCREENSHOT): a fixed layout, then the picture.
  void startScreenshot();
  void saveWindowScreenshot();
  /// Whether a shown Toon Highlights representation still draws frames to settle.
  bool patternsSettling();

  int Attempts = 0;
  int SettleWaits = 0;
  bool SettledOnce = false;
  QTimer SceneTimer;
  QTimer ScreenshotTimer;
  QDockWidget* PipelineDock = nullptr;
  QDockWidget* PropertiesDock = nullptr;

  ToonStudioWindow(const ToonStudioWindow&) = delete;
  void operator=(const ToonStudioWindow&) = delete;
};

#endif
