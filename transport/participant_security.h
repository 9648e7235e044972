// DDS Security for one participant: which role's files of a deployment made by
// `skyroute security init DIR` it presents, and the participant properties that turn
// Fast DDS's builtin plugins on with them (DDS Security 1.1, sec. 9: PKI-DH
// authentication, Access-Permissions, AES-GCM-GMAC cryptography). Without a folder the
// participant is unsecured, as every run was before.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace skyroute {

struct ParticipantSecurity {
  std::string directory;  // the deployment (DIR); empty: security off
  std::string role;       // a role of transport/process_roles.h

  bool enabled() const { return !directory.empty(); }
};

// The files of one role's folder, DIR/<role>/, as the participant properties name them.
struct RoleFiles {
  std::string identity_ca, permissions_ca, governance, certificate, private_key, permissions;
};
RoleFiles roleFiles(const std::string& directory, const std::string& role);

// The files of `security`'s role, with absolute paths; throws UsageError naming the
// first one missing (the deployment or the role's folder not copied to this host), a
// private key that others can read (refused, as ssh refuses one: it may have been
// copied anywhere), and, when `domain` is given, a deployment whose permissions do not
// grant that DDS domain (naming the domains they grant, which the security plugins
// would only report as a refused topic).
RoleFiles checkedRoleFiles(const ParticipantSecurity& security, std::optional<int> domain = {});

// Which deployment an identity CA is: "fnv1a64:" and the FNV-1a hash of the file's bytes
// in hex ("none" when it cannot be read). Not a security check (the handshake is): a name
// to tell two deployments apart in a message. A secured process logs it at its start as
// kIdentityLogLine + the fingerprint, so the launcher can name a process on another host
// whose role folder is of another deployment (it never authenticates, so it sends no
// heartbeat the launcher could hear).
std::string identityFingerprint(const std::string& identity_ca_file);
inline constexpr char kIdentityLogLine[] = "secured with identity CA ";

// The participant properties, as (name, value) pairs, with file:// URIs.
std::vector<std::pair<std::string, std::string>> securityProperties(const RoleFiles& files);

}  // namespace skyroute
