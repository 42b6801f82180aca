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
#include <cstdint>
#include <cstdio>
#include <cmath>
#include <limits>
#include <optional>
#include <variant>

#include <arcsweep/kernel/interval.hpp>
#include <arcsweep/kernel/predicates.hpp>

#include "certifier.hpp"

namespace arcsweep::approx {

namespace {

// A work budget, so that no input can make the approximation run for hours (fuzz_svg_path found
// a cubic with a control point at 1e86 and an elliptical arc needing a million spans). Active
// only inside approximate_subpaths / approximate_scene; exhausting it is an input error.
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

/// The four rules the code below tells apart: the two certified methods and the seed study's two
/// baselines (approx/baselines.hpp), which replace the method when set.
enum class Algorithm { Biarc, Lines, AngleLines, SeedBiarc };
Algorithm algorithm(const ApproxOptions& o) {
  switch (o.baseline.rule) {
    case baselines::Rule::AngleLines: return Algorithm::AngleLines;
    case baselines::Rule::SeedBiarc: return Algorithm::SeedBiarc;
    case baselines::Rule::None: break;
  }
  return o.method == Method::Lines ? Algorithm::Lines : Algorithm::Biarc;
}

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
  Cubic q{};            // the rounded sub-curve it was fitted to (for the proof)
};

class Fitter {
 public:
  Fitter(double tolerance, double target, bool lines_only, ApproxStats& stats)
      : tolerance_(tolerance), target_(target), lines_only_(lines_only), stats_(stats) {}
  /// The distance the double filter must certify (the tolerance less a rounding margin).
  double target() const { return target_; }
  /// The guaranteed tolerance.
  double tolerance() const { return tolerance_; }

  /// The proof of a fit the filter accepted for q, the rounded stand-in of b over [t0, t1]:
  /// Hausdorff(b[t0, t1], chain) <= Hausdorff(b[t0, t1], q) + Hausdorff(q, chain), the first
  /// bounded by the control points' deviation, the second by the interval certifier. Sets
  /// f.bound to the proven sum; false (counted) if it is not <= the tolerance.
  bool prove(const Cubic& b, double t0, double t1, const Cubic& q, Fit& f) {
    const double bound = detail::prove_piece(b, t0, t1, q, f.records.data(), static_cast<int>(f.records.size()),
                                             tolerance_, &stats_);
    if (!(bound <= tolerance_)) {
      ++stats_.proof_rejects;
      return false;
    }
    f.bound = bound;
    return true;
  }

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
    const double bound = detail::certify_fast(q, recs.data(), static_cast<int>(recs.size()), target_, &stats_);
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

  double tolerance_;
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

// greedy_span's search constants, in the parameter t of the input cubic. They decide only how
// hard the search tries and where it gives up; every piece it emits is still proven (or counted
// as uncertified), so none of them can loosen the tolerance.

/// Galloping factor: each trial ends this many times as far from t0 as the last success did (the
/// first trial: as far as the previous piece was long), so finding the longest piece costs a
/// logarithmic number of trials.
constexpr double kGallop = 2;
/// Halving gives up on trials shorter than this in t: far below any piece a fit needs at a
/// tolerance that double coordinates allow; what is left there is handled as a tiny rest (the
/// control-point ball) or emitted as a counted uncertified chord of at least this length.
constexpr double kShortestTrial = 1e-12;
/// A trial shorter than this fraction of the span may be a segment that breaks G1 (a corner,
/// counted in stats.corners): next to a cusp no biarc fits however short the piece, and the
/// halving would otherwise end in uncertified chords.
constexpr double kCornerFraction = 1e-4;
/// The end of a piece is bisected until the bracket of success and failure is within this
/// fraction of the piece's length: closer costs more trials than the few percent of length saves.
constexpr double kRefineFraction = 0.03;

/// The greedy over one span [s0, s1] of a cubic (split_parameters' cuts at its ends): from t0,
/// the longest certified piece, appended; then again from its end. Finding it is three steps:
/// gallop up while fits succeed, halve down to the first success if none did, bisect the end.
class GreedySpan {
 public:
  GreedySpan(const Cubic& b, double s0, double s1, Point start, Point end, Fitter& fitter,
             std::vector<CurveRecord>& out, ApproxStats& stats)
      : b_(b), s0_(s0), s1_(s1), end_(end), fitter_(fitter), out_(out), stats_(stats), t0_(s0), step_(s1 - s0),
        pa_(start) {}

