#pragma once
// Shared by the subcommands of the arcsweep tool. Each subcommand lives in tools/cmd_<name>.cpp and
// exposes `Command add_<name>(CLI::App&)`: it declares its options on a CLI11 sub-app and returns
// the function that runs it once the command line has been parsed.
//
// Exit codes: 0 success, 1 bad input or failed work (one line "arcsweep: FILE:LINE: what" on
// stderr), 2 bad usage (CLI11's message on stderr).
#include <functional>
#include <ostream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include <arcsweep/approx/approximate.hpp>
#include <arcsweep/arrangement/region.hpp>
#include <arcsweep/arrangement/snap.hpp>
#include <arcsweep/kernel/error.hpp>

namespace arcsweep::cli {

constexpr int kExitOk = 0;
constexpr int kExitFailure = 1;
constexpr int kExitUsage = 2;

/// A subcommand: its CLI11 sub-app and what runs it (after parsing filled its options).
struct Command {
  CLI::App* app = nullptr;
  std::function<int()> run;
};

/// The one way the tool reports a failure: "arcsweep: FILE:LINE: what" on stderr; returns 1.
int report(const Error& e);
/// A JSON string literal (quotes, backslashes and control characters escaped).
std::string json_string(const std::string& s);
/// A double as JSON: shortest round-trip form; non-finite values become null.
std::string json_number(double v);
/// An area as JSON: a number, or the string "overflow" ("-overflow") beyond the largest double
/// (the library's +-infinity), so that null keeps meaning "no area" (curves not closed).
std::string json_area(double v);
/// The process's peak resident memory so far, in MiB (getrusage), for --json.
double peak_rss_mb();
/// An outline drawn under a region in write_region's SVG: cycles and a stroke colour.
struct Outline {
  const std::vector<RegionCycle>* cycles;
  const char* colour;
};
/// Writes a region's boundary to `path`: `.svg` (the region filled in its own box over the
/// outlines; y up as in .curves when flip_y, else SVG document coordinates as read from an .svg),
/// else `.curves` (after a `# comment` line). Returns 0, or reports an Io error (1).
int write_region(const std::string& path, const std::vector<RegionCycle>& cycles, const std::string& comment,
                 const std::vector<Outline>& outlines = {}, bool flip_y = true);
/// The same for a snap-rounded boundary (segments between grid points).
int write_region(const std::string& path, const SnappedRegion& snapped, const std::string& comment,
                 const std::vector<Outline>& outlines = {}, bool flip_y = true);
/// Writes `path` with what body puts into it. Returns 0, or reports an Io error (1): the file
/// cannot be opened, or writing failed.
int write_text_file(const std::string& path, const std::function<void(std::ostream&)>& body);
/// An option's check: a positive finite number ("must be a positive finite number, not 0").
CLI::Validator positive_finite();
/// Whether a path ends in ".svg" (any case).
bool has_svg_extension(const std::string& path);
/// A double with `digits` digits after the point, for tables.
std::string fixed(double v, int digits);

/// The approximation a subcommand's method flags select: --lines, --angle-deg A, --seed-biarc, or
/// biarcs when none is given; `name` gets the method's name for the output. The angle rule needs
/// no tolerance (one is set so that the options validate); the others are checked downstream.
approx::ApproxOptions approx_options(bool lines, double angle_deg, bool seed, double tolerance,
                                     const char** name = nullptr);

/// Warns on stderr (unless --quiet) when the approximation of `file` emitted pieces without a proof of the tolerance
/// (ApproxStats::uncertified; none in any test or bundled file), so that it never passes unseen.
void warn_uncertified(const std::string& file, const approx::ApproxStats& stats);

Command add_check(CLI::App& app);      // tools/cmd_check.cpp
Command add_approx(CLI::App& app);     // tools/cmd_approx.cpp
Command add_arrange(CLI::App& app);    // tools/cmd_arrange.cpp
Command add_decompose(CLI::App& app);  // tools/cmd_decompose.cpp
Command add_render(CLI::App& app);     // tools/cmd_render.cpp
Command add_demo(CLI::App& app);       // tools/cmd_demo.cpp
Command add_bench(CLI::App& app);      // tools/cmd_bench.cpp
Command add_boolean(CLI::App& app);    // tools/cmd_boolean.cpp

}  // namespace arcsweep::cli
