#include <arcsweep/arrangement/svg.hpp>

#include <algorithm>
#include <array>
#include <cstdio>
#include <cmath>
#include <limits>
#include <string>

#include <arcsweep/kernel/circle.hpp>

#include "shortest.hpp"

namespace arcsweep {
namespace {

using detail::shortest;

// The path command to `to` along a line (circle == nullptr) or the upper or lower half of a
// circle, traversed left to right or not. In arrangement coordinates (y up) a counterclockwise
// arc has SVG sweep-flag 1; a picture's y flip is a transform on the whole group, which SVG
// applies to the arc as well.
std::string path_command(const Circle* circle, bool upper, Point to, bool left_to_right) {
  if (!circle) return "L" + shortest(to.x) + " " + shortest(to.y);
  const double r = std::sqrt(circle->r2_approx().mid());
  const bool ccw = upper != left_to_right;
  return "A" + shortest(r) + " " + shortest(r) + " 0 0 " + (ccw ? "1 " : "0 ") + shortest(to.x) + " " + shortest(to.y);
}

// One x-monotone curve, from one end to the other, as path data.
std::string curve_command(const XCurve& c, bool left_to_right) {
  const Point v = (left_to_right ? c.right() : c.left()).approx();
  return path_command(c.is_arc() ? &c.circle() : nullptr, c.is_arc() && c.is_upper(), v, left_to_right);
}

// The same along the support of edge e, to a given point.
std::string support_command(const Arrangement& a, std::uint32_t e, Point to, bool left_to_right) {
  const Arrangement::Support& s = a.support(a.edges()[e].support);
  return path_command(s.circle(), s.upper(), to, left_to_right);
}

// Distinct colours for neighbouring pieces: hues a golden angle apart.
std::string piece_colour(std::size_t k) {
  const double h = std::fmod(static_cast<double>(k) * 137.50776405, 360.0) / 60.0;
  const double s = 0.55, l = 0.62 + 0.12 * static_cast<double>(k % 3) / 2.0;
  const double c = (1 - std::fabs(2 * l - 1)) * s, x = c * (1 - std::fabs(std::fmod(h, 2.0) - 1)), m = l - c / 2;
  double rgb[3] = {0, 0, 0};
  const int sector = static_cast<int>(h) % 6;
  const int order[6][3] = {{0, 1, 2}, {1, 0, 2}, {2, 0, 1}, {2, 1, 0}, {1, 2, 0}, {0, 2, 1}};
  rgb[order[sector][0]] = c;
  rgb[order[sector][1]] = x;
  char buf[8];
  const auto byte = [](double v) { return static_cast<int>(std::lround(std::fmin(1.0, std::fmax(0.0, v)) * 255)); };
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", byte(rgb[0] + m), byte(rgb[1] + m), byte(rgb[2] + m));
  return buf;
}

// The picture's frame around a bounding box: a 4 % margin, the scale to width_px, the height.
struct Frame {
  double x0, y0, x1, y1, pad, scale, height_px;
};
Frame frame(double x0, double y0, double x1, double y1, double width_px) {
  if (!(x0 <= x1)) x0 = y0 = 0, x1 = y1 = 1;
  // A picture of a single point or a horizontal/vertical line still needs a nonzero extent.
  double w = x1 - x0, h = y1 - y0;
  if (!(w > 0)) w = h > 0 ? h : 1;
  if (!(h > 0)) h = w;
  const double pad = 0.04 * std::max(w, h);
  const double scale = width_px / (w + 2 * pad);
  return {x0, y0, x1, y1, pad, scale, std::ceil((h + 2 * pad) * scale)};
}

const char* winding_colour(int w) {
  static const char* kColours[] = {"#ffffff", "#9ecae1", "#4292c6", "#08519c", "#08306b"};
  if (w < 0) return w == -1 ? "#fc9272" : "#de2d26";
  return kColours[std::min(w, 4)];
}

}  // namespace

std::string cycle_path(const Arrangement& a, HalfedgeId start) {
  const Point p0 = a.vertex(a.origin(start)).point.approx();
  std::string d = "M" + shortest(p0.x) + " " + shortest(p0.y);
  HalfedgeId h = start;
  do {
    d += curve_command(a.curve(Arrangement::edge_of(h)), Arrangement::is_left_to_right(h));
    h = a.halfedge(h).next;
  } while (h != start);
  return d + "Z";
}

std::string trapezoid_path(const Arrangement& a, const Trapezoid& t) {
  const std::array<Point, 4> c = corners(a, t);
  return "M" + shortest(c[0].x) + " " + shortest(c[0].y) + support_command(a, t.bottom.index, c[1], true) + "L" + shortest(c[2].x) +
         " " + shortest(c[2].y) + support_command(a, t.top.index, c[3], false) + "Z";
}

void write_decomposition_svg(std::ostream& out, const std::vector<DecompositionView>& views,
                             const DecompositionSvgOptions& o) {
  double x0 = std::numeric_limits<double>::infinity(), y0 = x0, x1 = -x0, y1 = -x0;
  for (const DecompositionView& v : views) {
    for (const auto& t : v.decomposition->trapezoids) {
      for (const Point p : corners(*v.arrangement, t))
        x0 = std::min(x0, p.x), y0 = std::min(y0, p.y), x1 = std::max(x1, p.x), y1 = std::max(y1, p.y);
    }
    for (const auto& vx : v.arrangement->vertices()) {
      const Point p = vx.point.approx();
      x0 = std::min(x0, p.x), y0 = std::min(y0, p.y), x1 = std::max(x1, p.x), y1 = std::max(y1, p.y);
    }
  }
  const Frame f = frame(x0, y0, x1, y1, o.width_px);
  const double pad = f.pad, scale = f.scale, height_px = f.height_px;
  x0 = f.x0, y0 = f.y0, y1 = f.y1;
  const double stroke = 0.8 / scale;
  out << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << shortest(o.width_px) << "\" height=\"" << shortest(height_px)
      << "\" viewBox=\"0 0 " << shortest(o.width_px) << " " << shortest(height_px) << "\">\n"
      << "<rect width=\"100%\" height=\"100%\" fill=\"#ffffff\"/>\n";
  if (o.flip_y)
    out << "<g transform=\"scale(" << shortest(scale) << " " << shortest(-scale) << ") translate(" << shortest(pad - x0) << " "
        << shortest(-(y1 + pad)) << ")\">\n";
  else
    out << "<g transform=\"scale(" << shortest(scale) << ") translate(" << shortest(pad - x0) << " " << shortest(pad - y0) << ")\">\n";
  std::size_t k = 0;
  for (const DecompositionView& v : views) {
    out << "<g stroke=\"#555\" stroke-width=\"" << shortest(stroke * 0.5) << "\">\n";
    for (const auto& t : v.decomposition->trapezoids)
      out << "<path fill=\"" << piece_colour(k++) << "\" d=\"" << trapezoid_path(*v.arrangement, t) << "\"/>\n";
    out << "</g>\n<g fill=\"none\" stroke=\"#000\" stroke-width=\"" << shortest(stroke * 1.5) << "\">\n";
    const Arrangement& a = *v.arrangement;
    const FillRule rule = v.decomposition->rule;
    for (std::uint32_t e = 0; e < a.number_of_edges(); ++e) {
      const bool above = is_filled(rule, a.face(a.halfedge(HalfedgeId(2 * e)).face).winding);
      const bool below = is_filled(rule, a.face(a.halfedge(HalfedgeId(2 * e + 1)).face).winding);
      if (above == below) continue;
      const Point l = a.vertex(a.edge(EdgeId(e)).left).point.approx();
      const Point r = a.vertex(a.edge(EdgeId(e)).right).point.approx();
      out << "<path d=\"M" << shortest(l.x) << " " << shortest(l.y) << support_command(a, e, r, true) << "\"/>\n";
    }
    out << "</g>\n";
  }
  out << "</g>\n</svg>\n";
}

void write_svg(std::ostream& out, const Arrangement& a, const SvgOptions& o) {
  double x0 = std::numeric_limits<double>::infinity(), y0 = x0, x1 = -x0, y1 = -x0;
  const auto grow = [&](Point p) {
    x0 = std::min(x0, p.x), y0 = std::min(y0, p.y), x1 = std::max(x1, p.x), y1 = std::max(y1, p.y);
  };
  for (const auto& v : a.vertices()) grow(v.point.approx());
  for (std::uint32_t i = 0; i < a.number_of_edges(); ++i) {  // arcs bulge beyond their ends
    const XCurve c = a.curve(EdgeId(i));
    if (c.is_arc()) {
      const Point l = c.left().approx(), r = c.right().approx();
      const double cy = c.circle().cy_approx().mid(), rad = std::sqrt(c.circle().r2_approx().mid());
      const double cx = c.circle().cx_approx().mid();
      if (l.x <= cx && cx <= r.x) grow({cx, c.is_upper() ? cy + rad : cy - rad});
    }
  }
  const Frame f = frame(x0, y0, x1, y1, o.width_px);
  const double pad = f.pad, scale = f.scale, height_px = f.height_px;
  x0 = f.x0, y1 = f.y1;
  const double stroke = 1.2 / scale, dot = 2.2 / scale;
  out << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << shortest(o.width_px) << "\" height=\"" << shortest(height_px)
      << "\" viewBox=\"0 0 " << shortest(o.width_px) << " " << shortest(height_px) << "\">\n"
      << "<rect width=\"100%\" height=\"100%\" fill=\"#f7f7f7\"/>\n"
      << "<g transform=\"scale(" << shortest(scale) << " " << shortest(-scale) << ") translate(" << shortest(pad - x0) << " "
      << shortest(-(y1 + pad)) << ")\">\n";
  if (o.faces && a.closed()) {
    for (std::size_t f = 1; f < a.number_of_faces(); ++f) {
      const Arrangement::Face& face = a.faces()[f];
      std::string d = cycle_path(a, face.outer);
      for (const HalfedgeId hole : a.holes(FaceId(static_cast<std::uint32_t>(f)))) d += cycle_path(a, hole);
      out << "<path fill-rule=\"evenodd\" fill=\"" << winding_colour(face.winding) << "\" d=\"" << d << "\"/>\n";
    }
  }
  out << "<g fill=\"none\" stroke=\"#222\" stroke-width=\"" << shortest(stroke) << "\">\n";
  for (std::uint32_t i = 0; i < a.number_of_edges(); ++i) {
    const XCurve c = a.curve(EdgeId(i));
    const Point l = c.left().approx();
    out << "<path d=\"M" << shortest(l.x) << " " << shortest(l.y) << curve_command(c, true) << "\""
        << (a.curves(EdgeId(i)).size() > 1 ? " stroke=\"#c51b7d\"" : "") << "/>\n";
  }
  out << "</g>\n";
  if (o.vertices) {
    out << "<g fill=\"#d95f02\">\n";
    for (const auto& v : a.vertices()) {
      const Point p = v.point.approx();
      out << "<circle cx=\"" << shortest(p.x) << "\" cy=\"" << shortest(p.y) << "\" r=\"" << shortest(dot) << "\"/>\n";
    }
    out << "</g>\n";
  }
  out << "</g>\n</svg>\n";
}

}  // namespace arcsweep
