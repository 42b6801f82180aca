// The CPU half of drawing: approximation, decomposition or tessellation, and the vertex data of
// every method (render.hpp). Everything here is an output conversion: exact geometry from the
// arrangement becomes doubles in pixel space, then floats for the GPU.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>
#include <variant>

#include <arcsweep/approx/scene.hpp>
#include <arcsweep/arrangement/decompose.hpp>
#include <arcsweep/render/render.hpp>

#include "glu_tess.hpp"

namespace arcsweep::render {

const char* method_name(Method m) {
  switch (m) {
    case Method::StencilArcs: return "stencil-arcs";
    case Method::StencilLines: return "stencil-lines";
    case Method::Trapezoids: return "trapezoids";
    case Method::Triangles: return "triangles";
    case Method::TrianglesGlu: return "triangles-glu";
  }
  return "?";
}

std::optional<Method> parse_method(std::string_view s) {
  for (Method m : kAllMethods)
    if (s == method_name(m)) return m;
  return std::nullopt;
}

bool uses_arcs(Method m) { return m == Method::StencilArcs || m == Method::Trapezoids; }

namespace {

using clock_type = std::chrono::steady_clock;
double ms_since(clock_type::time_point t0) {
  return std::chrono::duration<double, std::milli>(clock_type::now() - t0).count();
}

constexpr double kPi = 3.14159265358979323846;
// A circular piece whose sagitta is below this many pixels is drawn as its chord.
constexpr double kFlatSagitta = 1.0 / 256;
// Cover geometry reaches this far past what it covers (pixels), so that no sample on the
// boundary is missed; the shaders discard what lies outside.
constexpr double kPad = 0.5;

struct P2 {
  double x, y;
};
P2 operator+(P2 a, P2 b) { return {a.x + b.x, a.y + b.y}; }
P2 operator-(P2 a, P2 b) { return {a.x - b.x, a.y - b.y}; }
P2 operator*(double k, P2 a) { return {k * a.x, k * a.y}; }
double cross(P2 a, P2 b) { return a.x * b.y - a.y * b.x; }
double dot(P2 a, P2 b) { return a.x * b.x + a.y * b.y; }
double orient(P2 a, P2 b, P2 c) { return cross(b - a, c - a); }

struct Box {
  double x0 = INFINITY, y0 = INFINITY, x1 = -INFINITY, y1 = -INFINITY;
  void add(P2 p) {
    x0 = std::min(x0, p.x), y0 = std::min(y0, p.y), x1 = std::max(x1, p.x), y1 = std::max(y1, p.y);
  }
  bool empty() const { return !(x0 <= x1); }
  bool overlaps(const Box& o) const { return x0 <= o.x1 && o.x0 <= x1 && y0 <= o.y1 && o.y0 <= y1; }
};

struct Colour {
  std::uint8_t r, g, b, a;
};

// A colour per piece for --piece-colours: hues spaced by the golden angle.
Colour piece_colour(std::size_t k, std::uint8_t alpha) {
  const double h = std::fmod(double(k) * 0.6180339887498949, 1.0) * 6;
  const double s = 0.55, v = 0.92;
  const int i = int(h);
  const double f = h - i, p = v * (1 - s), q = v * (1 - s * f), t = v * (1 - s * (1 - f));
  double r = v, g = t, b = p;
  switch (i % 6) {
    case 0: r = v, g = t, b = p; break;
    case 1: r = q, g = v, b = p; break;
    case 2: r = p, g = v, b = t; break;
    case 3: r = p, g = q, b = v; break;
    case 4: r = t, g = p, b = v; break;
    default: r = v, g = p, b = q; break;
  }
  const auto byte = [](double x) { return std::uint8_t(std::lround(std::clamp(x, 0.0, 1.0) * 255)); };
  return {byte(r), byte(g), byte(b), alpha};
}

Vertex plain(P2 p, Colour c) {
  Vertex v;
  v.x = float(p.x), v.y = float(p.y);
  v.rgba[0] = c.r, v.rgba[1] = c.g, v.rgba[2] = c.b, v.rgba[3] = c.a;
  return v;
}

void triangle(std::vector<Vertex>& out, P2 a, P2 b, P2 c, Colour col) {
  out.push_back(plain(a, col));
  out.push_back(plain(b, col));
  out.push_back(plain(c, col));
}

// A fan triangle; none where it has no area (an edge through the pivot counts nothing, and
// llvmpipe pays for every triangle it sets up).
void fan(std::vector<Vertex>& out, P2 pivot, P2 b, P2 c, Colour col) {
  if (orient(pivot, b, c) != 0) triangle(out, pivot, b, c, col);
}

// One curve of a curved vertex: a point on it (anchor) and, for a line, its direction left to
// right (unit); for an arc, e = centre - anchor and k = |e|^2 - r^2 (about 0). The fragment shader
// evaluates |w|^2 - 2 w.e + k = |p - centre|^2 - r^2 with w = p - anchor, small near the curve.
struct CurveParams {
  P2 anchor{0, 0};
  P2 e{0, 0};
  double k = 0;
  int type = 0;  // 0 line, 1 upper arc, 2 lower arc, 3 not tested (the geometry is exact)
};

void set_curve(Vertex& v, int slot, const CurveParams& c) {
  v.curve[slot][0] = float(c.anchor.x);
  v.curve[slot][1] = float(c.anchor.y);
  v.curve[slot][2] = float(c.e.x);
  v.curve[slot][3] = float(c.e.y);
  v.curve[slot][4] = float(c.k);
  v.type[slot] = float(c.type);
}

struct Builder {
  Builder(const View& v, const PrepareOptions& o, Prepared& p) : view(v), options(o), out(p) {}
  const View& view;
  const PrepareOptions& options;
  Prepared& out;

