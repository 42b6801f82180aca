#pragma once
// What the tool prints on stderr besides its errors: warnings and progress, as --quiet and
// --progress ask (every subcommand has both; docs/design.md, "Command-line tool").
//
//   * stderr a terminal, no flag: a progress bar, one line redrawn with '\r' ("arcsweep: arrange:
//     sweep [######      ]  48%  2.1 s"), shown only once the command has run for half a second
//     (so quick runs print nothing) and cleared before results, warnings and errors are printed;
//   * --progress: plain lines instead, for logs, whatever stderr is: "arcsweep: arrange: sweep 40%
//     (1.2 s)", a line each time a stage passes a whole 10 % step (the same lines on every run of
//     the same input, at most 11 a stage), and its 100 % line always;
//   * stderr not a terminal, no flag: no progress at all;
//   * --quiet: no warnings and no bar (the lines of an explicit --progress stay); errors and exit
//     codes are unchanged.
// Never anything on stdout. The fractions come from the library's ProgressFn (kernel/progress.hpp)
// or from the subcommand's own loops, never from a timer.
#include <chrono>
#include <cstdint>
#include <string>

#include <CLI/CLI.hpp>

#include <arcsweep/approx/scene.hpp>
#include <arcsweep/approx/svg.hpp>
#include <arcsweep/kernel/curves_io.hpp>
#include <arcsweep/kernel/progress.hpp>

namespace arcsweep::cli {

/// Adds --progress and --quiet to a subcommand (their values are the process's: one subcommand
/// runs).
void add_output_flags(CLI::App* sub);

/// "arcsweep: warning: TEXT" on stderr, unless --quiet (a progress bar is cleared first).
void warn(const std::string& text);

/// Clears the progress bar if one is drawn (before anything else is written to stderr or stdout).
void clear_progress();

/// The progress of one subcommand run. One at a time; make it at the start of the run.
class Progress {
 public:
  explicit Progress(std::string command);
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  /// Whether anything is shown (bar or lines); when not, fn() is empty and the library reports
  /// nothing.
  bool active() const { return mode_ != Mode::Off; }
  /// The callback for the library's options (empty when !active()).
  const ProgressFn& fn() const { return fn_; }
  /// The same with each stage renamed to `stage` (a string literal), for a second call of the
  /// same work under another name.
  ProgressFn renamed(const char* stage);
  /// What the work reports: stage `stage` (a string literal) is `fraction` done. A stage starts
  /// again after it reached 1.
  void update(const char* stage, double fraction);
  /// A word or two shown after the percentage (bench: the measurement running), until changed.
  void set_detail(std::string detail);
  /// No more progress: the bar is cleared (results follow).
  void done();

 private:
  friend void clear_progress();
  enum class Mode { Off, Bar, Lines };
  void draw_bar(double seconds);
  void clear_bar();
  void line(int percent, double seconds);
  double seconds() const;

  std::string command_;
  Mode mode_ = Mode::Off;
  ProgressFn fn_;
  std::chrono::steady_clock::time_point start_;
  std::string stage_, detail_;
  double fraction_ = 0;
  bool stage_ended_ = true;
  int step_ = 0;                  // Lines: the last 10 % step printed in this stage
  double last_draw_ = -1;         // Bar: when it was last drawn (seconds since start)
  std::size_t drawn_ = 0;         // Bar: the length of the line on the terminal (0: none)
};

/// read_curves_file with the stage "read" (bytes read, out of the file's size) reported to
/// `progress`. The same records and the same errors.
Result<CurveFile> read_curves_reporting(const std::string& path, Progress& progress);
/// read_svg_file within the stage "read" (its start and its end only: the XML is parsed whole).
Result<approx::Scene> read_svg_reporting(const std::string& path, Progress& progress);

/// An SVG file's filled paths and their approximation.
struct SvgApproximation {
  approx::Scene scene;
  approx::SceneApprox result;
  double approx_ms = 0;  ///< the approximation's wall time
};
/// Reads an SVG file (its warnings printed), approximates it under `options` (progress reported
/// to `progress`; `measure` as approximate_scene's) and warns about uncertified pieces; an error
/// names the file. What approx, decompose and boolean do with an .svg input.
Result<SvgApproximation> approximate_svg(const std::string& path, approx::ApproxOptions options, bool measure,
                                         Progress& progress);

}  // namespace arcsweep::cli
