// The certifier (certifier.hpp), one template for the double filter and the interval proof. The
// proof is in docs/approx.md ("Why the bound holds"); the comments name its steps.
#include "certifier.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <type_traits>
#include <variant>

#include <arcsweep/kernel/interval.hpp>
#include <arcsweep/kernel/predicates.hpp>

namespace arcsweep::approx::detail {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The double geometry of geometry.hpp, overloaded below by the same operations on V<T>.
using approx::cross;
using approx::dot;
using approx::operator+;
using approx::operator-;
using approx::operator*;
using approx::perp;

double lo(double v) { return v; }
double hi(double v) { return v; }
double lo(const Interval& v) { return v.lo(); }
double hi(const Interval& v) { return v.hi(); }

/// Upper bounds of a + b, a * b and sqrt(max(a, 0)) (correctly rounded up: a certified enclosure).
double add_up(double a, double b) { return (Interval(a) + Interval(b)).hi(); }
double mul_up(double a, double b) { return (Interval(a) * Interval(b)).hi(); }
double sqrt_up(double a) { return sqrt(Interval(std::max(a, 0.0))).hi(); }

template <class T>
struct V {
  T x{}, y{};
};
template <class T> V<T> operator+(const V<T>& a, const V<T>& b) { return {a.x + b.x, a.y + b.y}; }
template <class T> V<T> operator-(const V<T>& a, const V<T>& b) { return {a.x - b.x, a.y - b.y}; }
template <class T> V<T> operator*(const T& s, const V<T>& a) { return {s * a.x, s * a.y}; }
template <class T> T dot(const V<T>& a, const V<T>& b) { return a.x * b.x + a.y * b.y; }
template <class T> T cross(const V<T>& a, const V<T>& b) { return a.x * b.y - a.y * b.x; }
template <class T> V<T> perp(const V<T>& a) { return {-a.y, a.x}; }
/// p - o for double points, in T (exact for intervals: an enclosure of the real difference).
template <class T> V<T> diff(Point p, Point o) { return {T(p.x) - T(o.x), T(p.y) - T(o.y)}; }
template <class T> V<T> vec(Point p) { return {T(p.x), T(p.y)}; }
V<double> of(Vec v) { return {v.x, v.y}; }

// ---- primitives: a record as the certifier sees it -------------------------------------------

/// A segment or an arc of sweep < 180 degrees, with tangent directions (direction of travel) at
/// its ends. Its "region" is {q : ua.(q-a) >= 0 and ub.(q-b) <= 0}: the slab of a segment, the
/// wedge of an arc. Inside it the distance to the primitive is |n.(q-a)| (segment) or
/// ||q-c| - r| (arc). Double: unit tangents. Interval: enclosures of exact tangent directions
/// (any positive length), of the unit normal, the centre and the radius.
template <class T>
struct Prim {
  bool line = true;
  Point a, b;
  V<T> ua, ub;
  V<T> n;          // segment: unit normal
  V<T> c;          // arc: centre
  V<T> v;          // arc: a - c (interval: without the cancellation of a large a)
  T r{};           // arc: radius
  double extra = 0;  // a very flat arc taken as its chord: an upper bound of the sagitta
};

Prim<double> line_prim(Point a, Point b) {
  Prim<double> p;
  p.a = a;
  p.b = b;
  const Vec u = unit(b - a);
  p.ua = p.ub = of(u);
  p.n = of(perp(u));
  return p;
}

Prim<Interval> exact_line_prim(Point a, Point b) {
  Prim<Interval> p;
  p.a = a;
  p.b = b;
  p.ua = p.ub = diff<Interval>(b, a);
  const Interval len = sqrt(dot(p.ua, p.ua));
  p.n = {-p.ua.y / len, p.ua.x / len};
  return p;
}

enum class RecordShape { None, Segment, Arc };
/// A record's points (m: an arc's middle point): None for circles and for zero-length records.
RecordShape shape_of(const CurveRecord& rec, Point& a, Point& m, Point& b) {
  if (const auto* s = std::get_if<Segment>(&rec)) {
    a = s->source;
    b = s->target;
    return a == b ? RecordShape::None : RecordShape::Segment;
  }
  const auto* arc = std::get_if<ArcRecord>(&rec);
  if (!arc) return RecordShape::None;
  a = arc->source;
  m = arc->mid;
  b = arc->target;
  return a == b ? RecordShape::None : RecordShape::Arc;
}

/// The double primitive of a record; nullopt if it is degenerate or an arc of sweep >= 180.
std::optional<Prim<double>> prim_of(const CurveRecord& rec) {
  Point a, m, b;
  const RecordShape shape = shape_of(rec, a, m, b);
  if (shape == RecordShape::None) return std::nullopt;
  if (shape == RecordShape::Segment) return line_prim(a, b);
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
    Prim<double> p = line_prim(a, b);
    p.extra = chord * chord / (4 * r);
    return p;
  }
  Prim<double> p;
  p.line = false;
  p.a = a;
  p.b = b;
  const Point c{double(a.x + ux), double(a.y + uy)};
  p.c = of(c);
  p.v = vec<double>(a) - p.c;
  p.r = r;
  const double orient = d > 0 ? 1 : -1;
  p.ua = of(orient * unit(perp(a - c)));
  p.ub = of(orient * unit(perp(b - c)));
  if (!(dot(p.ua, diff<double>(b, a)) > 0) || !(dot(p.ub, diff<double>(b, a)) > 0)) return std::nullopt;
  return p;
}

