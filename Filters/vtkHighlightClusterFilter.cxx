// SPDX-License-Identifier: BSD-3-Clause
#include "vtkHighlightClusterFilter.h"

#include "ClusterTracking.h"
#include "FastShading.h"
#include "Geometry.h"
#include "HeldBytes.h"
#include "HighlightClusterSearch.h"
#include "HugePages.h"
#include "MeshGraph.h"
#include "NormalConePatches.h"
#include "PieceMerge.h"
#include "ReflectionModel.h"

#include "vtkActor.h"
#include "vtkArrayDispatch.h"
#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkCompositeDataSet.h"
#include "vtkDataArray.h"
#include "vtkDataArrayRange.h"
#include "vtkDemandDrivenPipeline.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkMath.h"
#include "vtkMatrix3x3.h"
#include "vtkMatrix4x4.h"
#include "vtkMultiProcessController.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkProp3D.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"
#include "vtkToonArrayChanges.h"
#include "vtkToonMeshCache.h"
#include "vtkToonPieces.h"
#include "vtkToonPolygons.h"
#include "vtkToonThreads.h"
#include "vtkUnsignedCharArray.h"
#include "vtkWeakPointer.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

vtkStandardNewMacro(vtkHighlightClusterFilter);
vtkCxxSetObjectMacro(vtkHighlightClusterFilter, Camera, vtkCamera);
vtkCxxSetObjectMacro(vtkHighlightClusterFilter, Controller, vtkMultiProcessController);

namespace
{
/// Copies any 3-component array into interleaved doubles.
struct CopyTuplesToDouble
{
  template <typename ArrayT>
  void operator()(ArrayT* array, std::vector<double>& out) const
  {
    const auto values = vtk::DataArrayValueRange<3>(array);
    toon::ReserveHuge(out, static_cast<std::size_t>(values.size()));
    out.assign(values.begin(), values.end());
  }
};

void CopyToDouble(vtkDataArray* array, std::vector<double>& out)
{
  if (!vtkArrayDispatch::Dispatch::Execute(array, CopyTuplesToDouble{}, out))
  {
    CopyTuplesToDouble{}(array, out); // vtkDataArray fallback
  }
}

/// Whether the core reads `array` as it is: float or double, 3 components.
bool Viewable(vtkDataArray* array)
{
  return array && array->GetNumberOfComponents() == 3 &&
    (vtkFloatArray::FastDownCast(array) || vtkDoubleArray::FastDownCast(array));
}

/// The values of a Viewable array.
toon::Coordinates ViewOf(vtkDataArray* array)
{
  if (vtkFloatArray* floats = vtkFloatArray::FastDownCast(array))
  {
    return floats->GetPointer(0);
  }
  return vtkDoubleArray::FastDownCast(array)->GetPointer(0);
}

/**
 * `array` for the core to read: viewed (held in `viewed`) where it is Viewable, else copied
 * to double into `copy` (`viewed` null). A float mesh of 10^7 points saves 24 bytes a point
 * this way for its points and as many for its normals.
 */
void ViewOrCopy(
  vtkDataArray* array, vtkSmartPointer<vtkDataArray>& viewed, std::vector<double>& copy)
{
  if (Viewable(array))
  {
    viewed = array;
    std::vector<double>().swap(copy);
    return;
  }
  viewed = nullptr;
  CopyToDouble(array, copy);
}

/// Shades every point in parallel (Exhaustive mode): the float pass where it applies, else
/// the double reference.
struct ShadeFunctor
{
  const toon::VertexShading& Shading;
  const toon::FastShadingPass* Fast;
  double BrightThreshold;
  double SpecularThreshold;
  toon::PointFields Fields;

  void operator()(vtkIdType begin, vtkIdType end) const
  {
    const auto first = static_cast<toon::VertexId>(begin);
    const auto last = static_cast<toon::VertexId>(end);
    if (this->Fast)
    {
      this->Fast->Shade(first, last, this->Fields);
    }
    else
    {
      toon::ShadeRange(
        this->Shading, this->BrightThreshold, this->SpecularThreshold, first, last, this->Fields);
    }
  }
};
}

namespace
{
/// Meshes from this many polygons on have their normals summed by threads.
constexpr std::int64_t ParallelFrom = 65536;

/// Patches (NormalConePatches: about 64 points each) and patch groups (about 16 patches
/// each) from which a loop over them is worth vtkSMPTools' threads.
constexpr vtkIdType ParallelPointsFrom = vtkToonParallelPointsFrom;
constexpr vtkIdType ParallelPatchesFrom = ParallelPointsFrom / 64;
constexpr vtkIdType ParallelGroupsFrom = ParallelPatchesFrom / 16;

/// vtkSMPTools::For as the core's RangeRunner (the core calls it from its own threshold on).
void RunOnThreads(std::int64_t count, const toon::MeshGraph::RangeBody& body)
{
  vtkSMPTools::For(
    0, count, vtkToonGrainOf(count, 1), [&](vtkIdType first, vtkIdType end) { body(first, end); });
}

/// NormalConePatches::Refit by threads (each patch's bound, then each group's: the same).
void RefitPatches(
  toon::NormalConePatches& patches, toon::Coordinates points, toon::Coordinates normals)
{
  patches.PrepareRefit(points, normals);
  vtkSMPTools::For(0, patches.NumberOfPatches(),
    vtkToonGrainOf(patches.NumberOfPatches(), ParallelPatchesFrom),
    [&](vtkIdType first, vtkIdType end)
    { patches.RefitPatches(static_cast<std::int32_t>(first), static_cast<std::int32_t>(end)); });
  vtkSMPTools::For(0, patches.NumberOfGroups(),
    vtkToonGrainOf(patches.NumberOfGroups(), ParallelGroupsFrom),
    [&](vtkIdType first, vtkIdType end)
    { patches.RefitGroups(static_cast<std::int32_t>(first), static_cast<std::int32_t>(end)); });
}

/// What the filter keeps of one mesh between executions: built when the mesh (its points,
/// cells or normals) changes, reused while only the view does.
struct MeshState
{
  // What the data below was built from.
  vtkMTimeType PointsTime = 0;
  vtkMTimeType PointArrayTime = 0; ///< the points' data array's, at RecordInput
  vtkWeakPointer<vtkCellArray> Polys;
  vtkWeakPointer<vtkCellArray> Strips;
  vtkMTimeType CellsTime = 0;
  std::uint64_t CellsFingerprint = 0; ///< vtkToonPolygons::Fingerprint of the cells
  vtkWeakPointer<vtkDataArray> InputNormals;
  vtkMTimeType NormalsTime = 0;
  vtkIdType NumberOfPoints = -1;
  toon::MeshGraph Graph;
  /// How threads sum the normals (per connectivity and thread count; Parts 0: none yet).
  toon::MeshGraph::NormalSumPlan NormalPlan;
  toon::NormalConePatches Patches; ///< built on the first Exact execution for this mesh
  bool PatchesBuilt = false;
  bool Distributed = false;  ///< built for a piece of a distributed mesh (see SharedGroups)
  bool NormalsFresh = false; ///< Update made new normals: FinishNormals() follows
  // The points and normals the core reads: the input's own arrays where they are float or
  // double (ViewedPoints, ViewedNormals), else copies in double (Points, Normals); computed
  // normals are in Normals. PointValues() and NormalValues() view whichever it is.
  vtkSmartPointer<vtkDataArray> ViewedPoints;
  vtkSmartPointer<vtkDataArray> ViewedNormals;
  std::vector<double> Points;
  std::vector<double> Normals;
  toon::Coordinates PointValues() const
  {
    return this->ViewedPoints ? ViewOf(this->ViewedPoints) : this->Points.data();
  }
  toon::Coordinates NormalValues() const
  {
    return this->ViewedNormals ? ViewOf(this->ViewedNormals) : this->Normals.data();
  }
  toon::VertexId PointCount() const { return this->Graph.NumberOfPoints(); }
  /// NormalSmoothing: the normals averaged over SmoothingRings rings (empty when 0).
  std::vector<double> SmoothedNormals;
  int SmoothingRings = 0;
  /// The float copy the Exhaustive pass reads (made on its first use for these points and
  /// classifying normals).
  toon::FloatShadingPoints FloatShading;
  bool FloatShadingMade = false;
  vtkSmartPointer<vtkFloatArray> ComputedNormals;     ///< set when the input had no normals
  std::vector<toon::HighlightClusterSearch> Searches; ///< one per light (coherence state)
  toon::ClusterTracker Tracker;
  /// The edge lengths' sum and count (MeshGraph::EdgeLengths): twice their mean is how far
  /// tracking lets a cluster slide, with its radius (distributed, the pieces' sums add up).
  std::pair<double, std::int64_t> Edges{ 0.0, 0 };
  double MeanEdgeLength() const { return toon::MeshGraph::MeanOf(this->Edges); }
  // Distributed over several ranks (vtkToonPieces): the weld groups this piece may share
  // with others (the boundary of the polygons it owns), a flag per weld group, and their
  // normal sums over those polygons (when the normals are computed here).
  std::vector<toon::VertexId> SharedGroups;
  std::vector<std::uint8_t> IsShared;
  std::vector<double> SharedSums;
  std::vector<std::uint8_t> GhostOnly; ///< with ghost cells: 1 for a point only they use
  // Distributed Randomized: this piece's share of the whole mesh's sample, and what it was
  // made from (the global ids array as of its time, the key space, fraction and seed).
  std::vector<toon::VertexId> PieceSamples;
  vtkWeakPointer<vtkDataArray> SampledIds;
  vtkMTimeType SampledIdsTime = 0;
  std::int64_t SampledKeySpace = -1;
  double SampledFraction = -1.0;
  vtkTypeUInt64 SampledSeed = 0;
  std::int64_t LargestKey = -1; ///< the largest global id of SampledIds
  /// Distributed Randomized, per weld group: == SeamEpoch when every piece holding it knows
  /// it is clustered in the current light's search.
  std::vector<std::uint32_t> SeamSent;
  std::uint32_t SeamEpoch = 0;
  // SampleByPosition (and distributed Randomized without global ids): the points sampled by
  // their positions, and the points' time, fraction and seed they were made for.
  std::vector<toon::VertexId> PositionSampled;
  vtkMTimeType PositionSampledTime = 0;
  double PositionSampledFraction = -1.0;
  vtkTypeUInt64 PositionSampledSeed = 0;

  const std::vector<toon::VertexId>* PositionSamples(double fraction, vtkTypeUInt64 seed)
  {
    if (this->PositionSampledTime != this->PointsTime ||
      this->PositionSampledFraction != fraction || this->PositionSampledSeed != seed)
    {
      this->PositionSampled = toon::HighlightClusterSearch::PositionSamples(
        this->PointValues(), this->PointCount(), fraction, seed);
      this->PositionSampledTime = this->PointsTime;
      this->PositionSampledFraction = fraction;
      this->PositionSampledSeed = seed;
    }
    return &this->PositionSampled;
  }
  // The lights after the first search, one after the other, into one scratch set of
  // fields, merged into the output after each; unshaded everywhere between two lights
  // unless ScratchClean (below) is false (an Exhaustive light wrote every point).
  std::vector<float> ScratchIntensity;
  std::vector<std::uint8_t> ScratchLabel;
  std::vector<std::int32_t> ScratchClusterId;
  /// The output points the lights after the first wrote in this execution (sparse runs),
  /// and those of the execution before, which this one reset.
  std::vector<toon::VertexId> ExtraWritten;
  std::vector<toon::VertexId> ExtraReset;

