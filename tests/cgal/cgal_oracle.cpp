// The only translation unit that includes CGAL's arrangement headers.
#include "cgal_oracle.hpp"

#include <CGAL/Arr_circle_segment_traits_2.h>
#include <CGAL/Arrangement_with_history_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/General_polygon_set_2.h>
#include <CGAL/Gps_circle_segment_traits_2.h>

#include <array>
#include <chrono>
#include <cmath>
#include <deque>
#include <map>
#include <mpfr.h>
#include <optional>
#include <set>
#include <type_traits>

#include <arcsweep/kernel/circle.hpp>

namespace cgal_oracle {
namespace {

using Kernel = CGAL::Epeck;
using Traits = CGAL::Arr_circle_segment_traits_2<Kernel>;
using Curve = Traits::Curve_2;
using XCurve = Traits::X_monotone_curve_2;
using Arr = CGAL::Arrangement_with_history_2<Traits>;
using KPoint = Kernel::Point_2;

KPoint kp(arcsweep::Point p) { return KPoint(p.x, p.y); }  // doubles are exact in Epeck

// The GMP rational of an exact value of Epeck's (gmpxx's or Boost.Multiprecision's, as CGAL was
// configured).
mpq_srcptr mpq_of(const mpq_class& x) { return x.get_mpq_t(); }
template <class T>
auto mpq_of(const T& x) -> decltype(x.backend().data()) {
  return x.backend().data();
}

// A coordinate of CGAL's one-root points, a0 + a1 sqrt(root) over exact rationals, to a double's
// precision. CGAL's to_double adds the two terms in doubles, and they can cancel: at a crossing
// with a circle of huge radius (a nearly straight three-point arc) each is about the radius, and
// face areas summed from such points were off by 0.2 on shapes of area 50. The interval sum
// brackets the value; where it is wide, MPFR, its precision doubled until two results agree.
double coordinate(const Traits::CoordNT& v) {
  const auto [lo, hi] = CGAL::to_interval(v);
  if (hi - lo <= 0x1p-50 * std::max(std::fabs(lo), std::fabs(hi))) return lo + (hi - lo) / 2;
  const auto q = [](const Kernel::FT& x) { return mpq_of(CGAL::exact(x)); };
  double last = std::nan("");
  for (mpfr_prec_t bits = 128; bits <= 1 << 16; bits *= 2) {
    mpfr_t sum, term;
    mpfr_inits2(bits, sum, term, static_cast<mpfr_ptr>(nullptr));
    mpfr_set_q(sum, q(v.a0()), MPFR_RNDN);
    if (v.is_extended()) {
      mpfr_set_q(term, q(v.root()), MPFR_RNDN);
      mpfr_sqrt(term, term, MPFR_RNDN);
      mpfr_mul_q(term, term, q(v.a1()), MPFR_RNDN);
      mpfr_add(sum, sum, term, MPFR_RNDN);
    }
    const double d = mpfr_get_d(sum, MPFR_RNDN);
    mpfr_clears(sum, term, static_cast<mpfr_ptr>(nullptr));
    if (d == last) return d;
    last = d;
  }
  return last;
}

double theta_minus_sin(double t) {
  if (std::fabs(t) > 0.25) return t - std::sin(t);
  const double t2 = t * t;
  return t * t2 * (1.0 / 6 - t2 * (1.0 / 120 - t2 * (1.0 / 5040 - t2 * (1.0 / 362880 - t2 / 39916800))));
}

// The same area formula as arcsweep's area_term, written over CGAL's types: chord shoelace term
// relative to o plus the signed circular segment.
double area_term(Arr::Halfedge_const_handle h, double ox, double oy) {
  const double ux = coordinate(h->source()->point().x()), uy = coordinate(h->source()->point().y());
  const double vx = coordinate(h->target()->point().x()), vy = coordinate(h->target()->point().y());
  const double chord = 0.5 * ((ux - ox) * (vy - oy) - (uy - oy) * (vx - ox));
  const XCurve& c = h->curve();
  if (c.is_linear()) return chord;
  const auto& circle = c.supporting_circle();
  const double cx = CGAL::to_double(circle.center().x()), cy = CGAL::to_double(circle.center().y());
  const double r2 = CGAL::to_double(circle.squared_radius());
  const double ax = ux - cx, ay = uy - cy, bx = vx - cx, by = vy - cy;
  const double theta = std::atan2(std::fabs(ax * by - ay * bx), ax * bx + ay * by);
  // The x-monotone curve runs from its source with orientation(); the half-edge may run against it.
  const bool along = (h->direction() == CGAL::ARR_LEFT_TO_RIGHT) == c.is_directed_right();
  const bool ccw = (c.orientation() == CGAL::COUNTERCLOCKWISE) == along;
  const double segment = 0.5 * r2 * theta_minus_sin(theta);
  return chord + (ccw ? segment : -segment);
}

// Whether input curve `cv` runs left to right along the x-monotone curve `xc` (which lies on it).
bool rightward(const Curve& cv, const XCurve& xc) {
  if (cv.is_linear()) return Traits().compare_xy_2_object()(cv.source(), cv.target()) == CGAL::SMALLER;
  // xc lies on the upper half of the circle when, directed right, it turns clockwise.
  const bool xc_ccw_when_right = (xc.orientation() == CGAL::COUNTERCLOCKWISE) == xc.is_directed_right();
  const bool upper = !xc_ccw_when_right;
  const bool ccw = cv.orientation() == CGAL::COUNTERCLOCKWISE;
  return upper ? !ccw : ccw;
}

// Records as CGAL curves, skipping the degenerate records arcsweep skips (a zero-length segment,
// an arc whose three points coincide, a circle of radius 0); an arc whose points are collinear is
// the segment between its ends, as arcsweep takes it.
void append_curves(const std::vector<arcsweep::CurveRecord>& records, std::vector<Curve>& out) {
  for (const arcsweep::CurveRecord& r : records) {
    if (const auto* s = std::get_if<arcsweep::Segment>(&r)) {
      if (!s->is_degenerate()) out.emplace_back(Kernel::Segment_2(kp(s->source), kp(s->target)));
    } else if (const auto* a = std::get_if<arcsweep::ArcRecord>(&r)) {
      switch (arcsweep::classify(*a)) {
        case arcsweep::ArcKind::Arc: out.emplace_back(kp(a->source), kp(a->mid), kp(a->target)); break;
        case arcsweep::ArcKind::Segment: out.emplace_back(Kernel::Segment_2(kp(a->source), kp(a->target))); break;
        default: break;
      }
    } else {
      const auto& c = std::get<arcsweep::CircleRecord>(r);
      if (c.radius != 0) {
        const Kernel::FT rad(c.radius);
        out.emplace_back(Kernel::Circle_2(kp(c.centre), rad * rad, CGAL::COUNTERCLOCKWISE));
      }
    }
  }
}

using Windings = std::array<int, 2>;

// The bounded faces of an arrangement of the curves of one or two operands (operand_of(curve): 0
// or 1, for each originating curve), each with its winding number under each operand and its area.
// Walking from the unbounded face (winding 0) across an edge changes an operand's winding by the
// crossing number of that operand's curves along the edge. nullopt when some operand's curve ends
// do not pair up at some vertex: its winding numbers are then not defined.
template <class OperandOf>
std::optional<std::vector<WindingFace>> walk_faces(const Arr& arr, OperandOf operand_of) {
  // Crossing numbers of every edge (the half-edge directed left to right), and the balance of
  // curve ends at every vertex, per operand.
  std::map<Arr::Halfedge_const_handle, Windings> crossing;
  std::map<Arr::Vertex_const_handle, Windings> balance;
  for (auto e = arr.edges_begin(); e != arr.edges_end(); ++e) {
    const Arr::Halfedge_const_handle h = e->direction() == CGAL::ARR_LEFT_TO_RIGHT ? Arr::Halfedge_const_handle(e) : e->twin();
    Windings c{};
    for (auto oc = arr.originating_curves_begin(h); oc != arr.originating_curves_end(h); ++oc) {
      const std::size_t k = operand_of(*oc);
      const bool right = rightward(*oc, h->curve());
      c[k] += right ? 1 : -1;
      balance[right ? h->target() : h->source()][k] += 1;
      balance[right ? h->source() : h->target()][k] -= 1;
    }
    crossing[h] = c;
  }
  for (const auto& [v, b] : balance)
    if (b != Windings{}) return std::nullopt;

  std::vector<WindingFace> faces;
  std::map<Arr::Face_const_handle, Windings> winding;
  std::deque<Arr::Face_const_handle> queue{arr.unbounded_face()};
  winding[arr.unbounded_face()] = Windings{};
  while (!queue.empty()) {
    const Arr::Face_const_handle f = queue.front();
    queue.pop_front();
    const Windings w = winding[f];
    std::vector<Arr::Ccb_halfedge_const_circulator> ccbs;
    if (!f->is_unbounded()) ccbs.push_back(f->outer_ccb());
    for (auto hole = f->inner_ccbs_begin(); hole != f->inner_ccbs_end(); ++hole) ccbs.push_back(*hole);
    double area = 0;
    for (const auto& start : ccbs) {
      const double ox = CGAL::to_double(start->source()->point().x()), oy = CGAL::to_double(start->source()->point().y());
      auto h = start;
      do {
        area += area_term(h, ox, oy);
        const bool l2r = h->direction() == CGAL::ARR_LEFT_TO_RIGHT;
        const Windings& c = l2r ? crossing[Arr::Halfedge_const_handle(h)] : crossing[h->twin()];
        const Arr::Face_const_handle g = h->twin()->face();
        if (winding.find(g) == winding.end()) {
          Windings& wg = winding[g];
          for (std::size_t k = 0; k < wg.size(); ++k) wg[k] = l2r ? w[k] - c[k] : w[k] + c[k];
          queue.push_back(g);
        }
      } while (++h != start);
    }
    if (!f->is_unbounded()) faces.push_back({w[0], w[1], area});
  }
  return faces;
}

}  // namespace

Result arrange(const std::vector<arcsweep::CurveRecord>& records, bool areas) {
  std::vector<Curve> curves;
  append_curves(records, curves);
  Arr arr;
  const auto t0 = std::chrono::steady_clock::now();
  CGAL::insert(arr, curves.begin(), curves.end());
  const auto t1 = std::chrono::steady_clock::now();
  Result out;
  out.build_seconds = std::chrono::duration<double>(t1 - t0).count();
  out.vertices = arr.number_of_vertices();
  out.edges = arr.number_of_edges();
  out.faces = arr.number_of_faces();
  if (!areas) return out;

  const auto faces = walk_faces(arr, [](const Curve&) { return std::size_t{0}; });
  out.closed = faces.has_value();
  if (!out.closed) return out;
  double evenodd = 0, nonzero = 0;
  for (const WindingFace& f : *faces) {
    if (f.a % 2 != 0) evenodd += f.area;
    if (f.a != 0) nonzero += f.area;
  }
  out.area_evenodd = evenodd;
  out.area_nonzero = nonzero;
  return out;
}

std::optional<std::vector<WindingFace>> winding_faces(const std::vector<arcsweep::CurveRecord>& a,
                                                      const std::vector<arcsweep::CurveRecord>& b) {
  std::vector<Curve> curves_a, curves_b;
  append_curves(a, curves_a);
  append_curves(b, curves_b);
  // A's curves first, then B's into the same arrangement (both aggregated insertions); the curves
  // the arrangement holds after the first are A's, whichever order it keeps them in.
  Arr arr;
  CGAL::insert(arr, curves_a.begin(), curves_a.end());
  std::set<const Curve*> of_a;
  for (auto c = arr.curves_begin(); c != arr.curves_end(); ++c) of_a.insert(&static_cast<const Curve&>(*c));
  CGAL::insert(arr, curves_b.begin(), curves_b.end());
  if (of_a.size() != curves_a.size() || arr.number_of_curves() != curves_a.size() + curves_b.size()) return std::nullopt;
  return walk_faces(arr, [&](const Curve& c) { return of_a.count(&c) ? std::size_t{0} : std::size_t{1}; });
}

BooleanAreas boolean_areas_by_winding(const std::vector<WindingFace>& faces, arcsweep::FillRule rule_a, arcsweep::FillRule rule_b) {
  BooleanAreas out;
  for (const WindingFace& f : faces) {
    const bool in_a = arcsweep::is_filled(rule_a, f.a), in_b = arcsweep::is_filled(rule_b, f.b);
    if (in_a) out.a += f.area;
    if (in_b) out.b += f.area;
    if (in_a || in_b) out.union_ += f.area;
    if (in_a && in_b) out.intersection += f.area;
    if (in_a && !in_b) out.difference += f.area;
    if (in_a != in_b) out.symmetric_difference += f.area;
  }
  return out;
}

std::optional<BooleanAreas> boolean_areas_by_winding(const std::vector<arcsweep::CurveRecord>& a, arcsweep::FillRule rule_a,
                                                     const std::vector<arcsweep::CurveRecord>& b, arcsweep::FillRule rule_b) {
  const auto faces = winding_faces(a, b);
  if (!faces) return std::nullopt;
  return boolean_areas_by_winding(*faces, rule_a, rule_b);
}

namespace {

using GpsTraits = CGAL::Gps_circle_segment_traits_2<Kernel>;
using PolygonSet = CGAL::General_polygon_set_2<GpsTraits>;
using GPolygon = GpsTraits::General_polygon_2;
using GPolygonWithHoles = GpsTraits::General_polygon_with_holes_2;
using GXCurve = GpsTraits::X_monotone_curve_2;
static_assert(std::is_same_v<GpsTraits::Curve_2, Curve>);  // the traits derive from Traits

// Twice the signed area of a closed sequence of x-monotone curves (chords about o plus circular
// segments), in doubles.
double twice_area(const GPolygon& p) {
  if (p.size() == 0) return 0;
  const double ox = coordinate(p.curves_begin()->source().x()), oy = coordinate(p.curves_begin()->source().y());
  double sum = 0;
  for (auto c = p.curves_begin(); c != p.curves_end(); ++c) {
    const double ux = coordinate(c->source().x()), uy = coordinate(c->source().y());
    const double vx = coordinate(c->target().x()), vy = coordinate(c->target().y());
    sum += (ux - ox) * (vy - oy) - (uy - oy) * (vx - ox);
    if (c->is_linear()) continue;
    const auto& k = c->supporting_circle();
    const double cx = CGAL::to_double(k.center().x()), cy = CGAL::to_double(k.center().y());
    const double r2 = CGAL::to_double(k.squared_radius());
    const double ax = ux - cx, ay = uy - cy, bx = vx - cx, by = vy - cy;
    const double theta = std::atan2(std::fabs(ax * by - ay * bx), ax * bx + ay * by);
    const double segment = r2 * theta_minus_sin(theta);  // twice the circular segment
    sum += c->orientation() == CGAL::COUNTERCLOCKWISE ? segment : -segment;
  }
  return sum;
}

double area(const PolygonSet& s) {
  std::vector<GPolygonWithHoles> parts;
  s.polygons_with_holes(std::back_inserter(parts));
  double sum = 0;
  for (const GPolygonWithHoles& p : parts) {
    sum += twice_area(p.outer_boundary());
    for (auto h = p.holes_begin(); h != p.holes_end(); ++h) sum += twice_area(*h);  // (clockwise: negative)
  }
  return sum / 2;
}

std::vector<GPolygon> polygons(const std::vector<std::vector<arcsweep::CurveRecord>>& rings) {
  std::vector<GPolygon> out;
  const GpsTraits traits;
  for (const auto& ring : rings) {
    GPolygon p;
    std::vector<Curve> curves;
    append_curves(ring, curves);
    for (const Curve& c : curves) {
      std::vector<CGAL::Object> pieces;
      traits.make_x_monotone_2_object()(c, std::back_inserter(pieces));
      for (const CGAL::Object& o : pieces) {
        GXCurve x;
        if (CGAL::assign(x, o)) p.push_back(x);
      }
    }
    if (p.orientation() == CGAL::CLOCKWISE) p.reverse_orientation();
    out.push_back(std::move(p));
  }
  return out;
}

PolygonSet operand(const std::vector<std::vector<arcsweep::CurveRecord>>& rings) {
  PolygonSet set;
  for (const GPolygon& p : polygons(rings)) set.join(p);
  return set;
}

}  // namespace

double union_area(const std::vector<std::vector<arcsweep::CurveRecord>>& rings, double* seconds) {
  const std::vector<GPolygon> p = polygons(rings);
  PolygonSet set;
  const auto t0 = std::chrono::steady_clock::now();
  set.join(p.begin(), p.end());
  *seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return area(set);
}

double operation_area(const std::vector<std::vector<arcsweep::CurveRecord>>& a,
                      const std::vector<std::vector<arcsweep::CurveRecord>>& b, int op, double* seconds) {
  const std::vector<GPolygon> pa = polygons(a), pb = polygons(b);
  PolygonSet A, B;
  A.join(pa.begin(), pa.end());
  B.join(pb.begin(), pb.end());
  PolygonSet r = A;
  const auto t0 = std::chrono::steady_clock::now();
  switch (op) {
    case 0: r.join(B); break;
    case 1: r.intersection(B); break;
    case 2: r.difference(B); break;
    default: r.symmetric_difference(B); break;
  }
  *seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return area(r);
}

BooleanAreas boolean_areas(const std::vector<std::vector<arcsweep::CurveRecord>>& a,
                           const std::vector<std::vector<arcsweep::CurveRecord>>& b) {
  const PolygonSet A = operand(a), B = operand(b);
  BooleanAreas out;
  out.a = area(A);
  out.b = area(B);
  PolygonSet u = A, i = A, d = A, x = A;
  u.join(B);
  i.intersection(B);
  d.difference(B);
  x.symmetric_difference(B);
  out.union_ = area(u);
  out.intersection = area(i);
  out.difference = area(d);
  out.symmetric_difference = area(x);
  return out;
}

}  // namespace cgal_oracle