/// The centre of the circle through a, m and b, less a, enclosed, from am = m - a and ab = b - a
/// (the circumcentre formula on differences, so a large a costs no precision); NaN where the
/// enclosures cannot separate the points from a line.
V<Interval> circumcentre_offset(const V<Interval>& am, const V<Interval>& ab) {
  const Interval d = Interval(2) * cross(am, ab), b2 = dot(am, am), c2 = dot(ab, ab);
  return {(ab.y * b2 - am.y * c2) / d, (am.x * c2 - ab.x * b2) / d};
}

/// The exact primitive of a record, enclosed; nullopt where an enclosure is too wide to decide
/// (the caller then has no proof) or the record is degenerate or of sweep >= 180 degrees.
std::optional<Prim<Interval>> exact_prim_of(const CurveRecord& rec) {
  Point a, m, b;
  const RecordShape shape = shape_of(rec, a, m, b);
  if (shape == RecordShape::None) return std::nullopt;
  if (shape == RecordShape::Segment) return exact_line_prim(a, b);
  const Sign side = orientation(a, m, b);  // exact
  if (side == Sign::Zero) return exact_line_prim(a, b);  // collinear: the segment (as the kernel reads it)
  const V<Interval> am = diff<Interval>(m, a), ab = diff<Interval>(b, a), mb = diff<Interval>(b, m);
  const Interval cr = cross(am, ab), c2 = dot(ab, ab);
  // Circumradius |a-m| |m-b| |b-a| / (2 |cross|): needs no centre, so it also bounds flat arcs.
  const Interval abs_cr = cr.lo() > 0 ? cr : -cr;
  const Interval r = sqrt(dot(am, am)) * sqrt(dot(mb, mb)) * sqrt(c2) / (Interval(2) * abs_cr);
  if (!(r.lo() > 0)) return std::nullopt;
  if (!(r.hi() < 1e7 * sqrt(c2).lo())) {
    // Sagitta of a minor arc with chord L: r - sqrt(r^2 - L^2/4) <= L^2 / (4 r). (A flat arc
    // through a, m, b with m between a and b is minor.)
    if (!(dot(am, mb).lo() > 0)) return std::nullopt;  // the angle at m is obtuse: a minor arc
    Prim<Interval> p = exact_line_prim(a, b);
    p.extra = (c2 / (Interval(4) * r)).hi();
    return p;
  }
  const V<Interval> u = circumcentre_offset(am, ab);  // c - a
  Prim<Interval> p;
  p.line = false;
  p.a = a;
  p.b = b;
  p.c = vec<Interval>(a) + u;
  p.v = {-u.x, -u.y};
  p.r = sqrt(dot(u, u));
  const Interval orient(side == Sign::Positive ? 1.0 : -1.0);
  const V<Interval> ca{-u.x, -u.y}, cb = ab - u;  // a - c, b - c
  p.ua = orient * perp(ca);
  p.ub = orient * perp(cb);
  if (!(dot(p.ua, ab).lo() > 0) || !(dot(p.ub, ab).lo() > 0)) return std::nullopt;
  return p;
}

/// Distance from q to a double primitive (for sampling: rejection only).
double distance(const Prim<double>& p, Point q) {
  const V<double> qa = diff<double>(q, p.a), qb = diff<double>(q, p.b);
  if (dot(p.ua, qa) < 0 || dot(p.ub, qb) > 0) return std::min(norm(q - p.a), norm(q - p.b));
  if (p.line) return std::abs(dot(p.n, qa)) + p.extra;
  return std::abs(std::hypot(q.x - p.c.x, q.y - p.c.y) - p.r);
}

