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
 * Inputs besides the mesh:
 * - the camera (SetCamera, required): its position, or for a parallel projection its view
 *   direction, gives V;
 * - the light (SetLight, optional): a positional or directional vtkLight; scene lights are
 *   used in world coordinates, camera lights through the camera's light transform. Without
 *   one, a headlight at the camera. Cones and attenuation are ignored;
 * - the actor (SetProp3D, optional): its matrix takes the mesh into world coordinates;
 * - the material: setters, or SetMaterialFromProperty to copy a vtkProperty's
 *   ambient, diffuse, specular and specular power.
 * The light intensity Il is LightIntensity times the vtkLight's intensity (0 when the light
 * is switched off). The filter's modification time includes the camera, light and prop, so
 * it re-executes only when the view, the light, the actor, the input or a parameter changed.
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
 * - and `HighlightMemberIds` (vtkIdType, one tuple per clustered point): the points whose
 *   HighlightClusterId is c, cluster after cluster, each in increasing id order, so that
 *   downstream filters (vtkHighlightProjectorFilter) need not scan every point per frame.
 * Positions and normals in the field data are in the input's coordinates. Cluster ids are
 * 0..K-1 in increasing order of each cluster's smallest point id. A cluster whose normals
 * cancel takes the normal of its peak vertex as N_m.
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
 */
#ifndef vtkHighlightClusterFilter_h
#define vtkHighlightClusterFilter_h

#include "ToonHighlightsFiltersModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"
#include "vtkSmartPointer.h" // for members
#include "vtkWeakPointer.h"  // for Prop3D

#include <memory> // for std::unique_ptr

class vtkCamera;
class vtkFloatArray;
class vtkIntArray;
class vtkLight;
#include "vtkProp3D.h" // for vtkWeakPointer<vtkProp3D>
class vtkProperty;
class vtkUnsignedCharArray;

class TOONHIGHLIGHTSFILTERS_EXPORT vtkHighlightClusterFilter : public vtkPolyDataAlgorithm
{
public:
  static vtkHighlightClusterFilter* New();
  vtkTypeMacro(vtkHighlightClusterFilter, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum SearchModes
  {
    Exhaustive = 0,
    Randomized = 1,
    Exact = 2
  };

  ///@{
  /// The camera that sees the mesh (required).
  virtual void SetCamera(vtkCamera*);
  vtkGetObjectMacro(Camera, vtkCamera);
  ///@}

  ///@{
  /// The light(s). SetLight makes `light` the only one (nullptr: none, which means a
  /// headlight at the camera, the default); AddLight adds another. Each light's highlights
  /// are clusters of their own (light by light in the cluster table, see
  /// `HighlightLightIndex`); a point keeps the larger intensity and label over the lights and
  /// the first light's cluster.
  void SetLight(vtkLight* light);
  void AddLight(vtkLight* light);
  void RemoveAllLights();
  int GetNumberOfLights();
  vtkLight* GetLight(int index = 0);
  ///@}

  ///@{
  /// The actor whose matrix places the mesh in the world; nullptr means identity.
  /// Held weakly: the actor usually holds this pipeline through its mapper, and a strong
  /// reference back would make a cycle that is never freed.
  void SetProp3D(vtkProp3D* prop);
  vtkProp3D* GetProp3D();
  ///@}

  ///@{
  /// Eq. (1) coefficients ka, kd, ks, n and intensities Ia, Il (all >= 0).
  vtkSetMacro(Ambient, double);
  vtkGetMacro(Ambient, double);
  vtkSetMacro(Diffuse, double);
  vtkGetMacro(Diffuse, double);
  vtkSetMacro(Specular, double);
  vtkGetMacro(Specular, double);
  vtkSetMacro(SpecularPower, double);
  vtkGetMacro(SpecularPower, double);
  vtkSetMacro(AmbientIntensity, double);
  vtkGetMacro(AmbientIntensity, double);
  vtkSetMacro(LightIntensity, double);
  vtkGetMacro(LightIntensity, double);
  ///@}

  /// Copies ambient, diffuse, specular and specular power from a vtkProperty.
  void SetMaterialFromProperty(vtkProperty* property);

  ///@{
  /// Intensity at or above BrightThreshold is bright, at or above SpecularThreshold
  /// specular. BrightThreshold must be below SpecularThreshold.
  vtkSetMacro(BrightThreshold, double);
  vtkGetMacro(BrightThreshold, double);
  vtkSetMacro(SpecularThreshold, double);
  vtkGetMacro(SpecularThreshold, double);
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
  /// Randomized: start from the previous execution's specular vertices (default on).
  vtkSetMacro(FrameCoherence, bool);
  vtkGetMacro(FrameCoherence, bool);
  vtkBooleanMacro(FrameCoherence, bool);
  ///@}

  /// Forgets the previous execution, so the next Randomized one starts cold.
  void ResetCoherence();

  /// Clusters found by the last execution.
  vtkIdType GetNumberOfClusters() const { return this->NumberOfClusters; }

#ifndef __VTK_WRAP__
  /**
   * The light as Eq. (1) sees it, in world coordinates: a positional light's position, or
   * the unit vector towards a directional one (nullptr or a headlight: towards `camera`);
   * camera lights go through the camera's light transform. `scale` is the light's
   * intensity (0 when switched off, 1 for the headlight). False when a directional light's
   * position and focal point coincide. vtkToonPolyDataMapper uses it too, so the CPU labels
   * and the GPU tones see the same lights.
   */
  static bool GetLightVector(
    vtkLight* light, vtkCamera* camera, double vector[3], bool& positional, double& scale);
#endif

  /// Vertices shaded by the last execution (all of them in Exhaustive mode).
  vtkIdType GetNumberOfShadedPoints() const
  {
    return this->NumberOfShadedPoints;
  }

  /**
   * How many times the filter built its per-mesh data (the welded point graph, the normals,
   * the exact search's patches): once per mesh, and again when its points, cells or normals
   * change; a moving camera or light never does. Composite input keeps one such state per
   * block (up to 16 blocks; beyond that the least recently used is rebuilt when it returns).
   */
  vtkIdType GetMeshBuildCount() const
  {
    return this->MeshBuildCount;
  }

  /// Includes the lights, and the camera and prop where Eq. (1) depends on them (position,
  /// focal point, view up, projection; the prop's matrix).
  vtkMTimeType GetMTime() override;

protected:
  vtkHighlightClusterFilter();
  ~vtkHighlightClusterFilter() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  vtkCamera* Camera = nullptr;
  vtkWeakPointer<vtkProp3D> Prop3D;
  double Ambient = 0.1;
  double Diffuse = 0.7;
  double Specular = 0.5;
  double SpecularPower = 40.0;
  double AmbientIntensity = 1.0;
  double LightIntensity = 1.0;
  double BrightThreshold = 0.5;
  double SpecularThreshold = 1.0;
  int SearchMode = Exhaustive;
  double SampleFraction = 0.05;
  vtkTypeUInt64 RandomSeed = 0;
  bool FrameCoherence = true;
  vtkIdType NumberOfClusters = 0;
  vtkIdType NumberOfShadedPoints = 0;
  vtkIdType MeshBuildCount = 0;

private:
  vtkHighlightClusterFilter(const vtkHighlightClusterFilter&) = delete;
  void operator=(const vtkHighlightClusterFilter&) = delete;

  bool CheckParameters();
  struct Internals;
  std::unique_ptr<Internals> Internal;
};

#endif
