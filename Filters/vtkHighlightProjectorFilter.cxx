// SPDX-License-Identifier: BSD-3-Clause
#include "vtkHighlightProjectorFilter.h"

#include "Geometry.h"
#include "HeldBytes.h"
#include "HighlightProjector.h"
#include "HugePages.h"
#include "PatternSelection.h"
#include "PieceMerge.h"
#include "PointGrid.h"
#include "ProjectorCoherence.h"
#include "ProjectorLabels.h"

#include "vtkCellArray.h"
#include "vtkCompositeDataSet.h"
#include "vtkDataArray.h"
#include "vtkDemandDrivenPipeline.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkMath.h"
#include "vtkMultiProcessController.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkToonArrayChanges.h"
#include "vtkToonMeshCache.h"
#include "vtkToonPieces.h"
#include "vtkToonPolygons.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <exception>
#include <functional>
#include <iterator>
#include <map>
#include <memory>
#include <numeric>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

vtkStandardNewMacro(vtkHighlightProjectorFilter);
vtkCxxSetObjectMacro(vtkHighlightProjectorFilter, Controller, vtkMultiProcessController);

namespace
{
/// A field array with `components` components named `name`, `tuples` long.
vtkSmartPointer<vtkDoubleArray> NewClusterArray(const char* name, int components, vtkIdType tuples)
{
  auto array = vtkSmartPointer<vtkDoubleArray>::New();
  array->SetName(name);
  array->SetNumberOfComponents(components);
  array->SetNumberOfTuples(tuples);
  return array;
}

/// The cluster filter's arrays the projectors are built from.
struct ClusterTable
{
  vtkDataArray* ClusterIds = nullptr; ///< per point
  const int* RawClusterIds = nullptr; ///< ClusterIds' values when it is the filter's int array
  vtkDataArray* Centers = nullptr;
  vtkDataArray* MeanNormals = nullptr;
  vtkDataArray* Peaks = nullptr;
  vtkDataArray* TrackIds = nullptr; ///< null when the clusters are not tracked
  vtkDataArray* TrackAges = nullptr;
  vtkDataArray* PixelSizes = nullptr;      ///< null when the cluster filter knew no view size
  vtkDataArray* ToViewer = nullptr;        ///< null without HighlightViewDirection
  vtkDataArray* PeakIntensities = nullptr; ///< null without HighlightPeakIntensity
  vtkDataArray* Lights = nullptr;          ///< null without HighlightLightIndex
  vtkIdType NumberOfClusters = 0;

  /// The cluster of point `p` (-1 for none).
  double ClusterOf(vtkIdType p) const
  {
    return this->RawClusterIds ? static_cast<double>(this->RawClusterIds[p])
                               : this->ClusterIds->GetTuple1(p);
  }

  int TrackOf(vtkIdType c) const
  {
    return this->TrackIds ? static_cast<int>(this->TrackIds->GetTuple1(c)) : -1;
  }
  int LightOf(vtkIdType c) const
  {
    return this->Lights ? static_cast<int>(this->Lights->GetTuple1(c)) : 0;
  }
  int AgeOf(vtkIdType c) const
  {
    return this->TrackAges ? static_cast<int>(this->TrackAges->GetTuple1(c)) : 0;
  }

  bool Fetch(vtkPolyData* input, std::string& error)
  {
    vtkFieldData* fieldData = input->GetFieldData();
    this->ClusterIds = input->GetPointData()->GetArray("HighlightClusterId");
    this->Centers = fieldData->GetArray("HighlightCenter");
    this->MeanNormals = fieldData->GetArray("HighlightMeanNormal");
    this->Peaks = fieldData->GetArray("HighlightPeakPointId");
    const std::pair<const char*, vtkDataArray*> required[] = {
      { "HighlightClusterId", this->ClusterIds }, { "HighlightCenter", this->Centers },
      { "HighlightMeanNormal", this->MeanNormals }, { "HighlightPeakPointId", this->Peaks }
    };
    for (const auto& array : required)
    {
      if (!array.second)
      {
        error = std::string("the input has no ") + array.first +
          " array: run vtkHighlightClusterFilter first";
        return false;
      }
    }
    const vtkIdType points = input->GetNumberOfPoints();
    if (this->ClusterIds->GetNumberOfComponents() != 1 ||
      this->ClusterIds->GetNumberOfTuples() != points)
    {
      error = "HighlightClusterId has " + std::to_string(this->ClusterIds->GetNumberOfTuples()) +
        " tuples of " + std::to_string(this->ClusterIds->GetNumberOfComponents()) +
        " components for " + std::to_string(points) + " points (one id a point expected)";
      return false;
    }
    auto* typedIds = vtkArrayDownCast<vtkIntArray>(this->ClusterIds);
    this->RawClusterIds = typedIds ? typedIds->GetPointer(0) : nullptr;
    this->NumberOfClusters = this->Centers->GetNumberOfTuples();
    if (this->MeanNormals->GetNumberOfTuples() != this->NumberOfClusters ||
      this->Peaks->GetNumberOfTuples() != this->NumberOfClusters ||
      this->Centers->GetNumberOfComponents() != 3 ||
      this->MeanNormals->GetNumberOfComponents() != 3)
    {
      error = "the cluster field arrays disagree on the number of clusters";
      return false;
    }
    this->TrackIds = fieldData->GetArray("HighlightTrackId");
    this->TrackAges = fieldData->GetArray("HighlightTrackAge");
    if (!this->TrackIds || !this->TrackAges ||
      this->TrackIds->GetNumberOfTuples() != this->NumberOfClusters ||
      this->TrackAges->GetNumberOfTuples() != this->NumberOfClusters)
    {
      this->TrackIds = this->TrackAges = nullptr;
    }
    // Optional per-cluster arrays: used only with one tuple per cluster.
    const auto optional = [&](const char* name, int components) -> vtkDataArray*
    {
      vtkDataArray* array = fieldData->GetArray(name);
      return array && array->GetNumberOfTuples() == this->NumberOfClusters &&
          array->GetNumberOfComponents() == components
        ? array
        : nullptr;
    };
    this->PixelSizes = optional("HighlightPixelSize", 1);
    this->PeakIntensities = optional("HighlightPeakIntensity", 1);
    this->ToViewer = optional("HighlightViewDirection", 3);
    this->Lights = optional("HighlightLightIndex", 1);
    return true;
  }
};

using MemberLists = std::vector<std::vector<std::int64_t>>;

/// False (and `error`) when the mesh has more points or polygons than the polygon links
/// hold (toon::PointPolygons, 32-bit ids); strips count as their triangles.
bool LinkableSize(vtkPolyData* input, std::string& error)
{
  const vtkIdType points = input->GetNumberOfPoints();
  vtkIdType polygons = input->GetPolys() ? input->GetPolys()->GetNumberOfCells() : 0;
  if (vtkCellArray* strips = input->GetStrips())
  {
    polygons += strips->GetNumberOfConnectivityIds();
  }
  if (points <= toon::PointPolygons::MaximumCount && polygons <= toon::PointPolygons::MaximumCount)
  {
    return true;
  }
  error = "mesh has " + std::to_string(points) + " points and " + std::to_string(polygons) +
    " polygons (strips as triangles); at most " +
    std::to_string(toon::PointPolygons::MaximumCount) + " of each are supported";
  return false;
}

/**
 * The clusters' points from the cluster filter's HighlightMemberIds / HighlightMemberOffset,
 * checked against HighlightClusterId for every listed point (time proportional to the
 * clusters, not to the mesh). False when the lists are missing or disagree.
 */
bool ListedMembers(vtkPolyData* input, const ClusterTable& table, MemberLists& members)
{
  vtkFieldData* fieldData = input->GetFieldData();
  auto* ids = vtkArrayDownCast<vtkIdTypeArray>(fieldData->GetArray("HighlightMemberIds"));
  auto* offsets = vtkArrayDownCast<vtkIdTypeArray>(fieldData->GetArray("HighlightMemberOffset"));
  const vtkIdType k = table.NumberOfClusters;
  members.assign(static_cast<std::size_t>(k), {});
  if (!ids || !offsets || offsets->GetNumberOfTuples() != k || ids->GetNumberOfComponents() != 1 ||
    offsets->GetNumberOfComponents() != 1)
  {
    return false;
  }
  const vtkIdType n = input->GetNumberOfPoints();
  const vtkIdType listed = ids->GetNumberOfTuples();
  for (vtkIdType c = 0; c < k; ++c)
  {
    const vtkIdType begin = offsets->GetValue(c);
    const vtkIdType end = c + 1 < k ? offsets->GetValue(c + 1) : listed;
    if (begin < 0 || begin > end || end > listed)
    {
      return false;
    }
    std::vector<std::int64_t>& cluster = members[static_cast<std::size_t>(c)];
    for (vtkIdType j = begin; j < end; ++j)
    {
      const vtkIdType p = ids->GetValue(j);
      if (p < 0 || p >= n || table.ClusterOf(p) != static_cast<double>(c) ||
        (!cluster.empty() && p <= cluster.back()))
      {
        return false;
      }
      cluster.push_back(p);
    }
  }
  return true;
}

/// The clusters' points by a scan of HighlightClusterId over every point.
bool ScannedMembers(
  vtkPolyData* input, const ClusterTable& table, MemberLists& members, std::string& error)
{
  const vtkIdType k = table.NumberOfClusters;
  members.assign(static_cast<std::size_t>(k), {});
  for (vtkIdType p = 0; p < input->GetNumberOfPoints(); ++p)
  {
    const double c = table.ClusterOf(p);
    if (c >= 0.0)
    {
      if (!(c < static_cast<double>(k)))
      {
        error = "HighlightClusterId " + std::to_string(c) + " at point " + std::to_string(p) +
          " but only " + std::to_string(k) + " clusters in the field data";
        return false;
      }
      members[static_cast<std::size_t>(c)].push_back(p);
    }
  }
  return true;
}

toon::Vector3 PointOf(vtkPoints* points, vtkIdType id)
{
  toon::Vector3 p;
  points->GetPoint(id, p.data());
  return p;
}

/**
 * Nearest-point queries on a mesh's points: the first few after the points change scan them
 * all (toon::PointGrid::ScanNearest), later ones go to a toon::PointGrid built then and kept
 * while the points stay. A time step with a handful of highlights never builds the grid (a
 * build costs about ten scans); a camera move reuses it. It holds the points it answers
 * for: the queries read their coordinates in place (float or double; other types through a
 * copy).
 */
class PointQueries
{
public:
  /**
   * Forgets the grid when `points` are other points or were modified since. `queries`: how
   * many queries are expected before the points change (one per cluster, at least); more
   * than a few go to the grid from the first.
   */
  void Update(vtkPoints* points, vtkIdType queries = 0)
  {
    if (points == this->Points.Get() && points->GetMTime() == this->Time)
    {
      return;
    }
    vtkDataArray* data = points->GetData();
    // Other points with the values of these (a time step of a mesh that did not move):
    // the grid and any copy stay, the queries read the new array.
    const bool same = this->Points && points != this->Points.Get() &&
      this->Points->GetMTime() == this->Time && vtkToonSameValues(this->Points->GetData(), data);
    this->Points = points;
    this->Time = points->GetMTime();
    if (!same)
    {
      ++this->Changes;
      this->Scans = queries > ScansBeforeGrid ? ScansBeforeGrid : 0;
      this->Count = points->GetNumberOfPoints();
      this->GridMade = false;
      this->Grid = toon::PointGrid();
      this->Copy.clear();
    }
    this->Floats = nullptr;
    this->Doubles = nullptr;
    if (auto* floats = vtkFloatArray::FastDownCast(data))
    {
      this->Floats = floats->GetPointer(0);
      return;
    }
    if (auto* doubles = vtkDoubleArray::FastDownCast(data))
    {
      this->Doubles = doubles->GetPointer(0);
      return;
    }
    if (same)
    {
      this->Doubles = this->Copy.data();
      return;
    }
    this->Copy.resize(3 * static_cast<std::size_t>(this->Count));
    for (vtkIdType p = 0; p < this->Count; ++p)
    {
      points->GetPoint(p, this->Copy.data() + 3 * p);
    }
    this->Doubles = this->Copy.data();
  }

  /// The `k` mesh points nearest `at`, nearest first (ties: the smaller id).
  void Nearest(const toon::Vector3& at, int k, std::vector<std::int64_t>& nearest) const
  {
    const bool grid = this->UseGrid();
    if (this->Floats)
    {
      grid ? this->Grid.Nearest(this->Floats, at.data(), k, nearest)
           : toon::PointGrid::ScanNearest(this->Floats, this->Count, at.data(), k, nearest);
    }
    else
    {
      grid ? this->Grid.Nearest(this->Doubles, at.data(), k, nearest)
           : toon::PointGrid::ScanNearest(this->Doubles, this->Count, at.data(), k, nearest);
    }
  }

  /// The mesh points at exactly `at`, in increasing id order.
  void At(const toon::Vector3& at, std::vector<std::int64_t>& found) const
  {
    const bool grid = this->UseGrid();
    if (this->Floats)
    {
      grid ? this->Grid.At(this->Floats, at.data(), found)
           : toon::PointGrid::ScanAt(this->Floats, this->Count, at.data(), found);
    }
    else
    {
      grid ? this->Grid.At(this->Doubles, at.data(), found)
           : toon::PointGrid::ScanAt(this->Doubles, this->Count, at.data(), found);
    }
  }

  /// The coordinates of point `id` of the points the grid was built on.
  toon::Vector3 Point(std::int64_t id) const
  {
    const std::size_t i = 3 * static_cast<std::size_t>(id);
    return this->Floats
      ? toon::Vector3{ this->Floats[i], this->Floats[i + 1], this->Floats[i + 2] }
      : toon::Vector3{ this->Doubles[i], this->Doubles[i + 1], this->Doubles[i + 2] };
  }

  /// Counts the changes of the point values Update saw (not a new array of the same ones).
  std::uint64_t Version() const { return this->Changes; }

  /// Held by nobody else, the points belong to no mesh any more.
  bool Orphaned() const { return this->Points && this->Points->GetReferenceCount() == 1; }

  /// Bytes held (the grid and any copy of the points).
  std::int64_t Bytes() const { return this->Grid.Bytes() + toon::HeldBytes(this->Copy); }

private:
  /// Scans answer this many queries on the same points before the grid is built.
  static constexpr int ScansBeforeGrid = 4;

  /// Whether this query goes to the grid (built now when it is the first that does).
  bool UseGrid() const
  {
    if (this->GridMade)
    {
      return true;
    }
    if (this->Scans < ScansBeforeGrid)
    {
      ++this->Scans;
      return false;
    }
    if (this->Floats)
    {
      this->Grid.Build(this->Floats, this->Count);
    }
    else
    {
      this->Grid.Build(this->Doubles, this->Count);
    }
    this->GridMade = true;
    return true;
  }

