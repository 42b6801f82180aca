// arcsweep render IN.svg [--method M] [--size W[xH]] [--msaa N] [--fill-rule R] [--backend B]
//                 [--tolerance T] [--repeat K] [--timing auto|query|wall] [--no-batch] [--piece-colours]
//                 -o OUT.png [--json]
//
// One SVG drawn by one of the five methods (render.hpp) into an off-screen framebuffer, written
// as a PNG; prints the method, the GL renderer, the primitives, and the preparation, upload and
// per-frame draw times.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <memory>
#include <string>

#include "commands.hpp"
#include "progress.hpp"
#include "render_common.hpp"

namespace arcsweep::cli {

namespace {

struct RenderCliOptions {
  std::string input, output;
  std::string method = "trapezoids";
  std::string size = "512";
  int msaa = -1;  // -1: 4, or the most the GL has
  std::string rule;
  std::string backend = "osmesa";
  double tolerance = 0;
  int repeat = 5;
  std::string timing = "auto";
  bool no_batch = false, piece_colours = false, json = false;
};

int run_render(const RenderCliOptions& opt) {
  long w = 0, h = 0;
  if (!parse_size(opt.size, w, h)) {
    std::cerr << "arcsweep render: --size " << opt.size << ": expected W or WxH (pixels)\n";
    return kExitUsage;
  }
  const auto method = render::parse_method(opt.method);  // validated by CLI11
  Progress progress("render");
  auto scene = read_svg_reporting(opt.input, progress);
  if (!scene) return report(scene.error());
  for (const std::string& warning : scene->warnings) warn(warning);
  if (w < 1 || (opt.size.find('x') != std::string::npos && h < 1))
    return report(Error{Error::Kind::Value, "--size " + opt.size + ": a picture needs at least one pixel a side", "", 0});
  auto view = render::fit_view(scene.value(), int(std::min(w, 1L << 30)), int(std::min(h, 1L << 30)));
  if (!view) return report(Error{view.error().kind, view.error().message, opt.input, 0});
  auto context = open_context(opt.backend);
  if (!context) return report(context.error());
  const render::ContextInfo& info = context.value()->info();
  const int samples = opt.msaa > 0 ? opt.msaa : std::min(4, info.max_samples);

  render::PrepareOptions po;
  po.method = *method;
  if (!opt.rule.empty()) po.rule = parse_fill_rule(opt.rule);  // validated by CLI11
  po.tolerance = opt.tolerance;
  po.batch = !opt.no_batch;
  po.piece_colours = opt.piece_colours;
  po.progress = progress.fn();  // approx, paths, then draw (render_scene)
  auto run = render_scene(*context.value(), scene.value(), view.value(), po, samples, opt.repeat,
                         opt.timing == "query" ? render::Timing::Query : opt.timing == "wall" ? render::Timing::Wall : render::Timing::Auto);
  if (!run) return report(Error{run.error().kind, run.error().message, opt.input, 0});
  {
    ProgressMeter meter(progress.fn(), "write", 1);
    if (auto e = render::write_png(opt.output, run->image)) return report(*e);
    meter.finish();
  }
  progress.done();

  const render::PrepareStats& s = run->prepared.stats;
  const char* timing = run->timer_query ? "timer-query" : "wall";
  const std::string rule = opt.rule.empty() ? "per-path" : opt.rule;
  if (opt.json) {
    std::cout << "{\"file\": " << json_string(opt.input) << ", \"method\": " << json_string(opt.method)
              << ", \"fill_rule\": " << json_string(rule) << ", \"width\": " << view->width << ", \"height\": " << view->height
              << ", \"msaa\": " << samples << ", \"backend\": " << json_string(opt.backend)
              << ", \"renderer\": " << json_string(info.renderer) << ", \"version\": " << json_string(info.version)
              << ", \"timing\": \"" << timing << "\", \"paths\": " << s.paths << ", \"curves\": " << s.curves
              << ", \"tolerance\": " << json_number(s.tolerance) << ", \"triangles\": " << s.triangles
              << ", \"quads\": " << s.quads << ", \"stencil_batches\": " << s.batches << ", \"coverage\": " << json_number(s.coverage)
              << ", \"curved_coverage\": " << json_number(s.curved_coverage)
              << ", \"approx_ms\": " << json_number(s.approx_ms) << ", \"decompose_ms\": " << json_number(s.decompose_ms)
              << ", \"tessellate_ms\": " << json_number(s.tessellate_ms) << ", \"vertices_ms\": " << json_number(s.vertices_ms)
              << ", \"prepare_ms\": " << json_number(run->prepare_ms) << ", \"upload_ms\": " << json_number(run->upload_ms)
              << ", \"draw_ms\": " << json_number(run->median_ms) << ", \"frames_ms\": [";
    for (std::size_t i = 0; i < run->frame_ms.size(); ++i) std::cout << (i ? ", " : "") << json_number(run->frame_ms[i]);
    std::cout << "], \"output\": " << json_string(opt.output) << "}\n";
  } else {
    std::cout << "file            " << opt.input << "  (" << s.paths << " paths, fill rule " << rule << ")\n"
              << "method          " << opt.method << "  (" << s.curves << " " << (render::uses_arcs(*method) ? "arcs and segments" : "segments")
              << " at tolerance " << json_number(s.tolerance) << " document units)\n"
              << "primitives      " << s.triangles << " triangles, " << s.quads << " quads";
    if (s.batches) std::cout << ", " << s.batches << " stencil passes";
    std::cout << " (" << s.gl_triangles << " GL triangles); coverage " << json_number(std::round(s.coverage * 100) / 100) << " (curved " << json_number(std::round(s.curved_coverage * 100) / 100) << ")";
    std::cout << "\nGL              " << context.value()->describe() << '\n'
              << "picture         " << opt.output << "  " << view->width << "x" << view->height << ", " << samples << "x MSAA\n"
              << "prepare         " << run->prepare_ms << " ms (approx " << s.approx_ms << ", decompose " << s.decompose_ms
              << ", tessellate " << s.tessellate_ms << ", vertices " << s.vertices_ms << ")\n"
              << "upload          " << run->upload_ms << " ms\n"
              << "draw            " << run->median_ms << " ms per frame (median of " << run->frame_ms.size() << ", "
              << (run->timer_query ? "GL timer query" : "wall clock to glFinish") << ")\n";
  }
  return kExitOk;
}

}  // namespace

Command add_render(CLI::App& app) {
  auto* sub = app.add_subcommand("render", "Draw an SVG's filled paths by one of five GL methods into a PNG");
  auto opt = std::make_shared<RenderCliOptions>();
  sub->add_option("IN", opt->input, "input .svg file")->required();
  sub->add_option("-o,--output", opt->output, "the PNG to write")->required();
  std::vector<std::string> methods;
  for (render::Method m : render::kAllMethods) methods.push_back(render::method_name(m));
  sub->add_option("--method", opt->method, "stencil-arcs, stencil-lines, trapezoids (the default), triangles or triangles-glu")
      ->check(CLI::IsMember(methods));
  sub->add_option("--size", opt->size,
                  "W (height from the SVG's aspect, as rsvg-convert -w W) or WxH (the viewBox fitted in, xMidYMid meet); default 512");
  sub->add_option("--msaa", opt->msaa, "samples per pixel, 1 to GL_MAX_SAMPLES (default 4, or the most the GL has)")
      ->check(CLI::Range(1, 1 << 20));
  sub->add_option("--fill-rule", opt->rule, "evenodd or nonzero for every path (default: each path's own)")
      ->check(CLI::IsMember({"evenodd", "nonzero"}));
  sub->add_option("--backend", opt->backend, "osmesa (headless, the default) or egl (a GPU's driver)")
      ->check(CLI::IsMember({"osmesa", "egl"}));
  sub->add_option("--tolerance", opt->tolerance, "approximation tolerance in document units (default: a tenth of a pixel)")
      ->check(positive_finite());
  sub->add_option("--repeat", opt->repeat, "timed frames after one warm-up frame (default 5); the median is reported")
      ->check(CLI::Range(1, 100000));
  sub->add_option("--timing", opt->timing, "query (GL_TIME_ELAPSED), wall (wall clock between glFinish calls) or auto (the default: wall on a software rasterizer such as llvmpipe, whose queries miss most of the work; query elsewhere)")
      ->check(CLI::IsMember({"auto", "query", "wall"}));
  sub->add_flag("--no-batch", opt->no_batch, "stencil methods: one stencil pass per path instead of batches of disjoint paths");
  sub->add_flag("--piece-colours", opt->piece_colours,
                "each trapezoid or triangle (each path, for the stencil methods) in a colour of its own");
  sub->add_flag("--json", opt->json, "print one JSON object instead of a table");
  add_output_flags(sub);
  return {sub, [opt] { return run_render(*opt); }};
}

}  // namespace arcsweep::cli
