// Biarcs and flattening (approx/approximate.hpp): the certified tolerance checked by a brute-force
// measurement written here, independent of both the certifier and approx/measure.hpp.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>
#include <string>
#include <variant>
#include <vector>

#include <arcsweep/approx/approximate.hpp>
#include <arcsweep/approx/measure.hpp>
#include <arcsweep/approx/scene.hpp>
#include <arcsweep/approx/svg.hpp>
#include <arcsweep/kernel/curves_io.hpp>

#include "../approx/src/certifier.hpp"
#include "closed_paths.hpp"

using namespace arcsweep;
using namespace arcsweep::approx;

namespace {

// ---- the brute-force checker ------------------------------------------------------------------

struct P {
  long double x, y;
};
P cubic_at(const Cubic& c, long double t) {
  const long double u = 1 - t, a = u * u * u, b = 3 * u * u * t, d = 3 * u * t * t, e = t * t * t;
  return {a * c.p[0].x + b * c.p[1].x + d * c.p[2].x + e * c.p[3].x, a * c.p[0].y + b * c.p[1].y + d * c.p[2].y + e * c.p[3].y};
}
long double seg_dist(P a, P b, P q) {
  const long double dx = b.x - a.x, dy = b.y - a.y, l = dx * dx + dy * dy;
  long double t = l > 0 ? ((q.x - a.x) * dx + (q.y - a.y) * dy) / l : 0;
  t = std::max<long double>(0, std::min<long double>(1, t));
  return std::hypot(a.x + t * dx - q.x, a.y + t * dy - q.y);
}

/// A record's circle: centre, radius, start angle and signed sweep (long double); false if the
/// three points are collinear (then it is the segment source -> target).
struct Circ {
  long double ux, uy, r, t0, sweep;
};
bool record_circle(const ArcRecord& a, Circ& c) {
  const long double ax = a.source.x, ay = a.source.y, bx = a.mid.x, by = a.mid.y, cx = a.target.x, cy = a.target.y;
  const long double d = 2 * (ax * (by - cy) + bx * (cy - ay) + cx * (ay - by));
  if (d == 0) return false;
  c.ux = ((ax * ax + ay * ay) * (by - cy) + (bx * bx + by * by) * (cy - ay) + (cx * cx + cy * cy) * (ay - by)) / d;
  c.uy = ((ax * ax + ay * ay) * (cx - bx) + (bx * bx + by * by) * (ax - cx) + (cx * cx + cy * cy) * (bx - ax)) / d;
  c.r = std::hypot(ax - c.ux, ay - c.uy);
  const long double two_pi = 2 * 3.14159265358979323846264338L;
  auto ccw = [&](long double from, long double to) {
    long double x = to - from;
    while (x < 0) x += two_pi;
    while (x >= two_pi) x -= two_pi;
    return x;
  };
  c.t0 = std::atan2(ay - c.uy, ax - c.ux);
  const long double tm = std::atan2(by - c.uy, bx - c.ux), t1 = std::atan2(cy - c.uy, cx - c.ux);
  c.sweep = ccw(c.t0, t1);
  if (ccw(c.t0, tm) > c.sweep) c.sweep -= two_pi;  // clockwise
  return true;
}

/// Distance from q to a record: the nearest point by angle (arcs) or clamped projection.
long double record_dist(const CurveRecord& r, P q) {
  if (const auto* s = std::get_if<Segment>(&r)) return seg_dist({s->source.x, s->source.y}, {s->target.x, s->target.y}, q);
  const auto& a = std::get<ArcRecord>(r);
  Circ c;
  if (!record_circle(a, c)) return seg_dist({a.source.x, a.source.y}, {a.target.x, a.target.y}, q);
  const long double two_pi = 2 * 3.14159265358979323846264338L;
  long double rel = std::atan2(q.y - c.uy, q.x - c.ux) - c.t0;
  if (c.sweep < 0) rel = -rel;
  while (rel < 0) rel += two_pi;
  while (rel >= two_pi) rel -= two_pi;
  if (rel <= std::abs(c.sweep)) return std::abs(std::hypot(q.x - c.ux, q.y - c.uy) - c.r);
  return std::min(std::hypot(q.x - a.source.x, q.y - a.source.y), std::hypot(q.x - a.target.x, q.y - a.target.y));
}

P record_at(const CurveRecord& r, long double s) {
  if (const auto* g = std::get_if<Segment>(&r))
    return {g->source.x + s * (g->target.x - (long double)g->source.x), g->source.y + s * (g->target.y - (long double)g->source.y)};
  const auto& a = std::get<ArcRecord>(r);
  Circ c;
  if (!record_circle(a, c))
    return {a.source.x + s * (a.target.x - (long double)a.source.x), a.source.y + s * (a.target.y - (long double)a.source.y)};
  const long double t = c.t0 + s * c.sweep;
  return {c.ux + c.r * std::cos(t), c.uy + c.r * std::sin(t)};
}

/// Two-sided Hausdorff distance, brute force: 2000 curve samples against the records (exact
/// point-record distance), and 100 points of every record against the curve (nearest of 2000
/// samples, refined by ternary search on the parameter).
double hausdorff(const Cubic& c, const std::vector<CurveRecord>& recs) {
  const int n = 2000;
  std::vector<P> curve;
  for (int i = 0; i <= n; ++i) curve.push_back(cubic_at(c, (long double)i / n));
  long double worst = 0;
  for (const P& q : curve) {
    long double d = 1e300;
    for (const auto& r : recs) d = std::min(d, record_dist(r, q));
    worst = std::max(worst, d);
  }
  for (const auto& r : recs) {
    for (int k = 0; k <= 100; ++k) {
      const P q = record_at(r, k / 100.0L);
      std::vector<long double> gd(curve.size());
      for (std::size_t i = 0; i < curve.size(); ++i) gd[i] = std::hypot(curve[i].x - q.x, curve[i].y - q.y);
      long double d = *std::min_element(gd.begin(), gd.end());
      for (int i = 0; i <= n; ++i) {  // refine at every local minimum (a curve may come back)
        const std::size_t k = std::size_t(i);
        if ((i > 0 && gd[k] > gd[k - 1]) || (i < n && gd[k] > gd[k + 1])) continue;
        long double lo = std::max(0, i - 1) / (long double)n, hi = std::min(n, i + 1) / (long double)n;
        for (int it = 0; it < 80; ++it) {
          const long double m1 = lo + (hi - lo) / 3, m2 = hi - (hi - lo) / 3;
          const P a = cubic_at(c, m1), b = cubic_at(c, m2);
          if (std::hypot(a.x - q.x, a.y - q.y) < std::hypot(b.x - q.x, b.y - q.y)) hi = m2; else lo = m1;
        }
        const P m = cubic_at(c, (lo + hi) / 2);
        d = std::min(d, std::hypot(m.x - q.x, m.y - q.y));
      }
      worst = std::max(worst, d);
    }
  }
  return double(worst);
}


/// Unit tangent of a record at its start or end (by a tiny step along it).
P tangent(const CurveRecord& r, bool at_end) {
  const long double h = 1e-7L;
  const P a = record_at(r, at_end ? 1 - h : 0), b = record_at(r, at_end ? 1 : h);
  const long double dx = b.x - a.x, dy = b.y - a.y, l = std::hypot(dx, dy);
  return {dx / l, dy / l};
}

struct Family {
  const char* name;
  Cubic c;
};

std::vector<Family> degenerate_families() {
  return {
      {"U", {{{{0, 1}, {0, 0}, {1, 0}, {1, 1}}}}},
      {"S", {{{{0, 0}, {1, 0}, {0, 1}, {1, 1}}}}},
      {"spike", {{{{0, 0}, {1, 1}, {0, 1}, {1, 0}}}}},
      {"P0=P1", {{{{0, 0}, {0, 0}, {1, 2}, {3, 0}}}}},
      {"P2=P3", {{{{0, 0}, {1, 2}, {3, 0}, {3, 0}}}}},
      {"P0=P1,P2=P3", {{{{0, 0}, {0, 0}, {3, 1}, {3, 1}}}}},
      {"straight", {{{{0, 0}, {1, 1}, {2, 2}, {3, 3}}}}},
      {"collinear, turning back", {{{{0, 0}, {4, 0}, {-1, 0}, {2, 0}}}}},
      {"cusp", {{{{0, 0}, {2, 2}, {0, 2}, {2, 0}}}}},
      {"loop", {{{{0, 0}, {3, 2}, {-1, 2}, {2, 0}}}}},
      {"closed loop P0=P3", {{{{0, 0}, {2, 2}, {-2, 2}, {0, 0}}}}},
      {"inflection", {{{{0, 0}, {1, 1}, {2, -1}, {3, 0}}}}},
      {"near-straight", {{{{0, 0}, {1, 1e-7}, {2, -1e-7}, {3, 0}}}}},
      {"half turn", {{{{0, 0}, {0, 1.3}, {2, 1.3}, {2, 0}}}}},
      {"tiny", {{{{1e3, 1e3}, {1e3 + 1e-4, 1e3}, {1e3 + 1e-4, 1e3 + 1e-4}, {1e3, 1e3 + 2e-4}}}}},
      {"large coordinates", {{{{1e6, 1e6}, {1e6 + 300, 1e6 + 100}, {1e6 + 100, 1e6 + 400}, {1e6 + 500, 1e6 + 500}}}}},
  };
}

void check_chain(const Cubic& c, const std::vector<CurveRecord>& recs, double tol, bool expect_g1) {
  REQUIRE(!recs.empty());
  CHECK(record_start(recs.front()) == c.p[0]);
  CHECK(record_end(recs.back()) == c.p[3]);
  for (std::size_t i = 0; i + 1 < recs.size(); ++i) {
    CHECK(record_end(recs[i]) == record_start(recs[i + 1]));  // bit-exact joints
    if (expect_g1) {
      const P u = tangent(recs[i], true), v = tangent(recs[i + 1], false);
      CHECK(double(u.x * v.y - u.y * v.x) == Approx(0).margin(1e-5));  // a corner would be far larger
      CHECK(double(u.x * v.x + u.y * v.y) > 0.999);
    }
  }
  const double h = hausdorff(c, recs);
  INFO("measured " << h << " tolerance " << tol << " records " << recs.size());
  CHECK(h <= tol * (1 + 1e-6));
}

/// Control points uniform in [-1, 1]^2.
Cubic random_cubic(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1, 1);
  Cubic c;
  for (Point& p : c.p) {
    p.x = u(rng);
    p.y = u(rng);
  }
  return c;
}

