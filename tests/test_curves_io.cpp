// The `.curves` v1 reader and writer (kernel/curves_io.hpp, docs/format.md).
#include <catch2/catch.hpp>

#include <cfloat>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <iterator>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <arcsweep/kernel/circle.hpp>
#include <arcsweep/kernel/curves_io.hpp>

using namespace arcsweep;
using namespace std::string_literals;

namespace {

Result<CurveFile> parse(const std::string& text, const std::string& name = "t.curves") {
  std::istringstream in(text);
  return read_curves(in, name);
}

std::uint64_t bits(double d) {
  std::uint64_t u;
  std::memcpy(&u, &d, sizeof u);
  return u;
}

double from_bits(std::uint64_t u) {
  double d;
  std::memcpy(&d, &u, sizeof d);
  return d;
}

/// All coordinates of a record, in file order.
std::vector<double> numbers(const CurveRecord& r) {
  if (const auto* s = std::get_if<Segment>(&r)) return {s->source.x, s->source.y, s->target.x, s->target.y};
  if (const auto* a = std::get_if<ArcRecord>(&r))
    return {a->source.x, a->source.y, a->mid.x, a->mid.y, a->target.x, a->target.y};
  const auto& c = std::get<CircleRecord>(r);
  return {c.centre.x, c.centre.y, c.radius};
}

/// Same kind and bit-identical numbers.
bool identical(const CurveRecord& a, const CurveRecord& b) {
  if (a.index() != b.index()) return false;
  const auto x = numbers(a), y = numbers(b);
  for (std::size_t i = 0; i < x.size(); ++i)
    if (bits(x[i]) != bits(y[i])) return false;
  return true;
}

double parse_one(const std::string& token) {
  const auto r = parse("C 0 0 " + token + "\n");
  INFO(token << " -> " << (r ? std::string("ok") : r.error().to_string()));
  REQUIRE(r.ok());
  REQUIRE(r->records.size() == 1);
  return std::get<CircleRecord>(r->records[0]).radius;
}

struct BadInput {
  std::string text;
  long line;
  Error::Kind kind;
  std::string says;  // a substring the message must contain
};

}  // namespace

TEST_CASE("curves: records of each kind, comments, blank lines, CRLF", "[curves_io]") {
  const std::string text =
      "# header comment\n"
      "\n"
      "S 0 0 1 0   # trailing comment\n"
      "   \t  \n"
      "A 1 0 1.5 0.5 1 1\r\n"
      "C\t-2.5\t3e2\t0.1\r\n"
      "#S 9 9 9 9 commented out\n"
      "S 1 1 0 0#comment right after a number\n"
      "\r\n"
      "S 0 0 0 0";  // no final newline
  const auto r = parse(text);
  INFO((r ? "" : r.error().to_string()));
  REQUIRE(r.ok());
  const auto& f = r.value();
  REQUIRE(f.records.size() == 5);
  CHECK(f.lines == std::vector<long>{3, 5, 6, 8, 10});

  const auto& s = std::get<Segment>(f.records[0]);
  CHECK(s.source == Point{0, 0});
  CHECK(s.target == Point{1, 0});
  const auto& a = std::get<ArcRecord>(f.records[1]);
  CHECK(a.source == Point{1, 0});
  CHECK(a.mid == Point{1.5, 0.5});
  CHECK(a.target == Point{1, 1});
  const auto& c = std::get<CircleRecord>(f.records[2]);
  CHECK(c.centre == Point{-2.5, 300});
  CHECK(bits(c.radius) == bits(0.1));
  CHECK(std::get<Segment>(f.records[4]).is_degenerate());
}

TEST_CASE("curves: empty and comment-only inputs have no records", "[curves_io]") {
  for (const std::string text : {"", "\n", "# only a comment", "\r\n\r\n", "  # x\n\t\n"}) {
    const auto r = parse(text);
    REQUIRE(r.ok());
    CHECK(r->records.empty());
    CHECK(r->lines.empty());
  }
}

