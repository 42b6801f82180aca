// The view transform, as rsvg-convert -w W chooses it (docs/render.md, "Use").
#include <algorithm>
#include <cmath>
#include <string>

#include <arcsweep/render/render.hpp>

namespace arcsweep::render {

Result<View> fit_view(const approx::Scene& scene, int width, int height) {
  if (width < 1 || height < 0)
    return Error{Error::Kind::Value, "picture size " + std::to_string(width) + "x" + std::to_string(height) + " is not positive", "", 0};
  double vx = 0, vy = 0, vw = scene.width, vh = scene.height;
  if (scene.has_viewbox) {
    vx = scene.viewbox[0], vy = scene.viewbox[1], vw = scene.viewbox[2], vh = scene.viewbox[3];
  }
  // The intrinsic size: width and height, else the viewBox's.
  const double iw = scene.width > 0 ? scene.width : vw;
  const double ih = scene.height > 0 ? scene.height : vh;
  if (!(iw > 0 && ih > 0 && vw > 0 && vh > 0))
    return Error{Error::Kind::Value, "the SVG has no size (neither width and height nor a viewBox with a positive size)", "", 0};
  View v;
  v.width = width;
  double port_w = width, port_h = height;
  if (height == 0) {
    port_h = width * ih / iw;
    // ceil, but a height that is an integer up to rounding stays that integer
    v.height = std::max(1, int(std::ceil(port_h * (1 - 1e-12))));
  } else {
    v.height = height;
  }
  if (!(port_h < 1e9)) return Error{Error::Kind::Value, "the picture would be too tall", "", 0};
  if (scene.has_viewbox) {
    v.scale = std::min(port_w / vw, port_h / vh);  // xMidYMid meet
    v.tx = (port_w - vw * v.scale) / 2 - vx * v.scale;
    v.ty = (port_h - vh * v.scale) / 2 - vy * v.scale;
  } else {
    v.scale = port_w / iw;
    v.tx = (port_w - iw * v.scale) / 2;
    v.ty = (port_h - ih * v.scale) / 2;
    if (height == 0) v.tx = v.ty = 0;
  }
  return v;
}

}  // namespace arcsweep::render