// ---- Bernstein polynomials -----------------------------------------------------------------

/// x / 2: exact in double arithmetic unless the result is subnormal (then widened by the least
/// subnormal, the most that halving can lose).
double half(double x) { return x / 2; }
Interval half(const Interval& x) {
  const double lo = x.lo() / 2, hi = x.hi() / 2;
  if (std::fabs(lo) >= 0x1p-1022 && std::fabs(hi) >= 0x1p-1022) return Interval(lo, hi);
  return Interval(lo - 0x1p-1074, hi + 0x1p-1074);
}

template <int N, class T>
struct Bern {
  T c[N + 1];
  /// Smallest lower / largest upper bound of the coefficients; NaN if any is NaN.
  double lo() const {
    double m = kInf;
    for (const T& v : c) {
      if (std::isnan(arcsweep::approx::detail::lo(v))) return std::numeric_limits<double>::quiet_NaN();
      m = std::min(m, arcsweep::approx::detail::lo(v));
    }
    return m;
  }
  double hi() const {
    double m = -kInf;
    for (const T& v : c) {
      if (std::isnan(arcsweep::approx::detail::hi(v))) return std::numeric_limits<double>::quiet_NaN();
      m = std::max(m, arcsweep::approx::detail::hi(v));
    }
    return m;
  }
  /// de Casteljau at 1/2.
  void halve(Bern& left, Bern& right) const {
    T w[N + 1];
    std::copy(c, c + N + 1, w);
    for (int k = 0; k <= N; ++k) {
      left.c[k] = w[0];
      right.c[N - k] = w[N - k];
      for (int i = 0; i < N - k; ++i) w[i] = half(w[i] + w[i + 1]);
    }
  }
};

template <class T>
Bern<3, T> linear_form(const Cubic& q, const V<T>& u, const V<T>& o) {  // u.(Q(t) - o)
  Bern<3, T> r;
  for (int i = 0; i < 4; ++i) r.c[i] = dot(u, vec<T>(q.p[i]) - o);
  return r;
}
template <class T>
Bern<3, T> linear_form(const Cubic& q, const V<T>& u, Point o) {
  Bern<3, T> r;
  for (int i = 0; i < 4; ++i) r.c[i] = dot(u, diff<T>(q.p[i], o));
  return r;
}

/// (Q(t) - o + s).(Q(t) - o) for constant s: the product of two cubics, degree 6.
template <class T>
Bern<6, T> quadratic_form(const Cubic& q, Point o, const V<T>& s) {
  static constexpr double C3[4] = {1, 3, 3, 1};
  static constexpr double C6[7] = {1, 6, 15, 20, 15, 6, 1};
  V<T> w[4], u[4];
  for (int i = 0; i < 4; ++i) {
    w[i] = diff<T>(q.p[i], o);
    u[i] = w[i] + s;
  }
  Bern<6, T> r{};
  for (T& c : r.c) c = T(0);
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) r.c[i + j] += T(C3[i] * C3[j]) * dot(u[i], w[j]);
  for (int k = 0; k <= 6; ++k) r.c[k] = r.c[k] / T(C6[k]);
  return r;
}

/// The same cubic polynomial in degree 6 (degree elevation three times).
template <class T>
Bern<6, T> elevate(const Bern<3, T>& p) {
  T c[7] = {p.c[0], p.c[1], p.c[2], p.c[3], T(0), T(0), T(0)};
  for (int n = 3; n < 6; ++n) {  // degree n -> n + 1
    T e[7];
    e[0] = c[0];
    e[n + 1] = c[n];
    for (int i = 1; i <= n; ++i) e[i] = (T(double(i)) * c[i - 1] + T(double(n + 1 - i)) * c[i]) / T(double(n + 1));
    std::copy(e, e + n + 2, c);
  }
  Bern<6, T> r;
  std::copy(c, c + 7, r.c);
  return r;
}

// ---- the certifier ---------------------------------------------------------------------------

/// The polynomials of one parameter interval (docs/approx.md, step 2).
template <class T>
struct Node {
  Bern<3, T> sa, sb;   // start-region and end-region sides
  Bern<3, T> sl[2];    // the joint line of each primitive: P0's end side, P1's start side
  Bern<3, T> h[2];     // arcs, proof only: (J - c_k).(Q - c_k), which side of its centre Q is
  Bern<6, T> d[2];     // arcs: g = |Q-c|^2 - r^2; segments: n.(Q-a) (degree 3, elevated)
  Bern<6, T> ea, eb;   // |Q-a|^2 and |Q-b|^2, for the ends (a curve may overshoot its end point)
};