TEST_CASE("curves: every error names file, line and what is wrong", "[curves_io]") {
  using K = Error::Kind;
  const std::string long_token(100, '7');
  const std::vector<BadInput> cases = {
      {"X 1 2\n", 1, K::Syntax, "unknown record tag \"X\" (expected S, A or C)"},
      {"S 0 0 1 1\ns 0 0 1 1\n", 2, K::Syntax, "case-sensitive"},
      {"SEG 0 0 1 1\n", 1, K::Syntax, "unknown record tag \"SEG\""},
      {"1 2 3\n", 1, K::Syntax, "unknown record tag \"1\""},
      {"S 0 0 1\n", 1, K::Syntax, "wrong number of fields for S (segment x0 y0 x1 y1): expected 4 numbers, got 3"},
      {"S 0 0 1 1 1\n", 1, K::Syntax, "expected 4 numbers, got 5"},
      {"S\n", 1, K::Syntax, "expected 4 numbers, got 0"},
      {"\n\nA 0 0 1 1\n", 3, K::Syntax, "wrong number of fields for A (arc x0 y0 xm ym x1 y1): expected 6 numbers, got 4"},
      {"C 0 0\n", 1, K::Syntax, "wrong number of fields for C (circle cx cy r): expected 3 numbers, got 2"},
      {"C 0 0 1 # 2\nC 0 0 1 2 # 3\n", 2, K::Syntax, "expected 3 numbers, got 4"},
      {"S 0 0 1 1x\n", 1, K::Syntax, "field y1 of S: \"1x\" is not a decimal number"},
      {"S 0 0 1,5 1\n", 1, K::Syntax, "field x1 of S: \"1,5\" is not a decimal number"},
      {"S . 0 1 1\n", 1, K::Syntax, "\".\" is not a decimal number"},
      {"S 1..2 0 1 1\n", 1, K::Syntax, "\"1..2\" is not a decimal number"},
      {"S 1e 0 1 1\n", 1, K::Syntax, "\"1e\" is not a decimal number"},
      {"S 1e+ 0 1 1\n", 1, K::Syntax, "\"1e+\" is not a decimal number"},
      {"S +-1 0 1 1\n", 1, K::Syntax, "\"+-1\" is not a decimal number"},
      {"S - 0 1 1\n", 1, K::Syntax, "\"-\" is not a decimal number"},
      {"S e5 0 1 1\n", 1, K::Syntax, "\"e5\" is not a decimal number"},
      {"S 0 0 1 infx\n", 1, K::Syntax, "\"infx\" is not a decimal number"},
      {"S 0 0 1 1_000\n", 1, K::Syntax, "\"1_000\" is not a decimal number"},
      {"S 0 0 1 \xff\n", 1, K::Syntax, "\"\\xff\" is not a decimal number"},
      {"S 0 0 1 " + long_token + "x\n", 1, K::Syntax,
       "\"" + std::string(40, '7') + "...\" is not a decimal number"},
      {"S 0x10 0 1 1\n", 1, K::Syntax, "field x0 of S: \"0x10\" is a hexadecimal number"},
      {"S -0X1p3 0 1 1\n", 1, K::Syntax, "hexadecimal"},
      {"S nan 0 1 1\n", 1, K::Value, "field x0 of S: \"nan\" is NaN"},
      {"S 0 -NaN 1 1\n", 1, K::Value, "field y0 of S: \"-NaN\" is NaN"},
      {"S 0 nan(0x7) 1 1\n", 1, K::Value, "is NaN"},
      {"A 0 0 1 1 2 inf\n", 1, K::Value, "field y1 of A: \"inf\" is infinity"},
      {"A 0 0 1 1 -Infinity 0\n", 1, K::Value, "field x1 of A: \"-Infinity\" is infinity"},
      {"C 1e400 0 1\n", 1, K::Value, "field cx of C: \"1e400\" is too large for a double (overflow)"},
      {"C 0 -1.7976931348623159e308 1\n", 1, K::Value, "overflow"},
      {"C 0 0 1e99999999999999999999999\n", 1, K::Value, "overflow"},
      {"C 0 0 -1\n", 1, K::Value, "negative circle radius \"-1\""},
      {"C 0 0 -5e-324\n", 1, K::Value, "negative circle radius"},
      {"S 0 0 1 1\nS 0\0 0 1 1\n"s, 2, K::Syntax, "NUL byte"},
      {"# comment with a NUL \0 byte\n"s, 1, K::Syntax, "NUL byte"},
      {"S 0 0 1 1\r\n\r\n# c\r\nS 0 0 1\r\n", 4, K::Syntax, "expected 4 numbers, got 3"},
      {"S 0 0 1 1\nX\nS 0 0 1\n", 2, K::Syntax, "unknown record tag"},  // the first error wins
  };
  for (const auto& c : cases) {
    INFO("input: " << c.text);
    const auto r = parse(c.text);
    REQUIRE_FALSE(r.ok());
    const Error& e = r.error();
    CHECK(e.file == "t.curves");
    CHECK(e.line == c.line);
    CHECK(e.kind == c.kind);
    CHECK_THAT(e.message, Catch::Contains(c.says));
    CHECK_THAT(e.to_string(), Catch::StartsWith("t.curves:" + std::to_string(c.line) + ": "));
    // The message is one printable line.
    for (const char ch : e.to_string()) CHECK((ch >= 0x20 && ch < 0x7f));
  }
}

