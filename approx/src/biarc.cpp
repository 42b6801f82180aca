// Biarc fitting and flattening with a certified two-sided Hausdorff bound. The proof of the bound is
// in docs/approx.md ("Why the bound holds"); the comments here name its steps.
//
//   approximate_cubic
//     -> split at inflections (and so at cusps)            split_parameters()
//     -> per span: greedy longest certified piece          greedy_span()
//          fit(): a segment, else biarcs through candidate joints (Šír et al.'s joint circle)
//          certify(): Bernstein bounds on parameter intervals, bisected where not yet proven
#include <arcsweep/approx/approximate.hpp>
#include <arcsweep/approx/measure.hpp>

#include <algorithm>
#include <cstdio>
#include <cmath>
#include <limits>
#include <optional>
#include <variant>

#include <arcsweep/kernel/predicates.hpp>

namespace arcsweep::approx {

namespace {

// A work budget, so that no input can make the approximation run for hours (fuzz_svg_path found
// a cubic with a control point at 1e86 and an elliptical arc needing a million spans). Active
// only inside approximate_subpaths / approximate_scene_piece; exhausting it is an input error.
struct WorkLimit {};
thread_local long g_work_left = 0;
thread_local bool g_work_active = false;
void spend(long units) {
  if (g_work_active && (g_work_left -= units) < 0) throw WorkLimit{};
}

}  // namespace

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kPi = Affine::kPi;

// ---- primitives: a record as the certifier sees it -------------------------------------------

/// A segment or an arc of sweep < 180 degrees, with unit tangents (direction of travel) at its
/// ends. Its "region" is {q : ua.(q-a) >= 0 and ub.(q-b) <= 0}: the slab of a segment, the wedge
/// of an arc. Inside the region, the distance to the primitive is |n.(q-a)| (segment) or
/// ||q-c| - r| (arc).
struct Prim {
  bool line = true;
  Point a, b;
  Vec ua, ub;
  Vec n;          // segment: unit normal
  Point c;        // arc: centre
  double r = 0;   // arc: radius
  double extra = 0;  // a very flat arc treated as its chord: the sagitta bound, added to distances
};

Prim line_prim(Point a, Point b) {
  Prim p;
  p.line = true;
  p.a = a;
  p.b = b;
  p.ua = p.ub = unit(b - a);
  p.n = perp(p.ua);
  return p;
}

/// The primitive of a record; nullopt if it is degenerate or an arc of sweep >= 180 degrees.
std::optional<Prim> prim_of(const CurveRecord& rec) {
  if (const auto* s = std::get_if<Segment>(&rec)) {
    if (s->source == s->target) return std::nullopt;
    return line_prim(s->source, s->target);
  }
  const auto* arc = std::get_if<ArcRecord>(&rec);
  if (!arc) return std::nullopt;
  const Point a = arc->source, m = arc->mid, b = arc->target;
  if (a == b) return std::nullopt;
  // Circumcentre in long double (so the circle is the record's own, to ~1e-19 relative).
  using LD = long double;
  const LD bx = LD(m.x) - a.x, by = LD(m.y) - a.y, cx = LD(b.x) - a.x, cy = LD(b.y) - a.y;
  const LD d = 2 * (bx * cy - by * cx);
  const LD b2 = bx * bx + by * by, c2 = cx * cx + cy * cy;
  const double chord = std::sqrt(double(c2));
  if (d == 0) return line_prim(a, b);
  const LD ux = (cy * b2 - by * c2) / d, uy = (bx * c2 - cx * b2) / d;
  const double r = double(std::sqrt(ux * ux + uy * uy));
  if (!(r < 1e7 * chord)) {  // so flat that its chord is a better-conditioned stand-in
    Prim p = line_prim(a, b);
    p.extra = chord * chord / (4 * r);
    return p;
  }
  Prim p;
  p.line = false;
  p.a = a;
  p.b = b;
  p.c = Point{double(a.x + ux), double(a.y + uy)};
  p.r = r;
  const double orient = d > 0 ? 1 : -1;
  p.ua = orient * unit(perp(a - p.c));
  p.ub = orient * unit(perp(b - p.c));
  if (!(dot(p.ua, b - a) > 0) || !(dot(p.ub, b - a) > 0)) return std::nullopt;  // sweep >= 180
  return p;
}

/// Distance from q to the primitive (exact formula, double arithmetic): for sampling.
double distance(const Prim& p, Point q) {
  if (dot(p.ua, q - p.a) < 0 || dot(p.ub, q - p.b) > 0) return std::min(norm(q - p.a), norm(q - p.b));
  if (p.line) return std::abs(dot(p.n, q - p.a)) + p.extra;
  return std::abs(norm(q - p.c) - p.r);
}

// ---- Bernstein polynomials -----------------------------------------------------------------

template <int N>
struct Bern {
  double c[N + 1];
  double lo() const { return *std::min_element(c, c + N + 1); }
  double hi() const { return *std::max_element(c, c + N + 1); }
  /// de Casteljau at 1/2.
  void halve(Bern& left, Bern& right) const {
    double w[N + 1];
    std::copy(c, c + N + 1, w);
    for (int k = 0; k <= N; ++k) {
      left.c[k] = w[0];
      right.c[N - k] = w[N - k];
      for (int i = 0; i < N - k; ++i) w[i] = (w[i] + w[i + 1]) / 2;
    }
  }
};
using B3 = Bern<3>;
using B6 = Bern<6>;

B3 linear_form(const Cubic& q, Vec u, Point o) {  // u.(Q(t) - o)
  B3 r;
  for (int i = 0; i < 4; ++i) r.c[i] = dot(u, q.p[i] - o);
  return r;
}

/// (Q(t) - o + s).(Q(t) - o) for constant s: the product of two cubics, degree 6.
B6 quadratic_form(const Cubic& q, Point o, Vec s) {
  static constexpr double C3[4] = {1, 3, 3, 1};
  static constexpr double C6[7] = {1, 6, 15, 20, 15, 6, 1};
  Vec w[4], u[4];
  for (int i = 0; i < 4; ++i) {
    w[i] = q.p[i] - o;
    u[i] = w[i] + s;
  }
  B6 r{};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) r.c[i + j] += C3[i] * C3[j] * dot(u[i], w[j]);
  for (int k = 0; k <= 6; ++k) r.c[k] /= C6[k];
  return r;
}

