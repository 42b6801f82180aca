// `.curves` v1 reader and writer. The format is documented in docs/format.md; the reader here is
// the reference for it. Every byte sequence either reads or gives one Error with a line number.
#include <arcsweep/kernel/curves_io.hpp>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <charconv>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <istream>
#include <optional>
#include <ostream>
#include <string_view>
#include <system_error>
#include <type_traits>
#include <variant>

#include <arcsweep/kernel/circle.hpp>

namespace arcsweep {
namespace {

/// How much of an offending token an error message quotes.
constexpr std::size_t kQuoteMax = 40;
/// The reader pulls the stream in chunks of this size.
constexpr std::size_t kChunk = std::size_t{1} << 16;

bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }
bool is_digit(char c) { return c >= '0' && c <= '9'; }
char lower(char c) { return (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c; }

bool starts_with_nocase(std::string_view s, std::string_view prefix) {
  if (s.size() < prefix.size()) return false;
  for (std::size_t i = 0; i < prefix.size(); ++i)
    if (lower(s[i]) != prefix[i]) return false;
  return true;
}
bool equals_nocase(std::string_view s, std::string_view word) {
  return s.size() == word.size() && starts_with_nocase(s, word);
}

/// The token in double quotes, at most kQuoteMax bytes of it, with every byte that is not
/// printable ASCII escaped as \xNN, so that an error message is always one printable line.
std::string quote(std::string_view token) {
  static const char* const hex = "0123456789abcdef";
  std::string q = "\"";
  const std::size_t n = std::min(token.size(), kQuoteMax);
  for (std::size_t i = 0; i < n; ++i) {
    const auto c = static_cast<unsigned char>(token[i]);
    if (c == '"' || c == '\\') {
      q += '\\';
      q += static_cast<char>(c);
    } else if (c >= 0x20 && c < 0x7f) {
      q += static_cast<char>(c);
    } else {
      q += "\\x";
      q += hex[c >> 4];
      q += hex[c & 15];
    }
  }
  if (token.size() > kQuoteMax) q += "...";
  q += '"';
  return q;
}

enum class NumberStatus { Ok, NotNumber, Hex, Infinite, NaN, Overflow };

/// Parses a whole token as a decimal number:
///     [+-]? ( digits [ "." digits? ] | "." digits ) ( [eE] [+-]? digits )?
/// which is what std::strtod accepts as a decimal in the "C" locale. std::from_chars does the
/// conversion: it rounds to nearest exactly like strtod, but never looks at the global locale.
NumberStatus parse_number(std::string_view t, double& out) {
  std::size_t i = 0;
  const std::size_t n = t.size();
  bool negative = false;
  if (i < n && (t[i] == '+' || t[i] == '-')) negative = t[i++] == '-';
  const std::string_view body = t.substr(i);
  // What strtod would also accept as a whole token, but we reject with a precise message.
  if (equals_nocase(body, "inf") || equals_nocase(body, "infinity")) return NumberStatus::Infinite;
  if (equals_nocase(body, "nan") || (starts_with_nocase(body, "nan(") && body.back() == ')'))
    return NumberStatus::NaN;
  if (starts_with_nocase(body, "0x")) return NumberStatus::Hex;

  const std::size_t int_begin = i;
  while (i < n && is_digit(t[i])) ++i;
  const std::size_t int_digits = i - int_begin;
  std::size_t frac_begin = i, frac_digits = 0;
  if (i < n && t[i] == '.') {
    frac_begin = ++i;
    while (i < n && is_digit(t[i])) ++i;
    frac_digits = i - frac_begin;
  }
  if (int_digits + frac_digits == 0) return NumberStatus::NotNumber;
  long exponent = 0;  // saturated: only its sign matters once it is huge
  if (i < n && (t[i] == 'e' || t[i] == 'E')) {
    ++i;
    bool exp_negative = false;
    if (i < n && (t[i] == '+' || t[i] == '-')) exp_negative = t[i++] == '-';
    const std::size_t exp_begin = i;
    while (i < n && is_digit(t[i])) {
      if (exponent < 1000000000L) exponent = exponent * 10 + (t[i] - '0');
      ++i;
    }
    if (i == exp_begin) return NumberStatus::NotNumber;
    if (exp_negative) exponent = -exponent;
  }
  if (i != n) return NumberStatus::NotNumber;

  // from_chars takes no leading '+'.
  const char* first = t.data() + (t[0] == '+' ? 1 : 0);
  const char* last = t.data() + n;
  double v = 0;
  const auto r = std::from_chars(first, last, v, std::chars_format::general);
  if (r.ec == std::errc() && r.ptr == last) {
    out = v;
    return NumberStatus::Ok;
  }
  if (r.ec != std::errc::result_out_of_range || r.ptr != last) return NumberStatus::NotNumber;

  // Out of range: too large (overflow, an error) or too small (underflow: the nearest double is
  // a zero of the same sign, which is the value strtod returns too). Decide by the decimal
  // exponent of the leading non-zero digit: every decimal with a positive one is below DBL_MAX
  // unless it overflows, every one with a non-positive one is above DBL_TRUE_MIN unless it
  // underflows.
  long lead = -1;  // index of the first non-zero digit in int digits followed by frac digits
  for (std::size_t k = 0; k < int_digits + frac_digits; ++k) {
    const char c = k < int_digits ? t[int_begin + k] : t[frac_begin + (k - int_digits)];
    if (c != '0') {
      lead = static_cast<long>(k);
      break;
    }
  }
  if (lead < 0) {  // cannot happen (zero is in range), but stay total
    out = negative ? -0.0 : 0.0;
    return NumberStatus::Ok;
  }
  const long scientific = exponent + static_cast<long>(int_digits) - 1 - lead;
  if (scientific > 0) return NumberStatus::Overflow;
  out = negative ? -0.0 : 0.0;
  return NumberStatus::Ok;
}

struct RecordShape {
  char tag;
  const char* what;
  std::array<const char*, 6> fields;
  std::size_t count;
};
constexpr RecordShape kShapes[] = {
    {'S', "segment", {"x0", "y0", "x1", "y1", "", ""}, 4},
    {'A', "arc", {"x0", "y0", "xm", "ym", "x1", "y1"}, 6},
    {'C', "circle", {"cx", "cy", "r", "", "", ""}, 3},
};

/// Parses the lines of one stream; keeps the first error.
class Parser {
 public:
  explicit Parser(const std::string& name) : name_(name) {}

  /// Parses one line (without its '\n'). Returns false on error (then error() is set).
  bool line(std::string_view text, long lineno);
  Error error(Error::Kind kind, std::string message, long lineno) const {
    return Error{kind, std::move(message), name_, lineno};
  }
  const std::optional<Error>& failure() const { return failure_; }
  CurveFile& file() { return file_; }

 private:
  bool fail(Error::Kind kind, std::string message, long lineno) {
    failure_ = error(kind, std::move(message), lineno);
    return false;
  }

  const std::string& name_;
  CurveFile file_;
  std::optional<Error> failure_;
};

bool Parser::line(std::string_view text, long lineno) {
  if (const auto hash = text.find('#'); hash != std::string_view::npos) text = text.substr(0, hash);

  // Split on blanks; keep the first 7 tokens (tag + 6 numbers at most), count the rest.
  std::array<std::string_view, 7> tok;
  std::size_t ntok = 0;
  for (std::size_t i = 0; i < text.size();) {
    while (i < text.size() && is_blank(text[i])) ++i;
    if (i == text.size()) break;
    const std::size_t b = i;
    while (i < text.size() && !is_blank(text[i])) ++i;
    if (ntok < tok.size()) tok[ntok] = text.substr(b, i - b);
    ++ntok;
  }
  if (ntok == 0) return true;  // blank or comment-only line

  const RecordShape* shape = nullptr;
  if (tok[0].size() == 1)
    for (const auto& s : kShapes)
      if (tok[0][0] == s.tag) shape = &s;
  if (!shape) {
    std::string msg = "unknown record tag " + quote(tok[0]) + " (expected S, A or C";
    if (tok[0].size() == 1 && (tok[0][0] == 's' || tok[0][0] == 'a' || tok[0][0] == 'c'))
      msg += "; tags are case-sensitive";
    return fail(Error::Kind::Syntax, msg + ")", lineno);
  }
  const std::size_t got = ntok - 1;
  if (got != shape->count) {
    std::string fields;
    for (std::size_t k = 0; k < shape->count; ++k) fields += std::string(k ? " " : "") + shape->fields[k];
    return fail(Error::Kind::Syntax,
                std::string("wrong number of fields for ") + shape->tag + " (" + shape->what + " " + fields +
                    "): expected " + std::to_string(shape->count) + " numbers, got " + std::to_string(got),
                lineno);
  }

  std::array<double, 6> v{};
  for (std::size_t k = 0; k < shape->count; ++k) {
    const std::string_view t = tok[k + 1];
    const NumberStatus status = parse_number(t, v[k]);
    if (status == NumberStatus::Ok) continue;
    const std::string where = std::string("field ") + shape->fields[k] + " of " + shape->tag + ": " + quote(t);
    switch (status) {
      case NumberStatus::Ok:
        break;
      case NumberStatus::NotNumber:
        return fail(Error::Kind::Syntax, where + " is not a decimal number", lineno);
      case NumberStatus::Hex:
        return fail(Error::Kind::Syntax, where + " is a hexadecimal number; only decimal numbers are accepted",
                    lineno);
      case NumberStatus::Infinite:
        return fail(Error::Kind::Value, where + " is infinity; coordinates must be finite", lineno);
      case NumberStatus::NaN:
        return fail(Error::Kind::Value, where + " is NaN; coordinates must be finite numbers", lineno);
      case NumberStatus::Overflow:
        return fail(Error::Kind::Value, where + " is too large for a double (overflow)", lineno);
    }
  }

  switch (shape->tag) {
    case 'S':
      file_.records.emplace_back(Segment{{v[0], v[1]}, {v[2], v[3]}});
      break;
    case 'A': {
      const ArcRecord a{{v[0], v[1]}, {v[2], v[3]}, {v[4], v[5]}};
      file_.records.emplace_back(a);
      break;
    }
    default: {  // 'C'
      if (v[2] < 0)
        return fail(Error::Kind::Value, "negative circle radius " + quote(tok[3]), lineno);
      file_.records.emplace_back(CircleRecord{{v[0], v[1]}, v[2]});
      break;
    }
  }
  file_.lines.push_back(lineno);
  return true;
}

void put_number(std::ostream& out, double d) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, d);  // shortest round-trip form
  out.put(' ');
  out.write(buf, r.ptr - buf);
}

}  // namespace