  // The grid and the count of scans are made on demand by the const queries.
  mutable toon::PointGrid Grid;
  mutable bool GridMade = false;
  mutable int Scans = 0;
  vtkSmartPointer<vtkPoints> Points;
  vtkMTimeType Time = 0;
  std::uint64_t Changes = 0;
  vtkIdType Count = 0;
  const float* Floats = nullptr;
  const double* Doubles = nullptr;
  std::vector<double> Copy;
};

/**
 * The `wanted` nearest points of `at` with distinct positions, nearest first (the first is
 * at `at`'s position when that is a mesh point): welded meshes (STL soups, split normals)
 * and float32 meshes collapsed far from the origin repeat positions, and coincident points
 * tell a jet nothing. Asks for up to 16 times as many points; fewer come back where the
 * mesh has no more distinct positions near by.
 */
std::vector<toon::Vector3> NearestDistinctPoints(const PointQueries& queries, vtkPoints* points,
  const toon::Vector3& at, int wanted, std::vector<std::int64_t>& nearest)
{
  std::vector<toon::Vector3> distinct;
  for (int asked = wanted;; asked *= 2)
  {
    queries.Nearest(at, asked, nearest);
    std::vector<toon::Vector3> found;
    found.reserve(nearest.size());
    for (const std::int64_t id : nearest)
    {
      found.push_back(PointOf(points, id));
    }
    distinct = toon::DistinctPoints(found);
    if (static_cast<int>(distinct.size()) >= wanted || static_cast<int>(nearest.size()) < asked ||
      asked >= 16 * wanted)
    {
      break;
    }
  }
  if (static_cast<int>(distinct.size()) > wanted)
  {
    distinct.resize(static_cast<std::size_t>(wanted));
  }
  return distinct;
}

/// What the cluster table says of cluster `c`: P_m, N_m, the pixel size, the view direction.
toon::ClusterGeometry TableGeometry(const ClusterTable& table, vtkIdType c)
{
  toon::ClusterGeometry cluster;
  table.Centers->GetTuple(c, cluster.Center.data());
  table.MeanNormals->GetTuple(c, cluster.MeanNormal.data());
  cluster.PixelSize = table.PixelSizes ? table.PixelSizes->GetTuple1(c) : 0.0;
  if (table.ToViewer)
  {
    table.ToViewer->GetTuple(c, cluster.ToViewer.data());
  }
  return cluster;
}

/// The spacing and Curvature's neighbourhood from the distinct points `around` a peak,
/// nearest first.
void FromNearest(std::vector<toon::Vector3> around, int neighbors, toon::ClusterGeometry& cluster)
{
  cluster.Spacing = toon::MeanSpacing(around, 6);
  if (neighbors > 0)
  {
    around.resize(std::min(around.size(), static_cast<std::size_t>(neighbors)));
    cluster.Neighborhood = std::move(around);
  }
}

/// The projectors of one execution, in output order, and their field arrays.
/// SplitElongated's memory of one track: its pieces' centres in its projector's frame
/// (right, up, look components about P_m; as many as pieces).
struct SplitState
{
  std::vector<toon::Vector3> Places;
};

struct ProjectorTable
{
  std::vector<toon::Projector> Projectors;
  std::vector<double> Opacity;
  std::vector<int> Tracks;
  std::vector<int> Patterns; ///< toon::ProjectorCoherence::PatternOf (the track without it)
  std::vector<int> Lights;
  std::vector<int> Parents; ///< the projector each was split from (itself when not split)

  void Add(const toon::Projector& projector, double opacity, int track, int light)
  {
    this->Add(projector, opacity, track, light, track);
  }

  void Add(const toon::Projector& projector, double opacity, int track, int light, int pattern)
  {
    this->Parents.push_back(static_cast<int>(this->Projectors.size()));
    this->Projectors.push_back(projector);
    this->Opacity.push_back(opacity);
    this->Tracks.push_back(track);
    this->Patterns.push_back(pattern);
    this->Lights.push_back(light);
  }

  /**
   * SplitElongated: each shown projector of a long cluster becomes its pieces
   * (toon::SplitProjector), the first in its place and the others appended, each with the
   * points of its segment. `last` holds each track's pieces of the last execution (their
   * count and their centres in the cluster projector's frame): while the count holds, each
   * piece's place in that frame moves toward today's by `follow` (1 - exp(-1 / the
   * smoothing time)), so that the pieces ride on the cluster's smoothed projector instead
   * of jumping with the ends of its vertex set.
   */
  void Split(MemberLists& members, vtkPoints* points, const toon::SplitParameters& split,
    toon::ProjectionMode projection, double follow, std::map<int, SplitState>& last,
    const std::vector<std::vector<toon::Vector3>>* gathered)
  {
    std::map<int, SplitState> next;
    const std::size_t n = this->Projectors.size();
    for (std::size_t p = 0; p < n; ++p)
    {
      // Distributed (`gathered`: each projector's points from every piece), every rank splits
      // the whole cluster alike and keeps its own points of each segment.
      std::vector<toon::Vector3> xyz;
      if (gathered)
      {
        xyz = (*gathered)[p];
      }
      else
      {
        xyz.reserve(members[p].size());
        for (std::int64_t id : members[p])
        {
          xyz.push_back(PointOf(points, id));
        }
      }
      if (!(this->Opacity[p] > 0.0) || xyz.empty())
      {
        continue;
      }
      const int track = this->Tracks[p];
      const auto before = track >= 0 ? last.find(track) : last.end();
      const toon::Projector whole = this->Projectors[p];
      toon::ProjectorPieces pieces = toon::SplitProjector(whole, xyz, split,
        before != last.end() ? static_cast<int>(before->second.Places.size()) : 0, projection);
      const std::size_t count = pieces.Projectors.size();
      SplitState state;
      for (std::size_t k = 0; k < count && count > 1; ++k)
      {
        toon::Projector& piece = pieces.Projectors[k];
        const toon::Vector3 offset = toon::Sub(piece.Center, whole.Center);
        toon::Vector3 place{ toon::Dot(offset, whole.Right), toon::Dot(offset, whole.Up),
          toon::Dot(offset, whole.Look) };
        if (before != last.end() && before->second.Places.size() == count)
        {
          const toon::Vector3& old = before->second.Places[k];
          place = toon::Add(old, toon::Scaled(toon::Sub(place, old), follow));
          const toon::Vector3 target = toon::Add(whole.Center,
            toon::Add(
              toon::Add(toon::Scaled(whole.Right, place[0]), toon::Scaled(whole.Up, place[1])),
              toon::Scaled(whole.Look, place[2])));
          piece = toon::MovedProjector(piece, toon::Sub(target, piece.Center));
        }
        state.Places.push_back(place);
      }
      if (track >= 0)
      {
        state.Places.resize(count); // one place (unused) when not split
        next[track] = std::move(state);
      }
      if (count < 2)
      {
        continue;
      }
      MemberLists lists(count);
      if (gathered)
      {
        // A point's segment follows from its position.
        std::vector<std::pair<toon::PointKey, int>> segments;
        for (std::size_t i = 0; i < xyz.size(); ++i)
        {
          segments.emplace_back(toon::PointKey::Of(xyz[i].data()), pieces.Piece[i]);
        }
        std::sort(segments.begin(), segments.end());
        for (const std::int64_t id : members[p])
        {
          const toon::Vector3 x = PointOf(points, id);
          const auto at = std::lower_bound(
            segments.begin(), segments.end(), std::make_pair(toon::PointKey::Of(x.data()), 0));
          lists[at != segments.end() ? static_cast<std::size_t>(at->second) : 0].push_back(id);
        }
      }
      else
      {
        for (std::size_t i = 0; i < members[p].size(); ++i)
        {
          lists[static_cast<std::size_t>(pieces.Piece[i])].push_back(members[p][i]);
        }
      }
      this->Projectors[p] = pieces.Projectors[0];
      members[p] = std::move(lists[0]);
      for (std::size_t k = 1; k < count; ++k)
      {
        this->Add(
          pieces.Projectors[k], this->Opacity[p], track, this->Lights[p], this->Patterns[p]);
        this->Parents.back() = static_cast<int>(p);
        members.push_back(std::move(lists[k]));
      }
    }
    last = std::move(next);
  }

  /// What pattern selection weighs of each cluster's projector.
  std::vector<toon::PatternCandidate> Candidates(const ClusterTable& table,
    const std::vector<std::size_t>& vertices, const std::vector<toon::ClusterGeometry>& clusters,
    const toon::ProjectorCoherence* coherence) const
  {
    std::vector<toon::PatternCandidate> candidates(this->Projectors.size());
    for (std::size_t c = 0; c < candidates.size(); ++c)
    {
      const toon::ClusterGeometry& cluster = clusters[c];
      if (cluster.PixelSize > 0.0 && std::isfinite(cluster.PixelSize))
      {
        // Each vertex holds about the area of the equilateral triangles of the local
        // spacing around it (sqrt(3)/2 s^2), foreshortened by the angle to the view.
        const double facing = toon::Length(cluster.ToViewer) > 0.0
          ? std::abs(toon::Dot(cluster.ToViewer, cluster.MeanNormal))
          : 1.0;
        const double side = cluster.Spacing / cluster.PixelSize;
        candidates[c].PixelArea = 0.866 * side * side * facing * static_cast<double>(vertices[c]);
      }
      candidates[c].Center = this->Projectors[c].Center;
      candidates[c].HalfSize = this->Projectors[c].Extent;
      candidates[c].PeakIntensity =
        table.PeakIntensities ? table.PeakIntensities->GetTuple1(static_cast<vtkIdType>(c)) : 1.0;
      candidates[c].Vertices = static_cast<std::int64_t>(vertices[c]);
      candidates[c].Shown = coherence && coherence->WasShown(this->Tracks[c]);
    }
    return candidates;
  }

  /**
   * The clusters' projectors followed from the last frame (with `coherence`; a merged
   * cluster from the pattern nearest its centre, toon::ProjectorCoherence::Inherit) and their
   * fades: a cluster the selection does not show fades out where it is (still followed),
   * and fades in again when shown. A pattern at opacity 0 names no points. Without
   * coherence a hidden cluster's pattern is simply absent.
   */
  std::vector<std::pair<std::int32_t, std::int32_t>> Show(const std::vector<bool>& shown,
    const ClusterTable& table, const std::vector<toon::ClusterGeometry>& clusters,
    MemberLists& members, toon::ProjectorCoherence* coherence,
    const toon::ProjectorParameters& parameters, const toon::CoherenceParameters& smoothing)
  {
    std::vector<std::pair<std::int32_t, std::int32_t>> traded;
    if (coherence)
    {
      std::vector<std::int32_t> ages;
      for (std::size_t c = 0; c < this->Projectors.size(); ++c)
      {
        ages.push_back(table.AgeOf(static_cast<vtkIdType>(c)));
      }
      traded = coherence->Inherit(this->Tracks, ages, this->Projectors, clusters, shown);
    }
    for (std::size_t c = 0; c < this->Projectors.size(); ++c)
    {
      if (coherence)
      {
        this->Projectors[c] = coherence->Follow(this->Tracks[c],
          table.AgeOf(static_cast<vtkIdType>(c)), this->Projectors[c], clusters[c], members[c],
          parameters, smoothing, this->Opacity[c], shown[c]);
        this->Patterns[c] = coherence->PatternOf(this->Tracks[c]);
      }
      else if (!shown[c])
      {
        this->Opacity[c] = 0.0;
      }
      if (!(this->Opacity[c] > 0.0))
      {
        members[c].clear();
      }
    }
    return traded;
  }

  /// The projectors of vanished clusters still fading out, after the clusters' (their
  /// points appended to `members`).
  void AddFading(toon::ProjectorCoherence& coherence, const toon::CoherenceParameters& parameters,
    MemberLists& members, const std::map<int, int>& lights)
  {
    std::vector<toon::FadingProjector> fading;
    coherence.End(parameters, fading);
    for (toon::FadingProjector& faded : fading)
    {
      const auto light = lights.find(faded.Track);
      this->Add(faded.Last, faded.Opacity, faded.Track, light != lights.end() ? light->second : 0,
        faded.Pattern);
      members.push_back(std::move(faded.Members));
    }
  }

  /// Whether a pattern is fading (its opacity strictly between 0 and 1).
  bool Fading() const
  {
    return std::any_of(this->Opacity.begin(), this->Opacity.end(),
      [](double opacity) { return opacity > 0.0 && opacity < 1.0; });
  }

  void AddTo(vtkFieldData* fieldData, bool clip) const
  {
    const auto k = static_cast<vtkIdType>(this->Projectors.size());
    // Room for the table's 15 arrays at once (as the cluster filter's AddClusterTable).
    fieldData->AllocateArrays(fieldData->GetNumberOfArrays() + 15);
    auto position = NewClusterArray("HighlightProjectorPosition", 3, k);
    auto center = NewClusterArray("HighlightProjectorCenter", 3, k);
    auto look = NewClusterArray("HighlightProjectorLook", 3, k);
    auto up = NewClusterArray("HighlightProjectorUp", 3, k);
    auto constructed = NewClusterArray("HighlightConstructedUp", 3, k);
    auto right = NewClusterArray("HighlightProjectorRight", 3, k);
    auto matrix = NewClusterArray("HighlightProjectorMatrix", 16, k);
    auto depth = NewClusterArray("HighlightDepthRange", 2, k);
    auto extent = NewClusterArray("HighlightProjectorExtent", 1, k);
    auto opacity = NewClusterArray("HighlightPatternOpacity", 1, k);
    vtkNew<vtkUnsignedCharArray> source;
    source->SetName("HighlightUpVectorSource");
    source->SetNumberOfTuples(k);
    vtkNew<vtkIntArray> track;
    track->SetName("HighlightProjectorTrackId");
    track->SetNumberOfTuples(k);
    vtkNew<vtkIntArray> pattern;
    pattern->SetName("HighlightPatternId");
    pattern->SetNumberOfTuples(k);
    vtkNew<vtkIntArray> parent;
    parent->SetName("HighlightProjectorParent");
    parent->SetNumberOfTuples(k);
    for (vtkIdType c = 0; c < k; ++c)
    {
      const toon::Projector& projector = this->Projectors[static_cast<std::size_t>(c)];
      position->SetTypedTuple(c, projector.Position.data());
      center->SetTypedTuple(c, projector.Center.data());
      look->SetTypedTuple(c, projector.Look.data());
      up->SetTypedTuple(c, projector.Up.data());
      constructed->SetTypedTuple(c, projector.ConstructedUp.data());
      right->SetTypedTuple(c, projector.Right.data());
      matrix->SetTypedTuple(c, projector.Matrix.data());
      depth->SetTypedTuple(c, projector.DepthRange.data());
      extent->SetValue(c, projector.Extent);
      opacity->SetValue(c, this->Opacity[static_cast<std::size_t>(c)]);
      source->SetValue(c, static_cast<unsigned char>(projector.Source));
      track->SetValue(c, this->Tracks[static_cast<std::size_t>(c)]);
      pattern->SetValue(c, this->Patterns[static_cast<std::size_t>(c)]);
      parent->SetValue(c, this->Parents[static_cast<std::size_t>(c)]);
    }
    for (vtkDataArray* array :
      { static_cast<vtkDataArray*>(position), static_cast<vtkDataArray*>(center),
        static_cast<vtkDataArray*>(look), static_cast<vtkDataArray*>(up),
        static_cast<vtkDataArray*>(constructed), static_cast<vtkDataArray*>(right),
        static_cast<vtkDataArray*>(matrix), static_cast<vtkDataArray*>(depth),
        static_cast<vtkDataArray*>(extent), static_cast<vtkDataArray*>(source),
        static_cast<vtkDataArray*>(opacity), static_cast<vtkDataArray*>(track),
        static_cast<vtkDataArray*>(pattern), static_cast<vtkDataArray*>(parent) })
    {
      fieldData->AddArray(array);
    }
    vtkNew<vtkIntArray> clipArray;
    clipArray->SetName("HighlightPatternClip");
    clipArray->InsertNextValue(clip ? 1 : 0);
    fieldData->AddArray(clipArray);
  }
};
}