TEST_CASE("curves: line length limit", "[curves_io]") {
  const std::string at_limit = "S 0 0 1 1" + std::string(kMaxCurvesLineLength - 9, ' ') + "\n";
  REQUIRE(at_limit.size() == kMaxCurvesLineLength + 1);
  const auto ok = parse(at_limit + at_limit);
  REQUIRE(ok.ok());
  CHECK(ok->records.size() == 2);

  const std::string over = "# " + std::string(kMaxCurvesLineLength, 'x') + "\n";
  const auto r = parse("S 0 0 1 1\n" + over);
  REQUIRE_FALSE(r.ok());
  CHECK(r.error().line == 2);
  CHECK(r.error().kind == Error::Kind::Syntax);
  CHECK_THAT(r.error().message, Catch::Contains("line longer than 1048576 bytes"));

  // The limit holds without a final newline too.
  const auto r2 = parse(std::string(kMaxCurvesLineLength + 1, ' '));
  REQUIRE_FALSE(r2.ok());
  CHECK(r2.error().line == 1);
}

TEST_CASE("curves: decimal numbers parse to the nearest double", "[curves_io]") {
  CHECK(bits(parse_one("0.1")) == bits(0.1));
  CHECK(bits(parse_one("1.")) == bits(1.0));
  CHECK(bits(parse_one(".5")) == bits(0.5));
  CHECK(bits(parse_one("+2")) == bits(2.0));
  CHECK(bits(parse_one("007")) == bits(7.0));
  CHECK(bits(parse_one("1E3")) == bits(1000.0));
  CHECK(bits(parse_one("1e+3")) == bits(1000.0));
  CHECK(bits(parse_one("25e-1")) == bits(2.5));
  CHECK(bits(parse_one("0")) == bits(0.0));
  CHECK(bits(parse_one("-0")) == bits(-0.0));  // -0 is not negative: a radius-0 circle
  CHECK(bits(parse_one("-0.0e7")) == bits(-0.0));
  CHECK(bits(parse_one("1.7976931348623157e308")) == bits(DBL_MAX));
  CHECK(bits(parse_one("1.7976931348623158e308")) == bits(DBL_MAX));  // rounds down to DBL_MAX
  CHECK(bits(parse_one("2.2250738585072014e-308")) == bits(DBL_MIN));
  CHECK(bits(parse_one("4.9406564584124654e-324")) == bits(std::numeric_limits<double>::denorm_min()));
  CHECK(bits(parse_one("3e-324")) == bits(std::numeric_limits<double>::denorm_min()));
  // Underflow is not an error: the nearest double of a tiny decimal is zero (of its sign).
  CHECK(bits(parse_one("2e-324")) == bits(0.0));
  CHECK(bits(parse_one("1e-400")) == bits(0.0));
  CHECK(bits(parse_one("0.000001e-99999999999999999999")) == bits(0.0));
  CHECK(bits(parse_one("1e0000000000000000000000000000000001")) == bits(10.0));
  CHECK(bits(parse_one("0.00000000000000000000000000000000000000000000000000000001e56")) == bits(1.0));
  // 2^53 + 1 is halfway between two doubles: ties to even.
  CHECK(bits(parse_one("9007199254740993")) == bits(9007199254740992.0));

  const auto neg = parse("S -1e-400 0 1 1\n");
  REQUIRE(neg.ok());
  CHECK(bits(std::get<Segment>(neg->records[0]).source.x) == bits(-0.0));
}

