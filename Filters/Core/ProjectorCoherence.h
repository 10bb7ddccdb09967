// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file ProjectorCoherence.h
 * @brief Projectors that follow their tracked highlight smoothly from one execution to the
 *        next, and patterns that fade in and out instead of popping.
 *
 * The paper places each projector afresh every frame. Its up vector then jumps whenever the
 * construction's answer does: a sign flip of a symmetric axis, a swap between two nearly
 * equal axes of a round highlight, the reference axis switching, an OBB optimizer landing on
 * another box. Here each tracked cluster (ClusterTracking.h) keeps its last frame, and the
 * new one is found from it:
 * - N_m, P_m and the half-size move toward the fresh construction's by the fraction
 *   alpha = 1 - exp(-1 / TimeConstant) per execution (exponential smoothing; a time
 *   constant of 0 follows at once); N_m turns by at most MaximumTilt degrees, unless it
 *   would then be more than MaximumLag behind the fresh N_m, and P_m is never more than a
 *   quarter of the half-size behind the fresh P_m, so a highlight that keeps moving (a fast
 *   orbit) is followed with a bounded lag;
 * - the previous up vector is carried to the new plane by the rotation that takes the old
 *   N_m to the new one (parallel transport), so a turning surface does not spin it;
 * - the fresh up vector, with the sign nearer the carried one, is the target, unless the
 *   cluster is near-isotropic (anisotropy below Hysteresis x IsotropyTolerance), the
 *   construction fell back to the reference axis, or its axis jumped by more than
 *   ConfirmAngle since the last execution (as an axis, either sign): then the carried vector
 *   is kept. A jump that the next execution repeats is a real change and is followed; a
 *   construction flapping between two answers is never followed;
 * - the up vector turns toward the target by alpha of the angle, at most MaximumTurn
 *   degrees per execution.
 * A new track starts from the fresh projector. Its pattern fades in over FadeFrames
 * executions (opacity 1 / FadeFrames, 2 / FadeFrames, ..., 1) unless it is there from the
 * first execution; a track that ends keeps its last projector and fades out the same way
 * (monotonically, to 0, then it is dropped).
 */
#ifndef ToonHighlights_ProjectorCoherence_h
#define ToonHighlights_ProjectorCoherence_h

#include "HighlightProjector.h"

#include <cstdint>
#include <map>
#include <utility>
#include <vector>

namespace toon
{

struct CoherenceParameters
{
  double TimeConstant = 4.0; ///< executions (>= 0) for 63% of a change of P_m, N_m, size, up
  double MaximumTurn = 1.5;  ///< degrees the up vector may turn about N_m per execution (> 0)
  double MaximumTilt = 1.5;  ///< degrees N_m may turn per execution (> 0) ...
  double MaximumLag = 15.0;  ///< ... unless it would fall more than this behind (degrees)
  double Hysteresis = 2.0;   ///< hold the axis below this times IsotropyTolerance (>= 1)
  /// A fresh axis more than this many degrees from the last execution's is a jump, followed
  /// only when the next execution confirms it.
  double ConfirmAngle = 15.0;
  int FadeFrames = 4; ///< executions to fade in or out (0: no fades)
};

/// A projector whose track ended, drawn while it fades out.
struct FadingProjector
{
  std::int32_t Track = 0;
  std::int32_t Pattern = 0; ///< its pattern's identity (PatternOf)
  Projector Last;
  double Opacity = 0.0;
  std::vector<std::int64_t> Members; ///< the cluster's points when it was last seen
};

class ProjectorCoherence
{
public:
  /**
   * Starts an execution. `repeat`: the same frame again (the caller's input did not change,
   * only a parameter of the projectors did), so the execution replaces the last one instead
   * of following it: every track starts from where it was before the last execution (no
   * smoothing step taken twice, no pattern fading in again).
   */
  void Begin(bool repeat);