  P2 map(Point p) const { return {view.scale * p.x + view.tx, view.scale * p.y + view.ty}; }

  // -- stencil methods ---------------------------------------------------------------------------

  struct StencilPath {
    std::vector<Vertex> fans, segments, cover;
    Box box;
    FillRule rule;
  };
  std::vector<StencilPath> batch;
  std::vector<Box> batch_boxes;
  // The batch's boxes by the cells of a coarse grid over the picture that they touch (boxes
  // outside it fall in its border cells), so that a new box is tested against its neighbours only.
  static constexpr int kGrid = 64;
  std::vector<std::vector<std::uint32_t>> cells = std::vector<std::vector<std::uint32_t>>(kGrid * kGrid);
  std::vector<int> used_cells;
  void cell_range(const Box& b, int& i0, int& i1, int& j0, int& j1) const {
    const auto cell = [](double v, int size) { return std::clamp(int(std::floor(v / size * kGrid)), 0, kGrid - 1); };
    i0 = cell(b.x0, view.width), i1 = cell(b.x1, view.width), j0 = cell(b.y0, view.height), j1 = cell(b.y1, view.height);
  }
  bool overlaps_batch(const Box& b) const {
    int i0, i1, j0, j1;
    cell_range(b, i0, i1, j0, j1);
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i)
        for (std::uint32_t k : cells[std::size_t(j * kGrid + i)])
          if (batch_boxes[k].overlaps(b)) return true;
    return false;
  }
  void add_box(const Box& b) {
    int i0, i1, j0, j1;
    cell_range(b, i0, i1, j0, j1);
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i) {
        auto& c = cells[std::size_t(j * kGrid + i)];
        if (c.empty()) used_cells.push_back(j * kGrid + i);
        c.push_back(std::uint32_t(batch_boxes.size()));
      }
    batch_boxes.push_back(b);
  }

