// The boundary of a region as oriented cycles (region.hpp).
#include <arcsweep/arrangement/region.hpp>

#include <cmath>

#include "certified_area.hpp"
#include "region_areas.hpp"
#include "shortest.hpp"

namespace arcsweep {
namespace {

// Whether half-edge h bounds region g: its left face is in g and its right face is not.
struct Boundary {
  const Arrangement& a;
  const std::vector<std::uint32_t>& group;  // per face: its region, or kNoIndex
  std::uint32_t of(HalfedgeId h) const {  // (the unbounded face is in no region)
    const std::uint32_t f = a.halfedge(h).face.index;
    return f == 0 ? kNoIndex : group[f];
  }
  bool operator()(HalfedgeId h, std::uint32_t g) const { return of(h) == g && of(Arrangement::twin(h)) != g; }
};

// The vertices' doubles for output (RootPoint::approx_precise), each found once: a boundary
// vertex ends one curve and starts the next, and its doubles may take exact arithmetic.
class VertexDoubles {
 public:
  explicit VertexDoubles(const Arrangement& a) : a_(a), known_(a.number_of_vertices(), 0), at_(a.number_of_vertices()) {}
  Point operator()(VertexId v) {
    if (!known_[v.index]) at_[v.index] = a_.vertex(v).point.approx_precise(), known_[v.index] = 1;
    return at_[v.index];
  }

