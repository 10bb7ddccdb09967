// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkHighlightClusterFilter
 * @brief   Labels each vertex dark / bright / specular and groups the specular ones into
 *          highlight clusters.
 *
 * Evaluates Eq. (1) of Hwang, Choi and Lee (Blinn-Phong) per vertex for a camera, a light
 * and a material, labels every vertex with two thresholds and groups the specular vertices
 * into clusters connected along the edges of the welded mesh (points with identical
 * coordinates count as one vertex, so STL soups and split-normal meshes stay whole).
 *
 * The look comes from VTK, as for any actor (one source of truth for Eq. (1)):
 * - the view: SetRenderer gives the renderer's active camera and its switched-on lights
 *   (positional or directional; scene lights in world coordinates, camera lights and
 *   headlights through the camera). A renderer without lights gets a headlight, as VTK's
 *   renderer creates one itself. At most MaximumLights lights: more is an error, and the
 *   first MaximumLights are used (vtkToonPolyDataMapper draws the same ones). Without a
 *   renderer, SetCamera gives the camera and a headlight. Cones and attenuation are ignored;
 *   each light's intensity is its Il;
 * - the material: the actor given with SetProp3D (a vtkActor) supplies ka, kd, ks and n from
 *   its vtkProperty (Ambient, Diffuse, Specular, SpecularPower), and its matrix takes the
 *   mesh into world coordinates; Ia is 1, as in VTK's shaders. Without an actor, a default
 *   vtkProperty (VTK's defaults: ka 0, kd 1, ks 0, n 1).
 * Changing the property, the lights or the camera is enough: the filter's modification time
 * follows what Eq. (1) reads from them (not the colours or the clipping range, which change
 * without changing the labels), so it re-executes only when the view, the light, the actor,
 * the material, the input or a parameter changed.
 *
 * Normals: the input's point normals when present (normalized here; zero or non-finite
 * ones make the vertex dark), otherwise area-weighted normals computed on the welded mesh
 * (the input's polygon orientation is trusted).
 *
 * Output: the input shallow-copied plus point data
 * - `ToonIntensity` (float), `ToonLabel` (uint8: 0 dark, 1 bright, 2 specular),
 *   `HighlightClusterId` (int, -1 outside every cluster);
 * and field data with one tuple per cluster (index = cluster id):
 * - `HighlightVertexCount` (int), `HighlightCenter` (P_m), `HighlightMeanNormal` (N_m,
 *   unit), `HighlightPeakIntensity` (double), `HighlightPeakPointId` (vtkIdType),
 *   `HighlightLightIndex` (int: which light the highlight belongs to),
 *   `HighlightMemberOffset` (vtkIdType: where the cluster's points start in
 *   `HighlightMemberIds`);
 * - `HighlightPixelSize` (double, one tuple per cluster) when the renderer has a size: the
 *   world size of one screen pixel at the cluster's centre, in the input's units
 *   (vtkHighlightProjectorFilter's ScreenSize fit). It follows the camera; a window resized
 *   without another change reaches it at the next execution;
 * - `HighlightViewDirection` (3 doubles, one tuple per cluster): the unit vector from the
 *   cluster's centre toward the eye (parallel projection: against the direction of
 *   projection), in the input's coordinates (vtkHighlightProjectorFilter's ViewFacing);
 * - `ToonSpecularThreshold` (double, one tuple): the threshold the labels were made with
 *   (SpecularThreshold times the brightest light's intensity), so the toon mapper's
 *   fragment mask uses the same one;
 * - and `HighlightMemberIds` (vtkIdType, one tuple per clustered point): the points whose
 *   HighlightClusterId is c, cluster after cluster, each in increasing id order, so that
 *   downstream filters (vtkHighlightProjectorFilter) need not scan every point per frame.
 * - with TrackClusters (default on), `HighlightTrackId` and `HighlightTrackAge` (int, one
 *   tuple per cluster): the cluster's identity across executions and how many executions
 *   ago it appeared (0: new), see below.
 * Positions and normals in the field data are in the input's coordinates. Cluster ids are
 * 0..K-1 in increasing order of each cluster's smallest point id. A cluster whose normals
 * cancel takes the normal of its peak vertex as N_m.
 *
 * Tracking: each execution matches its clusters to the previous execution's on the same
 * mesh (Filters/Core/ClusterTracking.h): by shared points (a split keeps the id on the part
 * holding most of the parent, a merge keeps the oldest id), else, for a cluster that slid
 * off its old points, by its centre within its radius plus twice the mesh's mean edge
 * length. Ids count up from 0 and are never given twice; the same sequence of inputs gives
 * the same ids. A changed mesh (other points or cells) or ResetTracking() starts afresh.
 * vtkHighlightProjectorFilter follows tracked clusters smoothly (TemporalCoherence).
 *
 * Search modes:
 * - Exhaustive: every vertex is shaded (in parallel); all three point arrays are complete.
 * - Randomized (the paper): a stratified random sample of SampleFraction of the vertices
 *   (a pure function of RandomSeed) seeds region growth; with FrameCoherence the previous
 *   execution's specular vertices are tried first. Only the vertices it shaded carry their
 *   intensity and label; all others read intensity 0, dark, cluster -1. With coherence off,
 *   the result is a function of the input, the parameters and the seed; with it on, also of
 *   the previous execution (ResetCoherence forgets it).
 *
 * - Exact: the mesh is split once into patches of connected points (N/2048, between 8
 *   and 64), each bounded by a sphere and a normal cone; Eq. (1) is bounded over each
 *   patch and only the patches whose bound reaches SpecularThreshold are visited. In
 *   those, a point is shaded only when its normal is close enough to the patch's half
 *   vectors to reach the threshold (one dot product rules the others out). Every
 *   specular vertex is found: the partition and the cluster table are those of
 *   Exhaustive, bit for bit. Point arrays as in Randomized (the unshaded points read
 *   0 / dark / -1). With an actor matrix that is not a similarity (rotation, uniform
 *   scale, translation) it runs as Exhaustive.
 *
 * Points with non-finite coordinates or normals are dark and in no cluster. Polygons,
 * quads and triangle strips are used; lines and vertex cells are ignored.
 *
 * Distributed (ParaView's MPI engine: a Controller with several processes, by default the
 * global one): each rank holds a piece of the mesh, and the clusters are those of the whole
 * mesh (Filters/Core/PieceMerge.h; docs/scale-out.md says what travels):
 * - the pieces name a point by its coordinates. Cells that vtkGhostType marks as
 *   DUPLICATECELL (ghost copies of another piece's cells) are left to their owner: the
 *   points only they use are dark here;
 * - computed normals at the points a piece shares with others (the boundary of the cells it
 *   owns) are summed over every piece, so they are the whole mesh's normals;
 * - a highlight that crosses a piece boundary is one cluster: the parts that share a point
 *   are joined, a shared point counts once, and every rank gets the whole table (one tuple
 *   per global cluster, in the order above with the mesh's global point ids, vtkGlobalIds,
 *   when present, else by rank, then local id). HighlightClusterId holds the global ids;
 *   HighlightMemberIds / HighlightMemberOffset list each global cluster's points in this
 *   piece (none for a cluster elsewhere); HighlightPeakPointId is -1 except on the rank
 *   holding the peak;
 * - Exhaustive and Exact give one rank's clusters on the whole mesh (up to the rounding of
 *   the sums). Randomized grows a cluster reached in one piece into every piece it crosses
 *   (rounds of shared points), so it never finds half a highlight; with global point ids
 *   on every piece that has points it samples the points whose ids are in one rank's
 *   sample of the whole mesh (the ids as the point order), and gives one rank's clusters
 *   too; without, the pieces sample by position (SampleByPosition, whose one-rank
 *   clusters they give). NormalSmoothing averages over every
 *   piece (each round the pieces exchange the normals around the points they share);
 * - tracking sees each global cluster's points from every piece (named by their global ids,
 *   else by rank and local id) and the pieces' mean edge length, so every rank gives the
 *   same track ids; a piece's new mesh starts every rank's tracks afresh.
 * Every rank must execute the filter together (the pipeline does in pvbatch and pvserver).
 * Composite input is walked here, leaf by leaf, on every rank (a leaf null on a rank is an
 * empty piece there, its output leaf the tables alone), so leaves held by some ranks only
 * do not stall the others; the structure must be the same on every rank.
 */