  void run() {
    while (t0_ < s1_) {
      ua_ = tangent_at(b_, t0_, true);
      Search s = longest_piece();
      if (s.best) {
        take(*s.best, s.lo);
        continue;
      }
      if (rest_within_rounding()) return;
      emit_uncertified_chord(s.hi);
    }
  }

 private:
  /// A search from t0: the best fit so far ends at lo, the shortest failure at hi (+inf: none).
  struct Search {
    std::optional<Fit> best;
    double lo, hi;
  };

  /// The double filter chooses the piece; the interval proof then confirms it. Should the proof
  /// refuse (never seen on any test input), the search runs again proving every candidate.
  Search longest_piece() {
    strict_ = false;
    for (;;) {
      Search s = search();
      if (!s.best || strict_ || fitter_.prove(b_, t0_, s.lo, s.best->q, *s.best)) return s;
      strict_ = true;
    }
  }

  Search search() {
    Search s{std::nullopt, t0_, kInf};
    gallop(s);
    halve(s);
    if (s.best) refine(s);
    return s;
  }

  /// Up from kGallop times the previous piece's length while fits succeed (after a corner
  /// segment, segments may continue across the hairpin).
  void gallop(Search& s) {
    double t1 = std::min(s1_, t0_ + kGallop * step_);
    for (;;) {
      auto f = attempt(t1, prev_corner_);
      if (!f) {
        s.hi = t1;
        return;
      }
      s.best = std::move(f);
      s.lo = t1;
      if (t1 == s1_) return;
      t1 = std::min(s1_, t0_ + kGallop * (t1 - t0_));
    }
  }

  /// When the first trial failed: halve down to the first success; far down, accept a segment
  /// even if it makes a corner.
  void halve(Search& s) {
    while (!s.best && s.hi - t0_ > kShortestTrial) {
      const double t1 = t0_ + (s.hi - t0_) / 2;
      const bool corner_ok = prev_corner_ || s.hi - t0_ < kCornerFraction * (s1_ - s0_);
      if (auto f = attempt(t1, corner_ok)) {
        s.best = std::move(f);
        s.lo = t1;
      } else {
        s.hi = t1;
      }
    }
  }

  /// Bisect between the last success and the first failure.
  void refine(Search& s) {
    while (s.hi != kInf && s.hi - s.lo > kRefineFraction * (s.lo - t0_)) {
      const double m = (s.lo + s.hi) / 2;
      if (auto f = attempt(m, s.best->corner)) {
        s.best = std::move(f);
        s.lo = m;
      } else {
        s.hi = m;
      }
    }
  }

  /// A fit of b[t0, t1] from pa (proven too in a strict search); `corner_ok`: a segment that
  /// breaks G1 if nothing else fits.
  std::optional<Fit> attempt(double t1, bool corner_ok) {
    const Point pb = t1 == s1_ ? end_ : b_.eval(t1);
    if (pb == pa_) return std::nullopt;
    Cubic q = b_.sub(t0_, t1);
    q.p[0] = pa_;
    q.p[3] = pb;
    const Vec ub = tangent_at(b_, t1, false);
    auto f = fitter_.fit(q, ua_, ub, false);
    if (f && strict_ && !fitter_.prove(b_, t0_, t1, q, *f)) f.reset();
    if (!f && corner_ok) {
      f = fitter_.fit(q, ua_, ub, true);
      if (f && strict_ && !fitter_.prove(b_, t0_, t1, q, *f)) f.reset();
      if (f) f->corner = true;
    }
    if (f) f->q = q;
    return f;
  }