/// The same cubic polynomial in degree 6 (degree elevation three times; exact up to rounding).
B6 elevate(const B3& p) {
  double c[7] = {p.c[0], p.c[1], p.c[2], p.c[3]};
  for (int n = 3; n < 6; ++n) {  // degree n -> n + 1
    double e[7];
    e[0] = c[0];
    e[n + 1] = c[n];
    for (int i = 1; i <= n; ++i) e[i] = (double(i) * c[i - 1] + double(n + 1 - i) * c[i]) / double(n + 1);
    std::copy(e, e + n + 2, c);
  }
  B6 r;
  std::copy(c, c + 7, r.c);
  return r;
}

// ---- the certifier ---------------------------------------------------------------------------

/// The polynomials of one parameter interval (docs/approx.md, step 2).
struct Node {
  B3 sa, sb, sl;  // start-region, end-region and joint-line sides
  B6 d[2];        // arcs: g = |Q-c|^2 - r^2; segments: n.(Q-a) in c[0..3] (degree 3)
  B6 ea, eb;      // |Q-a|^2 and |Q-b|^2, for the ends (a curve may overshoot its end point)
};

class Certifier {
 public:
  Certifier(const Cubic& q, const Prim* prims, int count, double target, ApproxStats* stats)
      : q_(q), p_(prims), count_(count), target_(target), stats_(stats) {}

  /// A proven bound <= target, or +infinity.
  double run() {
    // Preconditions of the proof (step 1): the curve starts and ends on the chain's ends, arcs are
    // larger than the target (the curve cannot pass through a centre), and for two primitives the
    // ends lie strictly on either side of the joint line.
    if (q_.p[0] != p_[0].a || q_.p[3] != p_[count_ - 1].b) return kInf;
    for (int k = 0; k < count_; ++k)
      if (!p_[k].line && !(p_[k].r > target_)) return kInf;
    Node root{};
    root.sa = linear_form(q_, p_[0].ua, p_[0].a);
    root.sb = linear_form(q_, p_[count_ - 1].ub, p_[count_ - 1].b);
    if (count_ == 2) {
      root.sl = linear_form(q_, p_[0].ub, p_[0].b);
      if (!(root.sl.c[0] < 0) || !(root.sl.c[3] > 0)) return kInf;
    }
    for (int k = 0; k < count_; ++k) {
      const Prim& p = p_[k];
      if (p.line) {
        root.d[k] = elevate(linear_form(q_, p.n, p.a));
      } else {
        // |Q - c|^2 - r^2 = (W + 2v).W with W = Q - a, v = a - c (since |v| = r): no cancellation.
        root.d[k] = quadratic_form(q_, p.a, 2 * (p.a - p.c));
        // The record's circle has |a - c| = r up to rounding; fold the difference in.
        const double va = norm(p.a - p.c);
        const double corr = (va - p.r) * (va + p.r);
        for (double& c : root.d[k].c) c += corr;
      }
    }
    root.ea = quadratic_form(q_, p_[0].a, {0, 0});
    root.eb = quadratic_form(q_, p_[count_ - 1].b, {0, 0});
    worst_ = 0;
    if (!visit(root, 0, 0.0, 1.0)) return kInf;
    return worst_;
  }

 private:
  static constexpr int kMaxDepth = 18;

  double dbound(const Node& n, int k) const {
    const Prim& p = p_[k];
    if (p.line) {
      return std::max(std::abs(n.d[k].lo()), std::abs(n.d[k].hi())) + p.extra;
    }
    const double glo = n.d[k].lo(), ghi = n.d[k].hi(), r = p.r;
    // d^2 = r^2 + g, so d - r = g / (d + r).
    const double up = ghi > 0 ? ghi / (std::sqrt(r * r + ghi) + r) : 0;
    const double down = glo < 0 ? -glo / (std::sqrt(std::max(0.0, r * r + glo)) + r) : 0;
    return std::max(up, down);
  }

  double chain_distance(Point q) const {
    double d = kInf;
    for (int k = 0; k < count_; ++k) d = std::min(d, distance(p_[k], q));
    return d;
  }

  bool visit(const Node& n, int depth, double t0, double t1) {
    if (stats_) ++stats_->certify_nodes;
    double err = kInf;
    if (n.sa.lo() >= 0 && n.sb.hi() <= 0) {  // every point of this piece is in some region
      if (count_ == 1) {
        err = dbound(n, 0);
      } else if (n.sl.hi() <= 0) {
        err = dbound(n, 0);
      } else if (n.sl.lo() >= 0) {
        err = dbound(n, 1);
      } else {
        err = std::max(dbound(n, 0), dbound(n, 1));
      }
    }
    // Step 3: near the chain's ends the curve may leave the regions (overshoot at a cusp); there
    // it suffices to stay within the target of the end point itself.
    if (err > target_ && depth > 0 && t0 == 0 && (count_ == 1 || n.sl.hi() < 0))
      err = std::min(err, std::sqrt(std::max(0.0, n.ea.hi())));
    if (err > target_ && depth > 0 && t1 == 1 && (count_ == 1 || n.sl.lo() > 0))
      err = std::min(err, std::sqrt(std::max(0.0, n.eb.hi())));
    if (err <= target_) {
      worst_ = std::max(worst_, err);
      return true;
    }
    // A curve point farther than the target from the chain: no refinement can help.
    if (chain_distance(q_.eval(t0)) > target_ || chain_distance(q_.eval(t1)) > target_) return false;
    if (depth >= kMaxDepth) return false;
    Node l, r;
    n.sa.halve(l.sa, r.sa);
    n.sb.halve(l.sb, r.sb);
    n.sl.halve(l.sl, r.sl);
    for (int k = 0; k < count_; ++k) n.d[k].halve(l.d[k], r.d[k]);
    n.ea.halve(l.ea, r.ea);
    n.eb.halve(l.eb, r.eb);
    const double tm = (t0 + t1) / 2;
    return visit(l, depth + 1, t0, tm) && visit(r, depth + 1, tm, t1);
  }

