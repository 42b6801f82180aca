// arcsweep bench IN.svg... [--methods all|M,M] [--sizes 256,512,1024,2048,4096] [--msaa N]
//                [--repeat K] [--batching on|off|both] [--squares N] [--backend B] [--tolerance T]
//                [--json OUT.json] [--plot OUT.png]
//
// The seed study's benchmark (its Figure 5.1): milliseconds per frame against framebuffer size
// (square, W x W, the SVG fitted in) for each method, beside the fill-rate floor: one full-screen
// quad at the same size and sample count, timed the same way. The CPU work (approximation,
// arrangement and decomposition, tessellation) is timed separately.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

#include "commands.hpp"
#include "progress.hpp"
#include "render_common.hpp"

#ifndef ARCSWEEP_SOURCE_DIR
#error "ARCSWEEP_SOURCE_DIR must be defined by the build (tools/CMakeLists.txt)"
#endif

namespace arcsweep::cli {
namespace {

struct BenchOptions {
  std::vector<std::string> inputs;
  std::string methods = "all";
  std::string sizes = "256,512,1024,2048,4096";
  int msaa = -1;
  int repeat = 5;
  std::string batching = "on";
  int squares = 0;
  std::string backend = "osmesa";
  double tolerance = 0;
  std::string json, plot;
};

struct Input {
  std::string name;
  approx::Scene scene;
};

struct Row {
  std::string file, method;
  bool batch = true;
  int size = 0;
  double ms = 0, floor_ms = 0;
  std::size_t triangles = 0, quads = 0, batches = 0;
  render::PrepareStats stats;
  double prepare_ms = 0;
};

// The study's section 3.4 case: n small squares in a grid, none touching.
std::string squares_svg(int n) {
  int side = 1;
  while (side * side < n) ++side;
  std::ostringstream s;
  s << "<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 " << 10 * side << " " << 10 * side << "\">\n";
  for (int k = 0; k < n; ++k) {
    char fill[8];
    std::snprintf(fill, sizeof fill, "%02x%02x%02x", (k * 37) % 256, (k * 91) % 256, 160);
    s << "<rect x=\"" << 10 * (k % side) + 2 << "\" y=\"" << 10 * (k / side) + 2 << "\" width=\"6\" height=\"6\" fill=\"#" << fill
      << "\"/>\n";
  }
  s << "</svg>\n";
  return s.str();
}

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::string item;
  std::istringstream in(s);
  while (std::getline(in, item, ','))
    if (!item.empty()) out.push_back(item);
  return out;
}

// One full-screen quad: the fill-rate floor.
render::Prepared floor_scene(const render::View& view) {
  render::Prepared p;
  p.view = view;
  const float w = float(view.width), h = float(view.height);
  const float xy[6][2] = {{0, 0}, {w, 0}, {w, h}, {0, 0}, {w, h}, {0, h}};
  for (const auto& c : xy) {
    render::Vertex v;
    v.x = c[0], v.y = c[1];
    v.rgba[0] = 40, v.rgba[1] = 90, v.rgba[2] = 160, v.rgba[3] = 255;
    p.vertices.push_back(v);
  }
  render::DrawItem item;
  item.count = 6;
  p.items.push_back(item);
  return p;
}

Result<double> time_frames(render::Renderer& r, const render::Prepared& p, int repeat, bool& timer_query) {
  auto up = r.upload(p);
  if (!up) return up.error();
  std::vector<double> ms;
  for (int i = 0; i <= repeat; ++i) {
    auto f = r.draw(render::Timing::Auto);
    if (!f) return f.error();
    timer_query = f->timer_query;
    if (i > 0) ms.push_back(f->ms);
  }
  std::sort(ms.begin(), ms.end());
  return ms[ms.size() / 2];
}

void write_json(std::ostream& out, const render::ContextInfo& info, bool timer_query, int samples, const std::vector<Row>& rows) {
  out << "{\"renderer\": " << json_string(info.renderer) << ", \"version\": " << json_string(info.version)
      << ", \"backend\": " << json_string(render::backend_name(info.backend)) << ", \"timing\": \""
      << (timer_query ? "timer-query" : "wall") << "\", \"msaa\": " << samples << ",\n \"results\": [";
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const Row& r = rows[i];
    out << (i ? ",\n  " : "\n  ") << "{\"file\": " << json_string(r.file) << ", \"method\": " << json_string(r.method)
        << ", \"batch\": " << (r.batch ? "true" : "false") << ", \"size\": " << r.size << ", \"msaa\": " << samples
        << ", \"ms\": " << json_number(r.ms) << ", \"floor_ms\": " << json_number(r.floor_ms)
        << ", \"primitives\": " << r.triangles + r.quads << ", \"triangles\": " << r.triangles << ", \"quads\": " << r.quads
        << ", \"stencil_batches\": " << r.batches << ", \"coverage\": " << json_number(r.stats.coverage) << "}";
  }
  out << "],\n \"preprocessing\": [";
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const Row& r = rows[i];
    out << (i ? ",\n  " : "\n  ") << "{\"file\": " << json_string(r.file) << ", \"method\": " << json_string(r.method)
        << ", \"size\": " << r.size << ", \"tolerance\": " << json_number(r.stats.tolerance)
        << ", \"curves\": " << r.stats.curves << ", \"approx_ms\": " << json_number(r.stats.approx_ms)
        << ", \"arrange_decompose_ms\": " << json_number(r.stats.decompose_ms)
        << ", \"tessellate_ms\": " << json_number(r.stats.tessellate_ms) << ", \"vertices_ms\": " << json_number(r.stats.vertices_ms)
        << ", \"prepare_ms\": " << json_number(r.prepare_ms) << "}";
  }
  out << "]}\n";
}