  /// Appends the fit of b[t0, t1] and moves t0 to its end.
  void take(Fit& f, double t1) {
    prev_corner_ = f.corner;
    stats_.corners += f.corner;
    stats_.max_bound = std::max(stats_.max_bound, f.bound);
    count(f.records, stats_);
    pa_ = t1 == s1_ ? end_ : record_end(f.records.back());
    for (auto& r : f.records) out_.push_back(std::move(r));
    step_ = t1 - t0_;
    t0_ = t1;
  }

  /// No fit at all: the rest of the curve may lie within rounding of where we are, its extent
  /// below the resolution of its coordinates, so that every point of it evaluates to pa and no
  /// piece can be fitted. Its control points bound it in a ball around pa; when that ball is well
  /// inside the tolerance, the chord to `end` (or nothing, if pa is already there) is certified by
  /// it, and the span is done (true).
  /// Proof: every point of the rest is within r of pa (the ball holds its exact control points),
  /// and so is end: the chord pa -> end is within 2r of the rest both ways.
  bool rest_within_rounding() {
    const double r =
        std::max(detail::restriction_deviation(b_, t0_, s1_, Cubic{{pa_, pa_, pa_, pa_}}), detail::distance_up(pa_, end_));
    if (!((Interval(2) * Interval(r)).hi() <= fitter_.tolerance())) return false;
    if (end_ != pa_) {
      out_.push_back(Segment{pa_, end_});
      ++stats_.segments;
    }
    stats_.max_bound = std::max(stats_.max_bound, (Interval(2) * Interval(r)).hi());
    return true;
  }

  /// Nothing certifiable: emit the chord of the tiny rest up to the last failure `hi` (counted in
  /// stats.uncertified, never silent).
  void emit_uncertified_chord(double hi) {
    const double tn = std::min(s1_, t0_ + std::max(kShortestTrial, hi - t0_));
    const Point pb = tn == s1_ ? end_ : b_.eval(tn);
    if (pb != pa_) out_.push_back(Segment{pa_, pb});
    ++stats_.uncertified;
    ++stats_.segments;
    pa_ = pb;
    t0_ = tn;
  }