  /**
   * The projector to draw for the cluster of track `track` (age `age`: 0 when it is new),
   * given today's construction `fresh` for it, and the pattern's opacity. `shown` false (a
   * pattern selection hides the cluster's pattern): the projector is followed all the same
   * and the opacity falls toward 0 by the fade step, so a pattern hidden and shown again
   * fades out and in where it is, without turning.
   */
  Projector Follow(std::int32_t track, std::int32_t age, const Projector& fresh,
    const ClusterGeometry& cluster, const std::vector<std::int64_t>& members,
    const ProjectorParameters& parameters, const CoherenceParameters& coherence, double& opacity,
    bool shown = true);

  /**
   * Before an execution's Follow() calls, given its clusters' tracks, ages (0: new),
   * constructions and whether each is shown (the pattern selection): where highlights
   * merged, the merged cluster continues the pattern nearest its new centre. A shown
   * cluster of a known track takes the state of a track that ended in this execution (no
   * cluster has it) when that track's pattern was whole, lay on the cluster (a point of it
   * within the pattern's half-size of its centre), and sat nearer the cluster's new centre
   * than the cluster's own pattern did; its own state goes to the ended track, which fades
   * out where the cluster's pattern was. Whichever pattern the cluster keeps glides to the
   * new centre (its P_m may lag by the distance it had, shrinking by the smoothing's step
   * each execution), and the others fade in place, instead of the oldest track's pattern
   * leaping to the merged centre. Clusters in order, the nearest ended track first, each
   * taken once; all patterns whole (opacity 1), so each track's opacity still moves by at
   * most one fade step. Returns the trades: (the cluster's track, the ended track whose
   * state it took), so that what the caller keeps per track can be traded alike.
   */
  std::vector<std::pair<std::int32_t, std::int32_t>> Inherit(
    const std::vector<std::int32_t>& tracks, const std::vector<std::int32_t>& ages,
    const std::vector<Projector>& fresh, const std::vector<ClusterGeometry>& clusters,
    const std::vector<bool>& shown);

  /// Ends an execution: the tracks not followed in it fade out, and those still visible
  /// are appended to `fading` in increasing track order.
  void End(const CoherenceParameters& coherence, std::vector<FadingProjector>& fading);

  /// Forgets every track (a new mesh, coherence switched off).
  void Reset();

  /// Whether an execution has ended since the last Reset().
  bool HasHistory() const { return this->History; }

  /// Whether a followed projector's frame moved in this execution by more than 0.05 degrees
  /// (up vector, N_m) or a thousandth of its size (P_m, the size): smoothing still under way.
  bool Moving() const { return this->Moved; }

  /**
   * The identity of the pattern track `track` draws: the track it first appeared with, or
   * after a merge (Inherit) the one it continues; `track` itself when unknown. Follows what
   * is drawn, so a pattern's motion is measured by it rather than by the track.
   */
  std::int32_t PatternOf(std::int32_t track) const
  {
    const auto found = this->States.find(track);
    return found != this->States.end() ? found->second.Pattern : track;
  }

  /// Whether track `track`'s pattern was followed and shown in the last execution.
  bool WasShown(std::int32_t track) const
  {
    const auto found = this->States.find(track);
    return found != this->States.end() && found->second.Shown;
  }

private:
  struct State
  {
    Projector Last;
    ProjectorFrame Frame;
    double Opacity = 1.0;
    bool Seen = false;
    std::vector<std::int64_t> Members;
    Vector3 Goal{ 0, 1, 0 }; ///< the construction's up vector in the last execution
    bool Shown = true;       ///< followed in the last execution (not fading out)
    /// How far P_m may lag beyond the usual bound: set by Inherit() to the distance to the
    /// merged cluster's centre, shrinking as the smoothing closes it (a glide, not a leap).
    double Glide = 0.0;
    std::int32_t Pattern = 0; ///< PatternOf
  };
  std::map<std::int32_t, State> States;
  bool History = false;
  bool Moved = false;
  // What Begin(false) saw: the state a repeated frame starts from.
  std::map<std::int32_t, State> Before;
  bool HistoryBefore = false;
};

}

#endif