  const Cubic& q_;
  const Prim* p_;
  int count_;
  double target_;
  ApproxStats* stats_;
  double worst_ = 0;
};


// ---- fitting -------------------------------------------------------------------------------

/// Rounding margin: the target the certifier must meet so that rounding of coordinates,
/// coefficients and the record's points (all ~1e-16 relative) cannot push the true error past tol.
double target_for(double tol, double magnitude) { return tol * (1 - 1e-9) - 1e-12 * magnitude; }

/// Unit tangent at t in the direction of travel; `leaving`: of the piece starting at t.
/// At a zero derivative (coincident control points, a cusp) the next derivative gives it.
Vec tangent_at(const Cubic& b, double t, bool leaving) {
  const double scale = norm(b.p[1] - b.p[0]) + norm(b.p[2] - b.p[1]) + norm(b.p[3] - b.p[2]);
  const Vec d1 = b.derivative(t);
  if (norm(d1) > 1e-9 * scale) return unit(d1);
  const Vec d2 = b.second_derivative(t);
  if (norm(d2) > 1e-9 * scale) return unit(leaving ? d2 : -d2);
  const Vec d3 = b.third_derivative();
  if (norm(d3) > 0) return unit(d3);
  return unit(b.p[3] - b.p[0]);
}

struct Fit {
  std::vector<CurveRecord> records;
  double bound = 0;
  bool corner = false;  // a segment that breaks G1 (the last resort of greedy_span)
};

class Fitter {
 public:
  Fitter(double target, bool lines_only, ApproxStats& stats) : target_(target), lines_only_(lines_only), stats_(stats) {}
  /// The distance a fit must certify (the tolerance less the rounding margin).
  double target() const { return target_; }

  /// A certified chain for q (end tangents ua, ub), or nullopt.
  /// `corner_ok`: a segment may be used even where it breaks G1 (the greedy's last resort, for
  /// pieces next to a point where no biarc fits, e.g. near a cusp).
  std::optional<Fit> fit(const Cubic& q, Vec ua, Vec ub, bool corner_ok = false) {
    const Point a = q.p[0], b = q.p[3];
    if (a == b) return std::nullopt;
    if (corner_ok) return try_chain(q, {Segment{a, b}});
    // Biarc chains stay G1: a segment only where both end tangents run along the chord.
    const Vec chord = unit(b - a);
    const bool straight = std::abs(cross(ua, chord)) <= 1e-9 && std::abs(cross(ub, chord)) <= 1e-9 &&
                          dot(ua, chord) > 0 && dot(ub, chord) > 0;
    if (lines_only_ || straight)
      if (auto f = try_chain(q, {Segment{a, b}})) return f;
    if (lines_only_) return std::nullopt;
    for (const Point& j : joints(q, ua, ub)) {
      if (j == a || j == b || !is_finite(j)) continue;
      std::vector<CurveRecord> recs;
      if (!arc_from(a, ua, j, recs, false) || !arc_from(b, -ub, j, recs, true)) continue;
      if (auto f = try_chain(q, std::move(recs))) return f;
    }
    return std::nullopt;
  }

  std::optional<Fit> try_chain(const Cubic& q, std::vector<CurveRecord> recs) {
    ++stats_.fits_tried;
    spend(1);
    Prim prims[2];
    const int count = static_cast<int>(recs.size());
    if (count < 1 || count > 2) return std::nullopt;
    for (int k = 0; k < count; ++k) {
      auto p = prim_of(recs[static_cast<std::size_t>(k)]);
      if (!p) return std::nullopt;
      prims[k] = *p;
    }
    // Quick rejection: a sampled distance is a lower bound of the true one.
    for (int k = 0; k < 8; ++k) {
      const Point s = q.eval((k + 0.5) / 8);
      double d = kInf;
      for (int i = 0; i < count; ++i) d = std::min(d, distance(prims[i], s));
      if (d > target_) return std::nullopt;
    }
    const double bound = Certifier(q, prims, count, target_, &stats_).run();
    if (!(bound <= target_)) return std::nullopt;
    return Fit{std::move(recs), bound};
  }

