// Snap rounding of a region's boundary to a grid (snap.hpp).
#include <arcsweep/arrangement/snap.hpp>

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdint>
#include <deque>
#include <optional>
#include <sstream>
#include <unordered_map>

#include <arcsweep/arrangement/boolean.hpp>
#include <arcsweep/arrangement/region.hpp>

#include "shortest.hpp"

namespace arcsweep {
namespace {

// Grid points stay this far from the origin, in steps: i * grid is then a double for every i, and
// distinct i give distinct doubles.
constexpr std::int64_t kMaxSteps = std::int64_t(1) << 50;
// An arc is flattened into at most this many chords (a grid step far finer than the arc's radius
// needs more: an Error rather than a boundary of millions of points).
constexpr int kMaxChords = 1 << 16;

struct Pixel {
  std::int64_t i = 0, j = 0;
  bool operator==(const Pixel& o) const { return i == o.i && j == o.j; }
};
struct PixelHash {
  std::size_t operator()(const Pixel& p) const {
    const auto h = static_cast<std::uint64_t>(p.i) * 0x9E3779B97F4A7C15ull ^ static_cast<std::uint64_t>(p.j);
    return static_cast<std::size_t>(h ^ (h >> 29));
  }
};

Error grid_error(const std::string& what) { return Error{Error::Kind::Value, what, "", 0}; }

std::string number(double v) {
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}

// A vertex of a segment arrangement: rational (an input double or a crossing of two lines).
struct Vertex {
  Interval x_approx, y_approx;
  Rational x, y;
  Pixel pixel;
};

// The index of the pixel holding coordinate v (approx encloses it): floor(v / grid + 1/2), from the
// enclosure when one floor covers it, else from the rational value.
std::optional<std::int64_t> pixel_index(const Interval& approx, const Rational& v, double grid, const Rational& g) {
  const Interval d = approx / Interval(grid) + Interval(0.5);
  if (!(std::fabs(d.lo()) < static_cast<double>(kMaxSteps)) || !(std::fabs(d.hi()) < static_cast<double>(kMaxSteps)))
    return std::nullopt;
  if (std::floor(d.lo()) == std::floor(d.hi())) return static_cast<std::int64_t>(std::floor(d.lo()));
  const Rational q = v / g + Rational(1, 2);
  mpz_class f;
  mpz_fdiv_q(f.get_mpz_t(), q.get_num_mpz_t(), q.get_den_mpz_t());
  return static_cast<std::int64_t>(f.get_si());
}

// The lower end of the part of segment p -> q (t in [0, 1]) inside a pixel, and whether it is
// included; the parts of one segment in different pixels are disjoint, so these order them.
struct Entry {
  Rational t;
  bool closed = true;
};

// Where segment p -> q enters the half-open pixel [x0, x1) x [y0, y1), exactly; nullopt when it
// misses the pixel.
std::optional<Entry> entry(const Vertex& p, const Vertex& q, const Pixel& px, const Rational& g) {
  Entry lo{Rational(0), true}, hi{Rational(1), true};
  const auto clip = [&](const Rational& from, const Rational& to, std::int64_t k) {
    const Rational s0 = (Rational(static_cast<long>(k)) - Rational(1, 2)) * g;  // from + t d >= s0
    const Rational s1 = (Rational(static_cast<long>(k)) + Rational(1, 2)) * g;  // from + t d < s1
    const Rational d = to - from;
    if (sgn(d) == 0) return s0 <= from && from < s1;
    const auto raise = [&](Rational v, bool closed) {  // t >= v (closed) or t > v
      const int c = cmp(v, lo.t);
      if (c > 0) lo = {std::move(v), closed};
      else if (c == 0) lo.closed = lo.closed && closed;
    };
    const auto lower = [&](Rational v, bool closed) {  // t <= v (closed) or t < v
      const int c = cmp(v, hi.t);
      if (c < 0) hi = {std::move(v), closed};
      else if (c == 0) hi.closed = hi.closed && closed;
    };
    if (sgn(d) > 0) {
      raise((s0 - from) / d, true);
      lower((s1 - from) / d, false);
    } else {
      lower((s0 - from) / d, true);
      raise((s1 - from) / d, false);
    }
    return true;
  };
  if (!clip(p.x, q.x, px.i) || !clip(p.y, q.y, px.j)) return std::nullopt;
  const int c = cmp(lo.t, hi.t);
  if (c > 0 || (c == 0 && !(lo.closed && hi.closed))) return std::nullopt;
  return lo;
}

// The pixel's closed square, enclosed (a superset of the half-open pixel).
struct Square {
  Interval x0, x1, y0, y1;
};
Square square_of(const Pixel& px, double grid) {
  const Interval g(grid);
  return {Interval(static_cast<double>(px.i) - 0.5) * g, Interval(static_cast<double>(px.i) + 0.5) * g,
          Interval(static_cast<double>(px.j) - 0.5) * g, Interval(static_cast<double>(px.j) + 0.5) * g};
}

// Whether segment p -> q certainly misses the closed square (certified: intervals throughout).
bool certainly_misses(const Vertex& p, const Vertex& q, const Square& s) {
  const double sx0 = std::min(p.x_approx.lo(), q.x_approx.lo()), sx1 = std::max(p.x_approx.hi(), q.x_approx.hi());
  const double sy0 = std::min(p.y_approx.lo(), q.y_approx.lo()), sy1 = std::max(p.y_approx.hi(), q.y_approx.hi());
  if (sx1 < s.x0.lo() || sx0 > s.x1.hi() || sy1 < s.y0.lo() || sy0 > s.y1.hi()) return true;
  // All four corners strictly on one side of the line through p and q.
  const Interval dx = q.x_approx - p.x_approx, dy = q.y_approx - p.y_approx;
  int positive = 0, negative = 0;
  for (const Interval* cx : {&s.x0, &s.x1})
    for (const Interval* cy : {&s.y0, &s.y1}) {
      const std::optional<Sign> o = (dx * (*cy - p.y_approx) - dy * (*cx - p.x_approx)).sign();
      if (o == Sign::Positive) ++positive;
      else if (o == Sign::Negative) ++negative;
    }
  return positive == 4 || negative == 4;
}

class Snapper {
 public:
  Snapper(const Arrangement& a, double grid) : a_(a), grid_(grid), g_(grid) {}