int run_bench(const BenchOptions& opt) {
  // Methods and sizes.
  std::vector<render::Method> methods;
  if (opt.methods == "all") {
    methods.assign(render::kAllMethods.begin(), render::kAllMethods.end());
  } else {
    for (const std::string& m : split(opt.methods)) {
      const auto method = render::parse_method(m);
      if (!method) {
        std::cerr << "arcsweep bench: --methods: unknown method " << m << " (all, or a list of stencil-arcs, stencil-lines, trapezoids, triangles, triangles-glu)\n";
        return kExitUsage;
      }
      methods.push_back(*method);
    }
  }
  std::vector<int> sizes;
  for (const std::string& s : split(opt.sizes)) {
    long w = 0, h = 0;
    if (!parse_size(s, w, h) || h != 0 || w < 1) {
      std::cerr << "arcsweep bench: --sizes: " << s << " is not a positive width in pixels\n";
      return kExitUsage;
    }
    sizes.push_back(int(w));
  }
  if (methods.empty() || sizes.empty()) {
    std::cerr << "arcsweep bench: no methods or no sizes\n";
    return kExitUsage;
  }
  std::vector<bool> batchings;
  if (opt.batching != "off") batchings.push_back(true);
  if (opt.batching != "on") batchings.push_back(false);

  // Inputs.
  Progress progress("bench");
  std::vector<Input> inputs;
  {
    ProgressMeter meter(progress.fn(), "read", opt.inputs.size());
    for (const std::string& path : opt.inputs) {
      auto scene = approx::read_svg_file(path);
      if (!scene) return report(scene.error());
      inputs.push_back({path, std::move(scene.value())});
      meter.update(inputs.size());
    }
    meter.finish();
  }
  if (opt.squares > 0) {
    const std::string name = "squares-" + std::to_string(opt.squares);
    auto scene = approx::read_svg(squares_svg(opt.squares), name);
    if (!scene) return report(scene.error());
    inputs.push_back({name, std::move(scene.value())});
  }
  if (inputs.empty()) {
    std::cerr << "arcsweep bench: no input (give SVG files, or --squares N)\n";
    return kExitUsage;
  }

  auto context = open_context(opt.backend);
  if (!context) return report(context.error());
  const render::ContextInfo& info = context.value()->info();
  const int samples = opt.msaa > 0 ? opt.msaa : std::min(4, info.max_samples);
  // Progress: the measurements done (one floor per size, then every input, method and batching),
  // the one running named after the percentage.
  const auto measured = [&](render::Method m, bool batch) {
    const bool stencil = m == render::Method::StencilArcs || m == render::Method::StencilLines;
    return stencil || batch || batchings.size() != 2;  // batching is a stencil matter
  };
  std::uint64_t per_input = 0;
  for (render::Method m : methods)
    for (bool batch : batchings) per_input += measured(m, batch);
  ProgressMeter meter(progress.fn(), "measure", sizes.size() * (1 + inputs.size() * per_input));
  std::uint64_t done = 0;
  std::vector<Row> rows;
  bool timer_query = false;
  for (int size : sizes) {
    auto renderer = render::Renderer::create(*context.value(), size, size, samples);
    if (!renderer) return report(renderer.error());
    render::View full;
    full.width = full.height = size;
    progress.set_detail(std::to_string(size) + "x" + std::to_string(size) + " fill-rate floor");
    auto floor_ms = time_frames(*renderer.value(), floor_scene(full), opt.repeat, timer_query);
    if (!floor_ms) return report(floor_ms.error());
    meter.update(++done);
    for (const Input& in : inputs) {
      auto view = render::fit_view(in.scene, size, size);
      if (!view) return report(Error{view.error().kind, view.error().message, in.name, 0});
      for (render::Method m : methods) {
        const bool stencil = m == render::Method::StencilArcs || m == render::Method::StencilLines;
        for (bool batch : batchings) {
          if (!measured(m, batch)) continue;
          progress.set_detail(std::to_string(size) + "x" + std::to_string(size) + " " + in.name + " " +
                              render::method_name(m) + (stencil && !batch ? " (no batch)" : ""));
          render::PrepareOptions po;
          po.method = m;
          po.tolerance = opt.tolerance;
          po.batch = batch;
          const auto t0 = std::chrono::steady_clock::now();
          auto prepared = render::prepare(in.scene, view.value(), po);
          const double prepare_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
          if (!prepared) return report(Error{prepared.error().kind, std::string(render::method_name(m)) + ": " + prepared.error().message, in.name, 0});
          auto ms = time_frames(*renderer.value(), prepared.value(), opt.repeat, timer_query);
          if (!ms) return report(ms.error());
          Row r;
          r.file = in.name, r.method = render::method_name(m), r.batch = batch || !stencil, r.size = size;
          r.ms = ms.value(), r.floor_ms = floor_ms.value();
          r.triangles = prepared->stats.triangles, r.quads = prepared->stats.quads, r.batches = prepared->stats.batches;
          r.stats = prepared->stats;
          r.prepare_ms = prepare_ms;
          rows.push_back(r);
          meter.update(++done);
        }
      }
    }
  }

  meter.finish();
  progress.done();

  // The table: per file, one row per method, ms per frame and its ratio to the floor per size.
  std::cout << "GL: " << context.value()->describe() << "; " << samples << "x MSAA; ms per frame, median of " << opt.repeat
            << " frames after a warm-up, " << (timer_query ? "GL timer queries" : "wall clock to glFinish")
            << "; (x floor) = that time over one full-screen quad's; coverage: the area drawn per frame over the\n"
               "picture's (at the largest size), how often a frame touches each pixel on average\n";
  for (const Input& in : inputs) {
    std::cout << '\n' << in.name << '\n';
    std::printf("%-26s", "method");
    for (int size : sizes) std::printf(" %18s", (std::to_string(size) + "^2").c_str());
    std::printf("  %8s\n", "coverage");
    std::vector<std::string> labels;
    for (const Row& r : rows)
      if (r.file == in.name) {
        const std::string label = r.method + (r.batch ? "" : " (no batch)");
        if (std::find(labels.begin(), labels.end(), label) == labels.end()) labels.push_back(label);
      }
    for (const std::string& label : labels) {
      std::printf("%-26s", label.c_str());
      for (int size : sizes)
        for (const Row& r : rows)
          if (r.file == in.name && r.size == size && r.method + (r.batch ? "" : " (no batch)") == label)
            std::printf(" %9s (%5sx)", fixed(r.ms, 2).c_str(), fixed(r.ms / r.floor_ms, 2).c_str());
      for (auto it = rows.rbegin(); it != rows.rend(); ++it)
        if (it->file == in.name && it->method + (it->batch ? "" : " (no batch)") == label) {
          std::printf("  %7sx", fixed(it->stats.coverage, 2).c_str());
          break;
        }
      std::printf("\n");
    }
  }
  std::printf("\n%-26s", "floor (full-screen quad)");
  for (int size : sizes)
    for (const Row& r : rows)
      if (r.size == size) {
        std::printf(" %9s        ", fixed(r.floor_ms, 2).c_str());
        break;
      }
  std::printf("\n");

  std::string json_path = opt.json;
  if (json_path.empty() && !opt.plot.empty()) json_path = opt.plot + ".json";
  if (!json_path.empty()) {
    std::ofstream out(json_path);
    if (!out) return report(Error{Error::Kind::Io, "cannot write file", json_path, 0});
    write_json(out, info, timer_query, samples, rows);
    out.flush();
    if (!out) return report(Error{Error::Kind::Io, "write failed", json_path, 0});
  }
  if (!opt.plot.empty()) {
    // The plot is drawn by scripts/plot_bench_render.py with Debian's python3-matplotlib.
    const std::string script = std::string(ARCSWEEP_SOURCE_DIR) + "/scripts/plot_bench_render.py";
    if (access(script.c_str(), R_OK) != 0)
      return report(Error{Error::Kind::Unsupported, "--plot needs the source tree's plot script", script, 0});
    const std::string command = "/usr/bin/python3 '" + script + "' '" + json_path + "' '" + opt.plot + "'";
    if (json_path.find('\'') != std::string::npos || opt.plot.find('\'') != std::string::npos)
      return report(Error{Error::Kind::Value, "--plot: file names with a quote are not supported", opt.plot, 0});
    if (std::system(command.c_str()) != 0)
      return report(Error{Error::Kind::Io, "the plot script failed (it needs Debian's python3-matplotlib)", opt.plot, 0});
    if (opt.json.empty()) std::remove(json_path.c_str());
  }
  return kExitOk;
}

}  // namespace

