#pragma once
// Curves -> circular arcs and line segments with a guaranteed tolerance (docs/approx.md).
//
//   Biarc       cubics/quadratics/elliptical arcs -> G1 chains of arcs (and segments where a curve is
//               straight); circular arcs and circles are passed on exactly. Guarantee: the two-sided
//               Hausdorff distance between every input curve and its output chain is <= tolerance.
//   Lines       everything -> line segments, same guarantee, near-minimal count (greedy longest
//               certified segment).
//
// The seed study's two rules without a guarantee, kept to compare against, are apart in
// approx/baselines.hpp (ApproxOptions::baseline).
//
// Every chain starts at its curve's `from` and ends at its `to`, bit for bit, and consecutive
// records share their joint as the same double point, so closed subpaths stay closed exactly.
#include <array>
#include <cstddef>
#include <optional>
#include <vector>

#include <arcsweep/approx/baselines.hpp>
#include <arcsweep/approx/geometry.hpp>
#include <arcsweep/approx/path.hpp>
#include <arcsweep/kernel/error.hpp>
#include <arcsweep/kernel/point.hpp>
#include <arcsweep/kernel/progress.hpp>

namespace arcsweep::approx {

/// The two certified approximations (see the top of this file).
enum class Method { Biarc, Lines };

struct ApproxOptions {
  Method method = Method::Biarc;
  /// Guaranteed two-sided Hausdorff bound, in document units (Biarc, Lines); the error target of
  /// the SeedBiarc baseline. Must be > 0 and at least 1e-10 times the largest coordinate (double
  /// precision).
  double tolerance = 0.1;
  /// One of the seed study's rules instead of `method`, to compare against (baselines.hpp); none
  /// by default.
  baselines::Baseline baseline;
  /// Split cubics at inflections before fitting (the seed study's advice; off fits S-biarcs).
  bool split_inflections = true;
  /// Progress (kernel/progress.hpp) of approximate_scene and approximate_subpaths: one stage,
  /// "approx", by input curve (PathCurve) done, over all paths; with approximate_scene's
  /// `measure`, the measurement of each curve is part of it. Empty (the default): no reports.
  ProgressFn progress;
};

/// What one run produced, summed over curves.
struct ApproxStats {
  long arcs = 0;
  long segments = 0;
  long circles = 0;
  /// Pieces emitted without a proof (a sub-curve so small that no fit could be certified; its
  /// chord is emitted). Zero in every test; reported so that it can never pass unnoticed.
  long uncertified = 0;
  /// Segments placed where no G1 biarc could be certified however short (next to cusps and other
  /// points where the curve's tangent is not what the biarc needs); they keep the tolerance but
  /// make a corner.
  long corners = 0;
  /// Fits the double filter accepted and the interval proof refused (they are not used; the
  /// greedy tries a shorter piece).
  long proof_rejects = 0;
  /// Largest error bound the certifier proved (<= tolerance for Biarc and Lines).
  double max_bound = 0;
  long fits_tried = 0;   ///< candidate fits built (for the benchmark and the docs)
  long certify_nodes = 0;  ///< parameter intervals the certifier examined
  std::array<long, 6> input{};  ///< input curves by CurveKind
};

/// Appends the records approximating one curve of a subpath to `out`.
/// pre: options.tolerance > 0 (checked by approximate_subpaths).
void approximate_curve(const PathCurve& curve, const ApproxOptions& options, std::vector<CurveRecord>& out,
                       ApproxStats& stats);

/// A cubic alone (from c.p[0] to c.p[3]).
void approximate_cubic(const Cubic& c, const ApproxOptions& options, std::vector<CurveRecord>& out,
                       ApproxStats& stats);

/// Work allowed per input curve (candidate fits, ellipse spans, 64 segments = 1) before the
/// approximation gives up with an error instead of running unboundedly on pathological input.
constexpr long kWorkPerCurve = 200000;
/// approximate_curve under that budget: an Error when it is exhausted (out is then incomplete).
std::optional<Error> approximate_curve_limited(const PathCurve& curve, const ApproxOptions& options, std::vector<CurveRecord>& out,
                                               ApproxStats& stats);
/// The largest coordinate magnitude the curves can reach (control points, circles, ellipses).
double extent(const std::vector<Subpath>& subpaths);
/// The checks of approximate_subpaths alone: nullopt if the options suit these subpaths.
std::optional<Error> check_options(const std::vector<Subpath>& subpaths, const ApproxOptions& options);

/// All subpaths of one path, in order; checks the tolerance against the coordinates' magnitude.
/// Returns Error{Value} for a tolerance that is not a positive finite number or is too small for
/// double coordinates of that size.
Result<std::vector<CurveRecord>> approximate_subpaths(const std::vector<Subpath>& subpaths, const ApproxOptions& options,
                                                      ApproxStats& stats);

/// The certifier on its own (for tests and docs): a proven upper bound on the two-sided Hausdorff
/// distance between the cubic `c` and the chain of records (segments and arcs of sweep < 180
/// degrees, consecutive, chain[0] starting at c.p[0] and the last ending at c.p[3]), or +infinity
/// if it cannot prove any bound <= `limit` (limit > 0). Only chains of one or two records.
double certified_distance(const Cubic& c, const std::vector<CurveRecord>& chain, double limit);

}  // namespace arcsweep::approx