 private:
  /// Candidate joints on the joint circle (Šír et al. 2006; the seed's Section 2.4): where the
  /// curve crosses it, and the seed's choice (the point nearest to Q(1/2)).
  std::vector<Point> joints(const Cubic& q, Vec ua, Vec ub) const {
    const Point a = q.p[0], b = q.p[3];
    std::vector<Point> out;
    const double ec = dot(ua, ub), es = cross(ua, ub);  // e = ub / ua as a complex number
    if (std::abs(ec - 1) + std::abs(es) < 1e-12) {
      // Parallel tangents: the joint "circle" is the line through a and b.
      const Vec d = b - a, n = perp(unit(d));
      if (auto t = crossing(q, [&](Point p) { return dot(n, p - a); })) {
        const Point p = q.eval(*t);
        out.push_back(a + (dot(p - a, d) / dot(d, d)) * d);
      }
      out.push_back(lerp(a, b, 0.5));
      return out;
    }
    // c2 = (e a - b) / (e - 1)
    const Vec ea{ec * a.x - es * a.y, es * a.x + ec * a.y};
    const Vec num = ea - b;
    const double dr = ec - 1, di = es, den = dr * dr + di * di;
    const Point c2{(num.x * dr + num.y * di) / den, (num.y * dr - num.x * di) / den};
    const double r2 = norm(a - c2);
    if (!std::isfinite(r2) || !(r2 > 0)) return out;
    if (auto t = crossing(q, [&](Point p) { return norm(p - c2) - r2; })) out.push_back(c2 + r2 * unit(q.eval(*t) - c2));
    out.push_back(c2 + r2 * unit(q.eval(0.5) - c2));
    return out;
  }

  /// An interior root of f(Q(t)) nearest to t = 1/2 (sign change on a grid, then bisection).
  template <class F>
  static std::optional<double> crossing(const Cubic& q, F f) {
    constexpr int kGrid = 16;
    std::optional<double> best;
    double prev_t = 1.0 / kGrid, prev = f(q.eval(prev_t));
    for (int k = 2; k < kGrid; ++k) {
      const double t = double(k) / kGrid, v = f(q.eval(t));
      if ((prev < 0) != (v < 0)) {
        double lo = prev_t, hi = t, flo = prev;
        for (int it = 0; it < 40; ++it) {
          const double m = (lo + hi) / 2, fm = f(q.eval(m));
          if ((fm < 0) == (flo < 0)) lo = m, flo = fm; else hi = m;
        }
        const double root = (lo + hi) / 2;
        if (!best || std::abs(root - 0.5) < std::abs(*best - 0.5)) best = root;
      }
      prev_t = t;
      prev = v;
    }
    return best;
  }

  /// The arc from p with unit tangent u through j (or the segment, if j is on the tangent line),
  /// appended to recs; `reversed`: the arc is built from the far end and appended turned around.
  static bool arc_from(Point p, Vec u, Point j, std::vector<CurveRecord>& recs, bool reversed) {
    const Vec d = j - p;
    const double ch2 = dot(d, d), h = dot(perp(u), d);
    if (!(ch2 > 0) || !(dot(u, d) > 0)) return false;  // a sweep >= 180 degrees
    if (std::abs(h) <= 1e-9 * std::sqrt(ch2)) {
      recs.push_back(reversed ? Segment{j, p} : Segment{p, j});
      return true;
    }
    const double rho = ch2 / (2 * h);
    const Point c = p + rho * perp(u);
    const double r = std::abs(rho);
    const Point m = c + r * unit((p - c) + (j - c));
    if (!is_finite(m) || m == p || m == j) return false;
    recs.push_back(reversed ? ArcRecord{j, m, p} : ArcRecord{p, m, j});
    return true;
  }

  double target_;
  bool lines_only_;
  ApproxStats& stats_;
};

void count(const std::vector<CurveRecord>& recs, ApproxStats& stats) {
  for (const auto& r : recs) {
    if (std::holds_alternative<Segment>(r)) ++stats.segments;
    else if (std::holds_alternative<ArcRecord>(r)) ++stats.arcs;
    else ++stats.circles;
  }
}

/// Parameters in (0, 1) where the curvature changes sign or the curve has a cusp:
/// roots of cross(B', B'') = C + B t + A t^2.
std::vector<double> split_parameters(const Cubic& b) {
  const Vec a1 = b.p[1] - b.p[0], b1 = b.p[2] - 2 * Vec{b.p[1].x, b.p[1].y} + b.p[0];
  const Vec c1 = b.p[3] - 3 * Vec{b.p[2].x, b.p[2].y} + 3 * Vec{b.p[1].x, b.p[1].y} - b.p[0];
  const double A = cross(b1, c1), B = cross(a1, c1), C = cross(a1, b1);
  std::vector<double> roots;
  const double scale = std::abs(A) + std::abs(B) + std::abs(C);
  if (!(scale > 0)) return roots;
  if (std::abs(A) <= 1e-12 * scale) {
    if (std::abs(B) > 1e-12 * scale) roots.push_back(-C / B);
  } else {
    const double disc = B * B - 4 * A * C;
    if (disc >= 0) {
      const double s = std::sqrt(disc), qq = -(B + (B < 0 ? -s : s)) / 2;
      roots.push_back(qq / A);
      if (qq != 0) roots.push_back(C / qq);
    }
  }
  std::vector<double> out;
  for (double t : roots)
    if (t > 1e-6 && t < 1 - 1e-6) out.push_back(t);
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end(), [](double x, double y) { return y - x < 1e-6; }), out.end());
  return out;
}