Command add_bench(CLI::App& app) {
  auto* sub = app.add_subcommand("bench", "Time every drawing method per framebuffer size against the fill-rate floor (the study's Figure 5.1)");
  auto opt = std::make_shared<BenchOptions>();
  sub->add_option("IN", opt->inputs, "SVG files");
  sub->add_option("--methods", opt->methods, "all (the default) or a comma-separated list of methods");
  sub->add_option("--sizes", opt->sizes, "framebuffer widths, comma-separated (square framebuffers; default 256,512,1024,2048,4096)");
  sub->add_option("--msaa", opt->msaa, "samples per pixel (default 4, or the most the GL has)")->check(CLI::Range(1, 1 << 20));
  sub->add_option("--repeat", opt->repeat, "timed frames per measurement after a warm-up (default 5; the median is reported)")
      ->check(CLI::Range(1, 100000));
  sub->add_option("--batching", opt->batching,
                  "stencil methods: on (batches of disjoint paths, the default), off (path by path) or both")
      ->check(CLI::IsMember({"on", "off", "both"}));
  sub->add_flag("--no-batch", [opt](std::int64_t) { opt->batching = "off"; }, "the same as --batching off");
  sub->add_option("--squares", opt->squares, "also draw N small disjoint squares (the study's section 3.4 case), made in memory")
      ->check(CLI::Range(1, 10000000));
  sub->add_option("--backend", opt->backend, "osmesa (the default) or egl")->check(CLI::IsMember({"osmesa", "egl"}));
  sub->add_option("--tolerance", opt->tolerance, "approximation tolerance in document units (default: a tenth of a pixel at each size)")
      ->check(positive_finite());
  sub->add_option("--json", opt->json, "write every figure to this JSON file");
  sub->add_option("--plot", opt->plot, "draw ms per frame against size, one line per method, the floor dashed, to this PNG");
  add_output_flags(sub);
  return {sub, [opt] { return run_bench(*opt); }};
}

}  // namespace arcsweep::cli