  toon::PointFields Scratch(vtkIdType numberOfPoints)
  {
    const auto n = static_cast<std::size_t>(numberOfPoints);
    if (this->ScratchLabel.size() != n)
    {
      this->ScratchIntensity.assign(n, 0.0F);
      this->ScratchLabel.assign(n, static_cast<std::uint8_t>(toon::ToonLabel::Dark));
      this->ScratchClusterId.assign(n, -1);
      this->ScratchClean = true;
    }
    return toon::PointFields{ this->ScratchIntensity.data(), this->ScratchLabel.data(),
      this->ScratchClusterId.data() };
  }

  // Output point arrays, reused across executions of the same mesh so that a moving
  // camera costs no allocation proportional to the mesh.
  vtkSmartPointer<vtkFloatArray> Intensity;
  vtkSmartPointer<vtkUnsignedCharArray> Label;
  vtkMTimeType LabelSince = 0; ///< Label's modification time before this execution wrote it
  vtkSmartPointer<vtkIntArray> ClusterId;
  bool ArraysHoldLastRun = false;
  bool ScratchClean = false; ///< the scratch fields are unshaded everywhere

  /// It holds the mesh's point and normal arrays it reads in place, not the mesh's points
  /// (vtkPoints): the mesh's own lifetime decides.
  static bool Orphaned() { return false; }

  /// Whether `input` is still the mesh this state was built from.
  bool Holds(vtkPolyData* input) const
  {
    vtkDataArray* normals = input->GetPointData()->GetNormals();
    return this->NumberOfPoints == input->GetNumberOfPoints() &&
      this->PointsTime == input->GetPoints()->GetMTime() && this->SameCellArrays(input) &&
      this->InputNormals.Get() == normals &&
      this->NormalsTime == (normals ? normals->GetMTime() : 0);
  }

  /// The same cell arrays, unmodified, as at the last build.
  bool SameCellArrays(vtkPolyData* input) const
  {
    return this->Polys.Get() == input->GetPolys() && this->Strips.Get() == input->GetStrips() &&
      this->CellsTime == CellsTimeOf(input);
  }

  static vtkMTimeType CellsTimeOf(vtkPolyData* input)
  {
    return std::max(input->GetPolys()->GetMTime(), input->GetStrips()->GetMTime());
  }

  /// Bytes held: the copies, the graph, the patches, the searches, the output arrays.
  std::int64_t Bytes() const
  {
    std::int64_t bytes = toon::HeldBytes(this->Points, this->Normals, this->SmoothedNormals) +
      this->FloatShading.Bytes() + this->Graph.Bytes() + this->Patches.Bytes() +
      toon::HeldBytes(this->SharedGroups, this->IsShared, this->SharedSums, this->GhostOnly,
        this->PieceSamples, this->PositionSampled, this->SeamSent, this->NormalPlan.FirstPart);
    for (const auto& queued : this->NormalPlan.Queued)
    {
      bytes += toon::HeldBytes(queued);
    }
    for (const toon::HighlightClusterSearch& search : this->Searches)
    {
      bytes += search.Bytes(&search == &this->Searches.front()); // one shared scratch
    }
    bytes += toon::HeldBytes(this->ScratchIntensity, this->ScratchLabel, this->ScratchClusterId,
      this->ExtraWritten, this->ExtraReset);
    for (vtkDataArray* array : { static_cast<vtkDataArray*>(this->Intensity.Get()),
           static_cast<vtkDataArray*>(this->Label.Get()),
           static_cast<vtkDataArray*>(this->ClusterId.Get()),
           static_cast<vtkDataArray*>(this->ComputedNormals.Get()) })
    {
      bytes += array ? static_cast<std::int64_t>(array->GetActualMemorySize()) * 1024 : 0;
    }
    return bytes;
  }

  /// The float copy of the points and of `normals` (the classifying ones).
  const toon::FloatShadingPoints& FloatPoints(toon::Coordinates normals)
  {
    if (!this->FloatShadingMade)
    {
      const toon::VertexId n = this->PointCount();
      const toon::Coordinates points = this->PointValues();
      this->FloatShading.Prepare(
        points, n, n < ParallelPointsFrom ? toon::MeshGraph::RangeRunner() : RunOnThreads);
      vtkSMPThreadLocal<double> radius(0.0); // the largest is the same however split
      vtkSMPTools::For(0, n, vtkToonGrainOf(n, ParallelPointsFrom),
        [&](vtkIdType first, vtkIdType end)
        {
          double& mine = radius.Local();
          mine = std::max(mine,
            this->FloatShading.Convert(points, normals, static_cast<toon::VertexId>(first),
              static_cast<toon::VertexId>(end)));
        });
      double largest = 0.0;
      for (const double r : radius)
      {
        largest = std::max(largest, r);
      }
      this->FloatShading.SetRadius(largest);
      this->FloatShadingMade = true;
    }
    return this->FloatShading;
  }

  /// Remembers what the state now describes.
  void RecordInput(vtkPolyData* input, std::uint64_t fingerprint)
  {
    vtkDataArray* normals = input->GetPointData()->GetNormals();
    this->NumberOfPoints = input->GetNumberOfPoints();
    this->PointsTime = input->GetPoints()->GetMTime();
    this->PointArrayTime = input->GetPoints()->GetData()->GetMTime();
    this->Polys = input->GetPolys();
    this->Strips = input->GetStrips();
    this->CellsTime = CellsTimeOf(input);
    this->CellsFingerprint = fingerprint;
    this->InputNormals = normals;
    this->NormalsTime = normals ? normals->GetMTime() : 0;
  }

  /// The input's normals if usable (3 components, one per point), else null.
  static vtkDataArray* UsableNormals(vtkPolyData* input)
  {
    vtkDataArray* normals = input->GetPointData()->GetNormals();
    return normals && normals->GetNumberOfComponents() == 3 &&
        normals->GetNumberOfTuples() == input->GetNumberOfPoints()
      ? normals
      : nullptr;
  }

  /// Distributed: the weld groups on the boundary of the polygons this piece owns (not
  /// `ghosts`), which other pieces may hold too.
  void FindSharedGroups(const toon::PolygonList& polygons, const std::vector<std::uint8_t>& ghosts)
  {
    this->SharedGroups.clear();
    this->IsShared.assign(this->Distributed ? this->Graph.NumberOfWeldedVertices() : 0, 0);
    if (!this->Distributed)
    {
      return;
    }
    this->SharedGroups =
      this->Graph.BoundaryWeldGroups(polygons, ghosts.empty() ? nullptr : ghosts.data());
    this->GhostOnly = this->GhostOnlyPoints(polygons, ghosts);
    for (const toon::VertexId group : this->SharedGroups)
    {
      this->IsShared[group] = 1;
    }
  }

  /**
   * The normals: the input's, or (none usable) the welded mesh's, then also kept as the
   * ComputedNormals array (the one of the last build, rewritten, when it has the size).
   * Distributed, only the polygons this piece owns count (not `ghosts`): the normal sums of
   * the shared groups are kept for the other pieces' (AddSharedSums), and points that only
   * ghost cells use are left without a normal (dark: their owner labels them). `building`:
   * a new mesh's (its scratch sums ask for huge pages; a time step's reuse freed memory).
   */
  void UpdateNormals(vtkPolyData* input, const toon::PolygonList& polygons,
    const std::vector<std::uint8_t>& ghosts, bool building)
  {
    this->NormalsFresh = true;
    this->SharedSums.clear();
    if (vtkDataArray* normals = UsableNormals(input))
    {
      // Distributed, the normals of points only ghost cells use are cleared: in a copy.
      if (this->Distributed)
      {
        this->ViewedNormals = nullptr;
        CopyToDouble(normals, this->Normals);
      }
      else
      {
        ViewOrCopy(normals, this->ViewedNormals, this->Normals);
      }
      this->ComputedNormals = nullptr;
      this->ClearGhostOnlyNormals(polygons, ghosts);
      return;
    }
    this->ViewedNormals = nullptr;
    const std::size_t values = 3 * static_cast<std::size_t>(this->PointCount());
    toon::ReserveHuge(this->Normals, values);
    this->Normals.resize(values);
    // Without welded duplicates a point's sum is its own: summed in place.
    std::vector<double> welded;
    if (this->Graph.NumberOfWeldedVertices() != this->Graph.NumberOfPoints())
    {
      if (building)
      {
        toon::ReserveHuge(
          welded, 3 * static_cast<std::size_t>(this->Graph.NumberOfWeldedVertices()));
      }
      welded.resize(3 * static_cast<std::size_t>(this->Graph.NumberOfWeldedVertices()));
    }
    double* sums = welded.empty() ? this->Normals.data() : welded.data();
    const std::uint8_t* skip = ghosts.empty() ? nullptr : ghosts.data();
    // Threads on equal ranges of the polygons: the sums of a single pass, bit for bit.
    const int parts = polygons.NumberOfCells < ParallelFrom
      ? 1
      : std::max(1, vtkSMPTools::GetEstimatedNumberOfThreads());
    if (this->NormalPlan.Parts != parts)
    {
      this->Graph.PlanNormalSums(polygons, parts, this->NormalPlan);
    }
    vtkSMPTools::Fill(sums, sums + 3 * std::size_t(this->Graph.NumberOfWeldedVertices()), 0.0);
    vtkSMPTools::For(0, this->NormalPlan.Parts, 1,
      [&](vtkIdType first, vtkIdType end)
      {
        for (vtkIdType part = first; part < end; ++part)
        {
          this->Graph.PartNormalSums(
            this->PointValues(), polygons, skip, static_cast<int>(part), this->NormalPlan, sums);
        }
      });
    toon::MeshGraph::AddQueuedNormalSums(this->NormalPlan, sums);
    for (const toon::VertexId group : this->SharedGroups)
    {
      this->SharedSums.insert(
        this->SharedSums.end(), sums + 3 * std::size_t(group), sums + 3 * std::size_t(group) + 3);
    }
    vtkSMPTools::For(0, this->Graph.NumberOfPoints(),
      vtkToonGrainOf(this->Graph.NumberOfPoints(), ParallelPointsFrom),
      [&](vtkIdType first, vtkIdType end)
      {
        this->Graph.NormalsFromSums(sums, this->Normals.data(), static_cast<toon::VertexId>(first),
          static_cast<toon::VertexId>(end));
      });
    if (!this->ComputedNormals ||
      this->ComputedNormals->GetNumberOfTuples() != input->GetNumberOfPoints())
    {
      this->ComputedNormals = vtkSmartPointer<vtkFloatArray>::New();
      this->ComputedNormals->SetName("Normals");
      this->ComputedNormals->SetNumberOfComponents(3);
      this->ComputedNormals->SetNumberOfTuples(input->GetNumberOfPoints());
      toon::AdviseHugePages(this->ComputedNormals.Get());
    }
  }

  /// The input's normals at points that only ghost cells use are another piece's to label.
  /// The points only `ghosts` cells use (1), none when there are no ghost cells.
  std::vector<std::uint8_t> GhostOnlyPoints(
    const toon::PolygonList& polygons, const std::vector<std::uint8_t>& ghosts) const
  {
    if (ghosts.empty())
    {
      return {};
    }
    // 1: used by a ghost cell, 2: by an owned one.
    std::vector<std::uint8_t> use(static_cast<std::size_t>(this->Graph.NumberOfPoints()), 0);
    for (std::int64_t c = 0; c < polygons.NumberOfCells; ++c)
    {
      for (std::int64_t k = polygons.Offsets[c]; k < polygons.Offsets[c + 1]; ++k)
      {
        const std::int64_t p = polygons.Connectivity[k];
        if (p >= 0 && p < this->Graph.NumberOfPoints())
        {
          use[p] |= ghosts[c] ? 1 : 2;
        }
      }
    }
    for (std::uint8_t& u : use)
    {
      u = u == 1 ? 1 : 0;
    }
    return use;
  }

