#pragma once
// What `arcsweep render` and `arcsweep demo` share: one scene drawn by one method, timed.
#include <memory>
#include <string>
#include <vector>

#include <arcsweep/approx/svg.hpp>
#include <arcsweep/render/context.hpp>
#include <arcsweep/render/render.hpp>

namespace arcsweep::cli {

struct RenderRun {
  render::Prepared prepared;
  double prepare_ms = 0, upload_ms = 0;
  std::vector<double> frame_ms;  ///< every timed frame, in order (after one untimed warm-up frame)
  double median_ms = 0;
  bool timer_query = false;
  render::Image image;
  int samples = 1;
};

/// Prepares, uploads, draws one warm-up frame and `repeat` timed ones, and reads the picture.
/// options.progress gets prepare()'s stages, then "draw" (by frame).
Result<RenderRun> render_scene(const render::Context& context, const approx::Scene& scene, const render::View& view,
                               const render::PrepareOptions& options, int samples, int repeat, render::Timing timing);

/// "W" or "WxH" with W, H decimal integers; false when malformed (values are checked later).
bool parse_size(const std::string& s, long& width, long& height);

/// The context for --backend, with a clear error when it cannot be had.
Result<std::unique_ptr<render::Context>> open_context(const std::string& backend);

}  // namespace arcsweep::cli