/// Greedy: from t0, the longest certified piece (galloping, then bisection to 3 %), repeatedly.
void greedy_span(const Cubic& b, double s0, double s1, Point start, Point end, Fitter& fitter,
                 std::vector<CurveRecord>& out, ApproxStats& stats) {
  double t0 = s0, step = s1 - s0;
  Point pa = start;
  bool prev_corner = false;
  while (t0 < s1) {
    const Vec ua = tangent_at(b, t0, true);
    auto attempt = [&](double t1, bool corner_ok = false) -> std::optional<Fit> {
      const Point pb = t1 == s1 ? end : b.eval(t1);
      if (pb == pa) return std::nullopt;
      Cubic q = b.sub(t0, t1);
      q.p[0] = pa;
      q.p[3] = pb;
      auto f = fitter.fit(q, ua, tangent_at(b, t1, false), false);
      if (!f && corner_ok) {
        f = fitter.fit(q, ua, tangent_at(b, t1, false), true);
        if (f) f->corner = true;
      }
      return f;
    };
    std::optional<Fit> best;
    double lo = t0, hi = kInf;
    double t1 = std::min(s1, t0 + 2 * step);
    for (;;) {  // gallop up (after a corner segment, segments may continue across the hairpin)
      if (auto f = attempt(t1, prev_corner)) {
        best = std::move(f);
        lo = t1;
        if (t1 == s1) break;
        t1 = std::min(s1, t0 + 2 * (t1 - t0));
      } else {
        hi = t1;
        break;
      }
    }
    while (!best && hi - t0 > 1e-12) {  // halve down to the first success
      t1 = t0 + (hi - t0) / 2;
      // Far down, accept a segment even if it makes a corner (counted in stats.corners).
      const bool corner_ok = prev_corner || hi - t0 < 1e-4 * (s1 - s0);
      if (auto f = attempt(t1, corner_ok)) {
        best = std::move(f);
        lo = t1;
      } else {
        hi = t1;
      }
    }
    if (!best) {
      // The rest of the curve may lie within rounding of where we are: its extent is below the
      // resolution of its coordinates, so every point of it evaluates to pa and no piece can be
      // fitted. Its control points bound it in a ball around pa; when that ball is well inside the
      // tolerance, the chord to `end` (or nothing, if pa is already there) is certified by it.
      Cubic rest = b.sub(t0, s1);
      rest.p[0] = pa;
      rest.p[3] = end;
      double r = 0;
      for (const Point& c : rest.p) r = std::max(r, norm(c - pa));
      if (r <= fitter.target() / 2) {
        if (end != pa) {
          out.push_back(Segment{pa, end});
          ++stats.segments;
        }
        stats.max_bound = std::max(stats.max_bound, r);
        break;
      }
    }
    if (!best) {  // nothing certifiable: emit the chord of the tiny rest (counted, never silent)
      const double tn = std::min(s1, t0 + std::max(1e-12, hi - t0));
      const Point pb = tn == s1 ? end : b.eval(tn);
      if (pb != pa) out.push_back(Segment{pa, pb});
      ++stats.uncertified;
      ++stats.segments;
      pa = pb;
      t0 = tn;
      continue;
    }
    while (hi != kInf && hi - lo > 0.03 * (lo - t0)) {  // refine the end
      const double m = (lo + hi) / 2;
      if (auto f = attempt(m, best->corner)) {
        best = std::move(f);
        lo = m;
      } else {
        hi = m;
      }
    }
    prev_corner = best->corner;
    stats.corners += best->corner;
    stats.max_bound = std::max(stats.max_bound, best->bound);
    count(best->records, stats);
    pa = lo == s1 ? end : std::visit([](const auto& r) -> Point {
      if constexpr (std::is_same_v<std::decay_t<decltype(r)>, CircleRecord>) return r.centre;
      else return r.target;
    }, best->records.back());
    for (auto& r : best->records) out.push_back(std::move(r));
    step = lo - t0;
    t0 = lo;
  }
}

/// Exactly collinear control points: the curve runs along a line, possibly turning back; emit
/// the segments between its turning points (exact cover of the same point set).
bool collinear_cubic(const Cubic& c, std::vector<CurveRecord>& out, ApproxStats& stats) {
  const Point p0 = c.p[0], p3 = c.p[3];
  Point base = p0, other = p3;
  if (base == other) other = c.p[1] != base ? c.p[1] : c.p[2];
  if (base == other) return false;
  for (const Point& p : c.p)
    if (orientation(base, other, p) != Sign::Zero) return false;
  // turning points: roots of d/dt (B(t) - p0).dir, a quadratic
  const Vec dir = other - base;
  double w[4];
  for (int i = 0; i < 4; ++i) w[i] = dot(c.p[i] - base, dir);
  const double a0 = w[1] - w[0], a1 = w[2] - w[1], a2 = w[3] - w[2];  // B' / 3 in Bernstein
  const double A = a0 - 2 * a1 + a2, B = 2 * (a1 - a0), C = a0;
  std::vector<double> ts;
  if (A != 0) {
    const double disc = B * B - 4 * A * C;
    if (disc > 0) {
      const double s = std::sqrt(disc);
      ts = {(-B - s) / (2 * A), (-B + s) / (2 * A)};
    }
  } else if (B != 0) {
    ts = {-C / B};
  }
  std::sort(ts.begin(), ts.end());
  Point prev = p0;
  for (double t : ts) {
    if (!(t > 0 && t < 1)) continue;
    const Point q = c.eval(t);
    if (q != prev && q != p3) {
      out.push_back(Segment{prev, q});
      ++stats.segments;
      prev = q;
    }
  }
  if (prev != p3) {
    out.push_back(Segment{prev, p3});
    ++stats.segments;
  }
  return true;
}

// ---- the seed's rules, for comparison ------------------------------------------------------

/// The seed's 2-degree rule: consecutive segments differ in direction by at most `angle`. The
/// span's tangent turning (unwrapped over 256 samples) is cut into ceil(turn / angle) equal parts.
void angle_lines(const Cubic& b, double s0, double s1, Point start, Point end, double angle,
                 std::vector<CurveRecord>& out, ApproxStats& stats) {
  constexpr int kSamples = 256;
  double acc[kSamples + 1];
  Vec prev = tangent_at(b, s0, true);
  acc[0] = 0;
  for (int i = 1; i <= kSamples; ++i) {
    const double t = s0 + (s1 - s0) * i / kSamples;
    const Vec u = tangent_at(b, t, i < kSamples);
    acc[i] = acc[i - 1] + std::abs(std::atan2(cross(prev, u), dot(prev, u)));
    prev = u;
  }
  const long n = std::max(1L, static_cast<long>(std::ceil(acc[kSamples] / angle - 1e-9)));
  Point p = start;
  int j = 0;
  for (long k = 1; k <= n; ++k) {
    Point q = end;
    if (k < n) {
      const double want = acc[kSamples] * double(k) / double(n);
      while (j < kSamples && acc[j + 1] < want) ++j;
      const double f = acc[j + 1] > acc[j] ? (want - acc[j]) / (acc[j + 1] - acc[j]) : 0;
      q = b.eval(s0 + (s1 - s0) * (j + f) / kSamples);
    }
    if (q != p) {
      out.push_back(Segment{p, q});
      ++stats.segments;
      p = q;
    }
  }
}

