// mrmha: command-line front end of the library.
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <exception>
#include <iostream>
#include <string>

#include "mrmha/cli/args.h"

#include "commands.h"

namespace {

void usage(std::FILE* f) {
  std::fprintf(f,
               "usage: mrmha COMMAND [options]   (mrmha COMMAND --help for the options)\n"
               "commands:\n"
               "  grid    plan on a Moving AI map over its scenario; check paths and costs\n"
               "  macro   macro-actions (thesis ch. 3): step data, bilinear bases, SLSQP, drawing, tracking\n"
               "  multi   random starts on a multi-level scene (stairs, ladders): wA*, SMHA*, MR-MHA*\n"
               "  plan    footstep plan on a YAML scene to a goal with wA* or MR-MHA* (text, JSON, SVG, 3D page)\n"
               "  scene   draw a YAML scene (scenes/industrial.yaml) from the top and the side as SVG or a 3D page\n"
               "  track   full-body tracking of one segment of a saved plan (stairs), checked by the validator\n"
               "  view    a saved plan (JSON) as a self-contained 3D page: scene, plan, full-body motion (HTML)\n");
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || std::strcmp(argv[1], "--help") == 0 || std::strcmp(argv[1], "help") == 0) {
    usage(argc < 2 ? stderr : stdout);
    return argc < 2 ? 2 : 0;
  }
  const std::string cmd = argv[1];
  const int status = mrmha::cli::run_guarded("mrmha " + cmd, [&] {
    if (cmd == "grid") return mrmha::cli::grid_command(argc, argv);
    if (cmd == "macro") return mrmha::cli::macro_command(argc, argv);
    if (cmd == "multi") return mrmha::cli::multi_command(argc, argv);
    if (cmd == "plan") return mrmha::cli::plan_command(argc, argv);
    if (cmd == "scene") return mrmha::cli::scene_command(argc, argv);
    if (cmd == "track") return mrmha::cli::track_command(argc, argv);
    if (cmd == "view") return mrmha::cli::view_command(argc, argv);
    std::fprintf(stderr, "mrmha: unknown command '%s'\n", cmd.c_str());
    usage(stderr);
    return 2;
  });
  // Text written to standard output and never checked (a full disk, a closed pipe) is an error too
  // (unless the command failed already, with its own message).
  errno = 0;
  if (status != 1 && (std::fflush(stdout) != 0 || std::ferror(stdout) != 0 || !std::cout)) {
    const int err = errno;
    std::fprintf(stderr, "mrmha %s: standard output: cannot write%s%s\n", cmd.c_str(), err != 0 ? ": " : "",
                 err != 0 ? std::strerror(err) : "");
    return 1;
  }
  return status;
}
