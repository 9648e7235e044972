// A stray participant for the launch tests: a skyroute DDS participant of a given name
// and run id on a domain, with no endpoints, that lives until it is killed. It stands
// for a process of the same name left over from another run, which the launcher must
// tell from its own by the run id the participant announces (transport/dds_node.h).
// Usage: stray_participant NAME DOMAIN RUN_ID
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include "transport/dds_node.h"

int main(int argc, char** argv) {
  const bool help = argc == 2 && std::string(argv[1]) == "--help";
  if (argc != 4) {
    std::fprintf(help ? stdout : stderr,
                 "usage: %s NAME DOMAIN RUN_ID\n  a skyroute participant NAME announcing "
                 "RUN_ID on DOMAIN, with no endpoints, until killed\n",
                 argv[0]);
    return help ? 0 : 2;
  }
  try {
    skyroute::DdsNode node(argv[1], std::atoi(argv[2]), skyroute::qosFilePath(), nullptr, argv[3]);
    std::printf("up\n");
    std::fflush(stdout);
    for (;;) ::pause();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "stray_participant: %s\n", e.what());
    return 1;
  }
}