/// The seed's Algorithm 1: joint nearest to B(1/2), error sampled at 17 values of t (one-sided),
/// split where it is largest.
void seed_biarcs(const Cubic& q, double tol, int depth, std::vector<CurveRecord>& out, ApproxStats& stats) {
  const Point a = q.p[0], b = q.p[3];
  const double tiny = 1e-12 * (1 + q.magnitude());
  Point p1 = q.p[1], p2 = q.p[2];
  auto segment = [&] {
    if (a != b) {
      out.push_back(Segment{a, b});
      ++stats.segments;
    }
  };
  auto split = [&](double t) {
    Cubic l = q.sub(0, t), r = q.sub(t, 1);
    r.p[0] = l.p[3];
    seed_biarcs(l, tol, depth + 1, out, stats);
    seed_biarcs(r, tol, depth + 1, out, stats);
  };
  if ((norm(p1 - a) < tiny && norm(b - p2) < tiny) || depth > 30) return segment();
  if (norm(p1 - a) < tiny) p1 = p2;
  if (norm(b - p2) < tiny) p2 = p1;
  const Vec u0 = unit(p1 - a), u1 = unit(b - p2);
  if (std::abs(cross(u0, u1)) < 1e-12) {
    if (std::abs(cross(u0, p2 - a)) <= tiny * norm(p2 - a)) return segment();
    return split(0.5);
  }
  const double ec = dot(u0, u1), es = cross(u0, u1);
  const Vec ea{ec * a.x - es * a.y, es * a.x + ec * a.y}, num = ea - b;
  const double dr = ec - 1, di = es, den = dr * dr + di * di;
  const Point c2{(num.x * dr + num.y * di) / den, (num.y * dr - num.x * di) / den};
  const double r2 = norm(a - c2);
  const Point j = c2 + r2 * unit(q.eval(0.5) - c2);
  std::vector<CurveRecord> recs;
  auto arc = [&](Point p, Vec u, Point to, bool rev) {
    const Vec d = to - p;
    const double h = dot(perp(u), d);
    if (std::abs(h) <= 1e-12 * norm(d) || !(dot(d, d) > 0)) {
      recs.push_back(rev ? Segment{to, p} : Segment{p, to});
      return;
    }
    const double rho = dot(d, d) / (2 * h), r = std::abs(rho);
    const Point c = p + rho * perp(u);
    const Vec bis = (p - c) + (to - c);
    Point m;
    if (norm(bis) <= 1e-12 * r) m = c + r * u;                 // a half circle
    else m = c + r * unit(dot(u, d) > 0 ? bis : -bis);         // the far side for sweeps > 180
    recs.push_back(rev ? CurveRecord{ArcRecord{to, m, p}} : CurveRecord{ArcRecord{p, m, to}});
  };
  if (j == a || j == b || !is_finite(j)) return split(0.5);
  arc(a, u0, j, false);
  arc(b, -u1, j, true);
  // Sampled one-sided error (the seed's line 31-33).
  double worst = -1, worst_t = 0.5;
  for (int k = 1; k < 16; ++k) {
    const double t = k / 16.0;
    const Point s = q.eval(t);
    double d = kInf;
    for (const auto& r : recs) d = std::min(d, record_distance(r, s));
    if (d > worst) worst = d, worst_t = t;
  }
  if (worst <= tol) {
    count(recs, stats);
    for (auto& r : recs) out.push_back(std::move(r));
    return;
  }
  split(worst_t);
}

// ---- arcs, ellipses, circles -----------------------------------------------------------------

/// Circular arc pieces of sweep <= 180 degrees through the arc (exact: the points are on it up to
/// rounding), or chords (Lines: sagitta r(1 - cos(phi/2)) <= target).
void circular_arc(const Piece& p, const ApproxOptions& o, double target, std::vector<CurveRecord>& out,
                  ApproxStats& stats) {
  const double sweep = std::abs(p.dtheta);
  long n = 0;
  if (o.method == Method::Lines) {
    const double half = std::acos(std::max(-1.0, 1 - target / p.radius));
    n = static_cast<long>(std::ceil(sweep / (2 * half)));
    n = std::max(n, static_cast<long>(std::ceil(sweep / kPi - 1e-12)));
  } else if (o.method == Method::AngleLines) {
    n = static_cast<long>(std::ceil(sweep / (o.angle_deg * kPi / 180)));
  } else {
    n = static_cast<long>(std::ceil(sweep / kPi - 1e-12));
  }
  n = std::max(1L, std::min(n, 1L << 24));
  const bool lines = o.method == Method::Lines || o.method == Method::AngleLines;
  Point prev = p.from;
  for (long i = 1; i <= n; ++i) {
    const Point next = i == n ? p.to : p.arc_point(p.theta0 + p.dtheta * double(i) / double(n));
    if (lines) {
      if (next != prev) {
        out.push_back(Segment{prev, next});
        ++stats.segments;
      }
    } else {
      const Point mid = p.arc_point(p.theta0 + p.dtheta * (double(i) - 0.5) / double(n));
      out.push_back(ArcRecord{prev, mid, next});
      ++stats.arcs;
    }
    prev = next;
  }
  if (o.method == Method::Lines) {
    const double half = sweep / double(n) / 2;
    stats.max_bound = std::max(stats.max_bound, p.radius * (1 - std::cos(half)));
  }
}

