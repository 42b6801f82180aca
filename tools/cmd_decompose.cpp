// arcsweep decompose IN(.curves|.svg) [--fill-rule R] [--biarc|--lines|--angle-deg A --tolerance T]
//                   [--no-merge] [--triangles M] [--json] [--svg OUT.svg] [--export OUT.json]
//
// The filled region cut into pseudo-trapezoids (and triangles where every piece is straight). A
// .curves file is one path under --fill-rule (default nonzero). An .svg file is approximated first
// (as `arcsweep approx` does) and every path is arranged and decomposed on its own, with its own
// fill rule unless --fill-rule is given, in paint order.
#include <algorithm>
#include <array>
#include <cctype>
#include <chrono>
#include <cmath>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <arcsweep/approx/scene.hpp>
#include <arcsweep/approx/svg.hpp>
#include <arcsweep/arrangement/arrangement.hpp>
#include <arcsweep/arrangement/decompose.hpp>
#include <arcsweep/arrangement/svg.hpp>
#include <arcsweep/kernel/circle.hpp>
#include <arcsweep/kernel/curves_io.hpp>

#include "commands.hpp"
#include "progress.hpp"

namespace arcsweep::cli {
namespace {

struct DecomposeCliOptions {
  std::string input;
  std::string rule;  // empty: nonzero for .curves, each path's own for .svg
  bool biarc = false, lines = false;
  double angle_deg = 0;
  double tolerance = 0;
  bool no_merge = false;
  std::string triangles = "monotone";
  bool json = false;
  std::string svg;
  std::string export_file;
};

double ms_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

struct PathResult {
  std::string fill;     // "#rrggbb" for SVG paths, empty for .curves
  double opacity = 1;
  Arrangement arrangement;
  Decomposition decomposition;
  std::size_t unmerged = 0;
  std::optional<Triangulation> triangles;
  double area = 0, area_faces = 0;
};

// One curve of a piece between its corners `from` and `to` (left to right), for the export.
void export_curve(std::ostream& out, const Arrangement& a, EdgeId e, Point from, Point to) {
  const auto pt = [](Point p) { return "[" + json_number(p.x) + ", " + json_number(p.y) + "]"; };
  const Arrangement::Support& s = a.support(a.edge(e).support);
  if (!s.is_arc()) {
    out << "{\"kind\": \"segment\", \"from\": " << pt(from) << ", \"to\": " << pt(to) << "}";
    return;
  }
  const Circle& c = *s.circle();
  out << "{\"kind\": \"arc\", \"centre\": " << pt({c.cx_approx().mid(), c.cy_approx().mid()})
      << ", \"radius\": " << json_number(std::sqrt(c.r2_approx().mid()))
      << ", \"half\": \"" << (s.upper() ? "upper" : "lower") << "\", \"from\": " << pt(from) << ", \"to\": " << pt(to) << "}";
}

// The pieces and triangles of every path as JSON (docs/decompose.md, "Export").
void write_export(std::ostream& out, const std::vector<PathResult>& results, const std::vector<FillRule>& rules) {
  out << "{\"format\": \"arcsweep-decomposition-1\", \"paths\": [\n";
  for (std::size_t i = 0; i < results.size(); ++i) {
    const PathResult& r = results[i];
    const Arrangement& a = r.arrangement;
    out << (i ? ",\n" : "") << "{\"index\": " << i << ", \"fill_rule\": " << json_string(to_string(rules[i]))
        << ", \"fill\": " << (r.fill.empty() ? "null" : json_string(r.fill)) << ", \"opacity\": " << json_number(r.opacity)
        << ",\n \"trapezoids\": [";
    for (std::size_t k = 0; k < r.decomposition.trapezoids.size(); ++k) {
      const Trapezoid& t = r.decomposition.trapezoids[k];
      const std::array<Point, 4> c = corners(a, t);  // bottom-left, bottom-right, top-right, top-left
      out << (k ? ",\n  " : "\n  ") << "{\"x\": [" << json_number(c[0].x) << ", " << json_number(c[1].x) << "], \"bottom\": ";
      export_curve(out, a, t.bottom, c[0], c[1]);
      out << ", \"top\": ";
      export_curve(out, a, t.top, c[3], c[2]);
      out << "}";
    }
    out << "],\n \"triangles\": ";
    if (!r.triangles) {
      out << "null";
    } else {
      out << "{\"vertices\": [";
      for (std::size_t k = 0; k < r.triangles->vertices.size(); ++k)
        out << (k ? ", " : "") << "[" << json_number(r.triangles->vertices[k].x) << ", " << json_number(r.triangles->vertices[k].y) << "]";
      out << "], \"indices\": [";
      for (std::size_t k = 0; k < r.triangles->triangles.size(); ++k) {
        const auto& x = r.triangles->triangles[k];
        out << (k ? ", " : "") << "[" << x[0] << ", " << x[1] << ", " << x[2] << "]";
      }
      out << "]}";
    }
    out << "}";
  }
  out << "\n]}\n";
}

// The input as paths to decompose: a .curves file is one path, an SVG file is approximated
// first and gives one path per filled element, in paint order.
struct Inputs {
  bool svg = false;
  std::vector<std::vector<CurveRecord>> paths;
  std::vector<FillRule> rules;
  std::vector<std::pair<std::string, double>> fills;  // SVG: fill colour and opacity per path
  double approx_ms = 0;
};

Result<Inputs> read_inputs(const DecomposeCliOptions& opt, std::optional<FillRule> forced, Progress& progress) {
  Inputs in;
  in.svg = has_svg_extension(opt.input);
  if (in.svg) {
    auto svg = approximate_svg(opt.input, approx_options(opt.lines, opt.angle_deg, /*seed=*/false, opt.tolerance), false, progress);
    if (!svg) return svg.error();
    in.approx_ms = svg->approx_ms;
    const approx::Scene& scene = svg->scene;
    for (std::size_t i = 0; i < svg->result.paths.size(); ++i) {
      in.fills.push_back({approx::to_hex(scene.paths[i].fill), scene.paths[i].opacity});
      in.paths.push_back(std::move(svg->result.paths[i].records));
      in.rules.push_back(forced ? *forced : scene.paths[i].rule);
    }
  } else {
    if (opt.biarc || opt.lines || opt.angle_deg > 0 || opt.tolerance > 0)
      warn(opt.input + ": --biarc/--lines/--angle-deg/--tolerance apply to .svg input only; ignored");
    auto input = read_curves_reporting(opt.input, progress);
    if (!input) return input.error();
    in.paths.push_back(std::move(input->records));
    in.rules.push_back(forced ? *forced : FillRule::NonZero);
  }
  return in;
}

// What one path's decomposition needs: the options of each library call and where the time goes.
struct PathOptions {
  ArrangementOptions arrangement;
  DecomposeOptions merged;    // as asked (--no-merge or not)
  DecomposeOptions unmerged;  // merge off, for the count without merging
  TriangleMethod triangles = TriangleMethod::Monotone;
  ProgressFn one_path;        // the stages of a single path (.curves input), else empty
};

struct Timings {
  double arrange_ms = 0, decompose_ms = 0, triangulate_ms = 0;
};

// The number of pieces without merging (the `trapezoids_unmerged` figure), for comparison with
// the merged count. The library returns only the decomposition it was asked for, so this is
// decompose run a second time with merging off; with --no-merge the first run already is that.
std::size_t unmerged_count(const Arrangement& a, FillRule rule, const DecomposeOptions& unmerged,
                           const Decomposition& first, bool first_is_unmerged) {
  if (first_is_unmerged) return first.trapezoids.size();
  return decompose(a, rule, unmerged)->trapezoids.size();
}

// Arranges, decomposes and triangulates one path (errors named by `where`), with its areas.
std::optional<Error> decompose_path(const std::vector<CurveRecord>& records, FillRule rule, const std::string& input,
                                    const std::string& where, bool no_merge, const PathOptions& po, PathResult& r,
                                    Timings& time) {
  using clock = std::chrono::steady_clock;
  auto t0 = clock::now();
  auto built = build_arrangement(records, po.arrangement);
  if (!built) return Error{built.error().kind, built.error().message, input, 0};
  r.arrangement = std::move(*built);
  time.arrange_ms += ms_since(t0);
  for (const std::string& w : r.arrangement.warnings()) warn(where + ": " + w);
  t0 = clock::now();
  auto d = decompose(r.arrangement, rule, po.merged);
  time.decompose_ms += ms_since(t0);
  if (!d) {
    Error e = d.error();
    e.file = where;
    return e;
  }
  r.decomposition = std::move(d.value());
  r.unmerged = unmerged_count(r.arrangement, rule, po.unmerged, r.decomposition, no_merge);
  t0 = clock::now();
  {
    ProgressMeter meter(po.one_path, "triangles", 1);
    auto tri = triangulate(r.arrangement, r.decomposition, po.triangles);
    if (tri) r.triangles = std::move(*tri);  // none when a side is an arc (the output says so)
    meter.finish();
  }
  time.triangulate_ms += ms_since(t0);
  ProgressMeter meter(po.one_path, "areas", 2);
  r.area = total_area(r.arrangement, r.decomposition);
  meter.update(1);
  r.area_faces = r.arrangement.filled_area(rule).value_or(0);
  meter.finish();
  return std::nullopt;
}

// --svg: the pieces of every path drawn over the outlines.
std::optional<Error> write_picture(const std::string& file, const std::vector<PathResult>& results, bool svg_input,
                                   Progress& progress) {
  ProgressMeter meter(progress.fn(), "svg", 1);
  std::ofstream out(file);
  if (!out) return Error{Error::Kind::Io, "cannot write file", file, 0};
  std::vector<DecompositionView> views;
  for (const PathResult& r : results) views.push_back({&r.arrangement, &r.decomposition});
  DecompositionSvgOptions so;
  so.flip_y = !svg_input;  // SVG documents have y down; .curves files y up
  write_decomposition_svg(out, views, so);
  out.flush();
  if (!out) return Error{Error::Kind::Io, "write failed", file, 0};
  meter.finish();
  return std::nullopt;
}

// --export: the pieces and triangles as JSON.
std::optional<Error> write_export_file(const std::string& file, const std::vector<PathResult>& results,
                                       const std::vector<FillRule>& rules, Progress& progress) {
  ProgressMeter meter(progress.fn(), "export", 1);
  std::ofstream out(file);
  if (!out) return Error{Error::Kind::Io, "cannot write file", file, 0};
  write_export(out, results, rules);
  out.flush();
  if (!out) return Error{Error::Kind::Io, "write failed", file, 0};
  meter.finish();
  return std::nullopt;
}

// The figures printed, summed over the paths.
struct Totals {
  std::size_t trapezoids = 0, unmerged = 0, monotone = 0, walls = 0, vertices = 0, edges = 0, straight_paths = 0;
  std::size_t triangles = 0;
  double area = 0, area_faces = 0;
};

Totals sum(const std::vector<PathResult>& results) {
  Totals t;
  for (const PathResult& r : results) {
    t.trapezoids += r.decomposition.trapezoids.size();
    t.unmerged += r.unmerged;
    t.monotone += r.decomposition.monotone_pieces;
    t.walls += r.decomposition.walls;
    t.vertices += r.arrangement.number_of_vertices();
    t.edges += r.arrangement.number_of_edges();
    t.area += r.area;
    t.area_faces += r.area_faces;
    if (r.triangles) {
      ++t.straight_paths;
      t.triangles += r.triangles->triangles.size();
    }
  }
  return t;
}

void print_result(const DecomposeCliOptions& opt, std::size_t paths, const std::string& rule_name, std::size_t skipped,
                  const Totals& t, double approx_ms, const Timings& time) {
  const bool all_straight = t.straight_paths == paths;
  const double build_ms = approx_ms + time.arrange_ms + time.decompose_ms + time.triangulate_ms;
  if (opt.json) {
    std::cout << "{\"file\": " << json_string(opt.input) << ", \"paths\": " << paths
              << ", \"fill_rule\": " << json_string(rule_name) << ", \"skipped\": " << skipped
              << ", \"vertices\": " << t.vertices << ", \"edges\": " << t.edges << ", \"trapezoids\": " << t.trapezoids
              << ", \"trapezoids_unmerged\": " << t.unmerged << ", \"monotone_pieces\": " << t.monotone
              << ", \"walls\": " << t.walls << ", \"triangle_method\": " << json_string(opt.triangles)
              << ", \"triangles\": " << (all_straight ? std::to_string(t.triangles) : "null")
              << ", \"area\": " << json_area(t.area) << ", \"area_faces\": " << json_area(t.area_faces)
              << ", \"approx_ms\": " << json_number(approx_ms) << ", \"arrange_ms\": " << json_number(time.arrange_ms)
              << ", \"decompose_ms\": " << json_number(time.decompose_ms)
              << ", \"triangulate_ms\": " << json_number(time.triangulate_ms) << ", \"peak_rss_mb\": " << json_number(peak_rss_mb())
              << ", \"build_ms\": " << json_number(build_ms)
              << "}\n";
  } else {
    std::cout << "file            " << opt.input << '\n'
              << "paths           " << paths << "  (fill rule " << rule_name << ")\n"
              << "arrangements    " << t.vertices << " vertices, " << t.edges << " edges\n"
              << "trapezoids      " << t.trapezoids << "  (" << t.unmerged << " without merging, " << t.monotone
              << " x-monotone pieces)\n"
              << "triangles       " << (all_straight ? std::to_string(t.triangles) + "  (" + opt.triangles + ")" : "n/a (arcs)") << '\n'
              << "area            " << json_area(t.area) << "  (faces: " << json_area(t.area_faces) << ")\n"
              << "time            " << build_ms << " ms (approx " << approx_ms << ", arrange " << time.arrange_ms
              << ", decompose " << time.decompose_ms << ", triangulate " << time.triangulate_ms << ")\n";
    if (!opt.svg.empty()) std::cout << "picture         " << opt.svg << '\n';
  }
}

// Read (and approximate), then per path: arrange, decompose, count without merging, triangulate,
// areas; then the picture and the export; then the figures.
int run_decompose(const DecomposeCliOptions& opt) {
  std::optional<FillRule> forced;
  if (!opt.rule.empty()) forced = parse_fill_rule(opt.rule);  // validated by CLI11

  // Progress: a .curves file is one path, reported by the library's stages; an SVG's paths are
  // many small calls, reported path by path ("paths") after the approximation.
  Progress progress("decompose");
  auto inputs = read_inputs(opt, forced, progress);
  if (!inputs) return report(inputs.error());
  const Inputs& in = *inputs;
  const ProgressFn none;

  PathOptions po;
  po.merged.merge = !opt.no_merge;
  po.unmerged.merge = false;
  po.triangles = opt.triangles == "trapezoids" ? TriangleMethod::Trapezoids : TriangleMethod::Monotone;
  if (!in.svg) {
    po.one_path = progress.fn();
    po.arrangement.progress = po.one_path;
    po.merged.progress = po.one_path;
    po.unmerged.progress = progress.renamed("unmerged");  // the count without merging: the same sweep again
  }
  std::vector<PathResult> results(in.paths.size());
  Timings time;
  std::size_t skipped = 0;
  ProgressMeter paths_meter(in.svg ? progress.fn() : none, "paths", in.paths.size());
  for (std::size_t i = 0; i < in.paths.size(); ++i) {
    paths_meter.update(i);
    PathResult& r = results[i];
    if (i < in.fills.size()) r.fill = in.fills[i].first, r.opacity = in.fills[i].second;
    const std::string where = in.svg ? opt.input + ": path " + std::to_string(i) : opt.input;
    if (auto e = decompose_path(in.paths[i], in.rules[i], opt.input, where, opt.no_merge, po, r, time)) return report(*e);
    skipped += r.arrangement.skipped();
  }
  paths_meter.finish();

  if (!opt.svg.empty())
    if (auto e = write_picture(opt.svg, results, in.svg, progress)) return report(*e);
  if (!opt.export_file.empty())
    if (auto e = write_export_file(opt.export_file, results, in.rules, progress)) return report(*e);
  progress.done();

  const std::string rule_name = forced ? to_string(*forced) : in.svg ? "per-path" : "nonzero";
  print_result(opt, results.size(), rule_name, skipped, sum(results), in.approx_ms, time);
  return kExitOk;
}

}  // namespace

Command add_decompose(CLI::App& app) {
  auto* sub = app.add_subcommand("decompose",
                                 "Cut the filled region into pseudo-trapezoids (and triangles for straight edges)");
  auto opt = std::make_shared<DecomposeCliOptions>();
  sub->add_option("IN", opt->input, "input .curves file (one path) or .svg file (every filled path)")->required();
  sub->add_option("--fill-rule", opt->rule,
                  "evenodd, nonzero, positive or negative (default: nonzero for .curves, each path's own for .svg)")
      ->check(CLI::IsMember({"evenodd", "nonzero", "positive", "negative"}));
  auto* biarc = sub->add_flag("--biarc", opt->biarc, ".svg: approximate by certified biarcs (the default)");
  auto* lines = sub->add_flag("--lines", opt->lines, ".svg: approximate by certified line segments");
  auto* angle = sub->add_option("--angle-deg", opt->angle_deg, ".svg: the seed's angle rule for segments")
                    ->check(CLI::Range(1e-6, 180.0));
  biarc->excludes(lines)->excludes(angle);
  lines->excludes(angle);
  sub->add_option("--tolerance", opt->tolerance, ".svg: Hausdorff tolerance in document units (biarc, lines)")
      ->check(positive_finite());
  sub->add_flag("--no-merge", opt->no_merge, "one piece per wall-to-wall slab (no merging along a curve)");
  sub->add_option("--triangles", opt->triangles,
                  "monotone (each x-monotone piece triangulated, the default) or trapezoids (two per piece)")
      ->check(CLI::IsMember({"monotone", "trapezoids"}));
  sub->add_flag("--json", opt->json, "print one JSON object instead of a table");
  sub->add_option("--svg", opt->svg, "draw the pieces, each in its own colour, over the outline, to this SVG file");
  sub->add_option("--export", opt->export_file,
                  "write every path's pieces (x-range, bottom and top curve) and triangles to this JSON file");
  add_output_flags(sub);
  sub->callback([opt] {
    if (has_svg_extension(opt->input) && !(opt->angle_deg > 0) && !(opt->tolerance > 0))
      throw CLI::ValidationError("--tolerance", "required for .svg input (with --biarc or --lines)");
  });
  return {sub, [opt] { return run_decompose(*opt); }};
}

}  // namespace arcsweep::cli