/// The library's certified biarcs of q at tolerance tol.
std::vector<CurveRecord> biarcs(const Cubic& q, double tol) {
  ApproxOptions o;
  o.tolerance = tol;
  std::vector<CurveRecord> recs;
  ApproxStats st;
  approximate_cubic(q, o, recs, st);
  return recs;
}

}  // namespace

TEST_CASE("biarcs: random cubics stay within the tolerance, G1, exact joints", "[approx][biarc][slow]") {
  std::mt19937_64 rng(20240601);
  std::uniform_real_distribution<double> u(-1, 1);
  int with_corners = 0;
  long ours = 0, theirs = 0;
  for (const double tol : {0.1, 0.01, 0.001}) {
    for (int k = 0; k < 25; ++k) {
      const Cubic c{{Point{u(rng), u(rng)}, Point{u(rng), u(rng)}, Point{u(rng), u(rng)}, Point{u(rng), u(rng)}}};
      ApproxOptions o;
      o.tolerance = tol;
      std::vector<CurveRecord> recs;
      ApproxStats st;
      approximate_cubic(c, o, recs, st);
      INFO("cubic " << k << " tol " << tol);
      CHECK(st.uncertified == 0);
      CHECK(st.max_bound <= tol);
      // G1 holds at every joint unless the greedy had to place corner segments (where the curve
      // turns on a radius below the tolerance: a near-cusp); those are counted.
      check_chain(c, recs, tol, st.corners == 0);
      with_corners += st.corners > 0;
      // The stated worst-case bound (docs/approx.md, "How many pieces"): with M1 = 3 max |P(i+1) -
      // P(i)| >= |B'|, every piece but the last of a span is longer than T / (10 M1) in t (biarcs;
      // T / (4 M1) for segments), and a cubic has at most three spans.
      double m1 = 0;
      for (int i = 0; i < 3; ++i) m1 = std::max(m1, 3 * std::hypot(c.p[i + 1].x - c.p[i].x, c.p[i + 1].y - c.p[i].y));
      const double target = 0.99 * tol;
      CHECK(double(st.arcs + st.segments) <= 2 * (10 * m1 / target + 3));
      ApproxOptions lo = o;
      lo.method = Method::Lines;
      std::vector<CurveRecord> lines;
      ApproxStats lst;
      approximate_cubic(c, lo, lines, lst);
      CHECK(double(lst.segments) <= 4 * m1 / target + 3);
      // Against the seed's Algorithm 1 (which proves nothing) at the same tolerance.
      ApproxOptions so = o;
      so.baseline.rule = baselines::Rule::SeedBiarc;
      std::vector<CurveRecord> seed;
      ApproxStats sst;
      approximate_cubic(c, so, seed, sst);
      ours += st.arcs + st.segments;
      theirs += sst.arcs + sst.segments;
    }
  }
  // Certified and still fewer pieces in all than the seed's sampled fits on these cubics.
  INFO("ours " << ours << " seed " << theirs);
  CHECK(ours < theirs);
  // No corner segments: tiny fits are certified by their control points' ball (random cubics
  // often turn on a radius below the tolerance), so every joint is G1.
  CHECK(with_corners == 0);
}

