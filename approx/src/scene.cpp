#include <arcsweep/approx/scene.hpp>

#include <algorithm>
#include <cstdint>
#include <ostream>
#include <sstream>
#include <string>

#include <arcsweep/approx/measure.hpp>
#include <arcsweep/kernel/curves_io.hpp>

namespace arcsweep::approx {

Result<SceneApprox> approximate_scene(const Scene& scene, const ApproxOptions& options, bool measure) {
  SceneApprox out;
  out.measured = measure;
  std::uint64_t total = 0, done = 0;  // input curves, for the progress
  for (const FilledPath& fp : scene.paths)
    for (const Subpath& s : fp.subpaths) total += s.curves.size();
  ProgressMeter meter(options.progress, "approx", total);
  for (const FilledPath& fp : scene.paths) {
    ApproxPath ap;
    if (auto e = check_options(fp.subpaths, options)) {
      e->line = fp.line;
      return *e;
    }
    for (const Subpath& s : fp.subpaths) {
      for (const PathCurve& p : s.curves) {
        const std::size_t first = ap.records.size();
        if (auto e = approximate_curve_limited(p, options, ap.records, out.stats)) {
          e->line = fp.line;
          return *e;
        }
        if (measure) {
          const std::vector<CurveRecord> mine(ap.records.begin() + std::ptrdiff_t(first), ap.records.end());
          ap.measured_error = std::max(ap.measured_error, measure_hausdorff(p, mine));
        }
        meter.update(++done);
      }
    }
    out.max_error = std::max(out.max_error, ap.measured_error);
    out.paths.push_back(std::move(ap));
  }
  meter.finish();
  return out;
}

void write_scene_curves(std::ostream& out, const Scene& scene, const SceneApprox& approx) {
  out << "# arcsweep curves v1\n";
  for (std::size_t i = 0; i < approx.paths.size() && i < scene.paths.size(); ++i) {
    const FilledPath& fp = scene.paths[i];
    out << "# path " << i << ' ' << fp.element << " line " << fp.line << " fill " << to_hex(fp.fill) << " opacity "
        << fp.opacity << " fill-rule " << fill_rule_name(fp.rule);
    if (!fp.id.empty()) out << " id " << fp.id;
    out << '\n';
    std::ostringstream body;
    write_curves(body, approx.paths[i].records);
    const std::string s = body.str();
    out << s.substr(s.find('\n') + 1);  // without write_curves' own header line
  }
}

}  // namespace arcsweep::approx
