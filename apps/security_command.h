// `skyroute security init DIR [--domains MIN-MAX] [--days N] [--encrypt-per-tick]`: the certificate
// authorities, identities and signed governance and permissions documents of one
// secured deployment (security/deployment.h).
#pragma once

#include <iosfwd>
#include <string>

namespace CLI {
class App;
}

namespace skyroute {

struct SecurityCommandOptions {
  std::string directory;
  std::string domains = "0-232";
  int days = 365;
  bool encrypt_per_tick = false;
};

struct SecurityCommands {
  CLI::App* security = nullptr;
  CLI::App* init = nullptr;
};

SecurityCommands addSecurityCommand(CLI::App& app, SecurityCommandOptions& options);

// 0; 2 for bad input (a folder that is not empty, a bad range); 1 when writing fails.
int runSecurityInit(const SecurityCommandOptions& options, std::ostream& out, std::ostream& err);

}  // namespace skyroute