  void ClearGhostOnlyNormals(
    const toon::PolygonList& polygons, const std::vector<std::uint8_t>& ghosts)
  {
    const std::vector<std::uint8_t> ghostOnly = this->GhostOnlyPoints(polygons, ghosts);
    for (std::size_t p = 0; p < ghostOnly.size(); ++p)
    {
      if (ghostOnly[p])
      {
        std::fill_n(this->Normals.begin() + 3 * p, 3, 0.0);
      }
    }
  }

  /// Distributed: the shared groups as every piece names them.
  std::vector<toon::PointKey> SharedKeys() const
  {
    std::vector<toon::PointKey> keys;
    keys.reserve(this->SharedGroups.size());
    for (const toon::VertexId group : this->SharedGroups)
    {
      keys.push_back(
        toon::PointKey::Of(this->PointValues().Get(this->Graph.WeldGroupFirst(group)).data()));
    }
    return keys;
  }

  /// Distributed: the shared groups' normals from their sums over every piece (3 per group).
  void SetSharedNormals(const std::vector<double>& totals)
  {
    for (std::size_t k = 0; k < this->SharedGroups.size(); ++k)
    {
      double normal[3];
      toon::MeshGraph::UnitNormal(totals.data() + 3 * k, normal);
      const toon::VertexId first = this->Graph.WeldGroupFirst(this->SharedGroups[k]);
      for (const toon::VertexId* p = this->Graph.WeldMembersBegin(first);
           p != this->Graph.WeldMembersEnd(first); ++p)
      {
        std::copy(normal, normal + 3, this->Normals.begin() + 3 * std::size_t(*p));
      }
    }
    this->NormalsFresh = true;
  }

  /// What follows new normals: the rendering copy, the smoothed normals, the exact search's
  /// cones and the float copy.
  void FinishNormals()
  {
    if (!this->NormalsFresh)
    {
      return;
    }
    this->NormalsFresh = false;
    if (this->ComputedNormals)
    {
      // The rendering copy in float, on the threads (3 values a point).
      const double* from = this->Normals.data();
      float* to = this->ComputedNormals->GetPointer(0);
      const auto values = static_cast<vtkIdType>(this->Normals.size());
      vtkSMPTools::For(0, values, vtkToonGrainOf(values, 3 * ParallelPointsFrom),
        [from, to](vtkIdType first, vtkIdType end)
        { std::copy(from + first, from + end, to + first); });
      this->ComputedNormals->Modified();
    }
    this->FloatShadingMade = false;
    if (this->Distributed && this->SmoothingRings > 0)
    {
      return; // smoothed over every piece, then adopted (AdoptSmoothedNormals)
    }
    if (this->SmoothingRings > 0)
    {
      this->Graph.SmoothNormals(
        this->NormalValues(), this->SmoothingRings, this->SmoothedNormals.data());
    }
    if (this->PatchesBuilt)
    {
      RefitPatches(this->Patches, this->PointValues(),
        this->SmoothingRings > 0 ? this->SmoothedNormals.data() : this->NormalValues());
    }
  }

  /**
   * Brings the state to `input`: nothing when it is the same mesh; when only its points or
   * normals changed over the same cells (a time step: the same cell arrays, or others with
   * the same fingerprint), keeps the graph's adjacency, the patch partition and the frame to
   * frame state (coherence, tracks) and refits the rest, as a fresh build would make it;
   * otherwise rebuilds everything. A time step whose points (and input normals) are new
   * arrays with the values of the last (a fixed mesh, a field changing over it) keeps
   * everything and views the new arrays. False (and `error`) when the connectivity is
   * unusable. `built`, `refitted` and `kept` count the three. New normals are finished by
   * FinishNormals() (distributed, after the pieces summed their shared points').
   */
  bool Update(vtkPolyData* input, bool distributed, std::string* error, vtkIdType& built,
    vtkIdType& refitted, vtkIdType& kept)
  {
    if (this->Holds(input) && this->Distributed == distributed)
    {
      return true;
    }
    const bool counted =
      this->NumberOfPoints == input->GetNumberOfPoints() && this->Distributed == distributed;
    const bool sameArrays = counted && this->SameCellArrays(input);
    const std::uint64_t fingerprint =
      sameArrays ? this->CellsFingerprint : vtkToonPolygons::Fingerprint(input);
    if (counted && fingerprint == this->CellsFingerprint)
    {
      if (!distributed && this->SameGeometry(input))
      {
        this->Rebind(input, fingerprint);
        ++kept;
        return true;
      }
      this->Refit(input, fingerprint);
      ++refitted;
      return true;
    }
    this->NumberOfPoints = -1;
    this->ArraysHoldLastRun = false;
    this->SmoothedNormals.clear();
    this->SmoothingRings = 0;
    this->Intensity = nullptr;
    this->PatchesBuilt = false;
    for (toon::HighlightClusterSearch& search : this->Searches)
    {
      search.ResetCoherence();
    }
    this->Tracker.Reset();
    this->Distributed = distributed;
    ++built;
    ViewOrCopy(input->GetPoints()->GetData(), this->ViewedPoints, this->Points);
    vtkToonPolygons collected;
    collected.Collect(input);
    const toon::PolygonList polygons = collected.List();
    if (!this->Graph.Build(
          this->PointValues(), input->GetNumberOfPoints(), polygons, error, RunOnThreads))
    {
      return false;
    }
    this->NormalPlan = {};
    const std::vector<std::uint8_t> ghosts =
      distributed ? vtkToonPolygons::GhostPolygons(input) : std::vector<std::uint8_t>();
    this->FindSharedGroups(polygons, ghosts);
    this->UpdateNormals(input, polygons, ghosts, true);
    this->Edges = this->Graph.EdgeLengths(this->PointValues());
    this->RecordInput(input, fingerprint);
    return true;
  }

  /**
   * Whether `input`'s points and normals are other arrays with the values this state was
   * made from (viewed, so still held): the input's normals then, or computed normals
   * (made from the same points over the same cells) both times.
   */
  bool SameGeometry(vtkPolyData* input) const
  {
    // The arrays viewed must hold what they held then (not rewritten in place since).
    if (!this->ViewedPoints || this->ViewedPoints->GetMTime() != this->PointArrayTime ||
      !vtkToonSameValues(this->ViewedPoints, input->GetPoints()->GetData()))
    {
      return false;
    }
    vtkDataArray* normals = UsableNormals(input);
    if (!normals)
    {
      return !this->ViewedNormals && this->ComputedNormals;
    }
    return this->ViewedNormals && this->ViewedNormals->GetMTime() == this->NormalsTime &&
      vtkToonSameValues(this->ViewedNormals, normals);
  }

  /// Update's time step of a mesh that did not move: the new arrays viewed, nothing made.
  void Rebind(vtkPolyData* input, std::uint64_t fingerprint)
  {
    this->ViewedPoints = input->GetPoints()->GetData();
    if (vtkDataArray* normals = UsableNormals(input))
    {
      this->ViewedNormals = normals;
    }
    // What was made from the point values stays made (the float copy is remade only after
    // new normals, FinishNormals; the position samples are known by the points' time).
    const bool sampled = this->PositionSampledTime == this->PointsTime;
    this->RecordInput(input, fingerprint);
    if (sampled)
    {
      this->PositionSampledTime = this->PointsTime;
    }
  }

  /// Update's time step: new points or normals on the same graph.
  void Refit(vtkPolyData* input, std::uint64_t fingerprint)
  {
    ViewOrCopy(input->GetPoints()->GetData(), this->ViewedPoints, this->Points);
    const bool regrouped = this->Graph.UpdatePoints(this->PointValues(), RunOnThreads);
    if (regrouped)
    {
      this->NormalPlan = {}; // the groups the plan names changed
    }
    vtkToonPolygons collected;
    std::vector<std::uint8_t> ghosts;
    if (!UsableNormals(input) || this->Distributed)
    {
      collected.Collect(input);
    }
    if (this->Distributed)
    {
      ghosts = vtkToonPolygons::GhostPolygons(input);
      if (regrouped)
      {
        this->FindSharedGroups(collected.List(), ghosts);
      }
    }
    this->UpdateNormals(input, collected.List(), ghosts, false);
    this->Edges = this->Graph.EdgeLengths(this->PointValues());
    if (regrouped)
    {
      this->PatchesBuilt = false; // welds changed: the partition follows the new graph
    }
    this->RecordInput(input, fingerprint);
  }

  /**
   * The normals the search classifies with: the true ones, or (NormalSmoothing) those
   * averaged over `rings` rings, made once per mesh and ring count. Changing the count
   * rebuilds the exact search's patches (their cones bound these normals) and restarts the
   * searches' frame coherence.
   */
  toon::Coordinates ClassifyingNormals(int rings)
  {
    if (rings != this->SmoothingRings)
    {
      this->SmoothingRings = rings;
      this->SmoothedNormals.clear();
      if (rings > 0)
      {
        this->SmoothedNormals.resize(3 * static_cast<std::size_t>(this->PointCount()));
        this->Graph.SmoothNormals(this->NormalValues(), rings, this->SmoothedNormals.data());
      }
      this->PatchesBuilt = false;
      this->FloatShadingMade = false;
      this->ArraysHoldLastRun = false;
      for (toon::HighlightClusterSearch& search : this->Searches)
      {
        search.ResetCoherence();
      }
    }
    return rings > 0 ? this->SmoothedNormals.data() : this->NormalValues();
  }

  /// Distributed: SmoothedNormals were made over every piece for `rings` rings; what
  /// follows the classifying normals is made again (as ClassifyingNormals does).
  void AdoptSmoothedNormals(int rings)
  {
    if (rings != this->SmoothingRings)
    {
      this->SmoothingRings = rings;
      for (toon::HighlightClusterSearch& search : this->Searches)
      {
        search.ResetCoherence();
      }
    }
    if (this->PatchesBuilt)
    {
      RefitPatches(this->Patches, this->PointValues(), this->SmoothedNormals.data());
    }
    this->FloatShadingMade = false;
    this->ArraysHoldLastRun = false;
  }

  /**
   * Tells the mappers which labels this execution may have changed (vtkToonArrayChanges),
   * once ArraysHoldLastRun says whether it was a single light's sparse search: that search
   * knows what it shaded and reset; after any other run every label may have changed.
   */
  void RecordLabelChanges()
  {
    const toon::HighlightClusterSearch* search =
      this->ArraysHoldLastRun && !this->Searches.empty() ? &this->Searches[0] : nullptr;
    if (search && !search->ResetEveryPoint() && this->LabelSince != 0)
    {
      vtkToonArrayChanges::Record(this->Label, this->LabelSince,
        { &search->ResetPoints(), &search->ShadedPoints(), &this->ExtraReset,
          &this->ExtraWritten });
    }
    else
    {
      vtkToonArrayChanges::RecordEverything(this->Label);
    }
  }

