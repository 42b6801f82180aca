// arcsweep arrange FILE.curves: build the exact arrangement, print its figures, optionally draw it.
#include <chrono>
#include <cmath>
#include <algorithm>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>

#include <arcsweep/arrangement/arrangement.hpp>
#include <arcsweep/arrangement/region.hpp>
#include <arcsweep/arrangement/svg.hpp>
#include <arcsweep/kernel/curves_io.hpp>
#include <arcsweep/kernel/stats.hpp>

#include "commands.hpp"
#include "progress.hpp"

namespace arcsweep::cli {
namespace {

struct ArrangeOptions {
  std::string file;
  bool json = false;
  bool validate = false;
  std::string svg;
  std::string region;           // the filled region's boundary to this .curves or .svg file
  std::string rule = "nonzero";  // ... under this rule
};

std::string area_json(const std::optional<double>& a) { return a ? json_area(*a) : "null"; }

int run_arrange(const ArrangeOptions& opt) {
  Progress progress("arrange");
  const auto input = read_curves_reporting(opt.file, progress);
  if (!input) return report(input.error());
  reset_filter_stats();
  ArrangementOptions ao;
  ao.validate = opt.validate;
  ao.progress = progress.fn();  // pieces, sweep, faces (, validate)
  const auto t0 = std::chrono::steady_clock::now();
  auto built = build_arrangement(input->records, ao);
  if (!built) return report(Error{built.error().kind, built.error().message, opt.file, 0});
  const Arrangement a = std::move(*built);
  const double build_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  const FilterStats fs = filter_stats_total();
  for (const std::string& w : a.warnings()) warn(opt.file + ": " + w);
  if (!opt.svg.empty()) {
    ProgressMeter meter(progress.fn(), "svg", 1);
    std::ofstream out(opt.svg);
    if (!out) return report(Error{Error::Kind::Io, "cannot write " + opt.svg, opt.svg, 0});
    write_svg(out, a);
    if (!out) return report(Error{Error::Kind::Io, "write failed", opt.svg, 0});
    meter.finish();
  }
  std::size_t region_cycles = 0, region_holes = 0;
  if (!opt.region.empty()) {
    ProgressMeter meter(progress.fn(), "region", 1);
    const FillRule rule = parse_fill_rule(opt.rule).value_or(FillRule::NonZero);  // validated by CLI11
    auto cycles = region_boundary(a, rule);
    if (!cycles) return report(Error{cycles.error().kind, cycles.error().message, opt.file, 0});
    region_cycles = cycles->size();
    for (const RegionCycle& c : *cycles) region_holes += c.hole();
    const std::string comment = "the " + opt.rule + " region of " + opt.file + ": " + std::to_string(region_cycles) + " cycles (" +
                                std::to_string(region_holes) +
                                " holes), outer boundaries counterclockwise, holes clockwise; ends rounded to doubles";
    if (const int rc = write_region(opt.region, *cycles, comment)) return rc;
    meter.finish();
  }
  // The faces' areas are computed by the first call (once), then summed per rule.
  ProgressMeter area_meter(progress.fn(), "areas", 4);
  const auto eo = a.filled_area(FillRule::EvenOdd);
  area_meter.update(1);
  const auto nz = a.filled_area(FillRule::NonZero);
  area_meter.update(2);
  const auto pos = a.filled_area(FillRule::Positive);
  area_meter.update(3);
  const auto neg = a.filled_area(FillRule::Negative);
  area_meter.finish();
  progress.done();
  if (opt.json) {
    std::cout << "{\"file\": " << json_string(opt.file) << ", \"curves\": " << a.number_of_input_curves() << ", \"skipped\": " << a.skipped()
              << ", \"vertices\": " << a.number_of_vertices() << ", \"edges\": " << a.number_of_edges()
              << ", \"faces\": " << a.number_of_faces() << ", \"closed\": " << (a.closed() ? "true" : "false")
              << ", \"area_evenodd\": " << area_json(eo) << ", \"area_nonzero\": " << area_json(nz)
              << ", \"area_positive\": " << area_json(pos) << ", \"area_negative\": " << area_json(neg)
              << ", \"peak_rss_mb\": " << json_number(peak_rss_mb())
              << ", \"build_ms\": " << json_number(build_ms) << ", \"predicates\": " << fs.calls
              << ", \"exact_fallbacks\": " << fs.exact;
    if (!opt.region.empty())
      std::cout << ", \"region\": {\"file\": " << json_string(opt.region) << ", \"fill_rule\": " << json_string(opt.rule)
                << ", \"cycles\": " << region_cycles << ", \"holes\": " << region_holes << "}";
    std::cout << "}\n";
  } else {
    std::cout << "file          " << opt.file << '\n'
              << "curves        " << a.number_of_input_curves() << "  (skipped " << a.skipped() << ")\n"
              << "vertices      " << a.number_of_vertices() << '\n'
              << "edges         " << a.number_of_edges() << '\n'
              << "faces         " << a.number_of_faces() << "  (including the unbounded face)\n"
              << "area evenodd  " << area_json(eo) << '\n'
              << "area nonzero  " << area_json(nz) << '\n'
              << "build         " << build_ms << " ms\n"
              << "predicates    " << fs.calls << " evaluated, " << fs.exact << " needed the exact stage\n";
    if (!opt.region.empty())
      std::cout << "region        " << opt.region << "  (" << opt.rule << ": " << region_cycles << " cycles, " << region_holes
                << " holes)\n";
    const char* names[] = {"orientation", "compare_x", "compare_y", "compare_y_at_x", "compare_y_near"};
    for (int k = 0; k < static_cast<int>(Predicate::Count); ++k) {
      const FilterStats& s = filter_stats(static_cast<Predicate>(k));
      std::cout << "  " << names[k] << std::string(16 - std::string(names[k]).size(), ' ') << s.calls << " / " << s.exact << " exact\n";
    }
  }
  return kExitOk;
}

}  // namespace

Command add_arrange(CLI::App& app) {
  auto* sub = app.add_subcommand("arrange", "Build the exact arrangement of a .curves file: counts, winding, filled areas");
  auto opt = std::make_shared<ArrangeOptions>();
  sub->add_option("FILE", opt->file, "input .curves file")->required();
  sub->add_flag("--json", opt->json, "print one JSON object");
  sub->add_flag("--validate", opt->validate, "check the DCEL (twin/next/prev/faces, Euler) after building");
  sub->add_option("--svg", opt->svg, "draw the arrangement (edges, vertices, faces shaded by winding) to this SVG file");
  sub->add_option("--region", opt->region,
                  "write the filled region's boundary (closed cycles: outer counterclockwise, holes clockwise) to this .curves or .svg file");
  sub->add_option("--fill-rule", opt->rule, "the rule of --region: evenodd, nonzero (the default), positive or negative")
      ->check(CLI::IsMember({"evenodd", "nonzero", "positive", "negative"}));
  add_output_flags(sub);
  return {sub, [opt] { return run_arrange(*opt); }};
}

}  // namespace arcsweep::cli
