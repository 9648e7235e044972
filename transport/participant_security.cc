#include "transport/participant_security.h"

#include <filesystem>

#include "common/error.h"
#include "transport/process_roles.h"

namespace skyroute {

namespace fs = std::filesystem;

RoleFiles roleFiles(const std::string& directory, const std::string& role) {
  const fs::path folder = fs::path(directory) / role;
  return {(folder / "identity_ca.pem").string(), (folder / "permissions_ca.pem").string(),
          (folder / "governance.p7s").string(),  (folder / "cert.pem").string(),
          (folder / "key.pem").string(),         (folder / "permissions.p7s").string()};
}

RoleFiles checkedRoleFiles(const ParticipantSecurity& security) {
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
  return files;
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
