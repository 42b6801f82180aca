// arcsweep arrange FILE.curves: build the exact arrangement, print its figures, optionally draw it.
#include <chrono>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>

#include <arcsweep/arrangement/arrangement.hpp>
#include <arcsweep/arrangement/svg.hpp>
#include <arcsweep/kernel/curves_io.hpp>
#include <arcsweep/kernel/stats.hpp>

#include "commands.hpp"

namespace arcsweep::cli {
namespace {

struct ArrangeOptions {
  std::string file;
  bool json = false;
  bool validate = false;
  std::string svg;
};

std::string area_json(const std::optional<double>& a) { return a ? json_number(*a) : "null"; }

int run_arrange(const ArrangeOptions& opt) {
  const auto input = read_curves_file(opt.file);
  if (!input) return report(input.error());
  reset_filter_stats();
  ArrangementOptions ao;
  ao.validate = opt.validate;
  const auto t0 = std::chrono::steady_clock::now();
  Arrangement a;
  try {
    a = build_arrangement(input->records, ao);
  } catch (const std::exception& e) {
    return report(Error{Error::Kind::Internal, e.what(), opt.file, 0});
  }
  const double build_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  const FilterStats fs = filter_stats_total();
  for (const std::string& w : a.warnings()) std::cerr << "arcsweep: warning: " << opt.file << ": " << w << '\n';
  if (!opt.svg.empty()) {
    std::ofstream out(opt.svg);
    if (!out) return report(Error{Error::Kind::Io, "cannot write " + opt.svg, opt.svg, 0});
    write_svg(out, a);
    if (!out) return report(Error{Error::Kind::Io, "write failed", opt.svg, 0});
  }
  const auto eo = a.filled_area(FillRule::EvenOdd), nz = a.filled_area(FillRule::NonZero);
  const auto pos = a.filled_area(FillRule::Positive), neg = a.filled_area(FillRule::Negative);
  if (opt.json) {
    std::cout << "{\"file\": " << json_string(opt.file) << ", \"curves\": " << a.curves() << ", \"skipped\": " << a.skipped()
              << ", \"vertices\": " << a.number_of_vertices() << ", \"edges\": " << a.number_of_edges()
              << ", \"faces\": " << a.number_of_faces() << ", \"closed\": " << (a.closed() ? "true" : "false")
              << ", \"area_evenodd\": " << area_json(eo) << ", \"area_nonzero\": " << area_json(nz)
              << ", \"area_positive\": " << area_json(pos) << ", \"area_negative\": " << area_json(neg)
              << ", \"build_ms\": " << json_number(build_ms) << ", \"predicates\": " << fs.calls
              << ", \"exact_fallbacks\": " << fs.exact << "}\n";
  } else {
    std::cout << "file          " << opt.file << '\n'
              << "curves        " << a.curves() << "  (skipped " << a.skipped() << ")\n"
              << "vertices      " << a.number_of_vertices() << '\n'
              << "edges         " << a.number_of_edges() << '\n'
              << "faces         " << a.number_of_faces() << "  (including the unbounded face)\n"
              << "area evenodd  " << area_json(eo) << '\n'
              << "area nonzero  " << area_json(nz) << '\n'
              << "build         " << build_ms << " ms\n"
              << "predicates    " << fs.calls << " evaluated, " << fs.exact << " needed the exact stage\n";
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
  return {sub, [opt] { return run_arrange(*opt); }};
}

}  // namespace arcsweep::cli
