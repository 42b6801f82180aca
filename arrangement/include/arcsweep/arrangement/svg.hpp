#pragma once
// SVG pictures of an arrangement, for people to look at: faces shaded by winding number, edges
// (arcs drawn as arcs), vertices as dots. Coordinates are printed as doubles (output conversion).
#include <ostream>

#include <vector>

#include <arcsweep/arrangement/arrangement.hpp>
#include <arcsweep/arrangement/decompose.hpp>

namespace arcsweep {

struct SvgOptions {
  double width_px = 800;     ///< picture width; the height follows the arrangement's aspect ratio
  bool vertices = true;      ///< draw the vertices
  bool faces = true;         ///< shade bounded faces by winding number (when closed)
};

void write_svg(std::ostream& out, const Arrangement& a, const SvgOptions& options = {});

/// One decomposed path of a picture: its arrangement and the pieces of its filled region.
struct DecompositionView {
  const Arrangement* arrangement = nullptr;
  const Decomposition* decomposition = nullptr;
};
struct DecompositionSvgOptions {
  double width_px = 800;
  bool flip_y = true;   ///< y up (the .curves convention); false keeps SVG document coordinates
};
/// Draws the pieces of every view, in order, each piece in its own colour, over the outline of the
/// filled region (its boundary edges), so a person can check them by eye.
void write_decomposition_svg(std::ostream& out, const std::vector<DecompositionView>& views,
                             const DecompositionSvgOptions& options = {});
/// The SVG path data of one piece: bottom left to right, right wall, top right to left, left wall.
std::string trapezoid_path(const Arrangement& a, const Trapezoid& t);

/// The SVG path data of one half-edge cycle ("M ... L/A ... Z"), in arrangement coordinates.
std::string cycle_path(const Arrangement& a, HalfedgeId start);

}  // namespace arcsweep
