// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file HighlightProjector.h
 * @brief One texture projector per highlight cluster (Eqs. 2-4 of the paper).
 *
 *   P_proj = P_m + d N_m,   V_look = normalize(P_m - P_proj) = -N_m,
 *   (with ViewFacing f > 0, N_m is replaced by normalize((1 - f) N_m + f V) for the unit
 *   vector V from P_m toward the eye, when the cluster has one)
 *   V_up = normalize(V_p - (V_p . V_look) V_look),   V_right = V_look x V_up
 *
 * V_p, the axis the pattern is aligned with, comes from one of four constructions:
 * - OBB: the longest axis of CGAL's optimal oriented bounding box of the cluster (the
 *   paper), fed with the convex hull's vertices, at most ObbPointCap of them. A planar
 *   cluster has zero-volume boxes in every in-plane orientation, so there the box is the
 *   minimum-area rectangle in the cluster's plane (what CGAL's own source suggests for
 *   inputs its optimizer cannot take);
 * - PCA: the principal axis of the cluster's points (Eigen);
 * - MinRectangle: the longer side of CGAL's minimum-area rectangle of the cluster
 *   projected on the plane normal to V_look (the axis the paper needs, exactly in 2D);
 * - Curvature: the minimal principal curvature direction at the cluster's peak vertex,
 *   from CGAL's jet fitting over its nearest mesh points (the paper's future work): the
 *   direction in which the surface bends least, along which a highlight stretches.
 *
 * Everything is computed in double relative to P_m, with tolerances relative to the
 * cluster's size, so the result does not depend on where the mesh is or on its scale.
 *
 * Degenerate cases, each handled on purpose (the source is reported in UpSource):
 * - a mean normal that is zero, non-finite: V_look = -z (ReferenceNormal);
 * - fewer than two distinct points, a near-isotropic cluster (in-plane anisotropy of its
 *   covariance below IsotropyTolerance, where "longest axis" is ill-defined), an axis
 *   parallel to V_look, or an umbilic point in Curvature mode: V_p is the reference axis
 *   +y (+z when V_look is within 25.8 degrees of +-y), which depends on V_look alone and so
 *   does not jump between almost identical inputs;
 * - collinear or too few points for a construction (OBB needs 4 points off a line,
 *   MinRectangle 3, jet fitting 6): the PCA axis, which is exact for a segment or a line.
 * The sign of V_up is chosen so that it points along the reference axis (then along the
 * second one), so that a symmetric axis does not flip between frames.
 */
#ifndef ToonHighlights_HighlightProjector_h
#define ToonHighlights_HighlightProjector_h

#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <vector>