Result<CurveFile> read_curves(std::istream& in, const std::string& name) {
  Parser parser(name);
  std::string chunk(kChunk, '\0');
  std::string line;  // the line being assembled across chunks
  long lineno = 1;
  const auto nul_error = [&] {
    return parser.error(Error::Kind::Syntax, "NUL byte in line (a .curves file is text)", lineno);
  };
  const auto long_error = [&] {
    return parser.error(Error::Kind::Syntax,
                        "line longer than " + std::to_string(kMaxCurvesLineLength) + " bytes", lineno);
  };
  for (;;) {
    in.read(&chunk[0], static_cast<std::streamsize>(chunk.size()));
    const auto got = static_cast<std::size_t>(in.gcount());
    if (in.bad()) return parser.error(Error::Kind::Io, "read error", lineno);
    std::size_t pos = 0;
    while (pos < got) {
      const char* begin = chunk.data() + pos;
      const auto* nl = static_cast<const char*>(std::memchr(begin, '\n', got - pos));
      const std::size_t len = nl ? static_cast<std::size_t>(nl - begin) : got - pos;
      if (std::memchr(begin, '\0', len)) return nul_error();
      if (line.size() + len > kMaxCurvesLineLength) return long_error();
      line.append(begin, len);
      pos += len;
      if (!nl) break;
      ++pos;  // the '\n'
      if (!parser.line(line, lineno)) return *parser.failure();
      line.clear();
      ++lineno;
    }
    if (got < chunk.size()) break;  // end of stream
  }
  if (!line.empty() && !parser.line(line, lineno)) return *parser.failure();
  return std::move(parser.file());
}