  // The vertex of the arrangement, its rational coordinates and its pixel.
  std::optional<Error> add_vertex(VertexId v) {
    if (local_.count(v.index)) return std::nullopt;
    const RootPoint& p = a_.vertex(v).point;
    Vertex x;
    x.x_approx = p.x_approx();
    x.y_approx = p.y_approx();
    if (p.is_double()) {
      x.x = Rational(p.to_point().x);
      x.y = Rational(p.to_point().y);
    } else {
      const RootPoint::Exact& e = p.exact_ref();
      assert(sgn(e.c) == 0 && "a vertex of a segment arrangement is rational");
      x.x = e.ax;
      x.y = e.ay;
    }
    const std::optional<std::int64_t> i = pixel_index(x.x_approx, x.x, grid_, g_);
    const std::optional<std::int64_t> j = pixel_index(x.y_approx, x.y, grid_, g_);
    if (!i || !j) {
      const Point q = p.approx();
      return grid_error("the grid step " + number(grid_) + " is too fine for the point (" + number(q.x) + ", " +
                        number(q.y) + "): more than 2^50 steps from the origin");
    }
    x.pixel = {*i, *j};
    local_.emplace(v.index, static_cast<std::uint32_t>(vertices_.size()));
    vertices_.push_back(std::move(x));
    return std::nullopt;
  }

  // The hot pixels and their buckets, once every vertex is added.
  void index_hot_pixels() {
    for (const Vertex& v : vertices_)
      if (hot_id_.emplace(v.pixel, static_cast<std::uint32_t>(hot_.size())).second) hot_.push_back(v.pixel);
    // Buckets of 2^shift x 2^shift pixels, about as many over the hot pixels' extent as there are
    // hot pixels, so that a bucket holds a few.
    std::int64_t i0 = kMaxSteps, i1 = -kMaxSteps, j0 = kMaxSteps, j1 = -kMaxSteps;
    for (const Pixel& p : hot_) i0 = std::min(i0, p.i), i1 = std::max(i1, p.i), j0 = std::min(j0, p.j), j1 = std::max(j1, p.j);
    const double span = static_cast<double>(std::max(i1 - i0, j1 - j0) + 1);
    const double side = span / std::max(1.0, std::sqrt(static_cast<double>(hot_.size())));
    while (shift_ < 52 && static_cast<double>(std::int64_t(1) << shift_) < side) ++shift_;
    for (std::uint32_t k = 0; k < hot_.size(); ++k) buckets_[bucket_of(hot_[k])].push_back(k);
  }
  std::size_t hot_pixels() const { return hot_.size(); }

