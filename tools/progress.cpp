// Warnings and progress on stderr (progress.hpp).
#include "progress.hpp"

#include "commands.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <streambuf>
#include <system_error>
#include <utility>

#include <sys/ioctl.h>
#include <unistd.h>

namespace arcsweep::cli {
namespace {

bool g_progress = false;  // --progress
bool g_quiet = false;     // --quiet
Progress* g_active = nullptr;

constexpr double kBarDelay = 0.5;     // seconds of work before a bar appears
constexpr double kBarInterval = 0.1;  // seconds between redraws
constexpr int kBarWidth = 24;

void write_stderr(const std::string& s) {
  std::fwrite(s.data(), 1, s.size(), stderr);
  std::fflush(stderr);
}

std::string seconds_text(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f s", s);
  return buf;
}

// The terminal's width (80 when it cannot be asked).
std::size_t columns() {
  winsize w{};
  if (ioctl(STDERR_FILENO, TIOCGWINSZ, &w) == 0 && w.ws_col > 0) return w.ws_col;
  return 80;
}

// Whole percent, never 100 before the end.
int percent(double fraction) { return fraction >= 1 ? 100 : std::clamp(static_cast<int>(std::floor(fraction * 100)), 0, 99); }

}  // namespace

void add_output_flags(CLI::App* sub) {
  sub->add_flag("--progress", g_progress,
                "show progress on stderr as plain lines (\"arcsweep: arrange: sweep 40% (1.2 s)\"), for logs; "
                "without it a bar is drawn only when stderr is a terminal");
  sub->add_flag("--quiet", g_quiet, "no warnings and no progress bar on stderr (errors and exit codes unchanged)");
}

void warn(const std::string& text) {
  if (g_quiet) return;
  clear_progress();
  write_stderr("arcsweep: warning: " + text + "\n");
}

void clear_progress() {
  if (g_active) g_active->clear_bar();
}

Progress::Progress(std::string command) : command_(std::move(command)), start_(std::chrono::steady_clock::now()) {
  if (g_progress) mode_ = Mode::Lines;
  else if (!g_quiet && isatty(STDERR_FILENO)) mode_ = Mode::Bar;
  if (mode_ != Mode::Off) fn_ = [this](const char* stage, double fraction) { update(stage, fraction); };
  g_active = this;
}

Progress::~Progress() {
  done();
  if (g_active == this) g_active = nullptr;
}

ProgressFn Progress::renamed(const char* stage) {
  if (!active()) return {};
  return [this, stage](const char*, double fraction) { update(stage, fraction); };
}

double Progress::seconds() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void Progress::set_detail(std::string detail) { detail_ = std::move(detail); }

void Progress::update(const char* stage, double fraction) {
  if (mode_ == Mode::Off) return;
  if (stage_ended_ || stage_ != stage) {  // a stage (again)
    stage_ = stage;
    stage_ended_ = false;
    step_ = 0;
  }
  fraction_ = fraction;
  if (mode_ == Mode::Lines) {
    // A line when the stage passes a new whole 10 % step (at most 11 a stage, however long it
    // runs, and the same lines on every run of the same input), and always at 100 %.
    if (fraction >= 1) {
      stage_ended_ = true;
      line(100, seconds());
    } else if (const int step = static_cast<int>(std::floor(fraction * 10)); step > step_) {
      step_ = step;
      line(percent(fraction), seconds());
    }
    return;
  }
  if (fraction >= 1) stage_ended_ = true;
  const double t = seconds();
  if (t < kBarDelay || (last_draw_ >= 0 && t - last_draw_ < kBarInterval)) return;
  draw_bar(t);
}

void Progress::line(int pct, double t) {
  std::string s = "arcsweep: " + command_ + ": " + stage_ + " " + std::to_string(pct) + "%";
  if (!detail_.empty()) s += " " + detail_;
  write_stderr(s + " (" + seconds_text(t) + ")\n");
}

void Progress::draw_bar(double t) {
  last_draw_ = t;
  const int filled = static_cast<int>(std::floor(std::clamp(fraction_, 0.0, 1.0) * kBarWidth));
  char pct[8];
  std::snprintf(pct, sizeof pct, "%3d%%", percent(fraction_));
  std::string s = "arcsweep: " + command_ + ": " + stage_ + " [" + std::string(filled, '#') +
                  std::string(kBarWidth - filled, ' ') + "] " + pct + "  " + seconds_text(t);
  if (!detail_.empty()) s += "  " + detail_;
  const std::size_t width = columns() - 1;  // (the last column would wrap on some terminals)
  if (s.size() > width) s.resize(width);
  const std::size_t len = s.size();
  if (len < drawn_) s += std::string(drawn_ - len, ' ');  // over what was longer
  write_stderr("\r" + s);
  drawn_ = len;
}

void Progress::clear_bar() {
  if (drawn_ == 0) return;
  write_stderr("\r" + std::string(drawn_, ' ') + "\r");
  drawn_ = 0;
  last_draw_ = -1;  // redrawn at the next update
}

void Progress::done() {
  clear_bar();
  mode_ = Mode::Off;
}

namespace {

// A stream buffer over another that counts the bytes read through it (bulk reads go straight
// through), for the "read" stage.
class CountingBuffer : public std::streambuf {
 public:
  CountingBuffer(std::streambuf* source, ProgressMeter& meter) : source_(source), meter_(meter) {}

