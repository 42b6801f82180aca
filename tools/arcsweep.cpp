// arcsweep: the command-line tool. Each subcommand lives in tools/cmd_<name>.cpp (see
// commands.hpp); this file only parses the command line and dispatches.
//
// Exit codes: 0 success, 1 bad input or failed work (one line "arcsweep: FILE:LINE: what" on
// stderr), 2 bad usage (CLI11's message on stderr).
#include <iostream>
#include <string>
#include <vector>

#ifdef __GLIBC__
#include <malloc.h>
#endif

#include "commands.hpp"

#ifndef ARCSWEEP_VERSION
#error "ARCSWEEP_VERSION must be defined by the build (tools/CMakeLists.txt)"
#endif

using namespace arcsweep::cli;

int main(int argc, char** argv) {
#ifdef __GLIBC__
  // glibc's heap trimming makes many small free()s return memory to the OS and fetch it again;
  // in GL-heavy subcommands that made every per-path state change slow (docs/render.md, "Use").
  mallopt(M_TRIM_THRESHOLD, 256 << 20);
#endif

  CLI::App app{"arcsweep: exact arrangements of line segments and circular arcs", "arcsweep"};
  app.set_version_flag("--version", std::string("arcsweep ") + ARCSWEEP_VERSION);
  app.require_subcommand(0, 1);

  // One line per subcommand; the one chosen on the command line runs.
  const std::vector<Command> commands = {
      add_check(app),
      add_arrange(app),
      add_approx(app),
      add_decompose(app),
      add_render(app),
      add_demo(app),
      add_bench(app),
      add_boolean(app),
  };

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);  // prints help / version / the usage error
    return rc == 0 ? kExitOk : kExitUsage;
  }

  for (const Command& c : commands)
    if (c.app->parsed()) return c.run();
  std::cerr << app.help() << "arcsweep: a subcommand is required\n";
  return kExitUsage;
}
