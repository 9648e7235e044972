// `skyroute security init`: what it makes is accepted by a reader someone else wrote,
// the `openssl` tool: every identity certificate verifies against the identity CA, every
// signed document against the permissions CA and says what its readable copy says, a
// changed byte fails the check; keys are owner-only; each role is granted exactly its
// topics; an existing folder is never overwritten.
#include "security/dds_documents.h"
#include "security/deployment.h"

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <regex>
#include <set>
#include <sstream>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/error.h"
#include "common/file_io.h"
#include "tests/apps/process_test_util.h"
#include "tests/security/test_deployment.h"

namespace skyroute {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::Not;

class SecurityInit : public test::DeploymentTest {
 protected:
  void SetUp() override {
    test::DeploymentTest::SetUp();
    makeDeployment({180, 230});
  }
  std::string file(const std::string& relative) {
    return readFile((fs::path(deployment_) / relative).string()).value_or("");
  }
  static unsigned modeOf(const std::string& path) {
    struct stat s {};
    EXPECT_EQ(::stat(path.c_str(), &s), 0) << path;
    return s.st_mode & 0777;
  }
};

TEST_F(SecurityInit, TheOpensslToolVerifiesEveryCertificateAndSignedDocument) {
  for (const ProcessRole& role : processRoles()) {
    const RoleFiles f = roleFiles(deployment_, role.name);
    const auto chain =
        test::runCommand("openssl verify -CAfile " + f.identity_ca + " " + f.certificate);
    EXPECT_EQ(chain.status, 0) << chain.output;
    EXPECT_THAT(chain.output, HasSubstr(f.certificate + ": OK"));
    const auto subject = test::runCommand("openssl x509 -noout -subject -in " + f.certificate);
    EXPECT_THAT(subject.output, HasSubstr("subject=CN = " + role.name + ", O = skyroute"));
    for (const auto& [signed_file, readable] :
         {std::pair{f.permissions, role.name + "/permissions.xml"},
          std::pair{f.governance, std::string("governance.xml")}}) {
      const std::string content = (dir_ / "verified.xml").string();
      const auto checked =
          test::runCommand("openssl smime -verify -text -CAfile " + f.permissions_ca + " -in " +
                           signed_file + " -out " + content);
      EXPECT_EQ(checked.status, 0) << checked.output;
      EXPECT_THAT(checked.output, HasSubstr("Verification successful"));
      // S/MIME carries text with CRLF line ends (RFC 5751, 3.1.1).
      std::string verified = readFile(content).value_or("");
      verified.erase(std::remove(verified.begin(), verified.end(), '\r'), verified.end());
      EXPECT_EQ(verified, file(readable)) << signed_file;
    }
  }
  // A document changed after signing fails the check.
  const RoleFiles world = roleFiles(deployment_, "world");
  std::string tampered = readFile(world.permissions).value();
  tampered.replace(tampered.find("skyroute_observation"), 20, "skyroute_action_____");
  const std::string path = (dir_ / "tampered.p7s").string();
  writeFileAtomically(path, tampered);
  EXPECT_NE(test::runCommand("openssl smime -verify -text -CAfile " + world.permissions_ca +
                             " -in " + path + " > /dev/null 2>&1")
                .status,
            0);
}

TEST_F(SecurityInit, KeysAreOwnerOnlyAndNeverPrinted) {
  EXPECT_EQ(modeOf(deployment_), 0700u);
  EXPECT_EQ(modeOf(deployment_ + "/ca/identity_ca_key.pem"), 0600u);
  EXPECT_EQ(modeOf(deployment_ + "/ca/permissions_ca_key.pem"), 0600u);
  for (const ProcessRole& role : processRoles()) {
    EXPECT_EQ(modeOf(deployment_ + "/" + role.name), 0700u);
    EXPECT_EQ(modeOf(roleFiles(deployment_, role.name).private_key), 0600u);
    EXPECT_THAT(file(role.name + "/key.pem"), HasSubstr("BEGIN PRIVATE KEY"));
  }
  EXPECT_THAT(progress_, ::testing::Not(HasSubstr("PRIVATE")));
  EXPECT_THAT(progress_, HasSubstr("security: world (6 topics written, 6 read)"));
  EXPECT_THAT(progress_, HasSubstr("security: launcher (1 topic written, 7 read)"));
}

// The permissions grant the role's topics of transport/process_roles.h and no other, in
// the domains asked for, and deny the rest.
TEST_F(SecurityInit, EachRoleIsGrantedExactlyItsTopics) {
  const std::regex section("<(publish|subscribe)>([\\s\\S]*?)</\\1>");
  const std::regex topic("<topic>([^<]+)</topic>");
  for (const ProcessRole& role : processRoles()) {
    const std::string xml = file(role.name + "/permissions.xml");
    std::set<std::string> granted[2];
    for (auto s = std::sregex_iterator(xml.begin(), xml.end(), section);
         s != std::sregex_iterator(); ++s) {
      const std::string body = (*s)[2];
      for (auto t = std::sregex_iterator(body.begin(), body.end(), topic);
           t != std::sregex_iterator(); ++t)
        granted[(*s)[1] == "publish" ? 0 : 1].insert((*t)[1]);
    }
    EXPECT_EQ(granted[0], std::set<std::string>(role.writes.begin(), role.writes.end()))
        << role.name;
    EXPECT_EQ(granted[1], std::set<std::string>(role.reads.begin(), role.reads.end())) << role.name;
    EXPECT_THAT(xml, HasSubstr("<subject_name>O=skyroute,CN=" + role.name + "</subject_name>"));
    EXPECT_THAT(xml, HasSubstr("<id_range><min>180</min><max>230</max></id_range>"));
    EXPECT_THAT(xml, HasSubstr("<default>DENY</default>"));
  }
  const std::string governance = file("governance.xml");
  EXPECT_THAT(governance, HasSubstr("<allow_unauthenticated_participants>false<"));
  EXPECT_THAT(governance, HasSubstr("<discovery_protection_kind>ENCRYPT<"));
  EXPECT_THAT(governance, HasSubstr("<data_protection_kind>ENCRYPT<"));
}

// The governance's topic rules: each per-tick topic of the lockstep first, its data and
// metadata left to the RTPS message's encryption, read and write access still controlled;
// then every skyroute_* topic encrypted; with encrypt_per_tick only the second.
TEST(Governance, ThePerTickTopicsComeFirstWithTheirPayloadsLeftToTheMessage) {
  const std::regex rule(
      "<topic_expression>([^<]+)</topic_expression>[\\s\\S]*?<enable_read_access_control>("
      "true)<[\\s\\S]*?<enable_write_access_control>(true)<[\\s\\S]*?<metadata_protection_kind>"
      "([A-Z]+)<[\\s\\S]*?<data_protection_kind>([A-Z]+)<");
  const auto rulesOf = [&](const std::string& xml) {
    std::vector<std::string> rules;
    for (auto r = std::sregex_iterator(xml.begin(), xml.end(), rule); r != std::sregex_iterator();
         ++r)
      rules.push_back((*r)[1].str() + " " + (*r)[4].str() + " " + (*r)[5].str());
    return rules;
  };
  const std::string light = governanceXml({0, 232});
  EXPECT_EQ(rulesOf(light),
            (std::vector<std::string>{
                "skyroute_action NONE NONE", "skyroute_observation NONE NONE",
                "skyroute_link_query NONE NONE", "skyroute_link_report NONE NONE",
                "skyroute_fleet_state NONE NONE", "skyroute_fleet_link NONE NONE",
                "skyroute_fleet_states_sent NONE NONE", "skyroute_* ENCRYPT ENCRYPT"}));
  EXPECT_THAT(light, HasSubstr("<rtps_protection_kind>ENCRYPT<"));
  EXPECT_EQ(rulesOf(governanceXml({0, 232}, true)),
            (std::vector<std::string>{"skyroute_* ENCRYPT ENCRYPT"}));
}

TEST_F(SecurityInit, AnExistingFolderIsNeverOverwritten) {
  const std::string before = file("world/key.pem");
  SecurityInitOptions again;
  again.directory = deployment_;
  std::ostringstream progress;
  try {
    initSecurity(again, progress);
    FAIL() << "a second init overwrote the deployment";
  } catch (const UsageError& e) {
    EXPECT_THAT(e.what(), HasSubstr("exists and is not an empty folder; nothing written"));
  }
  EXPECT_EQ(file("world/key.pem"), before);
}

// The command: bad input exits 2 with the reason and writes nothing; --help documents it.
TEST_F(SecurityInit, TheCommandRefusesBadInputWithStatusTwo) {
  const auto again = test::runCommand(test::skyroute("security init " + deployment_));
  EXPECT_EQ(again.status, 2) << again.output;
  EXPECT_THAT(again.output, HasSubstr("exists and is not an empty folder; nothing written"));
  const std::string fresh = (dir_ / "fresh").string();
  for (const char* domains : {"5-2", "0-300", "x", "1-2-3"}) {
    const auto bad = test::runCommand(
        test::skyroute("security init " + fresh + " --domains " + std::string(domains)));
    EXPECT_EQ(bad.status, 2) << domains << ": " << bad.output;
    EXPECT_THAT(bad.output, HasSubstr("--domains " + std::string(domains))) << domains;
    EXPECT_FALSE(fs::exists(fresh)) << domains;
  }
  const auto help = test::runCommand(test::skyroute("security init --help"));
  EXPECT_EQ(help.status, 0);
  EXPECT_THAT(help.output, HasSubstr("--domains"));
  const auto made = test::runCommand(test::skyroute("security init " + fresh + " --days 30"));
  EXPECT_EQ(made.status, 0) << made.output;
  EXPECT_TRUE(fs::exists(fresh + "/recorder/permissions.p7s"));
}

// Issue 30 item 14: a read-only disk printed a raw filesystem_error. A read-only tmpfs in
// a mount namespace of its own (needs CAP_SYS_ADMIN; skipped, saying so, without it).
TEST_F(SecurityInit, AReadOnlyDiskIsNamedNotARawFilesystemError) {
  const fs::path mount_point = dir_ / "readonly";
  fs::create_directories(mount_point);
  if (test::runCommand("unshare -m true").status != 0) {
    GTEST_SKIP() << "unshare -m is not allowed here: no read-only mount to test with";
  }
  const std::string target = (mount_point / "deployment").string();
  const auto o =
      test::runCommand("unshare -m sh -c 'mount -t tmpfs -o ro none " + mount_point.string() +
                       " && " + test::skyroute("security init " + target) + "'");
  EXPECT_EQ(o.status, 1) << o.output;
  EXPECT_THAT(o.output, HasSubstr("error: " + target +
                                  ": cannot write the deployment (Read-only file system)"));
  EXPECT_THAT(o.output, Not(HasSubstr("filesystem error")));
}

}  // namespace
}  // namespace skyroute