TEST_CASE("biarcs and lines: the degenerate families", "[approx][biarc][slow]") {
  for (const auto& f : degenerate_families()) {
    for (const Method m : {Method::Biarc, Method::Lines}) {
      const double size = std::max(std::abs(f.c.p[3].x - f.c.p[0].x), 1e-3);
      for (const double rel : {0.05, 0.002}) {
        const double tol = rel * (f.name == std::string("tiny") ? 1e-4 : size);
        ApproxOptions o;
        o.method = m;
        o.tolerance = tol;
        std::vector<CurveRecord> recs;
        ApproxStats st;
        approximate_cubic(f.c, o, recs, st);
        INFO(f.name << (m == Method::Biarc ? " biarc" : " lines") << " tol " << tol);
        CHECK(st.uncertified == 0);
        check_chain(f.c, recs, tol, false);
        if (f.name == std::string("straight")) CHECK(recs.size() == 1);
        if (f.name == std::string("collinear, turning back")) CHECK(recs.size() == 3);
      }
    }
  }
}

TEST_CASE("biarcs need fewer pieces than certified lines",
          "[approx][biarc]") {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0, 1);
  for (const double tol : {1e-3, 1e-4}) {
  long arcs = 0, lines = 0;
  for (int k = 0; k < 20; ++k) {
    const Cubic c{{Point{u(rng), u(rng)}, Point{u(rng), u(rng)}, Point{u(rng), u(rng)}, Point{u(rng), u(rng)}}};
    for (const Method m : {Method::Biarc, Method::Lines}) {
      ApproxOptions o;
      o.method = m;
      o.tolerance = tol;
      std::vector<CurveRecord> recs;
      ApproxStats st;
      approximate_cubic(c, o, recs, st);
      (m == Method::Biarc ? arcs : lines) += long(recs.size());
    }
  }
  // O(tol^-1/3) against O(tol^-1/2): biarcs win, and by more at the smaller tolerance.
  INFO("tol " << tol << ": arcs " << arcs << ", lines " << lines);
  CHECK(arcs < lines);
  if (tol < 1e-3) CHECK(arcs * 2 < lines);
  }
}