  // The polyline of the edge from vertex s to vertex t: the hot pixels it meets, in order.
  void route(VertexId s, VertexId t, std::vector<Pixel>& out) {
    const Vertex& p = vertices_[local_.at(s.index)];
    const Vertex& q = vertices_[local_.at(t.index)];
    if (p.pixel == q.pixel) {  // (a pixel is convex: the edge stays in it)
      out.push_back(p.pixel);
      return;
    }
    hits_.clear();
    visit_buckets(p, q, [&](std::uint32_t k) {
      const Pixel& px = hot_[k];
      if (certainly_misses(p, q, square_of(px, grid_))) return;
      if (std::optional<Entry> e = entry(p, q, px, g_)) hits_.push_back({std::move(*e), k});
    });
    std::sort(hits_.begin(), hits_.end(), [](const Hit& x, const Hit& y) {
      const int c = cmp(x.entry.t, y.entry.t);
      return c != 0 ? c < 0 : (x.entry.closed && !y.entry.closed);
    });
    for (const Hit& h : hits_) out.push_back(hot_[h.pixel]);
  }

 private:
  struct Hit {
    Entry entry;
    std::uint32_t pixel;
  };
  Pixel bucket_of(const Pixel& p) const { return {p.i >> shift_, p.j >> shift_}; }

  // Calls f for every hot pixel in the buckets the segment p -> q may pass through: by columns of
  // buckets, each with the rows the segment's y spans over it (certified, from the enclosures).
  template <class F>
  void visit_buckets(const Vertex& p, const Vertex& q, const F& f) const {
    const Pixel bp = bucket_of(p.pixel), bq = bucket_of(q.pixel);
    const std::int64_t c0 = std::min(bp.i, bq.i), c1 = std::max(bp.i, bq.i);
    const std::int64_t r0 = std::min(bp.j, bq.j), r1 = std::max(bp.j, bq.j);
    const auto visit = [&](std::int64_t c, std::int64_t r) {
      const auto at = buckets_.find(Pixel{c, r});
      if (at != buckets_.end())
        for (const std::uint32_t k : at->second) f(k);
    };
    const Interval dx = q.x_approx - p.x_approx, dy = q.y_approx - p.y_approx, g(grid_);
    const std::optional<Sign> along = dx.sign();
    const bool narrow = (c1 - c0 + 1) * (r1 - r0 + 1) <= 16;
    for (std::int64_t c = c0; c <= c1; ++c) {
      std::int64_t lo = r0, hi = r1;
      if (!narrow && along && *along != Sign::Zero) {
        // The column's x-range, the segment's parameters there (clamped to [0, 1]), its y.
        const Interval x0 = Interval(static_cast<double>(c * (std::int64_t(1) << shift_)) - 0.5) * g;
        const Interval x1 = Interval(static_cast<double>((c + 1) * (std::int64_t(1) << shift_)) - 0.5) * g;
        const auto clamp = [](const Interval& t) {
          return Interval(std::clamp(t.lo(), 0.0, 1.0), std::clamp(t.hi(), 0.0, 1.0));
        };
        const Interval t0 = clamp((x0 - p.x_approx) / dx), t1 = clamp((x1 - p.x_approx) / dx);
        const Interval y0 = p.y_approx + t0 * dy, y1 = p.y_approx + t1 * dy;
        const Interval rows0 = y0 / g + Interval(0.5), rows1 = y1 / g + Interval(0.5);
        const double a = std::min(rows0.lo(), rows1.lo()), b = std::max(rows0.hi(), rows1.hi());
        if (std::isfinite(a) && std::isfinite(b)) {
          lo = std::max(lo, static_cast<std::int64_t>(std::floor(a)) >> shift_);
          hi = std::min(hi, static_cast<std::int64_t>(std::floor(b)) >> shift_);
        }
      }
      for (std::int64_t r = lo; r <= hi; ++r) visit(c, r);
    }
  }

