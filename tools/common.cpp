// Helpers shared by the subcommands (tools/commands.hpp).
#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <limits>
#include <string>

#include <sys/resource.h>

#include <arcsweep/kernel/curves_io.hpp>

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
    o.baseline = {approx::baselines::Rule::AngleLines, angle_deg};
    method = "angle";
  } else if (seed) {
    o.baseline.rule = approx::baselines::Rule::SeedBiarc;
    method = "seed-biarc";
  }
  // The angle rule needs no tolerance; approximate_subpaths still checks one, so 1 stands in.
  o.tolerance = tolerance > 0 || o.baseline.rule != approx::baselines::Rule::AngleLines ? tolerance : 1;
  if (name) *name = method;
  return o;
}

void warn_uncertified(const std::string& file, const approx::ApproxStats& stats) {
  if (stats.uncertified == 0) return;
  warn(file + ": " + std::to_string(stats.uncertified) +
       " approximated piece(s) could not be proven within the tolerance (emitted anyway; their error is not"
       " guaranteed)");
}

CLI::Validator positive_finite() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        double v = 0;
        const char* end = text.data() + text.size();
        const auto r = std::from_chars(text.data(), end, v);
        if (r.ec == std::errc() && r.ptr == end && v > 0 && std::isfinite(v)) return "";
        return "must be a positive finite number, not " + text;
      },
      "POSITIVE");
}

int write_text_file(const std::string& path, const std::function<void(std::ostream&)>& body) {
  std::ofstream out(path);
  if (!out) return report(Error{Error::Kind::Io, "cannot write file", path, 0});
  body(out);
  out.flush();
  if (!out) return report(Error{Error::Kind::Io, "write failed", path, 0});
  return kExitOk;
}

namespace {

struct Box {
  double x0 = INFINITY, y0 = INFINITY, x1 = -INFINITY, y1 = -INFINITY;
  void add(Point p) { x0 = std::min(x0, p.x), y0 = std::min(y0, p.y), x1 = std::max(x1, p.x), y1 = std::max(y1, p.y); }
  void add(const std::vector<RegionCycle>& cycles) {  // every curve's ends and middle
    for (const RegionCycle& c : cycles)
      for (const RegionCurve& k : c.curves)
        for (const Point& p : {k.source_approx, k.mid_approx, k.target_approx}) add(p);
  }
};

// A region filled (SVG path data `fill`) over outlines, in the box (an arc is at most a half
// circle, so close to the box of its ends and middle; a margin covers the rest); with flip_y, y up:
// paths are flipped into SVG's y down.
void write_svg_picture(std::ostream& out, Box box, const std::string& fill, const std::vector<Outline>& outlines, bool flip_y) {
  for (const Outline& o : outlines) box.add(*o.cycles);
  if (!(box.x0 <= box.x1)) box = Box{0, 0, 1, 1};
  const double stroke = std::max(box.x1 - box.x0, box.y1 - box.y0) / 400;
  const double x0 = box.x0 - 8 * stroke, y0 = box.y0 - 8 * stroke, x1 = box.x1 + 8 * stroke, y1 = box.y1 + 8 * stroke;
  const char* flip = flip_y ? " transform=\"scale(1,-1)\"" : "";
  out << "<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"" << json_number(x0) << " " << json_number(flip_y ? -y1 : y0) << " "
      << json_number(x1 - x0) << " " << json_number(y1 - y0) << "\">\n<path" << flip << " fill=\"#3a6ea5\"" << (outlines.empty() ? "" : " fill-opacity=\"0.6\"")
      << " fill-rule=\"nonzero\" d=\"" << fill << "\"/>\n";
  for (const Outline& o : outlines)
    out << "<path" << flip << " fill=\"none\" stroke=\"" << o.colour << "\" stroke-width=\"" << json_number(stroke)
        << "\" d=\"" << region_svg_path(*o.cycles) << "\"/>\n";
  out << "</svg>\n";
}

}  // namespace

int write_region(const std::string& path, const std::vector<RegionCycle>& cycles, const std::string& comment,
                 const std::vector<Outline>& outlines, bool flip_y) {
  return write_text_file(path, [&](std::ostream& out) {
    if (has_svg_extension(path)) {
      Box box;
      box.add(cycles);
      write_svg_picture(out, box, region_svg_path(cycles), outlines, flip_y);
    } else {
      out << "# " << comment << "\n";
      write_curves(out, region_records(cycles));
    }
  });
}

int write_region(const std::string& path, const SnappedRegion& snapped, const std::string& comment,
                 const std::vector<Outline>& outlines, bool flip_y) {
  return write_text_file(path, [&](std::ostream& out) {
    if (has_svg_extension(path)) {
      Box box;
      for (const SnappedCycle& c : snapped.cycles)
        for (const Point& p : c.points) box.add(p);
      write_svg_picture(out, box, snapped_svg_path(snapped), outlines, flip_y);
    } else {
      out << "# " << comment << "\n";
      write_curves(out, snapped_records(snapped));
    }
  });
}

}  // namespace arcsweep::cli