namespace toon
{

using Vector3 = std::array<double, 3>;

enum class UpVectorMode : std::uint8_t
{
  OBB = 0,
  PCA = 1,
  MinRectangle = 2,
  Curvature = 3
};

enum class ProjectionMode : std::uint8_t
{
  Orthographic = 0,
  Perspective = 1
};

/**
 * How the pattern is sized in its square frustum (it keeps its own aspect ratio in every
 * mode: the frustum is square and the mappers letterbox a non-square pattern):
 * - Cover: the square holds the whole cluster, plus the margin (the paper). On a long thin
 *   highlight the pattern is as large as the highlight is long, and the mask clips it to a
 *   blob;
 * - Contain: the largest square about P_m that stays inside the cluster's reach along
 *   V_up and V_right (the nearer side of each, at least the vertex spacing): the whole
 *   pattern lies on the highlight, sized on its minor extent;
 * - ScreenSize: PatternSize pixels across (ClusterGeometry::PixelSize, the world size of a
 *   pixel at P_m; Contain where no view is known);
 * - WorldSize: PatternSize across, in the input's units.
 * Cover and Contain are at least MinimumPatternSize pixels across where the pixel size is
 * known. PatternScale multiplies every mode's size.
 */
enum class PatternFit : std::uint8_t
{
  Cover = 0,
  Contain = 1,
  ScreenSize = 2,
  WorldSize = 3
};

/// Which construction gave V_up.
enum class UpSource : std::uint8_t
{
  Mode = 0,          ///< the requested mode's own construction
  PrincipalAxis = 1, ///< fell back to the PCA axis (collinear / too few points)
  Reference = 2,     ///< fell back to the reference axis (isotropic / parallel / single)
  Cached = 3,        ///< OBB reused from the previous execution (same vertex set)
  Refined = 4        ///< OBB: the tracked cluster's previous box refined locally
};

/// An oriented box's axes: orthonormal, the longest extent first (for the points it boxes).
using BoxAxes = std::array<Vector3, 3>;

struct ProjectorParameters
{
  UpVectorMode UpMode = UpVectorMode::OBB;
  ProjectionMode Projection = ProjectionMode::Orthographic;
  bool AbsoluteDistance = false;
  double Distance = 2.0;     ///< d: times the cluster radius, or absolute
  double Margin = 0.25;      ///< frustum and depth margin, relative to the extent (> 0)
  double PatternScale = 1.0; ///< the pattern's size relative to the cluster (> 0)
  PatternFit Fit = PatternFit::Cover;
  double PatternSize = 32.0; ///< ScreenSize: pixels across; WorldSize: units across (> 0)
  /// The projector's axis from N_m (0, the paper) toward the view direction at P_m (1): a
  /// pattern on a surface seen at a grazing angle is foreshortened less, up to not at all.
  double ViewFacing = 0.0;
  /// Cover and Contain: never fewer pixels across than this where the pixel size is known
  /// (0: no floor), so a small highlight's pattern still shows its shape.
  double MinimumPatternSize = 0.0;
  double IsotropyTolerance = 0.1; ///< below this anisotropy the axis is ill-defined
  std::size_t ObbPointCap = 64;   ///< hull vertices handed to CGAL's OBB optimizer
  unsigned int ObbSeed = 0;       ///< seed of CGAL's OBB optimizer (reproducible results)
};

/// What one cluster provides.
struct ClusterGeometry
{
  Vector3 Center{ 0, 0, 0 };     ///< P_m
  Vector3 MeanNormal{ 0, 0, 1 }; ///< N_m (normalized here)
  std::vector<Vector3> Points;   ///< the cluster's vertices (absolute coordinates)
  /// Curvature mode: mesh points around the peak vertex (absolute), peak first.
  std::vector<Vector3> Neighborhood;
  /// The mesh's local vertex spacing: the smallest extent a projector gets.
  double Spacing = 0.0;
  /// The world size of one screen pixel at P_m, in the input's units (0: no view known).
  double PixelSize = 0.0;
  /// Unit vector from P_m toward the eye (zero: no view known), for ViewFacing.
  Vector3 ToViewer{ 0, 0, 0 };
};

struct Projector
{
  Vector3 Position{ 0, 0, 0 };
  Vector3 Look{ 0, 0, -1 };
  Vector3 Up{ 0, 1, 0 };
  Vector3 Right{ 1, 0, 0 };
  Vector3 Center{ 0, 0, 0 };       ///< P_m
  std::array<double, 16> Matrix{}; ///< row-major, input coordinates -> projector clip space
  /// The same relative to P_m (clip = RelativeMatrix * (p - P_m)): precise far from the origin.
  std::array<double, 16> RelativeMatrix{};
  std::array<double, 2> DepthRange{ 0, 0 }; ///< distance along Look from Position
  double Extent = 0.0;                      ///< half-size of the frustum at P_m
  /// The cluster's half-size in the frame (Extent before the margin and the pattern scale).
  double HalfSize = 0.0;
  UpSource Source = UpSource::Mode;
  /// The up vector the construction chose for this execution, before temporal coherence
  /// follows it (equal to Up without coherence): what "the mode's up vector" is compared by.
  Vector3 ConstructedUp{ 0, 1, 0 };
  /// In-plane anisotropy of the cluster, (l1 - l2) / (l1 + l2) of its covariance in the
  /// plane normal to Look: 0 round, 1 a segment (IsotropyTolerance is compared with it).
  double Anisotropy = 0.0;
};

/// A projector before its frustum: what the construction chose, and what temporal
/// coherence smooths from one execution to the next.
struct ProjectorFrame
{
  Vector3 Center{ 0, 0, 0 }; ///< P_m
  Vector3 Normal{ 0, 0, 1 }; ///< N_m, unit (V_look = -N_m)
  Vector3 Up{ 0, 1, 0 };     ///< unit, normal to N_m
  Vector3 Right{ 1, 0, 0 };  ///< V_look x V_up
  double HalfSize = 1.0;     ///< the cluster's half-size in this frame (> 0)
};

/**
 * The finite points of `points` without exact duplicates, the first point kept first and the
 * rest in their first-seen order. float32 meshes far from the origin collapse onto a coarse
 * grid, where a neighbourhood of dozens of points may hold only a few distinct positions.
 */
std::vector<Vector3> DistinctPoints(const std::vector<Vector3>& points);

/// (p - origin) / magnitude for each of `points`, the non-finite results left out.
std::vector<Vector3> ScaledAbout(
  const std::vector<Vector3>& points, const Vector3& origin, double magnitude);

/**
 * Whether `variances` (largest first, from PrincipalAxes) span `dimensions` directions: each
 * of the first `dimensions` at least RankTolerance of the largest (1e-12 in variance, 1e-6
 * in extent, far above double rounding of relative coordinates).
 */
bool SpansDimensions(const std::array<double, 3>& variances, int dimensions);
constexpr double RankTolerance = 1e-12;

/**
 * Guards, for every call into CGAL and Eigen below: points deduplicated and counted, rank
 * checked (and, for the jet, the conditioning of the fitting system) before the problem is
 * handed on, CGAL's and the standard library's exceptions caught. A degenerate problem returns
 * false, and the caller falls back along the documented chain (UpSource).
 *
 * Axis V_p of a cluster for `mode`, before projection on the plane (not normalized; zero
 * when the construction cannot give one). Exposed for tests and benchmarks.
 */
Vector3 PrincipalAxis(const std::vector<Vector3>& relativePoints);
/// Eigenvectors of the points' covariance with its eigenvalues, largest first; false for
/// fewer than two points.
bool PrincipalAxes(const std::vector<Vector3>& relativePoints, std::array<Vector3, 3>& axes,
  std::array<double, 3>& variances);
bool ObbLongestAxis(const std::vector<Vector3>& relativePoints, std::size_t pointCap,
  unsigned int seed, Vector3& axis, BoxAxes* box = nullptr);

/**
 * The orthogonal factor Q of the Householder QR decomposition of the 3 x 3 matrix `m` (both
 * row-major), by the floating-point operations of Eigen's HouseholderQR in its order, so
 * the same bits: what CGAL's OBB optimizer orthogonalizes every step with (its traits'
 * get_Q), without Eigen's dynamic-size blocks. Exposed for the test against Eigen. (The
 * same bits on the default x86-64 target; a build for fused multiply-add hardware lets
 * Eigen and the compiler fuse differently, which the test would show.)
 */
std::array<double, 9> HouseholderQ(const std::array<double, 9>& m);

/**
 * The box of `relativePoints` whose orientation is a local optimum near `start`: rotations
 * about the box's own axes and their diagonals by 4, 2, 1, ... 1/8 degrees, each kept
 * while it shrinks the box,
 * of the volume (e_1 + eps)(e_2 + eps)(e_3 + eps) with eps = 1e-3 of the largest extent, so
 * that a flat cluster's box is its minimum rectangle. The box never grows from `start`'s.
 * What a tracked cluster whose vertex set changed does instead of running CGAL's global
 * optimizer again: its box moves a little from one frame to the next. Microseconds for the
 * ~100 points of a highlight; deterministic.
 */
BoxAxes RefineBox(const std::vector<Vector3>& relativePoints, const BoxAxes& start);

/**
 * The smallest of the boxes RefineBox finds from each of `starts` (the earlier wins ties,
 * within 1e-9 of the measure: a symmetric cluster keeps the box it had),
 * longest extent first. OBB mode's box for a tracked cluster whose vertex set changed,
 * started from its previous box, its principal axes and its minimum rectangle about its
 * mean normal: one start alone stays in its own local optimum while CGAL's optimizer, run
 * afresh, finds the deeper one nearby. Refined on the points themselves up to 4,096 of them
 * (faster than making their hull first), beyond on HullVertices (the box of the hull is the
 * box of the points).
 */
BoxAxes RefineBoxFromStarts(
  const std::vector<Vector3>& relativePoints, const std::vector<BoxAxes>& starts);

/// The vertices of the convex hull of `points` (their box is the points' box), or past
/// 4,096 points of every k-th one and the extremes along 26 directions (the box nearly the
/// points'); those points themselves when the hull cannot be made (fewer than eight, flat,
/// or CGAL fails).
std::vector<Vector3> HullVertices(const std::vector<Vector3>& points);

/// The principal axes of a cluster's points (about P_m), largest variance first, as a box
/// to refine; false with fewer than two distinct points.
bool PrincipalBox(const ClusterGeometry& cluster, BoxAxes& box);

/// The objective RefineBox minimizes, for tests and benchmarks.
double BoxMeasure(const std::vector<Vector3>& relativePoints, const BoxAxes& axes);
bool MinRectangleAxis(
  const std::vector<Vector3>& relativePoints, const Vector3& look, Vector3& axis);
/**
 * Minimal principal direction at the first point; false near an umbilic, when the
 * neighbourhood has fewer than 6 distinct points, no tangent plane (the second variance
 * below RankTolerance of the first, or the normal's not below half the second), or a fitting
 * system whose condition number exceeds 1e6, or if CGAL fails.
 */
bool MinimalCurvatureDirection(
  const std::vector<Vector3>& relativeNeighborhood, double isotropyTolerance, Vector3& direction);

/**
 * Computes the projector of one cluster. `cachedAxis`, when not null, is a V_p computed
 * earlier for the same vertex set (OBB reuse); `computedAxis` receives the V_p used. OBB
 * mode: `seedBox`, when not null (and no cached axis), is refined locally (RefineBox)
 * instead of running CGAL's optimizer; `computedBox` receives the box when there is one
 * (its first axis zero otherwise).
 */
Projector ComputeProjector(const ClusterGeometry& cluster, const ProjectorParameters& parameters,
  const Vector3* cachedAxis = nullptr, Vector3* computedAxis = nullptr,
  const BoxAxes* seedBox = nullptr, BoxAxes* computedBox = nullptr);

/**
 * The mesh's vertex spacing at a point: the mean distance from `around[0]` (the point's own
 * position) to the next `count` points of `around` (nearest first, distinct, as
 * DistinctPoints gives them). Distances that are zero or not finite are left out; 0 when
 * none is left.
 */
double MeanSpacing(const std::vector<Vector3>& around, std::size_t count);

/**
 * V_p of the previous execution, for OBB mode: CGAL's optimizer is its whole cost, and a
 * still camera or a light that moved elsewhere leaves most clusters as they were, while a
 * moving one changes a tracked cluster's vertex set only a little. An axis is found for
 * exactly the vertex set it was computed for, or, for a tracked cluster, for a vertex set
 * within `overlap` (intersection over union) of that one: the axis stays tied to the set
 * it was computed for, so a cluster that drifts gets a fresh box once it has drifted far
 * enough. Valid for one geometry (the caller names it by an address and a modification
 * time) and one set of OBB parameters; anything else forgets every axis.
 */
class AxisCache
{
public:
  using Members = std::vector<std::int64_t>;
  struct Hit
  {
    const Vector3* Axis = nullptr;  ///< null: compute one
    const Members* Basis = nullptr; ///< the vertex set it was computed for
    const BoxAxes* Box = nullptr;   ///< the box the axis came from (null if none)
    /// No axis to reuse, but the track's previous box, to refine (RefineBox) rather than
    /// run CGAL's optimizer again; null when there is none.
    const BoxAxes* Seed = nullptr;
  };