namespace
{
/// Distributed: a point of a cluster as every piece knows it.
struct GatheredPoint
{
  std::int64_t Order; ///< the global point id, else rank * 2^40 + local id
  toon::Vector3 X;
};
using GatheredLists = std::vector<std::vector<GatheredPoint>>;

bool EarlierPoint(const GatheredPoint& a, const GatheredPoint& b)
{
  return a.Order < b.Order;
}

/// Distributed: every cluster's points from every piece, and the points around its peak
/// over every piece.
struct GatheredClusters
{
  GatheredLists Points; ///< each position once (from the lowest rank holding it), by order
  std::vector<toon::ClusterGeometry> AroundPeaks; ///< Spacing and Neighborhood only

  /// Cluster `c`'s geometry from the table and `points` (its own, or its merged group's).
  toon::ClusterGeometry Geometry(
    const ClusterTable& table, vtkIdType c, const std::vector<GatheredPoint>& points) const
  {
    toon::ClusterGeometry cluster = TableGeometry(table, c);
    for (const GatheredPoint& point : points)
    {
      cluster.Points.push_back(point.X);
    }
    if (cluster.Points.empty())
    {
      cluster.Points.push_back(cluster.Center);
    }
    const toon::ClusterGeometry& peak = this->AroundPeaks[static_cast<std::size_t>(c)];
    cluster.Spacing = peak.Spacing;
    cluster.Neighborhood = peak.Neighborhood;
    return cluster;
  }

  /// The order keys of `points`: the identity of a vertex set, for the OBB history.
  static std::vector<std::int64_t> Keys(const std::vector<GatheredPoint>& points)
  {
    std::vector<std::int64_t> keys;
    keys.reserve(points.size());
    for (const GatheredPoint& point : points)
    {
      keys.push_back(point.Order);
    }
    return keys;
  }
};

/// What the filter keeps of one mesh between executions.
struct MeshState
{
  /// The mesh's points or its polygons are held by this state alone.
  bool Orphaned() const
  {
    vtkCellArray* viewed = this->LinkedPolygons.Viewed;
    return this->Nearby.Orphaned() || (viewed && viewed->GetReferenceCount() == 1);
  }

  /// Bytes held between executions (the point grid, the polygon links and any copy of the
  /// polygons, the reused arrays).
  std::int64_t Bytes() const
  {
    return this->Nearby.Bytes() + this->Links.Bytes() + this->Labels.Bytes() +
      toon::HeldBytes(this->Visited, this->LinkedPolygons.Offsets,
        this->LinkedPolygons.Connectivity, this->Covered, this->Corners, this->Outside) +
      (this->Projections ? static_cast<std::int64_t>(sizeof(SupportProjections)) : 0) +
      this->Peaks.Bytes() +
      (this->ProjectorIds
          ? static_cast<std::int64_t>(this->ProjectorIds->GetActualMemorySize()) * 1024
          : 0);
  }

  PointQueries Nearby; ///< nearest-point queries, rebuilt only when the points change

  toon::AxisCache Boxes;              ///< OBB axes of the previous execution
  toon::ProjectorCoherence Coherence; ///< the tracked clusters' previous projectors
  vtkMTimeType InputTime = 0;         ///< the input's modification time at the last execution
  std::map<int, int> TrackLights;     ///< the light of each track with a projector
  /// The last execution came before its view's first frame (HighlightViewRendered 0).
  bool LastUnseen = false;
  std::map<int, SplitState> Splits; ///< SplitElongated: each track's pieces

  // Polygons around each point (polys and strips), rebuilt when the cells change, and the
  // HighlightProjectorId array, reused while the point count stays.
  vtkCellArray* LinkedPolys = nullptr;
  vtkCellArray* LinkedStrips = nullptr;
  vtkMTimeType LinkedTime = 0;
  std::uint64_t LinkedFingerprint = 0; ///< vtkToonPolygons::Fingerprint of those cells
  vtkToonPolygons LinkedPolygons;      ///< the polygons Links views (in place, or a copy)
  toon::PointPolygons Links;
  toon::ProjectorLabels Labels;
  vtkSmartPointer<vtkFloatArray> ProjectorIds;
  std::vector<char> Visited; ///< FrustumPoints' marks, all 0 between calls
  /// How far outside a cluster's frustum (a factor on its normalized device coordinates) a
  /// point must lie for a fading projector to take it from the cluster.
  static constexpr double UnreachedMargin = 1.25;
  /// AddSupportCellsOf's recent projections: point ids, the round each entry was made in
  /// (0: never; a round per projector), and the texture coordinates.
  struct SupportProjections
  {
    std::array<std::int64_t, 1024> Id{};
    std::array<std::size_t, 1024> Made{};
    std::array<std::array<double, 2>, 1024> At{};
    std::size_t Round = 0;
  };
  std::unique_ptr<SupportProjections> Projections;
  std::vector<std::int64_t> Outside;          ///< Flood's points found outside
  std::vector<char> Covered;                  ///< AddSupportCellsOf's raster
  std::vector<std::array<double, 2>> Corners; ///< AddSupportCellsOf's polygon
  std::vector<std::int64_t> Filled;           ///< FillAcrossPieces' points, reset the next time

  /**
   * Distributed: every cluster's points, gathered from every piece, and the nearest points
   * around its peak over every piece (collective). A position several pieces hold (their
   * boundaries) counts once, as in the cluster filter's table. What travels grows with the
   * highlights.
   */
  /**
   * Distributed: the points of each of `members`' lists from every piece (collective), each
   * position once (from the lowest rank holding it) and ordered by order key, as
   * toon::WholeClusters gathers them. The same on every rank.
   */
  static GatheredLists GatherLists(
    const vtkToonPieces& pieces, vtkPolyData* input, const MemberLists& members)
  {
    vtkPoints* points = input->GetPoints();
    vtkDataArray* globalIds = input->GetPointData()->GetGlobalIds();
    std::vector<toon::ClusterPoint> mine;
    for (std::size_t c = 0; c < members.size(); ++c)
    {
      for (const std::int64_t p : members[c])
      {
        const toon::Vector3 x = PointOf(points, p);
        mine.push_back(
          { static_cast<std::int32_t>(c), pieces.OrderKey(globalIds, p), { x[0], x[1], x[2] } });
      }
    }
    GatheredLists gathered;
    for (const std::vector<toon::ClusterPoint>& list :
      toon::WholeClusters(pieces.Gather(mine), members.size()))
    {
      gathered.emplace_back();
      for (const toon::ClusterPoint& point : list)
      {
        gathered.back().push_back({ point.Order, { point.X[0], point.X[1], point.X[2] } });
      }
    }
    return gathered;
  }

  GatheredClusters Gather(const vtkToonPieces& pieces, vtkPolyData* input,
    const ClusterTable& table, const MemberLists& members, int neighbors)
  {
    vtkPoints* points = input->GetPoints();
    GatheredClusters gathered;
    gathered.Points = GatherLists(pieces, input, members);
    gathered.Points.resize(static_cast<std::size_t>(table.NumberOfClusters));

    // The nearest distinct points around each peak over every piece: each piece sends its
    // own nearest around the peak's position (from the piece holding the peak), and the
    // nearest of them all are the whole mesh's.
    struct Near
    {
      std::int32_t Cluster;
      double X[3];
    };
    std::vector<Near> peaks;
    for (vtkIdType c = 0; c < table.NumberOfClusters; ++c)
    {
      const auto peak = static_cast<vtkIdType>(table.Peaks->GetTuple1(c));
      if (peak >= 0 && peak < points->GetNumberOfPoints())
      {
        const toon::Vector3 x = PointOf(points, peak);
        peaks.push_back({ static_cast<std::int32_t>(c), { x[0], x[1], x[2] } });
      }
    }
    const auto known = [&](const Near& entry)
    { return entry.Cluster >= 0 && entry.Cluster < table.NumberOfClusters; };
    std::vector<std::pair<std::int32_t, toon::Vector3>> at;
    for (const std::vector<Near>& piece : pieces.Gather(peaks))
    {
      for (const Near& peak : piece)
      {
        if (known(peak))
        {
          at.push_back({ peak.Cluster, { peak.X[0], peak.X[1], peak.X[2] } });
        }
      }
    }
    const int wanted = std::max(neighbors, 7);
    std::vector<Near> near;
    std::vector<std::int64_t> nearest;
    for (const auto& peak : at)
    {
      if (points->GetNumberOfPoints() == 0)
      {
        break;
      }
      for (const toon::Vector3& x :
        NearestDistinctPoints(this->Nearby, points, peak.second, wanted, nearest))
      {
        near.push_back({ peak.first, { x[0], x[1], x[2] } });
      }
    }
    std::vector<std::vector<toon::Vector3>> candidates(gathered.Points.size());
    for (const std::vector<Near>& piece : pieces.Gather(near))
    {
      for (const Near& entry : piece)
      {
        if (known(entry))
        {
          candidates[static_cast<std::size_t>(entry.Cluster)].push_back(
            { entry.X[0], entry.X[1], entry.X[2] });
        }
      }
    }
    gathered.AroundPeaks.resize(gathered.Points.size());
    for (const auto& peak : at)
    {
      std::vector<toon::Vector3>& around = candidates[static_cast<std::size_t>(peak.first)];
      const toon::Vector3& center = peak.second;
      std::sort(around.begin(), around.end(),
        [&](const toon::Vector3& a, const toon::Vector3& b)
        {
          const double da = toon::Length(toon::Sub(a, center));
          const double db = toon::Length(toon::Sub(b, center));
          return da < db || (da == db && a < b);
        });
      std::vector<toon::Vector3> distinct = toon::DistinctPoints(around);
      if (static_cast<int>(distinct.size()) > wanted)
      {
        distinct.resize(static_cast<std::size_t>(wanted));
      }
      FromNearest(
        std::move(distinct), neighbors, gathered.AroundPeaks[static_cast<std::size_t>(peak.first)]);
    }
    return gathered;
  }

  void UpdateLinks(vtkPolyData* mesh)
  {
    vtkCellArray* polys = mesh->GetPolys();
    vtkCellArray* strips = mesh->GetStrips();
    const vtkMTimeType time = std::max(polys->GetMTime(), strips->GetMTime());
    const bool counted = this->Links.NumberOfPoints() == mesh->GetNumberOfPoints();
    if (counted && polys == this->LinkedPolys && strips == this->LinkedStrips &&
      time == this->LinkedTime)
    {
      return;
    }
    // Other cell arrays with the same connectivity (a time step) keep the links, viewing
    // the new arrays (and letting the old ones go).
    const std::uint64_t fingerprint = vtkToonPolygons::Fingerprint(mesh);
    this->LinkedPolygons = vtkToonPolygons();
    this->LinkedPolygons.Collect(mesh);
    if (!counted || fingerprint != this->LinkedFingerprint)
    {
      // Another mesh: its projector ids must not overwrite the previous output's.
      this->ProjectorIds = nullptr;
      this->Links.Build(this->LinkedPolygons.List(), mesh->GetNumberOfPoints());
    }
    else
    {
      this->Links.Rebind(this->LinkedPolygons.List());
    }
    this->LinkedPolys = polys;
    this->LinkedStrips = strips;
    this->LinkedTime = time;
    this->LinkedFingerprint = fingerprint;
  }

  /**
   * The mesh points in each shown projector's frustum and depth range that the surface
   * connects to its cluster (for a pattern drawn whole, beyond its highlight): a flood fill
   * from the cluster's points across the polygons, staying in the frustum, so that another
   * part of the mesh in the frustum (the next tube of a knot, a leg behind) receives none.
   * Time proportional to the patterns' footprints. `rings` (when given) receives, for each
   * projector, the points the fill met outside the frustum: with the cluster and its reach,
   * their one ring.
   */
  MemberLists FrustumPoints(vtkPolyData* mesh, const std::vector<toon::Projector>& projectors,
    const std::vector<double>& opacity, const MemberLists& members, MemberLists* rings = nullptr)
  {
    this->PrepareFloods(mesh);
    MemberLists reach(projectors.size());
    if (rings)
    {
      rings->assign(projectors.size(), {});
    }
    for (std::size_t c = 0; c < projectors.size() && c < members.size(); ++c)
    {
      if (opacity[c] > 0.0) // not a hidden pattern
      {
        reach[c] = this->FrustumPointsOf(projectors[c], members[c], rings ? &(*rings)[c] : nullptr);
      }
    }
    return reach;
  }

  /// Readies FrustumPointsOf for `mesh`: its polygon links, its points, Visited's size.
  void PrepareFloods(vtkPolyData* mesh)
  {
    this->UpdateLinks(mesh);
    this->Nearby.Update(mesh->GetPoints());
    this->Visited.resize(static_cast<std::size_t>(mesh->GetNumberOfPoints()), 0);
  }

  /// FrustumPoints for one projector, after PrepareFloods (or PrepareSupport); `ring`, when
  /// given, receives the points found outside.
  std::vector<std::int64_t> FrustumPointsOf(const toon::Projector& projector,
    const std::vector<std::int64_t>& members, std::vector<std::int64_t>* ring = nullptr)
  {
    std::vector<std::int64_t> reach;
    std::vector<std::int64_t> front = members;
    this->Mark(members, 1);
    this->Flood(toon::FrustumTest(projector), front, reach);
    if (ring)
    {
      *ring = this->Outside;
    }
    this->Mark(members, 0);
    this->Mark(reach, 0);
    std::sort(reach.begin(), reach.end());
    return reach;
  }