  const Cubic& b_;
  const double s0_, s1_;
  const Point end_;
  Fitter& fitter_;
  std::vector<CurveRecord>& out_;
  ApproxStats& stats_;
  double t0_;                // where the next piece starts
  double step_;              // the length of the last piece (the first gallop's unit)
  Point pa_;                 // the point at t0 as emitted (the previous record's end)
  Vec ua_{};                 // the unit tangent leaving t0
  bool prev_corner_ = false;  // the last piece was a corner segment
  bool strict_ = false;      // every candidate is proven before it is accepted
};

void greedy_span(const Cubic& b, double s0, double s1, Point start, Point end, Fitter& fitter,
                 std::vector<CurveRecord>& out, ApproxStats& stats) {
  GreedySpan(b, s0, s1, start, end, fitter, out, stats).run();
}

/// Exactly collinear control points: the curve runs along a line, possibly turning back; emit
/// the segments between its turning points (the same point set up to the rounding of the
/// turning points, which the proof bounds). False if it is not collinear or the proof fails.
bool collinear_cubic(const Cubic& c, double tolerance, std::vector<CurveRecord>& out, ApproxStats& stats) {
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
  // Segments between the turning points, each with the parameter range it stands for (a
  // turning point that rounds onto its neighbour joins the ranges).
  struct Run {
    double t0, t1;
    Point a, b;
  };
  std::vector<Run> runs;
  Point prev = p0;
  double t_prev = 0;
  for (double t : ts) {
    if (!(t > 0 && t < 1)) continue;
    const Point q = c.eval(t);
    if (q != prev && q != p3) {
      runs.push_back({t_prev, t, prev, q});
      prev = q;
      t_prev = t;
    }
  }
  if (prev != p3) runs.push_back({t_prev, 1, prev, p3});
  else if (!runs.empty()) runs.back().t1 = 1;
  // The proof of each (as for the greedy's pieces); none: the general path takes the curve.
  double worst = 0;
  for (const Run& r : runs) {
    Cubic q = c.sub(r.t0, r.t1);
    q.p[0] = r.a;
    q.p[3] = r.b;
    const CurveRecord seg = Segment{r.a, r.b};
    const double bound = detail::prove_piece(c, r.t0, r.t1, q, &seg, 1, tolerance, &stats);
    if (!(bound <= tolerance)) return false;
    worst = std::max(worst, bound);
  }
  for (const Run& r : runs) out.push_back(Segment{r.a, r.b});
  stats.segments += static_cast<long>(runs.size());
  stats.max_bound = std::max(stats.max_bound, worst);
  return true;
}

// ---- the seed study's baselines (approx/baselines.hpp), for comparison ------------------------------------------------------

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

/// The proof of a conic curve's chain (docs/approx.md, "Arcs, circles and ellipses"): +infinity
/// for the seed's angle rule, which promises nothing.
/// A circular arc curve as the circle (centre, radius): unit space is the plane scaled about the
/// centre; its sweep there has the sign of the document's turn.
detail::ConicProof circle_proof(const PathCurve& p, double sweep) {
  return detail::ConicProof(Affine::scale(p.radius, p.radius), p.centre, p.ellipse.det() < 0 ? -sweep : sweep);
}

double prove_records(detail::ConicProof proof, const std::vector<CurveRecord>& recs) {
  for (const auto& r : recs) {
    if (const auto* s = std::get_if<Segment>(&r)) proof.add_segment(s->source, s->target);
    else if (const auto* a = std::get_if<ArcRecord>(&r)) proof.add_arc(*a);
    else return kInf;
  }
  return proof.finish();
}

/// Appends recs to out, counts them, records their proven bound (Biarc, Lines).
void emit(std::vector<CurveRecord>& recs, double bound, const ApproxOptions& o, std::vector<CurveRecord>& out,
          ApproxStats& stats) {
  if (algorithm(o) == Algorithm::Biarc || algorithm(o) == Algorithm::Lines) {
    if (!(bound <= o.tolerance)) ++stats.uncertified;
    else stats.max_bound = std::max(stats.max_bound, bound);
  }
  count(recs, stats);
  for (auto& r : recs) out.push_back(std::move(r));
}

/// Points at n equal steps of the parameter (the ends exactly `from` and `to`).
std::vector<Point> arc_points(const PathCurve& p, long n, bool halves) {
  const long steps = halves ? 2 * n : n;
  std::vector<Point> pts(static_cast<std::size_t>(steps + 1));
  for (long i = 0; i <= steps; ++i)
    pts[static_cast<std::size_t>(i)] = i == 0 ? p.from : i == steps ? p.to : p.arc_point(p.theta0 + p.dtheta * double(i) / double(steps));
  return pts;
}

std::vector<CurveRecord> chords(const std::vector<Point>& pts) {
  std::vector<CurveRecord> recs;
  for (std::size_t i = 0; i + 1 < pts.size(); ++i)
    if (pts[i] != pts[i + 1]) recs.push_back(Segment{pts[i], pts[i + 1]});
  return recs;
}

/// Circular arc pieces of sweep <= 180 degrees through the arc (biarcs: the arc itself, up to the
/// rounding of the records' middle points), or chords (Lines: sagitta r(1 - cos(phi/2)) <= target;
/// the proof then bounds the rounding of the points too, and more chords are used if it fails).
void circular_arc(const PathCurve& p, const ApproxOptions& o, double target, std::vector<CurveRecord>& out,
                  ApproxStats& stats) {
  const double sweep = std::abs(p.dtheta);
  long n = 0;
  if (algorithm(o) == Algorithm::Lines) {
    const double half = std::acos(std::max(-1.0, 1 - target / p.radius));
    n = static_cast<long>(std::ceil(sweep / (2 * half)));
    n = std::max(n, static_cast<long>(std::ceil(sweep / kPi - 1e-12)));
  } else if (algorithm(o) == Algorithm::AngleLines) {
    n = static_cast<long>(std::ceil(sweep / (o.baseline.angle_deg * kPi / 180)));
  } else {
    n = static_cast<long>(std::ceil(sweep / kPi - 1e-12));  // each piece <= 180 degrees
  }
  n = std::max(1L, std::min(n, 1L << 24));
  for (;;) {
    std::vector<CurveRecord> recs;
    if (algorithm(o) == Algorithm::Biarc || algorithm(o) == Algorithm::SeedBiarc) {
      const std::vector<Point> pts = arc_points(p, n, true);
      for (std::size_t i = 0; i + 2 < pts.size(); i += 2) recs.push_back(ArcRecord{pts[i], pts[i + 1], pts[i + 2]});
    } else {
      recs = chords(arc_points(p, n, false));
    }
    const double bound = algorithm(o) == Algorithm::AngleLines ? kInf : prove_records(circle_proof(p, p.dtheta), recs);
    if (bound <= o.tolerance || algorithm(o) == Algorithm::AngleLines || n >= (1L << 24) || algorithm(o) != Algorithm::Lines)
      return emit(recs, bound, o, out, stats);
    spend(n / 64);
    n *= 2;
  }
}

/// Elliptical arcs: the affine image of the unit circle. Lines: chords of the parameter (the
/// unit-circle sagitta times the largest stretch within the target, then proven). Biarc: cubics
/// proven within tol/4 of the ellipse, then biarcs within the rest (tol - their proven bound).
void elliptical_arc(const PathCurve& p, const ApproxOptions& o, double tol, double target, std::vector<CurveRecord>& out,
                    ApproxStats& stats) {
  const double sweep = std::abs(p.dtheta), stretch = p.ellipse.max_stretch();
  const detail::ConicProof frame(p.ellipse, p.centre, p.dtheta);
  if (algorithm(o) == Algorithm::Lines || algorithm(o) == Algorithm::AngleLines) {
    long n = 0;
    if (algorithm(o) == Algorithm::Lines) {
      const double half = std::acos(std::max(-1.0, 1 - target / stretch));
      n = std::max(static_cast<long>(std::ceil(sweep / (2 * half))), static_cast<long>(std::ceil(sweep / kPi - 1e-12)));
    } else {
      n = static_cast<long>(std::ceil(sweep / (o.baseline.angle_deg * kPi / 180)));
    }
    n = std::max(1L, std::min(n, 1L << 24));
    for (;;) {
      spend(n / 64);
      std::vector<CurveRecord> recs = chords(arc_points(p, n, false));
      const double bound = algorithm(o) == Algorithm::AngleLines ? kInf : prove_records(frame, recs);
      if (bound <= tol || algorithm(o) == Algorithm::AngleLines || n >= (1L << 24)) return emit(recs, bound, o, out, stats);
      n *= 2;
    }
  }
  long n = std::max(1L, static_cast<long>(std::ceil(sweep / (kPi / 2))));
  std::vector<Cubic> cubics;
  double e = kInf;
  for (;;) {
    spend(n);
    cubics.clear();
    const std::vector<Point> pts = arc_points(p, n, false);
    const double phi = p.dtheta / double(n), k = 4.0 / 3.0 * std::tan(phi / 4);
    detail::ConicProof proof = frame;
    for (long i = 0; i < n; ++i) {
      const double th0 = p.theta0 + phi * double(i), th1 = th0 + phi;
      const Vec d0 = p.ellipse.apply_linear({-std::sin(th0), std::cos(th0)});
      const Vec d1 = p.ellipse.apply_linear({-std::sin(th1), std::cos(th1)});
      const Point a = pts[static_cast<std::size_t>(i)], b = pts[static_cast<std::size_t>(i + 1)];
      cubics.push_back(Cubic{{a, a + k * d0, b - k * d1, b}});
      proof.add_cubic(cubics.back(), tol / 4);
    }
    e = proof.finish();
    if (e <= tol / 4 || n > (1L << 20)) break;
    n *= 2;
  }
  ApproxOptions inner = o;
  inner.tolerance = (Interval(tol) - Interval(e)).lo();
  if (!(e <= tol / 4)) inner.tolerance = tol / 2;  // no proof: still approximate (counted below)
  for (const Cubic& c : cubics) {
    ApproxStats local;
    approximate_cubic(c, inner, out, local);
    stats.arcs += local.arcs;
    stats.segments += local.segments;
    stats.uncertified += local.uncertified + (e <= tol / 4 ? 0 : 1);
    stats.corners += local.corners;
    stats.proof_rejects += local.proof_rejects;
    stats.fits_tried += local.fits_tried;
    stats.certify_nodes += local.certify_nodes;
    if (e <= tol / 4) stats.max_bound = std::max(stats.max_bound, (Interval(local.max_bound) + Interval(e)).hi());
  }
}

}  // namespace

// ---- public ----------------------------------------------------------------------------------

double certified_distance(const Cubic& c, const std::vector<CurveRecord>& chain, double limit) {
  return detail::certify_exact(c, chain.data(), static_cast<int>(chain.size()), limit, nullptr);
}

void approximate_cubic(const Cubic& c, const ApproxOptions& o, std::vector<CurveRecord>& out, ApproxStats& stats) {
  if (c.p[0] == c.p[1] && c.p[1] == c.p[2] && c.p[2] == c.p[3]) return;
  if (algorithm(o) == Algorithm::SeedBiarc) return seed_biarcs(c, o.tolerance, 0, out, stats);
  if (algorithm(o) != Algorithm::AngleLines && collinear_cubic(c, o.tolerance, out, stats)) return;
  std::vector<double> cuts{0.0};
  if (o.split_inflections)
    for (double t : split_parameters(c)) cuts.push_back(t);
  cuts.push_back(1.0);
  std::vector<Point> pts;
  for (double t : cuts) pts.push_back(t == 0 ? c.p[0] : t == 1 ? c.p[3] : c.eval(t));
  if (algorithm(o) == Algorithm::AngleLines) {
    for (std::size_t i = 0; i + 1 < cuts.size(); ++i)
      angle_lines(c, cuts[i], cuts[i + 1], pts[i], pts[i + 1], o.baseline.angle_deg * kPi / 180, out, stats);
    return;
  }
  Fitter fitter(o.tolerance, target_for(o.tolerance, c.magnitude()), algorithm(o) == Algorithm::Lines, stats);
  for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
    greedy_span(c, cuts[i], cuts[i + 1], pts[i], pts[i + 1], fitter, out, stats);
  }
}

