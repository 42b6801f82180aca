#pragma once
// SVG input: a scene of filled paths in document (user) coordinates after all transforms.
//
// Read: <path d>, <rect> (rx, ry), <circle>, <ellipse>, <line>, <polygon>, <polyline>, nested <g>
// and <svg>-less groups with `transform` (matrix, translate, scale, rotate(a [cx cy]), skewX, skewY),
// `<use>` (href or xlink:href to an element with an id; x, y), presentation attributes and the
// `style` attribute for fill, fill-rule, fill-opacity, opacity; the root's viewBox, width, height.
// Everything else (strokes, gradients, text, CSS <style>, clipping, ...) is ignored with one warning
// per kind. Group opacity is multiplied into the children (no group compositing).
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include <arcsweep/approx/path.hpp>
#include <arcsweep/kernel/error.hpp>
#include <arcsweep/kernel/fill_rule.hpp>

namespace arcsweep::approx {

/// The library's one fill rule (kernel/fill_rule.hpp); an SVG path's is EvenOdd or NonZero.
using arcsweep::FillRule;

struct Rgb {
  std::uint8_t r = 0, g = 0, b = 0;
  friend bool operator==(Rgb x, Rgb y) { return x.r == y.r && x.g == y.g && x.b == y.b; }
};

/// One filled path: its subpaths (closed), colour, opacity (fill-opacity times the opacities of
/// the element and its ancestors) and fill rule, in document order.
struct FilledPath {
  std::vector<Subpath> subpaths;
  Rgb fill;
  double opacity = 1;
  FillRule rule = FillRule::NonZero;
  std::string element;  ///< "path", "rect", ...
  std::string id;       ///< the element's id attribute, if any
  long line = 0;        ///< 1-based line of the element in the file
};

struct Scene {
  std::vector<FilledPath> paths;
  double width = 0, height = 0;        ///< the root's width/height in user units (0 if absent)
  bool has_viewbox = false;
  double viewbox[4] = {0, 0, 0, 0};    ///< min-x, min-y, width, height
  std::vector<std::string> warnings;   ///< "FILE:LINE: what", one per kind of ignored thing
  long unfilled = 0;                   ///< shapes with fill="none" (or zero opacity), not in paths
  BuildCounts build;                   ///< zero-length curves, closing lines, empty subpaths
};

/// Parses SVG text. Errors: malformed XML, malformed path data / numbers / transforms, negative
/// sizes, non-finite coordinates, as Error{kind, what, name, line}.
Result<Scene> read_svg(std::string_view text, const std::string& name);
/// Reads a file; errors name `path`.
Result<Scene> read_svg_file(const std::string& path);

/// "#rrggbb".
std::string to_hex(Rgb c);
/// to_string(r) (kept for the SVG reader's callers).
inline const char* fill_rule_name(FillRule r) { return to_string(r); }

}  // namespace arcsweep::approx
