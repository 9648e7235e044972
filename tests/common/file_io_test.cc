// Writing outputs: found by the second hostile sweep, where a FIFO, a symbolic link and
// /dev/full given as --out were replaced by regular files (as root), and an output that
// was also the input destroyed it. Special files are refused and left as they are, a
// link to a regular file is written through and kept, an output that is an input is
// refused before anything is written.
#include "common/file_io.h"

#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/error.h"

namespace skyroute {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

class OutputFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("skyroute_output_files_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  static std::string contents(const std::string& file) {
    std::ifstream in(file);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
  }
  static std::string writeError(const std::string& file) {
    try {
      writeFileAtomically(file, "new");
    } catch (const std::runtime_error& e) {
      return e.what();
    }
    return "written";
  }

  fs::path dir_;
};

TEST_F(OutputFiles, ARegularFileOrNothingIsWrittenInPlace) {
  EXPECT_EQ(writeTarget(path("new.txt")), path("new.txt"));
  writeFileAtomically(path("new.txt"), "one");
  EXPECT_EQ(writeTarget(path("new.txt")), path("new.txt"));
  writeFileAtomically(path("new.txt"), "two");
  EXPECT_EQ(contents(path("new.txt")), "two");
}

TEST_F(OutputFiles, ALinkToARegularFileIsWrittenThroughAndKept) {
  writeFileAtomically(path("target.txt"), "old");
  fs::create_symlink(path("target.txt"), path("link.txt"));
  EXPECT_EQ(writeTarget(path("link.txt")), fs::canonical(path("target.txt")).string());
  writeFileAtomically(path("link.txt"), "through");
  EXPECT_TRUE(fs::is_symlink(path("link.txt")));
  EXPECT_EQ(contents(path("target.txt")), "through");
  writeStreamAtomically(path("link.txt"), [](std::ostream& out) { out << "streamed"; });
  EXPECT_TRUE(fs::is_symlink(path("link.txt")));
  EXPECT_EQ(contents(path("target.txt")), "streamed");
}

TEST_F(OutputFiles, APipeADeviceAFolderOrADanglingLinkIsRefusedAndLeftAsItIs) {
  ASSERT_EQ(mkfifo(path("fifo").c_str(), 0600), 0);
  EXPECT_EQ(writeError(path("fifo")),
            path("fifo") +
                ": is not a regular file (a device, a pipe or a socket); skyroute writes only "
                "regular files and never replaces another kind");
  EXPECT_TRUE(fs::is_fifo(path("fifo")));
  EXPECT_FALSE(fs::exists(path("fifo") + ".tmp"));
  EXPECT_THAT(writeError("/dev/full"), HasSubstr("/dev/full: is not a regular file"));
  EXPECT_TRUE(fs::is_character_file("/dev/full"));
  EXPECT_THAT(writeError(dir_.string()), HasSubstr(": is a folder, not a file"));
  fs::create_symlink(path("nowhere"), path("dangling"));
  EXPECT_THAT(writeError(path("dangling")), HasSubstr("a symbolic link to nothing"));
  EXPECT_TRUE(fs::is_symlink(path("dangling")));
  try {
    checkOutputFile(path("fifo"), "--out");
    FAIL() << "a FIFO was accepted as an output";
  } catch (const UsageError& e) {
    EXPECT_THAT(e.what(), HasSubstr("--out " + path("fifo") + ": is not a regular file"));
  }
}

TEST_F(OutputFiles, AnOutputThatIsAnInputIsRefused) {
  writeFileAtomically(path("run.db"), "run");
  fs::create_symlink(path("run.db"), path("alias.db"));
  const auto refused = [&](const std::string& out) {
    try {
      checkOutputIsNoInput(out, {"", path("other.db"), path("run.db")}, "--out");
    } catch (const UsageError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(refused(path("run.db")), "--out " + path("run.db") + ": is also an input (" +
                                         path("run.db") +
                                         "); writing it would destroy what is read: choose "
                                         "another path");
  EXPECT_THAT(refused(path("alias.db")), HasSubstr("is also an input"));
  EXPECT_THAT(refused(dir_.string() + "/./run.db"), HasSubstr("is also an input"));
  EXPECT_EQ(refused(path("run.mcap")), "accepted");
  EXPECT_EQ(contents(path("run.db")), "run");
}

}  // namespace
}  // namespace skyroute