  toon::PointFields PrepareArrays(vtkIdType numberOfPoints)
  {
    if (!this->Intensity || this->Intensity->GetNumberOfTuples() != numberOfPoints)
    {
      this->Intensity = vtkSmartPointer<vtkFloatArray>::New();
      this->Intensity->SetName("ToonIntensity");
      this->Intensity->SetNumberOfTuples(numberOfPoints);
      toon::AdviseHugePages(this->Intensity.Get());
      this->Label = vtkSmartPointer<vtkUnsignedCharArray>::New();
      this->Label->SetName("ToonLabel");
      this->Label->SetNumberOfTuples(numberOfPoints);
      toon::AdviseHugePages(this->Label.Get());
      this->ClusterId = vtkSmartPointer<vtkIntArray>::New();
      this->ClusterId->SetName("HighlightClusterId");
      this->ClusterId->SetNumberOfTuples(numberOfPoints);
      toon::AdviseHugePages(this->ClusterId.Get());
      this->ArraysHoldLastRun = false;
      this->LabelSince = 0;
    }
    else
    {
      this->LabelSince = this->Label->GetMTime();
    }
    this->Intensity->Modified();
    this->Label->Modified();
    this->ClusterId->Modified();
    return toon::PointFields{ this->Intensity->GetPointer(0), this->Label->GetPointer(0),
      this->ClusterId->GetPointer(0) };
  }
};

/// The search parameters of the filter.
struct SearchSettings
{
  int Mode;
  double SampleFraction;
  vtkTypeUInt64 Seed;
  bool FrameCoherence;
  int NormalSmoothing;
  bool SampleByPosition;
};

/**
 * Distributed Randomized search (toon::PieceSampling), collective: every rank makes the
 * same calls, with points or not. With global point ids on every piece that has points,
 * each piece samples its points of the whole mesh's sample (the global ids are the keys),
 * so the pieces together sample what one rank would; without, each piece samples its own.
 * Either way a cluster reached in one piece is grown in every piece it crosses into: each
 * round the pieces all-gather the shared points (by position) they newly clustered.
 */
class RandomizedAcrossPieces
{
public:
  RandomizedAcrossPieces(MeshState* cache, const vtkToonPieces& pieces, vtkDataArray* globalIds,
    const SearchSettings& settings)
    : Cache(cache)
    , Pieces(pieces)
  {
    const bool withIds = globalIds && globalIds->GetNumberOfComponents() == 1;
    if (settings.SampleByPosition || pieces.Any(cache && !withIds))
    {
      // Asked for, or some piece cannot name its points: all sample by position.
      if (cache)
      {
        this->Sampling.Samples = cache->PositionSamples(settings.SampleFraction, settings.Seed);
      }
      return;
    }
    if (cache)
    {
      this->UpdateLargestKey(globalIds);
    }
    long long largest = cache ? cache->LargestKey : -1;
    for (const std::vector<long long>& other : pieces.Gather(std::vector<long long>{ largest }))
    {
      largest = std::max(largest, other.front());
    }
    if (cache)
    {
      this->UpdateSamples(globalIds, largest + 1, settings);
      this->Sampling.Samples = &cache->PieceSamples;
    }
  }

  /// The sampling of one light's search (the next one's: what was sent is forgotten).
  const toon::PieceSampling* ForLight()
  {
    if (MeshState* cache = this->Cache)
    {
      // A new epoch forgets what was sent (the stamps are cleared only when it wraps).
      const auto groups = static_cast<std::size_t>(cache->Graph.NumberOfWeldedVertices());
      if (cache->SeamSent.size() != groups || ++cache->SeamEpoch == 0)
      {
        cache->SeamSent.assign(groups, 0);
        cache->SeamEpoch = 1;
      }
    }
    this->Sampling.Exchange =
      [this](const std::vector<toon::VertexId>& clustered, std::vector<toon::VertexId>& seeds)
    { return this->Exchange(clustered, seeds); };
    return &this->Sampling;
  }

  /// A rank without points: its part in the exchanges of one light's search.
  void Drain()
  {
    this->ForLight();
    std::vector<toon::VertexId> seeds;
    while (this->Exchange({}, seeds))
    {
    }
  }

private:
  void UpdateLargestKey(vtkDataArray* ids)
  {
    MeshState& cache = *this->Cache;
    if (cache.SampledIds != ids || cache.SampledIdsTime != ids->GetMTime())
    {
      cache.LargestKey = -1;
      for (vtkIdType p = 0; p < ids->GetNumberOfTuples(); ++p)
      {
        cache.LargestKey = std::max(cache.LargestKey, static_cast<std::int64_t>(ids->GetTuple1(p)));
      }
      cache.SampledKeySpace = -1; // the samples follow
    }
  }

  void UpdateSamples(vtkDataArray* ids, std::int64_t keySpace, const SearchSettings& settings)
  {
    MeshState& cache = *this->Cache;
    if (cache.SampledIds == ids && cache.SampledIdsTime == ids->GetMTime() &&
      cache.SampledKeySpace == keySpace && cache.SampledFraction == settings.SampleFraction &&
      cache.SampledSeed == settings.Seed)
    {
      return;
    }
    const vtkIdType n = ids->GetNumberOfTuples();
    std::vector<std::int64_t> keys(static_cast<std::size_t>(n));
    for (vtkIdType p = 0; p < n; ++p)
    {
      keys[p] = static_cast<std::int64_t>(ids->GetTuple1(p));
    }
    cache.PieceSamples = toon::HighlightClusterSearch::PieceSamples(keys.data(),
      static_cast<toon::VertexId>(n), keySpace, settings.SampleFraction, settings.Seed);
    cache.SampledIds = ids;
    cache.SampledIdsTime = ids->GetMTime();
    cache.SampledKeySpace = keySpace;
    cache.SampledFraction = settings.SampleFraction;
    cache.SampledSeed = settings.Seed;
  }

  /// One round: the shared weld groups this piece newly clustered go to every piece; the
  /// groups the others sent that this piece holds come back as seeds.
  bool Exchange(const std::vector<toon::VertexId>& clustered, std::vector<toon::VertexId>& seeds)
  {
    std::vector<toon::PointKey> send;
    MeshState* cache = this->Cache;
    if (cache)
    {
      for (const toon::VertexId p : clustered)
      {
        const toon::VertexId group = cache->Graph.WeldGroup(p);
        if (cache->IsShared[group] && cache->SeamSent[group] != cache->SeamEpoch)
        {
          cache->SeamSent[group] = cache->SeamEpoch;
          send.push_back(toon::PointKey::Of(cache->PointValues().Get(p).data()));
        }
      }
    }
    const std::vector<std::vector<toon::PointKey>> all = this->Pieces.Gather(send);
    bool any = false;
    for (std::size_t r = 0; r < all.size(); ++r)
    {
      any = any || !all[r].empty();
      if (!cache || static_cast<int>(r) == this->Pieces.Rank() || all[r].empty())
      {
        continue;
      }
      this->IndexSharedGroups();
      for (const toon::PointKey& key : all[r])
      {
        const auto at = std::lower_bound(
          this->Shared.begin(), this->Shared.end(), std::make_pair(key, toon::VertexId(0)));
        if (at != this->Shared.end() && at->first == key &&
          cache->SeamSent[at->second] != cache->SeamEpoch)
        {
          cache->SeamSent[at->second] = cache->SeamEpoch; // the others know it
          seeds.push_back(cache->Graph.WeldGroupFirst(at->second));
        }
      }
    }
    return any;
  }

  /// The shared groups by position (once per execution, when a piece sends some).
  void IndexSharedGroups()
  {
    if (!this->Shared.empty() || this->Cache->SharedGroups.empty())
    {
      return;
    }
    const std::vector<toon::PointKey> keys = this->Cache->SharedKeys();
    this->Shared.reserve(keys.size());
    for (std::size_t k = 0; k < keys.size(); ++k)
    {
      this->Shared.emplace_back(keys[k], this->Cache->SharedGroups[k]);
    }
    std::sort(this->Shared.begin(), this->Shared.end());
  }

  MeshState* Cache;
  const vtkToonPieces& Pieces;
  toon::PieceSampling Sampling;
  std::vector<std::pair<toon::PointKey, toon::VertexId>> Shared;
};

/// One light's search in the filter's mode: its clusters in `found`, its labels in `target`.
/// The exact search bounds patches under a similarity only; other matrices run Exhaustive.
/// Returns false when the mode wrote every point (the next sparse run must reset them).
bool SearchLight(MeshState& cache, std::size_t light, const SearchSettings& settings,
  const toon::VertexShading& shading, const toon::Material& material, const toon::ViewSetup& view,
  const double* model, const double thresholds[2], const toon::PointFields& target,
  std::vector<toon::HighlightCluster>& found, vtkIdType& shaded, RandomizedAcrossPieces* randomized)
{
  toon::HighlightClusterSearch& search = cache.Searches[light];
  toon::ClusterSearchParameters parameters;
  parameters.BrightThreshold = thresholds[0];
  parameters.SpecularThreshold = thresholds[1];
  // Light 0 writes into the output, which holds its last run unless something else wrote
  // it; the others into the scratch, which a sparse run leaves unshaded.
  const bool holdsLastRun = light == 0 ? cache.ArraysHoldLastRun : cache.ScratchClean;
  const auto n = static_cast<vtkIdType>(cache.PointCount());
  bool wroteEveryPoint = false;
  if (settings.Mode == vtkHighlightClusterFilter::Exact &&
    (!model || toon::NormalConePatches::IsSimilarity(model)))
  {
    if (!cache.PatchesBuilt)
    {
      // Small patches on coarse meshes (their normals turn fast between neighbours, so
      // large patches bound poorly), up to 64 points on fine ones.
      const auto patchSize = static_cast<std::int32_t>(std::clamp<vtkIdType>(n / 2048, 8, 64));
      // The cones bound the normals the search classifies with (NormalSmoothing's or the
      // true ones): those the shading reads.
      cache.Patches.Build(cache.Graph, shading.Points(), shading.Normals(), patchSize);
      cache.PatchesBuilt = true;
    }
    parameters.Mode = toon::SearchMode::Exact;
    search.SearchExact(cache.Graph, cache.Patches, shading, material, view, model, parameters,
      target, holdsLastRun, found);
  }
  else if (settings.Mode != vtkHighlightClusterFilter::Randomized)
  {
    std::unique_ptr<toon::FastShadingPass> fast;
    if (toon::FastShadingPass::Applies(material, model != nullptr))
    {
      fast = std::make_unique<toon::FastShadingPass>(cache.FloatPoints(shading.Normals()), shading,
        material, view, thresholds[0], thresholds[1]);
    }
    vtkSMPTools::For(0, n, vtkToonGrainOf(n, ParallelPointsFrom),
      ShadeFunctor{ shading, fast.get(), thresholds[0], thresholds[1], target });
    search.GroupExhaustive(cache.Graph, shading, target, found);
    wroteEveryPoint = true;
  }
  else
  {
    parameters.Mode = toon::SearchMode::Randomized;
    parameters.SampleFraction = settings.SampleFraction;
    parameters.Seed = settings.Seed;
    parameters.FrameCoherence = settings.FrameCoherence;
    toon::PieceSampling byPosition;
    const toon::PieceSampling* sampling = randomized ? randomized->ForLight() : nullptr;
    if (!sampling && settings.SampleByPosition)
    {
      byPosition.Samples = cache.PositionSamples(settings.SampleFraction, settings.Seed);
      sampling = &byPosition;
    }
    search.SearchRandomized(
      cache.Graph, shading, parameters, target, holdsLastRun, found, sampling);
  }
  shaded += search.ShadedCount();
  return !wroteEveryPoint;
}

}

struct vtkHighlightClusterFilter::Internals
{
  /// One state per mesh: the blocks of composite input keep theirs from frame to frame.
  vtkToonMeshCache<MeshState> Meshes;
  /// The material without an actor: VTK's default vtkProperty.
  vtkNew<vtkProperty> DefaultProperty;
  // What Eq. (1) read from the view and the material at the last GetMTime(), and when that
  // last changed.
  std::vector<double> ViewSignature;
  vtkTimeStamp ViewTime;
  /// Distributed: the tracks of the whole mesh's clusters (every rank keeps the same), one
  /// tracker per leaf (by flat index; 0 for a mesh that is not composite).
  std::map<unsigned int, toon::ClusterTracker> PieceTrackers;
};