/// A certified bound on the distance between the unit arc of angle phi and its standard cubic.
double unit_cubic_error(double phi, double limit) {
  const double k = 4.0 / 3.0 * std::tan(phi / 4);
  const Point a{std::cos(phi / 2), -std::sin(phi / 2)}, b{a.x, -a.y};
  const Cubic c{{a, a + k * Vec{-a.y, a.x}, b + k * Vec{b.y, -b.x}, b}};
  const Point m{1, 0};
  const std::vector<CurveRecord> arc{ArcRecord{a, m, b}};
  return certified_distance(c, arc, limit);
}

/// Elliptical arcs: the affine image of the unit circle. Lines: chords of the parameter, with the
/// unit-circle sagitta times the largest stretch. Biarc: cubics within target/4 (the unit-circle
/// error times the stretch), then biarcs within the rest.
void elliptical_arc(const Piece& p, const ApproxOptions& o, double tol, double target, std::vector<CurveRecord>& out,
                    ApproxStats& stats) {
  const double sweep = std::abs(p.dtheta), stretch = p.ellipse.max_stretch();
  auto point = [&](long i, long n) { return i == 0 ? p.from : i == n ? p.to : p.arc_point(p.theta0 + p.dtheta * double(i) / double(n)); };
  if (o.method == Method::Lines || o.method == Method::AngleLines) {
    long n = 0;
    if (o.method == Method::Lines) {
      const double half = std::acos(std::max(-1.0, 1 - target / stretch));
      n = std::max(static_cast<long>(std::ceil(sweep / (2 * half))), static_cast<long>(std::ceil(sweep / kPi - 1e-12)));
      stats.max_bound = std::max(stats.max_bound, stretch * (1 - std::cos(sweep / std::max(1L, n) / 2)));
    } else {
      n = static_cast<long>(std::ceil(sweep / (o.angle_deg * kPi / 180)));
    }
    n = std::max(1L, std::min(n, 1L << 24));
    spend(n / 64);
    for (long i = 0; i < n; ++i) {
      const Point a = point(i, n), b = point(i + 1, n);
      if (a != b) {
        out.push_back(Segment{a, b});
        ++stats.segments;
      }
    }
    return;
  }
  long n = std::max(1L, static_cast<long>(std::ceil(sweep / (kPi / 2))));
  double e = 0;
  for (;;) {
    e = stretch * unit_cubic_error(sweep / double(n), tol / 4 / stretch);
    if (e <= tol / 4 || n > (1L << 20)) break;
    n *= 2;
  }
  spend(n);
  ApproxOptions inner = o;
  inner.tolerance = tol - e;
  const double phi = p.dtheta / double(n), k = 4.0 / 3.0 * std::tan(phi / 4);
  for (long i = 0; i < n; ++i) {
    const double th0 = p.theta0 + phi * double(i), th1 = th0 + phi;
    const Vec d0 = p.ellipse.apply_linear({-std::sin(th0), std::cos(th0)});
    const Vec d1 = p.ellipse.apply_linear({-std::sin(th1), std::cos(th1)});
    const Point a = point(i, n), b = point(i + 1, n);
    const Cubic c{{a, a + k * d0, b - k * d1, b}};
    ApproxStats local;
    approximate_cubic(c, inner, out, local);
    stats.arcs += local.arcs;
    stats.segments += local.segments;
    stats.uncertified += local.uncertified;
    stats.fits_tried += local.fits_tried;
    stats.certify_nodes += local.certify_nodes;
    stats.max_bound = std::max(stats.max_bound, local.max_bound + e);
  }
}

}  // namespace

// ---- public ----------------------------------------------------------------------------------

double certified_distance(const Cubic& c, const std::vector<CurveRecord>& chain, double limit) {
  if (chain.empty() || chain.size() > 2) return kInf;
  Prim prims[2];
  for (std::size_t k = 0; k < chain.size(); ++k) {
    auto p = prim_of(chain[k]);
    if (!p) return kInf;
    prims[k] = *p;
  }
  if (chain.size() == 2 && prims[0].b != prims[1].a) return kInf;
  return Certifier(c, prims, static_cast<int>(chain.size()), limit, nullptr).run();
}

void approximate_cubic(const Cubic& c, const ApproxOptions& o, std::vector<CurveRecord>& out, ApproxStats& stats) {
  if (c.p[0] == c.p[1] && c.p[1] == c.p[2] && c.p[2] == c.p[3]) return;
  if (o.method == Method::SeedBiarc) return seed_biarcs(c, o.tolerance, 0, out, stats);
  if (o.method != Method::AngleLines && collinear_cubic(c, out, stats)) return;
  std::vector<double> cuts{0.0};
  if (o.split_inflections)
    for (double t : split_parameters(c)) cuts.push_back(t);
  cuts.push_back(1.0);
  std::vector<Point> pts;
  for (double t : cuts) pts.push_back(t == 0 ? c.p[0] : t == 1 ? c.p[3] : c.eval(t));
  if (o.method == Method::AngleLines) {
    for (std::size_t i = 0; i + 1 < cuts.size(); ++i)
      angle_lines(c, cuts[i], cuts[i + 1], pts[i], pts[i + 1], o.angle_deg * kPi / 180, out, stats);
    return;
  }
  Fitter fitter(target_for(o.tolerance, c.magnitude()), o.method == Method::Lines, stats);
  for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
    greedy_span(c, cuts[i], cuts[i + 1], pts[i], pts[i + 1], fitter, out, stats);
  }
}