 private:
  const Arrangement& a_;
  std::vector<char> known_;
  std::vector<Point> at_;
};

RegionCurve make_curve(const Arrangement& a, HalfedgeId h, VertexDoubles& doubles) {
  RegionCurve c;
  c.halfedge = h;
  c.source = a.origin(h);
  c.target = a.target(h);
  c.source_approx = doubles(c.source);
  c.target_approx = doubles(c.target);
  const Arrangement::Support& s = a.support(a.edge(Arrangement::edge_of(h)).support);
  if (!s.is_arc()) {
    c.mid_approx = {(c.source_approx.x + c.target_approx.x) / 2, (c.source_approx.y + c.target_approx.y) / 2};
    return c;
  }
  c.circle = s.circle();
  const bool left_to_right = Arrangement::is_left_to_right(h);
  // Left to right along the upper half runs clockwise, along the lower half counterclockwise.
  c.counterclockwise = s.upper() != left_to_right;
  const double cx = c.circle->cx_approx().mid(), cy = c.circle->cy_approx().mid();
  const double r = std::sqrt(c.circle->r2_approx().mid());
  // The middle of an x-monotone piece (at most a half circle) lies on the chord's perpendicular
  // bisector, on the arc's side. On a short piece it is the chord's middle moved out by the
  // sagitta: from the centre, the error of the chord's direction (the ends' rounding over the
  // chord's length) times the radius would put it off the arc by more than the chord once the
  // chord is below about sqrt(radius * ulp), and the written arc would go round the long way. On a
  // longer piece it is the centre moved out by the radius, with no angles: a half circle's middle
  // above or below an exact centre comes out exact.
  const Point p = c.source_approx, q = c.target_approx;
  const double chord = std::hypot(q.x - p.x, q.y - p.y);
  if (chord == 0) {  // (ends rounded to one point)
    c.mid_approx = p;
    return c;
  }
  double nx = -(q.y - p.y) / chord, ny = (q.x - p.x) / chord;
  const double half = chord / 2;
  if (half < r / 2) {
    // The arc's side is away from the centre, which lies at least r sqrt(3) / 2 from the chord's
    // middle (where the ends' x may differ by a rounding only, near the circle's leftmost point).
    const Point m{(p.x + q.x) / 2, (p.y + q.y) / 2};
    if (nx * (m.x - cx) + ny * (m.y - cy) < 0) nx = -nx, ny = -ny;
    const double sagitta = half * half / (r + std::sqrt(r * r - half * half));
    c.mid_approx = {m.x + sagitta * nx, m.y + sagitta * ny};
  } else {
    // Above the chord on an upper half, below on a lower one (the ends' x differ by r / 2 at least).
    if ((ny > 0) != s.upper()) nx = -nx, ny = -ny;
    c.mid_approx = {cx + r * nx, cy + r * ny};
  }
  return c;
}

using detail::shortest;

}  // namespace

namespace detail {

std::vector<std::vector<RegionCycle>> region_boundaries_and_areas(const Arrangement& a, const std::vector<std::uint32_t>& group,
                                                                  std::size_t groups, std::vector<double>* areas) {
  const Boundary boundary{a, group};
  std::vector<char> used(a.number_of_halfedges(), 0);
  VertexDoubles doubles(a);
  std::vector<RegionCycle> cycles;
  std::vector<std::uint32_t> group_of;
  for (std::uint32_t i = 0; i < a.number_of_halfedges(); ++i) {
    const HalfedgeId start(i);
    const std::uint32_t g = boundary.of(start);
    if (used[i] || g == kNoIndex || !boundary(start, g)) continue;
    RegionCycle cycle;
    HalfedgeId h = start;
    do {
      used[h.index] = 1;
      cycle.curves.push_back(make_curve(a, h, doubles));
      // The next boundary half-edge leaving h's target with the region on its left: follow the
      // face cycle, and where it enters the region's inside (an edge between two of its faces),
      // turn around the vertex through the region's faces until the boundary comes back.
      HalfedgeId n = a.halfedge(h).next;
      while (!boundary(n, g)) n = a.halfedge(Arrangement::twin(n)).next;
      h = n;
    } while (h != start);
    cycles.push_back(std::move(cycle));
    group_of.push_back(g);
  }
  // Signed areas: each cycle's exact value rounded, and each region's (the exact sum of its
  // cycles, rounded once: not the sum of their rounded areas).
  VertexWords words(a);
  std::vector<double> cycle_area(cycles.size()), group_area(groups);
  certified_cycle_areas(
      cycles.size(),
      [&](std::size_t k, const AreaSideSink& sink) {
        for (const RegionCurve& c : cycles[k].curves) sink(halfedge_side(a, c.halfedge));
      },
      group_of, groups, &words, cycle_area.data(), group_area.data());
  std::vector<std::vector<RegionCycle>> out(groups);
  for (std::size_t k = 0; k < cycles.size(); ++k) {
    cycles[k].area = cycle_area[k];
    out[group_of[k]].push_back(std::move(cycles[k]));
  }
  if (areas) *areas = std::move(group_area);
  return out;
}

}  // namespace detail

std::vector<std::vector<RegionCycle>> region_boundaries(const Arrangement& a, const std::vector<std::uint32_t>& group,
                                                        std::size_t groups) {
  return detail::region_boundaries_and_areas(a, group, groups, nullptr);
}

std::vector<RegionCycle> region_boundary(const Arrangement& a, const std::function<bool(FaceId)>& selected) {
  std::vector<std::uint32_t> group(a.number_of_faces(), kNoIndex);
  for (std::uint32_t f = 1; f < a.number_of_faces(); ++f)
    if (selected(FaceId(f))) group[f] = 0;
  return std::move(region_boundaries(a, group, 1).front());
}

Result<std::vector<RegionCycle>> region_boundary(const Arrangement& a, FillRule rule) {
  if (!a.closed())
    return Error{Error::Kind::Value, "the curves do not form closed paths, so no region is filled", "", 0};
  return region_boundary(a, [&](FaceId f) { return is_filled(rule, a.face(f).winding); });
}

std::vector<CurveRecord> region_records(const std::vector<RegionCycle>& cycles) {
  std::vector<CurveRecord> out;
  for (const RegionCycle& cycle : cycles)
    for (const RegionCurve& c : cycle.curves) {
      if (c.circle) out.push_back(ArcRecord{c.source_approx, c.mid_approx, c.target_approx});
      else out.push_back(Segment{c.source_approx, c.target_approx});
    }
  return out;
}

std::string region_svg_path(const std::vector<RegionCycle>& cycles) {
  std::string d;
  for (const RegionCycle& cycle : cycles) {
    const Point p = cycle.curves.front().source_approx;
    d += (d.empty() ? "M " : " M ") + shortest(p.x) + " " + shortest(p.y);
    for (const RegionCurve& c : cycle.curves) {
      const Point q = c.target_approx;
      if (!c.circle) {
        d += " L " + shortest(q.x) + " " + shortest(q.y);
        continue;
      }
      const std::string r = shortest(std::sqrt(c.circle->r2_approx().mid()));
      // x-monotone pieces are at most half a circle: the small arc. SVG's sweep flag 1 is the
      // positive-angle direction, counterclockwise in these (y-up) coordinates.
      d += " A " + r + " " + r + " 0 0 " + (c.counterclockwise ? "1 " : "0 ") + shortest(q.x) + " " + shortest(q.y);
    }
    d += " Z";
  }
  return d;
}

}  // namespace arcsweep