  /// Starts an execution on `geometry` as of `geometryTime`.
  void Begin(
    const void* geometry, std::uint64_t geometryTime, const ProjectorParameters& parameters);
  /// The axis for `members` of track `track` (-1: untracked, exact sets only).
  Hit Find(const Members& members, std::int32_t track = -1, double overlap = 1.0) const;
  /// Keeps `axis` (and its `box` when it has one: a first axis not zero), computed for
  /// `basis`, for the next execution.
  void Keep(const Members& basis, const Vector3& axis, std::int32_t track = -1,
    const BoxAxes& box = BoxAxes{});
  /// Ends the execution: what was kept replaces what was there.
  void End();

  /// |a n b| / |a u b| of two increasing lists (1 for two empty ones).
  static double Overlap(const Members& a, const Members& b);

private:
  struct Entry
  {
    Members Basis;
    Vector3 Axis;
    BoxAxes Box;
  };
  std::map<Members, Vector3> Previous;
  std::map<Members, Vector3> Current;
  std::map<std::int32_t, Entry> PreviousTracks;
  std::map<std::int32_t, Entry> CurrentTracks;
  const void* Geometry = nullptr;
  std::uint64_t GeometryTime = 0;
  std::size_t PointCap = 0;
  unsigned int Seed = 0;
  double Tolerance = -1.0;
};

/**
 * The half-size of the square that holds `relative` points (p - P_m) in the frame (`up`,
 * `right`), at least `spacing`; `fallback` when that is 0.
 */
double FrameHalfSize(const std::vector<Vector3>& relative, const Vector3& up, const Vector3& right,
  double spacing, double fallback);

/**
 * The half-size of the square that holds the whole pattern in the frame (`up`, `right`),
 * for `parameters.Fit` (before the pattern scale): FrameHalfSize for Cover; for Contain, the
 * smallest of the cluster's reaches from P_m along +-up and +-right, at least the spacing;
 * both at least half of MinimumPatternSize pixels; half of PatternSize pixels (Contain
 * without a pixel size) or units for the other two.
 * `fallback` when the result would be 0.
 */
double PatternHalfSize(const std::vector<Vector3>& relative, const Vector3& up,
  const Vector3& right, const ClusterGeometry& cluster, const ProjectorParameters& parameters,
  double fallback);

/**
 * The projector of a frame (Eqs. 2-3 and the frustum): the extent is the frame's half-size
 * with the margin (Cover only) and the pattern scale, the distance d relative to the larger of
 * `radius` (the cluster's) and the extent unless absolute, and the depth range covers `relative`
 * (the cluster's points minus the frame's centre) plus the margin. Source and Anisotropy
 * are left at their defaults.
 */
Projector FramedProjector(const ProjectorFrame& frame, const std::vector<Vector3>& relative,
  double radius, const ProjectorParameters& parameters);

/**
 * An artist's adjustment of a projector (Anjyo, Wemler and Baxter 2006), applied on top of
 * the construction and of temporal coherence: the pattern moves by Offset times the extent
 * along the projector's own right and up axes, turns by Rotation degrees about its axis
 * (counter-clockwise as the projector sees the surface), and its frustum's half-width and
 * half-height are scaled by Scale[0] (1 + Squash) and Scale[1] / (1 + Squash): Squash
 * widens the pattern and flattens it by the same factor (its area kept; negative values
 * stretch it along up).
 */
struct PatternTransform
{
  std::array<double, 2> Offset{ 0, 0 }; ///< along right, along up, in units of the extent
  double Rotation = 0.0;                ///< degrees about the projector's axis
  std::array<double, 2> Scale{ 1, 1 };  ///< half-width and half-height factors (> 0)
  double Squash = 0.0;                  ///< in (-1, 1): 1 + Squash wider, as much flatter

