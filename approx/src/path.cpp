// SVG path data: grammar (SVG 1.1 section 8.3.9, with SVG 2's leniency on separators) and geometry.
#include <arcsweep/approx/path.hpp>

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <string>
#include <system_error>

namespace arcsweep::approx {

int path_command_arity(char letter) {
  switch (letter) {
    case 'M': case 'm': case 'L': case 'l': case 'T': case 't': return 2;
    case 'H': case 'h': case 'V': case 'v': return 1;
    case 'C': case 'c': return 6;
    case 'S': case 's': case 'Q': case 'q': return 4;
    case 'A': case 'a': return 7;
    case 'Z': case 'z': return 0;
    default: return -1;
  }
}

const char* curve_kind_name(CurveKind k) {
  switch (k) {
    case CurveKind::Line: return "lines";
    case CurveKind::Quadratic: return "quadratics";
    case CurveKind::Cubic: return "cubics";
    case CurveKind::CircularArc: return "circular_arcs";
    case CurveKind::EllipticalArc: return "elliptical_arcs";
    case CurveKind::Circle: return "circles";
  }
  return "?";
}

Point PathCurve::arc_point(double theta) const { return centre + ellipse.apply_linear({std::cos(theta), std::sin(theta)}); }

// ---- grammar -------------------------------------------------------------------------------

namespace {

bool is_wsp(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f'; }
bool is_digit(char c) { return c >= '0' && c <= '9'; }

class PathParser {
 public:
  explicit PathParser(std::string_view s) : s_(s) {}

  Result<std::vector<PathCommand>> run() {
    std::vector<PathCommand> out;
    skip_wsp();
    if (at_end()) return out;  // empty path data: valid, draws nothing
    if (s_[i_] != 'M' && s_[i_] != 'm') return error("path data must begin with a moveto (M or m)");
    while (!at_end()) {
      const char letter = s_[i_];
      const int arity = path_command_arity(letter);
      if (arity < 0) return error(std::string("unexpected character '") + printable(letter) + "' (expected a command letter)");
      ++i_;
      if (arity == 0) {
        out.push_back({letter, {}});
        skip_comma_wsp_between_groups();
        continue;
      }
      char repeat = letter;
      if (letter == 'M') repeat = 'L';
      if (letter == 'm') repeat = 'l';
      bool first = true;
      for (;;) {
        PathCommand cmd{first ? letter : repeat, {}};
        cmd.args.reserve(static_cast<std::size_t>(arity));
        for (int k = 0; k < arity; ++k) {
          if (k == 0) skip_wsp(); else skip_comma_wsp();
          const bool flag = (letter == 'A' || letter == 'a') && (k == 3 || k == 4);
          if (at_end()) return error(std::string("command '") + letter + "' needs " + std::to_string(arity) +
                                     " numbers, found " + std::to_string(k));
          if (flag) {
            if (s_[i_] != '0' && s_[i_] != '1') return error(std::string("arc flag must be 0 or 1, found '") + printable(s_[i_]) + "'");
            cmd.args.push_back(s_[i_] == '1' ? 1.0 : 0.0);
            ++i_;
          } else {
            auto v = number();
            if (!v) return v.error();
            cmd.args.push_back(v.value());
          }
        }
        out.push_back(std::move(cmd));
        first = false;
        // Another argument group of the same command follows if a number starts after comma-wsp.
        const std::size_t save = i_;
        const bool comma = skip_comma_wsp();
        if (!at_end() && number_starts(s_[i_])) continue;
        if (comma && (at_end() || !std::isalpha(static_cast<unsigned char>(s_[i_])))) {
          return error("expected a number after ','");
        }
        i_ = save;
        skip_comma_wsp_between_groups();
        break;
      }
    }
    return out;
  }

 private:
  static char printable(char c) { return (c >= 0x20 && c < 0x7f) ? c : '?'; }
  bool at_end() const { return i_ >= s_.size(); }
  static bool number_starts(char c) { return is_digit(c) || c == '+' || c == '-' || c == '.'; }
  void skip_wsp() {
    while (!at_end() && is_wsp(s_[i_])) ++i_;
  }
  /// comma-wsp: (wsp+ ","? wsp*) | ("," wsp*). Returns whether a comma was consumed.
  bool skip_comma_wsp() {
    skip_wsp();
    if (!at_end() && s_[i_] == ',') {
      ++i_;
      skip_wsp();
      return true;
    }
    return false;
  }
  void skip_comma_wsp_between_groups() { skip_wsp(); }

  Error error(const std::string& what) const {
    return Error{Error::Kind::Syntax, "path data, column " + std::to_string(i_ + 1) + ": " + what, "", 0};
  }

  /// number ::= sign? (digits ("." digits?)? | "." digits) (("e"|"E") sign? digits)?
  Result<double> number() {
    const std::size_t start = i_;
    std::size_t j = i_;
    if (j < s_.size() && (s_[j] == '+' || s_[j] == '-')) ++j;
    std::size_t int_digits = 0, frac_digits = 0;
    while (j < s_.size() && is_digit(s_[j])) ++j, ++int_digits;
    if (j < s_.size() && s_[j] == '.') {
      ++j;
      while (j < s_.size() && is_digit(s_[j])) ++j, ++frac_digits;
    }
    if (int_digits + frac_digits == 0) {
      i_ = start;
      return error(at_end() ? "expected a number, found the end" : std::string("expected a number, found '") + printable(s_[i_]) + "'");
    }
    if (j < s_.size() && (s_[j] == 'e' || s_[j] == 'E')) {
      std::size_t k = j + 1;
      if (k < s_.size() && (s_[k] == '+' || s_[k] == '-')) ++k;
      if (k < s_.size() && is_digit(s_[k])) {
        while (k < s_.size() && is_digit(s_[k])) ++k;
        j = k;
      }
    }
    i_ = j;
    // std::from_chars does not take a leading '+'.
    std::size_t from = start;
    if (s_[from] == '+') ++from;
    double v = 0;
    const auto r = std::from_chars(s_.data() + from, s_.data() + j, v);
    if (r.ec == std::errc::result_out_of_range) {
      // Overflow is an error; underflow gives the nearest double (0 or a subnormal), as strtod does.
      const std::string copy(s_.substr(start, j - start));
      v = std::strtod(copy.c_str(), nullptr);
      if (std::isinf(v)) {
        i_ = start;
        return Error{Error::Kind::Value, "path data, column " + std::to_string(start + 1) + ": number \"" + copy +
                                             "\" is too large for a double (overflow)", "", 0};
      }
    } else if (r.ec != std::errc() || r.ptr != s_.data() + j) {
      i_ = start;
      return error("malformed number");
    }
    return v;
  }

  std::string_view s_;
  std::size_t i_ = 0;
};

void put_number(std::string& out, double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
}

}  // namespace

Result<std::vector<PathCommand>> parse_path_data(std::string_view d) { return PathParser(d).run(); }

std::string format_path_data(const std::vector<PathCommand>& commands) {
  std::string out;
  for (const PathCommand& c : commands) {
    if (!out.empty()) out += ' ';
    out += c.letter;
    for (const double v : c.args) {
      out += ' ';
      put_number(out, v);
    }
  }
  return out;
}

// ---- geometry ------------------------------------------------------------------------------

namespace {

/// Turns absolute/relative commands into path curves. Every point is transformed exactly once, and the
/// transformed end of a curve is reused as the start of the next one (bit-exact sharing).
class Builder {
 public:
  Builder(const Affine& t, BuildCounts& counts) : t_(t), counts_(counts) {}

