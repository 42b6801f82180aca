#pragma once
// SVG path data: the grammar (parse_path_data / format_path_data) and the geometry it describes in
// document coordinates (build_subpaths).
//
//   parse_path_data("M0 0l1.5.5e-3-2z")  ->  M 0 0 | l 1.5 0.005 | l ... (one command per group)
//   build_subpaths(commands, transform)  ->  subpaths of curves (lines, cubics, arcs) whose shared
//                                            end points are bit-identical doubles
#include <string>
#include <string_view>
#include <vector>

#include <arcsweep/approx/geometry.hpp>
#include <arcsweep/kernel/error.hpp>

namespace arcsweep::approx {

/// One path command as written, with exactly one argument group: an implicit repetition
/// ("L 1 2 3 4") becomes two commands, and the pairs after a moveto become L (or l) commands,
/// exactly as the SVG grammar defines them. `letter` keeps its case (relative or absolute).
/// Arc flags are stored as 0.0 or 1.0.
struct PathCommand {
  char letter = 'M';
  std::vector<double> args;
  friend bool operator==(const PathCommand& a, const PathCommand& b) { return a.letter == b.letter && a.args == b.args; }
};

/// Number of arguments of a command letter (either case), or -1 for a letter that is no command.
int path_command_arity(char letter);

/// Parses SVG path data (SVG 1.1 grammar; numbers like "1.5.5e-3-2", flags like "a1 1 0 00 1 1").
/// A syntax error is returned as Error{Syntax, "path data, column N: what"} (column counted from 1,
/// in bytes); the caller adds file and line. Numbers that overflow a double are errors (Value).
/// Never crashes and never reads past `d` (fuzzed: fuzz/fuzz_svg_path.cpp).
Result<std::vector<PathCommand>> parse_path_data(std::string_view d);

/// Writes commands back as path data (every number in shortest round-trip form), so that
/// parse_path_data(format_path_data(c)) == c, bit for bit.
std::string format_path_data(const std::vector<PathCommand>& commands);

/// What kind of input curve a PathCurve was (for counting; quadratics are raised to cubics).
enum class CurveKind { Line, Quadratic, Cubic, CircularArc, EllipticalArc, Circle };
const char* curve_kind_name(CurveKind k);

/// One curve of a subpath, in document coordinates, as the SVG wrote it (before approximation;
/// approximate_curve turns it into kernel records).
///  * Line: from -> to.
///  * Quadratic, Cubic: `cubic` (p[0] == from, p[3] == to, bit for bit).
///  * CircularArc, EllipticalArc: centre + M (cos θ, sin θ) for θ from theta0 to theta0 + dtheta,
///    where M = `ellipse` (linear part only); it starts at `from` and ends at `to` exactly (those two
///    are the SVG end points, transformed once). CircularArc means M is a similarity (radius
///    `radius`), so the curve is exactly a circular arc.
///  * Circle: a whole circle `centre`, `radius` (from <circle> or a round <ellipse>).
struct PathCurve {
  CurveKind kind = CurveKind::Line;
  Point from, to;
  Cubic cubic{};
  Point centre;
  Affine ellipse;
  double theta0 = 0, dtheta = 0;
  double radius = 0;

  /// The point at parameter θ of an arc (not exact at the ends: use from / to there).
  Point arc_point(double theta) const;
};

/// A closed chain of curves: curves[i].to == curves[i+1].from and back.to == front.from, bit for
/// bit (an open subpath is closed by a segment, as filling does implicitly), or a single Circle.
struct Subpath {
  std::vector<PathCurve> curves;
};

/// What build_subpaths left out (docs/design.md, "Nothing dropped silently").
struct BuildCounts {
  long zero_length = 0;     ///< curves whose points all coincide (skipped)
  long closing_lines = 0;   ///< segments added to close open subpaths
  long empty_subpaths = 0;  ///< subpaths without any curve (a lone moveto)
};

/// The geometry of path data under `transform`. Circular SVG arcs (rx = ry) under a similarity stay
/// circular arcs; other arcs are elliptical. Out-of-range arc radii are scaled up as SVG says
/// (F.6.6), a zero radius makes the arc a line. Returns an Error (Value) for non-finite
/// coordinates after the transform.
Result<std::vector<Subpath>> build_subpaths(const std::vector<PathCommand>& commands, const Affine& transform,
                                            BuildCounts* counts = nullptr);

}  // namespace arcsweep::approx