vtkHighlightClusterFilter::vtkHighlightClusterFilter()
  : Internal(new Internals)
{
  this->vtkHighlightClusterFilter::SetController(vtkMultiProcessController::GetGlobalController());
}

vtkHighlightClusterFilter::~vtkHighlightClusterFilter()
{
  vtkHighlightClusterFilter::SetCamera(nullptr);
  vtkHighlightClusterFilter::SetController(nullptr);
}

void vtkHighlightClusterFilter::SetRenderer(vtkRenderer* renderer)
{
  if (this->Renderer != renderer)
  {
    this->Renderer = renderer;
    this->Modified();
  }
}

vtkRenderer* vtkHighlightClusterFilter::GetRenderer()
{
  return this->Renderer;
}

vtkCamera* vtkHighlightClusterFilter::GetViewCamera()
{
  return this->Renderer ? this->Renderer->GetActiveCamera() : this->Camera;
}

void vtkHighlightClusterFilter::SetProp3D(vtkProp3D* prop)
{
  if (this->Prop3D != prop)
  {
    this->Prop3D = prop;
    this->Modified();
  }
}

vtkProp3D* vtkHighlightClusterFilter::GetProp3D()
{
  return this->Prop3D;
}

void vtkHighlightClusterFilter::ResetTracking()
{
  this->Internal->Meshes.ForEach([](MeshState& mesh) { mesh.Tracker.Reset(); });
  this->Internal->PieceTrackers.clear();
}

void vtkHighlightClusterFilter::ResetCoherence()
{
  this->Internal->Meshes.ForEach(
    [](MeshState& mesh)
    {
      for (toon::HighlightClusterSearch& search : mesh.Searches)
      {
        search.ResetCoherence();
      }
    });
}

namespace
{
/// One light in world coordinates; false when a directional light has no direction.
bool ToSceneLight(vtkLight* light, vtkCamera* camera, vtkHighlightClusterFilter::SceneLight& out)
{
  double position[3];
  double focus[3];
  if (!light || light->LightTypeIsHeadlight())
  {
    camera->GetPosition(position);
    camera->GetFocalPoint(focus);
  }
  else if (light->LightTypeIsCameraLight())
  {
    // Camera lights are given in the camera's frame.
    vtkMatrix4x4* toWorld = camera->GetCameraLightTransformMatrix();
    double p[4] = { 0, 0, 0, 1 };
    double f[4] = { 0, 0, 0, 1 };
    light->GetPosition(p);
    light->GetFocalPoint(f);
    toWorld->MultiplyPoint(p, p);
    toWorld->MultiplyPoint(f, f);
    for (int k = 0; k < 3; ++k)
    {
      position[k] = p[k] / p[3];
      focus[k] = f[k] / f[3];
    }
  }
  else
  {
    light->GetTransformedPosition(position);
    light->GetTransformedFocalPoint(focus);
  }
  out.Positional = light && !light->LightTypeIsHeadlight() && light->GetPositional() != 0;
  out.Intensity = light ? light->GetIntensity() : 1.0;
  if (light)
  {
    light->GetDiffuseColor(out.Color);
  }
  if (out.Positional)
  {
    std::copy(position, position + 3, out.Vector);
    return true;
  }
  vtkMath::Subtract(position, focus, out.Vector);
  return toon::Normalize3(out.Vector);
}
}

bool vtkHighlightClusterFilter::GetSceneLights(
  vtkRenderer* renderer, vtkCamera* camera, std::vector<SceneLight>& lights, std::string& error)
{
  lights.clear();
  error.clear();
  std::vector<vtkLight*> on;
  if (vtkLightCollection* collection = renderer ? renderer->GetLights() : nullptr)
  {
    vtkCollectionSimpleIterator it;
    collection->InitTraversal(it);
    while (vtkLight* light = collection->GetNextLight(it))
    {
      if (light->GetSwitch())
      {
        on.push_back(light);
      }
    }
  }
  if (on.empty() && (!renderer || renderer->GetAutomaticLightCreation()))
  {
    on.push_back(nullptr); // the headlight VTK's renderer creates when no light is on
  }
  if (on.size() > static_cast<std::size_t>(MaximumLights))
  {
    error = "the renderer has " + std::to_string(on.size()) +
      " lights switched on; the toon shading uses at most " + std::to_string(MaximumLights) +
      " (the first " + std::to_string(MaximumLights) + ")";
    on.resize(MaximumLights);
  }
  for (vtkLight* light : on)
  {
    SceneLight scene;
    if (!ToSceneLight(light, camera, scene))
    {
      error = "a directional light's position and focal point coincide";
      lights.clear();
      return false;
    }
    if (!(scene.Intensity >= 0.0) || !std::isfinite(scene.Intensity))
    {
      error =
        "a light's intensity must be a finite value >= 0, got " + std::to_string(scene.Intensity);
      lights.clear();
      return false;
    }
    lights.push_back(scene);
  }
  return error.empty();
}

vtkProperty* vtkHighlightClusterFilter::GetMaterial()
{
  auto* actor = vtkActor::SafeDownCast(this->Prop3D);
  return actor ? actor->GetProperty() : this->Internal->DefaultProperty.Get();
}

vtkMTimeType vtkHighlightClusterFilter::GetMTime()
{
  Internals& internal = *this->Internal;
  if (this->HoldView || !this->FindHighlights)
  {
    return std::max(this->Superclass::GetMTime(), internal.ViewTime.GetMTime());
  }
  std::vector<double> view = this->ViewSignatureNow();
  if (view != internal.ViewSignature)
  {
    internal.ViewSignature = std::move(view);
    internal.ViewTime.Modified();
  }
  return std::max(this->Superclass::GetMTime(), internal.ViewTime.GetMTime());
}

std::vector<double> vtkHighlightClusterFilter::ViewSignatureNow()
{
  // Only what Eq. (1) reads counts: the camera's position, focal point, view up (for camera
  // lights) and projection, the lights in world coordinates, the actor's matrix and the four
  // coefficients; not, say, the camera's clipping range or the actor's colour, which a
  // renderer or an application changes on every frame.
  std::vector<double> view;
  view.reserve(64);
  if (vtkCamera* camera = this->GetViewCamera())
  {
    const double* vectors[] = { camera->GetPosition(), camera->GetFocalPoint(),
      camera->GetViewUp() };
    for (const double* v : vectors)
    {
      view.insert(view.end(), v, v + 3);
    }
    view.push_back(camera->GetParallelProjection());
    std::vector<SceneLight> lights;
    std::string error;
    const bool usable = GetSceneLights(this->Renderer, camera, lights, error);
    view.push_back(usable ? 1.0 : 0.0);
    for (const SceneLight& light : lights)
    {
      view.insert(view.end(), light.Vector, light.Vector + 3);
      view.push_back(light.Positional ? 1.0 : 0.0);
      view.push_back(light.Intensity);
    }
  }
  if (this->Prop3D)
  {
    const double* matrix = this->Prop3D->GetMatrix()->GetData();
    view.insert(view.end(), matrix, matrix + 16);
  }
  vtkProperty* material = this->GetMaterial();
  view.insert(view.end(),
    { material->GetAmbient(), material->GetDiffuse(), material->GetSpecular(),
      material->GetSpecularPower(), material->GetLighting() ? 1.0 : 0.0 });
  return view;
}

bool vtkHighlightClusterFilter::CheckParameters(vtkProperty* material)
{
  const std::pair<const char*, double> coefficients[] = { { "Ambient", material->GetAmbient() },
    { "Diffuse", material->GetDiffuse() }, { "Specular", material->GetSpecular() },
    { "SpecularPower", material->GetSpecularPower() } };
  for (const auto& coefficient : coefficients)
  {
    if (!(coefficient.second >= 0.0) || !std::isfinite(coefficient.second))
    {
      vtkErrorMacro("the actor's property: "
        << coefficient.first << " must be a finite value >= 0, got " << coefficient.second);
      return false;
    }
  }
  if (!std::isfinite(this->BrightThreshold) || !std::isfinite(this->SpecularThreshold) ||
    !(this->BrightThreshold < this->SpecularThreshold))
  {
    vtkErrorMacro("BrightThreshold ("
      << this->BrightThreshold << ") must be below SpecularThreshold (" << this->SpecularThreshold
      << ")");
    return false;
  }
  if (this->SearchMode == Randomized &&
    !(this->SampleFraction > 0.0 && this->SampleFraction <= 1.0))
  {
    vtkErrorMacro("SampleFraction must be in (0, 1], got " << this->SampleFraction);
    return false;
  }
  if (this->NormalSmoothing < 0 || this->NormalSmoothing > 32)
  {
    vtkErrorMacro("NormalSmoothing must be 0..32 rings, got " << this->NormalSmoothing);
    return false;
  }
  if (!this->GetViewCamera())
  {
    vtkErrorMacro("no view: call SetRenderer() or SetCamera() before updating");
    return false;
  }
  return true;
}

namespace
{
/// The eye of Eq. (1) for `camera`, in world coordinates; false when its position and focal
/// point coincide.
bool EyeOf(vtkCamera* camera, toon::ViewSetup& view)
{
  double toCamera[3];
  vtkMath::Subtract(camera->GetPosition(), camera->GetFocalPoint(), toCamera);
  view.ViewParallel = camera->GetParallelProjection() != 0;
  const double* eye = view.ViewParallel ? toCamera : camera->GetPosition();
  std::copy(eye, eye + 3, view.EyeVector);
  return toon::Normalize3(toCamera) && (!view.ViewParallel || toon::Normalize3(view.EyeVector));
}

/// Eq. (1)'s coefficients from `property`; Ia is 1, as in VTK's shaders.
toon::Material MaterialOf(vtkProperty* property)
{
  toon::Material material;
  material.Ambient = property->GetAmbient();
  material.Diffuse = property->GetDiffuse();
  material.Specular = property->GetSpecular();
  material.SpecularPower = property->GetSpecularPower();
  material.AmbientIntensity = 1.0;
  return material;
}

/// The thresholds are for a scene whose brightest light has intensity 1 and scale with it,
/// so ParaView's light kit (key light 0.75) and a headlight give the same highlights.
double ThresholdScale(const std::vector<vtkHighlightClusterFilter::SceneLight>& lights)
{
  double brightest = 0.0;
  for (const auto& light : lights)
  {
    brightest = std::max(brightest, light.Intensity);
  }
  return brightest > 0.0 ? brightest : 1.0;
}

/// The actor's matrix and its normal matrix, when it is not the identity.
struct ModelTransform
{
  /// False when the matrix is singular.
  bool From(vtkProp3D* prop)
  {
    this->Transformed = prop && !prop->GetMatrix()->IsIdentity();
    if (!this->Transformed)
    {
      return true;
    }
    vtkMatrix4x4::DeepCopy(this->Model, prop->GetMatrix());
    return toon::NormalMatrix(this->Model, this->NormalModel);
  }
  const double* ModelOrNull() const { return this->Transformed ? this->Model : nullptr; }
  const double* NormalOrNull() const { return this->Transformed ? this->NormalModel : nullptr; }