TEST_CASE("certifier: its bound is never below the measured distance, and it refuses false claims", "[approx][biarc]") {
  const Cubic c{{Point{0, 0}, Point{1, 1}, Point{2, 1}, Point{3, 0}}};
  // Arcs from (0,0) to (3,0) through mid points around the top of the arch (1.5, 0.75): the true
  // distance grows with the offset of the mid point; the certified one must never be smaller.
  for (const double dy : {0.0, 0.01, -0.02, 0.05, 0.1}) {
    const std::vector<CurveRecord> arc{ArcRecord{c.p[0], Point{1.5, 0.75 + dy}, c.p[3]}};
    const double measured = hausdorff(c, arc);
    const double bound = certified_distance(c, arc, 0.5);
    INFO("dy " << dy << " measured " << measured << " bound " << bound);
    CHECK(bound >= measured * (1 - 1e-9));
    CHECK(bound <= 0.5);
    CHECK(std::isinf(certified_distance(c, arc, measured * 0.99)));  // a false claim is refused
  }
  // Two-piece chains (biarcs of the library) against the brute force.
  std::mt19937_64 rng(3);
  for (int k = 0; k < 30; ++k) {
    const Cubic q = random_cubic(rng);
    const std::vector<CurveRecord> recs = biarcs(q, 0.05);
    if (recs.size() != 2) continue;
    const double bound = certified_distance(q, recs, 0.05);
    CHECK(bound >= hausdorff(q, recs) * (1 - 1e-9));
  }
  // A chord is 0.75 away at the top: the certifier must not prove 0.5.
  CHECK(std::isinf(certified_distance(c, {Segment{c.p[0], c.p[3]}}, 0.5)));
  CHECK(certified_distance(c, {Segment{c.p[0], c.p[3]}}, 0.8) >= 0.75 - 1e-12);
}