  /// Sets Visited for `points`.
  void Mark(const std::vector<std::int64_t>& points, char value)
  {
    for (std::int64_t p : points)
    {
      this->Visited[static_cast<std::size_t>(p)] = value;
    }
  }

  /// FrustumPoints' flood fill from `front` (marked visited): every unvisited point the
  /// polygons reach inside the frustum is marked and appended to `found`. A point found
  /// outside is tested once (marked 2 until the fill ends: the polygons meet it again from
  /// each of its neighbours inside) and left in Outside: the points around the front and
  /// `found` that are neither.
  void Flood(const toon::FrustumTest& inside, std::vector<std::int64_t>& front,
    std::vector<std::int64_t>& found)
  {
    std::vector<char>& visited = this->Visited;
    std::vector<std::int64_t>& outside = this->Outside;
    outside.clear();
    while (!front.empty())
    {
      const std::int64_t p = front.back();
      front.pop_back();
      this->Links.ForEachPointAround(p,
        [&](std::int64_t q)
        {
          char& mark = visited[static_cast<std::size_t>(q)];
          if (mark == 0)
          {
            if (inside(this->Nearby.Point(q)))
            {
              mark = 1;
              found.push_back(q);
              front.push_back(q);
            }
            else
            {
              mark = 2;
              outside.push_back(q);
            }
          }
        });
    }
    this->Mark(outside, 0);
  }

  /**
   * Distributed: FrustumPoints' `reach` carried over the piece boundaries (collective). The
   * pieces send the positions their floods reached; each piece floods on from its own
   * points at those positions, in rounds, until no piece reaches more (at most one round
   * per rank). What travels grows with the patterns' footprints.
   */
  void ReachAcrossPieces(const vtkToonPieces& pieces,
    const std::vector<toon::Projector>& projectors, const std::vector<double>& opacity,
    const MemberLists& members, MemberLists& reach)
  {
    struct Reached
    {
      std::int32_t Projector;
      double X[3];
    };
    std::vector<std::size_t> sent(reach.size(), 0);
    std::vector<std::int64_t> nearest;
    for (int round = 0; round < pieces.NumberOfRanks(); ++round)
    {
      std::vector<Reached> mine;
      for (std::size_t c = 0; c < reach.size(); ++c)
      {
        for (std::size_t k = sent[c]; k < reach[c].size(); ++k)
        {
          const toon::Vector3 x = this->Nearby.Point(reach[c][k]);
          mine.push_back({ static_cast<std::int32_t>(c), { x[0], x[1], x[2] } });
        }
        sent[c] = reach[c].size();
      }
      const std::vector<std::vector<Reached>> all = pieces.Gather(mine);
      bool grew = false;
      for (std::size_t c = 0; c < reach.size() && c < members.size(); ++c)
      {
        if (!(opacity[c] > 0.0))
        {
          continue;
        }
        this->Mark(members[c], 1);
        this->Mark(reach[c], 1);
        std::vector<std::int64_t> front;
        for (int r = 0; r < pieces.NumberOfRanks(); ++r)
        {
          for (const Reached& entry : all[static_cast<std::size_t>(r)])
          {
            if (r == pieces.Rank() || entry.Projector != static_cast<std::int32_t>(c))
            {
              continue;
            }
            // This piece's points at that position (a few when welded duplicates).
            this->Nearby.At({ entry.X[0], entry.X[1], entry.X[2] }, nearest);
            for (const std::int64_t q : nearest)
            {
              if (!this->Visited[static_cast<std::size_t>(q)])
              {
                this->Visited[static_cast<std::size_t>(q)] = 1;
                reach[c].push_back(q);
                front.push_back(q);
              }
            }
          }
        }
        const std::size_t before = reach[c].size();
        grew = grew || !front.empty();
        this->Flood(toon::FrustumTest(projectors[c]), front, reach[c]);
        grew = grew || reach[c].size() > before;
        this->Mark(members[c], 0);
        this->Mark(reach[c], 0);
      }
      if (!pieces.Any(grew))
      {
        break;
      }
    }
    for (std::vector<std::int64_t>& list : reach)
    {
      std::sort(list.begin(), list.end());
    }
  }

  /**
   * MinimumPatternSupport: the share of each pattern's central disc (radius 0.35 of the
   * texture, past a star's arm tips at 0.33) that the surface connected to its cluster
   * inside the frustum covers, seen from the projector: the polygons around those points
   * and the cluster's are rasterized into a 16 x 16 grid over the texture, and the disc's
   * cells counted. A pattern drawn whole there then does not hang off a thin leg, a horn,
   * an edge, or lie at a grazing angle across the far side of a tube. O(footprint) per
   * cluster. AddSupportCells makes the rasters (SupportGrid^2 cells per projector, 1 where
   * covered; distributed, the pieces' rasters are OR-ed) and PlaceOnSupport weighs them.
   */
  static constexpr int SupportGrid = 16;

  /**
   * Adds to `all` (MinimumPatternSupport's rasters, one per projector, sized here) what
   * the polygons around each cluster's points and `reach` cover, for the projectors with
   * `selected` > 0. A raster whose share (SupportShare) reaches `required` stops growing
   * there: a raster only grows, so the pattern is eligible whatever the polygons left would
   * add (the same decisions, for less work).
   */
  void AddSupportCells(vtkPolyData* mesh, const std::vector<toon::Projector>& projectors,
    const MemberLists& members, const MemberLists& reach, const std::vector<double>& selected,
    const std::vector<double>& required, std::vector<char>& all)
  {
    constexpr std::size_t Cells = static_cast<std::size_t>(SupportGrid) * SupportGrid;
    this->PrepareSupport(mesh);
    all.resize(projectors.size() * Cells, 0);
    for (std::size_t c = 0; c < projectors.size() && c < members.size(); ++c)
    {
      if (selected[c] > 0.0)
      {
        this->AddSupportCellsOf(
          projectors[c], members[c], reach[c], required[c], all.data() + c * Cells);
      }
    }
  }

  /// Readies AddSupportCellsOf (and FrustumPointsOf) for `mesh`.
  void PrepareSupport(vtkPolyData* mesh)
  {
    this->PrepareFloods(mesh);
    if (!this->Projections)
    {
      this->Projections = std::make_unique<SupportProjections>(); // 32 KB, off the stack
    }
  }

  /// AddSupportCells for one projector: adds to `raster` (SupportGrid^2 cells) what the
  /// polygons around `members` and `reach` cover, until its share reaches `required`.
  /// `membersDone`: `raster` holds what every polygon around `members` covers already (an
  /// earlier call on `members` alone that stayed short of `required`), so only the polygons
  /// around `reach` without a member are added: the same raster. PrepareSupport comes first.
  void AddSupportCellsOf(const toon::Projector& projector, const std::vector<std::int64_t>& members,
    const std::vector<std::int64_t>& reach, double required, char* raster, bool membersDone = false)
  {
    constexpr int Grid = SupportGrid;
    constexpr std::size_t Cells = static_cast<std::size_t>(Grid) * Grid;
    static const SupportDisc disc;
    std::vector<char>& covered = this->Covered;
    covered.assign(raster, raster + Cells);
    int hit = disc.Hits(covered.data());
    bool supported = disc.Share(hit) >= required;
    // Texture coordinates by the relative matrix's first, second and fourth rows.
    const std::array<double, 16>& m = projector.RelativeMatrix;
    const toon::Vector3& center = projector.Center;
    // A point is a corner of about six polygons, met close together in the lists: the
    // last projections, by point id, in a small direct-mapped table.
    SupportProjections& projected = *this->Projections;
    ++projected.Round; // this projector's entries
    const auto project = [&](std::int64_t q)
    {
      const std::size_t slot = static_cast<std::size_t>(q) % projected.Id.size();
      if (projected.Id[slot] != q || projected.Made[slot] != projected.Round)
      {
        projected.Made[slot] = projected.Round;
        const toon::Vector3 x = toon::Sub(this->Nearby.Point(q), center);
        const double w = m[12] * x[0] + m[13] * x[1] + m[14] * x[2] + m[15];
        projected.Id[slot] = q;
        projected.At[slot] = { 0.5 * ((m[0] * x[0] + m[1] * x[1] + m[2] * x[2] + m[3]) / w + 1.0),
          0.5 * ((m[4] * x[0] + m[5] * x[1] + m[6] * x[2] + m[7]) / w + 1.0) };
      }
      return projected.At[slot];
    };
    std::vector<char>& marked = this->Visited; // all 0 between calls
    const auto count = static_cast<std::int64_t>(marked.size());
    // 1 a point of the footprint; 2 a member whose polygons are in the raster already.
    for (std::int64_t p : members)
    {
      marked[static_cast<std::size_t>(p)] = membersDone ? 2 : 1;
    }
    for (std::int64_t p : reach)
    {
      marked[static_cast<std::size_t>(p)] = 1;
    }
    std::vector<std::array<double, 2>>& corners = this->Corners;
    const auto rasterize = [&](const std::int64_t* begin, const std::int64_t* end)
    {
      corners.clear();
      for (const std::int64_t* q = begin; q != end; ++q)
      {
        if (*q >= 0 && *q < count) // the cluster filter skips such polygons too
        {
          corners.push_back(project(*q));
        }
      }
      for (std::size_t k = 1; k + 1 < corners.size(); ++k) // a fan of triangles
      {
        hit += Rasterize(corners[0], corners[k], corners[k + 1], Grid, covered, disc);
      }
      supported = disc.Share(hit) >= required;
    };
    // Seeds first: on a mesh finer than the raster, the polygon covering a cell's centre
    // almost always has the footprint point nearest that centre for a corner, so the
    // polygons around those points (a few per cell) cover nearly what the whole footprint
    // does. Only when they leave the share short do all the polygons follow: the same
    // coverage in the end, so the same decision. (A footprint of fewer points than twice
    // the cells has few polygons to scan anyway.)
    if (!supported && members.size() + reach.size() > 2 * Cells)
    {
      // Each cell's footprint point nearest its centre.
      std::array<std::int64_t, Cells> seed;
      std::array<double, Cells> nearest;
      seed.fill(-1);
      nearest.fill(std::numeric_limits<double>::infinity());
      for (const std::vector<std::int64_t>* list : { &members, &reach })
      {
        for (std::int64_t p : *list)
        {
          const std::array<double, 2> at = project(p);
          const double u = at[0] * Grid;
          const double v = at[1] * Grid;
          if (u >= 0.0 && u < Grid && v >= 0.0 && v < Grid) // NaN fails too
          {
            // The cell: the floors, by truncation of these non-negative values (std::floor
            // is a libm call on the baseline x86-64 target).
            const auto x = static_cast<double>(static_cast<int>(u));
            const auto y = static_cast<double>(static_cast<int>(v));
            const std::size_t k = static_cast<std::size_t>(y) * Grid + static_cast<std::size_t>(x);
            const double dx = at[0] - (x + 0.5) / Grid;
            const double dy = at[1] - (y + 0.5) / Grid;
            if (disc.Inside[k] && covered[k] == 0 && dx * dx + dy * dy < nearest[k])
            {
              nearest[k] = dx * dx + dy * dy;
              seed[k] = p;
            }
          }
        }
      }
      for (std::size_t k = 0; k < Cells && !supported; ++k)
      {
        if (seed[k] >= 0 && covered[k] == 0)
        {
          this->Links.ForEachPolygonAround(seed[k],
            [&](const std::int64_t* begin, const std::int64_t* end)
            {
              if (!supported)
              {
                rasterize(begin, end);
              }
            });
        }
      }
    }
    // Each polygon once: from the first of its points in the footprint (a polygon with a
    // member whose polygons are done: not at all).
    const auto inFootprint = [&](std::int64_t q)
    { return q >= 0 && q < count && marked[static_cast<std::size_t>(q)] != 0; };
    const auto done = [&](std::int64_t q)
    { return q >= 0 && q < count && marked[static_cast<std::size_t>(q)] == 2; };
    for (const std::vector<std::int64_t>* list : { &members, &reach })
    {
      if (membersDone && list == &members)
      {
        continue;
      }
      for (std::int64_t p : *list)
      {
        if (supported)
        {
          break;
        }
        this->Links.ForEachPolygonAround(p,
          [&](const std::int64_t* begin, const std::int64_t* end)
          {
            if (supported)
            {
              return;
            }
            const std::int64_t* first = std::find_if(begin, end, inFootprint);
            if (first == end || *first != p || (membersDone && std::any_of(begin, end, done)))
            {
              return;
            }
            rasterize(begin, end);
          });
      }
    }
    for (const std::vector<std::int64_t>* list : { &members, &reach })
    {
      for (std::int64_t p : *list)
      {
        marked[static_cast<std::size_t>(p)] = 0;
      }
    }
    std::copy(covered.begin(), covered.end(), raster);
  }

  /// The share of a raster's central disc.
  static double SupportShare(const char* raster)
  {
    static const SupportDisc disc;
    return disc.Share(disc.Hits(raster));
  }

  /// The cells of a support raster in its central disc (radius 0.35 of the texture).
  struct SupportDisc
  {
    SupportDisc()
    {
      constexpr int Grid = SupportGrid;
      constexpr double Radius = 0.35;
      for (int y = 0; y < Grid; ++y)
      {
        for (int x = 0; x < Grid; ++x)
        {
          const double dx = (x + 0.5) / Grid - 0.5;
          const double dy = (y + 0.5) / Grid - 0.5;
          const bool in = dx * dx + dy * dy <= Radius * Radius;
          this->Inside[static_cast<std::size_t>(y) * Grid + static_cast<std::size_t>(x)] = in;
          this->Count += in ? 1 : 0;
        }
      }
      // The cells a disc shifted by up to MaximumShift cells holds (SupportShift).
      for (int y = 0; y < Grid; ++y)
      {
        for (int x = 0; x < Grid; ++x)
        {
          if (!this->Inside[static_cast<std::size_t>(y) * Grid + static_cast<std::size_t>(x)])
          {
            continue;
          }
          for (int t = -MaximumShift; t <= MaximumShift; ++t)
          {
            for (int s = -MaximumShift; s <= MaximumShift; ++s)
            {
              const int u = x + s;
              const int v = y + t;
              if (u >= 0 && u < Grid && v >= 0 && v < Grid)
              {
                this->Around[static_cast<std::size_t>(v) * Grid + static_cast<std::size_t>(u)] =
                  true;
                this->Low = std::min({ this->Low, u, v });
                this->High = std::max({ this->High, u, v });
              }
            }
          }
        }
      }
    }
    /// The covered cells of `raster` in the disc.
    int Hits(const char* raster) const
    {
      int hit = 0;
      for (std::size_t k = 0; k < this->Inside.size(); ++k)
      {
        hit += this->Inside[k] && raster[k] != 0 ? 1 : 0;
      }
      return hit;
    }
    /// The share of the disc that `hit` covered cells make.
    double Share(int hit) const { return static_cast<double>(hit) / this->Count; }