  bool Transformed = false;
  double Model[16];
  double NormalModel[9];
};

/// Every light's clusters, in light order, and their member lists (HighlightMemberIds).
struct FoundClusters
{
  std::vector<toon::HighlightCluster> Clusters;
  std::vector<int> Lights; ///< the light of each cluster
  std::vector<std::int64_t> Members;
  std::vector<std::int64_t> Offsets;
  std::vector<toon::TrackState> Tracks; ///< one per cluster when tracked
  bool Tracked = false;
  std::vector<double> PixelSizes;              ///< one per cluster when the view's size is known
  std::vector<std::array<double, 3>> ToViewer; ///< one per cluster
};

/**
 * What the projectors need of the view at each cluster's centre, in the input's units (the
 * actor's matrix undone): the unit vector toward the eye (the reversed direction of
 * projection for a parallel camera), and the world size of one screen pixel,
 * 2 tan(view angle / 2) depth / height in perspective, 2 parallel scale / height in
 * parallel projection. No pixel sizes without a renderer that has a size (a camera alone
 * has none).
 */
void ViewAtClusters(
  vtkRenderer* renderer, vtkCamera* camera, const ModelTransform& transform, FoundClusters& found)
{
  const int* size = renderer && renderer->GetRenderWindow() ? renderer->GetSize() : nullptr;
  const double height = size && size[1] > 0 ? size[1] : 0.0;
  const double* model = transform.ModelOrNull();
  const double* inverse = transform.NormalOrNull(); // its transpose takes world directions back
  double scale = 1.0;
  if (model)
  {
    const double linear[9] = { model[0], model[1], model[2], model[4], model[5], model[6], model[8],
      model[9], model[10] };
    scale = std::cbrt(std::abs(vtkMatrix3x3::Determinant(linear)));
  }
  const double* eye = camera->GetPosition();
  const double* direction = camera->GetDirectionOfProjection();
  const bool parallel = camera->GetParallelProjection() != 0;
  const double slope = 2.0 * std::tan(vtkMath::RadiansFromDegrees(camera->GetViewAngle()) / 2.0);
  for (const toon::HighlightCluster& cluster : found.Clusters)
  {
    double world[3] = { cluster.Center[0], cluster.Center[1], cluster.Center[2] };
    if (model)
    {
      for (std::size_t i = 0; i < 3; ++i)
      {
        world[i] = model[4 * i] * cluster.Center[0] + model[4 * i + 1] * cluster.Center[1] +
          model[4 * i + 2] * cluster.Center[2] + model[4 * i + 3];
      }
    }
    double toEye[3];
    vtkMath::Subtract(eye, world, toEye);
    if (parallel)
    {
      toEye[0] = -direction[0];
      toEye[1] = -direction[1];
      toEye[2] = -direction[2];
    }
    std::array<double, 3> viewer{ toEye[0], toEye[1], toEye[2] };
    if (inverse)
    {
      for (int i = 0; i < 3; ++i)
      {
        viewer[i] = inverse[i] * toEye[0] + inverse[3 + i] * toEye[1] + inverse[6 + i] * toEye[2];
      }
    }
    if (!toon::Normalize3(viewer))
    {
      viewer = { 0.0, 0.0, 0.0 };
    }
    found.ToViewer.push_back(viewer);
    if (height > 0.0)
    {
      const double extent = parallel ? 2.0 * camera->GetParallelScale()
                                     : slope * std::abs(vtkMath::Dot(toEye, direction));
      found.PixelSizes.push_back(scale > 0.0 ? extent / height / scale : 0.0);
    }
  }
}

/// The track of each cluster in `found` (Filters/Core/ClusterTracking.h), when `track`.
void AssignTracks(MeshState& cache, FoundClusters& found, bool track)
{
  if (!track)
  {
    return;
  }
  toon::TrackingInput input;
  input.Members = &found.Members;
  input.Offsets = &found.Offsets;
  for (const toon::HighlightCluster& cluster : found.Clusters)
  {
    input.Centers.push_back({ cluster.Center[0], cluster.Center[1], cluster.Center[2] });
  }
  input.Reach = toon::ClusterReach(
    cache.PointValues(), found.Members, found.Offsets, input.Centers, 2.0 * cache.MeanEdgeLength());
  input.Lights = found.Lights;
  found.Tracks = cache.Tracker.Update(input);
  found.Tracked = true;
}

/**
 * One search per light (each light's highlights are its own clusters): light 0 writes
 * straight into `fields`, the others one after the other into one scratch set, merged into
 * `fields` after each; no light leaves every point dark. Sparse runs (Exact, Randomized)
 * touch only the points they shade and the points the last execution wrote, whatever the
 * number of lights. Returns false when a search wrote every point (after an Exhaustive run
 * a sparse one must reset them).
 */
bool SearchLights(MeshState& cache,
  const std::vector<vtkHighlightClusterFilter::SceneLight>& lights, const SearchSettings& settings,
  const toon::Material& material, toon::ViewSetup view, const ModelTransform& transform,
  const double thresholds[2], const toon::PointFields& fields, FoundClusters& result,
  vtkIdType& shaded, RandomizedAcrossPieces* randomized)
{
  const auto n = static_cast<vtkIdType>(cache.PointCount());
  if (lights.empty())
  {
    // No light on and none created: every point is dark.
    std::fill_n(fields.Intensity, n, 0.0F);
    std::fill_n(fields.Label, n, static_cast<std::uint8_t>(toon::ToonLabel::Dark));
    std::fill_n(fields.ClusterId, n, -1);
  }
  const toon::Coordinates normals = cache.ClassifyingNormals(settings.NormalSmoothing);
  // The output holds the last execution's merge of every light: light 0's search resets
  // its own points, the other lights' merged points are reset here.
  std::swap(cache.ExtraReset, cache.ExtraWritten);
  cache.ExtraWritten.clear();
  if (cache.ArraysHoldLastRun)
  {
    toon::ClearPoints(fields, cache.ExtraReset);
  }
  else
  {
    cache.ExtraReset.clear();
  }
  cache.Searches.resize(lights.size());
  for (std::size_t l = 1; l < cache.Searches.size(); ++l)
  {
    cache.Searches[l].ShareScratch(cache.Searches[0]); // they run one after the other
  }
  bool sparse = true;
  for (std::size_t l = 0; l < lights.size(); ++l)
  {
    const toon::PointFields target = l == 0 ? fields : cache.Scratch(n);
    std::copy(lights[l].Vector, lights[l].Vector + 3, view.LightVector);
    view.LightPositional = lights[l].Positional;
    toon::Material lit = material;
    lit.LightIntensity = lights[l].Intensity;
    const toon::VertexShading shading(
      cache.PointValues(), normals, lit, view, transform.ModelOrNull(), transform.NormalOrNull());
    std::vector<toon::HighlightCluster> found;
    const bool sparseLight = SearchLight(cache, l, settings, shading, lit, view,
      transform.ModelOrNull(), thresholds, target, found, shaded, randomized);
    sparse = sparseLight && sparse;
    const auto clusterOffset = static_cast<std::int32_t>(result.Clusters.size());
    if (l > 0 && sparseLight)
    {
      // Only the points this light shaded can add to the output; the scratch is clean after.
      const std::vector<toon::VertexId>& written = cache.Searches[l].ShadedPoints();
      toon::MergeLightAt(target, fields, clusterOffset, written);
      cache.ScratchClean = true;
      cache.ExtraWritten.insert(cache.ExtraWritten.end(), written.begin(), written.end());
    }
    else if (l > 0)
    {
      toon::MergeLight(target, fields, clusterOffset, n);
      cache.ScratchClean = false;
    }
    toon::AppendMembers(cache.Searches[l], static_cast<std::int32_t>(found.size()),
      fields.ClusterId, clusterOffset, result.Members, result.Offsets);
    result.Clusters.insert(result.Clusters.end(), found.begin(), found.end());
    result.Lights.insert(result.Lights.end(), found.size(), static_cast<int>(l));
  }
  return sparse;
}

/// The cluster table as field data: one tuple per cluster, the member lists and the
/// threshold the labels were made with.
void AddClusterTable(vtkFieldData* fieldData, const FoundClusters& found, double threshold)
{
  const std::vector<toon::HighlightCluster>& clusters = found.Clusters;
  const auto k = static_cast<vtkIdType>(clusters.size());
  // Room for the table's arrays at once (at most 13): vtkFieldData grows its list by one
  // array a time otherwise, reallocating it and its range caches on each AddArray.
  fieldData->AllocateArrays(fieldData->GetNumberOfArrays() + 13);
  auto add = [&](vtkDataArray* array, const char* name, int components)
  {
    array->SetName(name);
    array->SetNumberOfComponents(components);
    array->SetNumberOfTuples(k);
    fieldData->AddArray(array);
  };
  vtkNew<vtkIntArray> vertexCount;
  add(vertexCount, "HighlightVertexCount", 1);
  vtkNew<vtkDoubleArray> center;
  add(center, "HighlightCenter", 3);
  vtkNew<vtkDoubleArray> meanNormal;
  add(meanNormal, "HighlightMeanNormal", 3);
  vtkNew<vtkDoubleArray> peakIntensity;
  add(peakIntensity, "HighlightPeakIntensity", 1);
  vtkNew<vtkIdTypeArray> peakPoint;
  add(peakPoint, "HighlightPeakPointId", 1);
  vtkNew<vtkIntArray> lightIndex;
  add(lightIndex, "HighlightLightIndex", 1);
  for (vtkIdType c = 0; c < k; ++c)
  {
    const toon::HighlightCluster& cluster = clusters[c];
    vertexCount->SetValue(c, cluster.VertexCount);
    center->SetTypedTuple(c, cluster.Center);
    meanNormal->SetTypedTuple(c, cluster.MeanNormal);
    peakIntensity->SetValue(c, cluster.PeakIntensity);
    peakPoint->SetValue(c, cluster.PeakVertex);
    lightIndex->SetValue(c, found.Lights[c]);
  }
  vtkNew<vtkIdTypeArray> memberOffsets;
  memberOffsets->SetName("HighlightMemberOffset");
  for (const std::int64_t offset : found.Offsets)
  {
    memberOffsets->InsertNextValue(static_cast<vtkIdType>(offset));
  }
  fieldData->AddArray(memberOffsets);
  vtkNew<vtkIdTypeArray> memberIds;
  memberIds->SetName("HighlightMemberIds");
  memberIds->SetNumberOfTuples(static_cast<vtkIdType>(found.Members.size()));
  std::copy(found.Members.begin(), found.Members.end(), memberIds->GetPointer(0));
  fieldData->AddArray(memberIds);
  if (found.Tracked)
  {
    vtkNew<vtkIntArray> trackId;
    add(trackId, "HighlightTrackId", 1);
    vtkNew<vtkIntArray> trackAge;
    add(trackAge, "HighlightTrackAge", 1);
    for (vtkIdType c = 0; c < k; ++c)
    {
      trackId->SetValue(c, found.Tracks[c].Id);
      trackAge->SetValue(c, found.Tracks[c].Age);
    }
  }
  if (found.PixelSizes.size() == clusters.size())
  {
    vtkNew<vtkDoubleArray> pixelSize;
    add(pixelSize, "HighlightPixelSize", 1);
    std::copy(found.PixelSizes.begin(), found.PixelSizes.end(), pixelSize->GetPointer(0));
  }
  if (found.ToViewer.size() == clusters.size())
  {
    vtkNew<vtkDoubleArray> viewDirection;
    add(viewDirection, "HighlightViewDirection", 3);
    for (vtkIdType c = 0; c < k; ++c)
    {
      viewDirection->SetTypedTuple(c, found.ToViewer[static_cast<std::size_t>(c)].data());
    }
  }
  vtkNew<vtkDoubleArray> thresholdArray;
  thresholdArray->SetName("ToonSpecularThreshold");
  thresholdArray->InsertNextValue(threshold);
  fieldData->AddArray(thresholdArray);
}
}