  Result<std::vector<Subpath>> run(const std::vector<PathCommand>& commands) {
    for (const PathCommand& c : commands) {
      const char L = static_cast<char>(std::toupper(static_cast<unsigned char>(c.letter)));
      const bool rel = c.letter != L;
      const auto& a = c.args;
      auto at = [&](double x, double y) { return rel ? Point{cur_.x + x, cur_.y + y} : Point{x, y}; };
      if (L != 'M' && L != 'Z' && !open_) begin(start_);  // drawing right after Z continues from the start
      switch (L) {
        case 'M': {
          finish();
          const Point p = at(a[0], a[1]);
          if (!begin(p)) return bad();
          prev_ctrl_kind_ = 0;
          break;
        }
        case 'Z':
          finish();
          cur_ = start_;
          cur_doc_ = start_doc_;
          prev_ctrl_kind_ = 0;
          break;
        case 'L': case 'H': case 'V': {
          Point p = L == 'L' ? at(a[0], a[1]) : cur_;
          if (L == 'H') p.x = rel ? cur_.x + a[0] : a[0];
          if (L == 'V') p.y = rel ? cur_.y + a[0] : a[0];
          if (!line_to(p)) return bad();
          prev_ctrl_kind_ = 0;
          break;
        }
        case 'C': case 'S': {
          Point c1, c2, p;
          if (L == 'C') {
            c1 = at(a[0], a[1]);
            c2 = at(a[2], a[3]);
            p = at(a[4], a[5]);
          } else {
            c1 = prev_ctrl_kind_ == 'C' ? cur_ + (cur_ - prev_ctrl_) : cur_;
            c2 = at(a[0], a[1]);
            p = at(a[2], a[3]);
          }
          if (!cubic_to(t_.apply(c1), t_.apply(c2), p, CurveKind::Cubic)) return bad();
          prev_ctrl_ = c2;
          prev_ctrl_kind_ = 'C';
          break;
        }
        case 'Q': case 'T': {
          Point q1, p;
          if (L == 'Q') {
            q1 = at(a[0], a[1]);
            p = at(a[2], a[3]);
          } else {
            q1 = prev_ctrl_kind_ == 'Q' ? cur_ + (cur_ - prev_ctrl_) : cur_;
            p = at(a[0], a[1]);
          }
          // Degree elevation in document coordinates (exact up to one rounding per coordinate).
          const Point d0 = cur_doc_, d1 = t_.apply(q1), d2 = t_.apply(p);
          const Point c1 = d0 + (2.0 / 3.0) * (d1 - d0), c2 = d2 + (2.0 / 3.0) * (d1 - d2);
          if (!cubic_to(c1, c2, p, CurveKind::Quadratic)) return bad();
          prev_ctrl_ = q1;
          prev_ctrl_kind_ = 'Q';
          break;
        }
        case 'A': {
          if (!arc_to(a[0], a[1], a[2], a[3] != 0, a[4] != 0, at(a[5], a[6]))) return bad();
          prev_ctrl_kind_ = 0;
          break;
        }
        default:
          return Error{Error::Kind::Internal, std::string("unknown path command '") + c.letter + "'", "", 0};
      }
    }
    finish();
    return std::move(out_);
  }