namespace {

/// A conic so small against its coordinates that its points round onto a few doubles (a circle of
/// radius 1 at x = 7e25, found by fuzz_svg_path): no record or chord of it turns monotonically
/// about its centre, so no proof through them can hold (they came out uncertified). The curve lies
/// in the disc of its largest stretch s about its centre c, and the chord from -> to within the
/// larger distance d of its ends from c: each is within s + d of every point of the other. Where
/// s is below 2^-40 of the coordinates' magnitude (the proofs above need more than a few thousand
/// units in the last place per radius) and s + d is within the tolerance, that chord is emitted
/// (nothing for a closed curve), with s + d as its proven bound. Certified methods only, and not
/// for a biarc circle (emitted exactly).
bool tiny_conic(const PathCurve& p, const ApproxOptions& o, std::vector<CurveRecord>& out, ApproxStats& stats) {
  if (algorithm(o) != Algorithm::Biarc && algorithm(o) != Algorithm::Lines) return false;
  if (p.kind == CurveKind::Circle && algorithm(o) == Algorithm::Biarc) return false;
  const double coords = std::max({std::abs(p.from.x), std::abs(p.from.y), std::abs(p.to.x), std::abs(p.to.y),
                                  std::abs(p.centre.x), std::abs(p.centre.y)});
  // s: the radius (it defines a circle), or the Frobenius norm of the ellipse's matrix, an upper
  // bound of its largest singular value.
  const Interval s = p.kind == CurveKind::EllipticalArc
                         ? sqrt(square(Interval(p.ellipse.a)) + square(Interval(p.ellipse.b)) +
                                square(Interval(p.ellipse.c)) + square(Interval(p.ellipse.d)))
                         : Interval(p.radius);
  if (!(s.hi() <= 0x1p-40 * coords)) return false;
  const Point ends[2] = {p.from, p.to};
  double d = 0;
  for (const Point& e : ends) d = std::max(d, detail::distance_up(e, p.centre));
  const double bound = (s + Interval(d)).hi();
  if (!(bound <= o.tolerance)) return false;
  if (p.from != p.to) {
    out.push_back(Segment{p.from, p.to});
    ++stats.segments;
  }
  stats.max_bound = std::max(stats.max_bound, bound);
  return true;
}

}  // namespace

