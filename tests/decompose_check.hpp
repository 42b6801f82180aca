#pragma once
// An exact check of a decomposition, independent of the decomposition sweep: in every slab between
// two consecutive vertex x-coordinates, a vertical line at a double x strictly inside the slab is
// cut by the arrangement's edges (exact intersection points, sorted exactly); each interval
// between two consecutive cuts must be covered by exactly one piece when it lies in a filled face
// (the DCEL's face above the lower edge) and by none otherwise. No vertex lies inside a slab, so
// one line per slab sees the whole structure: pieces lie in filled faces, do not overlap, and
// cover the filled region. Used by the tests and the fuzz target (small inputs: O(slabs x edges)).
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <arcsweep/arrangement/arrangement.hpp>
#include <arcsweep/arrangement/decompose.hpp>
#include <arcsweep/kernel/constructions.hpp>
#include <arcsweep/kernel/predicates.hpp>

namespace decompose_check {

struct SlabReport {
  int slabs = 0;    ///< slabs checked
  int skipped = 0;  ///< slabs too thin for a double strictly inside
  std::vector<std::string> problems;
};

inline SlabReport check_slabs(const arcsweep::Arrangement& a, const arcsweep::Decomposition& d) {
  using namespace arcsweep;
  SlabReport rep;
  const std::size_t nv = a.number_of_vertices(), ne = a.number_of_edges();
  if (nv == 0) {
    if (!d.trapezoids.empty()) rep.problems.push_back("pieces without vertices");
    return rep;
  }
  std::vector<RootPoint> xs;
  double ylo = 0, yhi = 0;
  for (std::size_t v = 0; v < nv; ++v) {
    xs.push_back(a.vertices()[v].point);
    const Point p = xs.back().approx();
    ylo = v ? std::min(ylo, p.y) : p.y;
    yhi = v ? std::max(yhi, p.y) : p.y;
  }
  for (std::size_t s = 0; s < ne; ++s) {  // arcs bulge beyond their ends
    const XCurve c = a.curve(EdgeId(static_cast<std::uint32_t>(s)));
    if (c.is_arc()) {
      const double r = std::sqrt(c.circle().r2_approx().hi()), cy = c.circle().cy_approx().mid();
      ylo = std::min(ylo, cy - 2 * r);
      yhi = std::max(yhi, cy + 2 * r);
    }
  }
  const double span = yhi - ylo + 1;
  ylo -= span;
  yhi += span;
  std::sort(xs.begin(), xs.end(), [](const RootPoint& p, const RootPoint& q) { return compare_x(p, q) == Comparison::Smaller; });
  xs.erase(std::unique(xs.begin(), xs.end(), [](const RootPoint& p, const RootPoint& q) { return compare_x(p, q) == Comparison::Equal; }),
           xs.end());
  std::vector<XCurve> curves;
  for (std::size_t e = 0; e < ne; ++e) curves.push_back(a.curve(EdgeId(static_cast<std::uint32_t>(e))));
  const auto inside = [](const RootPoint& l, const RootPoint& m, const RootPoint& r) {
    return compare_x(l, m) == Comparison::Smaller && compare_x(m, r) == Comparison::Smaller;
  };
  for (std::size_t k = 0; k + 1 < xs.size(); ++k) {
    const double xm = 0.5 * (xs[k].approx().x + xs[k + 1].approx().x);
    const RootPoint m(Point{xm, 0});
    if (!inside(xs[k], m, xs[k + 1])) {
      ++rep.skipped;
      continue;
    }
    ++rep.slabs;
    const XCurve wall = XCurve::segment({xm, ylo}, {xm, yhi}, Point{xm, ylo}, Point{xm, yhi}, true);
    struct Cut {
      RootPoint p;
      std::uint32_t edge;
    };
    std::vector<Cut> cuts;
    for (std::uint32_t e = 0; e < ne; ++e) {
      if (!inside(curves[e].left(), m, curves[e].right())) continue;
      const XIntersection x = intersect(wall, curves[e]);
      if (x.overlap || x.points.size() != 1) {
        rep.problems.push_back("edge " + std::to_string(e) + " does not cross the slab's line once");
        return rep;
      }
      cuts.push_back({x.points[0].point, e});
    }
    std::sort(cuts.begin(), cuts.end(), [](const Cut& p, const Cut& q) { return compare_xy(p.p, q.p) == Comparison::Smaller; });
    std::vector<int> filled(cuts.empty() ? 0 : cuts.size() - 1), cover(filled.size(), 0);
    for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
      if (compare_xy(cuts[i].p, cuts[i + 1].p) != Comparison::Smaller) {
        rep.problems.push_back("two edges meet inside a slab");
        return rep;
      }
      const FaceId above = a.halfedge(HalfedgeId(2 * cuts[i].edge)).face;
      if (above != a.halfedge(HalfedgeId(2 * cuts[i + 1].edge + 1)).face) {
        rep.problems.push_back("faces above and below an interval differ");
        return rep;
      }
      filled[i] = is_filled(d.rule, a.face(above).winding);
    }
    for (std::size_t t = 0; t < d.trapezoids.size(); ++t) {
      const Trapezoid& z = d.trapezoids[t];
      if (!inside(a.vertex(z.left).point, m, a.vertex(z.right).point)) continue;
      std::size_t lo = cuts.size(), hi = cuts.size();
      for (std::size_t i = 0; i < cuts.size(); ++i) {
        if (same_support(curves[cuts[i].edge], curves[z.bottom.index])) lo = i;
        if (same_support(curves[cuts[i].edge], curves[z.top.index])) hi = i;
      }
      if (lo == cuts.size() || hi == cuts.size() || !(lo < hi)) {
        rep.problems.push_back("piece " + std::to_string(t) + ": its curves do not bound an interval of the slab");
        return rep;
      }
      for (std::size_t i = lo; i < hi; ++i) ++cover[i];
    }
    for (std::size_t i = 0; i < filled.size(); ++i) {
      if (cover[i] != filled[i]) {
        rep.problems.push_back("slab " + std::to_string(k) + ", interval " + std::to_string(i) + ": covered " +
                               std::to_string(cover[i]) + " times, filled " + std::to_string(filled[i]));
        return rep;
      }
    }
  }
  return rep;
}

}  // namespace decompose_check
