// arcsweep approx IN.svg (--biarc | --lines | --angle-deg A) --tolerance T -o OUT.curves [--json]
//
// Reads an SVG scene, approximates every filled path (approx/scene.hpp), writes `.curves` v1 and
// prints the counts. max_error is measured by the independent checker (approx/measure.hpp), not
// the certifier's bound (printed as `bound`).
#include <fstream>
#include <iostream>
#include <memory>
#include <string>

#include <arcsweep/approx/path.hpp>
#include <arcsweep/approx/scene.hpp>
#include <arcsweep/approx/svg.hpp>

#include "commands.hpp"
#include "progress.hpp"

namespace arcsweep::cli {

namespace {

struct ApproxCliOptions {
  std::string input;
  std::string output;
  bool biarc = false;
  bool lines = false;
  bool seed = false;
  double angle_deg = 0;
  double tolerance = 0;
  bool json = false;
  bool no_inflection_split = false;
};

int run_approx(const ApproxCliOptions& opt) {
  Progress progress("approx");
  const char* method = nullptr;
  approx::ApproxOptions o = approx_options(opt.lines, opt.angle_deg, opt.seed, opt.tolerance, &method);
  o.split_inflections = !opt.no_inflection_split;
  auto svg = approximate_svg(opt.input, o, /*measure=*/true, progress);  // progress by input curve, each measured too
  if (!svg) return report(svg.error());
  const approx::Scene* scene = &svg->scene;
  const approx::SceneApprox* result = &svg->result;
  {
    ProgressMeter meter(progress.fn(), "write", 1);
    std::ofstream out(opt.output, std::ios::binary);
    if (!out) return report(Error{Error::Kind::Io, "cannot open file for writing", opt.output, 0});
    approx::write_scene_curves(out, *scene, *result);
    out.flush();
    if (!out) return report(Error{Error::Kind::Io, "cannot write file", opt.output, 0});
    meter.finish();
  }
  progress.done();
  const approx::ApproxStats& s = result->stats;
  long input_total = 0;
  for (long n : s.input) input_total += n;
  if (opt.json) {
    std::cout << "{\"file\": " << json_string(opt.input) << ", \"method\": " << json_string(method)
              << ", \"tolerance\": " << json_number(opt.tolerance) << ", \"paths\": " << scene->paths.size()
              << ", \"input_curves\": {\"total\": " << input_total;
    for (std::size_t k = 0; k < s.input.size(); ++k)
      std::cout << ", " << json_string(approx::curve_kind_name(approx::CurveKind(k))) << ": " << s.input[k];
    std::cout << "}, \"arcs\": " << s.arcs << ", \"segments\": " << s.segments << ", \"circles\": " << s.circles
              << ", \"max_error\": " << json_number(result->max_error) << ", \"bound\": " << json_number(s.max_bound)
              << ", \"uncertified\": " << s.uncertified << ", \"corners\": " << s.corners
              << ", \"proof_rejects\": " << s.proof_rejects << ", \"certify_nodes\": " << s.certify_nodes
              << ", \"unfilled_skipped\": " << scene->unfilled
              << ", \"zero_length_skipped\": " << scene->build.zero_length
              << ", \"peak_rss_mb\": " << json_number(peak_rss_mb())
              << ", \"closing_segments\": " << scene->build.closing_lines << "}\n";
  } else {
    std::cout << "file          " << opt.input << '\n'
              << "method        " << method << '\n'
              << "paths         " << scene->paths.size() << "  (" << scene->unfilled << " unfilled skipped)\n"
              << "input_curves  " << input_total << "  (";
    for (std::size_t k = 0; k < s.input.size(); ++k)
      std::cout << (k ? ", " : "") << approx::curve_kind_name(approx::CurveKind(k)) << ' ' << s.input[k];
    std::cout << ")\n"
              << "arcs          " << s.arcs << '\n'
              << "segments      " << s.segments << '\n'
              << "circles       " << s.circles << '\n'
              << "max_error     " << json_number(result->max_error) << "  (measured; certified bound "
              << json_number(s.max_bound) << ")\n"
              << "uncertified   " << s.uncertified << '\n'
              << "output        " << opt.output << '\n';
  }
  return kExitOk;
}

}  // namespace

Command add_approx(CLI::App& app) {
  auto* sub = app.add_subcommand("approx", "Approximate the filled paths of an SVG file by arcs or segments (.curves)");
  auto opt = std::make_shared<ApproxCliOptions>();
  sub->add_option("IN", opt->input, "input .svg file")->required();
  auto* biarc = sub->add_flag("--biarc", opt->biarc, "biarcs (circular arcs), certified tolerance");
  auto* lines = sub->add_flag("--lines", opt->lines, "line segments, certified tolerance, near-minimal count");
  auto* angle = sub->add_option("--angle-deg", opt->angle_deg, "the seed's rule: segments turning by at most A degrees")
                    ->check(CLI::Range(1e-6, 180.0));
  auto* seed = sub->add_flag("--seed-biarc", opt->seed, "the seed's Algorithm 1 (sampled error, no guarantee)");
  biarc->excludes(lines)->excludes(angle)->excludes(seed);
  lines->excludes(angle)->excludes(seed);
  angle->excludes(seed);
  sub->add_option("--tolerance", opt->tolerance, "Hausdorff tolerance in document units (biarc, lines)");
  sub->add_option("-o,--output", opt->output, "output .curves file")->required();
  sub->add_flag("--json", opt->json, "print one JSON object instead of a table");
  sub->add_flag("--no-inflection-split", opt->no_inflection_split, "fit across inflections (S-biarcs)");
  add_output_flags(sub);
  sub->callback([opt, sub] {
    if (!opt->biarc && !opt->lines && !(opt->angle_deg > 0) && !opt->seed)
      throw CLI::ValidationError("approx", "one of --biarc, --lines, --angle-deg, --seed-biarc is required");
    if (!(opt->angle_deg > 0) && sub->count("--tolerance") == 0)
      throw CLI::ValidationError("--tolerance", "required with --biarc, --lines and --seed-biarc");
  });
  return {sub, [opt] { return run_approx(*opt); }};
}

}  // namespace arcsweep::cli
