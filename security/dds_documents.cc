#include "security/dds_documents.h"

#include "transport/topics.h"

namespace skyroute {
namespace {

std::string domainsXml(const DomainRange& domains, const char* indent) {
  return std::string(indent) + "<domains><id_range><min>" + std::to_string(domains.min) +
         "</min><max>" + std::to_string(domains.max) + "</max></id_range></domains>\n";
}

std::string topicsXml(const char* element, const std::vector<std::string>& topics) {
  if (topics.empty()) return "";
  std::string xml = std::string("        <") + element + ">\n          <topics>\n";
  for (const std::string& topic : topics) xml += "            <topic>" + topic + "</topic>\n";
  return xml + "          </topics>\n        </" + element + ">\n";
}

}  // namespace

std::string governanceXml(const DomainRange& domains, bool encrypt_per_tick) {
  const auto rule = [](const std::string& expression, const char* payload) {
    return "        <topic_rule>\n          <topic_expression>" + expression +
           "</topic_expression>\n"
           R"(          <enable_discovery_protection>true</enable_discovery_protection>
          <enable_liveliness_protection>true</enable_liveliness_protection>
          <enable_read_access_control>true</enable_read_access_control>
          <enable_write_access_control>true</enable_write_access_control>
          <metadata_protection_kind>)" +
           payload + "</metadata_protection_kind>\n          <data_protection_kind>" + payload +
           "</data_protection_kind>\n        </topic_rule>\n";
  };
  // The first rule a topic matches is its own (OMG DDS Security 9.4.1.2.7): the per-tick
  // topics before the rest.
  std::string rules;
  if (!encrypt_per_tick)
    for (const char* topic : topic::kPerTick) rules += rule(topic, "NONE");
  rules += rule("skyroute_*", "ENCRYPT");
  return R"(<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_governance.xsd">
  <domain_access_rules>
    <domain_rule>
)" + domainsXml(domains, "      ") +
         R"(      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>
      <enable_join_access_control>true</enable_join_access_control>
      <discovery_protection_kind>ENCRYPT</discovery_protection_kind>
      <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>
      <rtps_protection_kind>ENCRYPT</rtps_protection_kind>
      <topic_access_rules>
)" + rules +
         R"(      </topic_access_rules>
    </domain_rule>
  </domain_access_rules>
</dds>
)";
}

std::string permissionsXml(const ProcessRole& role, const std::string& subject_name,
                           const DomainRange& domains, const std::string& not_before,
                           const std::string& not_after) {
  return R"(<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_permissions.xsd">
  <permissions>
    <grant name=")" +
         role.name + R"(">
      <subject_name>)" +
         subject_name + R"(</subject_name>
      <validity>
        <not_before>)" +
         not_before + "</not_before>\n        <not_after>" + not_after +
         R"(</not_after>
      </validity>
      <allow_rule>
)" + domainsXml(domains, "        ") +
         topicsXml("publish", role.writes) + topicsXml("subscribe", role.reads) +
         R"(      </allow_rule>
      <default>DENY</default>
    </grant>
  </permissions>
</dds>
)";
}

}  // namespace skyroute