    /// The share of the disc shifted by (s, t) cells that `raster` covers.
    double ShiftedShare(const char* raster, int s, int t) const
    {
      constexpr int Grid = SupportGrid;
      int hit = 0;
      for (int y = 0; y < Grid; ++y)
      {
        for (int x = 0; x < Grid; ++x)
        {
          const int u = x + s;
          const int v = y + t;
          hit += this->Inside[static_cast<std::size_t>(y) * Grid + static_cast<std::size_t>(x)] &&
              u >= 0 && u < Grid && v >= 0 && v < Grid &&
              raster[static_cast<std::size_t>(v) * Grid + static_cast<std::size_t>(u)] != 0
            ? 1
            : 0;
        }
      }
      return this->Share(hit);
    }

    /// The most cells a pattern moves (SupportShift's bound, 0.125 of the texture).
    static constexpr int MaximumShift = 2;
    std::array<bool, static_cast<std::size_t>(SupportGrid) * SupportGrid> Inside{};
    /// The cells of the disc shifted by up to MaximumShift cells each way: what a raster
    /// holds, so that the shifts can be weighed from it.
    std::array<bool, static_cast<std::size_t>(SupportGrid) * SupportGrid> Around{};
    int Count = 0;
    int Low = SupportGrid; ///< the lowest row and column holding a cell of Around
    int High = -1;         ///< the highest
  };

  /// Where a pattern is held (SupportShift): a shift of (S, T) raster cells along the
  /// texture's u and v, and the share of its disc covered there.
  struct SupportPlace
  {
    int S = 0;
    int T = 0;
    double Share = 0.0;
  };

  /// The share of its disc a pattern needs where SupportShift moves it (PlaceOnSupport).
  static constexpr double MovedSupport = 0.95;

  /**
   * SupportShift for a complete raster (every polygon of the footprint in it): no shift
   * where the disc's share reaches `threshold` (or `cells` is 0); else the smallest shift
   * of at most `cells` each way (by s^2 + t^2, then t, then s) where the surface holds
   * MovedSupport of the disc; else none. A pattern that moves needs more than the
   * threshold: just above it, the cells missing are those of an arm by a silhouette or an
   * edge, or hidden behind a nearer part the raster does not see (24 frames of an orbit of
   * the elephant, legibility.py: moves to 0.9 cut about five times as many stars as no move;
   * at 0.95 twice as many, with a sixth more whole ones; 1.0 would leave the cow's back
   * bare in stock ParaView).
   */
  static SupportPlace PlaceOnSupport(const char* raster, int cells, double threshold)
  {
    static const SupportDisc disc;
    const SupportPlace still{ 0, 0, disc.ShiftedShare(raster, 0, 0) };
    if (still.Share >= threshold || cells <= 0)
    {
      return still;
    }
    const int limit = std::min(cells, SupportDisc::MaximumShift);
    for (int length = 1; length <= 2 * limit * limit; ++length)
    {
      for (int t = -limit; t <= limit; ++t)
      {
        for (int s = -limit; s <= limit; ++s)
        {
          if (s * s + t * t != length)
          {
            continue;
          }
          const double share = disc.ShiftedShare(raster, s, t);
          if (share >= MovedSupport)
          {
            return { s, t, share };
          }
        }
      }
    }
    return still;
  }

  /// The move (input coordinates, in the plane through P_m normal to Look) that brings the
  /// texture's centre of `projector` by (du, dv) in texture coordinates; zero where its
  /// frame is degenerate.
  static toon::Vector3 TextureShift(const toon::Projector& projector, double du, double dv)
  {
    const std::array<double, 16>& m = projector.RelativeMatrix;
    // The right and up axes are normal to Look: w is the same over that plane.
    const double w = m[15];
    const double a =
      m[0] * projector.Right[0] + m[1] * projector.Right[1] + m[2] * projector.Right[2];
    const double b = m[0] * projector.Up[0] + m[1] * projector.Up[1] + m[2] * projector.Up[2];
    const double c =
      m[4] * projector.Right[0] + m[5] * projector.Right[1] + m[6] * projector.Right[2];
    const double d = m[4] * projector.Up[0] + m[5] * projector.Up[1] + m[6] * projector.Up[2];
    const double det = a * d - b * c;
    if (!(std::abs(det) > 0.0) || !std::isfinite(det) || !std::isfinite(w))
    {
      return { 0.0, 0.0, 0.0 };
    }
    // Texture (u, v) = (ndc + 1) / 2: a texture step is two steps of ndc.
    const double x = 2.0 * du * w;
    const double y = 2.0 * dv * w;
    const double alpha = (d * x - b * y) / det;
    const double beta = (a * y - c * x) / det;
    const toon::Vector3 shift =
      toon::Add(toon::Scaled(projector.Right, alpha), toon::Scaled(projector.Up, beta));
    return std::isfinite(shift[0] + shift[1] + shift[2]) ? shift : toon::Vector3{ 0.0, 0.0, 0.0 };
  }

