#pragma once
// A whole SVG scene through the approximation, and its `.curves` output.
#include <iosfwd>
#include <vector>

#include <arcsweep/approx/approximate.hpp>
#include <arcsweep/approx/svg.hpp>

namespace arcsweep::approx {

struct ApproxPath {
  std::vector<CurveRecord> records;  ///< closed cycles, in subpath order
  double measured_error = 0;         ///< largest measured Hausdorff distance of its curves (if measured)
};

struct SceneApprox {
  std::vector<ApproxPath> paths;  ///< one per scene path, same order
  ApproxStats stats;
  double max_error = 0;           ///< measured (measure.hpp), not the certifier's bound
  bool measured = false;
};

/// Approximates every path; with `measure`, also runs the independent checker on every curve.
Result<SceneApprox> approximate_scene(const Scene& scene, const ApproxOptions& options, bool measure);

/// `.curves` v1: the format's header, then per path a comment line
///   # path N <element> line L fill #rrggbb opacity O fill-rule R
/// followed by its records (write_curves' number format: bit-exact round trip).
void write_scene_curves(std::ostream& out, const Scene& scene, const SceneApprox& approx);

}  // namespace arcsweep::approx
