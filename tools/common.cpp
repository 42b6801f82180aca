// Helpers shared by the subcommands (tools/commands.hpp).
#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <limits>
#include <string>

#include <sys/resource.h>

#include "commands.hpp"
#include "progress.hpp"

namespace arcsweep::cli {

int report(const Error& e) {
  clear_progress();
  std::cerr << "arcsweep: " << e.to_string() << '\n';
  return kExitFailure;
}

std::string json_string(const std::string& s) {
  std::string out = "\"";
  for (const char ch : s) {
    const auto c = static_cast<unsigned char>(ch);
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\r': out += "\\r"; break;
      case '\t': out += "\\t"; break;
      default:
        if (c < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", c);
          out += buf;
        } else {
          out += ch;
        }
    }
  }
  return out + "\"";
}

std::string json_number(double v) {
  if (!std::isfinite(v)) return "null";
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::string json_area(double v) {
  if (v == std::numeric_limits<double>::infinity()) return "\"overflow\"";
  if (v == -std::numeric_limits<double>::infinity()) return "\"-overflow\"";
  return json_number(v);
}

double peak_rss_mb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss) / 1024.0;  // Linux: KiB
}

bool has_svg_extension(const std::string& path) {
  if (path.size() < 4) return false;
  std::string ext = path.substr(path.size() - 4);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext == ".svg";
}

std::string fixed(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

approx::ApproxOptions approx_options(bool lines, double angle_deg, bool seed, double tolerance, const char** name) {
  approx::ApproxOptions o;
  const char* method = "biarc";
  if (lines) {
    o.method = approx::Method::Lines;
    method = "lines";
  } else if (angle_deg > 0) {
    o.method = approx::Method::AngleLines;
    o.angle_deg = angle_deg;
    method = "angle";
  } else if (seed) {
    o.method = approx::Method::SeedBiarc;
    method = "seed-biarc";
  }
  o.tolerance = tolerance > 0 || o.method != approx::Method::AngleLines ? tolerance : 1;
  if (name) *name = method;
  return o;
}

void warn_uncertified(const std::string& file, const approx::ApproxStats& stats) {
  if (stats.uncertified == 0) return;
  warn(file + ": " + std::to_string(stats.uncertified) +
       " approximated piece(s) could not be proven within the tolerance (emitted anyway; their error is not"
       " guaranteed)");
}

}  // namespace arcsweep::cli