template <class T>
class Certifier {
  static constexpr bool kExact = std::is_same_v<T, Interval>;

 public:
  Certifier(const Cubic& q, const Prim<T>* prims, int count, double target, const Prim<double>* sample,
            ApproxStats* stats)
      : q_(q), p_(prims), count_(count), target_(target), sample_(sample), stats_(stats) {}

  /// A proven bound <= target, or +infinity.
  double run() {
    // Preconditions of the proof (step 1): the curve starts and ends on the chain's ends, arcs are
    // larger than the target (the curve cannot pass through a centre), and for two primitives the
    // ends lie strictly on either side of both joint lines.
    if (q_.p[0] != p_[0].a || q_.p[3] != p_[count_ - 1].b) return kInf;
    if (count_ == 2 && p_[0].b != p_[1].a) return kInf;
    for (int k = 0; k < count_; ++k)
      if (!p_[k].line && !(lo(p_[k].r) > target_)) return small();
    const double b = regions();
    return b <= target_ ? b : small();
  }

 private:
  static constexpr int kMaxDepth = 18;

  /// A fit smaller than the target (a tiny curve, arcs of radius below it): every point of the
  /// curve is within R_Q of a (its control points' ball), every point of the chain within R_C
  /// (a primitive of sweep <= 180 degrees is no farther from its start than its end is, so
  /// R_C <= |J - a| + |b - J|), and a is on both: the distance is at most max(R_Q, R_C).
  double small() const {
    const Point a = p_[0].a;
    double r = 0;
    for (const Point& c : q_.p) r = std::max(r, distance_up(a, c));
    const double chain =
        count_ == 1 ? distance_up(a, p_[0].b) : add_up(distance_up(a, p_[0].b), distance_up(p_[1].a, p_[1].b));
    r = std::max(r, chain);
    return r <= target_ ? r : kInf;
  }

  /// The proof by regions (steps 2 to 4).
  double regions() {
    Node<T> root{};
    root.sa = linear_form(q_, p_[0].ua, p_[0].a);
    root.sb = linear_form(q_, p_[count_ - 1].ub, p_[count_ - 1].b);
    if (count_ == 2) {
      root.sl[0] = linear_form(q_, p_[0].ub, p_[0].b);
      root.sl[1] = linear_form(q_, p_[1].ua, p_[1].a);
      for (const auto& s : root.sl)
        if (!(hi(s.c[0]) < 0) || !(lo(s.c[3]) > 0)) return kInf;
      if constexpr (kExact) {
        // The records' tangents at the joint agree only up to rounding: theta between them.
        const V<Interval>& u0 = p_[0].ub;
        const V<Interval>& u1 = p_[1].ua;
        if (!(dot(u0, u1).lo() > 0)) return kInf;
        const Interval cr = cross(u0, u1), sin = sqrt(square(cr) / (dot(u0, u0) * dot(u1, u1)));
        const Interval den = Interval(1) - Interval(2) * sin;
        if (!(den.lo() > 0)) return kInf;
        factor_ = (Interval(1) / den).hi();
        if (!(factor_ >= 1)) return kInf;
        for (int k = 0; k < 2; ++k) {
          if (p_[k].line) continue;
          // (J - c).(Q - c) = w.(Q - a) + w.v with w = J - c = (J - a) + v.
          const V<Interval> w = diff<Interval>(p_[0].b, p_[k].a) + p_[k].v;
          root.h[k] = linear_form(q_, w, p_[k].a);
          const Interval off = dot(w, p_[k].v);
          for (Interval& c : root.h[k].c) c += off;
        }
      }
    }
    for (int k = 0; k < count_; ++k) {
      const Prim<T>& p = p_[k];
      if (p.line) {
        root.d[k] = elevate(linear_form(q_, p.n, p.a));
      } else if constexpr (kExact) {
        // |Q - c|^2 - r^2 = (W + 2v).W with W = Q - a, v = a - c, since r = |v| exactly.
        root.d[k] = quadratic_form(q_, p.a, T(2) * p.v);
      } else {
        root.d[k] = quadratic_form(q_, p.a, T(2) * p.v);
        // The double circle has |a - c| = r up to rounding; fold the difference in.
        const double va = std::hypot(p.a.x - p.c.x, p.a.y - p.c.y);
        const double corr = (va - p.r) * (va + p.r);
        for (double& c : root.d[k].c) c += corr;
      }
    }
    root.ea = quadratic_form(q_, p_[0].a, V<T>{T(0), T(0)});
    root.eb = quadratic_form(q_, p_[count_ - 1].b, V<T>{T(0), T(0)});
    worst_ = 0;
    if (!visit(root, 0, 0.0, 1.0)) return kInf;
    return worst_;
  }

