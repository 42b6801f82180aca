#pragma once
// The trusted reference: librsvg's rsvg-convert (Debian librsvg2-bin), run as a separate program
// on the SVG itself, with a user stylesheet that removes every stroke (the render layer draws
// fills only) and a white background, at the width the view was fitted to.
#include <string>

#include <arcsweep/kernel/error.hpp>
#include <arcsweep/render/image.hpp>

namespace arcsweep::render {

/// Whether rsvg-convert can be run (on PATH).
bool have_reference_rasterizer();
/// rsvg-convert -w width -b white -s <no strokes> svg. Errors (Unsupported): no rsvg-convert; (Io)
/// it failed, with its exit status.
Result<Image> reference_picture(const std::string& svg_path, int width);

}  // namespace arcsweep::render
