#pragma once
// The filled region of an arrangement, under a fill rule, cut into pseudo-trapezoids: pieces with
// a vertical left and right side (possibly of length zero), one x-monotone curve (segment or arc)
// on top and one at the bottom. For straight edges, also triangles.
//
//   decompose(arrangement, rule) -> Decomposition
//
// How (docs/decompose.md has the pictures): a second sweep over the vertices of the arrangement
// in xy order, purely combinatorial. Only *boundary* edges take part (a filled face on one side,
// an unfilled one on the other): edges between two filled faces do not cut the region. The status
// line is a list of boundary edges bottom to top; between two consecutive ones lies a gap, filled
// or not. At each vertex on the boundary a vertical wall goes up and down to the neighbouring
// boundary edges: the gaps it touches close (a pseudo-trapezoid each, when filled and wider than
// zero) and new gaps open. Where the curve on one side of a gap goes on through the vertex on the
// same line or circle, the gap is not closed (merging; DecomposeOptions::merge).
//
// The seed study casts rays only from "pointy" vertices (where the boundary turns back in x) to
// make the region x-monotone, then splits each monotone piece at its other vertices; the count of
// those monotone pieces is reported as well (monotone_pieces).
//
// Exactness: walls stand at vertex x-coordinates and end on arrangement edges; a piece is exactly
// (left vertex, right vertex, bottom curve, top curve). Corners are materialised only on output
// (corners(), as doubles). A corner on an arc at a one-root x is a nested radical, so it is kept
// implicit rather than as a RootPoint.
#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include <arcsweep/arrangement/arrangement.hpp>
#include <arcsweep/kernel/error.hpp>
#include <arcsweep/kernel/progress.hpp>

namespace arcsweep {

struct Trapezoid {
  VertexId left, right;       ///< the walls stand at x(left) < x(right)
  EdgeId bottom, top;         ///< the bottom and top curves: their edges at the left wall
  EdgeId bottom_end, top_end; ///< ... and at the right wall (same line or circle half)
  std::uint32_t monotone_piece = 0;  ///< its x-monotone piece (0 .. monotone_pieces - 1), left to right in it
};

struct DecomposeOptions {
  /// Let a piece run on through vertices where its top or bottom curve goes on along the same
  /// support (fewer pieces; without it there is one piece per wall-to-wall slab).
  bool merge = true;
  /// Progress (kernel/progress.hpp). decompose(): one stage, "decompose" (the vertices ranked, the
  /// edges classified, the vertices swept). triangulate(records, ...): "pieces" (by record),
  /// "sort" (one step), "sweep" (the subcurves' ends passed; most of the time), "triangles" (one
  /// step, when the curves are closed). Empty (the default): no reports.
  ProgressFn progress;
};

struct Decomposition {
  FillRule rule = FillRule::NonZero;
  std::vector<Trapezoid> trapezoids;
  std::size_t monotone_pieces = 0;  ///< x-monotone pieces with walls only at pointy vertices
  std::size_t boundary_edges = 0;   ///< edges between a filled and an unfilled face
  std::size_t walls = 0;            ///< vertices on the boundary (each casts a wall up and down)
  /// Per vertex of the arrangement (they are numbered in xy order): how many distinct vertex
  /// x-coordinates lie left of it. Two vertices have the same x exactly when their ranks are
  /// equal, so the walls' comparisons after the sweep are lookups (triangulate reads them; it
  /// computes them itself when this does not match the arrangement).
  std::vector<std::uint32_t> x_rank;
};

/// Decomposes the filled region of a closed arrangement; an error when !a.closed() (no winding
/// numbers, so no filled region).
Result<Decomposition> decompose(const Arrangement& a, FillRule rule, const DecomposeOptions& options = {});

/// Corner k of a piece (0 bottom-left, 1 bottom-right, 2 top-right, 3 top-left): the edge it lies
/// on and the vertex whose wall it is on.
inline EdgeId corner_edge(const Trapezoid& t, int k) {
  return k == 0 ? t.bottom : k == 1 ? t.bottom_end : k == 2 ? t.top_end : t.top;
}
inline VertexId corner_wall(const Trapezoid& t, int k) { return k == 0 || k == 3 ? t.left : t.right; }

/// A piece's corners as doubles (output conversion), in corner order. A corner where a wall meets
/// a vertex is that vertex's point.
std::array<Point, 4> corners(const Arrangement& a, const Trapezoid& t);
/// Corner k of a piece as an exact point:
/// the vertex where a wall meets one; on a segment, the point of its line at the wall's x (rational
/// or one-root, lazy); on an arc at a rational x, a one-root point. nullopt only for an arc at a
/// one-root x, where the corner is a nested radical (still exactly defined by wall and curve).
std::optional<RootPoint> corner_point(const Arrangement& a, const Trapezoid& t, int k);
/// The area of a piece: the exact value (its exact corners, the circular segments of arc sides)
/// rounded to the nearest double, like the face areas.
double area(const Arrangement& a, const Trapezoid& t);
/// The exact sum of the pieces' areas, rounded once (equal to the faces' filled area).
double total_area(const Arrangement& a, const Decomposition& d);
/// Whether the piece's top and bottom are both segments.
bool is_straight(const Arrangement& a, const Trapezoid& t);

/// Triangles of a decomposition whose pieces are all straight, counterclockwise (y up), corners
/// shared through one vertex array (a corner is keyed by the vertex it is, or by its wall and the
/// side of the wall it lies on).
///  * Monotone (default): each x-monotone piece (its trapezoids' chains) triangulated by the
///    monotone-polygon stack algorithm with exact orientations: n - 2 triangles for n corners.
///    A piece with a corner whose coordinates are not rational (an arc crossing a boundary segment
///    at a corner) falls back to the trapezoid rule.
///  * Trapezoids: each piece as two triangles, or one where a wall has length zero.
enum class TriangleMethod { Monotone, Trapezoids };
struct Triangulation {
  std::vector<Point> vertices;
  std::vector<std::array<std::uint32_t, 3>> triangles;
  std::size_t fallback_pieces = 0;  ///< monotone pieces triangulated by the trapezoid rule instead
};
/// An Error (Kind::Unsupported, naming the first such trapezoid) when a piece has an arc side.
Result<Triangulation> triangulate(const Arrangement& a, const Decomposition& d,
                                  TriangleMethod method = TriangleMethod::Monotone);
/// The area of the triangles as they are (their corners rounded to doubles), summed in doubles: a
/// check of the output, not the region's area (that is total_area(a, d) or filled_area, exact
/// values rounded once).
double total_area(const Triangulation& t);

/// Triangles of the filled region of closed curves under a fill rule, from the records directly:
/// the decomposition is done during the arrangement's own sweep (the status line gives each edge's
/// winding numbers as it opens), with no half-edges or faces made. The same triangles, corners and
/// order as triangulate(build_arrangement(records), decompose(...).value(), method); an error
/// when the curves are not closed or a piece of the filled region has an arc side.
Result<Triangulation> triangulate(const std::vector<CurveRecord>& records, FillRule rule,
                                  TriangleMethod method = TriangleMethod::Monotone,
                                  const DecomposeOptions& options = {});

}  // namespace arcsweep