  /// Marks the cells of `disc` (Around: the disc and its shifts) in a `grid` x `grid` raster
  /// over [0, 1]^2 whose centres lie in the triangle (a, b, c) (either orientation; a
  /// degenerate one marks nothing); returns how many of the disc's own cells it marked that
  /// were not marked before. Only those cells are tested, and only those not yet marked.
  static int Rasterize(const std::array<double, 2>& a, const std::array<double, 2>& b,
    const std::array<double, 2>& c, int grid, std::vector<char>& cells, const SupportDisc& disc)
  {
    const double area = (b[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (b[1] - a[1]);
    if (!(std::abs(area) > 0.0) || !std::isfinite(area) ||
      !std::isfinite(a[0] + a[1] + b[0] + b[1] + c[0] + c[1]))
    {
      return 0;
    }
    int added = 0;
    // Clamped in double before the cast: a corner far outside the texture (a cluster
    // spanning 1e154) would overflow an int. The floor of the clamped value (the clamp of
    // the floor: the bounds are integers) by truncation and a correction below zero,
    // inline: std::floor is a libm call on the baseline x86-64 target, four per triangle.
    const auto cell = [grid](double v)
    {
      const double t = std::clamp(v * grid, -1.0, static_cast<double>(grid));
      const int truncated = static_cast<int>(t);
      return static_cast<double>(truncated) > t ? truncated - 1 : truncated;
    };
    const int x0 = std::max(cell(std::min({ a[0], b[0], c[0] })), disc.Low);
    const int x1 = std::min(cell(std::max({ a[0], b[0], c[0] })), disc.High);
    const int y0 = std::max(cell(std::min({ a[1], b[1], c[1] })), disc.Low);
    const int y1 = std::min(cell(std::max({ a[1], b[1], c[1] })), disc.High);
    for (int y = y0; y <= y1; ++y)
    {
      for (int x = x0; x <= x1; ++x)
      {
        const std::size_t k = static_cast<std::size_t>(y) * static_cast<std::size_t>(grid) +
          static_cast<std::size_t>(x);
        if (!disc.Around[k] || cells[k] != 0)
        {
          continue;
        }
        const double px = (x + 0.5) / grid;
        const double py = (y + 0.5) / grid;
        const double w0 = ((b[0] - px) * (c[1] - py) - (c[0] - px) * (b[1] - py)) / area;
        const double w1 = ((c[0] - px) * (a[1] - py) - (a[0] - px) * (c[1] - py)) / area;
        const double w2 = 1.0 - w0 - w1;
        if (w0 >= 0.0 && w1 >= 0.0 && w2 >= 0.0)
        {
          added += disc.Inside[k] ? 1 : 0;
          cells[k] = 1;
        }
      }
    }
    return added;
  }

  /// HighlightProjectorId (see toon::ProjectorLabels), in time proportional to the clusters;
  /// the lists after the first `live` (fading projectors) take what those leave and the
  /// points where the clusters' patterns cannot draw (Unreached); `reach` (when not empty)
  /// adds each projector's frustum points after the rings, and `rings` (when not empty)
  /// what their floods met outside (toon::ProjectorLabels::Assign).
  vtkFloatArray* DilatedProjectorIds(vtkPolyData* mesh, const MemberLists& members,
    std::size_t live, const MemberLists& reach, const MemberLists& rings,
    const std::vector<toon::Projector>& projectors, const vtkToonPieces& pieces)
  {
    this->UpdateLinks(mesh);
    const vtkIdType n = mesh->GetNumberOfPoints();
    const bool fresh = !this->ProjectorIds || this->ProjectorIds->GetNumberOfTuples() != n;
    if (fresh)
    {
      this->ProjectorIds = vtkSmartPointer<vtkFloatArray>::New();
      this->ProjectorIds->SetName("HighlightProjectorId");
      this->ProjectorIds->SetNumberOfTuples(n);
      toon::AdviseHugePages(this->ProjectorIds.Get());
      this->ProjectorIds->FillValue(-1.0F);
      this->Labels.Forget();
    }
    const vtkMTimeType since = this->ProjectorIds->GetMTime();
    float* ids = this->ProjectorIds->GetPointer(0);
    std::vector<std::int64_t> unfilled;
    unfilled.swap(this->Filled);
    for (const std::int64_t p : unfilled)
    {
      ids[p] = -1.0F;
    }
    // A fading pattern takes the points of a live cluster that lie well outside that
    // cluster's frustum (a quarter of its size beyond: the cluster's triangles there cannot
    // reach into it, on meshes finer than its pattern), where the live pattern draws nothing.
    std::vector<toon::FrustumTest> frusta;
    toon::ProjectorLabels::Unreached unreached;
    if (members.size() > live)
    {
      for (std::size_t c = 0; c < live; ++c)
      {
        frusta.emplace_back(projectors[c], UnreachedMargin);
      }
      unreached = [this, &frusta](std::size_t c, std::int64_t p)
      { return !frusta[c](this->Nearby.Point(p)); };
    }
    this->Labels.Assign(
      this->Links, members, reach, rings, ids, live, unreached, pieces.Distributed());
    if (pieces.Distributed())
    {
      this->FillAcrossPieces(pieces, ids, unreached);
      this->ProjectorIds->Modified();
    }
    if (fresh)
    {
      vtkToonArrayChanges::RecordEverything(this->ProjectorIds);
    }
    else
    {
      // For the mappers' partial uploads: only these entries can have changed.
      vtkToonArrayChanges::Record(this->ProjectorIds, since,
        { &this->Labels.ResetEntries(), &this->Labels.Written(), &unfilled, &this->Filled });
    }
    return this->ProjectorIds;
  }

  /**
   * Distributed: every point at a seam takes the claim that wins over all the pieces
   * (toon::ProjectorLabels' order: a cluster's points, then rings, then reach, the clusters
   * before the fading projectors, then the lower id; a fading projector's best claim before
   * the clusters' where `unreached` says their pattern cannot draw), as on the whole mesh:
   * a ring's polygon or a reach may lie on the other side (collective). What travels: the
   * labelled points with the best claim of each kind, O(the patterns' footprints).
   */
  void FillAcrossPieces(
    const vtkToonPieces& pieces, float* ids, const toon::ProjectorLabels::Unreached& unreached)
  {
    struct Labelled
    {
      float Projector;
      std::uint8_t Stage;
      double X[3];
    };
    // Each written point's claim here, kept in Visited (stage + 1; all 0 between calls).
    std::vector<char>& claim = this->Visited;
    claim.resize(static_cast<std::size_t>(this->Links.NumberOfPoints()), 0);
    std::vector<Labelled> mine;
    const std::vector<std::int64_t>& written = this->Labels.Written();
    const std::vector<std::uint8_t>& stages = this->Labels.WrittenStages();
    for (std::size_t k = 0; k < written.size(); ++k)
    {
      const std::int64_t p = written[k];
      const toon::Vector3 x = this->Nearby.Point(p);
      mine.push_back({ ids[p], stages[k], { x[0], x[1], x[2] } });
      claim[static_cast<std::size_t>(p)] = static_cast<char>(stages[k] + 1);
    }
    // The claims of the other kind where both kinds claimed a point here.
    std::unordered_map<std::int64_t, toon::ProjectorLabels::Claim> others;
    for (const toon::ProjectorLabels::Claim& other : this->Labels.OtherClaims())
    {
      const toon::Vector3 x = this->Nearby.Point(written[other.Entry]);
      mine.push_back({ other.Projector, other.Stage, { x[0], x[1], x[2] } });
      others.emplace(written[other.Entry], other);
    }
    // The best cluster claim and the best fading claim of each point another piece claims.
    struct Best
    {
      float Cluster = -1.0F;
      std::uint8_t ClusterStage = 0;
      float Fading = -1.0F;
      std::uint8_t FadingStage = 0;
      void Offer(float projector, std::uint8_t stage)
      {
        const bool cluster = stage < toon::ProjectorLabels::FirstFadingStage;
        float& id = cluster ? this->Cluster : this->Fading;
        std::uint8_t& best = cluster ? this->ClusterStage : this->FadingStage;
        if (id < 0.0F || stage < best || (stage == best && projector < id))
        {
          id = projector;
          best = stage;
        }
      }
    };
    std::map<std::int64_t, Best> met; // in point order: Filled is deterministic
    std::vector<std::int64_t> nearest;
    const std::vector<std::vector<Labelled>> all = pieces.Gather(mine);
    for (int r = 0; r < pieces.NumberOfRanks(); ++r)
    {
      if (r == pieces.Rank() || this->Links.NumberOfPoints() == 0)
      {
        continue;
      }
      for (const Labelled& entry : all[static_cast<std::size_t>(r)])
      {
        this->Nearby.At({ entry.X[0], entry.X[1], entry.X[2] }, nearest);
        for (const std::int64_t q : nearest)
        {
          const auto inserted = met.try_emplace(q);
          Best& best = inserted.first->second;
          if (inserted.second && claim[static_cast<std::size_t>(q)] != 0)
          {
            best.Offer(ids[q], static_cast<std::uint8_t>(claim[static_cast<std::size_t>(q)] - 1));
            const auto other = others.find(q);
            if (other != others.end())
            {
              best.Offer(other->second.Projector, other->second.Stage);
            }
          }
          best.Offer(entry.Projector, entry.Stage);
        }
      }
    }
    for (const auto& point : met)
    {
      const std::int64_t q = point.first;
      const Best& best = point.second;
      const bool cluster = best.Cluster >= 0.0F &&
        (best.Fading < 0.0F || !unreached || !unreached(static_cast<std::size_t>(best.Cluster), q));
      if (claim[static_cast<std::size_t>(q)] == 0)
      {
        this->Filled.push_back(q); // not written here: reset by the next call
      }
      ids[q] = cluster ? best.Cluster : best.Fading;
    }
    this->Mark(written, 0);
  }

  /// One cluster's construction: what its box history gives it (found in cluster order),
  /// then the projector and box ComputeProjector makes of it.
  struct Construction
  {
    toon::AxisCache::Hit Box;
    bool FromPrincipalAxes = false; ///< refined from the principal axes (Principal)
    toon::BoxAxes Principal{};
    toon::Vector3 Axis{ 0, 0, 0 };
    toon::BoxAxes Computed{};
    toon::Projector Result;
  };

  /**
   * The construction's projectors of the clusters (the paper's, no temporal coherence), in
   * OBB mode with the box history of each one's vertex set or track: reused, refined (from
   * a tracked cluster's previous box, or a cluster born after the first execution's
   * principal axes, and from its minimum rectangle, when `reuse` < 1), or computed by
   * CGAL's optimizer; each box is kept for the next execution. The history is read and
   * kept in cluster order; the constructions between, each a function of its cluster and
   * history alone, run on vtkSMPTools' threads when at least two run CGAL's optimizer
   * (milliseconds each; a refinement takes tens of microseconds, less than STDThread's For
   * takes to start its threads): the same projectors on any number of threads. `reused`
   * counts the boxes reused, `parallel` the constructions run on the threads.
   */
  std::vector<toon::Projector> Construct(const std::vector<toon::ClusterGeometry>& clusters,
    const std::vector<const std::vector<std::int64_t>*>& ids, const std::vector<int>& tracks,
    const toon::ProjectorParameters& parameters, double reuse, vtkIdType& reused,
    vtkIdType& parallel)
  {
    const std::size_t count = clusters.size();
    const bool obb = parameters.UpMode == toon::UpVectorMode::OBB;
    std::vector<Construction> made(count);
    std::size_t optimized = 0;
    for (std::size_t c = 0; c < count && obb; ++c)
    {
      Construction& construction = made[c];
      construction.Box = this->Boxes.Find(*ids[c], tracks[c], reuse);
      reused += construction.Box.Axis ? 1 : 0;
      construction.FromPrincipalAxes = !construction.Box.Seed && !construction.Box.Axis &&
        reuse < 1.0 && this->Coherence.HasHistory();
      // CGAL's optimizer (milliseconds): no axis to reuse, no box to refine.
      const bool optimizes =
        !construction.Box.Axis && !construction.Box.Seed && !construction.FromPrincipalAxes;
      optimized += optimizes ? 1 : 0;
    }
    const auto construct = [&](std::size_t c)
    {
      Construction& construction = made[c];
      if (!obb)
      {
        construction.Result = toon::ComputeProjector(clusters[c], parameters);
        return;
      }
      const toon::BoxAxes* seed = construction.Box.Seed;
      if (construction.FromPrincipalAxes && toon::PrincipalBox(clusters[c], construction.Principal))
      {
        seed = &construction.Principal;
      }
      construction.Result = toon::ComputeProjector(clusters[c], parameters, construction.Box.Axis,
        &construction.Axis, seed, &construction.Computed);
    };
    if (optimized >= 2)
    {
      parallel += static_cast<vtkIdType>(count);
      // An exception (std::bad_alloc) must not leave a worker thread: it is thrown again
      // here, as the loop on this thread would have thrown it.
      std::vector<std::exception_ptr> failed(count);
      vtkSMPTools::For(0, static_cast<vtkIdType>(count), 1,
        [&](vtkIdType first, vtkIdType end)
        {
          for (vtkIdType c = first; c < end; ++c)
          {
            try
            {
              construct(static_cast<std::size_t>(c));
            }
            catch (...)
            {
              failed[static_cast<std::size_t>(c)] = std::current_exception();
            }
          }
        });
      for (const std::exception_ptr& failure : failed)
      {
        if (failure)
        {
          std::rethrow_exception(failure);
        }
      }
    }
    else
    {
      for (std::size_t c = 0; c < count; ++c)
      {
        construct(c);
      }
    }
    std::vector<toon::Projector> projectors;
    projectors.reserve(count);
    for (std::size_t c = 0; c < count; ++c)
    {
      const Construction& construction = made[c];
      if (obb)
      {
        // A reused axis keeps the box it came with; a new or refined box is this set's.
        const toon::AxisCache::Hit& box = construction.Box;
        this->Boxes.Keep(box.Basis ? *box.Basis : *ids[c], construction.Axis, tracks[c],
          box.Axis ? (box.Box ? *box.Box : toon::BoxAxes{}) : construction.Computed);
      }
      projectors.push_back(construction.Result);
    }
    return projectors;
  }

  /// What the core needs of cluster `c`: its points, P_m, N_m, the spacing at its peak and,
  /// for Curvature mode, the mesh points around the peak.
  toon::ClusterGeometry GeometryOf(const ClusterTable& table, vtkIdType c,
    const std::vector<std::int64_t>& ids, vtkPoints* points, int neighbors,
    std::vector<std::int64_t>& nearest)
  {
    toon::ClusterGeometry cluster = TableGeometry(table, c);
    // In place through Nearby (updated on `points` first), not a virtual call a point.
    cluster.Points.resize(ids.size());
    for (std::size_t k = 0; k < ids.size(); ++k)
    {
      cluster.Points[k] = this->Nearby.Point(ids[k]);
    }
    if (cluster.Points.empty())
    {
      cluster.Points.push_back(cluster.Center);
    }
    auto peak = static_cast<vtkIdType>(table.Peaks->GetTuple1(c));
    if (peak < 0 || peak >= points->GetNumberOfPoints())
    {
      peak = ids.empty() ? 0 : ids.front();
    }
    this->AroundPeak(points, peak, neighbors, nearest, cluster);
    return cluster;
  }

  /// The spacing at `peak` (the mean distance to its six nearest distinct points) and, for
  /// Curvature mode (`neighbors` > 0), the mesh points around it. Both depend on the peak
  /// and the points alone, and a camera move keeps most peaks: they are answered from the
  /// last execution's (Surroundings) while the point values stay (Nearby's version).
  void AroundPeak(vtkPoints* points, vtkIdType peak, int neighbors,
    std::vector<std::int64_t>& nearest, toon::ClusterGeometry& cluster)
  {
    Surroundings& known = this->Peaks;
    if (known.Version != this->Nearby.Version())
    {
      known = Surroundings();
      known.Version = this->Nearby.Version();
    }
    const std::pair<vtkIdType, int> key{ peak, neighbors };
    auto found = known.Now.find(key);
    if (found == known.Now.end())
    {
      const auto before = known.Before.find(key);
      if (before != known.Before.end())
      {
        found = known.Now.insert(known.Before.extract(before)).position;
      }
    }
    if (found != known.Now.end())
    {
      cluster.Spacing = found->second.Spacing;
      cluster.Neighborhood = found->second.Neighborhood;
      return;
    }
    FromNearest(NearestDistinctPoints(
                  this->Nearby, points, PointOf(points, peak), std::max(neighbors, 7), nearest),
      neighbors, cluster);
    known.Now[key] = { cluster.Spacing, cluster.Neighborhood };
  }

  /// AroundPeak's answers by peak and Curvature's neighbour count, for the point values of
  /// Nearby's version `Version`: this execution's, and the last one's not asked again yet.
  /// Held: two executions' peaks at most.
  struct Surroundings
  {
    struct Entry
    {
      double Spacing;
      std::vector<toon::Vector3> Neighborhood;
    };
    using Map = std::map<std::pair<vtkIdType, int>, Entry>;
    Map Now;
    Map Before;
    std::uint64_t Version = 0;

    /// A new execution: what the last one asked becomes what this one may reuse.
    void Next()
    {
      this->Before = std::move(this->Now);
      this->Now.clear();
    }

    std::int64_t Bytes() const
    {
      std::int64_t bytes = 0;
      for (const Map* map : { &this->Now, &this->Before })
      {
        for (const auto& entry : *map)
        {
          bytes += static_cast<std::int64_t>(sizeof(entry) + 32) +
            toon::HeldBytes(entry.second.Neighborhood);
        }
      }
      return bytes;
    }
  };
  Surroundings Peaks;
};
}
namespace
{
/**
 * MergeDistance: clusters whose centres lie closer than `distance` (chained: a union-find
 * over every pair closer than it) become one highlight with one pattern. Each group's
 * representative is its cluster with the most points (`sizes`; ties: the lower id).
 * Returns each cluster's representative (itself when alone). O(K^2) over the K clusters'
 * centres.
 */
std::vector<vtkIdType> MergeGroups(
  const ClusterTable& table, double distance, const std::vector<std::size_t>& sizes)
{
  const vtkIdType k = table.NumberOfClusters;
  std::vector<vtkIdType> root(static_cast<std::size_t>(k));
  std::iota(root.begin(), root.end(), vtkIdType{ 0 });
  const auto find = [&](vtkIdType c)
  {
    while (root[static_cast<std::size_t>(c)] != c)
    {
      c = root[static_cast<std::size_t>(c)];
    }
    return c;
  };
  const auto size = [&](vtkIdType c) { return sizes[static_cast<std::size_t>(c)]; };
  for (vtkIdType a = 0; a < k; ++a)
  {
    double pa[3];
    table.Centers->GetTuple(a, pa);
    for (vtkIdType b = a + 1; b < k; ++b)
    {
      double pb[3];
      table.Centers->GetTuple(b, pb);
      if (vtkMath::Distance2BetweenPoints(pa, pb) < distance * distance)
      {
        vtkIdType ra = find(a);
        vtkIdType rb = find(b);
        if (ra != rb)
        {
          // The larger keeps the group (ties: the lower id).
          if (size(rb) > size(ra) || (size(rb) == size(ra) && rb < ra))
          {
            std::swap(ra, rb);
          }
          root[static_cast<std::size_t>(rb)] = ra;
        }
      }
    }
  }
  std::vector<vtkIdType> representative(static_cast<std::size_t>(k));
  for (vtkIdType c = 0; c < k; ++c)
  {
    representative[static_cast<std::size_t>(c)] = find(c);
  }
  return representative;
}

/// MergeDistance: each group's representative takes the group's lists (each sorted by
/// `less`, merged in that order); the others' are emptied.
template <typename T, typename Less>
void MergeLists(
  const std::vector<vtkIdType>& representative, std::vector<std::vector<T>>& lists, Less less)
{
  for (std::size_t c = 0; c < representative.size(); ++c)
  {
    const auto r = static_cast<std::size_t>(representative[c]);
    if (r != c)
    {
      std::vector<T> both;
      both.reserve(lists[r].size() + lists[c].size());
      std::merge(lists[r].begin(), lists[r].end(), lists[c].begin(), lists[c].end(),
        std::back_inserter(both), less);
      lists[r] = std::move(both);
      lists[c].clear();
    }
  }
}

/// A merged group's frame: P_m the mean of all its points, N_m the clusters' mean normals
/// weighted by their point counts (`sizes`: each cluster's before the merge).
void MergedFrame(toon::ClusterGeometry& cluster, const ClusterTable& table,
  const std::vector<vtkIdType>& representative, const std::vector<std::size_t>& sizes, vtkIdType r)
{
  toon::Vector3 center{ 0, 0, 0 };
  for (const toon::Vector3& q : cluster.Points)
  {
    center = toon::Add(center, q);
  }
  toon::Vector3 normal{ 0, 0, 0 };
  for (std::size_t c = 0; c < representative.size(); ++c)
  {
    if (representative[c] == r)
    {
      toon::Vector3 n;
      table.MeanNormals->GetTuple(static_cast<vtkIdType>(c), n.data());
      normal = toon::Add(normal, toon::Scaled(n, static_cast<double>(sizes[c])));
    }
  }
  if (!cluster.Points.empty())
  {
    cluster.Center = toon::Scaled(center, 1.0 / static_cast<double>(cluster.Points.size()));
  }
  if (toon::Normalize3(normal))
  {
    cluster.MeanNormal = normal;
  }
}
}

namespace
{
/// The points each projector's pattern covers beyond its cluster (FrustumPoints), across
/// the pieces when distributed.
MemberLists ReachOf(const vtkToonPieces& pieces, MeshState& cache, vtkPolyData* mesh,
  const std::vector<toon::Projector>& projectors, const std::vector<double>& opacity,
  const MemberLists& members, MemberLists* rings = nullptr)
{
  MemberLists reach = cache.FrustumPoints(mesh, projectors, opacity, members, rings);
  if (pieces.Distributed())
  {
    cache.ReachAcrossPieces(pieces, projectors, opacity, members, reach);
    if (rings)
    {
      rings->clear(); // the reach grew past what the floods here met
    }
  }
  return reach;
}
}

struct vtkHighlightProjectorFilter::Internals
{
  /// One state per mesh: the blocks of composite input keep theirs from frame to frame.
  vtkToonMeshCache<MeshState> Meshes;
  std::map<int, toon::PatternTransform> LightTransforms;
  std::map<int, toon::PatternTransform> TrackTransforms;

