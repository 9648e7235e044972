// `skyroute security init DIR`: everything one secured deployment needs, made with
// OpenSSL (security/pki.h) and written so that each role's folder is all its host needs:
//
//   DIR/ca/identity_ca.pem, identity_ca_key.pem       the identity CA (its key stays here)
//   DIR/ca/permissions_ca.pem, permissions_ca_key.pem the permissions CA (likewise)
//   DIR/governance.xml                                 the governance document, readable
//   DIR/<role>/identity_ca.pem, permissions_ca.pem     the two CA certificates
//   DIR/<role>/governance.p7s                          the governance, signed (S/MIME)
//   DIR/<role>/cert.pem, key.pem                       the role's identity
//   DIR/<role>/permissions.xml, permissions.p7s        its permissions, readable and signed
//
// for every role of transport/process_roles.h. Private keys are created owner-only
// (0600) from the start, in folders that are owner-only (0700); nothing secret is
// printed.
#pragma once

#include <iosfwd>
#include <string>
#include <utility>
#include <vector>

#include "security/dds_documents.h"
#include "transport/participant_security.h"

namespace skyroute {

struct SecurityInitOptions {
  std::string directory;
  DomainRange domains;
  int days = 365;  // validity of every certificate and permission
  // The per-tick topics' data and metadata encrypted too, not only their RTPS messages
  // (security/dds_documents.h).
  bool encrypt_per_tick = false;
};

// Throws UsageError when DIR exists and is not empty (nothing is overwritten), and
// std::runtime_error when a file cannot be written or OpenSSL fails.
void initSecurity(const SecurityInitOptions& options, std::ostream& progress);

}  // namespace skyroute