TEST_CASE("curves: the reader agrees with std::strtod on random decimals", "[curves_io]") {
  std::mt19937_64 rng(20240611);
  std::uniform_int_distribution<int> digit(0, 9), len(1, 25), exp(-340, 320), coin(0, 3);
  for (int i = 0; i < 20000; ++i) {
    std::string t;
    if (coin(rng) == 0) t += '-';
    const int n = len(rng), point = std::uniform_int_distribution<int>(0, n)(rng);
    for (int k = 0; k < n; ++k) {
      if (k == point && coin(rng) != 0) t += '.';
      t += static_cast<char>('0' + digit(rng));
    }
    if (coin(rng) != 0) t += "e" + std::to_string(exp(rng));
    const double expected = std::strtod(t.c_str(), nullptr);
    const auto r = parse("S " + t + " 0 0 0\n");
    INFO(t);
    if (std::isinf(expected)) {
      REQUIRE_FALSE(r.ok());
      CHECK_THAT(r.error().message, Catch::Contains("overflow"));
    } else {
      REQUIRE(r.ok());
      CHECK(bits(std::get<Segment>(r->records[0]).source.x) == bits(expected));
    }
  }
}

TEST_CASE("curves: write then read is bit-exact", "[curves_io]") {
  const double specials[] = {0.0,
                             -0.0,
                             0.1,
                             -0.1,
                             1.0 / 3,
                             std::nextafter(1.0, 2.0),
                             std::nextafter(1.0, 0.0),
                             1e22,
                             1e23,
                             9007199254740993.0,
                             DBL_MAX,
                             -DBL_MAX,
                             DBL_MIN,
                             -DBL_MIN,
                             std::numeric_limits<double>::denorm_min(),
                             -std::numeric_limits<double>::denorm_min(),
                             std::nextafter(DBL_MIN, 0.0),
                             123456789012345678.0,
                             5e-324 * 12345};
  std::mt19937_64 rng(7);
  std::uniform_int_distribution<std::size_t> pick(0, std::size(specials) - 1);
  // Doubles of every magnitude: random bit patterns (non-finite ones discarded) and specials.
  const auto any_double = [&]() {
    if (rng() % 4 == 0) return specials[pick(rng)];
    for (;;) {
      const double d = from_bits(rng());
      if (std::isfinite(d)) return d;
    }
  };

  std::vector<CurveRecord> records;
  for (const double d : specials) {
    records.emplace_back(Segment{{d, -d}, {d, 1}});
    records.emplace_back(CircleRecord{{d, d}, std::fabs(d)});
  }
  records.emplace_back(CircleRecord{{0, 0}, -0.0});  // -0 radius is allowed (not negative)
  for (int i = 0; i < 3000; ++i) {
    switch (i % 3) {
      case 0:
        records.emplace_back(Segment{{any_double(), any_double()}, {any_double(), any_double()}});
        break;
      case 1: {
        const ArcRecord a{{any_double(), any_double()}, {any_double(), any_double()}, {any_double(), any_double()}};
        records.emplace_back(a);
        break;
      }
      default:
        records.emplace_back(CircleRecord{{any_double(), any_double()}, std::fabs(any_double())});
    }
  }

  std::ostringstream out;
  write_curves(out, records);
  const auto back = parse(out.str(), "written");
  INFO((back ? "" : back.error().to_string()));
  REQUIRE(back.ok());
  REQUIRE(back->records.size() == records.size());
  std::size_t mismatches = 0;
  for (std::size_t i = 0; i < records.size(); ++i)
    if (!identical(records[i], back->records[i])) ++mismatches;
  CHECK(mismatches == 0);
  // The header comment is line 1; records follow one per line.
  CHECK(back->lines.front() == 2);
  CHECK(back->lines.back() == static_cast<long>(records.size()) + 1);

  // Writing is deterministic and idempotent.
  std::ostringstream again;
  write_curves(again, back->records);
  CHECK(again.str() == out.str());
}