TEST_CASE("seed's Algorithm 1 needs more arcs than the certified greedy on the figure-2.8 cubics", "[approx][biarc]") {
  for (const auto& f : degenerate_families()) {
    const std::string n = f.name;
    if (n != "U" && n != "S" && n != "spike") continue;
    for (const double tol : {0.1, 0.01, 0.001}) {
      long count[2] = {0, 0};
      for (int k = 0; k < 2; ++k) {
        ApproxOptions o;
        if (k == 1) o.baseline.rule = baselines::Rule::SeedBiarc;
        o.tolerance = tol;
        std::vector<CurveRecord> recs;
        ApproxStats st;
        approximate_cubic(f.c, o, recs, st);
        count[k] = long(recs.size());
      }
      INFO(n << " tol " << tol << ": ours " << count[0] << ", seed " << count[1]);
      CHECK(count[0] <= count[1]);
    }
  }
}

TEST_CASE("arcs and circles: exact for biarcs, certified for lines; ellipses within tolerance", "[approx][biarc]") {
  const std::string svg =
      "<svg xmlns='http://www.w3.org/2000/svg'><circle cx='5' cy='5' r='4'/>"
      "<path d='M0 0 A10 10 0 0 1 20 0 A10 10 0 1 1 0 0z' transform='rotate(17)'/>"
      "<ellipse cx='3' cy='4' rx='7' ry='2' transform='skewX(20)'/>"
      "<rect width='10' height='6' rx='3' ry='1'/></svg>";
  auto scene = read_svg(svg, "t.svg");
  REQUIRE(scene.ok());
  for (const Method m : {Method::Biarc, Method::Lines}) {
    for (const double tol : {0.05, 0.001}) {
      ApproxOptions o;
      o.method = m;
      o.tolerance = tol;
      auto r = approximate_scene(scene.value(), o, true);
      REQUIRE(r.ok());
      INFO((m == Method::Biarc ? "biarc" : "lines") << " tol " << tol);
      CHECK(r->stats.uncertified == 0);
      CHECK(r->max_error <= tol);
      CHECK(r->stats.max_bound <= tol);  // proven (circular arcs, circles, ellipses and the rect's corners)
      CHECK(r->stats.max_bound >= r->max_error * (1 - 1e-9));
      if (m == Method::Biarc) {
        CHECK(r->stats.circles == 1);
        // circular arcs pass through: the 180-degree arc is one record, the 270... one or two
        const auto& recs = r->paths[1].records;
        CHECK(recs.size() <= 5);
      }
      // every output path is a closed chain (circles aside): arrivals = departures at each point
      for (const auto& p : r->paths) CHECK(closed_paths::unbalanced(p.records).empty());
    }
  }
}

TEST_CASE("scene output: closed paths, valid .curves that reads back bit for bit", "[approx][biarc]") {
  const std::string dir = std::string(ARCSWEEP_SOURCE_DIR) + "/data/";
  for (const char* file : {"spiral-low-winding.svg", "self_intersecting_path.svg"}) {
    auto scene = read_svg_file(dir + file);
    REQUIRE(scene.ok());
    ApproxOptions o;
    o.tolerance = 0.1;
    auto r = approximate_scene(scene.value(), o, true);
    REQUIRE(r.ok());
    CHECK(r->max_error <= 0.1);
    CHECK(r->stats.uncertified == 0);
    std::ostringstream out;
    write_scene_curves(out, scene.value(), r.value());
    std::istringstream in(out.str());
    auto back = read_curves(in, "out.curves");
    REQUIRE(back.ok());
    std::size_t total = 0;
    for (const auto& p : r->paths) total += p.records.size();
    REQUIRE(back->records.size() == total);
    // the chain of each subpath returns to its start exactly
    const auto& recs = back->records;
    Point start = record_start(recs[0]);
    for (std::size_t i = 0; i < recs.size(); ++i) {
      if (i + 1 == recs.size() || record_end(recs[i]) == start) {
        CHECK(record_end(recs[i]) == start);
        if (i + 1 < recs.size()) start = record_start(recs[i + 1]);
      } else {
        CHECK(record_end(recs[i]) == record_start(recs[i + 1]));
      }
    }
  }
}

