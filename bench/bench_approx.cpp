// Cubics per second: certified biarcs and certified flattening at tolerance 0.1 and 0.01, the
// seed study's baselines (approx/baselines.hpp) for comparison, on the bundled SVGs (data/). Counters: cubics/s (items_per_second),
// output pieces per input cubic.
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include <arcsweep/approx/approximate.hpp>
#include <arcsweep/approx/svg.hpp>

using namespace arcsweep;
using namespace arcsweep::approx;

namespace {

std::vector<Cubic> cubics_of(const char* file) {
  auto scene = read_svg_file(std::string(ARCSWEEP_SOURCE_DIR) + "/data/" + file);
  std::vector<Cubic> out;
  if (!scene) return out;
  for (const auto& p : scene->paths)
    for (const auto& s : p.subpaths)
      for (const auto& pc : s.curves)
        if (pc.kind == CurveKind::Cubic || pc.kind == CurveKind::Quadratic) out.push_back(pc.cubic);
  return out;
}

ApproxOptions certified(Method m, double tol) {
  ApproxOptions o;
  o.method = m;
  o.tolerance = tol;
  return o;
}

/// One of the seed study's rules (approx/baselines.hpp), to compare with.
ApproxOptions baseline(baselines::Rule rule, double tol) {
  ApproxOptions o;
  o.baseline.rule = rule;
  o.tolerance = tol;
  return o;
}

void run(benchmark::State& state, const char* file, ApproxOptions o) {
  const std::vector<Cubic> cubics = cubics_of(file);
  if (cubics.empty()) {
    state.SkipWithError("no cubics (data file missing?)");
    return;
  }
  std::vector<CurveRecord> out;
  long pieces = 0;
  for (auto _ : state) {
    out.clear();
    ApproxStats st;
    for (const Cubic& c : cubics) approximate_cubic(c, o, out, st);
    benchmark::DoNotOptimize(out.data());
    pieces = long(out.size());
  }
  state.SetItemsProcessed(state.iterations() * long(cubics.size()));
  state.counters["cubics"] = double(cubics.size());
  state.counters["pieces"] = double(pieces);
}

}  // namespace

#define APPROX_BENCH(name, file, options) \
  BENCHMARK_CAPTURE(run, name, file, options)->Unit(benchmark::kMillisecond)

APPROX_BENCH(biarc_spiral_high_0.1, "spiral-high-winding.svg", certified(Method::Biarc, 0.1));
APPROX_BENCH(biarc_spiral_high_0.01, "spiral-high-winding.svg", certified(Method::Biarc, 0.01));
APPROX_BENCH(lines_spiral_high_0.1, "spiral-high-winding.svg", certified(Method::Lines, 0.1));
APPROX_BENCH(lines_spiral_high_0.01, "spiral-high-winding.svg", certified(Method::Lines, 0.01));
APPROX_BENCH(seed_biarc_spiral_high_0.1, "spiral-high-winding.svg", baseline(baselines::Rule::SeedBiarc, 0.1));
APPROX_BENCH(angle2_spiral_high, "spiral-high-winding.svg", baseline(baselines::Rule::AngleLines, 0.1));
APPROX_BENCH(biarc_tiger_0.1, "tiger.svg", certified(Method::Biarc, 0.1));
APPROX_BENCH(biarc_tiger_0.01, "tiger.svg", certified(Method::Biarc, 0.01));
APPROX_BENCH(lines_tiger_0.1, "tiger.svg", certified(Method::Lines, 0.1));
APPROX_BENCH(lines_tiger_0.01, "tiger.svg", certified(Method::Lines, 0.01));
APPROX_BENCH(seed_biarc_tiger_0.01, "tiger.svg", baseline(baselines::Rule::SeedBiarc, 0.01));

BENCHMARK_MAIN();
