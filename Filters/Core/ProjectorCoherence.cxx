// SPDX-License-Identifier: BSD-3-Clause
#include "ProjectorCoherence.h"

#include "Geometry.h"

#include <algorithm>
#include <cmath>

namespace toon
{
namespace
{
constexpr double Pi = 3.14159265358979323846;

/// `v` rotated by `angle` (radians) about the unit `axis` (Rodrigues).
Vector3 Rotated(const Vector3& v, const Vector3& axis, double angle)
{
  const double c = std::cos(angle);
  const double s = std::sin(angle);
  return Add(Add(Scaled(v, c), Scaled(Cross(axis, v), s)), Scaled(axis, Dot(axis, v) * (1.0 - c)));
}

/// `v` carried by the rotation that takes the unit `from` to the unit `to` along their
/// great circle.
Vector3 Transported(const Vector3& v, const Vector3& from, const Vector3& to)
{
  Vector3 axis = Cross(from, to);
  const double sine = Length(axis);
  const double cosine = Dot(from, to);
  if (!(sine > 1e-12))
  {
    return v; // the same plane (or the opposite side, where no rotation is preferred)
  }
  axis = Scaled(axis, 1.0 / sine);
  return Rotated(v, axis, std::atan2(sine, cosine));
}

bool Finite(const Projector& p)
{
  const auto finite = [](const double* v, int n)
  { return std::all_of(v, v + n, [](double x) { return std::isfinite(x); }); };
  return finite(p.Matrix.data(), 16) && finite(p.RelativeMatrix.data(), 16) &&
    finite(p.DepthRange.data(), 2) && finite(p.Position.data(), 3) && std::isfinite(p.Extent);
}

ProjectorFrame FrameOf(const Projector& p)
{
  ProjectorFrame frame;
  frame.Center = p.Center;
  frame.Normal = Scaled(p.Look, -1.0);
  frame.Up = p.Up;
  frame.Right = p.Right;
  frame.HalfSize = p.HalfSize;
  return frame;
}
}

Projector ProjectorCoherence::Follow(std::int32_t track, std::int32_t age, const Projector& fresh,
  const ClusterGeometry& cluster, const std::vector<std::int64_t>& members,
  const ProjectorParameters& parameters, const CoherenceParameters& coherence, double& opacity,
  bool shown)
{
  const double fadeStep = coherence.FadeFrames > 0 ? 1.0 / coherence.FadeFrames : 1.0;
  const auto found = this->States.find(track);
  if (found == this->States.end() || age == 0)
  {
    // A new track fades in, and so does one that had no pattern (a pattern selection
    // hid it, or its fade-out ended); one known from the first execution, or older than
    // what this object saw (coherence switched on), is simply there.
    opacity = this->History && (age == 0 || found == this->States.end()) ? fadeStep : 1.0;
    opacity = shown ? opacity : 0.0;
    State& state = this->States[track];
    state = State{ fresh, FrameOf(fresh), opacity, true, members, fresh.Up, shown, 0.0, track };
    return fresh;
  }
  State& state = found->second;
  const ProjectorFrame& before = state.Frame;
  const double alpha =
    coherence.TimeConstant > 0.0 ? 1.0 - std::exp(-1.0 / coherence.TimeConstant) : 1.0;
  const ProjectorFrame target = FrameOf(fresh);

  ProjectorFrame frame;
  frame.Normal = Add(before.Normal, Scaled(Sub(target.Normal, before.Normal), alpha));
  if (!Normalize3(frame.Normal))
  {
    frame.Normal = target.Normal; // opposite normals: nothing to interpolate
  }
  {
    // At most MaximumTilt, unless that would leave N_m more than MaximumLag behind.
    const double tilt = std::acos(std::clamp(Dot(frame.Normal, before.Normal), -1.0, 1.0));
    const double behind = std::acos(std::clamp(Dot(target.Normal, before.Normal), -1.0, 1.0));
    const double most = std::max(coherence.MaximumTilt, 0.0) * Pi / 180.0;
    const double allowed = std::max(most, behind - coherence.MaximumLag * Pi / 180.0);
    Vector3 axis = Cross(before.Normal, frame.Normal);
    if (tilt > allowed && Normalize3(axis))
    {
      frame.Normal = Normalized(Rotated(before.Normal, axis, allowed));
    }
  }
  // P_m likewise, never more than a quarter of the half-size behind (or, gliding after a
  // merge, what is left of the distance it had).
  frame.Center = Add(before.Center, Scaled(Sub(target.Center, before.Center), alpha));
  const Vector3 gap = Sub(target.Center, frame.Center);
  const double glide = state.Glide > 0.25 * before.HalfSize ? (1.0 - alpha) * state.Glide : 0.0;
  const double slack = std::max(0.25 * before.HalfSize, glide);
  if (Length(gap) > slack)
  {
    frame.Center = Sub(target.Center, Scaled(gap, slack / Length(gap)));
  }

  // The previous up vector on the new plane, then toward the fresh one.
  Vector3 carried = InPlane(Transported(before.Up, before.Normal, frame.Normal), frame.Normal);
  if (!Normalize3(carried))
  {
    carried = InPlane(target.Up, frame.Normal);
    Normalize3(carried);
  }
  Vector3 goal = InPlane(target.Up, frame.Normal);
  // The construction's axis in the last execution, carried here: a jump is followed only
  // once the construction repeats it (a one-frame flip or swap is not).
  Vector3 lastGoal = InPlane(Transported(state.Goal, before.Normal, frame.Normal), frame.Normal);
  const bool confirmed = Normalize3(lastGoal) && Normalize3(goal) &&
    std::abs(Dot(goal, lastGoal)) >= std::cos(coherence.ConfirmAngle * Pi / 180.0);
  const bool hold = fresh.Source == UpSource::Reference ||
    fresh.Anisotropy < coherence.Hysteresis * parameters.IsotropyTolerance || !confirmed;
  if (hold)
  {
    goal = carried;
  }
  if (Dot(goal, carried) < 0.0)
  {
    goal = Scaled(goal, -1.0); // an axis has two signs: the nearer one
  }
  const double angle = std::atan2(Dot(Cross(carried, goal), frame.Normal), Dot(carried, goal));
  const double limit = coherence.MaximumTurn * Pi / 180.0;
  const double turn = std::clamp(alpha * angle, -limit, limit);
  const Vector3 look = Scaled(frame.Normal, -1.0);
  frame.Up = Rotated(carried, frame.Normal, turn);
  frame.Right = Normalized(Cross(look, frame.Up));
  frame.Up = Normalized(Cross(frame.Right, look));

  // The size in the new frame, smoothed.
  std::vector<Vector3> relative;
  relative.reserve(cluster.Points.size());
  double radius = 0.0;
  for (const Vector3& p : cluster.Points)
  {
    relative.push_back(Sub(p, frame.Center));
    radius = std::max(radius, Length(relative.back()));
  }
  const double size =
    PatternHalfSize(relative, frame.Up, frame.Right, cluster, parameters, fresh.HalfSize);
  frame.HalfSize = before.HalfSize + alpha * (size - before.HalfSize);

  Projector projector = FramedProjector(frame, relative, radius, parameters);
  projector.Source = fresh.Source;
  projector.Anisotropy = fresh.Anisotropy;
  projector.ConstructedUp = fresh.ConstructedUp;
  if (!Finite(projector) || !(frame.HalfSize > 0.0))
  {
    projector = fresh; // beyond what smoothing can represent (coordinates near overflow)
    frame = target;
  }
  opacity =
    shown ? std::min(1.0, state.Opacity + fadeStep) : std::max(0.0, state.Opacity - fadeStep);
  // Still moving: the frame changed by more than a twentieth of a degree or a thousandth of
  // its size in this step (smoothing converges geometrically toward a still construction).
  const double still = std::cos(0.05 * Pi / 180.0);
  this->Moved = this->Moved || Dot(frame.Up, before.Up) < still ||
    Dot(frame.Normal, before.Normal) < still ||
    Length(Sub(frame.Center, before.Center)) > 1e-3 * before.HalfSize ||
    std::abs(frame.HalfSize - before.HalfSize) > 1e-3 * before.HalfSize;
  state = State{ projector, frame, opacity, true, members, target.Up, shown, glide, state.Pattern };
  return projector;
}

std::vector<std::pair<std::int32_t, std::int32_t>> ProjectorCoherence::Inherit(
  const std::vector<std::int32_t>& tracks, const std::vector<std::int32_t>& ages,
  const std::vector<Projector>& fresh, const std::vector<ClusterGeometry>& clusters,
  const std::vector<bool>& shown)
{
  const auto whole = [](const State& state) { return state.Shown && state.Opacity >= 1.0; };
  // The tracks that ended: no cluster of this execution has them.
  std::map<std::int32_t, bool> ended; // track -> still free to take
  for (const auto& entry : this->States)
  {
    if (whole(entry.second))
    {
      ended.emplace(entry.first, true);
    }
  }
  for (const std::int32_t track : tracks)
  {
    ended.erase(track);
  }
  std::vector<std::pair<std::int32_t, std::int32_t>> traded;
  for (std::size_t c = 0; c < tracks.size() && !ended.empty(); ++c)
  {
    const auto own = this->States.find(tracks[c]);
    if (ages[c] == 0 || !shown[c] || own == this->States.end() || !whole(own->second))
    {
      continue;
    }
    const Vector3& center = fresh[c].Center;
    double nearest = Length(Sub(own->second.Last.Center, center));
    std::int32_t heir = -1;
    bool merged = false; // an ended track's pattern lay on this cluster
    // The cluster's points lie within `radius` of its P_m: a pattern farther than that plus
    // its half-size holds none of them (the slack keeps the test exact under rounding).
    const Vector3& middle = clusters[c].Center;
    double radius = 0.0;
    for (const Vector3& p : clusters[c].Points)
    {
      radius = std::max(radius, Dot(Sub(p, middle), Sub(p, middle)));
    }
    radius = std::sqrt(radius);
    for (const auto& candidate : ended)
    {
      const Projector& last = this->States[candidate.first].Last;
      const double reach = last.HalfSize * last.HalfSize;
      const double apart = Length(Sub(last.Center, middle));
      const bool on = candidate.second && !(apart > (radius + last.HalfSize) * (1.0 + 1e-9)) &&
        std::any_of(clusters[c].Points.begin(), clusters[c].Points.end(),
          [&](const Vector3& p) { return Dot(Sub(p, last.Center), Sub(p, last.Center)) <= reach; });
      merged = merged || on;
      const double distance = Length(Sub(last.Center, center));
      if (on && distance < nearest)
      {
        nearest = distance;
        heir = candidate.first;
      }
    }
    if (heir >= 0)
    {
      std::swap(own->second, this->States[heir]);
      ended[heir] = false;
      traded.emplace_back(tracks[c], heir);
    }
    if (merged)
    {
      own->second.Glide = Length(Sub(center, own->second.Frame.Center));
    }
  }
  return traded;
}

void ProjectorCoherence::End(
  const CoherenceParameters& coherence, std::vector<FadingProjector>& fading)
{
  const double fadeStep = coherence.FadeFrames > 0 ? 1.0 / coherence.FadeFrames : 1.0;
  for (auto it = this->States.begin(); it != this->States.end();)
  {
    State& state = it->second;
    state.Shown = state.Seen && state.Shown;
    if (!state.Seen)
    {
      state.Opacity -= fadeStep;
      if (state.Opacity <= 1e-9)
      {
        it = this->States.erase(it);
        continue;
      }
      fading.push_back(
        FadingProjector{ it->first, state.Pattern, state.Last, state.Opacity, state.Members });
    }
    state.Seen = false;
    ++it;
  }
  this->History = true;
}

void ProjectorCoherence::Begin(bool repeat)
{
  this->Moved = false;
  if (repeat)
  {
    this->States = this->Before;
    this->History = this->HistoryBefore;
  }
  else
  {
    this->Before = this->States;
    this->HistoryBefore = this->History;
  }
}

void ProjectorCoherence::Reset()
{
  this->States.clear();
  this->History = false;
  this->Before.clear();
  this->HistoryBefore = false;
}

}