  // The circular piece of the circle (c, r) from angle t0 over `sweep` (signed, |sweep| <= 2 pi),
  // starting at a and ending at b (given, so that consecutive curves meet exactly): fan triangles
  // and, where it bulges visibly, circular-segment cover quads, in pieces of at most 90 degrees.
  void stencil_arc(StencilPath& sp, P2 pivot, P2 c, double r, double t0, double sweep, P2 a, P2 b, Colour col) {
    const int n = std::max(1, int(std::ceil(std::abs(sweep) / (kPi / 2) - 1e-9)));
    P2 prev = a;
    for (int k = 1; k <= n; ++k) {
      const double t = t0 + sweep * k / n;
      const P2 next = k == n ? b : P2{c.x + r * std::cos(t), c.y + r * std::sin(t)};
      fan(sp.fans, pivot, prev, next, col);
      sp.box.add(prev);
      const double half = std::abs(sweep) / n / 2;
      const double sagitta = r * (1 - std::cos(half));
      if (sagitta > kFlatSagitta) {
        const P2 m = 0.5 * (prev + next);
        const double tm = t0 + sweep * (k - 0.5) / n;
        const P2 out_dir{std::cos(tm), std::sin(tm)};  // from the centre through the arc's middle
        const double h = sagitta + kPad;
        const P2 q0 = prev + h * out_dir, q1 = next + h * out_dir;
        CurveParams cp;
        cp.anchor = m;
        cp.e = c - m;
        const P2 chord = next - prev;
        cp.k = -0.25 * dot(chord, chord);  // |c - m|^2 - r^2: m is the chord's midpoint
        cp.type = 1;
        // The quad's triangles turn the way the piece turns (sign of the sweep), so that they
        // count the circular segment with the sign the path gives it.
        P2 quad[6] = {prev, q0, q1, prev, q1, next};
        if ((orient(prev, q0, q1) > 0) != (sweep > 0)) std::swap(quad[1], quad[2]), std::swap(quad[4], quad[5]);
        for (const P2& p : quad) {
          Vertex v = plain(p, col);
          v.kind = 1;
          set_curve(v, 0, cp);
          sp.segments.push_back(v);
          sp.box.add(p);
        }
      }
      prev = next;
    }
    sp.box.add(b);
  }

  void stencil_record(StencilPath& sp, P2 pivot, const CurveRecord& rec, Colour col) {
    if (const auto* s = std::get_if<Segment>(&rec)) {
      fan(sp.fans, pivot, map(s->source), map(s->target), col);
      sp.box.add(map(s->source));
      sp.box.add(map(s->target));
      return;
    }
    if (const auto* ci = std::get_if<CircleRecord>(&rec)) {
      const P2 c = map(ci->centre);
      const double r = view.scale * std::abs(ci->radius);
      const P2 a{c.x + r, c.y};
      stencil_arc(sp, pivot, c, r, 0, 2 * kPi, a, a, col);  // counterclockwise (y down: as the file says)
      return;
    }
    const auto& arc = std::get<ArcRecord>(rec);
    const P2 a = map(arc.source), m = map(arc.mid), b = map(arc.target);
    // The circumcentre, in doubles (an output conversion).
    const P2 ab = b - a, am = m - a;
    const double d = 2 * cross(am, ab);
    if (d == 0 || !std::isfinite(d)) {
      fan(sp.fans, pivot, a, b, col);
      sp.box.add(a), sp.box.add(b);
      return;
    }
    const P2 c = a + (1 / d) * P2{ab.y * dot(am, am) - am.y * dot(ab, ab), am.x * dot(ab, ab) - ab.x * dot(am, am)};
    const double r = std::hypot(a.x - c.x, a.y - c.y);
    const double ta = std::atan2(a.y - c.y, a.x - c.x), tb = std::atan2(b.y - c.y, b.x - c.x);
    const bool ccw = orient(a, m, b) > 0;
    double sweep = tb - ta;
    if (ccw) {
      while (sweep <= 0) sweep += 2 * kPi;
    } else {
      while (sweep >= 0) sweep -= 2 * kPi;
    }
    if (arc.source == arc.target) sweep = ccw ? 2 * kPi : -2 * kPi;
    if (!std::isfinite(r) || !std::isfinite(sweep)) {
      fan(sp.fans, pivot, a, b, col);
      return;
    }
    stencil_arc(sp, pivot, c, r, ta, sweep, a, b, col);
  }

  void flush_batch() {
    if (batch.empty()) return;
    ++out.stats.batches;
    // Paths in one batch share their rule (a new rule starts a new batch).
    const FillRule rule = batch.front().rule;
    const auto append = [&](DrawItem::Pass pass, std::vector<Vertex> StencilPath::*part) {
      DrawItem item;
      item.pass = pass;
      item.rule = rule;
      item.first = std::uint32_t(out.vertices.size());
      for (StencilPath& sp : batch) out.vertices.insert(out.vertices.end(), (sp.*part).begin(), (sp.*part).end());
      item.count = std::uint32_t(out.vertices.size() - item.first);
      if (item.count) out.items.push_back(item);
    };
    append(DrawItem::Pass::StencilPlain, &StencilPath::fans);
    append(DrawItem::Pass::StencilCurved, &StencilPath::segments);
    append(DrawItem::Pass::Cover, &StencilPath::cover);
    batch.clear();
    batch_boxes.clear();
    for (int c : used_cells) cells[std::size_t(c)].clear();
    used_cells.clear();
  }