 protected:
  int_type underflow() override {
    if (gptr() < egptr()) return traits_type::to_int_type(*gptr());
    const std::streamsize n = source_->sgetn(buffer_, sizeof buffer_);
    if (n <= 0) return traits_type::eof();
    count(n);
    setg(buffer_, buffer_, buffer_ + n);
    return traits_type::to_int_type(*gptr());
  }
  std::streamsize xsgetn(char* s, std::streamsize n) override {
    std::streamsize got = std::min<std::streamsize>(egptr() - gptr(), n);
    if (got > 0) {
      std::memcpy(s, gptr(), static_cast<std::size_t>(got));
      gbump(static_cast<int>(got));
    }
    if (got < n) {
      const std::streamsize more = source_->sgetn(s + got, n - got);
      if (more > 0) {
        count(more);
        got += more;
      }
    }
    return got;
  }

 private:
  void count(std::streamsize n) {
    done_ += static_cast<std::uint64_t>(n);
    meter_.update(done_);
  }
  std::streambuf* source_;
  ProgressMeter& meter_;
  std::uint64_t done_ = 0;
  char buffer_[4096];
};

}  // namespace

Result<CurveFile> read_curves_reporting(const std::string& path, Progress& progress) {
  if (!progress.active()) return read_curves_file(path);
  std::error_code ec;
  const bool regular = std::filesystem::is_regular_file(path, ec);
  const std::uintmax_t size = regular ? std::filesystem::file_size(path, ec) : 0;
  std::ifstream in;
  if (regular && !ec) in.open(path, std::ios::binary);
  // Anything else (no such file, a folder, a pipe, unreadable): the library's own reading and
  // its error messages; only the stage's ends are reported then.
  if (!in.is_open()) {
    ProgressMeter meter(progress.fn(), "read", 1);
    auto r = read_curves_file(path);
    if (r) meter.finish();
    return r;
  }
  ProgressMeter meter(progress.fn(), "read", std::max<std::uintmax_t>(size, 1));
  CountingBuffer counting(in.rdbuf(), meter);
  std::istream counted(&counting);
  auto r = read_curves(counted, path);
  if (r) meter.finish();
  return r;
}

Result<approx::Scene> read_svg_reporting(const std::string& path, Progress& progress) {
  ProgressMeter meter(progress.fn(), "read", 1);
  auto r = approx::read_svg_file(path);
  if (r) meter.finish();
  return r;
}

Result<SvgApproximation> approximate_svg(const std::string& path, approx::ApproxOptions options, bool measure,
                                         Progress& progress) {
  auto scene = read_svg_reporting(path, progress);
  if (!scene) return scene.error();
  for (const std::string& w : scene->warnings) warn(w);
  options.progress = progress.fn();
  const auto t0 = std::chrono::steady_clock::now();
  auto result = approx::approximate_scene(scene.value(), options, measure);
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  if (!result) {
    Error e = result.error();
    e.file = path;
    return e;
  }
  warn_uncertified(path, result->stats);
  return SvgApproximation{std::move(*scene), std::move(*result), ms};
}

}  // namespace arcsweep::cli
