// What `arcsweep render`, `demo` and `bench` share (render_common.hpp).
#include "render_common.hpp"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstdint>
#include <string>

namespace arcsweep::cli {

bool parse_size(const std::string& s, long& width, long& height) {
  const auto digits = [](const std::string& t) {
    return !t.empty() && t.size() <= 9 && std::all_of(t.begin(), t.end(), [](unsigned char c) { return std::isdigit(c); });
  };
  const std::size_t x = s.find('x');
  const std::string w = s.substr(0, x), h = x == std::string::npos ? "" : s.substr(x + 1);
  if (!digits(w) || (x != std::string::npos && !digits(h))) return false;
  width = std::stol(w);
  height = h.empty() ? 0 : std::stol(h);
  return true;
}

Result<std::unique_ptr<render::Context>> open_context(const std::string& backend) {
  const auto b = render::parse_backend(backend);
  if (!b) return Error{Error::Kind::Value, "unknown backend " + backend + " (osmesa or egl)", "", 0};
  auto c = render::Context::create(*b);
  if (!c) {
    Error e = c.error();
    e.message = std::string("no GL context (") + backend + "): " + e.message;
    return e;
  }
  return c;
}

Result<RenderRun> render_scene(const render::Context& context, const approx::Scene& scene, const render::View& view,
                               const render::PrepareOptions& options, int samples, int repeat, render::Timing timing) {
  RenderRun run;
  run.samples = samples;
  auto renderer = render::Renderer::create(context, view.width, view.height, samples);
  if (!renderer) return renderer.error();
  const auto t0 = std::chrono::steady_clock::now();
  auto prepared = render::prepare(scene, view, options);
  run.prepare_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  if (!prepared) return prepared.error();
  run.prepared = std::move(prepared.value());
  auto up = renderer.value()->upload(run.prepared);
  if (!up) return up.error();
  run.upload_ms = up.value();
  ProgressMeter meter(options.progress, "draw", static_cast<std::uint64_t>(repeat) + 1);
  for (int i = 0; i <= repeat; ++i) {
    auto f = renderer.value()->draw(timing);
    if (!f) return f.error();
    run.timer_query = f->timer_query;
    if (i > 0) run.frame_ms.push_back(f->ms);  // frame 0 warms up (shader compilation, first use)
    meter.update(static_cast<std::uint64_t>(i) + 1);
  }
  meter.finish();
  std::vector<double> sorted = run.frame_ms;
  std::sort(sorted.begin(), sorted.end());
  run.median_ms = sorted.empty() ? 0 : sorted[sorted.size() / 2];
  auto image = renderer.value()->read();
  if (!image) return image.error();
  run.image = std::move(image.value());
  return run;
}

}  // namespace arcsweep::cli