  // Batches keep paint order: a path joins the current batch only if its box overlaps no box in it
  // (so nothing drawn in the batch is under or over it) and it has the batch's rule.
  static constexpr std::size_t kMaxBatch = 1 << 20;

  void stencil_path(std::size_t index, const std::vector<CurveRecord>& records, FillRule rule, Colour col) {
    if (records.empty()) return;
    StencilPath sp;
    sp.rule = rule;
    const P2 pivot = map(record_start(records.front()));
    sp.box.add(pivot);
    for (const CurveRecord& r : records) stencil_record(sp, pivot, r, col);
    out.stats.triangles += sp.fans.size() / 3;
    out.stats.quads += sp.segments.size() / 6 + 1;
    Box& b = sp.box;
    b.x0 -= kPad, b.y0 -= kPad, b.x1 += kPad, b.y1 += kPad;
    const Colour cover = options.piece_colours ? piece_colour(index, col.a) : col;
    triangle(sp.cover, {b.x0, b.y0}, {b.x1, b.y0}, {b.x1, b.y1}, cover);
    triangle(sp.cover, {b.x0, b.y0}, {b.x1, b.y1}, {b.x0, b.y1}, cover);
    const bool joins = options.batch && !batch.empty() && batch.front().rule == rule && batch.size() < kMaxBatch && !overlaps_batch(b);
    if (!joins) flush_batch();
    add_box(b);
    batch.push_back(std::move(sp));
    if (!options.batch) flush_batch();
  }

  // -- trapezoids --------------------------------------------------------------------------------

  CurveParams curve_params(const Arrangement& a, EdgeId e, Point anchor_doc) const {
    CurveParams cp;
    cp.anchor = map(anchor_doc);
    const Arrangement::Support& s = a.support(a.edge(e).support);
    if (!s.is_arc()) {
      const P2 d = map(s.b()) - map(s.a());
      const double len = std::hypot(d.x, d.y);
      cp.e = len > 0 ? (1 / len) * d : P2{1, 0};
      cp.type = 0;
      return cp;
    }
    const Circle& c = *s.circle();
    const P2 centre = map({c.cx_approx().mid(), c.cy_approx().mid()});
    const double r = view.scale * std::sqrt(c.r2_approx().mid());
    cp.e = centre - cp.anchor;
    cp.k = dot(cp.e, cp.e) - r * r;
    cp.type = s.upper() ? 1 : 2;
    return cp;
  }

