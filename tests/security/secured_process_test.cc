// --security on skyroute's own processes: a role's participant gets exactly the
// endpoints its permissions grant, and one it may not have is refused at start with
// the topic named; a deployment missing on this host, or a role folder not copied to
// it, is bad input (exit 2) named before anything joins the domain.
#include <unistd.h>

#include <filesystem>
#include <sstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/error.h"
#include "idl/skyroute_runPubSubTypes.h"
#include "idl/skyroute_stepPubSubTypes.h"
#include "tests/security/test_deployment.h"
#include "tests/test_domain.h"
#include "transport/dds_node.h"

namespace skyroute {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::Not;

class SecuredProcess : public test::MadeDeploymentTest {
 protected:
  // A second deployment, made as `security init` makes one, beside the test's own.
  std::string otherDeployment() {
    const std::string other = (dir_ / "other").string();
    SecurityInitOptions options;
    options.directory = other;
    std::ostringstream progress;
    initSecurity(options, progress);
    return other;
  }

  const test::HeldDomain held_{140, 40};
  const int domain_ = held_.id();
};

std::string refusal(const std::function<void()>& make) {
  try {
    make();
  } catch (const UsageError& e) {
    return e.what();
  }
  return "not refused";
}

TEST_F(SecuredProcess, ANodeGetsItsRolesEndpointsAndTheOthersAreRefusedByName) {
  DdsNode world("test-world", domain_, qosFilePath(), nullptr, "run", {deployment_, "world"});
  EXPECT_NE(world.makeWriter<msg::LinkQueryPubSubType>(topic::kLinkQuery, profile::kLockstep),
            nullptr);
  EXPECT_NE(
      world.makeRunReader<msg::ActionBatchPubSubType>(topic::kAction, profile::kLockstep, "run"),
      nullptr);
  EXPECT_EQ(refusal([&] {
              world.makeWriter<msg::ActionBatchPubSubType>(topic::kAction, profile::kLockstep);
            }),
            "the world role may not write skyroute_action: its permissions (" + deployment_ +
                "/world/permissions.xml) do not grant it");
  EXPECT_THAT(
      refusal([&] { world.makeReader<msg::PolicyPubSubType>(topic::kPolicy, profile::kRecords); }),
      HasSubstr("the world role may not read skyroute_policy"));
}

TEST_F(SecuredProcess, AMissingDeploymentOrRoleFolderIsNamed) {
  const std::string nowhere = (dir_ / "nowhere").string();
  EXPECT_THAT(refusal([&] {
                DdsNode node("test", domain_, qosFilePath(), nullptr, "", {nowhere, "world"});
              }),
              HasSubstr("--security " + nowhere + ": no such folder"));
  fs::remove_all(fs::path(deployment_) / "channel");
  EXPECT_THAT(refusal([&] {
                DdsNode node("test", domain_, qosFilePath(), nullptr, "", {deployment_, "channel"});
              }),
              HasSubstr("no " + deployment_ + "/channel/identity_ca.pem"));
  EXPECT_THAT(refusal([&] {
                DdsNode node("test", domain_, qosFilePath(), nullptr, "", {deployment_, "pilot"});
              }),
              HasSubstr("no process role 'pilot'"));
}

// Found by the second hostile sweep: a world-readable private key was used without a
// word, and a deployment for other domains was reported as "may not read
// skyroute_policy". Both are refused before the participant exists, naming the cause.
TEST_F(SecuredProcess, AKeyOthersCanReadOrADomainNotGrantedIsRefusedByName) {
  const std::string key = deployment_ + "/world/key.pem";
  fs::permissions(key, fs::perms::others_read | fs::perms::group_read, fs::perm_options::add);
  EXPECT_EQ(refusal([&] {
              DdsNode node("test", domain_, qosFilePath(), nullptr, "", {deployment_, "world"});
            }),
            "--security " + deployment_ + ": " + key +
                " is readable by others (mode 0644); a private key must be its owner's alone "
                "(chmod 600 " +
                key + ")");
  fs::permissions(key, fs::perms::owner_read | fs::perms::owner_write, fs::perm_options::replace);
  fs::remove_all(deployment_);
  makeDeployment({3, 7});
  EXPECT_EQ(refusal([&] {
              DdsNode node("test", domain_, qosFilePath(), nullptr, "", {deployment_, "world"});
            }),
            "--security " + deployment_ + ": the deployment grants DDS domains 3-7, not domain " +
                std::to_string(domain_) +
                " (make one with `skyroute security init DIR --domains` covering it, or run on "
                "a domain it grants)");
}

// Found by the second hostile sweep: a role folder of another deployment waited 30 s,
// then said "sent no heartbeat". A local role folder of another deployment is refused
// before anything starts, naming it.
TEST_F(SecuredProcess, ARoleFolderOfAnotherDeploymentIsRefusedBeforeTheRun) {
  const std::string other = otherDeployment();
  const fs::path world = fs::path(deployment_) / "world";
  fs::remove_all(world);
  fs::copy(fs::path(other) / "world", world);
  const std::string scenario = std::string(SKYROUTE_SOURCE_DIR) + "/tests/data/small.yaml";
  const auto run = test::runCommand(
      test::skyroute("launch " + scenario + " --security " + deployment_ +
                     " --algo optimal --seeds 1 --quiet --out " + (dir_ / "out").string()));
  EXPECT_EQ(run.status, 2) << run.output;
  EXPECT_THAT(run.output, HasSubstr("error: --security " + deployment_ + ": " + deployment_ +
                                    "/world/identity_ca.pem is not the identity CA of the "
                                    "launcher's role folder: the world folder is of another "
                                    "deployment (copy it from this one)"));
  EXPECT_FALSE(fs::exists(dir_ / "out" / "logs"));
}

// The operator copied the channel's folder where the world's belongs: the world's first
// endpoint the channel may not have (it subscribes to the radio map first) is named,
// with exit status 2.
TEST_F(SecuredProcess, AProcessWithAnotherRolesFilesStopsAtStartNamingTheTopic) {
  const fs::path world = fs::path(deployment_) / "world";
  fs::remove_all(world);
  fs::copy(fs::path(deployment_) / "channel", world);
  const std::string scenario = std::string(SKYROUTE_SOURCE_DIR) + "/tests/data/small.yaml";
  const auto run = test::runCommand(std::string(SKYROUTE_BIN_DIR) + "/skyroute-world " + scenario +
                                    " --domain " + std::to_string(domain_) +
                                    " --timeout 5 --security " + deployment_);
  EXPECT_EQ(run.status, 2) << run.output;
  EXPECT_THAT(run.output, HasSubstr("error: the world role may not read skyroute_radio_map"));
}

TEST_F(SecuredProcess, LaunchChecksEveryLocalRoleFolderBeforeStartingAnything) {
  fs::remove_all(fs::path(deployment_) / "learner");
  const std::string scenario = std::string(SKYROUTE_SOURCE_DIR) + "/tests/data/small.yaml";
  const auto run = test::runCommand(test::skyroute(
      "launch " + scenario + " --security " + deployment_ + " --out " + (dir_ / "out").string()));
  EXPECT_EQ(run.status, 2) << run.output;
  EXPECT_THAT(run.output, HasSubstr("no " + deployment_ + "/learner/"));
  EXPECT_FALSE(fs::exists(dir_ / "out" / "logs"));
  // --via: that process's folder is on its host, not checked here.
  const auto via = test::runCommand(test::skyroute(
      "launch " + scenario + " --security " + deployment_ +
      " --via 'learner=env' --algo optimal --seeds 1 --quiet --out " + (dir_ / "via").string()));
  // The learner finds no folder of its own: its bad input (exit 2) is the run's.
  EXPECT_EQ(via.status, 2) << via.output;
  EXPECT_THAT(via.output, HasSubstr("learner"));
}

// Issue 30 item 13: a process on another host whose copy of the role folder is another
// deployment's never authenticates, so it sends no heartbeat: the launcher waited
// --timeout and said only that. Its first log line names its identity CA; the launcher
// compares it with its own and names the other deployment at once, exit 2. The other
// host is played by a --via prefix that hands the process another deployment's folder.
TEST_F(SecuredProcess, AProcessOnAnotherHostWithAnotherDeploymentIsNamedAtOnce) {
  const std::string other = otherDeployment();
  const std::string scenario = std::string(SKYROUTE_SOURCE_DIR) + "/tests/data/small.yaml";
  const std::string via =
      std::string(SKYROUTE_SOURCE_DIR) + "/tests/security/another_deployment_via.sh " + other;
  const auto run = test::runCommand(test::skyroute(
      "launch " + scenario + " --security " + deployment_ + " --via 'world=" + via +
      "' --algo optimal --seeds 1 --quiet --timeout 60 --out " + (dir_ / "out").string()));
  EXPECT_EQ(run.status, 2) << run.output;
  EXPECT_THAT(run.output, HasSubstr("skyroute-world cannot authenticate: its role folder is of "
                                    "another deployment (identity CA fnv1a64:"));
  EXPECT_THAT(run.output, Not(HasSubstr("sent no heartbeat")));  // not after --timeout
}

// Issue 30 item 13: under load a secured launch could hang at its start, two processes
// waiting for each other for ever (a DDS Security handshake that Fast DDS 2.9 does not
// restart), until --timeout failed the run. Now ten seconds in which every process only
// waits is a stalled start: every process is started again, saying so, and the run ends
// with the in-process bits. The stall is played by a --via prefix that starts the
// channel once under another run id (up on the domain, heard by no one). A real stall
// of the second start under load would make a third; that is allowed.
TEST_F(SecuredProcess, AStartThatStallsIsStartedAgainAndGivesTheInProcessResults) {
  const std::string scenario = std::string(SKYROUTE_SOURCE_DIR) + "/tests/data/small.yaml";
  const std::string via = std::string(SKYROUTE_SOURCE_DIR) +
                          "/tests/security/stalled_once_via.sh " + (dir_ / "stalled-once").string();
  const std::string args = " --algo qlearning,optimal --seeds 1-2 --quiet";
  const fs::path out = dir_ / "out";
  const auto run = test::runCommand(test::skyroute(
      "launch " + scenario + args + " --security " + deployment_ + " --via 'channel=" + via +
      "' --record " + (out / "run.db").string() + " --out " + out.string()));
  ASSERT_EQ(run.status, 0) << run.output;
  EXPECT_THAT(run.output,
              HasSubstr("the secured start stalled: every process has waited 10.0 s for its "
                        "peers and the run has not begun (skyroute-channel is up but the "
                        "launcher never heard it: their DDS Security handshake did not finish; "
                        "Fast DDS 2.9 does not restart a stalled handshake); starting every "
                        "process again (attempt 2 of 3)"));
  EXPECT_TRUE(fs::exists(out / "logs" / "skyroute-channel.attempt-1.log"));
  EXPECT_TRUE(fs::exists(out / "logs" / "skyroute-channel.log"));
  EXPECT_TRUE(fs::exists(out / "run.db"));
  const auto single = test::runCommand(
      test::skyroute("train " + scenario + args + " --inproc --out " + (dir_ / "single").string()));
  ASSERT_EQ(single.status, 0) << single.output;
  for (const char* file : {"summary.json", "curves.csv", "paths.csv"})
    EXPECT_EQ(test::readFile(out / file), test::readFile(dir_ / "single" / file)) << file;
}

}  // namespace
}  // namespace skyroute
