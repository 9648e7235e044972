// `skyroute info RUN.db [--json]`: what a run file holds, for people and for scripts.
#pragma once

#include <iosfwd>
#include <string>

namespace CLI {
class App;
}

namespace skyroute {

struct InfoOptions {
  std::string run_file;
  bool json = false;
};

CLI::App* addInfoCommand(CLI::App& app, InfoOptions& options);

// 0; 2 for a file that is not a readable run file.
int runInfo(const InfoOptions& options, std::ostream& out, std::ostream& err);

}  // namespace skyroute
