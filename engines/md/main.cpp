// granular-md: event-driven MD of a piston-driven shock in a 2D granular gas of hard disks with
// the viscoelastic impact-speed threshold of Sirmas & Radulescu (SPEC sections 1, 3, 7): the flags
// (run/flags.hpp), then one run (run/piston_run.hpp) and its output file.
#include <cstdio>
#include <exception>

#include "cli.hpp"
#include "run/flags.hpp"
#include "run/piston_run.hpp"

int main(int argc, char** argv) {
  using namespace granular;
  Cli cli("granular-md", "Event-driven MD of a piston-driven shock in a viscoelastic granular gas (2D hard disks)");
  md::Flags flags;
  md::declare_flags(cli, flags);
  cli.parse(argc, argv);
  try {
    md::PistonRun run(flags, cli);
    run.run();
    run.write(cli);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "granular-md: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