  std::optional<Error> trapezoid_path(std::size_t index, const std::vector<CurveRecord>& records, FillRule rule, Colour col) {
    auto t0 = clock_type::now();
    auto built = build_arrangement(records);
    if (!built) return Error{built.error().kind, "path " + std::to_string(index) + ": " + built.error().message, "", 0};
    const Arrangement a = std::move(*built);
    auto d = decompose(a, rule);
    out.stats.decompose_ms += ms_since(t0);
    if (!d) return Error{d.error().kind, "path " + std::to_string(index) + ": " + d.error().message, "", 0};
    t0 = clock_type::now();
    for (const Trapezoid& t : d->trapezoids) {
      const std::array<Point, 4> c = corners(a, t);  // bottom-left, bottom-right, top-right, top-left
      CurveParams bottom = curve_params(a, t.bottom, c[0]), top = curve_params(a, t.top, c[3]);
      const P2 bl = map(c[0]), br = map(c[1]), tr = map(c[2]), tl = map(c[3]);
      const double xl = bl.x, xr = br.x;
      // The quad: between the walls, from the bottom curve's chord to the top curve's. A straight
      // side is its own chord: drawn exactly, the rasterizer antialiases it and the shader does
      // not test it. An arc side's chord is moved outward by the arc's largest vertical distance
      // from it (where the arc's tangent is parallel to the chord) when the arc bulges outward,
      // and by a margin either way; the shader keeps the samples on the arc's inner side.
      const auto bulge = [&](const CurveParams& cp, P2 from, P2 to) {
        const P2 centre = cp.anchor + cp.e;
        const double r = std::sqrt(std::max(0.0, dot(cp.e, cp.e) - cp.k));
        const P2 chord = to - from;
        const double len = std::hypot(chord.x, chord.y);
        if (!(chord.x > 0) || !(len > 0)) return double(INFINITY);
        const double distance = std::abs(cross(chord, centre - from)) / len;  // centre to the chord's line
        return std::max(0.0, r - distance) * len / chord.x;
      };
      double yb[2] = {bl.y, br.y}, yt[2] = {tl.y, tr.y};
      Box box;
      for (const P2& p : {bl, br, tr, tl}) box.add(p);
      // An arc's extreme between the walls bounds the quad too: the lowest point of a lower bottom
      // arc, the highest of an upper top arc.
      const auto extreme = [&](const CurveParams& cp, int type, double sign) {
        if (cp.type != type) return;
        const P2 centre = cp.anchor + cp.e;
        if (centre.x >= xl && centre.x <= xr) box.add({centre.x, centre.y + sign * std::sqrt(std::max(0.0, dot(cp.e, cp.e) - cp.k))});
      };
      extreme(bottom, 2, -1);
      extreme(top, 1, +1);
      if (bottom.type == 0) {
        bottom.type = 3;  // exact: no test
      } else {
        // The moved chord, or the box's bottom edge where that leaves less outside the piece
        // (a steep chord's arc reaches far below it); each lies below the whole arc.
        const double down = (bottom.type == 2 ? bulge(bottom, bl, br) : 0) + kPad;
        if ((yb[0] + yb[1]) / 2 - down >= box.y0 - kPad) {
          for (double& y : yb) y -= down;
        } else {
          yb[0] = yb[1] = box.y0 - kPad;
        }
      }
      if (top.type == 0) {
        top.type = 3;
      } else {
        const double up = (top.type == 1 ? bulge(top, tl, tr) : 0) + kPad;
        if ((yt[0] + yt[1]) / 2 + up <= box.y1 + kPad) {
          for (double& y : yt) y += up;
        } else {
          yt[0] = yt[1] = box.y1 + kPad;
        }
      }
      const Colour pc = options.piece_colours ? piece_colour(out.stats.quads, col.a) : col;
      const P2 quad[6] = {{xl, yb[0]}, {xr, yb[1]}, {xr, yt[1]}, {xl, yb[0]}, {xr, yt[1]}, {xl, yt[0]}};
      const bool straight = bottom.type == 3 && top.type == 3;
      for (const P2& p : quad) {
        Vertex v = plain(p, pc);
        v.kind = straight ? 0 : 2;
        set_curve(v, 0, bottom);
        set_curve(v, 1, top);
        out.vertices.push_back(v);
      }
      ++out.stats.quads;
    }
    out.stats.vertices_ms += ms_since(t0);
    return std::nullopt;
  }

  // -- triangles ---------------------------------------------------------------------------------

  std::optional<Error> triangle_path(std::size_t index, const std::vector<CurveRecord>& records, FillRule rule, Colour col) {
    auto t0 = clock_type::now();
    std::vector<Point> corners;
    if (options.method == Method::Triangles) {
      auto t = triangulate(records, rule);
      if (!t) return Error{t.error().kind, "path " + std::to_string(index) + ": " + t.error().message, "", 0};
      out.stats.decompose_ms += ms_since(t0);
      t0 = clock_type::now();
      corners.reserve(t->triangles.size() * 3);
      for (const auto& tri : t->triangles)
        for (std::uint32_t k : tri) corners.push_back(t->vertices[k]);
    } else {
      if (auto e = detail::glu_triangles(records, rule, corners))
        return Error{e->kind, "path " + std::to_string(index) + ": " + e->message, "", 0};
      out.stats.tessellate_ms += ms_since(t0);
      t0 = clock_type::now();
    }
    for (std::size_t k = 0; k + 2 < corners.size(); k += 3) {
      const Colour pc = options.piece_colours ? piece_colour(out.stats.triangles, col.a) : col;
      triangle(out.vertices, map(corners[k]), map(corners[k + 1]), map(corners[k + 2]), pc);
      ++out.stats.triangles;
    }
    out.stats.vertices_ms += ms_since(t0);
    return std::nullopt;
  }
};

}  // namespace

