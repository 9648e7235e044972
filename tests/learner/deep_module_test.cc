// The deep learners' module as the learner registry opens it (learner/deep_module.h):
// never opened unless a deep learner is asked for; refused by name before a run starts
// when it cannot be opened; opened, it builds DQN and PPO by name, reads learning.deep,
// and runs OpenBLAS on one thread although libtorch stays out of the program's scope.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include <dlfcn.h>

#include "common/error.h"
#include "learner/algorithms.h"
#include "learner/deep_module.h"
#include "tests/test_scenarios.h"
#include "tests/test_world.h"

namespace skyroute {
namespace {

using ::testing::ExitedWithCode;
using ::testing::HasSubstr;

bool moduleMapped() {
  std::ifstream maps("/proc/self/maps");
  std::stringstream text;
  text << maps.rdbuf();
  return text.str().find(kDeepModuleFile) != std::string::npos;
}

// Each case runs in a fresh copy of this program ("threadsafe" death tests re-execute
// it), since a process opens the module once.
void checkInFreshProcess(const std::vector<std::string>& algorithms) {
  setenv("SKYROUTE_DEEP_MODULE", "/nonexistent/libskyroute_deep.so", 1);
  try {
    checkLearners(algorithms, test::tinyScenario());
  } catch (const UsageError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    std::_Exit(2);
  }
  std::_Exit(moduleMapped() ? 1 : 0);
}

TEST(DeepModule, IsNeverOpenedForARunWithoutADeepLearner) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_EXIT(checkInFreshProcess({"qlearning", "dyna_q", "optimal"}), ExitedWithCode(0), "");
}

TEST(DeepModule, OneThatCannotBeOpenedIsNamedBeforeARunStarts) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_EXIT(checkInFreshProcess({"qlearning", "dqn"}), ExitedWithCode(2),
              "--algo dqn needs the deep learners' module libskyroute_deep.so: cannot open "
              "/nonexistent/libskyroute_deep.so");
}

// The registry names and colours the deep learners in every build.
TEST(DeepModule, TheDeepLearnersAreInTheTableOfEveryBuild) {
  ASSERT_NE(findAlgorithm("dqn"), nullptr);
  EXPECT_EQ(findAlgorithm("dqn")->kind, AlgorithmKind::kDeep);
  EXPECT_EQ(displayName("ppo"), "PPO");
  EXPECT_EQ(colourOf("dqn"), 8);
  EXPECT_EQ(colourOf("ppo"), 9);
  EXPECT_EQ(colourOf("optimal"), -1);
}

#ifdef SKYROUTE_HAVE_TORCH
TEST(DeepModule, BuildsTheDeepLearnersByNameAndPinsOpenBlasToOneThread) {
  test::TestWorld t(test::kCorridorYaml);
  for (const char* name : {"dqn", "ppo"}) {
    const auto learner = makeLearner(name, t.scenario, t.world, 1, 2);
    EXPECT_EQ(learner->envs(), 2) << name;
  }
  EXPECT_TRUE(moduleMapped());
  // Opened locally, libtorch's BLAS is not in the program's global scope: a look-up
  // through RTLD_DEFAULT finds nothing, and the module's own look-up pins it.
  EXPECT_EQ(dlsym(RTLD_DEFAULT, "openblas_set_num_threads"), nullptr);
  EXPECT_EQ(deepModule("the test").blas_threads(), 1);
}

TEST(DeepModule, ReadsTheDeepBlockBeforeARunStarts) {
  const Scenario bad = test::tinyScenario("learning:\n  deep: {layers: 3}\n");
  try {
    checkLearners({"ppo"}, bad);
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr("tiny.yaml:11:10: learning.deep.layers: unknown key"));
  }
  EXPECT_NO_THROW(checkLearners({"qlearning"}, bad));  // only the module reads the block
}
#endif

}  // namespace
}  // namespace skyroute
