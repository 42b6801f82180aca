#pragma once
// Geometry out: the boundary of a region of an arrangement (the faces a fill rule fills, or any
// set of faces) as closed oriented cycles of segments and arcs, the region on their left: outer
// boundaries counterclockwise, holes clockwise. Cycles do not cross or overlap; they may touch at
// a vertex. Filled by any fill rule, the cycles give the same region (winding number 0 or 1
// everywhere).
//
// Every curve keeps its exact ends (the arrangement's vertices) and its support (a line, or the
// upper or lower half of a circle); the doubles beside them are output conversions. Writing the
// cycles as `.curves` or SVG path data rounds every end to a double within a few units in its last
// place (RootPoint::approx_precise), and an arc's mid point to doubles near the middle of the arc,
// so a written region can touch itself where the exact one only comes close.
#include <functional>
#include <string>
#include <vector>

#include <arcsweep/arrangement/arrangement.hpp>
#include <arcsweep/kernel/error.hpp>

namespace arcsweep {

struct RegionCurve {
  HalfedgeId halfedge;       ///< the arrangement's half-edge, the region on its left
  VertexId source, target;   ///< exact ends: the arrangement's vertices
  const Circle* circle = nullptr;  ///< arcs: the supporting circle (owned by the arrangement); null for segments
  bool counterclockwise = false;   ///< arcs: the way round the circle from source to target
  Point source_approx, target_approx, mid_approx;  ///< doubles (the ends: approx_precise); mid: a point halfway along
};

struct RegionCycle {
  std::vector<RegionCurve> curves;  ///< in order: each ends where the next starts
  double area = 0;                  ///< signed: positive for an outer boundary, negative for a hole
  bool hole() const { return area < 0; }
};

/// The boundary of the faces `selected` picks (face 0, the unbounded face, is never in a region).
std::vector<RegionCycle> region_boundary(const Arrangement& a, const std::function<bool(FaceId)>& selected);
/// The boundaries of several disjoint regions at once, in one pass over the half-edges: group[f] is
/// the region face f belongs to (0 .. groups - 1), or kNoIndex for none (face 0, the unbounded
/// face, is never in one); element g of the result holds region g's cycles.
std::vector<std::vector<RegionCycle>> region_boundaries(const Arrangement& a, const std::vector<std::uint32_t>& group,
                                                        std::size_t groups);
/// The boundary of the filled region under a rule; an Error when !a.closed() (no winding numbers).
Result<std::vector<RegionCycle>> region_boundary(const Arrangement& a, FillRule rule);

/// The cycles as records (segments and three-point arcs, ends rounded to doubles), in cycle order.
std::vector<CurveRecord> region_records(const std::vector<RegionCycle>& cycles);
/// The cycles as SVG path data in the arrangement's coordinates ("M x y L ... A r r 0 large sweep x y ... Z").
std::string region_svg_path(const std::vector<RegionCycle>& cycles);

}  // namespace arcsweep