  /// Upper bound of the distance to primitive k over the node, from its polynomial.
  double dbound(const Node<T>& n, int k) const {
    const Prim<T>& p = p_[k];
    if (p.line) {
      const double m = std::max(std::abs(n.d[k].lo()), std::abs(n.d[k].hi()));
      return kExact ? add_up(m, p.extra) : m + p.extra;
    }
    const double glo = n.d[k].lo(), ghi = n.d[k].hi();
    // d^2 = r^2 + g, so |d - r| = |g| / (d + r).
    if constexpr (kExact) {
      const Interval r = p.r;
      const double up = ghi > 0 ? (Interval(ghi) / (sqrt(square(r) + Interval(ghi)) + r)).hi() : 0;
      const double down = glo < 0 ? (-Interval(glo) / (sqrt(square(r) + Interval(glo)) + r)).hi() : 0;
      if (std::isnan(glo) || std::isnan(ghi)) return kInf;
      return std::max(up, down);
    } else {
      const double r = p.r;
      const double up = ghi > 0 ? ghi / (std::sqrt(r * r + ghi) + r) : 0;
      const double down = glo < 0 ? -glo / (std::sqrt(std::max(0.0, r * r + glo)) + r) : 0;
      return std::max(up, down);
    }
  }

  /// Whether a point of the node in the thin wedge between the two joint lines may be projected
  /// onto primitive k's joint line: always for a segment; for an arc, when it is on J's side of
  /// the centre (docs/approx.md, "Rounding"). The double filter assumes it.
  bool projectable(const Node<T>& n, int k) const {
    if constexpr (kExact) return p_[k].line || n.h[k].lo() >= 0;
    return true;
  }
  double scaled(double d) const { return factor_ == 1 ? d : mul_up(factor_, d); }

  double chain_distance(Point q) const {
    double d = kInf;
    for (int k = 0; k < count_; ++k) d = std::min(d, distance(sample_[k], q));
    return d;
  }

  bool visit(const Node<T>& n, int depth, double t0, double t1) {
    if (stats_) ++stats_->certify_nodes;
    double err = kInf;
    if (n.sa.lo() >= 0 && n.sb.hi() <= 0) {  // every point of this piece is in some region
      if (count_ == 1) {
        err = dbound(n, 0);
      } else {
        const bool all0 = n.sl[0].hi() <= 0, may0 = !(n.sl[0].lo() > 0);
        const bool all1 = n.sl[1].lo() >= 0, may1 = !(n.sl[1].hi() < 0);
        if (all0 && !may1) {
          err = dbound(n, 0);  // in P0's region only
        } else if (all1 && !may0) {
          err = dbound(n, 1);
        } else if (all0) {  // also where P1's region begins: its distance via P0's
          if (projectable(n, 0)) err = scaled(dbound(n, 0));
        } else if (all1) {
          if (projectable(n, 1)) err = scaled(dbound(n, 1));
        } else if (projectable(n, 0) || projectable(n, 1)) {
          err = scaled(std::max(dbound(n, 0), dbound(n, 1)));
        }
      }
    }
    // Step 3: near the chain's ends the curve may leave the regions (overshoot at a cusp); there
    // it suffices to stay within the target of the end point itself.
    const bool before = count_ == 1 || (n.sl[0].hi() < 0 && n.sl[1].hi() < 0);
    const bool after = count_ == 1 || (n.sl[0].lo() > 0 && n.sl[1].lo() > 0);
    if (!(err <= target_) && depth > 0 && t0 == 0 && before)
      err = std::min(err, kExact ? sqrt_up(n.ea.hi()) : std::sqrt(std::max(0.0, n.ea.hi())));
    if (!(err <= target_) && depth > 0 && t1 == 1 && after)
      err = std::min(err, kExact ? sqrt_up(n.eb.hi()) : std::sqrt(std::max(0.0, n.eb.hi())));
    if (err <= target_) {
      worst_ = std::max(worst_, err);
      return true;
    }
    // A curve point farther than the target from the chain: no refinement can help.
    if (sample_ && (chain_distance(q_.eval(t0)) > target_ || chain_distance(q_.eval(t1)) > target_)) return false;
    if (depth >= kMaxDepth) return false;
    Node<T> l, r;
    n.sa.halve(l.sa, r.sa);
    n.sb.halve(l.sb, r.sb);
    for (int k = 0; k < count_; ++k) {
      n.d[k].halve(l.d[k], r.d[k]);
      if (count_ == 2) {
        n.sl[k].halve(l.sl[k], r.sl[k]);
        if (kExact) n.h[k].halve(l.h[k], r.h[k]);
      }
    }
    if (t0 == 0) n.ea.halve(l.ea, r.ea);  // needed only on the nodes touching the ends
    if (t1 == 1) n.eb.halve(l.eb, r.eb);
    const double tm = (t0 + t1) / 2;
    return visit(l, depth + 1, t0, tm) && visit(r, depth + 1, tm, t1);
  }

