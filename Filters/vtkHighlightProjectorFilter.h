// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkHighlightProjectorFilter
 * @brief   Places one texture projector on each highlight cluster.
 *
 * Runs after vtkHighlightClusterFilter and reads its `HighlightClusterId` point array and
 * its `HighlightCenter`, `HighlightMeanNormal` and `HighlightPeakPointId` field arrays.
 * For each cluster it builds the paper's projector (Eqs. 2-4): P_proj = P_m + d N_m,
 * V_look = -N_m, V_up from the cluster's axis V_p projected on the plane normal to V_look,
 * V_right = V_look x V_up, and a frustum (orthographic by default, or perspective, built
 * with GLM) that fits the cluster's extent with a margin, times a pattern scale. The depth
 * range covers the cluster's depth extent plus the margin, so a renderer can reject
 * surfaces behind the highlight. Everything is computed in double relative to P_m.
 *
 * Output: the input shallow-copied plus field data, one tuple per projector (one per
 * cluster, in cluster order, then the fading projectors of vanished clusters, then the
 * further pieces of split clusters):
 * `HighlightProjectorPosition`, `HighlightProjectorCenter` (where the pattern's centre
 * lies: P_m as smoothed, split and moved), `HighlightProjectorLook`, `HighlightProjectorUp`,
 * `HighlightProjectorRight` (3 components, unit, orthonormal), `HighlightProjectorMatrix`
 * (16, row-major like vtkMatrix4x4: input coordinates -> projector clip space),
 * `HighlightDepthRange` (2: near and far distance along Look from Position),
 * `HighlightProjectorExtent` (half-size of the frustum at P_m), `HighlightConstructedUp`
 * (the up vector the construction chose this execution, before temporal coherence follows
 * it: HighlightProjectorUp without coherence) and `HighlightUpVectorSource` (0 the mode's
 * construction, 1 the PCA fallback, 2 the reference axis fallback, 3 an OBB reused from the
 * previous execution, 4 an OBB refined from the track's previous box or the cluster's principal
 * axes), `HighlightPatternOpacity` (the pattern's opacity, 0..1: below 1 while it fades),
 * `HighlightProjectorTrackId` (its cluster's track, -1 untracked), `HighlightPatternId` (the
 * pattern's identity: the track it first appeared with, which it keeps when a merged cluster
 * continues it, so the motion of what is drawn can be followed; the track id without temporal
 * coherence) and `HighlightProjectorParent`
 * (SplitElongated: the projector it was split from, itself when not split), and the point array
 * `HighlightProjectorId` (float): each point's cluster, or for a point outside every
 * cluster the cluster of a polygon it shares with one (-1 elsewhere), so that the renderer
 * picks one projector for every vertex of a highlight's border triangles.
 *
 * Up-vector modes (see Filters/Core/HighlightProjector.h for each degenerate case):
 * - OBB: CGAL's optimal oriented bounding box, longest axis (the paper). The optimizer is
 *   seeded (ObbSeed), handed at most ObbPointCap vertices of the cluster's convex hull, and
 *   its result is reused for a cluster whose vertex set did not change since the last
 *   execution (the common case while the camera moves a little);
 * - PCA: principal axis of the cluster's points;
 * - MinRectangle: CGAL's minimum-area rectangle of the cluster projected on the plane
 *   normal to V_look, longer side;
 * - Curvature: minimal principal curvature direction at the peak vertex, by CGAL jet
 *   fitting over its CurvatureNeighbors nearest mesh points with distinct positions.
 *
 * Temporal coherence (TemporalCoherence, default on; Filters/Core/ProjectorCoherence.h):
 * with the cluster filter's HighlightTrackId / HighlightTrackAge (TrackClusters), a tracked
 * cluster's projector starts from its previous one: the up vector keeps its sign and axis
 * where the cluster's shape does not clearly say otherwise (a near-isotropic cluster, a
 * reference-axis fallback, a jump not yet confirmed), is carried along as the mean normal
 * turns, and turns toward the fresh construction by 1 - exp(-1 / SmoothingTime) of the
 * angle per execution, at most MaximumTurn degrees; P_m, N_m and the frustum size are
 * smoothed the same way (N_m by at most MaximumTurn too, with a bounded lag). A new
 * cluster's pattern fades in over FadeFrames executions, and a vanished cluster's projector
 * stays where it was while its pattern fades out: those projectors follow the clusters' in
 * the projector arrays, and take the points of their vanished cluster that no live pattern
 * can draw (beyond the live projector's frustum widened by a quarter). Where highlights
 * merged, the merged cluster continues the whole pattern nearest its new centre, which
 * glides there, and the others fade out in place (toon::ProjectorCoherence::Inherit). In
 * OBB mode a tracked cluster reuses its box while its vertex set overlaps the one the box
 * was computed for by at least ObbReuseOverlap (intersection over union, default 0.99);
 * past that, instead of running CGAL's optimizer, the smallest of the boxes refined locally
 * (toon::RefineBoxFromStarts) from its previous box, its principal axes and its minimum
 * rectangle about N_m (a cluster born after the first execution: the last two) is its box
 * (HighlightUpVectorSource 4); ObbReuseOverlap 1 runs the optimizer for every changed
 * vertex set. The first execution, and TemporalCoherence off, give the projectors of the
 * construction alone, bit for bit. docs/temporal.md has the rules and the figures.
 *
 * The distance d is Distance times the cluster's size (the larger of its radius and its
 * frustum extent) by default, or Distance itself with SetDistanceModeToAbsolute.
 *
 * Distributed (a Controller with several processes, by default the global one; after
 * vtkHighlightClusterFilter's global clusters): each cluster's points are gathered from
 * every piece (a position on several pieces once), so every rank builds the same projector
 * from the whole cluster, in every up-vector mode; the spacing and Curvature's neighbourhood
 * are the peak's nearest points over every piece. A pattern's reach (beyond its cluster) is carried
 * across the piece boundaries, and MinimumPatternSupport counts what every piece covers, so
 * the same patterns are shown and continue across the seams; the cluster filter's tracks
 * are the same on every rank, and so are the coherent projectors and their fades.
 * SplitElongated splits each whole cluster (its points from every piece) alike on every rank.
 * Composite input is walked here, leaf by leaf, on every rank, as in the cluster filter.
 * docs/scale-out.md says what travels.
 */
#ifndef vtkHighlightProjectorFilter_h
#define vtkHighlightProjectorFilter_h

#include "ToonHighlightsFiltersModule.h" // for export macro
#include "vtkToonMeshFilter.h"

#include <memory> // for std::unique_ptr

class vtkMultiProcessController;

namespace toon
{
struct CoherenceParameters;
struct PatternTransform;
struct ProjectorParameters;
struct SelectionParameters;
}

class TOONHIGHLIGHTSFILTERS_EXPORT vtkHighlightProjectorFilter : public vtkToonMeshFilter
{
public:
  static vtkHighlightProjectorFilter* New();
  vtkTypeMacro(vtkHighlightProjectorFilter, vtkToonMeshFilter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum UpVectorModes
  {
    OBB = 0,
    PCA = 1,
    MinRectangle = 2,
    Curvature = 3
  };
  enum ProjectionModes
  {
    Orthographic = 0,
    Perspective = 1
  };
  enum DistanceModes
  {
    Relative = 0,
    Absolute = 1
  };
  enum PatternFits
  {
    Cover = 0,
    Contain = 1,
    ScreenSize = 2,
    WorldSize = 3
  };

  ///@{
  /// How V_p is found (default OBB). A value outside the enum is an error at update.
  vtkSetMacro(UpVectorMode, int);
  vtkGetMacro(UpVectorMode, int);
  void SetUpVectorModeToOBB() { this->SetUpVectorMode(OBB); }
  void SetUpVectorModeToPCA() { this->SetUpVectorMode(PCA); }
  void SetUpVectorModeToMinRectangle() { this->SetUpVectorMode(MinRectangle); }
  void SetUpVectorModeToCurvature() { this->SetUpVectorMode(Curvature); }
  ///@}

  ///@{
  /// Orthographic (default) or perspective projector frustum.
  vtkSetMacro(ProjectionMode, int);
  vtkGetMacro(ProjectionMode, int);
  void SetProjectionModeToOrthographic() { this->SetProjectionMode(Orthographic); }
  void SetProjectionModeToPerspective() { this->SetProjectionMode(Perspective); }
  ///@}

  ///@{
  /// d relative to the cluster's size (default, Distance = 2) or absolute. Distance > 0.
  vtkSetMacro(DistanceMode, int);
  vtkGetMacro(DistanceMode, int);
  void SetDistanceModeToRelative() { this->SetDistanceMode(Relative); }
  void SetDistanceModeToAbsolute() { this->SetDistanceMode(Absolute); }
  vtkSetMacro(Distance, double);
  vtkGetMacro(Distance, double);
  ///@}

  ///@{
  /// Margin around the cluster in the frustum (Cover) and in depth, relative to its extent
  /// (> 0, default 0.25); PatternScale scales the frustum in every fit (> 0, default 1).
  vtkSetMacro(Margin, double);
  vtkGetMacro(Margin, double);
  vtkSetMacro(PatternScale, double);
  vtkGetMacro(PatternScale, double);
  ///@}

  ///@{
  /**
   * How the pattern is sized (default Contain); it keeps its own aspect ratio in every fit.
   * - Contain: the whole pattern inside the highlight, sized on the cluster's minor extent
   *   about P_m (its nearest reach along the projector's up and right axes);
   * - Cover: the frustum covers the whole cluster plus the margin (the paper): on a long,
   *   thin highlight the pattern is as long as the highlight and the mask clips it to a
   *   blob;
   * - ScreenSize: PatternSize pixels across at the cluster's centre (the cluster filter's
   *   HighlightPixelSize, from its renderer; Contain without one);
   * - WorldSize: PatternSize across, in the input's units.
   * Contain is the default because the pattern then reads as a whole shape on the long,
   * thin highlights of real meshes (docs/patterns.md has the measurements).
   */
  vtkSetMacro(PatternFit, int);
  vtkGetMacro(PatternFit, int);
  void SetPatternFitToCover() { this->SetPatternFit(Cover); }
  void SetPatternFitToContain() { this->SetPatternFit(Contain); }
  void SetPatternFitToScreenSize() { this->SetPatternFit(ScreenSize); }
  void SetPatternFitToWorldSize() { this->SetPatternFit(WorldSize); }
  /// ScreenSize: pixels across; WorldSize: units across (> 0, default 32).
  vtkSetMacro(PatternSize, double);
  vtkGetMacro(PatternSize, double);
  /**
   * Contain and Cover: the pattern is never fewer than this many pixels across (>= 0,
   * default 24; 0: no floor) where the cluster filter knows the view's size, so that a small
   * highlight's pattern still shows its shape (a star of a dozen pixels reads as a blob).
   * With ClipPatternToHighlight off it is drawn whole over the highlight and around it.
   */
  vtkSetMacro(MinimumPatternSize, double);
  vtkGetMacro(MinimumPatternSize, double);
  ///@}

  ///@{
  /**
   * Abstraction (Filters/Core/PatternSelection.h): which highlights get a pattern. Clusters
   * are taken strongest first (peak intensity times vertex count); one keeps its pattern
   * when it has at least MinimumClusterSize vertices (default 1) and covers at least
   * MinimumClusterArea pixels on screen (default 0: off; estimated from its vertex count,
   * the mesh's spacing, the cluster filter's HighlightPixelSize and the angle to the view,
   * and not applied without a view), fewer than
   * MaximumPatterns are kept (< 0, the default: no limit), and its centre is at least
   * PatternSpacing times the sum of the two half-sizes from every kept pattern's (default
   * 1: patterns never overlap, the stronger highlight keeps its own; 0: off). A cluster
   * without a pattern gets opacity 0 and no HighlightProjectorId; with TemporalCoherence a
   * pattern the selection stops showing is still followed while it fades out, and fades in
   * from there when shown again. The projector arrays keep one projector per cluster.
   */
  /**
   * Clusters whose centres lie closer than MergeDistance (in the input's units, >= 0,
   * default 0: off), chained, become one highlight with one pattern: the group's largest
   * cluster takes all its points, P_m their mean and N_m the clusters' mean normals
   * weighted by their sizes; the others show no pattern (their tracks fade out). Applied
   * before the selection below. O(K^2) in the clusters.
   */
  vtkSetMacro(MergeDistance, double);
  vtkGetMacro(MergeDistance, double);
  vtkSetMacro(MinimumClusterSize, int);
  vtkGetMacro(MinimumClusterSize, int);
  vtkSetMacro(MinimumClusterArea, double);
  vtkGetMacro(MinimumClusterArea, double);
  vtkSetMacro(MaximumPatterns, int);
  vtkGetMacro(MaximumPatterns, int);
  vtkSetMacro(PatternSpacing, double);
  vtkGetMacro(PatternSpacing, double);
  ///@}

  ///@{
  /**
   * Turns each projector's axis from the cluster's mean normal N_m (0, the paper) toward
   * the view direction at its centre (1), read from the cluster filter's
   * HighlightViewDirection: on a highlight seen at a grazing angle (near a silhouette) the
   * pattern is then foreshortened less, so it keeps its shape on screen. In [0, 1],
   * default 1 (the pattern is projected onto the surface as the viewer sees it: of 0, 0.5
   * and 1 only 1 keeps 90% or more of the pattern pixels in whole patterns on every
   * libcgal-demo mesh, still and along an orbit, docs/patterns.md).
   */
  vtkSetMacro(ViewFacing, double);
  vtkGetMacro(ViewFacing, double);
  ///@}

  ///@{
  /**
   * SplitElongated (default off; Anjyo and Hiramitsu 2003): a highlight long enough to hold
   * SplitAspect or more of its pattern end to end (>= 1, default 3) along the longer of its
   * projector's axes gets one pattern per pattern length, at most MaximumSplit (1..64,
   * default 4), evenly spaced along it, each a projector of its own over its segment of the
   * cluster (toon::SplitProjector). The first piece keeps the cluster's projector index,
   * the others follow every other projector, each with its cluster's track and opacity;
   * `HighlightProjectorParent` names the projector each was split from (itself for one not
   * split). The pieces ride on their cluster's followed projector: with TemporalCoherence,
   * while a track keeps its piece count (within a quarter pattern of its length), each
   * piece's place in the projector's frame follows today's by the smoothing time, so the
   * pieces do not jump with the ends of the cluster's vertex set.
   */
  vtkSetMacro(SplitElongated, bool);
  vtkGetMacro(SplitElongated, bool);
  vtkBooleanMacro(SplitElongated, bool);
  vtkSetMacro(SplitAspect, double);
  vtkGetMacro(SplitAspect, double);
  vtkSetMacro(MaximumSplit, int);
  vtkGetMacro(MaximumSplit, int);
  ///@}

  ///@{
  /**
   * Artist controls (Anjyo, Wemler and Baxter 2006), applied to each projector after its
   * construction and temporal coherence (Filters/Core/HighlightProjector.h,
   * toon::PatternTransform): PatternOffset moves the pattern along the projector's right
   * and up axes, in units of its extent (default 0, 0); PatternRotation turns it about the
   * projector's axis, counter-clockwise as the projector sees the surface, in degrees
   * (default 0); PatternAxisScale scales its width and height (> 0, default 1, 1);
   * PatternSquash in (-1, 1) widens it by 1 + PatternSquash and flattens it as much, its
   * area kept (default 0; negative values stretch it along up). These apply to every
   * pattern; a light's (by HighlightLightIndex) and a tracked cluster's (by
   * HighlightTrackId) own transforms apply after them: offsets and rotations add, scales
   * multiply. Pattern selection and coherence see the projectors before any transform, so a
   * change here moves the patterns at once and restarts nothing. An out-of-range value is
   * an error at update.
   */
  vtkSetVector2Macro(PatternOffset, double);
  vtkGetVector2Macro(PatternOffset, double);
  vtkSetMacro(PatternRotation, double);
  vtkGetMacro(PatternRotation, double);
  vtkSetVector2Macro(PatternAxisScale, double);
  vtkGetVector2Macro(PatternAxisScale, double);
  vtkSetMacro(PatternSquash, double);
  vtkGetMacro(PatternSquash, double);
  /// The transform of the patterns of light `light` (0 .. MaximumLights - 1 of the cluster
  /// filter), after the global one.
  void SetLightPatternTransform(int light, double offsetRight, double offsetUp, double rotation,
    double scaleX, double scaleY, double squash);
  void RemoveLightPatternTransform(int light);
  /// The transform of the pattern of tracked cluster `track` (its HighlightTrackId), after
  /// the global and the light's; it follows the highlight while the track lives.
  void SetTrackPatternTransform(int track, double offsetRight, double offsetUp, double rotation,
    double scaleX, double scaleY, double squash);
  void RemoveTrackPatternTransform(int track);
  /// Removes every light's and track's transform (the global controls stay), or only the
  /// lights' or the tracks'.
  void RemoveAllPatternTransforms();
  void RemoveAllLightPatternTransforms();
  void RemoveAllTrackPatternTransforms();
  ///@}

  ///@{
  /**
   * On: the pattern shows only inside the highlight mask (the paper). Off (default): the
   * whole pattern is drawn over the highlight and the surface around it, wherever the
   * surface lies in the projector's frustum and depth range, so a pattern a little larger
   * than its highlight is never cut to the highlight's outline. The filter gives the
   * projector's id to the mesh points in its frustum (HighlightProjectorId) and writes
   * `HighlightPatternClip` (int, one tuple), which the toon mappers read.
   */
  /**
   * With ClipPatternToHighlight off, a pattern is shown only where the surface around its
   * highlight can hold it whole: seen from its projector, the surface connected to the
   * cluster inside the frustum must cover at least MinimumPatternSupport of the pattern's
   * central disc (radius 0.35 of the texture: a star's arms reach 0.33), in [0, 1],
   * default 0.9 (0: off). A star is then never hung off a thin leg, a horn or a sharp
   * edge, nor laid at a grazing angle across the far side of a tube, where only a part of
   * it would show; the selection below skips such a highlight (with coherence its pattern
   * fades out; one shown in the last frame stays down to 0.8 of the threshold, so that it
   * does not blink). O(footprint) per cluster.
   */
  vtkSetMacro(MinimumPatternSupport, double);
  vtkGetMacro(MinimumPatternSupport, double);
  /**
   * A pattern short of MinimumPatternSupport at P_m (a highlight by a silhouette, an edge or
   * the end of the surface) may move by up to this share of its width along its right and
   * up axes, in steps of 1/16 (the support raster's cells), to the nearest place where the
   * surface holds 95% of its disc (a moved pattern needs more than the threshold: just
   * above it an arm is cut). In [0, 0.125], default 0.125 (two cells; 0: patterns stay at
   * P_m). Spacing is weighed where patterns move; with coherence the move is followed like
   * any move of P_m.
   */
  vtkSetMacro(SupportShift, double);
  vtkGetMacro(SupportShift, double);
  vtkSetMacro(ClipPatternToHighlight, bool);
  vtkGetMacro(ClipPatternToHighlight, bool);
  vtkBooleanMacro(ClipPatternToHighlight, bool);
  ///@}

  ///@{
  /// Below this in-plane anisotropy (0 round .. 1 a line) a cluster's axis is ill-defined
  /// and the reference axis is used (default 0.1, in [0, 1)).
  vtkSetMacro(IsotropyTolerance, double);
  vtkGetMacro(IsotropyTolerance, double);
  ///@}

  ///@{
  /// OBB mode: at most this many convex-hull vertices go to CGAL's optimizer (>= 4,
  /// default 64), and the optimizer's seed (default 0).
  vtkSetMacro(ObbPointCap, int);
  vtkGetMacro(ObbPointCap, int);
  vtkSetMacro(ObbSeed, int);
  vtkGetMacro(ObbSeed, int);
  ///@}

  ///@{
  /// Curvature mode: mesh points around the peak used by the jet fitting (>= 6, default 24).
  vtkSetMacro(CurvatureNeighbors, int);
  vtkGetMacro(CurvatureNeighbors, int);
  ///@}

  ///@{
  /// Follow tracked clusters from one execution to the next (default on; see above).
  vtkSetMacro(TemporalCoherence, bool);
  vtkGetMacro(TemporalCoherence, bool);
  vtkBooleanMacro(TemporalCoherence, bool);
  ///@}

  ///@{
  /// Time constant of the smoothing in executions (>= 0, default 4; 0 follows at once) and
  /// the most the up vector turns about N_m, and N_m itself, per execution in degrees (> 0,
  /// default 1.5; N_m turns faster rather than fall more than 10 degrees behind).
  vtkSetMacro(SmoothingTime, double);
  vtkGetMacro(SmoothingTime, double);
  vtkSetMacro(MaximumTurn, double);
  vtkGetMacro(MaximumTurn, double);
  ///@}

  ///@{
  /// Executions a pattern takes to fade in or out (0..1000, default 4; 0: no fades).
  vtkSetMacro(FadeFrames, int);
  vtkGetMacro(FadeFrames, int);
  ///@}

  ///@{
  /// OBB mode with tracking: the overlap (0..1] down to which a tracked cluster reuses its
  /// box (default 0.99); below it boxes are refined locally. 1: CGAL's optimizer for every
  /// changed vertex set, as without tracking.
  vtkSetMacro(ObbReuseOverlap, double);
  vtkGetMacro(ObbReuseOverlap, double);
  ///@}

  /// Forgets the previous executions: the next one places every projector afresh.
  void ResetCoherence();

  /// Patterns of the last execution moved off P_m to be held whole (SupportShift).
  vtkIdType GetNumberOfShiftedPatterns() const { return this->NumberOfShiftedPatterns; }

  /// Clusters of the last execution whose OBB was reused from the one before.
  vtkIdType GetNumberOfReusedBoxes() const { return this->NumberOfReusedBoxes; }

  /// Clusters of the last execution whose projectors were constructed on vtkSMPTools'
  /// threads: OBB mode where at least two clusters run CGAL's optimizer (a new mesh, the
  /// first frame; each takes milliseconds), 0 elsewhere. The projectors are the same on any
  /// number of threads.
  vtkIdType GetNumberOfParallelConstructions() const { return this->NumberOfParallelConstructions; }

  /// The bytes the filter holds for its meshes between executions (the nearest-point grid,
  /// the polygon links, the reused per-point arrays), for the memory report.
  vtkTypeInt64 GetStateBytes();

  ///@{
  /// The ranks the mesh is distributed over (default: the global controller; null or one
  /// process: the input is the whole mesh).
  virtual void SetController(vtkMultiProcessController*);
  vtkGetObjectMacro(Controller, vtkMultiProcessController);
  ///@}

  /// Bytes this rank sent to the others in the last execution (0 on one rank), for the
  /// scale-out report.
  vtkTypeInt64 GetSentBytes() const { return this->SentBytes; }

  /**
   * Whether the last execution left a pattern fading (its opacity strictly between 0 and 1)
   * or a projector still following its cluster (its frame moved by more than 0.05 degrees
   * or a thousandth of its size in that execution): another frame of the same view moves
   * them on. Fades and smoothing
   * advance by frames (new input: the same input again only replaces the last frame), so
   * an interactive application whose view stopped changing calls Modified() on the cluster
   * filter and renders again while this is true (Examples/Python/interactive.py and
   * ToonStudio do, on a 30 ms timer); otherwise a pale pattern stays where a drag ended.
   */
  vtkGetMacro(Settling, bool);

protected:
  vtkHighlightProjectorFilter();
  ~vtkHighlightProjectorFilter() override;

  vtkMultiProcessController* GetPiecesController() override { return this->Controller; }
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  bool ExecuteMesh(vtkPolyData* input, vtkPolyData* output, vtkInformationVector* outputVector,
    unsigned int leaf, const vtkToonPieces& pieces) override;

  int UpVectorMode = OBB;
  int ProjectionMode = Orthographic;
  int DistanceMode = Relative;
  double Distance = 2.0;
  double Margin = 0.25;
  double PatternScale = 1.0;
  int PatternFit = Contain;
  double PatternSize = 32.0;
  double MinimumPatternSize = 24.0;
  double ViewFacing = 1.0;
  bool SplitElongated = false;
  double SplitAspect = 3.0;
  int MaximumSplit = 4;
  double PatternOffset[2] = { 0.0, 0.0 };
  double PatternRotation = 0.0;
  double PatternAxisScale[2] = { 1.0, 1.0 };
  double PatternSquash = 0.0;
  int MinimumClusterSize = 1;
  int MaximumPatterns = -1;
  double MinimumClusterArea = 0.0;
  double MergeDistance = 0.0;
  double PatternSpacing = 1.0;
  bool ClipPatternToHighlight = false;
  vtkMultiProcessController* Controller = nullptr;
  vtkTypeInt64 SentBytes = 0;
  double MinimumPatternSupport = 0.9;
  double SupportShift = 0.125;
  double IsotropyTolerance = 0.1;
  int ObbPointCap = 64;
  int ObbSeed = 0;
  int CurvatureNeighbors = 24;
  bool TemporalCoherence = true;
  double SmoothingTime = 4.0;
  double MaximumTurn = 1.5;
  int FadeFrames = 4;
  double ObbReuseOverlap = 0.99;
  vtkIdType NumberOfReusedBoxes = 0;
  vtkIdType NumberOfShiftedPatterns = 0;
  vtkIdType NumberOfParallelConstructions = 0;
  bool Settling = false;

private:
  vtkHighlightProjectorFilter(const vtkHighlightProjectorFilter&) = delete;
  void operator=(const vtkHighlightProjectorFilter&) = delete;

  bool CheckParameters();
  bool CheckTransforms();
  toon::PatternTransform GlobalTransform() const;
  toon::ProjectorParameters Parameters() const;
  toon::CoherenceParameters Coherence() const;
  toon::SelectionParameters Selection() const;
  struct Internals;
  std::unique_ptr<Internals> Internal;
};

#endif