TEST_CASE("the independent checker agrees with the brute force", "[approx][biarc]") {
  std::mt19937_64 rng(99);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int k = 0; k < 10; ++k) {
    PathCurve p;
    p.kind = CurveKind::Cubic;
    p.cubic = Cubic{{Point{u(rng), u(rng)}, Point{u(rng), u(rng)}, Point{u(rng), u(rng)}, Point{u(rng), u(rng)}}};
    p.from = p.cubic.p[0];
    p.to = p.cubic.p[3];
    ApproxOptions o;
    o.baseline.rule = baselines::Rule::SeedBiarc;  // sampled, so some error is close to or above the target
    o.tolerance = 0.02;
    std::vector<CurveRecord> recs;
    ApproxStats st;
    approximate_curve(p, o, recs, st);
    CHECK(measure_hausdorff(p, recs) == Approx(hausdorff(p.cubic, recs)).margin(2e-5));
  }
}

TEST_CASE("the checker's closed form for a line piece and one segment is the sampled distance", "[approx][biarc]") {
  // One segment against a line piece: the closed form (largest end-to-segment distance). The same
  // segment cut in two at its middle goes through the sampling path: both must agree.
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-10, 10);
  for (int k = 0; k < 50; ++k) {
    PathCurve p;
    p.kind = CurveKind::Line;
    p.from = {u(rng), u(rng)};
    p.to = {u(rng), u(rng)};
    const Point a{u(rng), u(rng)}, b{u(rng), u(rng)}, m{(a.x + b.x) / 2, (a.y + b.y) / 2};
    const double closed = measure_hausdorff(p, {Segment{a, b}});
    const double sampled = measure_hausdorff(p, {Segment{a, m}, Segment{m, b}}, 4096);
    CHECK(closed == Approx(sampled).epsilon(1e-6).margin(1e-9));
  }
  PathCurve same;
  same.kind = CurveKind::Line;
  same.from = {1, 2};
  same.to = {3, 5};
  CHECK(measure_hausdorff(same, {Segment{{1, 2}, {3, 5}}}) == 0);
}

TEST_CASE("options are checked", "[approx][biarc]") {
  Subpath s;
  PathCurve p;
  p.from = {0, 0};
  p.to = {1e6, 0};
  s.curves = {p};
  ApproxOptions o;
  ApproxStats st;
  o.tolerance = 0;
  CHECK_FALSE(approximate_subpaths({s}, o, st).ok());
  o.tolerance = 1e-6;
  auto r = approximate_subpaths({s}, o, st);
  REQUIRE_FALSE(r.ok());
  CHECK(r.error().message.find("too small") != std::string::npos);
}

TEST_CASE("biarcs and lines: a hairpin whose last stretch rounds to its end point", "[approx][biarc]") {
  // Found by fuzz_svg_path (corpus/svg_path/regress_uncertified_hairpin): coordinates near 1.1e9
  // (resolution 2.4e-7) and a hook at the end smaller than that, so the greedy could not fit
  // anything there and emitted uncertified pieces. Now certified by the control points' ball.
  PathCurve p;
  p.kind = CurveKind::Cubic;
  p.cubic = Cubic{{Point{1102449650, 1}, Point{2204899296, 1}, Point{1102449651, 2}, Point{1102449655, 2}}};
  p.from = p.cubic.p[0];
  p.to = p.cubic.p[3];
  for (const Method m : {Method::Biarc, Method::Lines}) {
    ApproxOptions o;
    o.method = m;
    o.tolerance = 2.2049e6;  // 1e-3 of the path's extent, as the fuzz target sets it
    std::vector<CurveRecord> out;
    ApproxStats st;
    approximate_cubic(p.cubic, o, out, st);
    CHECK(st.uncertified == 0);
    REQUIRE(!out.empty());
    CHECK(measure_hausdorff(p, out) <= o.tolerance);
  }
}

