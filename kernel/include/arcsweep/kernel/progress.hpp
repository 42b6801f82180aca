#pragma once
// Progress of long calls (docs/library.md, "Progress"): an optional callback that the options of
// build_arrangement, decompose, triangulate(records, ...), approximate_scene / approximate_subpaths
// and render::prepare carry, for a caller's own progress bar or log lines.
//
//   ArrangementOptions o;
//   o.progress = [](const char* stage, double fraction) {
//     std::fprintf(stderr, "\r%s %3.0f%%", stage, 100 * fraction);
//   };
//   auto built = build_arrangement(records, o);
//
// The fractions come from the work itself (records cut into pieces, curve ends the sweep passed,
// vertices visited), never from a clock. Left empty (the default), a call pays one comparison
// per unit of work.
#include <cstdint>
#include <functional>

namespace arcsweep {

/// Receives the progress of a long call: the stage now running (a string literal naming it, such
/// as "sweep"; each call's stages are listed where its options are) and the fraction of that stage
/// done, in [0, 1]. A call's stages come one after another in their listed order (one may be left
/// out, such as "validate" when it is off); each stage begins with a call at exactly 0, its
/// fractions never decrease, and it ends with a call at exactly 1, unless the call fails in it
/// (an Error returned, or bad_alloc). In between it is called at most about a thousand times per
/// stage, on the caller's thread, from inside the work: keep it short, and do not throw from it.
using ProgressFn = std::function<void(const char* stage, double fraction)>;

/// One stage's side of a ProgressFn, as the library reports it (and as a caller may for its own
/// loops): `update(done)` with the units of work done so far (non-decreasing, out of `total`)
/// costs one comparison unless a report is due (every 1/1024 of the total or so, at most 1023
/// times; the fractions it reports stay below 1); the constructor reports 0 and finish() 1.
/// Inactive (no reports; update() a comparison that always fails) when the function is empty.
/// The meter keeps a pointer to `fn`, which must outlive it.
class ProgressMeter {
 public:
  ProgressMeter(const ProgressFn& fn, const char* stage, std::uint64_t total)
      : fn_(fn ? &fn : nullptr), stage_(stage), total_(total) {
    if (!fn_) return;
    step_ = total_ > 1024 ? (total_ - 1) / 1024 + 1 : 1;  // at most 1023 reports between 0 and 1
    next_ = step_;
    (*fn_)(stage_, 0.0);
  }
  ProgressMeter(const ProgressMeter&) = delete;
  ProgressMeter& operator=(const ProgressMeter&) = delete;

  bool active() const { return fn_ != nullptr; }
  void update(std::uint64_t done) {
    if (done >= next_) report(done);
  }
  /// Reports 1 (once; later calls do nothing).
  void finish() {
    if (!fn_ || finished_) return;
    finished_ = true;
    next_ = kNever;
    (*fn_)(stage_, 1.0);
  }

 private:
  static constexpr std::uint64_t kNever = ~std::uint64_t{0};
  void report(std::uint64_t done) {
    // 1 is finish()'s alone: a stage's last part (after its counted loop) may still be running.
    if (done >= total_) {
      next_ = kNever;
      return;
    }
    next_ = done + step_;
    (*fn_)(stage_, static_cast<double>(done) / static_cast<double>(total_));
  }
  const ProgressFn* fn_;
  const char* stage_;
  std::uint64_t total_;
  std::uint64_t step_ = 1;
  std::uint64_t next_ = kNever;
  bool finished_ = false;
};

}  // namespace arcsweep
