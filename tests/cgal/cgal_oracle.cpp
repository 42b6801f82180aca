// The only translation unit that includes CGAL's arrangement headers.
#include "cgal_oracle.hpp"

#include <CGAL/Arr_circle_segment_traits_2.h>
#include <CGAL/Arrangement_with_history_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/General_polygon_set_2.h>
#include <CGAL/Gps_circle_segment_traits_2.h>

#include <chrono>
#include <cmath>
#include <deque>
#include <map>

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

double theta_minus_sin(double t) {
  if (std::fabs(t) > 0.25) return t - std::sin(t);
  const double t2 = t * t;
  return t * t2 * (1.0 / 6 - t2 * (1.0 / 120 - t2 * (1.0 / 5040 - t2 * (1.0 / 362880 - t2 / 39916800))));
}

// The same area formula as arcsweep's area_term, written over CGAL's types: chord shoelace term
// relative to o plus the signed circular segment.
double area_term(Arr::Halfedge_const_handle h, double ox, double oy) {
  const double ux = CGAL::to_double(h->source()->point().x()), uy = CGAL::to_double(h->source()->point().y());
  const double vx = CGAL::to_double(h->target()->point().x()), vy = CGAL::to_double(h->target()->point().y());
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

}  // namespace

Result arrange(const std::vector<arcsweep::CurveRecord>& records, bool areas) {
  std::vector<Curve> curves;
  for (const arcsweep::CurveRecord& r : records) {
    if (const auto* s = std::get_if<arcsweep::Segment>(&r)) {
      if (!s->is_degenerate()) curves.emplace_back(Kernel::Segment_2(kp(s->source), kp(s->target)));
    } else if (const auto* a = std::get_if<arcsweep::ArcRecord>(&r)) {
      switch (arcsweep::classify(*a)) {
        case arcsweep::ArcKind::Arc: curves.emplace_back(kp(a->source), kp(a->mid), kp(a->target)); break;
        case arcsweep::ArcKind::Segment: curves.emplace_back(Kernel::Segment_2(kp(a->source), kp(a->target))); break;
        default: break;
      }
    } else {
      const auto& c = std::get<arcsweep::CircleRecord>(r);
      if (c.radius != 0) {
        const Kernel::FT rad(c.radius);
        curves.emplace_back(Kernel::Circle_2(kp(c.centre), rad * rad, CGAL::COUNTERCLOCKWISE));
      }
    }
  }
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

  // Crossing number of every edge (the half-edge directed left to right), and the balance of
  // curve ends at every vertex.
  std::map<Arr::Halfedge_const_handle, int> crossing;
  std::map<Arr::Vertex_const_handle, int> balance;
  for (auto e = arr.edges_begin(); e != arr.edges_end(); ++e) {
    const Arr::Halfedge_const_handle h = e->direction() == CGAL::ARR_LEFT_TO_RIGHT ? Arr::Halfedge_const_handle(e) : e->twin();
    int c = 0;
    for (auto oc = arr.originating_curves_begin(h); oc != arr.originating_curves_end(h); ++oc) {
      const bool right = rightward(*oc, h->curve());
      c += right ? 1 : -1;
      balance[right ? h->target() : h->source()] += 1;
      balance[right ? h->source() : h->target()] -= 1;
    }
    crossing[h] = c;
  }
  out.closed = true;
  for (const auto& [v, b] : balance) out.closed = out.closed && b == 0;
  if (!out.closed) return out;

  std::map<Arr::Face_const_handle, int> winding;
  std::deque<Arr::Face_const_handle> queue{arr.unbounded_face()};
  winding[arr.unbounded_face()] = 0;
  double evenodd = 0, nonzero = 0;
  while (!queue.empty()) {
    const Arr::Face_const_handle f = queue.front();
    queue.pop_front();
    const int w = winding[f];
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
        const int c = l2r ? crossing[Arr::Halfedge_const_handle(h)] : crossing[h->twin()];
        const Arr::Face_const_handle g = h->twin()->face();
        if (winding.find(g) == winding.end()) {
          winding[g] = l2r ? w - c : w + c;
          queue.push_back(g);
        }
      } while (++h != start);
    }
    if (!f->is_unbounded()) {
      if (w % 2 != 0) evenodd += area;
      if (w != 0) nonzero += area;
    }
  }
  out.area_evenodd = evenodd;
  out.area_nonzero = nonzero;
  return out;
}

namespace {

using GpsTraits = CGAL::Gps_circle_segment_traits_2<Kernel>;
using PolygonSet = CGAL::General_polygon_set_2<GpsTraits>;
using GPolygon = GpsTraits::General_polygon_2;
using GPolygonWithHoles = GpsTraits::General_polygon_with_holes_2;
using GCurve = GpsTraits::Curve_2;
using GXCurve = GpsTraits::X_monotone_curve_2;

// Twice the signed area of a closed sequence of x-monotone curves (chords about o plus circular
// segments), in doubles.
double twice_area(const GPolygon& p) {
  if (p.size() == 0) return 0;
  const double ox = CGAL::to_double(p.curves_begin()->source().x()), oy = CGAL::to_double(p.curves_begin()->source().y());
  double sum = 0;
  for (auto c = p.curves_begin(); c != p.curves_end(); ++c) {
    const double ux = CGAL::to_double(c->source().x()), uy = CGAL::to_double(c->source().y());
    const double vx = CGAL::to_double(c->target().x()), vy = CGAL::to_double(c->target().y());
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
    for (const arcsweep::CurveRecord& r : ring) {
      std::vector<CGAL::Object> pieces;
      if (const auto* s = std::get_if<arcsweep::Segment>(&r)) {
        if (s->is_degenerate()) continue;
        traits.make_x_monotone_2_object()(GCurve(kp(s->source), kp(s->target)), std::back_inserter(pieces));
      } else if (const auto* a = std::get_if<arcsweep::ArcRecord>(&r)) {
        if (arcsweep::classify(*a) == arcsweep::ArcKind::Arc)
          traits.make_x_monotone_2_object()(GCurve(kp(a->source), kp(a->mid), kp(a->target)), std::back_inserter(pieces));
        else if (arcsweep::classify(*a) == arcsweep::ArcKind::Segment)
          traits.make_x_monotone_2_object()(GCurve(kp(a->source), kp(a->target)), std::back_inserter(pieces));
      } else {
        const auto& c = std::get<arcsweep::CircleRecord>(r);
        const Kernel::FT rad(c.radius);
        traits.make_x_monotone_2_object()(GCurve(Kernel::Circle_2(kp(c.centre), rad * rad, CGAL::COUNTERCLOCKWISE)),
                                          std::back_inserter(pieces));
      }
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