  const Arrangement& a_;
  double grid_;
  Rational g_;
  std::vector<Vertex> vertices_;
  std::unordered_map<std::uint32_t, std::uint32_t> local_;  // arrangement vertex -> vertices_
  std::vector<Pixel> hot_;
  std::unordered_map<Pixel, std::uint32_t, PixelHash> hot_id_;
  int shift_ = 0;
  std::unordered_map<Pixel, std::vector<std::uint32_t>, PixelHash> buckets_;
  std::vector<Hit> hits_;
};

// A cycle of grid points with repeated points and back-and-forth spikes (a b a) removed, also
// across its start; what is left may be too short to bound anything.
std::vector<Pixel> cleaned(const std::vector<Pixel>& in) {
  std::deque<Pixel> st;
  for (const Pixel& p : in) {
    if (!st.empty() && st.back() == p) continue;
    if (st.size() >= 2 && st[st.size() - 2] == p) {
      st.pop_back();
      continue;
    }
    st.push_back(p);
  }
  for (bool changed = true; changed && st.size() >= 2;) {
    changed = false;
    const std::size_t n = st.size();
    if (st.back() == st.front()) st.pop_back(), changed = true;
    else if (n >= 3 && st[n - 2] == st.front()) st.pop_back(), changed = true;  // the last point is a spike's tip
    else if (n >= 3 && st.back() == st[1]) st.pop_front(), changed = true;      // the first is
  }
  return {st.begin(), st.end()};
}

__extension__ typedef __int128 Wide;  // twice the area of a cycle in grid units: up to 2^101 per term

// Twice the signed area of a cycle of grid points, in grid units (exact).
Wide twice_area(const std::vector<Pixel>& c) {
  Wide sum = 0;
  const Pixel o = c.front();
  for (std::size_t k = 0; k + 1 < c.size(); ++k) {
    const Wide ax = c[k].i - o.i, ay = c[k].j - o.j, bx = c[k + 1].i - o.i, by = c[k + 1].j - o.j;
    sum += ax * by - ay * bx;
  }
  return sum;  // (the closing side from the last point back to o adds nothing)
}

// Snap rounds cycles whose curves are all segments.
Result<SnappedRegion> snap_segments(const Arrangement& a, const std::vector<RegionCycle>& cycles, double grid) {
  Snapper snapper(a, grid);
  for (const RegionCycle& c : cycles)
    for (const RegionCurve& x : c.curves)
      if (std::optional<Error> e = snapper.add_vertex(x.source)) return *e;
  snapper.index_hot_pixels();
  SnappedRegion out;
  out.grid = grid;
  out.hot_pixels = snapper.hot_pixels();
  Wide total = 0;
  std::vector<Pixel> path;
  for (const RegionCycle& c : cycles) {
    path.clear();
    for (const RegionCurve& x : c.curves) snapper.route(x.source, x.target, path);
    const std::vector<Pixel> k = cleaned(path);
    if (k.size() < 3) continue;
    const Wide twice = twice_area(k);
    if (twice == 0) continue;  // a cycle folded onto itself: it bounds nothing
    total += twice;
    SnappedCycle s;
    for (const Pixel& p : k) s.points.push_back({static_cast<double>(p.i) * grid, static_cast<double>(p.j) * grid});
    s.area = static_cast<double>(twice) / 2 * grid * grid;
    out.cycles.push_back(std::move(s));
  }
  out.area = static_cast<double>(total) / 2 * grid * grid;
  return out;
}

// An arc of a boundary as chords within a quarter grid step of it (the doubles of its rounded ends
// first and last). The points between lie outside the circle, twice as far as the chords' middles
// fall inside it: across a chord the gap to the arc is close to a parabola, which then averages to
// nothing, so flattening neither shrinks nor grows the region on average. Everything is measured
// from the chord between the ends (its middle, its direction, the arc's half angle asin(half chord
// / r)), not from the centre: a nearly straight arc's centre lies so far away that points computed
// from it would be off by more than the grid.
std::optional<Error> flatten(const RegionCurve& x, double grid, std::vector<CurveRecord>& out) {
  const Point p = x.source_approx, q = x.target_approx;
  const double r = std::sqrt(x.circle->r2_approx().mid());
  const double chord = std::hypot(q.x - p.x, q.y - p.y);
  if (chord == 0) return std::nullopt;  // (ends rounded to one point)
  const double dx = (q.x - p.x) / chord, dy = (q.y - p.y) / chord;
  // The arc bulges to the right of p -> q when it runs counterclockwise (an edge is at most half a
  // circle, its centre on the other side).
  const double nx = x.counterclockwise ? dy : -dy, ny = x.counterclockwise ? -dx : dx;
  const double half = chord / 2, phi = std::asin(std::min(1.0, half / r));  // half the arc's angle
  // n chords over angles 2h = 2 phi / n through points at radius rho = 3r / (1 + 2 cos h) stray
  // rho - r = 4r u / (3 - 4u) outwards (u = sin^2(h / 2)), the chords' middles half that inwards: at
  // most a quarter step when u <= 3 step / (16 r + 4 step).
  const double hmax = 2 * std::asin(std::min(1.0, std::sqrt(3 * grid / (16 * r + 4 * grid))));
  const double need = std::ceil(phi / hmax);
  if (!(need <= kMaxChords))
    return grid_error("the grid step " + number(grid) + " is too fine for an arc of radius " + number(r) +
                      ": it would take more than 65536 chords");
  const int n = std::max(1, static_cast<int>(need));
  const double h = phi / n, u = std::sin(h / 2) * std::sin(h / 2);
  const double out_by = 4 * r * u / (3 - 4 * u);  // rho - r
  const Point m{(p.x + q.x) / 2, (p.y + q.y) / 2};
  Point prev = p;
  for (int i = 1; i <= n; ++i) {
    Point next = q;
    if (i < n) {
      // At angle psi from the bisector (from -phi at p to phi at q): along the chord rho sin psi,
      // off it rho cos psi - r cos phi = (rho - r) cos psi + 2r sin((phi + psi) / 2) sin((phi - psi) / 2).
      const double psi = -phi + 2 * h * i;
      const double along = (r + out_by) * std::sin(psi);
      const double off = out_by * std::cos(psi) + 2 * r * std::sin((phi + psi) / 2) * std::sin((phi - psi) / 2);
      next = {m.x + along * dx + off * nx, m.y + along * dy + off * ny};
    }
    if (!(next == prev)) out.push_back(Segment{prev, next});
    prev = next;
  }
  return std::nullopt;
}

}  // namespace

Result<SnappedRegion> snap_round(const Arrangement& a, const std::function<bool(FaceId)>& selected, double grid) {
  if (!(grid > 0) || !std::isfinite(grid)) return grid_error("the grid step must be positive and finite, not " + number(grid));
  const std::vector<RegionCycle> cycles = region_boundary(a, selected);
  bool arcs = false;
  for (const RegionCycle& c : cycles)
    for (const RegionCurve& x : c.curves) arcs = arcs || x.circle != nullptr;
  if (!arcs) return snap_segments(a, cycles, grid);
  // Flattened, arranged again, its positive faces (flattening may fold a sliver over its
  // neighbour: winding 2 there, or -1 outside).
  std::vector<CurveRecord> chords;
  for (const RegionCycle& c : cycles)
    for (const RegionCurve& x : c.curves) {
      if (!x.circle) {
        if (!(x.source_approx == x.target_approx)) chords.push_back(Segment{x.source_approx, x.target_approx});
      } else if (std::optional<Error> e = flatten(x, grid, chords)) {
        return *e;
      }
    }
  Result<Arrangement> b = build_arrangement(chords);
  if (!b) return b.error();
  const Arrangement& flat = *b;
  Result<SnappedRegion> s = snap_segments(
      flat, region_boundary(flat, [&](FaceId f) { return f.index != 0 && flat.face(f).winding > 0; }), grid);
  if (s) s->flattened = true;
  return s;
}

Result<SnappedRegion> snap_round(const BooleanResult& r, double grid) {
  return snap_round(r.overlay.arrangement, [&](FaceId f) { return r.selected[f.index] != 0; }, grid);
}

std::vector<CurveRecord> snapped_records(const SnappedRegion& s) {
  std::vector<CurveRecord> out;
  for (const SnappedCycle& c : s.cycles)
    for (std::size_t k = 0; k < c.points.size(); ++k) out.push_back(Segment{c.points[k], c.points[(k + 1) % c.points.size()]});
  return out;
}

std::string snapped_svg_path(const SnappedRegion& s) {
  std::string out;
  for (const SnappedCycle& c : s.cycles) {
    for (std::size_t k = 0; k < c.points.size(); ++k) {
      if (!out.empty()) out += ' ';
      out += k == 0 ? "M " : "L ";
      out += detail::shortest(c.points[k].x) + ' ' + detail::shortest(c.points[k].y);
    }
    out += " Z";
  }
  return out;
}

}  // namespace arcsweep
