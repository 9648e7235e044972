// What each program loads at start: none links libtorch, whose ~290 libraries cost
// about 0.6 s and 150 MB a start; the deep learners' module is opened only by a run that
// names DQN or PPO (learner/deep_module.h).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/apps/process_test_util.h"

namespace skyroute {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

TEST(LinkedLibraries, NoProgramLinksLibtorch) {
  for (const char* program : {"skyroute", "skyroute-render", "skyroute-world", "skyroute-channel",
                              "skyroute-learner", "skyroute-recorder"}) {
    const auto r = test::runCommand(std::string("ldd ") + SKYROUTE_BIN_DIR + "/" + program);
    ASSERT_EQ(r.status, 0) << program << ": " << r.output;
    EXPECT_THAT(r.output, HasSubstr("libfastrtps")) << program;  // ldd listed the libraries
    EXPECT_THAT(r.output, Not(HasSubstr("libtorch"))) << program;
    EXPECT_THAT(r.output, Not(HasSubstr("libc10"))) << program;
  }
}

}  // namespace
}  // namespace skyroute
