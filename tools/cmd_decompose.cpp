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

int run_decompose(const DecomposeCliOptions& opt) {
  using clock = std::chrono::steady_clock;
  std::optional<FillRule> forced;
  if (!opt.rule.empty()) forced = parse_fill_rule(opt.rule);  // validated by CLI11

  // The paths: their records and fill rules.
  std::vector<std::vector<CurveRecord>> paths;
  std::vector<FillRule> rules;
  std::vector<std::pair<std::string, double>> fills;  // SVG: per path
  double approx_ms = 0;
  const bool svg_input = has_svg_extension(opt.input);
  std::size_t skipped = 0;
  // Progress: a .curves file is one path, reported by the library's stages; an SVG's paths are
  // many small calls, reported path by path ("paths") after the approximation.
  Progress progress("decompose");
  const ProgressFn none;
  const ProgressFn& one_path = svg_input ? none : progress.fn();
  if (svg_input) {
    auto svg = approximate_svg(opt.input, approx_options(opt.lines, opt.angle_deg, /*seed=*/false, opt.tolerance), false, progress);
    if (!svg) return report(svg.error());
    approx_ms = svg->approx_ms;
    const approx::Scene& scene = svg->scene;
    for (std::size_t i = 0; i < svg->result.paths.size(); ++i) {
      fills.push_back({approx::to_hex(scene.paths[i].fill), scene.paths[i].opacity});
      paths.push_back(std::move(svg->result.paths[i].records));
      rules.push_back(forced ? *forced : scene.paths[i].rule);
    }
  } else {
    if (opt.biarc || opt.lines || opt.angle_deg > 0 || opt.tolerance > 0)
      warn(opt.input + ": --biarc/--lines/--angle-deg/--tolerance apply to .svg input only; ignored");
    auto input = read_curves_reporting(opt.input, progress);
    if (!input) return report(input.error());
    paths.push_back(std::move(input->records));
    rules.push_back(forced ? *forced : FillRule::NonZero);
  }

  std::vector<PathResult> results(paths.size());
  double arrange_ms = 0, decompose_ms = 0, triangulate_ms = 0;
  DecomposeOptions merged, unmerged;
  merged.merge = !opt.no_merge;
  unmerged.merge = false;
  ArrangementOptions built_options;
  if (!svg_input) {
    built_options.progress = one_path;
    merged.progress = one_path;
    unmerged.progress = progress.renamed("unmerged");  // the count without merging: the same sweep again
  }
  ProgressMeter paths_meter(svg_input ? progress.fn() : none, "paths", paths.size());
  for (std::size_t i = 0; i < paths.size(); ++i) {
    paths_meter.update(i);
    PathResult& r = results[i];
    if (i < fills.size()) r.fill = fills[i].first, r.opacity = fills[i].second;
    auto t0 = clock::now();
    auto built = build_arrangement(paths[i], built_options);
    if (!built) return report(Error{built.error().kind, built.error().message, opt.input, 0});
    r.arrangement = std::move(*built);
    arrange_ms += ms_since(t0);
    skipped += r.arrangement.skipped();
    const std::string where = svg_input ? opt.input + ": path " + std::to_string(i) : opt.input;
    for (const std::string& w : r.arrangement.warnings()) warn(where + ": " + w);
    t0 = clock::now();
    auto d = decompose(r.arrangement, rules[i], merged);
    decompose_ms += ms_since(t0);
    if (!d) {
      Error e = d.error();
      e.file = where;
      return report(e);
    }
    r.decomposition = std::move(d.value());
    r.unmerged = opt.no_merge ? r.decomposition.trapezoids.size()
                              : decompose(r.arrangement, rules[i], unmerged)->trapezoids.size();
    t0 = clock::now();
    {
      ProgressMeter meter(one_path, "triangles", 1);
      auto tri = triangulate(r.arrangement, r.decomposition,
                             opt.triangles == "trapezoids" ? TriangleMethod::Trapezoids : TriangleMethod::Monotone);
      if (tri) r.triangles = std::move(*tri);  // none when a side is an arc (the output says so)
      meter.finish();
    }
    triangulate_ms += ms_since(t0);
    ProgressMeter meter(one_path, "areas", 2);
    r.area = total_area(r.arrangement, r.decomposition);
    meter.update(1);
    r.area_faces = r.arrangement.filled_area(rules[i]).value_or(0);
    meter.finish();
  }
  paths_meter.finish();

  if (!opt.svg.empty()) {
    ProgressMeter meter(progress.fn(), "svg", 1);
    std::ofstream out(opt.svg);
    if (!out) return report(Error{Error::Kind::Io, "cannot write file", opt.svg, 0});
    std::vector<DecompositionView> views;
    for (const PathResult& r : results) views.push_back({&r.arrangement, &r.decomposition});
    DecompositionSvgOptions so;
    so.flip_y = !svg_input;  // SVG documents have y down; .curves files y up
    write_decomposition_svg(out, views, so);
    out.flush();
    if (!out) return report(Error{Error::Kind::Io, "write failed", opt.svg, 0});
    meter.finish();
  }

  if (!opt.export_file.empty()) {
    ProgressMeter meter(progress.fn(), "export", 1);
    std::ofstream out(opt.export_file);
    if (!out) return report(Error{Error::Kind::Io, "cannot write file", opt.export_file, 0});
    write_export(out, results, rules);
    out.flush();
    if (!out) return report(Error{Error::Kind::Io, "write failed", opt.export_file, 0});
    meter.finish();
  }
  progress.done();

  std::size_t trapezoids = 0, unmerged_total = 0, monotone = 0, walls = 0, vertices = 0, edges = 0, straight_paths = 0;
  std::size_t triangles = 0;
  double area = 0, area_faces = 0;
  for (const PathResult& r : results) {
    trapezoids += r.decomposition.trapezoids.size();
    unmerged_total += r.unmerged;
    monotone += r.decomposition.monotone_pieces;
    walls += r.decomposition.walls;
    vertices += r.arrangement.number_of_vertices();
    edges += r.arrangement.number_of_edges();
    area += r.area;
    area_faces += r.area_faces;
    if (r.triangles) {
      ++straight_paths;
      triangles += r.triangles->triangles.size();
    }
  }
  const bool all_straight = straight_paths == results.size();
  const std::string rule_name = forced ? to_string(*forced) : svg_input ? "per-path" : "nonzero";
  const double build_ms = approx_ms + arrange_ms + decompose_ms + triangulate_ms;
  if (opt.json) {
    std::cout << "{\"file\": " << json_string(opt.input) << ", \"paths\": " << results.size()
              << ", \"fill_rule\": " << json_string(rule_name) << ", \"skipped\": " << skipped
              << ", \"vertices\": " << vertices << ", \"edges\": " << edges << ", \"trapezoids\": " << trapezoids
              << ", \"trapezoids_unmerged\": " << unmerged_total << ", \"monotone_pieces\": " << monotone
              << ", \"walls\": " << walls << ", \"triangle_method\": " << json_string(opt.triangles)
              << ", \"triangles\": " << (all_straight ? std::to_string(triangles) : "null")
              << ", \"area\": " << json_area(area) << ", \"area_faces\": " << json_area(area_faces)
              << ", \"approx_ms\": " << json_number(approx_ms) << ", \"arrange_ms\": " << json_number(arrange_ms)
              << ", \"decompose_ms\": " << json_number(decompose_ms)
              << ", \"triangulate_ms\": " << json_number(triangulate_ms) << ", \"peak_rss_mb\": " << json_number(peak_rss_mb())
              << ", \"build_ms\": " << json_number(build_ms)
              << "}\n";
  } else {
    std::cout << "file            " << opt.input << '\n'
              << "paths           " << results.size() << "  (fill rule " << rule_name << ")\n"
              << "arrangements    " << vertices << " vertices, " << edges << " edges\n"
              << "trapezoids      " << trapezoids << "  (" << unmerged_total << " without merging, " << monotone
              << " x-monotone pieces)\n"
              << "triangles       " << (all_straight ? std::to_string(triangles) + "  (" + opt.triangles + ")" : "n/a (arcs)") << '\n'
              << "area            " << json_area(area) << "  (faces: " << json_area(area_faces) << ")\n"
              << "time            " << build_ms << " ms (approx " << approx_ms << ", arrange " << arrange_ms
              << ", decompose " << decompose_ms << ", triangulate " << triangulate_ms << ")\n";
    if (!opt.svg.empty()) std::cout << "picture         " << opt.svg << '\n';
  }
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
      ->check(CLI::PositiveNumber);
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
