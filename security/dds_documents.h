// The two XML documents of DDS Security's builtin Access-Permissions plugin, written
// from the OMG DDS Security specification 1.1 (9.4.1.2 governance, 9.4.1.3 permissions)
// and its XSDs (omg_shared_ca_governance.xsd, omg_shared_ca_permissions.xsd):
// - the governance document: who may join the domains and how everything is protected
//   (here: no unauthenticated participants, join access control, discovery, liveliness
//   and every RTPS message encrypted, and every skyroute_* topic with read and write
//   access control and its data and metadata encrypted; the per-tick topics of the
//   lockstep, topic::kPerTick, with their data and metadata left to the RTPS message's
//   encryption unless `encrypt_per_tick` asks for them too: docs/security.md says what
//   that keeps and what it gives up);
// - a permissions document per role: the certificate subject it grants, its validity,
//   and exactly the topics the role publishes and subscribes (transport/process_roles.h),
//   everything else denied.
#pragma once

#include <string>

#include "transport/process_roles.h"

namespace skyroute {

struct DomainRange {
  int min = 0;
  int max = 232;  // the largest DDS domain id for the default port mapping
};

std::string governanceXml(const DomainRange& domains, bool encrypt_per_tick = false);

// `not_before` / `not_after` as xs:dateTime in UTC, e.g. "2026-12-16T00:00:00".
std::string permissionsXml(const ProcessRole& role, const std::string& subject_name,
                           const DomainRange& domains, const std::string& not_before,
                           const std::string& not_after);

}  // namespace skyroute
