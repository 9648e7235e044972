// Running the real binaries from a test: exit status, output, timing, and checking
// that no process of a run is left behind.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <thread>

#include <gtest/gtest.h>

namespace skyroute::test {

// A fresh directory per test (named by suite, test and pid), removed afterwards.
class TempDirTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = std::filesystem::temp_directory_path() /
           ("skyroute_" + std::string(info->test_suite_name()) + "_" + info->name() + "_" +
            std::to_string(::getpid()));
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::filesystem::path dir_;
};

struct Outcome {
  int status = -1;     // exit status, -1 when killed by a signal
  std::string output;  // stdout and stderr
  double seconds = 0.0;
};

inline Outcome runCommand(const std::string& command) {
  const auto started = std::chrono::steady_clock::now();
  Outcome outcome;
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  char buffer[4096];
  for (std::size_t n; (n = fread(buffer, 1, sizeof buffer, pipe)) > 0;)
    outcome.output.append(buffer, n);
  const int status = pclose(pipe);
  outcome.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  outcome.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return outcome;
}

// runCommand, also noting when `needle` first appeared in the output (as it is written,
// not when the command ends).
struct WatchedOutcome {
  Outcome outcome;
  std::optional<std::chrono::steady_clock::time_point> seen_at;
};
inline WatchedOutcome runCommandWatching(const std::string& command, const std::string& needle) {
  WatchedOutcome watched;
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  for (int c; (c = fgetc(pipe)) != EOF;) {
    watched.outcome.output.push_back(static_cast<char>(c));
    if (!watched.seen_at && watched.outcome.output.find(needle) != std::string::npos)
      watched.seen_at = std::chrono::steady_clock::now();
  }
  const int status = pclose(pipe);
  watched.outcome.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return watched;
}

inline std::string skyroute(const std::string& arguments) {
  return std::string(SKYROUTE_BIN_DIR) + "/skyroute " + arguments;
}

inline std::string readFile(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// A pkill / pgrep pattern that does not match the shell running it: "[k]illtest".
inline std::string pgrepPattern(const std::string& text) {
  return "[" + text.substr(0, 1) + "]" + text.substr(1);
}

// Processes whose command line mentions `marker` (a run id), other than this test.
inline int processesMentioning(const std::string& marker) {
  const Outcome o = runCommand("pgrep -f -- '" + pgrepPattern(marker) + "' | wc -l");
  return std::stoi(o.output);
}

// The pid of the one process whose command line matches the regular expression `what`
// ("skyroute-world .*run-7"); -1 when there is none.
inline int pidOf(const std::string& what) {
  const Outcome o = runCommand("pgrep -f -- '" + pgrepPattern(what) + "'");
  return o.status == 0 ? std::stoi(o.output) : -1;
}

// tests/data/small.yaml with `episodes` episodes per learner, written into `dir`.
inline std::string smallScenario(const std::filesystem::path& dir, int episodes) {
  const std::string path = (dir / "small.yaml").string();
  std::string text = readFile(std::string(SKYROUTE_SOURCE_DIR) + "/tests/data/small.yaml");
  text.replace(text.find("episodes: 200"), 13, "episodes: " + std::to_string(episodes));
  std::ofstream(path) << text;
  return path;
}

// A run's result files in `a` and `b` are there and the same, byte for byte.
inline void expectSameResultFiles(const std::filesystem::path& a, const std::filesystem::path& b) {
  for (const char* file : {"curves.csv", "paths.csv", "summary.json"}) {
    const std::string left = readFile(a / file);
    EXPECT_FALSE(left.empty()) << file;
    EXPECT_TRUE(left == readFile(b / file)) << file << " differs between " << a << " and " << b;
  }
}

// Polls (up to 60 s) until the file at `log` holds `line`; false if it never does. A
// minute: a run of the small map takes seconds alone, and several times that
// when the suite's other runs share the cores (15 s was too little under `ctest -j2`
// once every `skyroute` process loads libtorch, about 0.7 s and 170 MB at start).
inline bool waitForLogLine(const std::filesystem::path& log, const std::string& line) {
  for (int i = 0; i < 1200; ++i) {
    if (readFile(log).find(line) != std::string::npos) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return false;
}

}  // namespace skyroute::test
