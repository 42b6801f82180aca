#pragma once
// Reading and writing the `.curves` interchange format, v1 (docs/format.md; docs/design.md).
//
//     S x0 y0 x1 y1            line segment
//     A x0 y0 xm ym x1 y1      circular arc through three points
//     C cx cy r                full circle, counterclockwise
//
// The reader is the input boundary of the kernel: it checks every byte once and returns the first
// problem as an Error with file and line, so nothing behind it needs to re-check coordinates
// (all of them are finite doubles; circle radii are >= 0; no arc has its mid point on exactly one end).
// Degenerate records (zero-length segments, collinear arcs whose ends coincide, circles of radius 0)
// are valid input: they are kept in the file as written and counted by count_curves().
#include <cstddef>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include <arcsweep/kernel/error.hpp>
#include <arcsweep/kernel/point.hpp>

namespace arcsweep {

/// The records of one `.curves` file, in file order, as written (not yet classified).
struct CurveFile {
  std::vector<CurveRecord> records;
  std::vector<long> lines;  ///< 1-based source line of each record (same size as records)
};

/// Longest line the reader accepts, in bytes (without its line ending).
constexpr std::size_t kMaxCurvesLineLength = std::size_t{1} << 20;

/// Reads a `.curves` v1 stream. `name` is used as Error::file (e.g. the path, or "<input>").
/// Numbers are decimal (optional sign, digits with an optional point, optional exponent), parsed to
/// the nearest double exactly as std::strtod does in the "C" locale (independent of the global
/// locale); hexadecimal floats, "inf" and "nan" are rejected, as is a decimal beyond DBL_MAX
/// ("overflow"). A decimal too small for a double becomes the nearest double (0 or subnormal).
/// Returns the first error found: Syntax (unknown tag, wrong field count, a token that is not a
/// number, NUL byte, over-long line), Value (NaN, infinity, overflow, negative radius), Degenerate
/// (an arc whose mid point coincides with exactly one of its ends: no circle is determined), Io.
Result<CurveFile> read_curves(std::istream& in, const std::string& name);

/// Opens `path` (binary) and reads it; errors name `path` as their file.
Result<CurveFile> read_curves_file(const std::string& path);

/// Writes records in `.curves` v1, one per line, after a `# arcsweep curves v1` comment line.
/// Every number is printed in the shortest decimal form that reads back to the same double
/// (std::to_chars), so read_curves(write_curves(x)) gives bit-identical records, -0.0 included.
/// pre: every coordinate is finite (true of anything read_curves returned).
void write_curves(std::ostream& out, const std::vector<CurveRecord>& records);

/// The reader's checks for records that did not come through it (built in memory): every
/// coordinate finite, every circle radius finite and >= 0. The first problem as an Error (Value)
/// whose message names the record by its index ("record 3: ..."), or nullopt. build_arrangement and triangulate(records, ...) run it
/// on their input.
std::optional<Error> check_records(const std::vector<CurveRecord>& records);

/// How the records of a file classify (docs/design.md, "The `.curves` format"):
/// a segment with equal ends, an arc whose ends coincide (collinear), and a circle of radius 0 are
/// skipped; an arc whose three points are collinear with distinct ends counts as a segment.
struct CurveCounts {
  long segments = 0;
  long arcs = 0;
  long circles = 0;
  long skipped = 0;
};
CurveCounts count_curves(const std::vector<CurveRecord>& records);

}  // namespace arcsweep
