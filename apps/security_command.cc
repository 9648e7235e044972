#include "apps/security_command.h"

#include <filesystem>
#include <ostream>

#include <CLI/CLI.hpp>

#include "apps/cli_checks.h"
#include "common/error.h"
#include "common/exit_status.h"
#include "security/deployment.h"

namespace skyroute {
namespace {

DomainRange parseDomains(const std::string& text) {
  DomainRange range;
  const std::size_t dash = text.find('-');
  try {
    std::size_t used = 0;
    range.min = std::stoi(text.substr(0, dash), &used);
    if (used != (dash == std::string::npos ? text.size() : dash)) throw std::invalid_argument("");
    range.max = dash == std::string::npos ? range.min : std::stoi(text.substr(dash + 1), &used);
    if (dash != std::string::npos && used != text.size() - dash - 1)
      throw std::invalid_argument("");
  } catch (const std::exception&) {
    throw UsageError("--domains " + text + ": not MIN-MAX or one domain id");
  }
  if (range.min < 0 || range.max > 232 || range.min > range.max)
    throw UsageError("--domains " + text + ": domain ids run from 0 to 232, MIN <= MAX");
  return range;
}

}  // namespace

SecurityCommands addSecurityCommand(CLI::App& app, SecurityCommandOptions& options) {
  SecurityCommands commands;
  commands.security =
      app.add_subcommand("security", "DDS Security for runs across machines (docs/security.md)");
  commands.security->require_subcommand(1);
  commands.init = commands.security->add_subcommand(
      "init",
      "Make the CAs, one identity and permissions document per process role and the signed "
      "governance of a secured deployment, in DIR");
  commands.init
      ->add_option("dir", options.directory, "Folder to create (must not exist or be empty)")
      ->required();
  commands.init->add_option("--domains", options.domains, "DDS domain ids the documents allow")
      ->capture_default_str();
  commands.init->add_option("--days", options.days, "Validity of certificates and permissions")
      ->check(CLI::Range(1, 36500))
      ->capture_default_str();
  commands.init->add_flag(
      "--encrypt-per-tick", options.encrypt_per_tick,
      "Encrypt the lockstep's per-tick topics' data and metadata with each writer's own keys "
      "too, not only their RTPS messages (docs/security.md: about doubles a secured tick at "
      "batch 1,024)");
  return commands;
}

int runSecurityInit(const SecurityCommandOptions& options, std::ostream& out, std::ostream& err) {
  return reportingBadInput(err, [&] {
    SecurityInitOptions init;
    init.directory = options.directory;
    init.domains = parseDomains(options.domains);
    init.days = options.days;
    init.encrypt_per_tick = options.encrypt_per_tick;
    try {
      initSecurity(init, out);
    } catch (const UsageError&) {
      throw;
    } catch (const std::filesystem::filesystem_error& e) {  // a read-only or full disk
      err << "error: " << options.directory << ": cannot write the deployment ("
          << e.code().message() << ")\n";
      return kExitFailed;
    } catch (const std::exception& e) {
      err << "error: " << e.what() << "\n";
      return kExitFailed;
    }
    return kExitOk;
  });
}

}  // namespace skyroute