  bool IsIdentity() const;
  /// This transform followed by `other`: offsets and rotations add, scales multiply, the
  /// squash factors (1 + Squash) multiply.
  PatternTransform Then(const PatternTransform& other) const;
  /// Whether every member is finite and in range (Scale > 0, |Squash| < 1).
  bool IsValid() const;
};

/// `projector` adjusted by `transform` (the same projector for the identity): Position and
/// Center moved, Up and Right turned, the matrices rebuilt with the scaled half-sizes (depth
/// range and distance kept); Extent becomes the larger half-size.
Projector TransformedProjector(
  const Projector& projector, const PatternTransform& transform, ProjectionMode projection);

/// `projector` moved by `shift` (its frame, frustum and depth range kept): Position and
/// Center move, the matrices follow.
Projector MovedProjector(const Projector& projector, const Vector3& shift);

/// SplitElongated's rule.
struct SplitParameters
{
  double Aspect = 3.0;   ///< split a cluster this many patterns long or longer (>= 1)
  int MaximumPieces = 1; ///< at most this many patterns per cluster (1: no split)
};

/// A projector split along its cluster, and each of the cluster's points' piece.
struct ProjectorPieces
{
  std::vector<Projector> Projectors; ///< one, the projector itself, when not split
  std::vector<int> Piece;            ///< per point: the index of its piece
};

/**
 * SplitElongated (Anjyo and Hiramitsu 2003): a cluster that holds `parameters.Aspect` or
 * more of its pattern end to end along the longer of the frame's axes (up or right) gets
 * n = floor(length / (2 Extent)) patterns, at most MaximumPieces, their centres evenly
 * spaced along that axis at the middles of n equal segments of the cluster's span, and
 * across it at the mean of each segment's points; every piece keeps the frame, the pattern
 * size and the projection, its depth range moved with it and widened to hold its points.
 * `previous` (the count of the last execution, 0 when none) is kept while the length stays
 * within a quarter pattern of it, so that a piece does not pop in and out at the threshold.
 * Each point goes to the piece of its segment. Time O(points).
 */
ProjectorPieces SplitProjector(const Projector& projector, const std::vector<Vector3>& points,
  const SplitParameters& parameters, int previous, ProjectionMode projection);

/// Projected texture coordinates (s, t) of a point: the CPU reference of the shader.
std::array<double, 2> ProjectTextureCoordinates(const Projector& projector, const Vector3& point);

/// Whether a point lies in the projector's frustum and depth range (clip w > 0 and every
/// normalized device coordinate in [-1, 1]): where the shader may draw the pattern.
bool InsideFrustum(const Projector& projector, const Vector3& point);

/// InsideFrustum for many points of one projector (the matrix read once); with `margin`
/// > 1, inside the frustum and depth range widened by that factor about their centre
/// (every normalized device coordinate in [-margin, margin]).
class FrustumTest
{
public:
  explicit FrustumTest(const Projector& projector, double margin = 1.0)
    : Matrix(projector.RelativeMatrix)
    , Center(projector.Center)
    , Margin(margin)
  {
  }

  bool operator()(const Vector3& point) const
  {
    const std::array<double, 16>& m = this->Matrix;
    const double x = point[0] - this->Center[0];
    const double y = point[1] - this->Center[1];
    const double z = point[2] - this->Center[2];
    const double w = m[12] * x + m[13] * y + m[14] * z + m[15];
    const auto within = [&](std::size_t row)
    {
      const double v = m[4 * row] * x + m[4 * row + 1] * y + m[4 * row + 2] * z + m[4 * row + 3];
      return std::abs(v) <= this->Margin * w;
    };
    return w > 0.0 && within(0) && within(1) && within(2);
  }

private:
  std::array<double, 16> Matrix;
  Vector3 Center;
  double Margin;
};

}

#endif