void approximate_piece(const Piece& p, const ApproxOptions& o, std::vector<CurveRecord>& out, ApproxStats& stats) {
  ++stats.input[static_cast<std::size_t>(p.kind)];
  const double mag = std::max({std::abs(p.from.x), std::abs(p.from.y), std::abs(p.to.x), std::abs(p.to.y),
                               std::abs(p.centre.x) + p.radius, std::abs(p.centre.y) + p.radius});
  const double target = target_for(o.tolerance, mag);
  switch (p.kind) {
    case CurveKind::Line:
      if (p.from != p.to) {
        out.push_back(Segment{p.from, p.to});
        ++stats.segments;
      }
      return;
    case CurveKind::Quadratic:
    case CurveKind::Cubic:
      return approximate_cubic(p.cubic, o, out, stats);
    case CurveKind::CircularArc:
      return circular_arc(p, o, target, out, stats);
    case CurveKind::EllipticalArc:
      return elliptical_arc(p, o, o.tolerance, target, out, stats);
    case CurveKind::Circle: {
      if (o.method == Method::Biarc || o.method == Method::SeedBiarc) {
        out.push_back(CircleRecord{p.centre, p.radius});
        ++stats.circles;
        return;
      }
      // A polygon: n >= 3 chords of equal angle.
      long n = 0;
      if (o.method == Method::Lines) {
        n = static_cast<long>(std::ceil(2 * kPi / (2 * std::acos(std::max(-1.0, 1 - target / p.radius)))));
      } else {
        n = static_cast<long>(std::ceil(360 / o.angle_deg));
      }
      n = std::max(3L, std::min(n, 1L << 24));
      const Point first{p.centre.x + p.radius, p.centre.y};
      Point prev = first;
      for (long i = 1; i <= n; ++i) {
        const double th = 2 * kPi * double(i) / double(n);
        const Point next = i == n ? first : Point{p.centre.x + p.radius * std::cos(th), p.centre.y + p.radius * std::sin(th)};
        out.push_back(Segment{prev, next});
        ++stats.segments;
        prev = next;
      }
      if (o.method == Method::Lines) stats.max_bound = std::max(stats.max_bound, p.radius * (1 - std::cos(kPi / double(n))));
      return;
    }
  }
}

double extent(const std::vector<Subpath>& subpaths) {
  // The curves lie in the hull of their control points (cubics), within radius of their centre
  // (arcs) or within the image of the unit disc (ellipses): the ends alone can hide a control
  // point at 1e86 (found by fuzz_svg_path), and with it a curve that no tolerance fits.
  double mag = 0;
  const auto grow = [&](Point q) { mag = std::max({mag, std::abs(q.x), std::abs(q.y)}); };
  for (const Subpath& s : subpaths)
    for (const Piece& p : s.pieces) {
      grow(p.from);
      grow(p.to);
      switch (p.kind) {
        case CurveKind::Quadratic:
        case CurveKind::Cubic:
          for (const Point& q : p.cubic.p) grow(q);
          break;
        case CurveKind::CircularArc:
        case CurveKind::Circle:
          grow({std::abs(p.centre.x) + std::abs(p.radius), std::abs(p.centre.y) + std::abs(p.radius)});
          break;
        case CurveKind::EllipticalArc: {
          const Affine& m = p.ellipse;
          grow({std::abs(m.e) + std::abs(m.a) + std::abs(m.c), std::abs(m.f) + std::abs(m.b) + std::abs(m.d)});
          break;
        }
        case CurveKind::Line: break;
      }
    }
  return mag;
}

std::optional<Error> check_options(const std::vector<Subpath>& subpaths, const ApproxOptions& o) {
  if (!(o.tolerance > 0) || !std::isfinite(o.tolerance))
    return Error{Error::Kind::Value, "tolerance must be a positive finite number", "", 0};
  if (o.method == Method::AngleLines && !(o.angle_deg > 0 && o.angle_deg <= 180))
    return Error{Error::Kind::Value, "angle must be in (0, 180] degrees", "", 0};
  const double mag = extent(subpaths);
  if (o.tolerance < 1e-10 * mag)
  {
    char buf[160];
    std::snprintf(buf, sizeof buf, "tolerance %g is too small for curves reaching coordinates of magnitude %g "
                  "(at least 1e-10 times it is needed in double precision)", o.tolerance, mag);
    return Error{Error::Kind::Value, buf, "", 0};
  }
  return std::nullopt;
}

Result<std::vector<CurveRecord>> approximate_subpaths(const std::vector<Subpath>& subpaths, const ApproxOptions& o,
                                                      ApproxStats& stats) {
  if (auto e = check_options(subpaths, o)) return *e;
  std::vector<CurveRecord> out;
  for (const Subpath& s : subpaths)
    for (const Piece& p : s.pieces)
      if (auto e = approximate_piece_limited(p, o, out, stats)) return *e;
  return out;
}

std::optional<Error> approximate_piece_limited(const Piece& p, const ApproxOptions& o, std::vector<CurveRecord>& out,
                                               ApproxStats& stats) {
  g_work_left = kWorkPerPiece;
  g_work_active = true;
  std::optional<Error> err;
  try {
    approximate_piece(p, o, out, stats);
  } catch (const WorkLimit&) {
    char buf[200];
    std::snprintf(buf, sizeof buf, "a curve (%s) needs more than %ld fits/spans at tolerance %g: too complex, raise the tolerance",
                  curve_kind_name(p.kind), kWorkPerPiece, o.tolerance);
    err = Error{Error::Kind::Value, buf, "", 0};
  }
  g_work_active = false;
  return err;
}

}  // namespace arcsweep::approx
