#include "security/deployment.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <ostream>
#include <stdexcept>

#include "common/error.h"
#include "common/utc_time.h"
#include "security/pki.h"

namespace skyroute {
namespace {

namespace fs = std::filesystem;

// Creates `path` with `mode` (it must not exist) and writes `content`: a key is never
// readable by others, not even for a moment.
void writeNew(const fs::path& path, const std::string& content, mode_t mode) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, mode);
  if (fd < 0)
    throw std::runtime_error("cannot create " + path.string() + ": " + std::strerror(errno));
  std::size_t written = 0;
  while (written < content.size()) {
    const ssize_t n = ::write(fd, content.data() + written, content.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      ::close(fd);
      throw std::runtime_error("cannot write " + path.string() + ": " + std::strerror(errno));
    }
    written += static_cast<std::size_t>(n);
  }
  if (::close(fd) != 0) throw std::runtime_error("cannot write " + path.string());
}

void writePublic(const fs::path& path, const std::string& content) {
  writeNew(path, content, 0644);
}
void writeSecret(const fs::path& path, const std::string& content) {
  writeNew(path, content, 0600);
}

void makeOwnerOnlyFolder(const fs::path& path) {
  if (::mkdir(path.c_str(), 0700) != 0 && errno != EEXIST)
    throw std::runtime_error("cannot create " + path.string() + ": " + std::strerror(errno));
}

// xs:dateTime in UTC, `days` from now.
std::string utcInDays(int days) {
  return utcText(std::time(nullptr) + static_cast<std::time_t>(days) * 86400, "%Y-%m-%dT%H:%M:%S");
}

}  // namespace

void initSecurity(const SecurityInitOptions& options, std::ostream& progress) {
  const fs::path dir(options.directory);
  if (fs::exists(dir) && !(fs::is_directory(dir) && fs::is_empty(dir)))
    throw UsageError(options.directory + ": exists and is not an empty folder; nothing written");
  if (options.days < 1) throw UsageError("--days must be at least 1");
  fs::create_directories(dir);
  ::chmod(dir.c_str(), 0700);
  makeOwnerOnlyFolder(dir / "ca");
  // Serial numbers unique within the deployment: time-based for the CAs, then counted.
  std::uint64_t serial = static_cast<std::uint64_t>(std::time(nullptr)) << 16;
  const KeyAndCertificate identity_ca =
      makeAuthority("skyroute identity CA", options.days, ++serial);
  const KeyAndCertificate permissions_ca =
      makeAuthority("skyroute permissions CA", options.days, ++serial);
  writePublic(dir / "ca" / "identity_ca.pem", identity_ca.certificate_pem);
  writeSecret(dir / "ca" / "identity_ca_key.pem", identity_ca.key_pem);
  writePublic(dir / "ca" / "permissions_ca.pem", permissions_ca.certificate_pem);
  writeSecret(dir / "ca" / "permissions_ca_key.pem", permissions_ca.key_pem);
  const std::string governance = governanceXml(options.domains, options.encrypt_per_tick);
  writePublic(dir / "governance.xml", governance);
  const std::string governance_signed = signSmime(governance, permissions_ca);
  const std::string not_before = utcInDays(0), not_after = utcInDays(options.days);
  for (const ProcessRole& role : processRoles()) {
    makeOwnerOnlyFolder(dir / role.name);
    const RoleFiles files = roleFiles(options.directory, role.name);
    const KeyAndCertificate identity = makeIdentity(identity_ca, role.name, options.days, ++serial);
    writePublic(files.identity_ca, identity_ca.certificate_pem);
    writePublic(files.permissions_ca, permissions_ca.certificate_pem);
    writePublic(files.governance, governance_signed);
    writePublic(files.certificate, identity.certificate_pem);
    writeSecret(files.private_key, identity.key_pem);
    const std::string permissions = permissionsXml(role, subjectName(identity.certificate_pem),
                                                   options.domains, not_before, not_after);
    writePublic(dir / role.name / "permissions.xml", permissions);
    writePublic(files.permissions, signSmime(permissions, permissions_ca));
    progress << "security: " << role.name << " (" << role.writes.size()
             << (role.writes.size() == 1 ? " topic" : " topics") << " written, "
             << role.reads.size() << " read)\n";
  }
  progress << "security: wrote " << options.directory << " (keys owner-only; copy DIR/<role> to "
           << "the host that runs it, keep DIR/ca)\n";
}

}  // namespace skyroute