void approximate_curve(const PathCurve& p, const ApproxOptions& o, std::vector<CurveRecord>& out, ApproxStats& stats) {
  ++stats.input[static_cast<std::size_t>(p.kind)];
  const double mag = std::max({std::abs(p.from.x), std::abs(p.from.y), std::abs(p.to.x), std::abs(p.to.y),
                               std::abs(p.centre.x) + p.radius, std::abs(p.centre.y) + p.radius});
  const double target = target_for(o.tolerance, mag);
  const bool conic = p.kind == CurveKind::CircularArc || p.kind == CurveKind::EllipticalArc || p.kind == CurveKind::Circle;
  if (conic && tiny_conic(p, o, out, stats)) return;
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
      if (algorithm(o) == Algorithm::Biarc || algorithm(o) == Algorithm::SeedBiarc) {
        out.push_back(CircleRecord{p.centre, p.radius});
        ++stats.circles;
        return;
      }
      // A polygon: n >= 3 chords of equal angle, proven like an arc of 2 pi.
      long n = 0;
      if (algorithm(o) == Algorithm::Lines) {
        n = static_cast<long>(std::ceil(2 * kPi / (2 * std::acos(std::max(-1.0, 1 - target / p.radius)))));
      } else {
        n = static_cast<long>(std::ceil(360 / o.baseline.angle_deg));
      }
      n = std::max(3L, std::min(n, 1L << 24));
      const Point first{p.centre.x + p.radius, p.centre.y};
      for (;;) {
        std::vector<Point> pts{first};
        for (long i = 1; i < n; ++i) {
          const double th = 2 * kPi * double(i) / double(n);
          pts.push_back({p.centre.x + p.radius * std::cos(th), p.centre.y + p.radius * std::sin(th)});
        }
        pts.push_back(first);
        std::vector<CurveRecord> recs = chords(pts);
        const double bound = algorithm(o) == Algorithm::AngleLines
                                 ? kInf
                                 : prove_records(detail::ConicProof(Affine::scale(p.radius, p.radius), p.centre, 2 * kPi), recs);
        if (bound <= o.tolerance || algorithm(o) == Algorithm::AngleLines || n >= (1L << 24)) return emit(recs, bound, o, out, stats);
        spend(n / 64);
        n *= 2;
      }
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
    for (const PathCurve& p : s.curves) {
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
  if (algorithm(o) == Algorithm::AngleLines && !(o.baseline.angle_deg > 0 && o.baseline.angle_deg <= 180))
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
  std::uint64_t total = 0, done = 0;  // input curves, for the progress
  for (const Subpath& s : subpaths) total += s.curves.size();
  ProgressMeter meter(o.progress, "approx", total);
  for (const Subpath& s : subpaths)
    for (const PathCurve& p : s.curves) {
      if (auto e = approximate_curve_limited(p, o, out, stats)) return *e;
      meter.update(++done);
    }
  meter.finish();
  return out;
}

std::optional<Error> approximate_curve_limited(const PathCurve& p, const ApproxOptions& o, std::vector<CurveRecord>& out,
                                               ApproxStats& stats) {
  g_work_left = kWorkPerCurve;
  g_work_active = true;
  std::optional<Error> err;
  try {
    approximate_curve(p, o, out, stats);
  } catch (const WorkLimit&) {
    char buf[200];
    std::snprintf(buf, sizeof buf, "a curve (%s) needs more than %ld fits/spans at tolerance %g: too complex, raise the tolerance",
                  curve_kind_name(p.kind), kWorkPerCurve, o.tolerance);
    err = Error{Error::Kind::Value, buf, "", 0};
  }
  g_work_active = false;
  return err;
}

}  // namespace arcsweep::approx
