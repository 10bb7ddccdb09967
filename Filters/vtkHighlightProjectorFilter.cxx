// SPDX-License-Identifier: BSD-3-Clause
#include "vtkHighlightProjectorFilter.h"

#include "HighlightProjector.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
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
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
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

/**
 * The clusters' points from the cluster filter's HighlightMemberIds / HighlightMemberOffset,
 * checked against HighlightClusterId for every listed point (time proportional to the
 * clusters, not to the mesh). False when the lists are missing or disagree.
 */
bool ListedMembers(vtkPolyData* input, vtkDataArray* clusterIds, vtkIdType k,
  std::vector<std::vector<vtkIdType>>& members)
{
  vtkFieldData* fieldData = input->GetFieldData();
  auto* ids = vtkArrayDownCast<vtkIdTypeArray>(fieldData->GetArray("HighlightMemberIds"));
  auto* offsets = vtkArrayDownCast<vtkIdTypeArray>(fieldData->GetArray("HighlightMemberOffset"));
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
    std::vector<vtkIdType>& cluster = members[static_cast<std::size_t>(c)];
    for (vtkIdType j = begin; j < end; ++j)
    {
      const vtkIdType p = ids->GetValue(j);
      if (p < 0 || p >= n || clusterIds->GetTuple1(p) != static_cast<double>(c) ||
        (!cluster.empty() && p <= cluster.back()))
      {
        return false;
      }
      cluster.push_back(p);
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

  // OBB axes of the previous execution, by exact vertex set, valid for one geometry and
  // one set of OBB parameters.
  std::map<std::vector<vtkIdType>, toon::Vector3> Boxes;
  vtkPoints* BoxPoints = nullptr;
  vtkMTimeType BoxTime = 0;
  int BoxCap = -1;
  int BoxSeed = -1;
  double BoxTolerance = -1.0;
  double BoxNormal[3] = { 0, 0, 0 };

  // Polygons around each point (polys and strips), rebuilt when the cells change, and the
  // HighlightProjectorId array, reused while the point count stays.
  vtkCellArray* LinkedPolys = nullptr;
  vtkCellArray* LinkedStrips = nullptr;
  vtkMTimeType LinkedTime = 0;
  std::vector<std::int64_t> CellOffsets; ///< cell c: CellPoints[CellOffsets[c]..[c+1])
  std::vector<vtkIdType> CellPoints;
  std::vector<std::int64_t> PointCellOffsets; ///< point p: PointCells[...[p]..[p+1])
  std::vector<std::int64_t> PointCells;
  vtkSmartPointer<vtkFloatArray> ProjectorIds;
  std::vector<vtkIdType> Assigned; ///< points given an id by the previous execution

  void UpdateLinks(vtkPolyData* mesh)
  {
    vtkCellArray* polys = mesh->GetPolys();
    vtkCellArray* strips = mesh->GetStrips();
    const vtkMTimeType time = std::max(polys->GetMTime(), strips->GetMTime());
    if (polys == this->LinkedPolys && strips == this->LinkedStrips && time == this->LinkedTime &&
      this->PointCellOffsets.size() == static_cast<std::size_t>(mesh->GetNumberOfPoints()) + 1)
    {
      return;
    }
    // Another mesh: its projector ids must not overwrite the previous output's.
    this->ProjectorIds = nullptr;
    this->Assigned.clear();
    this->CellOffsets.assign(1, 0);
    this->CellPoints.clear();
    for (vtkCellArray* cells : { polys, strips })
    {
      auto it = vtk::TakeSmartPointer(cells->NewIterator());
      for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
      {
        vtkIdType size;
        const vtkIdType* ids;
        it->GetCurrentCell(size, ids);
        this->CellPoints.insert(this->CellPoints.end(), ids, ids + size);
        this->CellOffsets.push_back(static_cast<std::int64_t>(this->CellPoints.size()));
      }
    }
    const auto n = static_cast<std::size_t>(mesh->GetNumberOfPoints());
    this->PointCellOffsets.assign(n + 1, 0);
    for (vtkIdType p : this->CellPoints)
    {
      if (p >= 0 && static_cast<std::size_t>(p) < n)
      {
        ++this->PointCellOffsets[static_cast<std::size_t>(p) + 1];
      }
    }
    std::partial_sum(
      this->PointCellOffsets.begin(), this->PointCellOffsets.end(), this->PointCellOffsets.begin());
    this->PointCells.assign(static_cast<std::size_t>(this->PointCellOffsets[n]), 0);
    std::vector<std::int64_t> fill(
      this->PointCellOffsets.begin(), this->PointCellOffsets.end() - 1);
    for (std::size_t c = 0; c + 1 < this->CellOffsets.size(); ++c)
    {
      for (std::int64_t k = this->CellOffsets[c]; k < this->CellOffsets[c + 1]; ++k)
      {
        const vtkIdType p = this->CellPoints[static_cast<std::size_t>(k)];
        if (p >= 0 && static_cast<std::size_t>(p) < n)
        {
          this->PointCells[static_cast<std::size_t>(fill[static_cast<std::size_t>(p)]++)] =
            static_cast<std::int64_t>(c);
        }
      }
    }
    this->LinkedPolys = polys;
    this->LinkedStrips = strips;
    this->LinkedTime = time;
  }

  /**
   * Each point's cluster, then, for points outside every cluster, the lowest-numbered
   * cluster of a polygon they share with one: every vertex of a border triangle names the
   * same projector, so a flat per-vertex attribute picks it for the whole triangle. Costs
   * time proportional to the clusters and their one ring, not to the mesh.
   */
  vtkFloatArray* DilatedProjectorIds(
    vtkPolyData* mesh, const std::vector<std::vector<vtkIdType>>& members)
  {
    this->UpdateLinks(mesh);
    const vtkIdType n = mesh->GetNumberOfPoints();
    if (!this->ProjectorIds || this->ProjectorIds->GetNumberOfTuples() != n)
    {
      this->ProjectorIds = vtkSmartPointer<vtkFloatArray>::New();
      this->ProjectorIds->SetName("HighlightProjectorId");
      this->ProjectorIds->SetNumberOfTuples(n);
      this->ProjectorIds->FillValue(-1.0F);
      this->Assigned.clear();
    }
    float* ids = this->ProjectorIds->GetPointer(0);
    for (vtkIdType p : this->Assigned)
    {
      ids[p] = -1.0F;
    }
    this->Assigned.clear();
    for (std::size_t c = 0; c < members.size(); ++c)
    {
      for (vtkIdType p : members[c])
      {
        ids[p] = static_cast<float>(c);
        this->Assigned.push_back(p);
      }
    }
    for (std::size_t c = 0; c < members.size(); ++c)
    {
      for (vtkIdType p : members[c])
      {
        for (std::int64_t j = this->PointCellOffsets[p]; j < this->PointCellOffsets[p + 1]; ++j)
        {
          const auto cell = static_cast<std::size_t>(this->PointCells[static_cast<std::size_t>(j)]);
          for (std::int64_t k = this->CellOffsets[cell]; k < this->CellOffsets[cell + 1]; ++k)
          {
            const vtkIdType q = this->CellPoints[static_cast<std::size_t>(k)];
            // A cell may name points the mesh does not have (the cluster filter skips it).
            if (q >= 0 && q < n && ids[q] < 0.0F)
            {
              ids[q] = static_cast<float>(c);
              this->Assigned.push_back(q);
            }
          }
        }
      }
    }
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

  vtkDataArray* clusterIds = input->GetPointData()->GetArray("HighlightClusterId");
  vtkFieldData* fieldData = input->GetFieldData();
  vtkDataArray* centers = fieldData->GetArray("HighlightCenter");
  vtkDataArray* normals = fieldData->GetArray("HighlightMeanNormal");
  vtkDataArray* peaks = fieldData->GetArray("HighlightPeakPointId");
  const std::pair<const char*, vtkDataArray*> required[] = { { "HighlightClusterId", clusterIds },
    { "HighlightCenter", centers }, { "HighlightMeanNormal", normals },
    { "HighlightPeakPointId", peaks } };
  for (const auto& array : required)
  {
    if (!array.second)
    {
      vtkErrorMacro(
        "the input has no " << array.first << " array: run vtkHighlightClusterFilter first");
      return 0;
    }
  }
  const vtkIdType k = centers->GetNumberOfTuples();
  if (normals->GetNumberOfTuples() != k || peaks->GetNumberOfTuples() != k ||
    centers->GetNumberOfComponents() != 3 || normals->GetNumberOfComponents() != 3)
  {
    vtkErrorMacro("the cluster field arrays disagree on the number of clusters");
    return 0;
  }

  // The points of each cluster, in increasing id order: from the cluster filter's member
  // list when it is there and agrees with HighlightClusterId, else by a scan of every point.
  const vtkIdType n = input->GetNumberOfPoints();
  std::vector<std::vector<vtkIdType>> members(static_cast<std::size_t>(k));
  if (!ListedMembers(input, clusterIds, k, members))
  {
    members.assign(static_cast<std::size_t>(k), {});
    vtkIntArray* typedIds = vtkArrayDownCast<vtkIntArray>(clusterIds);
    const int* rawIds = typedIds ? typedIds->GetPointer(0) : nullptr;
    for (vtkIdType p = 0; p < n; ++p)
    {
      const double c = rawIds ? static_cast<double>(rawIds[p]) : clusterIds->GetTuple1(p);
      if (c >= 0.0)
      {
        if (!(c < static_cast<double>(k)))
        {
          vtkErrorMacro("HighlightClusterId " << c << " at point " << p << " but only " << k
                                              << " clusters in the field data");
          return 0;
        }
        members[static_cast<std::size_t>(c)].push_back(p);
      }
    }
  }

  MeshState& cache = this->Internal->Meshes.Find(input);
  vtkPoints* points = input->GetPoints();
  cache.UpdateLocator(input);
  if (points != cache.BoxPoints || points->GetMTime() != cache.BoxTime ||
    cache.BoxCap != this->ObbPointCap || cache.BoxSeed != this->ObbSeed ||
    cache.BoxTolerance != this->IsotropyTolerance)
  {
    cache.Boxes.clear();
    cache.BoxPoints = points;
    cache.BoxTime = points->GetMTime();
    cache.BoxCap = this->ObbPointCap;
    cache.BoxSeed = this->ObbSeed;
    cache.BoxTolerance = this->IsotropyTolerance;
  }
  std::map<std::vector<vtkIdType>, toon::Vector3> boxes;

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

  auto position = NewClusterArray("HighlightProjectorPosition", 3, k);
  auto look = NewClusterArray("HighlightProjectorLook", 3, k);
  auto up = NewClusterArray("HighlightProjectorUp", 3, k);
  auto right = NewClusterArray("HighlightProjectorRight", 3, k);
  auto matrix = NewClusterArray("HighlightProjectorMatrix", 16, k);
  auto depth = NewClusterArray("HighlightDepthRange", 2, k);
  auto extent = NewClusterArray("HighlightProjectorExtent", 1, k);
  vtkNew<vtkUnsignedCharArray> source;
  source->SetName("HighlightUpVectorSource");
  source->SetNumberOfTuples(k);

  vtkNew<vtkIdList> nearest;
  for (vtkIdType c = 0; c < k; ++c)
  {
    const std::vector<vtkIdType>& ids = members[static_cast<std::size_t>(c)];
    toon::ClusterGeometry cluster;
    centers->GetTuple(c, cluster.Center.data());
    normals->GetTuple(c, cluster.MeanNormal.data());
    cluster.Points.reserve(ids.size());
    for (vtkIdType p : ids)
    {
      cluster.Points.push_back(PointOf(points, p));
    }
    if (cluster.Points.empty())
    {
      cluster.Points.push_back(cluster.Center);
    }
    // The mesh's spacing at the peak: mean distance to its six nearest distinct points.
    auto peak = static_cast<vtkIdType>(peaks->GetTuple1(c));
    if (peak < 0 || peak >= n)
    {
      peak = ids.empty() ? 0 : ids.front();
    }
    const toon::Vector3 peakPoint = PointOf(points, peak);
    const int wanted = this->UpVectorMode == Curvature ? this->CurvatureNeighbors : 7;
    const std::vector<toon::Vector3> around =
      NearestDistinctPoints(cache.Locator, points, peakPoint, wanted, nearest);
    double spacing = 0.0;
    int counted = 0;
    for (std::size_t j = 1; j < around.size() && j < 7; ++j) // around[0] is the peak's position
    {
      const toon::Vector3& q = around[j];
      const double d = std::sqrt((q[0] - peakPoint[0]) * (q[0] - peakPoint[0]) +
        (q[1] - peakPoint[1]) * (q[1] - peakPoint[1]) +
        (q[2] - peakPoint[2]) * (q[2] - peakPoint[2]));
      if (d > 0.0 && std::isfinite(d))
      {
        spacing += d;
        ++counted;
      }
    }
    cluster.Spacing = counted ? spacing / counted : 0.0;
    if (this->UpVectorMode == Curvature)
    {
      cluster.Neighborhood = around;
    }

    const toon::Vector3* reused = nullptr;
    if (this->UpVectorMode == OBB)
    {
      const auto hit = cache.Boxes.find(ids);
      if (hit != cache.Boxes.end())
      {
        reused = &hit->second;
        ++this->NumberOfReusedBoxes;
      }
    }
    toon::Vector3 axis{ 0, 0, 0 };
    const toon::Projector projector = toon::ComputeProjector(cluster, parameters, reused, &axis);
    if (this->UpVectorMode == OBB)
    {
      boxes.emplace(ids, axis);
    }
    position->SetTypedTuple(c, projector.Position.data());
    look->SetTypedTuple(c, projector.Look.data());
    up->SetTypedTuple(c, projector.Up.data());
    right->SetTypedTuple(c, projector.Right.data());
    matrix->SetTypedTuple(c, projector.Matrix.data());
    depth->SetTypedTuple(c, projector.DepthRange.data());
    extent->SetValue(c, projector.Extent);
    source->SetValue(c, static_cast<unsigned char>(projector.Source));
    if (c % 64 == 0)
    {
      this->UpdateProgress(static_cast<double>(c) / static_cast<double>(k));
    }
  }
  cache.Boxes.swap(boxes);

  output->ShallowCopy(input);
  output->GetPointData()->AddArray(cache.DilatedProjectorIds(input, members));
  vtkFieldData* outField = output->GetFieldData();
  for (vtkDataArray* array :
    { static_cast<vtkDataArray*>(position), static_cast<vtkDataArray*>(look),
      static_cast<vtkDataArray*>(up), static_cast<vtkDataArray*>(right),
      static_cast<vtkDataArray*>(matrix), static_cast<vtkDataArray*>(depth),
      static_cast<vtkDataArray*>(extent), static_cast<vtkDataArray*>(source) })
  {
    outField->AddArray(array);
  }
  return 1;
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
  os << indent << "NumberOfReusedBoxes: " << this->NumberOfReusedBoxes << "\n";
}
