// Fuzz target: the `.curves` reader. Properties checked on every input:
//  * it returns (no crash, no hang, no sanitizer report);
//  * an accepted input writes back (write_curves) to text that reads as bit-identical records,
//    and count_curves() accounts for every record;
//  * a rejected input gives an error located as "<input>:LINE: message" with LINE >= 1 and a
//    non-empty, single-line message.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <string>
#include <variant>

#include <arcsweep/kernel/curves_io.hpp>

namespace {

[[noreturn]] void fail(const char* what, const std::string& detail) {
  std::fprintf(stderr, "fuzz_curves_parser: %s: %s\n", what, detail.c_str());
  std::abort();
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }
bool same_bits(arcsweep::Point a, arcsweep::Point b) { return same_bits(a.x, b.x) && same_bits(a.y, b.y); }

bool identical(const arcsweep::CurveRecord& r, const arcsweep::CurveRecord& s) {
  using namespace arcsweep;
  if (r.index() != s.index()) return false;
  if (const auto* a = std::get_if<Segment>(&r)) {
    const auto& b = std::get<Segment>(s);
    return same_bits(a->source, b.source) && same_bits(a->target, b.target);
  }
  if (const auto* a = std::get_if<ArcRecord>(&r)) {
    const auto& b = std::get<ArcRecord>(s);
    return same_bits(a->source, b.source) && same_bits(a->mid, b.mid) && same_bits(a->target, b.target);
  }
  const auto& a = std::get<CircleRecord>(r);
  const auto& b = std::get<CircleRecord>(s);
  return same_bits(a.centre, b.centre) && same_bits(a.radius, b.radius);
}

void check_error(const arcsweep::Error& e) {
  const std::string s = e.to_string();
  const std::string prefix = "<input>:";
  if (s.compare(0, prefix.size(), prefix) != 0) fail("error without \"<input>:\"", s);
  std::size_t i = prefix.size();
  long line = 0;
  while (i < s.size() && s[i] >= '0' && s[i] <= '9' && line < 1000000000L) line = line * 10 + (s[i++] - '0');
  if (line < 1 || line != e.line) fail("error without a line number >= 1", s);
  if (s.compare(i, 2, ": ") != 0 || i + 2 == s.size()) fail("error without \": message\"", s);
  for (const char c : s)
    if (c == '\n' || c == '\0') fail("error message is not one line", s);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  const auto r = arcsweep::read_curves(in, "<input>");
  if (!r) {
    check_error(r.error());
    return 0;
  }
  const auto& records = r->records;
  if (r->lines.size() != records.size()) fail("lines", "one line number per record expected");

  const arcsweep::CurveCounts n = arcsweep::count_curves(records);
  if (n.segments + n.arcs + n.circles + n.skipped != static_cast<long>(records.size()))
    fail("count_curves", "counts do not add up to the number of records");

  std::ostringstream out;
  arcsweep::write_curves(out, records);
  std::istringstream again(out.str());
  const auto back = arcsweep::read_curves(again, "<written>");
  if (!back) fail("written output does not read back", back.error().to_string());
  if (back->records.size() != records.size()) fail("round trip", "record count differs");
  for (std::size_t i = 0; i < records.size(); ++i)
    if (!identical(records[i], back->records[i])) fail("round trip", "record " + std::to_string(i) + " differs");
  return 0;
}