Result<CurveFile> read_curves_file(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    return Error{Error::Kind::Io, "cannot read: is a directory", path, 0};
  errno = 0;
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    const int err = errno;
    std::string why = err ? std::strerror(err) : "unknown error";
    return Error{Error::Kind::Io, "cannot open file (" + why + ")", path, 0};
  }
  return read_curves(in, path);
}

void write_curves(std::ostream& out, const std::vector<CurveRecord>& records) {
  out << "# arcsweep curves v1\n";
  for (const auto& r : records) {
    std::visit(
        [&](const auto& c) {
          using T = std::decay_t<decltype(c)>;
          if constexpr (std::is_same_v<T, Segment>) {
            out.put('S');
            for (double d : {c.source.x, c.source.y, c.target.x, c.target.y}) put_number(out, d);
          } else if constexpr (std::is_same_v<T, ArcRecord>) {
            out.put('A');
            for (double d : {c.source.x, c.source.y, c.mid.x, c.mid.y, c.target.x, c.target.y}) put_number(out, d);
          } else {
            out.put('C');
            for (double d : {c.centre.x, c.centre.y, c.radius}) put_number(out, d);
          }
        },
        r);
    out.put('\n');
  }
}

CurveCounts count_curves(const std::vector<CurveRecord>& records) {
  CurveCounts n;
  for (const auto& r : records) {
    if (const auto* s = std::get_if<Segment>(&r)) {
      ++(s->is_degenerate() ? n.skipped : n.segments);
    } else if (const auto* a = std::get_if<ArcRecord>(&r)) {
      switch (classify(*a)) {
        case ArcKind::Arc:
          ++n.arcs;
          break;
        case ArcKind::Segment:
          ++n.segments;
          break;
        case ArcKind::Degenerate:
          ++n.skipped;
          break;
      }
    } else {
      const auto& c = std::get<CircleRecord>(r);
      ++(c.radius == 0 ? n.skipped : n.circles);
    }
  }
  return n;
}

