// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file ClusterTracking.h
 * @brief Identities of highlight clusters across executions (frames of an animation).
 *
 * Each execution of the cluster search finds its clusters afresh; tracking matches them to
 * the previous execution's so that a highlight keeps one id while it persists, and what is
 * drawn on it (the projector, its pattern, its fade) can follow it smoothly.
 *
 * Matching, in time proportional to the highlights (both sides have member lists):
 * 1. Overlap: a previous track and a current cluster of the same light overlap by the
 *    points they share. Each previous track has one heir: the current cluster holding most
 *    of its points (ties: the lower cluster index). A cluster that is the heir of several
 *    tracks (a merge) keeps the oldest of them (ties: the lower id); the others end. A track
 *    whose points went to several clusters (a split) lives on in its heir; the other
 *    children are new tracks.
 * 2. Sliding: a cluster that overlaps no track (it slid off its old vertices, as a
 *    highlight does on a coarse mesh when the camera turns) takes the nearest track of its
 *    light that overlaps no cluster, when their centres are closer than the larger of the
 *    two reaches (the caller's radius: the cluster's size plus the mesh's spacing). Pairs
 *    are taken nearest first (ties: lower cluster index, then lower id).
 * 3. The rest are new tracks, with ids counted up from 0: an id is never given twice
 *    before Reset(), so no cluster can claim a track that ended.
 * The age of a track is the number of executions since it appeared (0 when new).
 * Deterministic: the same sequence of inputs gives the same ids.
 */
#ifndef ToonHighlights_ClusterTracking_h
#define ToonHighlights_ClusterTracking_h

#include "Coordinates.h"

#include <array>
#include <cstdint>
#include <vector>

namespace toon
{

/// One execution's clusters as tracking sees them.
struct TrackingInput
{
  /// Cluster c's points, in increasing order: Members[Offsets[c] .. Offsets[c + 1]), the
  /// last one up to the end (the cluster filter's HighlightMemberIds / MemberOffset).
  const std::vector<std::int64_t>* Members = nullptr;
  const std::vector<std::int64_t>* Offsets = nullptr;
  std::vector<std::array<double, 3>> Centers;
  std::vector<double> Reach; ///< how far the cluster may slide and keep its track
  std::vector<int> Lights;   ///< the light that made the cluster
};

struct TrackState
{
  std::int32_t Id = 0;
  std::int32_t Age = 0;
};

/**
 * The reach of each cluster for TrackingInput: its radius (the largest distance of a member
 * from its centre) plus `slide`. `points` holds xyz per point; the members and offsets are
 * as in TrackingInput.
 */
std::vector<double> ClusterReach(Coordinates points, const std::vector<std::int64_t>& members,
  const std::vector<std::int64_t>& offsets, const std::vector<std::array<double, 3>>& centers,
  double slide);

class ClusterTracker
{
public:
  /// The track of each cluster of `input` (one entry per cluster), which becomes the
  /// previous execution for the next call.
  std::vector<TrackState> Update(const TrackingInput& input);

  /// Forgets every track; ids start from 0 again.
  void Reset();

  /// Tracks alive after the last Update().
  std::size_t NumberOfTracks() const { return this->Tracks.size(); }

private:
  struct Track
  {
    TrackState State;
    std::array<double, 3> Center;
    double Reach;
    int Light;
  };
  /// The previous track of each (point, light): open addressing (no allocation per point;
  /// rebuilt each Update() in time proportional to the tracks' points).
  class OwnerTable
  {
  public:
    void Build(const std::vector<std::int64_t>& members, const std::vector<std::int64_t>& offsets,
      const std::vector<Track>& tracks);
    /// The track of `light` holding `key`, or -1.
    std::int32_t Find(std::int64_t key, int light) const;

  private:
    std::size_t Slot(std::int64_t key, int light) const
    {
      const std::uint64_t mixed =
        (static_cast<std::uint64_t>(key) ^ (static_cast<std::uint64_t>(light) << 48)) *
        0x9E3779B97F4A7C15ULL;
      return static_cast<std::size_t>(mixed >> 32) & this->Mask;
    }
    std::vector<std::int64_t> Keys;
    std::vector<int> Lights;
    std::vector<std::int32_t> Owner; ///< -1: an empty slot
    std::size_t Mask = 0;
  };

  std::vector<Track> Tracks;
  std::vector<std::int64_t> Members; ///< the previous execution's, as in TrackingInput
  std::vector<std::int64_t> Offsets;
  OwnerTable Owners;
  std::int32_t NextId = 0;
};

}

#endif
