#pragma once
// The seed study's own approximation rules, kept only to reproduce its comparisons (Thomas Germer,
// "Rendering of Vector Graphics on the GPU", Chapter 2): `arcsweep approx --angle-deg` and
// `--seed-biarc`, `arcsweep decompose --angle-deg`, the arc counts of its Figure 2.8 in the tests and
// bench/bench_approx. Neither promises a distance: for a tolerance that holds, use
// ApproxOptions::method (Method::Biarc or Method::Lines) and leave ApproxOptions::baseline alone.
//
//   AngleLines  segments until the tangent has turned by angle_deg (the study used 2 degrees);
//               no distance guarantee (measure it, approx/measure.hpp).
//   SeedBiarc   the study's Algorithm 1: the biarc joint nearest to B(1/2), the error sampled at
//               a few t, the curve split at the worst one; ApproxOptions::tolerance is its error
//               target, which the samples do not prove.
namespace arcsweep::approx::baselines {

enum class Rule {
  None,        ///< no baseline: ApproxOptions::method decides (the default)
  AngleLines,  ///< the study's angle rule for segments
  SeedBiarc,   ///< the study's Algorithm 1 for biarcs
};

/// Set as ApproxOptions::baseline; any rule but None replaces ApproxOptions::method.
struct Baseline {
  Rule rule = Rule::None;
  /// AngleLines: largest turn of the tangent along one segment, in degrees, in (0, 180].
  double angle_deg = 2.0;
};

}  // namespace arcsweep::approx::baselines