#ifndef vtkHighlightClusterFilter_h
#define vtkHighlightClusterFilter_h

#include "ToonHighlightsFiltersModule.h" // for export macro
#include "vtkProp3D.h"                   // for vtkWeakPointer<vtkProp3D>
#include "vtkRenderer.h"                 // for vtkWeakPointer<vtkRenderer>
#include "vtkSmartPointer.h"             // for members
#include "vtkToonMeshFilter.h"
#include "vtkWeakPointer.h" // for Prop3D and Renderer

#include <memory> // for std::unique_ptr
#include <string> // for std::string
#include <vector> // for std::vector

class vtkCamera;
class vtkFloatArray;
class vtkIntArray;
class vtkMultiProcessController;
class vtkProperty;
class vtkUnsignedCharArray;

class TOONHIGHLIGHTSFILTERS_EXPORT vtkHighlightClusterFilter : public vtkToonMeshFilter
{
public:
  static vtkHighlightClusterFilter* New();
  vtkTypeMacro(vtkHighlightClusterFilter, vtkToonMeshFilter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum SearchModes
  {
    Exhaustive = 0,
    Randomized = 1,
    Exact = 2
  };

  ///@{
  /// The camera that sees the mesh (required).
  /// Largest number of lights (the toon shader's arrays have this many entries).
  enum Limits
  {
    MaximumLights = 8
  };

  ///@{
  /// The view: the renderer's active camera and its lights (see above). Not reference
  /// counted: the renderer owns the actors whose meshes the filter labels.
  void SetRenderer(vtkRenderer* renderer);
  vtkRenderer* GetRenderer();
  ///@}

  ///@{
  /// The camera when no renderer is given (then with a headlight).
  virtual void SetCamera(vtkCamera*);
  vtkGetObjectMacro(Camera, vtkCamera);
  ///@}

  ///@{
  /// The actor: its matrix and its vtkProperty (the material of Eq. (1)).
  void SetProp3D(vtkProp3D* prop);
  vtkProp3D* GetProp3D();
  ///@}

  ///@{
  /// The labels' thresholds on Eq. (1): dark below BrightThreshold (default 0.5), specular
  /// from SpecularThreshold (default 0.9). They are for a scene whose brightest light has
  /// intensity 1 and scale with that intensity, so the highlights of ParaView's light kit
  /// (key light 0.75) and of VTK's headlight are alike. The default is reached by VTK's and
  /// ParaView's default materials, which have no specular term, where N.L >= 0.9 for the
  /// brightest light.
  vtkSetMacro(BrightThreshold, double);
  vtkGetMacro(BrightThreshold, double);
  vtkSetMacro(SpecularThreshold, double);
  vtkGetMacro(SpecularThreshold, double);
  ///@}
  ///@}

  ///@{
  /// Exhaustive (default), Randomized or Exact.
  vtkSetClampMacro(SearchMode, int, Exhaustive, Exact);
  vtkGetMacro(SearchMode, int);
  void SetSearchModeToExhaustive() { this->SetSearchMode(Exhaustive); }
  void SetSearchModeToRandomized() { this->SetSearchMode(Randomized); }
  void SetSearchModeToExact() { this->SetSearchMode(Exact); }
  ///@}

  ///@{
  /// Randomized: the share of vertices sampled, in (0, 1] (default 0.05).
  vtkSetMacro(SampleFraction, double);
  vtkGetMacro(SampleFraction, double);
  ///@}

  ///@{
  /// Randomized: the seed of the sample set (default 0).
  vtkSetMacro(RandomSeed, vtkTypeUInt64);
  vtkGetMacro(RandomSeed, vtkTypeUInt64);
  ///@}

  ///@{
  /**
   * Randomized: sample each point by its position (a pure function of its coordinates and
   * RandomSeed, each with probability SampleFraction) instead of the stratified sample of
   * the point order (default off: the paper's). Distributed without global point ids the
   * pieces always sample so; on one rank this gives their clusters.
   */
  vtkSetMacro(SampleByPosition, bool);
  vtkGetMacro(SampleByPosition, bool);
  vtkBooleanMacro(SampleByPosition, bool);
  ///@}

  ///@{
  /// Randomized: start from the previous execution's specular vertices (default on).
  vtkSetMacro(FrameCoherence, bool);
  vtkGetMacro(FrameCoherence, bool);
  vtkBooleanMacro(FrameCoherence, bool);
  ///@}

  ///@{
  /**
   * Abstraction for bumpy and noisy surfaces (X-Toon's abstracted normals): the vertices
   * are classified and grouped on their normals averaged over this many rings of welded
   * neighbours (0..32, default 0: the true normals; toon::MeshGraph::SmoothNormals), so
   * that a noisy scan's highlight is one cluster instead of speckle. The rendering keeps
   * the true normals for the toon tones; ToonIntensity, ToonLabel, the clusters and their
   * mean normals follow the smoothed field. Made once per mesh and count; a value outside
   * 0..32 is an error at update.
   */
  vtkSetMacro(NormalSmoothing, int);
  vtkGetMacro(NormalSmoothing, int);
  ///@}

  /// Forgets the previous execution, so the next Randomized one starts cold.
  void ResetCoherence();

  ///@{
  /// Give each cluster an identity across executions (default on; see Tracking above).
  vtkSetMacro(TrackClusters, bool);
  vtkGetMacro(TrackClusters, bool);
  vtkBooleanMacro(TrackClusters, bool);
  ///@}

  /// Forgets every track: the next execution's clusters get new ids, from 0.
  void ResetTracking();

  ///@{
  /**
   * Search for highlights (default on). Off, for a renderer that draws the tones without
   * highlights (the ParaView representation's *Show Highlights* off): nothing is specular
   * (no cluster, every point Dark), the normals and arrays are output as usual, and the
   * view no longer re-executes the filter (its modification time ignores the camera, the
   * lights, the actor and the material, as with HoldView).
   */
  vtkSetMacro(FindHighlights, bool);
  vtkGetMacro(FindHighlights, bool);
  vtkBooleanMacro(FindHighlights, bool);
  ///@}

  ///@{
  /// The ranks the mesh is distributed over (default: the global controller; null or one
  /// process: the input is the whole mesh).
  virtual void SetController(vtkMultiProcessController*);
  vtkGetObjectMacro(Controller, vtkMultiProcessController);
  ///@}

  ///@{
  /**
   * While on, the filter's modification time ignores the view (camera, lights, actor,
   * material): a change there re-executes it only once this is off again (default off).
   * Distributed, every rank must execute together, but ParaView's ranks see a moved camera
   * at different times (the root before the render, the others when the render
   * synchronizes the cameras): its representation holds the view outside its renders.
   */
  void SetHoldView(bool hold) { this->HoldView = hold; } // not a modification itself
  bool GetHoldView() const { return this->HoldView; }
  ///@}

  /// Bytes this rank sent to the others in the last execution (0 on one rank), for the
  /// scale-out report.
  vtkTypeInt64 GetSentBytes() const { return this->SentBytes; }

  /// Clusters found by the last execution.
  vtkIdType GetNumberOfClusters() const { return this->NumberOfClusters; }

#ifndef __VTK_WRAP__
  /// A light as Eq. (1) sees it, in world coordinates.
  struct SceneLight
  {
    /// Positional: the light's position. Directional: the unit vector towards the light.
    double Vector[3] = { 0.0, 0.0, 1.0 };
    bool Positional = false;
    double Intensity = 1.0;              ///< Il
    double Color[3] = { 1.0, 1.0, 1.0 }; ///< for the tones
  };
  /**
   * The lights of `renderer` as the filter uses them (see above), for `camera` (the
   * renderer's active camera); `renderer` null: the headlight of `camera`. vtkToonShading
   * uses it too, so the CPU labels and the GPU pixels see the same lights. Returns false with
   * `error` set when a light is unusable (a directional light whose position and focal point
   * coincide) or when there are more than MaximumLights (then `lights` holds the first ones).
   */
  static bool GetSceneLights(
    vtkRenderer* renderer, vtkCamera* camera, std::vector<SceneLight>& lights, std::string& error);
#endif

  /**
   * Threads (on by default, for every instance): the Exhaustive pass and VTK's own parallel
   * loops run on all cores. VTK starts with vtkSMPTools' Sequential backend unless the
   * application chose one (ParaView 5.11's VTK does); on its first execution the filter then
   * switches vtkSMPTools to its STDThread backend, for the whole process, unless the
   * environment names a backend (VTK_SMP_BACKEND_IN_USE) or this is off. Results do not
   * depend on the number of threads. Off keeps whatever backend the application has.
   */
  static void SetAutomaticThreading(bool on);
  static bool GetAutomaticThreading();

  /**
   * The bytes the filter holds for its meshes between executions (the normals it computed,
   * the graph, the exact search's patches, the searches' state, the output arrays it
   * reuses; float and double points and normals are read in place, others copied to double
   * and counted), for the memory report; divide by the points for bytes per vertex.
   */
  vtkTypeInt64 GetStateBytes();

  /// Vertices shaded by the last execution (all of them in Exhaustive mode).
  vtkIdType GetNumberOfShadedPoints() const
  {
    return this->NumberOfShadedPoints;
  }

  /**
   * How many times the filter built its per-mesh data (the welded point graph, the normals,
   * the exact search's patches): once per mesh, and again when its cells change (new
   * points or normals over the same cells are refitted, see GetMeshRefitCount); a moving
   * camera or light never does. Composite input keeps one such state per
   * block (up to 16 blocks; beyond that the least recently used is rebuilt when it returns).
   */
  vtkIdType GetMeshBuildCount() const
  {
    return this->MeshBuildCount;
  }

  /**
   * How many times the filter refitted its per-mesh data instead of building it: a time
   * step, new point coordinates or normals over the same cells (the same cell arrays, or
   * new ones with the same connectivity, as a reader delivers each step). The graph's
   * adjacency and the exact search's patch partition are kept, the welds, normals and
   * bounds made again, and the frame to frame state (coherence, tracks) carries on: the
   * labels and clusters are those a fresh filter finds on that step.
   */
  vtkIdType GetMeshRefitCount() const
  {
    return this->MeshRefitCount;
  }

  /**
   * How many time steps kept the per-mesh data as it was: new point (and normal) arrays
   * holding the values of the step before, over the same connectivity, as a reader
   * delivers a fixed mesh with a field changing over it. Nothing is made again (the new
   * arrays are compared byte for byte, then read in place); counted apart from the refits.
   * Not on the MPI engine's distributed pieces, which refit together.
   */
  vtkIdType GetMeshKeptCount() const
  {
    return this->MeshKeptCount;
  }

  /// Includes the lights, and the camera and prop where Eq. (1) depends on them (position,
  /// focal point, view up, projection; the prop's matrix).
  vtkMTimeType GetMTime() override;

protected:
  vtkHighlightClusterFilter();
  ~vtkHighlightClusterFilter() override;

  vtkMultiProcessController* GetPiecesController() override
  {
    return this->Controller;
  }
  bool ExecuteMesh(vtkPolyData* input, vtkPolyData* output, vtkInformationVector* outputVector,
    unsigned int leaf, const vtkToonPieces& pieces) override;

  vtkCamera* Camera = nullptr;
  vtkMultiProcessController* Controller = nullptr;
  vtkTypeInt64 SentBytes = 0;
  bool HoldView = false;
  vtkWeakPointer<vtkProp3D> Prop3D;
  vtkWeakPointer<vtkRenderer> Renderer;
  double BrightThreshold = 0.5;
  double SpecularThreshold = 0.9;
  int SearchMode = Exhaustive;
  double SampleFraction = 0.05;
  vtkTypeUInt64 RandomSeed = 0;
  bool SampleByPosition = false;
  bool FrameCoherence = true;
  int NormalSmoothing = 0;
  bool TrackClusters = true;
  bool FindHighlights = true;
  vtkIdType NumberOfClusters = 0;
  vtkIdType NumberOfShadedPoints = 0;
  vtkIdType MeshBuildCount = 0;
  vtkIdType MeshRefitCount = 0;
  vtkIdType MeshKeptCount = 0;

private:
  vtkHighlightClusterFilter(const vtkHighlightClusterFilter&) = delete;
  void operator=(const vtkHighlightClusterFilter&) = delete;

  bool CheckParameters(vtkProperty* property);
  /// What GetMTime follows of the view: what Eq. (1) reads from the camera, the lights, the
  /// actor and its material.
  std::vector<double> ViewSignatureNow();
  vtkCamera* GetViewCamera();
  vtkProperty* GetMaterial();
  struct Internals;
  std::unique_ptr<Internals> Internal;
};

#endif
