// arcsweep check FILE.curves: parse a file, count its curves by kind.
#include <iostream>
#include <memory>
#include <string>

#include <arcsweep/kernel/curves_io.hpp>

#include "commands.hpp"
#include "progress.hpp"

namespace arcsweep::cli {
namespace {

struct CheckOptions {
  std::string file;
  bool json = false;
};

int run_check(const CheckOptions& opt) {
  Progress progress("check");
  const auto curves = read_curves_reporting(opt.file, progress);
  if (!curves) return report(curves.error());
  progress.done();
  const arcsweep::CurveCounts n = arcsweep::count_curves(curves->records);
  const auto records = static_cast<long>(curves->records.size());
  if (opt.json) {
    std::cout << "{\"file\": " << json_string(opt.file) << ", \"records\": " << records
              << ", \"segments\": " << n.segments << ", \"arcs\": " << n.arcs << ", \"circles\": " << n.circles
              << ", \"skipped\": " << n.skipped << "}\n";
  } else {
    std::cout << "file      " << opt.file << '\n'
              << "records   " << records << '\n'
              << "segments  " << n.segments << '\n'
              << "arcs      " << n.arcs << '\n'
              << "circles   " << n.circles << '\n'
              << "skipped   " << n.skipped << "  (zero-length segments, degenerate arcs, radius-0 circles)\n";
  }
  return kExitOk;
}

}  // namespace

Command add_check(CLI::App& app) {
  auto* sub = app.add_subcommand("check", "Read a .curves file, report its first error or count its curves");
  auto opt = std::make_shared<CheckOptions>();
  sub->add_option("FILE", opt->file, "input .curves file")->required();
  sub->add_flag("--json", opt->json, "print one JSON object instead of a table");
  add_output_flags(sub);
  return {sub, [opt] { return run_check(*opt); }};
}

}  // namespace arcsweep::cli