TEST_CASE("curves: writer output format", "[curves_io]") {
  std::ostringstream out;
  write_curves(out, {Segment{{0, -0.0}, {0.1, 1e22}}, ArcRecord{{1, 0}, {0, 1}, {-1, 0}}, CircleRecord{{2.5, -3}, 5e-324}});
  CHECK(out.str() ==
        "# arcsweep curves v1\n"
        "S 0 -0 0.1 1e+22\n"
        "A 1 0 0 1 -1 0\n"
        "C 2.5 -3 5e-324\n");
}

TEST_CASE("curves: counts by kind", "[curves_io]") {
  const auto r = parse(
      "S 0 0 1 0\n"          // segment
      "S 2 2 2 2\n"          // zero-length: skipped
      "S 0 0 -0 0\n"         // zero-length (-0 == 0): skipped
      "A 1 0 0 1 -1 0\n"     // counterclockwise arc
      "A -1 0 0 1 1 0\n"     // clockwise arc
      "A 0 0 1 1 2 2\n"      // collinear, distinct ends: a segment
      "A 0 0 2 2 1 1\n"      // collinear, mid beyond the target: still the segment from first to last
      "A 0 0 0 0 1 1\n"      // mid on the start, distinct ends: collinear, so the segment
      "A 0 0 1 1 1 1\n"      // mid on the end: the segment too
      "A 0 0 -0 0 1 1\n"     // (-0 == 0: the mid point is the start)
      "A 0 0 1 1 0 0\n"      // ends coincide: degenerate, skipped
      "A 3 3 3 3 3 3\n"      // all three equal: degenerate, skipped
      "C 0 0 1\n"            // circle
      "C 5 5 0\n"            // radius 0: skipped
      "C 5 5 -0\n"           // radius -0: skipped
      "C 1e300 -1e300 1e-300\n");
  INFO((r ? "" : r.error().to_string()));
  REQUIRE(r.ok());
  const CurveCounts n = count_curves(r->records);
  CHECK(n.segments == 6);
  CHECK(n.arcs == 2);
  CHECK(n.circles == 2);
  CHECK(n.skipped == 6);
  CHECK(n.segments + n.arcs + n.circles + n.skipped == static_cast<long>(r->records.size()));

  const CurveCounts none = count_curves({});
  CHECK(none.segments + none.arcs + none.circles + none.skipped == 0);
}

TEST_CASE("curves: reading files", "[curves_io]") {
  const std::string sample = std::string(ARCSWEEP_SOURCE_DIR) + "/data/sample.curves";
  const auto r = read_curves_file(sample);
  INFO((r ? "" : r.error().to_string()));
  REQUIRE(r.ok());
  const CurveCounts n = count_curves(r->records);
  CHECK(r->records.size() == 15);
  CHECK(n.segments == 11);
  CHECK(n.arcs == 2);
  CHECK(n.circles == 1);
  CHECK(n.skipped == 1);

  const std::string bad = std::string(ARCSWEEP_SOURCE_DIR) + "/tests/data/bad_field_count.curves";
  const auto b = read_curves_file(bad);
  REQUIRE_FALSE(b.ok());
  CHECK(b.error().to_string().rfind(bad + ":4: wrong number of fields", 0) == 0);

  const std::string missing = std::string(ARCSWEEP_SOURCE_DIR) + "/tests/data/does-not-exist.curves";
  const auto m = read_curves_file(missing);
  REQUIRE_FALSE(m.ok());
  CHECK(m.error().kind == Error::Kind::Io);
  CHECK(m.error().line == 0);
  CHECK(m.error().to_string() == missing + ": cannot open file (No such file or directory)");

  const auto d = read_curves_file(std::string(ARCSWEEP_SOURCE_DIR) + "/data");
  REQUIRE_FALSE(d.ok());
  CHECK(d.error().kind == Error::Kind::Io);
  CHECK_THAT(d.error().message, Catch::Contains("directory"));
}