  /// The global transform, then the light's, then the track's.
  toon::PatternTransform TransformOf(
    const toon::PatternTransform& global, int light, int track) const
  {
    toon::PatternTransform transform = global;
    const auto lit = this->LightTransforms.find(light);
    if (lit != this->LightTransforms.end())
    {
      transform = transform.Then(lit->second);
    }
    const auto tracked =
      track < 0 ? this->TrackTransforms.end() : this->TrackTransforms.find(track);
    if (tracked != this->TrackTransforms.end())
    {
      transform = transform.Then(tracked->second);
    }
    return transform;
  }
};

namespace
{
toon::PatternTransform MakeTransform(
  double offsetRight, double offsetUp, double rotation, double scaleX, double scaleY, double squash)
{
  toon::PatternTransform transform;
  transform.Offset = { offsetRight, offsetUp };
  transform.Rotation = rotation;
  transform.Scale = { scaleX, scaleY };
  transform.Squash = squash;
  return transform;
}
}

void vtkHighlightProjectorFilter::SetLightPatternTransform(int light, double offsetRight,
  double offsetUp, double rotation, double scaleX, double scaleY, double squash)
{
  this->Internal->LightTransforms[light] =
    MakeTransform(offsetRight, offsetUp, rotation, scaleX, scaleY, squash);
  this->Modified();
}

void vtkHighlightProjectorFilter::RemoveLightPatternTransform(int light)
{
  if (this->Internal->LightTransforms.erase(light) > 0)
  {
    this->Modified();
  }
}

void vtkHighlightProjectorFilter::SetTrackPatternTransform(int track, double offsetRight,
  double offsetUp, double rotation, double scaleX, double scaleY, double squash)
{
  this->Internal->TrackTransforms[track] =
    MakeTransform(offsetRight, offsetUp, rotation, scaleX, scaleY, squash);
  this->Modified();
}

void vtkHighlightProjectorFilter::RemoveTrackPatternTransform(int track)
{
  if (this->Internal->TrackTransforms.erase(track) > 0)
  {
    this->Modified();
  }
}

void vtkHighlightProjectorFilter::RemoveAllLightPatternTransforms()
{
  if (!this->Internal->LightTransforms.empty())
  {
    this->Internal->LightTransforms.clear();
    this->Modified();
  }
}

void vtkHighlightProjectorFilter::RemoveAllTrackPatternTransforms()
{
  if (!this->Internal->TrackTransforms.empty())
  {
    this->Internal->TrackTransforms.clear();
    this->Modified();
  }
}

void vtkHighlightProjectorFilter::RemoveAllPatternTransforms()
{
  if (!this->Internal->LightTransforms.empty() || !this->Internal->TrackTransforms.empty())
  {
    this->Internal->LightTransforms.clear();
    this->Internal->TrackTransforms.clear();
    this->Modified();
  }
}

toon::PatternTransform vtkHighlightProjectorFilter::GlobalTransform() const
{
  return MakeTransform(this->PatternOffset[0], this->PatternOffset[1], this->PatternRotation,
    this->PatternAxisScale[0], this->PatternAxisScale[1], this->PatternSquash);
}

vtkHighlightProjectorFilter::vtkHighlightProjectorFilter()
  : Internal(new Internals)
{
  this->vtkHighlightProjectorFilter::SetController(
    vtkMultiProcessController::GetGlobalController());
}

vtkHighlightProjectorFilter::~vtkHighlightProjectorFilter()
{
  this->vtkHighlightProjectorFilter::SetController(nullptr);
}

bool vtkHighlightProjectorFilter::CheckParameters()
{
  if (this->UpVectorMode < OBB || this->UpVectorMode > Curvature)
  {
    vtkErrorMacro("UpVectorMode must be OBB (0), PCA (1), MinRectangle (2) or Curvature (3), got "
      << this->UpVectorMode);
    return false;
  }
  if (this->ProjectionMode != Orthographic && this->ProjectionMode != Perspective)
  {
    vtkErrorMacro(
      "ProjectionMode must be Orthographic (0) or Perspective (1), got " << this->ProjectionMode);
    return false;
  }
  if (this->DistanceMode != Relative && this->DistanceMode != Absolute)
  {
    vtkErrorMacro("DistanceMode must be Relative (0) or Absolute (1), got " << this->DistanceMode);
    return false;
  }
  if (this->MinimumClusterSize < 1)
  {
    vtkErrorMacro("MinimumClusterSize must be at least 1 vertex, got " << this->MinimumClusterSize);
    return false;
  }
  if (!(this->MinimumPatternSupport >= 0.0 && this->MinimumPatternSupport <= 1.0))
  {
    vtkErrorMacro("MinimumPatternSupport must be in [0, 1], got " << this->MinimumPatternSupport);
    return false;
  }
  if (!(this->SupportShift >= 0.0 && this->SupportShift <= 0.125))
  {
    vtkErrorMacro("SupportShift must be in [0, 0.125], got " << this->SupportShift);
    return false;
  }
  if (!(this->MergeDistance >= 0.0) || !std::isfinite(this->MergeDistance))
  {
    vtkErrorMacro("MergeDistance must be a finite distance >= 0, got " << this->MergeDistance);
    return false;
  }
  if (!(this->MinimumClusterArea >= 0.0) || !std::isfinite(this->MinimumClusterArea))
  {
    vtkErrorMacro("MinimumClusterArea must be a finite number of pixels >= 0, got "
      << this->MinimumClusterArea);
    return false;
  }
  if (!(this->PatternSpacing >= 0.0) || !std::isfinite(this->PatternSpacing))
  {
    vtkErrorMacro("PatternSpacing must be a finite value >= 0, got " << this->PatternSpacing);
    return false;
  }
  if (!(this->ViewFacing >= 0.0 && this->ViewFacing <= 1.0))
  {
    vtkErrorMacro("ViewFacing must be in [0, 1], got " << this->ViewFacing);
    return false;
  }
  if (!(this->MinimumPatternSize >= 0.0) || !std::isfinite(this->MinimumPatternSize))
  {
    vtkErrorMacro(
      "MinimumPatternSize must be a finite value >= 0, got " << this->MinimumPatternSize);
    return false;
  }
  if (this->PatternFit < Cover || this->PatternFit > WorldSize)
  {
    vtkErrorMacro("PatternFit must be Cover (0), Contain (1), ScreenSize (2) or WorldSize (3), got "
      << this->PatternFit);
    return false;
  }
  const std::pair<const char*, double> positive[] = { { "Distance", this->Distance },
    { "Margin", this->Margin }, { "PatternScale", this->PatternScale },
    { "PatternSize", this->PatternSize } };
  for (const auto& parameter : positive)
  {
    if (!(parameter.second > 0.0) || !std::isfinite(parameter.second))
    {
      vtkErrorMacro(<< parameter.first << " must be a finite value > 0, got " << parameter.second);
      return false;
    }
  }
  if (!(this->IsotropyTolerance >= 0.0 && this->IsotropyTolerance < 1.0))
  {
    vtkErrorMacro("IsotropyTolerance must be in [0, 1), got " << this->IsotropyTolerance);
    return false;
  }
  if (this->ObbPointCap < 4)
  {
    vtkErrorMacro("ObbPointCap must be at least 4, got " << this->ObbPointCap);
    return false;
  }
  if (!(this->SmoothingTime >= 0.0) || !std::isfinite(this->SmoothingTime))
  {
    vtkErrorMacro("SmoothingTime must be a finite value >= 0, got " << this->SmoothingTime);
    return false;
  }
  if (!(this->MaximumTurn > 0.0 && this->MaximumTurn <= 180.0))
  {
    vtkErrorMacro("MaximumTurn must be in (0, 180] degrees, got " << this->MaximumTurn);
    return false;
  }
  if (this->FadeFrames < 0 || this->FadeFrames > 1000)
  {
    vtkErrorMacro("FadeFrames must be in 0..1000, got " << this->FadeFrames);
    return false;
  }
  if (!(this->ObbReuseOverlap > 0.0 && this->ObbReuseOverlap <= 1.0))
  {
    vtkErrorMacro("ObbReuseOverlap must be in (0, 1], got " << this->ObbReuseOverlap);
    return false;
  }
  if (this->CurvatureNeighbors < 6)
  {
    vtkErrorMacro("CurvatureNeighbors must be at least 6, got " << this->CurvatureNeighbors);
    return false;
  }
  if (!(this->SplitAspect >= 1.0) || !std::isfinite(this->SplitAspect))
  {
    vtkErrorMacro("SplitAspect must be a finite value >= 1, got " << this->SplitAspect);
    return false;
  }
  if (this->MaximumSplit < 1 || this->MaximumSplit > 64)
  {
    vtkErrorMacro("MaximumSplit must be in 1..64, got " << this->MaximumSplit);
    return false;
  }
  return this->CheckTransforms();
}

int vtkHighlightProjectorFilter::RequestData(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  this->Settling = false; // each mesh's execution says whether its patterns still move
  return this->Superclass::RequestData(request, inputVector, outputVector);
}

bool vtkHighlightProjectorFilter::ExecuteMesh(vtkPolyData* input, vtkPolyData* output,
  vtkInformationVector* outputVector, unsigned int /*leaf*/, const vtkToonPieces& pieces)
{
  output->Initialize();
  this->NumberOfReusedBoxes = 0;
  this->NumberOfShiftedPatterns = 0;
  this->NumberOfParallelConstructions = 0;
  if (!this->CheckParameters())
  {
    return false;
  }
  // Distributed, every rank goes through the collective steps below, with a piece or not.
  if (input->GetNumberOfPoints() == 0 && !pieces.Distributed())
  {
    output->ShallowCopy(input);
    return true;
  }
  vtkNew<vtkPolyData> withPoints;
  if (!input->GetPoints())
  {
    // An empty piece without a points object (as a rank without data may get one).
    withPoints->ShallowCopy(input);
    withPoints->SetPoints(vtkNew<vtkPoints>());
    input = withPoints;
  }
  ClusterTable table;
  std::string error;
  MemberLists members; // each cluster's points, in increasing id order
  const bool fetched = LinkableSize(input, error) && table.Fetch(input, error) &&
    (ListedMembers(input, table, members) || ScannedMembers(input, table, members, error));
  if (!fetched)
  {
    vtkErrorMacro(<< error);
  }
  if (pieces.Any(!fetched))
  {
    if (fetched)
    {
      vtkErrorMacro("another rank's piece has no usable cluster table");
    }
    return false;
  }

  MeshState& cache = this->Internal->Meshes.Find(input, vtkToonTimeStep(outputVector, input));
  cache.Nearby.Update(input->GetPoints(), table.NumberOfClusters);
  const toon::ProjectorParameters parameters = this->Parameters();
  const bool coherent = this->TemporalCoherence && table.TrackIds;
  if (!coherent)
  {
    cache.Coherence.Reset();
  }
  // The same input again (only a parameter here changed) replaces the last frame, and so
  // does every execution before the view's first frame after the first one: those ran for
  // vtkRenderer::ResetCamera's bounds (with the camera of before the reset) and the like,
  // and were never seen; projectors smoothed from them or patterns faded in from them
  // would make the first picture wrong.
  vtkDataArray* rendered = input->GetFieldData()->GetArray("HighlightViewRendered");
  const bool unseen = rendered && rendered->GetNumberOfTuples() == 1 && rendered->GetTuple1(0) == 0;
  const bool previous = std::exchange(cache.LastUnseen, unseen);
  cache.Coherence.Begin(
    input->GetMTime() == std::exchange(cache.InputTime, input->GetMTime()) || (unseen && previous));
  const toon::CoherenceParameters coherence = this->Coherence();
  const toon::PatternTransform global = this->GlobalTransform();
  const double reuse = coherent ? this->ObbReuseOverlap : 1.0;
  // The boxes stay while the point values do (a time step of a mesh that did not move).
  cache.Boxes.Begin(&cache.Nearby, cache.Nearby.Version(), parameters);
  vtkPoints* points = input->GetPoints();
  const int neighbors = this->UpVectorMode == Curvature ? this->CurvatureNeighbors : 0;
  ProjectorTable placed;
  std::vector<toon::ClusterGeometry> clusters;
  std::vector<std::int64_t> nearest;
  // Distributed: the projectors are made from every piece's points of each cluster, the
  // same on every rank.
  GatheredClusters gathered;
  if (pieces.Distributed())
  {
    gathered = cache.Gather(pieces, input, table, members, neighbors);
  }
  const auto sizes = [&]
  {
    std::vector<std::size_t> counts;
    for (std::size_t c = 0; c < members.size(); ++c)
    {
      counts.push_back(pieces.Distributed() ? gathered.Points[c].size() : members[c].size());
    }
    return counts;
  };
  // MergeDistance: a merged group's points go to its representative; the others show
  // nothing (their own projectors kept at opacity 0, so that their tracks fade out).
  std::vector<vtkIdType> merged;
  MemberLists own;
  GatheredLists ownGathered;
  const std::vector<std::size_t> ownSizes = sizes();
  if (this->MergeDistance > 0.0)
  {
    own = members;
    ownGathered = gathered.Points;
    merged = MergeGroups(table, this->MergeDistance, ownSizes);
    MergeLists(merged, members, std::less<std::int64_t>());
    if (pieces.Distributed())
    {
      MergeLists(merged, gathered.Points, EarlierPoint);
    }
  }
  const std::vector<std::size_t> groupSizes = sizes(); // after the merge
  std::vector<const std::vector<std::int64_t>*> clusterIds;
  cache.Peaks.Next();
  std::vector<std::vector<std::int64_t>> keys; // distributed: the gathered points' order keys
  std::vector<int> tracks;
  keys.resize(pieces.Distributed() ? static_cast<std::size_t>(table.NumberOfClusters) : 0);
  for (vtkIdType c = 0; c < table.NumberOfClusters; ++c)
  {
    const auto cc = static_cast<std::size_t>(c);
    const bool absorbed = !merged.empty() && merged[cc] != c;
    const std::vector<std::int64_t>* ids = absorbed ? &own[cc] : &members[cc];
    if (pieces.Distributed())
    {
      const std::vector<GatheredPoint>& group = absorbed ? ownGathered[cc] : gathered.Points[cc];
      clusters.push_back(gathered.Geometry(table, c, group));
      keys[cc] = GatheredClusters::Keys(group);
      ids = &keys[cc];
    }
    else
    {
      clusters.push_back(cache.GeometryOf(table, c, *ids, points, neighbors, nearest));
    }
    if (!merged.empty() && !absorbed && groupSizes[cc] != ownSizes[cc])
    {
      MergedFrame(clusters.back(), table, merged, ownSizes, c);
    }
    clusterIds.push_back(ids);
    tracks.push_back(table.TrackOf(c));
    if (c % 64 == 0)
    {
      this->UpdateProgress(
        0.5 * static_cast<double>(c) / static_cast<double>(table.NumberOfClusters));
    }
  }
  const std::vector<toon::Projector> constructed = cache.Construct(clusters, clusterIds, tracks,
    parameters, reuse, this->NumberOfReusedBoxes, this->NumberOfParallelConstructions);
  for (vtkIdType c = 0; c < table.NumberOfClusters; ++c)
  {
    const auto cc = static_cast<std::size_t>(c);
    placed.Add(constructed[cc], 1.0, tracks[cc], table.LightOf(c));
  }
  this->UpdateProgress(0.5);
  toon::ProjectorCoherence* history = coherent ? &cache.Coherence : nullptr;
  std::vector<toon::PatternCandidate> candidates =
    placed.Candidates(table, groupSizes, clusters, history);
  // MinimumPatternSupport, asked lazily (what it reads lives until the selection is made).
  std::function<bool(std::size_t, std::array<double, 3>&)> supported;
  const std::size_t count = placed.Projectors.size();
  std::vector<double> required(count, this->MinimumPatternSupport);
  std::vector<char> raster;
  // SupportShift in raster cells, and each pattern's place (a shift of 0 where it stays).
  const auto shiftCells =
    static_cast<int>(std::floor(this->SupportShift * MeshState::SupportGrid + 1e-9));
  std::vector<MeshState::SupportPlace> places(count);
  // Whether the complete raster of `c` supports its pattern, somewhere within SupportShift.
  const auto placeOnSupport = [&](std::size_t c, const char* cells)
  {
    places[c] = MeshState::PlaceOnSupport(cells, shiftCells, this->MinimumPatternSupport);
    if (places[c].Share < required[c])
    {
      places[c] = MeshState::SupportPlace{};
      return false;
    }
    return true;
  };
  // A raster grows until its share reaches this (then the pattern need not move).
  const auto stopAt = [&](std::size_t c)
  { return shiftCells > 0 ? this->MinimumPatternSupport : required[c]; };
  // The move of pattern `c` to its place (zero where it stays).
  const auto shiftOf = [&](std::size_t c)
  {
    return places[c].S == 0 && places[c].T == 0
      ? toon::Vector3{ 0.0, 0.0, 0.0 }
      : MeshState::TextureShift(placed.Projectors[c],
          static_cast<double>(places[c].S) / MeshState::SupportGrid,
          static_cast<double>(places[c].T) / MeshState::SupportGrid);
  };
  if (!this->ClipPatternToHighlight && this->MinimumPatternSupport > 0.0)
  {
    // A pattern shown in the last frame keeps its place down to 0.8 of the threshold, so
    // that it does not blink as its support wavers about it.
    for (std::size_t c = 0; c < candidates.size() && c < count; ++c)
    {
      required[c] *= candidates[c].Shown ? 0.8 : 1.0;
    }
    if (pieces.Distributed())
    {
      // Every piece's rasters at once (collective): a raster cell any piece covers is
      // covered.
      const std::vector<double> open(count, 1.0);
      std::vector<char> cells;
      const MemberLists around = ReachOf(pieces, cache, input, placed.Projectors, open, members);
      std::vector<double> stops(count);
      for (std::size_t c = 0; c < count; ++c)
      {
        stops[c] = stopAt(c);
      }
      cache.AddSupportCells(input, placed.Projectors, members, around, open, stops, cells);
      for (const std::vector<char>& other : pieces.Gather(cells))
      {
        for (std::size_t k = 0; k < cells.size() && k < other.size(); ++k)
        {
          cells[k] = static_cast<char>(cells[k] | other[k]);
        }
      }
      // A raster short of its stop is complete on every piece: the union is the whole
      // mesh's raster, and the places are the same.
      constexpr std::size_t Cells =
        static_cast<std::size_t>(MeshState::SupportGrid) * MeshState::SupportGrid;
      for (std::size_t c = 0; c < candidates.size() && c < count; ++c)
      {
        candidates[c].Eligible = placeOnSupport(c, cells.data() + c * Cells);
      }
      // The selection weighs the spacing where the patterns move.
      supported = [&](std::size_t c, std::array<double, 3>& at)
      {
        at = c < count ? toon::Add(at, shiftOf(c)) : at;
        return true;
      };
    }
    else
    {
      // Asked by the selection of the candidates it would keep only (the others' rasters
      // cannot change the choice). The cluster's own polygons first: a raster only grows
      // with more polygons, so a pattern they already support is eligible from the whole
      // footprint too; only the others need their reach flooded and rasterized.
      cache.PrepareSupport(input);
      supported = [&](std::size_t c, std::array<double, 3>& at)
      {
        if (c >= count)
        {
          return true;
        }
        raster.assign(static_cast<std::size_t>(MeshState::SupportGrid) * MeshState::SupportGrid, 0);
        const toon::Projector& projector = placed.Projectors[c];
        const double stop = stopAt(c);
        cache.AddSupportCellsOf(projector, members[c], {}, stop, raster.data());
        if (MeshState::SupportShare(raster.data()) >= stop)
        {
          return true;
        }
        const std::vector<std::int64_t> around = cache.FrustumPointsOf(projector, members[c]);
        cache.AddSupportCellsOf(projector, members[c], around, stop, raster.data(), true);
        if (!placeOnSupport(c, raster.data()))
        {
          return false;
        }
        at = toon::Add(at, shiftOf(c));
        return true;
      };
    }
  }
  std::vector<bool> shown = toon::SelectPatterns(candidates, this->Selection(), supported);
  for (std::size_t c = 0; c < merged.size(); ++c)
  {
    shown[c] = shown[c] && merged[c] == static_cast<vtkIdType>(c);
  }
  // The patterns that move to be held whole (SupportShift), before coherence follows them.
  this->NumberOfShiftedPatterns = 0;
  for (std::size_t c = 0; c < count && c < shown.size(); ++c)
  {
    if (shown[c] && (places[c].S != 0 || places[c].T != 0))
    {
      placed.Projectors[c] = toon::MovedProjector(placed.Projectors[c], shiftOf(c));
      ++this->NumberOfShiftedPatterns;
    }
  }
  // A merged cluster that continues another track's pattern continues its split pieces too
  // (an absent entry and an empty one are the same: no pieces remembered).
  for (const auto& trade :
    placed.Show(shown, table, clusters, members, history, parameters, coherence))
  {
    std::swap(cache.Splits[trade.first], cache.Splits[trade.second]);
  }
  cache.Boxes.End();
  const std::size_t live = members.size();
  if (coherent)
  {
    placed.AddFading(cache.Coherence, coherence, members, cache.TrackLights);
    this->Settling = this->Settling || placed.Fading() || cache.Coherence.Moving();
  }
  if (this->SplitElongated)
  {
    std::vector<std::vector<toon::Vector3>> whole;
    if (pieces.Distributed())
    {
      // The live projectors' points were gathered above (merged as their members were);
      // only the fading ones' are gathered here.
      MemberLists fading(members.size());
      for (std::size_t p = live; p < members.size(); ++p)
      {
        if (placed.Opacity[p] > 0.0)
        {
          fading[p] = members[p];
        }
      }
      const GatheredLists faded = MeshState::GatherLists(pieces, input, fading);
      whole.resize(members.size());
      for (std::size_t p = 0; p < members.size(); ++p)
      {
        const std::vector<GatheredPoint>& list = p < live ? gathered.Points[p] : faded[p];
        for (const GatheredPoint& point : list)
        {
          whole[p].push_back(point.X);
        }
      }
    }
    toon::SplitParameters split;
    split.Aspect = this->SplitAspect;
    split.MaximumPieces = this->MaximumSplit;
    const double follow = coherent && coherence.TimeConstant > 0.0
      ? 1.0 - std::exp(-1.0 / coherence.TimeConstant)
      : 1.0;
    placed.Split(members, points, split, parameters.Projection, follow, cache.Splits,
      pieces.Distributed() ? &whole : nullptr);
  }
  else
  {
    cache.Splits.clear();
  }
  // The artist's transforms on what coherence followed (its history keeps the frames
  // before them).
  cache.TrackLights.clear();
  for (std::size_t p = 0; p < placed.Projectors.size(); ++p)
  {
    const int track = placed.Tracks[p];
    if (track >= 0)
    {
      cache.TrackLights[track] = placed.Lights[p];
    }
    placed.Projectors[p] = toon::TransformedProjector(placed.Projectors[p],
      this->Internal->TransformOf(global, placed.Lights[p], track), parameters.Projection);
  }

  output->ShallowCopy(input);
  MemberLists rings;
  const MemberLists reach = this->ClipPatternToHighlight
    ? MemberLists{}
    : ReachOf(pieces, cache, input, placed.Projectors, placed.Opacity, members, &rings);
  output->GetPointData()->AddArray(
    cache.DilatedProjectorIds(input, members, live, reach, rings, placed.Projectors, pieces));
  placed.AddTo(output->GetFieldData(), this->ClipPatternToHighlight);
  this->SentBytes = pieces.GetSentBytes();
  return true;
}

bool vtkHighlightProjectorFilter::CheckTransforms()
{
  const auto check = [this](const toon::PatternTransform& transform, const std::string& whose)
  {
    if (!transform.IsValid())
    {
      vtkErrorMacro(<< whose
                    << ": the offsets and the rotation must be finite, the scales finite and > 0"
                       " and the squash in (-1, 1), got offset "
                    << transform.Offset[0] << ", " << transform.Offset[1] << ", rotation "
                    << transform.Rotation << ", scale " << transform.Scale[0] << ", "
                    << transform.Scale[1] << ", squash " << transform.Squash);
      return false;
    }
    return true;
  };
  if (!check(
        this->GlobalTransform(), "PatternOffset, PatternRotation, PatternAxisScale, PatternSquash"))
  {
    return false;
  }
  for (const auto& light : this->Internal->LightTransforms)
  {
    if (!check(light.second, "the pattern transform of light " + std::to_string(light.first)))
    {
      return false;
    }
  }
  for (const auto& track : this->Internal->TrackTransforms)
  {
    if (!check(track.second, "the pattern transform of track " + std::to_string(track.first)))
    {
      return false;
    }
  }
  return true;
}

toon::ProjectorParameters vtkHighlightProjectorFilter::Parameters() const
{
  toon::ProjectorParameters parameters;
  parameters.UpMode = static_cast<toon::UpVectorMode>(this->UpVectorMode);
  parameters.Projection = static_cast<toon::ProjectionMode>(this->ProjectionMode);
  parameters.AbsoluteDistance = this->DistanceMode == Absolute;
  parameters.Distance = this->Distance;
  parameters.Margin = this->Margin;
  parameters.PatternScale = this->PatternScale;
  parameters.Fit = static_cast<toon::PatternFit>(this->PatternFit);
  parameters.PatternSize = this->PatternSize;
  parameters.MinimumPatternSize = this->MinimumPatternSize;
  parameters.ViewFacing = this->ViewFacing;
  parameters.IsotropyTolerance = this->IsotropyTolerance;
  parameters.ObbPointCap = static_cast<std::size_t>(this->ObbPointCap);
  parameters.ObbSeed = static_cast<unsigned int>(this->ObbSeed);
  return parameters;
}

toon::SelectionParameters vtkHighlightProjectorFilter::Selection() const
{
  toon::SelectionParameters selection;
  selection.MinimumVertices = this->MinimumClusterSize;
  selection.MinimumPixelArea = this->MinimumClusterArea;
  selection.MaximumPatterns = this->MaximumPatterns;
  selection.Spacing = this->PatternSpacing;
  return selection;
}

toon::CoherenceParameters vtkHighlightProjectorFilter::Coherence() const
{
  toon::CoherenceParameters coherence;
  coherence.TimeConstant = this->SmoothingTime;
  coherence.MaximumTurn = this->MaximumTurn;
  coherence.FadeFrames = this->FadeFrames;
  coherence.MaximumTilt = this->MaximumTurn;
  return coherence;
}

vtkTypeInt64 vtkHighlightProjectorFilter::GetStateBytes()
{
  vtkTypeInt64 bytes = 0;
  this->Internal->Meshes.ForEach([&bytes](MeshState& mesh) { bytes += mesh.Bytes(); });
  return bytes;
}

void vtkHighlightProjectorFilter::ResetCoherence()
{
  this->Internal->Meshes.ForEach([](MeshState& mesh) { mesh.Coherence.Reset(); });
}

void vtkHighlightProjectorFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Controller: " << this->Controller << "\n";
  static const char* const upModes[] = { "OBB", "PCA", "MinRectangle", "Curvature" };
  os << indent << "UpVectorMode: "
     << (this->UpVectorMode >= OBB && this->UpVectorMode <= Curvature ? upModes[this->UpVectorMode]
                                                                      : "invalid")
     << "\n";
  os << indent
     << "ProjectionMode: " << (this->ProjectionMode == Perspective ? "Perspective" : "Orthographic")
     << "\n";
  os << indent << "DistanceMode: " << (this->DistanceMode == Absolute ? "Absolute" : "Relative")
     << "\n";
  os << indent << "Distance: " << this->Distance << "\n";
  os << indent << "Margin: " << this->Margin << "\n";
  os << indent << "PatternScale: " << this->PatternScale << "\n";
  static const char* const fits[] = { "Cover", "Contain", "ScreenSize", "WorldSize" };
  os << indent << "PatternFit: "
     << (this->PatternFit >= Cover && this->PatternFit <= WorldSize ? fits[this->PatternFit]
                                                                    : "invalid")
     << "\n";
  os << indent << "PatternSize: " << this->PatternSize << "\n";
  os << indent << "MinimumPatternSize: " << this->MinimumPatternSize << "\n";
  os << indent << "ViewFacing: " << this->ViewFacing << "\n";
  os << indent << "MinimumPatternSupport: " << this->MinimumPatternSupport << "\n";
  os << indent << "SupportShift: " << this->SupportShift << "\n";
  os << indent << "MergeDistance: " << this->MergeDistance << "\n";
  os << indent << "MinimumClusterArea: " << this->MinimumClusterArea << "\n";
  os << indent << "SplitElongated: " << this->SplitElongated << "\n";
  os << indent << "SplitAspect: " << this->SplitAspect << "\n";
  os << indent << "MaximumSplit: " << this->MaximumSplit << "\n";
  os << indent << "PatternOffset: " << this->PatternOffset[0] << ", " << this->PatternOffset[1]
     << "\n";
  os << indent << "PatternRotation: " << this->PatternRotation << "\n";
  os << indent << "PatternAxisScale: " << this->PatternAxisScale[0] << ", "
     << this->PatternAxisScale[1] << "\n";
  os << indent << "PatternSquash: " << this->PatternSquash << "\n";
  os << indent << "LightPatternTransforms: " << this->Internal->LightTransforms.size() << "\n";
  os << indent << "TrackPatternTransforms: " << this->Internal->TrackTransforms.size() << "\n";
  os << indent << "MinimumClusterSize: " << this->MinimumClusterSize << "\n";
  os << indent << "MaximumPatterns: " << this->MaximumPatterns << "\n";
  os << indent << "PatternSpacing: " << this->PatternSpacing << "\n";
  os << indent << "ClipPatternToHighlight: " << (this->ClipPatternToHighlight ? "On" : "Off")
     << "\n";
  os << indent << "IsotropyTolerance: " << this->IsotropyTolerance << "\n";
  os << indent << "ObbPointCap: " << this->ObbPointCap << "\n";
  os << indent << "ObbSeed: " << this->ObbSeed << "\n";
  os << indent << "CurvatureNeighbors: " << this->CurvatureNeighbors << "\n";
  os << indent << "TemporalCoherence: " << (this->TemporalCoherence ? "On" : "Off") << "\n";
  os << indent << "SmoothingTime: " << this->SmoothingTime << "\n";
  os << indent << "MaximumTurn: " << this->MaximumTurn << "\n";
  os << indent << "FadeFrames: " << this->FadeFrames << "\n";
  os << indent << "ObbReuseOverlap: " << this->ObbReuseOverlap << "\n";
  os << indent << "NumberOfReusedBoxes: " << this->NumberOfReusedBoxes << "\n";
  os << indent << "NumberOfParallelConstructions: " << this->NumberOfParallelConstructions << "\n";
}
