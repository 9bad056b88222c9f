// `motionstyle`: the command-line client. One subcommand per job (DESIGN.md section 7).
#include <iostream>
#include <string>
#include <vector>

#include "client/inspect.h"

namespace {

const char* kUsage =
    "usage: motionstyle COMMAND [ARGS]\n"
    "commands:\n"
    "  inspect CLIP.bvh [--json] [--plot OUT.svg]   summarise a clip and plot its hip-contact relation\n"
    "Run 'motionstyle COMMAND --help' for a command's options.\n";

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << kUsage;
    return 2;
  }
  const std::string command = argv[1];
  const std::vector<std::string> args(argv + 2, argv + argc);
  if (command == "inspect") return motionstyle::run_inspect(args);
  if (command == "-h" || command == "--help" || command == "help") {
    std::cout << kUsage;
    return 0;
  }
  std::cerr << "motionstyle: unknown command '" << command << "'\n" << kUsage;
  return 2;
}