Result<Prepared> prepare(const approx::Scene& scene, const View& view, const PrepareOptions& options) {
  if (!(view.width >= 1 && view.height >= 1 && view.scale > 0 && std::isfinite(view.scale)))
    return Error{Error::Kind::Value, "prepare: the view has no size or no scale", "", 0};
  const bool stencil = options.method == Method::StencilArcs || options.method == Method::StencilLines;
  if (stencil && options.rule && *options.rule != FillRule::EvenOdd && *options.rule != FillRule::NonZero)
    return Error{Error::Kind::Unsupported,
                 std::string(method_name(options.method)) + " draws the even-odd and nonzero rules only, not " + to_string(*options.rule),
                 "", 0};
  Prepared out;
  out.method = options.method;
  out.view = view;
  approx::ApproxOptions ao;
  ao.method = uses_arcs(options.method) ? approx::Method::Biarc : approx::Method::Lines;
  ao.tolerance = options.tolerance > 0 ? options.tolerance : kDefaultTolerancePx / view.scale;
  ao.progress = options.progress;
  out.stats.tolerance = ao.tolerance;
  auto t0 = clock_type::now();
  auto approximated = approx::approximate_scene(scene, ao, false);
  out.stats.approx_ms = ms_since(t0);
  if (!approximated) return approximated.error();
  out.stats.curves = std::size_t(approximated->stats.arcs + approximated->stats.segments + approximated->stats.circles);

  Builder b(view, options, out);
  ProgressMeter meter(options.progress, "paths", scene.paths.size());
  for (std::size_t i = 0; i < scene.paths.size(); ++i) {
    meter.update(i);
    const approx::FilledPath& p = scene.paths[i];
    const std::vector<CurveRecord>& records = approximated->paths[i].records;
    if (records.empty()) continue;
    ++out.stats.paths;
    const FillRule rule = options.rule ? *options.rule : p.rule;
    const auto alpha = std::uint8_t(std::lround(std::clamp(p.opacity, 0.0, 1.0) * 255));
    const Colour col{p.fill.r, p.fill.g, p.fill.b, alpha};
    std::optional<Error> e;
    switch (options.method) {
      case Method::StencilArcs:
      case Method::StencilLines: {
        const auto t1 = clock_type::now();
        b.stencil_path(i, records, rule, col);
        out.stats.vertices_ms += ms_since(t1);
        break;
      }
      case Method::Trapezoids: e = b.trapezoid_path(i, records, rule, col); break;
      case Method::Triangles:
      case Method::TrianglesGlu: e = b.triangle_path(i, records, rule, col); break;
    }
    if (e) return *e;
  }
  meter.finish();
  if (stencil) {
    b.flush_batch();
  } else if (!out.vertices.empty()) {
    DrawItem item;
    item.pass = options.method == Method::Trapezoids ? DrawItem::Pass::Curved : DrawItem::Pass::Plain;
    item.count = std::uint32_t(out.vertices.size());
    out.items.push_back(item);
  }
  double drawn = 0, curved = 0;
  for (const DrawItem& item : out.items)
    for (std::uint32_t k = item.first; k + 2 < item.first + item.count; k += 3) {
      const Vertex* v = &out.vertices[k];
      const double area =
          std::abs(double(v[1].x - v[0].x) * double(v[2].y - v[0].y) - double(v[1].y - v[0].y) * double(v[2].x - v[0].x)) / 2;
      drawn += area;
      if (item.pass == DrawItem::Pass::Curved || item.pass == DrawItem::Pass::StencilCurved) curved += area;
    }
  out.stats.coverage = drawn / (double(view.width) * double(view.height));
  out.stats.curved_coverage = curved / (double(view.width) * double(view.height));
  out.stats.gl_triangles = out.vertices.size() / 3;
  // Vertices are floats: geometry so far outside the picture that a float cannot hold it is an
  // error, not a silently wrong picture.
  for (const Vertex& v : out.vertices) {
    bool finite = std::isfinite(v.x) && std::isfinite(v.y);
    for (const auto& c : v.curve)
      for (float f : c) finite = finite && std::isfinite(f);
    if (!finite)
      return Error{Error::Kind::Value, "the geometry lies too far outside the picture for float vertices", "", 0};
  }
  return out;
}

}  // namespace arcsweep::render