  const Cubic& q_;
  const Prim<T>* p_;
  int count_;
  double target_;
  const Prim<double>* sample_;
  ApproxStats* stats_;
  double factor_ = 1;  // 1 / (1 - 2 sin theta): the joint tangents' disagreement (proof only)
  double worst_ = 0;
};

/// Upper bound of |d|.
double norm_up(const V<Interval>& d) { return sqrt(dot(d, d)).hi(); }

/// Exact control points of b restricted to [t0, t1] (blossoms b(t0^(3-i), t1^i)), enclosed.
void restriction(const Cubic& b, double t0, double t1, V<Interval> out[4]) {
  for (int i = 0; i < 4; ++i) {
    V<Interval> w[4];
    for (int k = 0; k < 4; ++k) w[k] = vec<Interval>(b.p[k]);
    for (int level = 0; level < 3; ++level) {
      const Interval u(level < 3 - i ? t0 : t1), v = Interval(1) - u;
      for (int k = 0; k + level < 3; ++k) w[k] = v * w[k] + u * w[k + 1];
    }
    out[i] = w[0];
  }
}

}  // namespace

double certify_fast(const Cubic& q, const CurveRecord* chain, int count, double target, ApproxStats* stats) {
  if (count < 1 || count > 2) return kInf;
  Prim<double> prims[2];
  for (int k = 0; k < count; ++k) {
    auto p = prim_of(chain[k]);
    if (!p) return kInf;
    prims[k] = *p;
  }
  // Quick rejection: a sampled distance is a lower bound of the true one.
  for (int k = 0; k < 8; ++k) {
    const Point s = q.eval((k + 0.5) / 8);
    double d = kInf;
    for (int i = 0; i < count; ++i) d = std::min(d, distance(prims[i], s));
    if (d > target) return kInf;
  }
  return Certifier<double>(q, prims, count, target, prims, stats).run();
}

double certify_exact(const Cubic& q, const CurveRecord* chain, int count, double target, ApproxStats* stats) {
  if (count < 1 || count > 2 || !(target > 0)) return kInf;
  Prim<Interval> prims[2];
  Prim<double> sample[2];
  bool sampled = true;
  for (int k = 0; k < count; ++k) {
    auto p = exact_prim_of(chain[k]);
    if (!p) return kInf;
    prims[k] = *p;
    auto s = prim_of(chain[k]);
    if (s) sample[k] = *s;
    sampled = sampled && s.has_value();
  }
  return Certifier<Interval>(q, prims, count, target, sampled ? sample : nullptr, stats).run();
}

double prove_piece(const Cubic& b, double t0, double t1, const Cubic& q, const CurveRecord* chain, int count,
                   double tolerance, ApproxStats* stats) {
  const double dev = restriction_deviation(b, t0, t1, q);
  const double limit = (Interval(tolerance) - Interval(dev)).lo();
  const double bound = certify_exact(q, chain, count, limit, stats);
  if (!(bound <= limit)) return kInf;
  return (Interval(dev) + Interval(bound)).hi();
}

double restriction_deviation(const Cubic& b, double t0, double t1, const Cubic& q) {
  V<Interval> s[4];
  restriction(b, t0, t1, s);
  double dev = 0;
  for (int i = 0; i < 4; ++i) {
    const double e = norm_up(s[i] - vec<Interval>(q.p[i]));
    if (std::isnan(e)) return kInf;
    dev = std::max(dev, e);
  }
  return dev;
}

double distance_up(Point a, Point b) { return norm_up(diff<Interval>(a, b)); }

}  // namespace arcsweep::approx::detail

// ---- conic arcs ------------------------------------------------------------------------------