std::optional<Error> check_records(const std::vector<CurveRecord>& records) {
  const auto bad = [](std::size_t i, const char* what, const char* field, double v) {
    return Error{Error::Kind::Value, "record " + std::to_string(i) + ": " + what + " " + field + " is " +
                                         (std::isnan(v) ? "NaN" : v > 0 ? "infinity" : "-infinity") + "; coordinates must be finite",
                 "", 0};
  };
  for (std::size_t i = 0; i < records.size(); ++i) {
    const CurveRecord& r = records[i];
    if (const auto* s = std::get_if<Segment>(&r)) {
      const double v[4] = {s->source.x, s->source.y, s->target.x, s->target.y};
      const char* names[4] = {"x0", "y0", "x1", "y1"};
      for (int k = 0; k < 4; ++k)
        if (!std::isfinite(v[k])) return bad(i, "segment", names[k], v[k]);
    } else if (const auto* a = std::get_if<ArcRecord>(&r)) {
      const double v[6] = {a->source.x, a->source.y, a->mid.x, a->mid.y, a->target.x, a->target.y};
      const char* names[6] = {"x0", "y0", "xm", "ym", "x1", "y1"};
      for (int k = 0; k < 6; ++k)
        if (!std::isfinite(v[k])) return bad(i, "arc", names[k], v[k]);
    } else {
      const auto& c = std::get<CircleRecord>(r);
      if (!std::isfinite(c.centre.x)) return bad(i, "circle", "cx", c.centre.x);
      if (!std::isfinite(c.centre.y)) return bad(i, "circle", "cy", c.centre.y);
      if (!std::isfinite(c.radius)) return bad(i, "circle", "r", c.radius);
      if (c.radius < 0)
        return Error{Error::Kind::Value, "record " + std::to_string(i) + ": negative circle radius " + std::to_string(c.radius), "", 0};
    }
  }
  return std::nullopt;
}

}  // namespace arcsweep
