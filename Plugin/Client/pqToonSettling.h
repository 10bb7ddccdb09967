// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   pqToonSettling
 * @brief   ParaView client behaviour: render views whose Toon Highlights patterns are still
 *          fading or following their highlights when the view stops get more frames.
 *
 * The patterns' fades and the projectors' smoothing advance by frames (see
 * vtkToonHighlightsRepresentation::GetSettling). ParaView renders only when something
 * changed, so a drag that ends with a pattern half faded would leave it pale. After each
 * render of a render view, once no other render follows within RenderPause ms, this
 * behaviour asks each visible Toon Highlights representation whether it settles (in the
 * process that drew the frame: the client, or a remote server's render root; see
 * pqToonSettlingQuery.h) and, while one does, sends it ToonSettleFrame and renders the view
 * again: one frame per FramePause ms, at most MaximumFrames in a row, none while a mouse
 * button is held (a drag that paused). On ParaView's MPI engine the command reaches every
 * rank, so their filters execute together. Loaded with the plugin (an auto-start
 * interface), in ParaView and in ToonStudio.
 */
#ifndef pqToonSettling_h
#define pqToonSettling_h

#include <QObject>
#include <QPointer>

class pqView;

class pqToonSettling : public QObject
{
  Q_OBJECT
  using Superclass = QObject;

public:
  pqToonSettling(QObject* parent = nullptr);
  ~pqToonSettling() override;

  /// Called by the plugin's auto-start interface: watches every render view, now and later.
  void startup();
  void shutdown();

  static constexpr int RenderPause = 40;    ///< ms after a render before asking
  static constexpr int FramePause = 15;     ///< ms between settle frames
  static constexpr int MaximumFrames = 600; ///< settle frames in a row, at most

private:
  void watch(pqView* view);
  /// After a render of `view`: ask again once it pauses.
  void rendered(pqView* view);
  /// Sends a settle frame to every representation of `view` that settles; renders if any.
  void settle(pqView* view);

  struct Watched;
  Watched* Internal;

  pqToonSettling(const pqToonSettling&) = delete;
  void operator=(const pqToonSettling&) = delete;
};

#endif