namespace
{
/**
 * Distributed: the normals of the points the pieces share, summed over every piece
 * (collective). Only when some piece made new normals; a piece without a mesh (`cache`
 * null) or with the input's normals sends nothing.
 */
void SumNormalsAcrossPieces(MeshState* cache, const vtkToonPieces& pieces)
{
  const bool computed = cache && cache->ComputedNormals;
  if (!pieces.Distributed() || !pieces.Any(computed && cache->NormalsFresh))
  {
    return;
  }
  const std::vector<std::vector<toon::PointKey>> keys =
    pieces.Gather(computed ? cache->SharedKeys() : std::vector<toon::PointKey>());
  const std::vector<std::vector<double>> sums =
    pieces.Gather(computed ? cache->SharedSums : std::vector<double>());
  if (computed)
  {
    cache->SetSharedNormals(toon::SumSharedNormals(keys, sums, pieces.Rank()));
  }
}

/**
 * Distributed NormalSmoothing (collective): MeshGraph::SmoothNormals' rounds over the whole
 * mesh. A weld group no other piece holds takes its sum here, as on one rank; a shared one
 * the sum over its neighbourhood in every piece: each round every piece sends, per shared
 * group, the previous round's normal of each point it links to the group (the group's own
 * points too; not the points only ghost cells use), named by position, and every rank sums
 * each position once, in position order. Exact (to rounding) for meshes whose distinct
 * points have distinct positions; `cache` is null for a piece without points.
 */
void SmoothNormalsAcrossPieces(MeshState* cache, const vtkToonPieces& pieces, int rings)
{
  struct Link
  {
    toon::PointKey Group;
    toon::PointKey Point;
    double Normal[3];
  };
  std::vector<toon::PointKey> keys;
  std::vector<double> previous;
  if (cache)
  {
    keys = cache->SharedKeys();
    cache->SmoothedNormals = cache->Normals;
  }
  const toon::MeshGraph* graph = cache ? &cache->Graph : nullptr;
  const auto point = [&](toon::VertexId p)
  { return toon::PointKey::Of(cache->PointValues().Get(p).data()); };
  for (int ring = 0; ring < rings; ++ring)
  {
    std::vector<Link> mine;
    if (cache)
    {
      previous = cache->SmoothedNormals;
      const auto link = [&](std::size_t k, toon::VertexId q)
      {
        if (cache->GhostOnly.empty() || !cache->GhostOnly[q])
        {
          const double* n = previous.data() + 3 * std::size_t(q);
          mine.push_back({ keys[k], point(q), { n[0], n[1], n[2] } });
        }
      };
      for (std::size_t k = 0; k < keys.size(); ++k)
      {
        const toon::VertexId first = graph->WeldGroupFirst(cache->SharedGroups[k]);
        for (const toon::VertexId* p = graph->WeldMembersBegin(first);
             p != graph->WeldMembersEnd(first); ++p)
        {
          link(k, *p);
          std::for_each(graph->NeighborsBegin(*p), graph->NeighborsEnd(*p),
            [&](toon::VertexId q) { link(k, q); });
        }
      }
    }
    const std::vector<std::vector<Link>> all = pieces.Gather(mine);
    if (!cache)
    {
      continue;
    }
    std::vector<Link> links;
    for (const std::vector<Link>& piece : all)
    {
      links.insert(links.end(), piece.begin(), piece.end());
    }
    const auto byPlace = [](const Link& a, const Link& b)
    { return a.Group < b.Group || (a.Group == b.Group && a.Point < b.Point); };
    std::stable_sort(links.begin(), links.end(), byPlace);
    double* out = cache->SmoothedNormals.data();
    const auto ghostOnly = [&](toon::VertexId g)
    { return !cache->GhostOnly.empty() && cache->GhostOnly[graph->WeldGroupFirst(g)]; };
    for (toon::VertexId g = 0; g < graph->NumberOfWeldedVertices(); ++g)
    {
      // Points only ghost cells use stay without a normal (dark: their owner labels them).
      double normal[3];
      if (!cache->IsShared[g] && !ghostOnly(g) &&
        graph->SmoothedGroupNormal(previous.data(), g, normal))
      {
        graph->SetGroupNormal(g, normal, out);
      }
    }
    for (std::size_t k = 0; k < keys.size(); ++k)
    {
      Link probe{ keys[k], {}, {} };
      auto at = std::lower_bound(links.begin(), links.end(), probe,
        [](const Link& a, const Link& b) { return a.Group < b.Group; });
      double sum[3] = { 0.0, 0.0, 0.0 };
      for (; at != links.end() && at->Group == keys[k]; ++at)
      {
        if (at + 1 != links.end() && at[1].Group == at->Group && at[1].Point == at->Point)
        {
          continue; // the same point from another piece: once
        }
        for (int c = 0; c < 3; ++c)
        {
          sum[c] += std::isfinite(at->Normal[c]) ? at->Normal[c] : 0.0;
        }
      }
      double normal[3];
      toon::MeshGraph::UnitNormal(sum, normal);
      if (normal[0] != 0.0 || normal[1] != 0.0 || normal[2] != 0.0)
      {
        graph->SetGroupNormal(cache->SharedGroups[k], normal, out);
      }
    }
  }
}

/**
 * Distributed: `found` (this piece's clusters) made the whole mesh's (collective, see
 * toon::MergePieces): the table of every global cluster, this piece's points of each, and
 * the global ids in `fields`. `cache` is null for a piece without points.
 */
void MergeAcrossPieces(const MeshState* cache, const vtkToonPieces& pieces, vtkDataArray* globalIds,
  toon::Coordinates normals, const toon::PointFields& fields, FoundClusters& found)
{
  const int rank = pieces.Rank();

  const std::size_t local = found.Clusters.size();
  const auto end = [&](std::size_t c) {
    return c + 1 < local ? found.Offsets[c + 1] : static_cast<std::int64_t>(found.Members.size());
  };
  toon::PieceClusters mine;
  for (std::size_t c = 0; c < local; ++c)
  {
    toon::ClusterPart part;
    part.Light = found.Lights[c];
    for (std::int64_t m = found.Offsets[c]; m < end(c); ++m)
    {
      const std::int64_t p = found.Members[m];
      const std::array<double, 3> x = cache->PointValues().Get(p);
      double unit[3];
      toon::MeshGraph::UnitNormal(normals.Get(p).data(), unit);
      const double intensity = fields.Intensity[p];
      const std::int64_t order = pieces.OrderKey(globalIds, p);
      if (cache->IsShared[cache->Graph.WeldGroup(static_cast<toon::VertexId>(p))])
      {
        toon::SharedMember member;
        member.Key = toon::PointKey::Of(x.data());
        member.Cluster = static_cast<std::int32_t>(c);
        member.Intensity = intensity;
        std::copy(unit, unit + 3, member.Normal);
        member.Order = order;
        member.LocalId = p;
        mine.Shared.push_back(member);
        continue;
      }
      if (part.Count++ == 0)
      {
        std::copy(x.begin(), x.end(), part.Origin);
        part.FirstOrder = order;
      }
      for (int j = 0; j < 3; ++j)
      {
        part.Offset[j] += x[j] - part.Origin[j];
        part.NormalSum[j] += unit[j];
      }
      if (part.PeakOrder < 0 || intensity > part.PeakIntensity ||
        (intensity == part.PeakIntensity && order < part.PeakOrder))
      {
        part.PeakIntensity = intensity;
        part.PeakOrder = order;
        part.PeakLocalId = p;
        std::copy(unit, unit + 3, part.PeakNormal);
      }
      part.FirstOrder = std::min(part.FirstOrder, order);
    }
    mine.Parts.push_back(part);
  }
  const std::vector<std::vector<toon::ClusterPart>> parts = pieces.Gather(mine.Parts);
  const std::vector<std::vector<toon::SharedMember>> shared = pieces.Gather(mine.Shared);
  std::vector<toon::PieceClusters> all(parts.size());
  for (std::size_t r = 0; r < all.size(); ++r)
  {
    all[r].Parts = parts[r];
    all[r].Shared = shared[r];
  }
  const toon::MergedClusters merged = toon::MergePieces(all);

  // This piece's points of each global cluster, in increasing id order.
  const std::vector<std::int32_t>& globalOf = merged.GlobalOf[static_cast<std::size_t>(rank)];
  std::vector<std::vector<std::int64_t>> lists(merged.Clusters.size());
  for (std::size_t c = 0; c < local; ++c)
  {
    for (std::int64_t m = found.Offsets[c]; m < end(c); ++m)
    {
      const std::int64_t p = found.Members[m];
      lists[globalOf[c]].push_back(p);
      fields.ClusterId[p] = globalOf[c];
    }
  }
  found.Members.clear();
  found.Offsets.clear();
  found.Clusters.clear();
  found.Lights.clear();
  for (std::size_t g = 0; g < lists.size(); ++g)
  {
    std::sort(lists[g].begin(), lists[g].end());
    found.Offsets.push_back(static_cast<std::int64_t>(found.Members.size()));
    found.Members.insert(found.Members.end(), lists[g].begin(), lists[g].end());
    const toon::GlobalCluster& global = merged.Clusters[g];
    toon::HighlightCluster cluster;
    cluster.VertexCount = static_cast<std::int32_t>(global.VertexCount);
    std::copy(global.Center, global.Center + 3, cluster.Center);
    std::copy(global.MeanNormal, global.MeanNormal + 3, cluster.MeanNormal);
    cluster.PeakIntensity = global.PeakIntensity;
    cluster.PeakVertex =
      global.PeakRank == rank ? static_cast<toon::VertexId>(global.PeakLocalId) : -1;
    found.Clusters.push_back(cluster);
    found.Lights.push_back(global.Light);
  }
}
}

