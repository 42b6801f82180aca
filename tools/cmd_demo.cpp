// arcsweep demo [--out DIR] [--input IN.svg] [--size W] [--msaa N] [--backend B] [--tolerance T] [--diff]
//
// The main job: the bundled tiger drawn by all five methods into DIR/tiger-<method>.png, the
// reference picture from rsvg-convert beside them, and a table of method, primitives, ms per frame
// and the share of pixels that differ from the reference (more than 25 % of full scale in some
// channel). Exit 1 when a method differs on more than 0.5 % of the pixels.
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include <arcsweep/render/reference.hpp>

#include "commands.hpp"
#include "progress.hpp"
#include "render_common.hpp"

#ifndef ARCSWEEP_DATA_DIR
#error "ARCSWEEP_DATA_DIR must be defined by the build (tools/CMakeLists.txt)"
#endif

namespace arcsweep::cli {
namespace {

constexpr double kLimit = 0.005;  // the share of differing pixels a method may have

struct DemoOptions {
  std::string out = "out";
  std::string input = std::string(ARCSWEEP_DATA_DIR) + "/tiger.svg";
  int size = 512;
  int msaa = -1;
  std::string backend = "osmesa";
  bool diff = false;
  double tolerance = 0;
};

int run_demo(const DemoOptions& opt) {
  Progress progress("demo");
  auto scene = read_svg_reporting(opt.input, progress);
  if (!scene) return report(scene.error());
  std::error_code ec;
  std::filesystem::create_directories(opt.out, ec);
  if (ec) return report(Error{Error::Kind::Io, "cannot make the folder: " + ec.message(), opt.out, 0});
  auto view = render::fit_view(scene.value(), opt.size);
  if (!view) return report(Error{view.error().kind, view.error().message, opt.input, 0});
  auto context = open_context(opt.backend);
  if (!context) return report(context.error());
  const int samples = opt.msaa > 0 ? opt.msaa : std::min(4, context.value()->info().max_samples);
  const std::string stem = std::filesystem::path(opt.input).stem().string();

  std::optional<render::Image> reference;
  std::string reference_note;
  ProgressMeter reference_meter(progress.fn(), "reference", 1);
  auto ref = render::reference_picture(opt.input, view->width);
  reference_meter.finish();
  if (ref) {
    reference = std::move(ref.value());
    const std::string path = opt.out + "/" + stem + "-reference.png";
    if (auto e = render::write_png(path, *reference)) return report(*e);
    reference_note = "rsvg-convert, strokes removed: " + path;
  } else {
    reference_note = "none (" + ref.error().to_string() + "); the differ column is empty";
  }

  clear_progress();  // (the table is printed row by row as the methods are done)
  std::cout << "arcsweep demo: " << opt.input << " (" << scene->paths.size() << " filled paths) at " << view->width << "x"
            << view->height << ", " << samples << "x MSAA, each path's own fill rule\n"
            << "GL:        " << context.value()->describe() << '\n'
            << "reference: " << reference_note << "\n\n";
  std::printf("%-15s %-30s %10s %9s  %s\n", "method", "primitives", "ms/frame", "differ", "picture");
  bool all_close = true;
  bool timer_query = false;
  ProgressMeter meter(progress.fn(), "methods", render::kAllMethods.size());
  std::uint64_t done = 0;
  for (render::Method m : render::kAllMethods) {
    progress.set_detail(render::method_name(m));
    render::PrepareOptions po;
    po.method = m;
    po.tolerance = opt.tolerance;
    auto run = render_scene(*context.value(), scene.value(), view.value(), po, samples, 5, render::Timing::Auto);
    if (!run) return report(Error{run.error().kind, std::string(render::method_name(m)) + ": " + run.error().message, opt.input, 0});
    timer_query = run->timer_query;
    const std::string path = opt.out + "/" + stem + "-" + render::method_name(m) + ".png";
    if (auto e = render::write_png(path, run->image)) return report(*e);
    const render::PrepareStats& s = run->prepared.stats;
    std::string primitives = std::to_string(s.triangles) + " triangles";
    if (s.quads) primitives += ", " + std::to_string(s.quads) + " quads";
    std::string differ = "-";
    if (reference) {
      auto d = render::compare(run->image, *reference);
      if (!d) return report(d.error());
      differ = fixed(100 * d->share(), 3) + " %";
      if (opt.diff) {
        const std::string diff_path = opt.out + "/" + stem + "-" + render::method_name(m) + "-diff.png";
        if (auto e = render::write_png(diff_path, render::difference_picture(run->image, *reference))) return report(*e);
      }
      if (d->share() > kLimit) {
        differ += " FAIL";
        all_close = false;
      }
    }
    clear_progress();
    std::printf("%-15s %-30s %10s %9s  %s\n", render::method_name(m), primitives.c_str(), fixed(run->median_ms, 2).c_str(),
                differ.c_str(), path.c_str());
    std::fflush(stdout);  // (the row before the bar is drawn again)
    meter.update(++done);
  }
  meter.finish();
  progress.done();
  std::cout << "\nms/frame: median of 5 frames after a warm-up, "
            << (timer_query ? "GL timer queries (GL_TIME_ELAPSED)" : "wall clock to glFinish")
            << "; differ: pixels with a channel more than 25 % off the reference (limit 0.5 %)\n";
  if (!all_close) {
    std::cerr << "arcsweep: demo: some method differs from the reference on more than 0.5 % of the pixels\n";
    return kExitFailure;
  }
  return kExitOk;
}

}  // namespace

Command add_demo(CLI::App& app) {
  auto* sub = app.add_subcommand("demo", "Draw the bundled tiger by all five methods and compare each with rsvg-convert");
  auto opt = std::make_shared<DemoOptions>();
  sub->add_option("--out", opt->out, "folder for the pictures (default out)");
  sub->add_option("--input", opt->input, "another SVG instead of the bundled tiger");
  sub->add_option("--size", opt->size, "picture width in pixels (default 512; the height follows the SVG)")->check(CLI::Range(1, 16384));
  sub->add_option("--msaa", opt->msaa, "samples per pixel (default 4, or the most the GL has)")->check(CLI::Range(1, 1 << 20));
  sub->add_option("--backend", opt->backend, "osmesa (the default) or egl")->check(CLI::IsMember({"osmesa", "egl"}));
  sub->add_option("--tolerance", opt->tolerance, "approximation tolerance in document units (default: a tenth of a pixel)")
      ->check(positive_finite());
  sub->add_flag("--diff", opt->diff, "also write DIR/<name>-<method>-diff.png: the differing pixels in red over the reference");
  add_output_flags(sub);
  return {sub, [opt] { return run_demo(*opt); }};
}

}  // namespace arcsweep::cli
