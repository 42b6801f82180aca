#pragma once
// SVG pictures of an arrangement, for people to look at: faces shaded by winding number, edges
// (arcs drawn as arcs), vertices as dots. Coordinates are printed as doubles (output conversion).
#include <ostream>

#include <arcsweep/arrangement/arrangement.hpp>

namespace arcsweep {

struct SvgOptions {
  double width_px = 800;     ///< picture width; the height follows the arrangement's aspect ratio
  bool vertices = true;      ///< draw the vertices
  bool faces = true;         ///< shade bounded faces by winding number (when closed)
};

void write_svg(std::ostream& out, const Arrangement& a, const SvgOptions& options = {});

/// The SVG path data of one half-edge cycle ("M ... L/A ... Z"), in arrangement coordinates.
std::string cycle_path(const Arrangement& a, HalfedgeId start);

}  // namespace arcsweep
