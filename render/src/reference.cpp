// rsvg-convert as the reference rasterizer: spawned without a shell, into a private temporary
// folder that is removed afterwards.
#include <arcsweep/render/reference.hpp>

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

extern char** environ;

namespace arcsweep::render {
namespace {

// Runs argv[0] (looked up on PATH) with stdout and stderr to /dev/null; returns its exit status,
// or -1 when it could not be started or was killed.
int run_quietly(const std::vector<std::string>& args) {
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
  pid_t pid = 0;
  const int rc = posix_spawnp(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) return -1;
  int status = 0;
  if (waitpid(pid, &status, 0) != pid) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

struct TempDir {
  std::string path;
  TempDir() {
    const char* base = std::getenv("TMPDIR");
    std::string pattern = std::string(base && *base ? base : "/tmp") + "/arcsweep-ref-XXXXXX";
    std::vector<char> buf(pattern.begin(), pattern.end());
    buf.push_back('\0');
    if (mkdtemp(buf.data())) path = buf.data();
  }
  ~TempDir() {
    if (path.empty()) return;
    std::remove((path + "/fills.css").c_str());
    std::remove((path + "/reference.png").c_str());
    rmdir(path.c_str());
  }
};

}  // namespace

bool have_reference_rasterizer() { return run_quietly({"rsvg-convert", "--version"}) == 0; }

Result<Image> reference_picture(const std::string& svg_path, int width) {
  TempDir dir;
  if (dir.path.empty()) return Error{Error::Kind::Io, "cannot make a temporary folder for the reference picture", "", 0};
  const std::string css = dir.path + "/fills.css", png = dir.path + "/reference.png";
  {
    std::ofstream out(css);
    out << "* { stroke: none !important; }\n";
    if (!out) return Error{Error::Kind::Io, "cannot write the reference stylesheet", css, 0};
  }
  const int rc = run_quietly({"rsvg-convert", "-w", std::to_string(width), "-b", "white", "-s", css, "-o", png, svg_path});
  if (rc == -1 && !have_reference_rasterizer())
    return Error{Error::Kind::Unsupported, "rsvg-convert not found (Debian package librsvg2-bin)", "", 0};
  if (rc != 0)
    return Error{Error::Kind::Io, "rsvg-convert failed (exit status " + std::to_string(rc) + ")", svg_path, 0};
  return read_png(png);
}

}  // namespace arcsweep::render