TEST_CASE("arcs whose radius is huge or tiny against the distance or size of their ends", "[approx][biarc]") {
  // Found by fuzz_svg_path: a large arc of radius 1.1e22 between ends 9 apart, which came out as a
  // tiny one (corpus/svg_path/regress_huge_circle_large_arc), and arcs of radius 1 to 1e9 at
  // x = 7e25, where their points round onto a few doubles and no record of them could be proven
  // (corpus/svg_path/regress_tiny_arc_far_out). Tolerance 1e-3 of the extent, as the target sets it.
  for (const char* d : {"M1 9 A1.1111111111111111e22 1.1111111111111111e22 8058 1 0 1 0",
                        "M7.1111111111111111e25 12 a1 1 0 1 0 1 1", "M7.1111111111111111e25 12 a1 3 20 1 0 1 1",
                        "M7.1111111111111111e25 12 a1e9 1e9 20 0 1 1 1"}) {
    const auto commands = parse_path_data(d);
    REQUIRE(commands.ok());
    const auto sub = build_subpaths(commands.value(), Affine{});
    REQUIRE(sub.ok());
    const double mag = extent(sub.value());
    for (const Method m : {Method::Biarc, Method::Lines}) {
      ApproxOptions o;
      o.method = m;
      o.tolerance = 1e-3 * mag;
      for (const PathCurve& piece : sub.value()[0].curves) {
        if (piece.kind == CurveKind::Line) continue;
        INFO(d << (m == Method::Biarc ? " biarc" : " lines") << ", piece sweep " << piece.dtheta);
        std::vector<CurveRecord> out;
        ApproxStats st;
        approximate_curve(piece, o, out, st);
        CHECK(st.uncertified == 0);
        CHECK(st.max_bound <= o.tolerance);
        CHECK(measure_hausdorff(piece, out) <= o.tolerance);
      }
    }
  }
}

// ---- the proofs (approx/src/certifier.hpp, white box) ----------------------------------------

TEST_CASE("proof: joints whose tangents disagree are proven soundly or refused", "[approx][biarc]") {
  // The greedy's biarcs share their joint's tangent only up to rounding; the proof takes the two
  // joint lines apart. Kinked chains (the second arc's middle point moved, so its tangent at the
  // joint turns) must get a bound no smaller than the measured distance, or none.
  std::mt19937_64 rng(11);
  int proven = 0, kinked = 0;
  for (int k = 0; k < 400; ++k) {
    const Cubic q = random_cubic(rng);
    const std::vector<CurveRecord> recs = biarcs(q, 0.2);
    if (recs.size() != 2 || !std::holds_alternative<ArcRecord>(recs[1])) continue;
    for (const double kink : {1e-9, 1e-4, 1e-2, 0.1}) {
      std::vector<CurveRecord> bent = recs;
      ArcRecord& a = std::get<ArcRecord>(bent[1]);
      a.mid = Point{a.mid.x + kink * (a.target.y - a.source.y), a.mid.y - kink * (a.target.x - a.source.x)};
      const double bound = certified_distance(q, bent, 0.5);
      ++kinked;
      if (std::isinf(bound)) continue;
      ++proven;
      INFO("kink " << kink << " bound " << bound);
      CHECK(bound >= hausdorff(q, bent) * (1 - 1e-9));
    }
  }
  INFO("kinked " << kinked << " proven " << proven);
  CHECK(kinked >= 40);
  CHECK(proven >= 10);
}