 private:
  Error bad() const {
    return Error{Error::Kind::Value, "path coordinates are not finite after the transform (overflow)", "", 0};
  }

  bool begin(Point p) {
    start_ = cur_ = p;
    start_doc_ = cur_doc_ = t_.apply(p);
    open_ = true;
    curves_.clear();
    return is_finite(start_doc_);
  }

  /// Closes the current subpath (with a segment if needed) and stores it.
  void finish() {
    if (!open_) return;
    open_ = false;
    if (curves_.empty()) {
      ++counts_.empty_subpaths;
      return;
    }
    if (cur_doc_ != start_doc_) {
      PathCurve s;
      s.kind = CurveKind::Line;
      s.from = cur_doc_;
      s.to = start_doc_;
      curves_.push_back(s);
      ++counts_.closing_lines;
    }
    out_.push_back(Subpath{std::move(curves_)});
    curves_.clear();
  }

  bool line_to(Point p) {
    const Point d = t_.apply(p);
    if (!is_finite(d)) return false;
    if (d == cur_doc_) {
      ++counts_.zero_length;
    } else {
      PathCurve s;
      s.kind = CurveKind::Line;
      s.from = cur_doc_;
      s.to = d;
      curves_.push_back(s);
    }
    cur_ = p;
    cur_doc_ = d;
    return true;
  }

  bool cubic_to(Point c1_doc, Point c2_doc, Point p, CurveKind kind) {
    const Point d = t_.apply(p);
    if (!is_finite(d) || !is_finite(c1_doc) || !is_finite(c2_doc)) return false;
    if (d == cur_doc_ && c1_doc == d && c2_doc == d) {
      ++counts_.zero_length;
    } else {
      PathCurve s;
      s.kind = kind;
      s.from = cur_doc_;
      s.to = d;
      s.cubic = Cubic{{cur_doc_, c1_doc, c2_doc, d}};
      curves_.push_back(s);
    }
    cur_ = p;
    cur_doc_ = d;
    return true;
  }