namespace
{
/**
 * Distributed tracking (collective): the tracker sees each global cluster's points from
 * every piece, named by their order keys (12 bytes a point), its radius as the farthest of
 * the pieces' and the pieces' mean edge length, so every rank gives the same ids.
 */
void TrackAcrossPieces(toon::ClusterTracker& tracker, const MeshState* cache,
  const vtkToonPieces& pieces, vtkDataArray* globalIds, FoundClusters& found)
{
  const std::size_t count = found.Clusters.size();
  toon::TrackingInput input;
  for (const toon::HighlightCluster& cluster : found.Clusters)
  {
    input.Centers.push_back({ cluster.Center[0], cluster.Center[1], cluster.Center[2] });
  }
  struct Member
  {
    std::int32_t Cluster;
    std::int64_t Order;
  };
  std::vector<Member> mine;
  mine.reserve(found.Members.size());
  for (std::size_t c = 0; c < count; ++c)
  {
    const std::int64_t end =
      c + 1 < count ? found.Offsets[c + 1] : static_cast<std::int64_t>(found.Members.size());
    for (std::int64_t m = found.Offsets[c]; m < end; ++m)
    {
      const std::int64_t p = found.Members[m];
      mine.push_back({ static_cast<std::int32_t>(c), pieces.OrderKey(globalIds, p) });
    }
  }
  // A point several pieces hold has one global id (without global ids it has one name per
  // piece, the same on every rank and from frame to frame).
  std::vector<Member> all;
  for (const std::vector<Member>& piece : pieces.Gather(mine))
  {
    all.insert(all.end(), piece.begin(), piece.end());
  }
  const auto key = [](const Member& m) { return std::make_pair(m.Cluster, m.Order); };
  std::sort(
    all.begin(), all.end(), [&](const Member& a, const Member& b) { return key(a) < key(b); });
  all.erase(std::unique(all.begin(), all.end(),
              [&](const Member& a, const Member& b) { return key(a) == key(b); }),
    all.end());
  std::vector<std::int64_t> keys;
  std::vector<std::int64_t> offsets;
  keys.reserve(all.size());
  std::size_t next = 0;
  for (std::size_t c = 0; c < count; ++c)
  {
    offsets.push_back(static_cast<std::int64_t>(keys.size()));
    for (; next < all.size() && all[next].Cluster == static_cast<std::int32_t>(c); ++next)
    {
      keys.push_back(all[next].Order);
    }
  }

  // Each cluster's radius: the farthest of the pieces'; the slide: twice the mean edge.
  std::vector<double> radius(count, 0.0);
  double edges[2] = { 0.0, 0.0 }; // the length sum and count
  if (cache)
  {
    radius =
      toon::ClusterReach(cache->PointValues(), found.Members, found.Offsets, input.Centers, 0.0);
    edges[0] = cache->Edges.first; // measured when the mesh changed
    edges[1] = static_cast<double>(cache->Edges.second);
  }
  radius.push_back(edges[0]);
  radius.push_back(edges[1]);
  std::vector<double> farthest(count, 0.0);
  double total[2] = { 0.0, 0.0 };
  for (const std::vector<double>& piece : pieces.Gather(radius))
  {
    for (std::size_t c = 0; c < count; ++c)
    {
      farthest[c] = std::max(farthest[c], piece[c]);
    }
    total[0] += piece[count];
    total[1] += piece[count + 1];
  }
  const double slide = total[1] > 0.0 ? 2.0 * total[0] / total[1] : 0.0;
  for (std::size_t c = 0; c < count; ++c)
  {
    input.Reach.push_back(farthest[c] + slide);
  }
  input.Members = &keys;
  input.Offsets = &offsets;
  input.Lights = found.Lights;
  found.Tracks = tracker.Update(input);
  found.Tracked = true;
}

std::atomic<bool> AutomaticThreading{ true };
std::once_flag ThreadingChosen;

/// AutomaticThreading's switch to STDThread, once per process (see the header).
void ChooseThreading()
{
  std::call_once(ThreadingChosen,
    []
    {
      const char* chosen = std::getenv("VTK_SMP_BACKEND_IN_USE");
      if (AutomaticThreading && (!chosen || !*chosen) &&
        std::string(vtkSMPTools::GetBackend()) == "Sequential")
      {
        vtkSMPTools::SetBackend("STDThread"); // stays Sequential where VTK lacks it
      }
    });
}
}

void vtkHighlightClusterFilter::SetAutomaticThreading(bool on)
{
  AutomaticThreading = on;
}

bool vtkHighlightClusterFilter::GetAutomaticThreading()
{
  return AutomaticThreading;
}

vtkTypeInt64 vtkHighlightClusterFilter::GetStateBytes()
{
  vtkTypeInt64 bytes = 0;
  this->Internal->Meshes.ForEach([&bytes](MeshState& mesh) { bytes += mesh.Bytes(); });
  return bytes;
}

bool vtkHighlightClusterFilter::ExecuteMesh(vtkPolyData* input, vtkPolyData* output,
  vtkInformationVector* outputVector, unsigned int leaf, const vtkToonPieces& pieces)
{
  ChooseThreading();
  output->Initialize();
  this->NumberOfClusters = 0;
  this->NumberOfShadedPoints = 0;
  vtkProperty* property = this->GetMaterial();
  if (!this->CheckParameters(property))
  {
    return false;
  }
  // Distributed, every rank goes through the collective steps below, with a piece or not.
  const vtkIdType numberOfPoints = input->GetNumberOfPoints();
  if (numberOfPoints == 0 && !pieces.Distributed())
  {
    output->ShallowCopy(input);
    return true;
  }

  // The view, the lights (one search each; the headlight when there is none) and the
  // material, in world coordinates; the actor's matrix and its normal matrix.
  vtkCamera* camera = this->GetViewCamera();
  if (this->HoldView && this->FindHighlights)
  {
    // Executing while the view is held (a changed parameter or input) reads the view as it
    // is now: once released, an unchanged view must not execute the filter again.
    this->Internal->ViewSignature = this->ViewSignatureNow();
  }
  toon::ViewSetup view;
  std::vector<SceneLight> lights;
  std::string error;
  if (!EyeOf(camera, view))
  {
    vtkErrorMacro("camera position and focal point coincide");
    return false;
  }
  if (!GetSceneLights(this->Renderer, camera, lights, error))
  {
    vtkErrorMacro(<< error);
    if (lights.empty())
    {
      return false; // an unusable light; too many lights go on with the first ones
    }
  }
  if (!property->GetLighting() || !this->FindHighlights)
  {
    // VTK draws an unlit property without its lights, and no highlight is wanted without
    // FindHighlights: nothing is specular.
    lights.clear();
  }
  const toon::Material material = MaterialOf(property);
  ModelTransform transform;
  if (!transform.From(this->Prop3D))
  {
    vtkErrorMacro("the Prop3D's matrix is singular");
    return false;
  }
  const double scale = ThresholdScale(lights);
  const double thresholds[2] = { this->BrightThreshold * scale, this->SpecularThreshold * scale };

  MeshState* cache = nullptr;
  bool updated = true;
  const vtkIdType builds = this->MeshBuildCount;
  if (numberOfPoints > 0)
  {
    cache = &this->Internal->Meshes.Find(input, vtkToonTimeStep(outputVector, input));
    updated = cache->Update(input, pieces.Distributed(), &error, this->MeshBuildCount,
      this->MeshRefitCount, this->MeshKeptCount);
    if (!updated)
    {
      vtkErrorMacro(<< error);
    }
  }
  if (pieces.Any(!updated))
  {
    if (updated)
    {
      vtkErrorMacro("another rank's piece of the mesh is unusable");
    }
    return false;
  }
  SumNormalsAcrossPieces(cache, pieces);
  FoundClusters found;
  const SearchSettings settings{ this->SearchMode, this->SampleFraction, this->RandomSeed,
    this->FrameCoherence, this->NormalSmoothing, this->SampleByPosition };
  toon::PointFields fields{};
  vtkDataArray* globalIds = input->GetPointData()->GetGlobalIds();
  std::unique_ptr<RandomizedAcrossPieces> randomized;
  if (pieces.Distributed() && this->SearchMode == Randomized)
  {
    randomized = std::make_unique<RandomizedAcrossPieces>(cache, pieces, globalIds, settings);
  }
  const bool freshNormals = cache && cache->NormalsFresh;
  if (cache)
  {
    cache->FinishNormals();
  }
  if (pieces.Distributed() && this->NormalSmoothing > 0 &&
    pieces.Any(cache && (freshNormals || cache->SmoothingRings != this->NormalSmoothing)))
  {
    SmoothNormalsAcrossPieces(cache, pieces, this->NormalSmoothing);
    if (cache)
    {
      cache->AdoptSmoothedNormals(this->NormalSmoothing);
    }
  }
  if (cache)
  {
    fields = cache->PrepareArrays(numberOfPoints);
    const bool sparse = SearchLights(*cache, lights, settings, material, view, transform,
      thresholds, fields, found, this->NumberOfShadedPoints, randomized.get());
    cache->ArraysHoldLastRun = sparse;
    cache->RecordLabelChanges();
  }
  else if (randomized)
  {
    for (std::size_t l = 0; l < lights.size(); ++l)
    {
      randomized->Drain();
    }
  }
  if (pieces.Distributed())
  {
    MergeAcrossPieces(cache, pieces, globalIds,
      cache ? cache->ClassifyingNormals(settings.NormalSmoothing) : toon::Coordinates(), fields,
      found);
    // A piece's new mesh is a new mesh for every rank: the tracks start afresh.
    if (pieces.Any(this->MeshBuildCount != builds) || !this->TrackClusters)
    {
      this->Internal->PieceTrackers.clear();
    }
    if (this->TrackClusters)
    {
      TrackAcrossPieces(this->Internal->PieceTrackers[leaf], cache, pieces, globalIds, found);
    }
  }
  else
  {
    AssignTracks(*cache, found, this->TrackClusters);
  }
  ViewAtClusters(this->Renderer, camera, transform, found);
  this->NumberOfClusters = static_cast<vtkIdType>(found.Clusters.size());

  output->ShallowCopy(input);
  vtkPointData* pointData = output->GetPointData();
  if (cache)
  {
    pointData->AddArray(cache->Intensity);
    pointData->AddArray(cache->Label);
    pointData->AddArray(cache->ClusterId);
    if (cache->ComputedNormals)
    {
      // The normals the labels were computed from, so a renderer shades the same surface.
      pointData->SetNormals(cache->ComputedNormals);
    }
  }
  else
  {
    // A rank without points: the same (empty) arrays as the others, for the filters after.
    vtkNew<vtkFloatArray> intensity;
    intensity->SetName("ToonIntensity");
    pointData->AddArray(intensity);
    vtkNew<vtkUnsignedCharArray> label;
    label->SetName("ToonLabel");
    pointData->AddArray(label);
    vtkNew<vtkIntArray> clusterId;
    clusterId->SetName("HighlightClusterId");
    pointData->AddArray(clusterId);
  }
  AddClusterTable(output->GetFieldData(), found, thresholds[1]);
  if (this->Renderer && this->Renderer->GetRenderWindow())
  {
    // Whether the view has drawn a frame yet: vtkRenderer::ResetCamera runs the pipeline
    // for the bounds before the first frame, with the camera of before the reset; the
    // projector filter does not count such executions as frames (see its
    // TemporalCoherence). A renderer in no window (a pipeline that only filters) draws
    // nothing: no flag.
    vtkNew<vtkUnsignedCharArray> rendered;
    rendered->SetName("HighlightViewRendered");
    rendered->InsertNextValue(this->Renderer->GetLastRenderTimeInSeconds() >= 0.0 ? 1 : 0);
    output->GetFieldData()->AddArray(rendered);
  }
  this->SentBytes = pieces.GetSentBytes();
  return true;
}

void vtkHighlightClusterFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Renderer: " << this->Renderer.Get() << "\n";
  os << indent << "Camera: " << this->Camera << "\n";
  os << indent << "Controller: " << this->Controller << "\n";
  os << indent << "Prop3D: " << this->Prop3D.Get() << "\n";
  os << indent << "BrightThreshold: " << this->BrightThreshold << "\n";
  os << indent << "SpecularThreshold: " << this->SpecularThreshold << "\n";
  static const char* const modes[] = { "Exhaustive", "Randomized", "Exact" };
  os << indent << "SearchMode: " << modes[this->SearchMode] << "\n";
  os << indent << "SampleFraction: " << this->SampleFraction << "\n";
  os << indent << "RandomSeed: " << this->RandomSeed << "\n";
  os << indent << "FrameCoherence: " << (this->FrameCoherence ? "On" : "Off") << "\n";
  os << indent << "NormalSmoothing: " << this->NormalSmoothing << "\n";
  os << indent << "SampleByPosition: " << (this->SampleByPosition ? "on" : "off") << "\n";
  os << indent << "TrackClusters: " << (this->TrackClusters ? "On" : "Off") << "\n";
  os << indent << "FindHighlights: " << (this->FindHighlights ? "On" : "Off") << "\n";
  os << indent << "HoldView: " << (this->HoldView ? "On" : "Off") << "\n";
  os << indent << "NumberOfClusters: " << this->NumberOfClusters << "\n";
  os << indent << "NumberOfShadedPoints: " << this->NumberOfShadedPoints << "\n";
}
