#include "transport/participant_security.h"

#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "common/error.h"
#include "common/file_io.h"
#include "common/rng.h"
#include "transport/process_roles.h"

namespace skyroute {

namespace fs = std::filesystem;

RoleFiles roleFiles(const std::string& directory, const std::string& role) {
  const fs::path folder = fs::path(directory) / role;
  return {(folder / "identity_ca.pem").string(), (folder / "permissions_ca.pem").string(),
          (folder / "governance.p7s").string(),  (folder / "cert.pem").string(),
          (folder / "key.pem").string(),         (folder / "permissions.p7s").string()};
}

namespace {

void checkKeyIsPrivate(const std::string& key, const std::string& directory) {
  std::error_code ec;
  const fs::perms mode = fs::status(key, ec).permissions();
  const fs::perms others = fs::perms::group_all | fs::perms::others_all;
  if (ec || (mode & others) == fs::perms::none) return;
  char octal[8];
  std::snprintf(octal, sizeof octal, "%04o", static_cast<unsigned>(mode) & 07777);
  throw UsageError("--security " + directory + ": " + key + " is readable by others (mode " +
                   octal + "); a private key must be its owner's alone (chmod 600 " + key + ")");
}

// The <min> and <max> of the first <domains> of the role's readable permissions.
void checkDomainGranted(const fs::path& folder, int domain, const std::string& directory) {
  const std::optional<std::string> xml = readFile((folder / "permissions.xml").string());
  if (!xml) return;  // the signed document is what counts; the plugins check it
  const auto number = [&](const std::string& tag) -> std::optional<long> {
    const std::size_t at = xml->find("<" + tag + ">");
    if (at == std::string::npos) return std::nullopt;
    return std::strtol(xml->c_str() + at + tag.size() + 2, nullptr, 10);
  };
  const auto min = number("min"), max = number("max");
  if (!min || !max || (domain >= *min && domain <= *max)) return;
  throw UsageError("--security " + directory + ": the deployment grants DDS domains " +
                   std::to_string(*min) + "-" + std::to_string(*max) + ", not domain " +
                   std::to_string(domain) +
                   " (make one with `skyroute security init DIR "
                   "--domains` covering it, or run on a domain it grants)");
}

}  // namespace

RoleFiles checkedRoleFiles(const ParticipantSecurity& security, std::optional<int> domain) {
  processRole(security.role);  // a role the deployment has
  std::error_code ec;
  const fs::path directory = fs::absolute(security.directory, ec);
  if (ec || !fs::is_directory(directory))
    throw UsageError("--security " + security.directory +
                     ": no such folder (make one with `skyroute security init DIR`)");
  const RoleFiles files = roleFiles(directory.string(), security.role);
  for (const std::string* file : {&files.identity_ca, &files.permissions_ca, &files.governance,
                                  &files.certificate, &files.private_key, &files.permissions}) {
    if (!fs::is_regular_file(*file))
      throw UsageError("--security " + security.directory + ": no " + *file + " (the " +
                       security.role + " role's folder of `skyroute security init`)");
  }
  checkKeyIsPrivate(files.private_key, security.directory);
  if (domain) checkDomainGranted(directory / security.role, *domain, security.directory);
  return files;
}

std::string identityFingerprint(const std::string& identity_ca_file) {
  const std::optional<std::string> bytes = readFile(identity_ca_file);
  if (!bytes) return "none";
  char hex[32];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(hashName(*bytes)));
  return std::string("fnv1a64:") + hex;
}

std::vector<std::pair<std::string, std::string>> securityProperties(const RoleFiles& files) {
  const std::string pki = "dds.sec.auth.builtin.PKI-DH.";
  const std::string access = "dds.sec.access.builtin.Access-Permissions.";
  return {{"dds.sec.auth.plugin", "builtin.PKI-DH"},
          {pki + "identity_ca", "file://" + files.identity_ca},
          {pki + "identity_certificate", "file://" + files.certificate},
          {pki + "private_key", "file://" + files.private_key},
          {"dds.sec.access.plugin", "builtin.Access-Permissions"},
          {access + "permissions_ca", "file://" + files.permissions_ca},
          {access + "governance", "file://" + files.governance},
          {access + "permissions", "file://" + files.permissions},
          {"dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC"}};
}

}  // namespace skyroute