namespace arcsweep::approx::detail {

namespace {
constexpr double kPiConic = 3.14159265358979323846;
Interval abs_interval(const Interval& x) {
  if (x.lo() >= 0) return x;
  if (x.hi() <= 0) return -x;
  return Interval(0, std::max(-x.lo(), x.hi()));
}
/// Upper bound of | sqrt(s) - 1 | for s in the interval (a radius squared in unit space).
double radial(const Interval& s) {
  if (std::isnan(s.lo()) || std::isnan(s.hi()) || s.hi() < 0) return kInf;
  const Interval r = sqrt(s);
  return std::max((r - Interval(1)).hi(), (Interval(1) - r).hi());
}
}  // namespace

ConicProof::ConicProof(const Affine& m, Point centre, double sweep) : centre_(centre), sweep_(sweep) {
  m_[0] = m.a;
  m_[1] = m.b;
  m_[2] = m.c;
  m_[3] = m.d;
  const Interval a(m.a), b(m.b), c(m.c), d(m.d);
  const Interval det = a * d - b * c;
  inv_[0] = d / det;   // u.x = ( d px - c py) / det
  inv_[1] = -c / det;
  inv_[2] = -b / det;  // u.y = (-b px + a py) / det
  inv_[3] = a / det;
  // Largest singular value: s^2 = (p + sqrt(p^2 - 4 det^2)) / 2 with p = a^2 + b^2 + c^2 + d^2,
  // and p^2 - 4 det^2 = ((a-d)^2 + (b+c)^2) ((a+d)^2 + (b-c)^2) without cancellation.
  const Interval p = square(a) + square(b) + square(c) + square(d);
  const Interval disc = (square(a - d) + square(b + c)) * (square(a + d) + square(b - c));
  stretch_ = sqrt((p + sqrt(disc)) / Interval(2)).hi();
  c_[0] = Interval(centre.x);
  c_[1] = Interval(centre.y);
  sign_ = sweep < 0 ? -1 : 1;
  if (!(std::isfinite(stretch_) && !std::isnan(inv_[0].lo()) && !std::isnan(inv_[3].hi()) && sweep != 0)) ok_ = false;
}

void ConicProof::to_unit(Point q, Interval& ux, Interval& uy) const {
  const Interval px = Interval(q.x) - c_[0], py = Interval(q.y) - c_[1];
  ux = inv_[0] * px + inv_[1] * py;
  uy = inv_[2] * px + inv_[3] * py;
}

bool ConicProof::turn(const Interval& x0, const Interval& y0, const Interval& x1, const Interval& y1) {
  const Interval cr = Interval(sign_) * (x0 * y1 - y0 * x1);
  if (!(cr.lo() > 0)) return false;
  turned_ += std::atan2(cr.mid(), (x0 * x1 + y0 * y1).mid());
  return true;
}

void ConicProof::add_segment(Point p, Point q) {
  if (!ok_) return;
  Interval x0, y0, x1, y1;
  to_unit(p, x0, y0);
  to_unit(q, x1, y1);
  // |u(t)|^2 is convex along the chord: at most its larger end; at least the squared distance of
  // the origin from the chord's line, cross(u0, u1)^2 / |u1 - u0|^2. A chord turns monotonically
  // (it misses the origin when the cross product has a sign) and by less than pi.
  const Interval dx = x1 - x0, dy = y1 - y0, cr = x0 * y1 - y0 * x1;
  const Interval s0 = square(x0) + square(y0), s1 = square(x1) + square(y1);
  const Interval foot = square(cr) / (square(dx) + square(dy));
  rho_ = std::max(rho_, radial(Interval(std::min({s0.lo(), s1.lo(), foot.lo()}), std::max(s0.hi(), s1.hi()))));
  if (!turn(x0, y0, x1, y1)) ok_ = false;
}

void ConicProof::add_arc(const ArcRecord& rec) {
  if (!ok_) return;
  // Only for M = r I: unit space is the plane scaled by 1 / r about the centre.
  if (!(m_[1] == 0 && m_[2] == 0 && m_[0] == m_[3] && m_[0] > 0)) {
    ok_ = false;
    return;
  }
  const Interval r(m_[0]);
  const Point a = rec.source, m = rec.mid, b = rec.target;
  const V<Interval> u = circumcentre_offset(diff<Interval>(m, a), diff<Interval>(b, a));  // record centre - a
  const V<Interval> off = diff<Interval>(a, centre_) + u;                          // record centre - centre
  const Interval rr = sqrt(dot(u, u)), dist = sqrt(dot(off, off));
  // Every point of the record's circle is within |r' - r| + |c' - c| of the conic's circle, and
  // its angle about c is monotone when c is inside it (then each of the two halves a -> m and
  // m -> b, being part of one turn around c, turns by less than pi when it turns positively).
  const Interval dev = abs_interval(rr - r) + dist;
  if (!(dist.hi() < rr.lo()) || std::isnan(dev.hi())) {
    ok_ = false;
    return;
  }
  rho_ = std::max(rho_, (dev / r).hi());
  Interval xa, ya, xm, ym, xb, yb;
  to_unit(a, xa, ya);
  to_unit(m, xm, ym);
  to_unit(b, xb, yb);
  if (!turn(xa, ya, xm, ym) || !turn(xm, ym, xb, yb)) ok_ = false;
}

void ConicProof::add_cubic(const Cubic& c, double goal) {
  if (!ok_) return;
  V<Interval> u[4];
  for (int i = 0; i < 4; ++i) to_unit(c.p[i], u[i].x, u[i].y);
  // f = |U|^2 - 1 (degree 6) and g = sign cross(U, U') (degree 5) in Bernstein form.
  static constexpr double C3[4] = {1, 3, 3, 1}, C2[3] = {1, 2, 1};
  static constexpr double C6[7] = {1, 6, 15, 20, 15, 6, 1}, C5[6] = {1, 5, 10, 10, 5, 1};
  Bern<6, Interval> f;
  Bern<5, Interval> g;
  for (auto& v : f.c) v = Interval(0);
  for (auto& v : g.c) v = Interval(0);
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) f.c[i + j] += Interval(C3[i] * C3[j]) * dot(u[i], u[j]);
  for (int k = 0; k <= 6; ++k) f.c[k] = f.c[k] / Interval(C6[k]) - Interval(1);
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 3; ++j)
      g.c[i + j] += Interval(3 * C3[i] * C2[j] * sign_) * cross(u[i], u[j + 1] - u[j]);
  for (int k = 0; k <= 5; ++k) g.c[k] = g.c[k] / Interval(C5[k]);
  const double unit_goal = goal / stretch_;
  double worst = 0;
  bool fine = true;
  // Accept a parameter interval where g > 0 (monotone turn) and the radial bound meets the goal,
  // or, at the depth limit, where g > 0 with whatever bound it has.
  auto visit = [&](auto&& self, const Bern<6, Interval>& fn, const Bern<5, Interval>& gn, int depth) -> void {
    if (!fine) return;
    // The end coefficients are the values at the ends: deviating more than the goal there, the
    // piece cannot meet it however fine the halving (the caller then uses more pieces).
    if (radial(Interval(1) + fn.c[0]) > unit_goal || radial(Interval(1) + fn.c[6]) > unit_goal) {
      fine = false;
      return;
    }
    const double rho = radial(Interval(1) + Interval(fn.lo(), fn.hi()));
    if (gn.lo() > 0 && (rho <= unit_goal || depth >= 12)) {
      worst = std::max(worst, rho);
      return;
    }
    if (depth >= 12) {
      fine = false;
      return;
    }
    Bern<6, Interval> fl, fr;
    Bern<5, Interval> gl, gr;
    fn.halve(fl, fr);
    gn.halve(gl, gr);
    self(self, fl, gl, depth + 1);
    self(self, fr, gr, depth + 1);
  };
  visit(visit, f, g, 0);
  if (!fine || !(worst < 1)) {
    ok_ = false;
    return;
  }
  // Less than a full turn: the turn is at most the length (<= the control polygon's) over the
  // smallest radius; with a positive cross product of the ends it is then in (0, pi).
  Interval len(0);
  for (int i = 0; i < 3; ++i) {
    const V<Interval> d = u[i + 1] - u[i];
    len += sqrt(dot(d, d));
  }
  if (!((len / (Interval(1) - Interval(worst))).hi() < 2 * kPiConic) || !turn(u[0].x, u[0].y, u[3].x, u[3].y)) {
    ok_ = false;
    return;
  }
  rho_ = std::max(rho_, worst);
}

double ConicProof::finish() const {
  // The pieces' exact turns are each in (0, pi) and sum to the arc's sweep modulo 2 pi; their
  // approximate sum (error ~1e-15 per piece) within pi/2 of the sweep pins the multiple.
  if (!ok_ || !(std::abs(turned_ - std::abs(sweep_)) < kPiConic / 2)) return kInf;
  return (Interval(stretch_) * Interval(rho_)).hi();
}

}  // namespace arcsweep::approx::detail