  /// SVG implementation notes F.6.5 (end point to centre parametrisation) and F.6.6 (radii).
  bool arc_to(double rx, double ry, double phi_deg, bool large, bool sweep, Point p) {
    const Point p1 = cur_;
    if (p1 == p) {  // F.6.2: the arc is omitted
      ++counts_.zero_length;
      return true;
    }
    rx = std::abs(rx);
    ry = std::abs(ry);
    if (rx == 0 || ry == 0 || !std::isfinite(rx) || !std::isfinite(ry)) return line_to(p);
    const double phi = std::fmod(phi_deg, 360.0) * Affine::kPi / 180;
    const double cp = std::cos(phi), sp = std::sin(phi);
    const double hx = (p1.x - p.x) / 2, hy = (p1.y - p.y) / 2;
    const double x1 = cp * hx + sp * hy, y1 = -sp * hx + cp * hy;
    const double lambda = (x1 * x1) / (rx * rx) + (y1 * y1) / (ry * ry);
    if (!std::isfinite(lambda)) return line_to(p);  // radii too small for doubles: a line is the limit
    if (lambda > 1) {
      const double s = std::sqrt(lambda);
      rx *= s;
      ry *= s;
    }
    const double num = rx * rx * ry * ry - rx * rx * y1 * y1 - ry * ry * x1 * x1;
    const double den = rx * rx * y1 * y1 + ry * ry * x1 * x1;
    double k = den > 0 ? std::sqrt(std::max(0.0, num / den)) : 0;
    if (large == sweep) k = -k;
    const double cx1 = k * rx * y1 / ry, cy1 = -k * ry * x1 / rx;
    const Point c{cp * cx1 - sp * cy1 + (p1.x + p.x) / 2, sp * cx1 + cp * cy1 + (p1.y + p.y) / 2};
    const double ux = (x1 - cx1) / rx, uy = (y1 - cy1) / ry, vx = (-x1 - cx1) / rx, vy = (-y1 - cy1) / ry;
    const double theta1 = std::atan2(uy, ux);
    // F.6.5.6 adds or subtracts 2 pi after the fact by the sign of the computed angle; when the
    // two ends are within rounding of each other as seen from the centre (a radius far larger
    // than their distance), that sign is noise, and a large arc came out as a tiny one. The
    // flags decide instead: the angle between u and v, in [0, pi], is the small arc's sweep, the
    // large arc sweeps the rest of the turn, and the sweep flag gives the sign. Where the
    // computed sign agrees with the flags (always, unless the angle is within rounding of 0 or
    // pi) this is the same value, bit for bit.
    const double small = std::atan2(std::abs(ux * vy - uy * vx), ux * vx + uy * vy);
    const double magnitude = large ? 2 * Affine::kPi - small : small;
    const double dtheta = sweep ? magnitude : -magnitude;
    if (!std::isfinite(dtheta) || !std::isfinite(c.x) || !std::isfinite(c.y)) return line_to(p);

    const Point d = t_.apply(p);
    if (!is_finite(d)) return false;
    PathCurve s;
    s.from = cur_doc_;
    s.to = d;
    s.centre = t_.apply(c);
    // Unit circle -> user-space ellipse (rotate(phi) scale(rx, ry)) -> document (linear part of t_).
    Affine m{t_.a, t_.b, t_.c, t_.d, 0, 0};
    s.ellipse = m * Affine{cp, sp, -sp, cp, 0, 0} * Affine::scale(rx, ry);
    s.theta0 = theta1;
    s.dtheta = dtheta;
    s.kind = s.ellipse.is_similarity() ? CurveKind::CircularArc : CurveKind::EllipticalArc;
    s.radius = s.kind == CurveKind::CircularArc ? s.ellipse.similarity_scale() : 0;
    if (!is_finite(s.centre) || !std::isfinite(s.ellipse.max_stretch())) return false;
    if (s.from == s.to) {
      ++counts_.zero_length;  // distinct in user space but equal after rounding
    } else {
      curves_.push_back(s);
    }
    cur_ = p;
    cur_doc_ = d;
    return true;
  }

  Affine t_;
  BuildCounts& counts_;
  std::vector<Subpath> out_;
  std::vector<PathCurve> curves_;
  bool open_ = false;
  Point start_, cur_;          // user space
  Point start_doc_, cur_doc_;  // document space (transformed once)
  Point prev_ctrl_;            // user space: the control point S / T reflect
  char prev_ctrl_kind_ = 0;    // 'C' after C/S, 'Q' after Q/T, else 0
};

}  // namespace

Result<std::vector<Subpath>> build_subpaths(const std::vector<PathCommand>& commands, const Affine& transform,
                                            BuildCounts* counts) {
  BuildCounts local;
  return Builder(transform, counts ? *counts : local).run(commands);
}

}  // namespace arcsweep::approx
