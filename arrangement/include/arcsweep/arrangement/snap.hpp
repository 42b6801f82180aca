#pragma once
// Snap rounding of a region's boundary to a grid (Hobby, "Practical segment intersection with
// finite precision output", 1999; Guibas and Marimont, "Rounding arrangements dynamically", 1998).
//
// Writing an exact boundary to doubles rounds each vertex on its own, which can make two edges
// cross that did not (docs/boolean.md, "Written output is rounded"). Snap rounding rounds them
// together: the plane is cut into pixels of side `grid` centred on the grid points (i*grid,
// j*grid), half-open so that every point lies in exactly one; a pixel holding a vertex of the
// boundary is hot; every edge is replaced by the polyline through the centres of the hot pixels it
// meets, in the order it meets them. Then no two output edges cross: they may share grid points
// and run along each other, never cross between grid points. Each output point is within half a
// pixel's diagonal of the exact boundary, a face thinner than a pixel may collapse, and every face
// of the output has the winding number of some face of the input (0 or 1 for a region boundary).
//
// Every decision is exact: which pixel holds a vertex (rational coordinates against the pixel's
// sides) and which hot pixels an edge meets. The grid points are exact in grid units (integers);
// the output doubles are i*grid rounded once, so the guarantee holds exactly for a grid step that
// is a power of two, and to that one rounding for others.
//
// Segments only: snap rounding is defined for segments. A boundary with arcs is flattened first:
// every arc becomes the chords through points (doubles) within a quarter grid step of it, ends
// rounded to doubles; those segments are arranged again exactly, the faces of positive winding
// kept (where flattening made two chords cross, a sliver may have winding 2 or -1), and that
// boundary is snap rounded. Each output point is then within a quarter grid step plus half a
// pixel's diagonal (and the rounding of an end) of the exact boundary.
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include <arcsweep/arrangement/arrangement.hpp>
#include <arcsweep/kernel/error.hpp>

namespace arcsweep {

struct BooleanResult;  // <arcsweep/arrangement/boolean.hpp>

struct SnappedCycle {
  std::vector<Point> points;  ///< grid points, in order, the region on the left; the last joins the first
  double area = 0;            ///< signed: positive for an outer boundary, negative for a hole
  bool hole() const { return area < 0; }
};

struct SnappedRegion {
  double grid = 0;
  std::vector<SnappedCycle> cycles;
  double area = 0;             ///< of all cycles: exact in grid units, times grid^2, rounded once
  std::size_t hot_pixels = 0;  ///< pixels holding a vertex of the boundary that was snapped
  bool flattened = false;      ///< the boundary had arcs and was flattened first
};

/// Snap rounds the boundary of the faces `selected` picks to the grid of step `grid` (> 0,
/// finite). Cycles that collapse to nothing (a face thinner than a pixel) are dropped; back-and-
/// forth spikes that snapping leaves are removed. An Error for a bad grid step or one too fine
/// for the coordinates (more than 2^50 steps from the origin).
Result<SnappedRegion> snap_round(const Arrangement& a, const std::function<bool(FaceId)>& selected, double grid);
/// The same for a boolean result's region.
Result<SnappedRegion> snap_round(const BooleanResult& r, double grid);

/// The cycles as segment records, in cycle order.
std::vector<CurveRecord> snapped_records(const SnappedRegion& s);
/// The cycles as SVG path data ("M x y L ... Z").
std::string snapped_svg_path(const SnappedRegion& s);

}  // namespace arcsweep
