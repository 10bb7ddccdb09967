// SPDX-License-Identifier: BSD-3-Clause
#include "vtkHighlightProjectorFilter.h"

#include "HighlightProjector.h"
#include "ProjectorCoherence.h"
#include "ProjectorLabels.h"

#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIdList.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStaticPointLocator.h"
#include "vtkToonMeshCache.h"
#include "vtkToonPolygons.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkHighlightProjectorFilter);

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
  vtkDataArray* Centers = nullptr;
  vtkDataArray* MeanNormals = nullptr;
  vtkDataArray* Peaks = nullptr;
  vtkDataArray* TrackIds = nullptr; ///< null when the clusters are not tracked
  vtkDataArray* TrackAges = nullptr;
  vtkIdType NumberOfClusters = 0;

  int TrackOf(vtkIdType c) const
  {
    return this->TrackIds ? static_cast<int>(this->TrackIds->GetTuple1(c)) : -1;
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
    return true;
  }
};

using MemberLists = std::vector<std::vector<std::int64_t>>;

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
      if (p < 0 || p >= n || table.ClusterIds->GetTuple1(p) != static_cast<double>(c) ||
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
  auto* typedIds = vtkArrayDownCast<vtkIntArray>(table.ClusterIds);
  const int* rawIds = typedIds ? typedIds->GetPointer(0) : nullptr;
  for (vtkIdType p = 0; p < input->GetNumberOfPoints(); ++p)
  {
    const double c = rawIds ? static_cast<double>(rawIds[p]) : table.ClusterIds->GetTuple1(p);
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
 * The `wanted` nearest points of `at` with distinct positions, nearest first (the first is
 * at `at`'s position when that is a mesh point): welded meshes (STL soups, split normals)
 * and float32 meshes collapsed far from the origin repeat positions, and coincident points
 * tell a jet nothing. Asks the locator for up to 16 times as many points; fewer come back
 * where the mesh has no more distinct positions near by.
 */
std::vector<toon::Vector3> NearestDistinctPoints(vtkStaticPointLocator* locator, vtkPoints* points,
  const toon::Vector3& at, int wanted, vtkIdList* nearest)
{
  std::vector<toon::Vector3> distinct;
  for (int asked = wanted;; asked *= 2)
  {
    locator->FindClosestNPoints(asked, at.data(), nearest);
    std::vector<toon::Vector3> found;
    found.reserve(static_cast<std::size_t>(nearest->GetNumberOfIds()));
    for (vtkIdType j = 0; j < nearest->GetNumberOfIds(); ++j)
    {
      found.push_back(PointOf(points, nearest->GetId(j)));
    }
    distinct = toon::DistinctPoints(found);
    if (static_cast<int>(distinct.size()) >= wanted || nearest->GetNumberOfIds() < asked ||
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

/// The projectors of one execution, in output order, and their field arrays.
struct ProjectorTable
{
  std::vector<toon::Projector> Projectors;
  std::vector<double> Opacity;
  std::vector<int> Tracks;

  void Add(const toon::Projector& projector, double opacity, int track)
  {
    this->Projectors.push_back(projector);
    this->Opacity.push_back(opacity);
    this->Tracks.push_back(track);
  }

  /// The projectors of vanished clusters still fading out, after the clusters' (their
  /// points appended to `members`).
  void AddFading(toon::ProjectorCoherence& coherence, const toon::CoherenceParameters& parameters,
    MemberLists& members)
  {
    std::vector<toon::FadingProjector> fading;
    coherence.End(parameters, fading);
    for (toon::FadingProjector& faded : fading)
    {
      this->Add(faded.Last, faded.Opacity, faded.Track);
      members.push_back(std::move(faded.Members));
    }
  }

  void AddTo(vtkFieldData* fieldData) const
  {
    const auto k = static_cast<vtkIdType>(this->Projectors.size());
    auto position = NewClusterArray("HighlightProjectorPosition", 3, k);
    auto look = NewClusterArray("HighlightProjectorLook", 3, k);
    auto up = NewClusterArray("HighlightProjectorUp", 3, k);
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
    for (vtkIdType c = 0; c < k; ++c)
    {
      const toon::Projector& projector = this->Projectors[static_cast<std::size_t>(c)];
      position->SetTypedTuple(c, projector.Position.data());
      look->SetTypedTuple(c, projector.Look.data());
      up->SetTypedTuple(c, projector.Up.data());
      right->SetTypedTuple(c, projector.Right.data());
      matrix->SetTypedTuple(c, projector.Matrix.data());
      depth->SetTypedTuple(c, projector.DepthRange.data());
      extent->SetValue(c, projector.Extent);
      opacity->SetValue(c, this->Opacity[static_cast<std::size_t>(c)]);
      source->SetValue(c, static_cast<unsigned char>(projector.Source));
      track->SetValue(c, this->Tracks[static_cast<std::size_t>(c)]);
    }
    for (vtkDataArray* array :
      { static_cast<vtkDataArray*>(position), static_cast<vtkDataArray*>(look),
        static_cast<vtkDataArray*>(up), static_cast<vtkDataArray*>(right),
        static_cast<vtkDataArray*>(matrix), static_cast<vtkDataArray*>(depth),
        static_cast<vtkDataArray*>(extent), static_cast<vtkDataArray*>(source),
        static_cast<vtkDataArray*>(opacity), static_cast<vtkDataArray*>(track) })
    {
      fieldData->AddArray(array);
    }
  }
};
}

namespace
{
/// What the filter keeps of one mesh between executions.
struct MeshState
{
  /// The locator holds the points: held by nobody else, they belong to no mesh any more.
  bool Orphaned() const
  {
    vtkPoints* points = this->LocatorMesh->GetPoints();
    return points && points->GetReferenceCount() == 1;
  }

  // Nearest-point queries on the mesh, rebuilt only when its points change.
  vtkNew<vtkStaticPointLocator> Locator;
  vtkNew<vtkPolyData> LocatorMesh;
  vtkPoints* LocatorPoints = nullptr;
  vtkMTimeType LocatorTime = 0;

  toon::AxisCache Boxes;              ///< OBB axes of the previous execution
  toon::ProjectorCoherence Coherence; ///< the tracked clusters' previous projectors

  // Polygons around each point (polys and strips), rebuilt when the cells change, and the
  // HighlightProjectorId array, reused while the point count stays.
  vtkCellArray* LinkedPolys = nullptr;
  vtkCellArray* LinkedStrips = nullptr;
  vtkMTimeType LinkedTime = 0;
  toon::PointPolygons Links;
  toon::ProjectorLabels Labels;
  vtkSmartPointer<vtkFloatArray> ProjectorIds;

  void UpdateLinks(vtkPolyData* mesh)
  {
    vtkCellArray* polys = mesh->GetPolys();
    vtkCellArray* strips = mesh->GetStrips();
    const vtkMTimeType time = std::max(polys->GetMTime(), strips->GetMTime());
    if (polys == this->LinkedPolys && strips == this->LinkedStrips && time == this->LinkedTime &&
      this->Links.NumberOfPoints() == mesh->GetNumberOfPoints())
    {
      return;
    }
    // Another mesh: its projector ids must not overwrite the previous output's.
    this->ProjectorIds = nullptr;
    vtkToonPolygons polygons;
    polygons.Collect(mesh);
    this->Links.Build(polygons.List(), mesh->GetNumberOfPoints());
    this->LinkedPolys = polys;
    this->LinkedStrips = strips;
    this->LinkedTime = time;
  }

  /// HighlightProjectorId (see toon::ProjectorLabels), in time proportional to the clusters;
  /// the lists after the first `live` (fading projectors) take only what those leave.
  vtkFloatArray* DilatedProjectorIds(
    vtkPolyData* mesh, const MemberLists& members, std::size_t live)
  {
    this->UpdateLinks(mesh);
    const vtkIdType n = mesh->GetNumberOfPoints();
    if (!this->ProjectorIds || this->ProjectorIds->GetNumberOfTuples() != n)
    {
      this->ProjectorIds = vtkSmartPointer<vtkFloatArray>::New();
      this->ProjectorIds->SetName("HighlightProjectorId");
      this->ProjectorIds->SetNumberOfTuples(n);
      this->ProjectorIds->FillValue(-1.0F);
      this->Labels.Forget();
    }
    this->Labels.Assign(this->Links, members, this->ProjectorIds->GetPointer(0), live);
    this->ProjectorIds->Modified();
    return this->ProjectorIds;
  }

  void UpdateLocator(vtkPolyData* mesh)
  {
    vtkPoints* points = mesh->GetPoints();
    if (points != this->LocatorPoints || points->GetMTime() != this->LocatorTime)
    {
      // The locator sees only the points: the input's own modification time changes on
      // every frame (new arrays), which would make the locator rebuild itself each time.
      this->LocatorMesh->Initialize();
      this->LocatorMesh->SetPoints(points);
      this->Locator->SetDataSet(this->LocatorMesh);
      this->Locator->BuildLocator();
      this->LocatorPoints = points;
      this->LocatorTime = points->GetMTime();
    }
  }

  /**
   * The construction's projector of a cluster (the paper's, no temporal coherence), in OBB
   * mode with the box history of its vertex set or track: reused, refined (a tracked
   * cluster's previous box, or a cluster born after the first execution's principal axes,
   * when `reuse` < 1), or computed by CGAL's optimizer; the box is kept for the next
   * execution. `reused` counts the boxes reused.
   */
  toon::Projector Construct(const toon::ClusterGeometry& cluster,
    const std::vector<std::int64_t>& ids, int track, const toon::ProjectorParameters& parameters,
    double reuse, vtkIdType& reused)
  {
    if (parameters.UpMode != toon::UpVectorMode::OBB)
    {
      return toon::ComputeProjector(cluster, parameters);
    }
    const toon::AxisCache::Hit box = this->Boxes.Find(ids, track, reuse);
    reused += box.Axis ? 1 : 0;
    toon::BoxAxes principal{};
    const toon::BoxAxes* seed = box.Seed;
    if (!seed && !box.Axis && reuse < 1.0 && this->Coherence.HasHistory() &&
      toon::PrincipalBox(cluster, principal))
    {
      seed = &principal;
    }
    toon::Vector3 axis{ 0, 0, 0 };
    toon::BoxAxes computed{};
    const toon::Projector projector =
      toon::ComputeProjector(cluster, parameters, box.Axis, &axis, seed, &computed);
    // A reused axis keeps the box it came with; a new or refined box is this set's.
    this->Boxes.Keep(box.Basis ? *box.Basis : ids, axis, track,
      box.Axis ? (box.Box ? *box.Box : toon::BoxAxes{}) : computed);
    return projector;
  }

  /// What the core needs of cluster `c`: its points, P_m, N_m, the spacing at its peak and,
  /// for Curvature mode, the mesh points around the peak.
  toon::ClusterGeometry GeometryOf(const ClusterTable& table, vtkIdType c,
    const std::vector<std::int64_t>& ids, vtkPoints* points, int neighbors, vtkIdList* nearest)
  {
    toon::ClusterGeometry cluster;
    table.Centers->GetTuple(c, cluster.Center.data());
    table.MeanNormals->GetTuple(c, cluster.MeanNormal.data());
    cluster.Points.reserve(ids.size());
    for (std::int64_t p : ids)
    {
      cluster.Points.push_back(PointOf(points, p));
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
    // The spacing is the mean distance to the six nearest distinct points.
    std::vector<toon::Vector3> around = NearestDistinctPoints(
      this->Locator, points, PointOf(points, peak), std::max(neighbors, 7), nearest);
    cluster.Spacing = toon::MeanSpacing(around, 6);
    if (neighbors > 0)
    {
      around.resize(std::min(around.size(), static_cast<std::size_t>(neighbors)));
      cluster.Neighborhood = std::move(around);
    }
    return cluster;
  }
};
}
struct vtkHighlightProjectorFilter::Internals
{
  /// One state per mesh: the blocks of composite input keep theirs from frame to frame.
  vtkToonMeshCache<MeshState> Meshes;
};

vtkHighlightProjectorFilter::vtkHighlightProjectorFilter()
  : Internal(new Internals)
{
}

vtkHighlightProjectorFilter::~vtkHighlightProjectorFilter() = default;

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
  const std::pair<const char*, double> positive[] = { { "Distance", this->Distance },
    { "Margin", this->Margin }, { "PatternScale", this->PatternScale } };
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
  return true;
}

int vtkHighlightProjectorFilter::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  output->Initialize();
  this->NumberOfReusedBoxes = 0;
  if (!input || !this->CheckParameters())
  {
    return input ? 0 : 1;
  }
  if (input->GetNumberOfPoints() == 0)
  {
    output->ShallowCopy(input);
    return 1;
  }
  ClusterTable table;
  std::string error;
  MemberLists members; // each cluster's points, in increasing id order
  if (!table.Fetch(input, error) ||
    (!ListedMembers(input, table, members) && !ScannedMembers(input, table, members, error)))
  {
    vtkErrorMacro(<< error);
    return 0;
  }

  MeshState& cache = this->Internal->Meshes.Find(input);
  cache.UpdateLocator(input);
  const toon::ProjectorParameters parameters = this->Parameters();
  const bool coherent = this->TemporalCoherence && table.TrackIds;
  if (!coherent)
  {
    cache.Coherence.Reset();
  }
  const toon::CoherenceParameters coherence = this->Coherence();
  const double reuse = coherent ? this->ObbReuseOverlap : 1.0;
  vtkPoints* points = input->GetPoints();
  cache.Boxes.Begin(points, points->GetMTime(), parameters);
  const int neighbors = this->UpVectorMode == Curvature ? this->CurvatureNeighbors : 0;
  ProjectorTable placed;
  vtkNew<vtkIdList> nearest;
  for (vtkIdType c = 0; c < table.NumberOfClusters; ++c)
  {
    const std::vector<std::int64_t>& ids = members[static_cast<std::size_t>(c)];
    const toon::ClusterGeometry cluster =
      cache.GeometryOf(table, c, ids, points, neighbors, nearest);
    const int track = table.TrackOf(c);
    toon::Projector projector =
      cache.Construct(cluster, ids, track, parameters, reuse, this->NumberOfReusedBoxes);
    double opacity = 1.0;
    if (coherent)
    {
      projector = cache.Coherence.Follow(
        track, table.AgeOf(c), projector, cluster, ids, parameters, coherence, opacity);
    }
    placed.Add(projector, opacity, track);
    if (c % 64 == 0)
    {
      this->UpdateProgress(static_cast<double>(c) / static_cast<double>(table.NumberOfClusters));
    }
  }
  cache.Boxes.End();
  const std::size_t live = members.size();
  if (coherent)
  {
    placed.AddFading(cache.Coherence, coherence, members);
  }

  output->ShallowCopy(input);
  output->GetPointData()->AddArray(cache.DilatedProjectorIds(input, members, live));
  placed.AddTo(output->GetFieldData());
  return 1;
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
  parameters.IsotropyTolerance = this->IsotropyTolerance;
  parameters.ObbPointCap = static_cast<std::size_t>(this->ObbPointCap);
  parameters.ObbSeed = static_cast<unsigned int>(this->ObbSeed);
  return parameters;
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

void vtkHighlightProjectorFilter::ResetCoherence()
{
  this->Internal->Meshes.ForEach([](MeshState& mesh) { mesh.Coherence.Reset(); });
}

void vtkHighlightProjectorFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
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
}
