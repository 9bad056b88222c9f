// `motionstyle`: the command-line client. One subcommand per job (docs/design.md §7).
#include <iostream>
#include <string>
#include <vector>

#include "client/batch_runner.h"
#include "client/clip_commands.h"
#include "client/inspect.h"
#include "client/load_generator.h"

namespace {

const char* kUsage =
    "usage: motionstyle COMMAND [ARGS]\n"
    "commands (each runs on --server URL[,URL...] or in-process with --local):\n"
    "  transfer --content A.bvh --style-name elderly -o OUT.bvh     restyle a clip\n"
    "  interpolate --content A.bvh --target B.bvh --out-dir DIR     a sweep of one factor\n"
    "  edit-contacts --motion A.bvh --swap-legs -o OUT.bvh          change the foot contacts\n"
    "  project --motion A.bvh -o OUT.bvh                            clean up through the manifold\n"
    "  metrics --motion A.bvh [--reference B.bvh]                   a clip's quality, as JSON\n"
    "  styles                                                       the named styles (GET /styles)\n"
    "  batch MANIFEST --out-dir DIR [--server URL,URL] [--concurrency N] [--range A-B]   render-farm jobs\n"
    "  load --server URL (--concurrency 1,4,16 | --rate R --duration S) [--csv FILE]       load tests\n"
    "other commands:\n"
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
  if (command == "transfer") return motionstyle::run_transfer(args);
  if (command == "interpolate") return motionstyle::run_interpolate(args);
  if (command == "edit-contacts") return motionstyle::run_edit_contacts(args);
  if (command == "project") return motionstyle::run_project(args);
  if (command == "metrics") return motionstyle::run_metrics(args);
  if (command == "styles") return motionstyle::run_styles(args);
  if (command == "batch") return motionstyle::run_batch(args);
  if (command == "load") return motionstyle::run_load(args);
  if (command == "-h" || command == "--help" || command == "help") {
    std::cout << kUsage;
    return 0;
  }
  std::cerr << "motionstyle: unknown command '" << command << "'\n" << kUsage;
  return 2;
}