TEST_CASE("proof: conic chains (polygons, shifted arcs, ellipse cubics)", "[approx][biarc]") {
  using detail::ConicProof;
  const double two_pi = 2 * Affine::kPi;
  const Point c{3, -2};
  const double r = 5;
  for (const int n : {3, 7, 64, 1000}) {
    std::vector<Point> pts;
    for (int i = 0; i < n; ++i) pts.push_back({c.x + r * std::cos(two_pi * i / n), c.y + r * std::sin(two_pi * i / n)});
    pts.push_back(pts.front());
    auto prove = [&](const std::vector<Point>& ps, double sweep) {
      ConicProof p(Affine::scale(r, r), c, sweep);
      for (std::size_t i = 0; i + 1 < ps.size(); ++i) p.add_segment(ps[i], ps[i + 1]);
      return p.finish();
    };
    // The Hausdorff distance between a circle and its inscribed regular polygon is the sagitta.
    const double sagitta = r * (1 - std::cos(Affine::kPi / n)), b = prove(pts, two_pi);
    INFO("n " << n << " bound " << b << " sagitta " << sagitta << " excess " << (b - sagitta));
    CHECK(b >= sagitta * (1 - 1e-12));
    CHECK(b <= sagitta + 1e-10 * r);  // the enclosures widen by ~1e-12 r on short chords
    std::vector<Point> rev(pts.rbegin(), pts.rend());
    CHECK(std::isinf(prove(rev, two_pi)));   // turning the wrong way
    CHECK(std::isfinite(prove(rev, -two_pi)));
    std::vector<Point> part(pts.begin(), pts.begin() + (n + 1) / 2 + 1);
    CHECK(std::isinf(prove(part, two_pi)));  // half a turn is not a circle
    if (n >= 7) CHECK(std::isinf(prove(pts, two_pi / 2)));  // a full turn is not a half
  }
  // A half circle drawn on a circle moved by 1e-3: at least that far from the true one, at most
  // twice (|r' - r| + |c' - c|).
  for (const double shift : {1e-3, 1e-9, 0.0}) {
    ConicProof p(Affine::scale(r, r), c, Affine::kPi);
    p.add_arc(ArcRecord{Point{c.x + r + shift, c.y}, Point{c.x + shift, c.y + r}, Point{c.x - r + shift, c.y}});
    const double b = p.finish();
    INFO("shift " << shift << " bound " << b);
    CHECK(b >= shift);
    CHECK(b <= 2 * shift + 1e-13 * r);
  }
  // An ellipse by four standard cubics (each quarter): the proven bound against a brute force.
  const Affine m = Affine::rotate_deg(25) * Affine::scale(4, 1.5);
  const double k = 4.0 / 3.0 * std::tan(Affine::kPi / 8);
  auto at = [&](double t) { return m.apply({std::cos(t), std::sin(t)}); };
  auto tangent = [&](double t) { return m.apply_linear({-std::sin(t), std::cos(t)}); };
  ConicProof p(m, Point{0, 0}, two_pi);
  std::vector<Cubic> cubics;
  for (int i = 0; i < 4; ++i) {
    const double t0 = two_pi * i / 4, t1 = two_pi * (i + 1) / 4;
    const Point a = i == 0 ? at(0) : cubics.back().p[3], b = i == 3 ? at(0) : at(t1);
    cubics.push_back(Cubic{{a, a + k * tangent(t0), b - k * tangent(t1), b}});
    p.add_cubic(cubics.back(), 2e-3);
  }
  const double b = p.finish();
  {  // a goal below the true deviation (8.6e-4, measured below) cannot be proven
    ConicProof strict(m, Point{0, 0}, two_pi);
    for (const Cubic& c : cubics) strict.add_cubic(c, 1e-4);
    CHECK(std::isinf(strict.finish()));
  }
  // Two-sided brute force: 2000 points of each curve, each against the other curve's nearest
  // sample refined by ternary search on its parameter.
  auto ellipse_at = [&](long double t) {
    return P{m.a * std::cos(t) + m.c * std::sin(t), m.b * std::cos(t) + m.d * std::sin(t)};
  };
  auto chain_at = [&](long double t) {  // t in [0, 4)
    const int i = std::min(3, int(t));
    return cubic_at(cubics[std::size_t(i)], t - i);
  };
  auto nearest = [](auto&& f, long double t_end, P q) {
    const int n = 2000;
    long double best = 1e300, bt = 0;
    for (int i = 0; i <= n; ++i) {
      const P w = f(t_end * i / n);
      const long double d = std::hypot(w.x - q.x, w.y - q.y);
      if (d < best) best = d, bt = t_end * i / n;
    }
    long double lo = std::max<long double>(0, bt - t_end / n), hi = std::min(t_end, bt + t_end / n);
    for (int it = 0; it < 100; ++it) {
      const long double m1 = lo + (hi - lo) / 3, m2 = hi - (hi - lo) / 3;
      const P a = f(m1), b = f(m2);
      if (std::hypot(a.x - q.x, a.y - q.y) < std::hypot(b.x - q.x, b.y - q.y)) hi = m2; else lo = m1;
    }
    const P w = f((lo + hi) / 2);
    return std::min(best, std::hypot(w.x - q.x, w.y - q.y));
  };
  long double worst = 0;
  const long double tau = 2 * 3.14159265358979323846264338L;
  for (int i = 0; i < 2000; ++i) {
    worst = std::max(worst, nearest(chain_at, 3.9999999L, ellipse_at(tau * i / 2000)));
    worst = std::max(worst, nearest(ellipse_at, tau, chain_at(4.0L * i / 2000)));
  }
  INFO("ellipse bound " << b << " measured " << double(worst));
  CHECK(std::isfinite(b));
  CHECK(b >= double(worst) * (1 - 1e-9));
  CHECK(b <= 2e-3);
}
