// `skyroute channel probe` and `skyroute channel fit` as a user runs them.
#include <filesystem>
#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/apps/process_test_util.h"

namespace skyroute {
namespace {

using test::runCommand;
using test::skyroute;
using ::testing::HasSubstr;

TEST(ChannelProbe, PrintsTheLinkOfATr36777ModelAsTheTablesGiveIt) {
  // UMa-AV, 80 m high, 500 m away, 1.8 GHz, site 25 m: P_LoS by hand 0.93002.
  const auto o =
      runCommand(skyroute("channel probe --model tr36777_uma_av --height 80 "
                          "--distance 500 --frequency 1800"));
  ASSERT_EQ(o.status, 0) << o.output;
  EXPECT_THAT(o.output, HasSubstr("LoS probability  0.9300\n"));
  EXPECT_THAT(o.output, HasSubstr("shadowing sigma  2.96 dB"));  // 0.93 x 2.74 + 0.07 x 6
  EXPECT_THAT(o.output, HasSubstr("RSRQ             -8.45 dB (this site alone, load 0.5)"));
  // One site at half load: RSRQ = 1 / (2 + 10 x 0.5) = -8.45 dB.
  EXPECT_THAT(o.output, HasSubstr("SINR "));
}

TEST(ChannelProbe, AnUnknownModelIsBadInput) {
  const auto o = runCommand(skyroute("channel probe --model nonsense --height 80 --distance 10"));
  EXPECT_EQ(o.status, 2);
  EXPECT_THAT(o.output, HasSubstr("unknown channel model 'nonsense'"));
}

TEST(ChannelFit, WritesAFitFileThatTheModelReads) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("skyroute_fit_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  {
    std::ofstream csv(dir / "data.csv");
    csv << "enb_id,distance_2d_m,elevation_angle_deg,height_m,rsrp_dbm,rsrq_db\n";
    csv.precision(12);
    for (const double h : {20.0, 60.0, 100.0}) {
      for (double d = 50; d <= 1000; d += 50) {
        const double r = std::sqrt(d * d + h * h);
        csv << "7," << d << ",0," << h << "," << -30 - 20 * std::log10(r) << ","
            << -1 - 5 * std::log10(r) << "\n";
      }
    }
  }
  const auto o = runCommand(skyroute("channel fit " + (dir / "data.csv").string() + " --out " +
                                     (dir / "fit.yaml").string()));
  ASSERT_EQ(o.status, 0) << o.output;
  EXPECT_THAT(o.output,
              HasSubstr("RSRP = -30.000 -20.000 log10(r) +0.00000 h   RMSE train 0.000 dB"));
  // A scenario that reads the fit file: 1 km out, 20 m high, RSRP = -30 - 20 log10(1000.2).
  std::ifstream small(std::string(SKYROUTE_SOURCE_DIR) + "/tests/data/small.yaml");
  std::ofstream(dir / "s.yaml")
      << small.rdbuf() << "channel: {model: empirical_fit, parameters: {fit_file: fit.yaml}}\n";
  const auto p =
      runCommand(skyroute("channel probe --model empirical_fit --height 20 "
                          "--distance 1000 --scenario " +
                          (dir / "s.yaml").string()));
  ASSERT_EQ(p.status, 0) << p.output;
  EXPECT_THAT(p.output, HasSubstr("RSRP             -90.00 dBm"));
  const auto bad = runCommand(skyroute("channel fit " + (dir / "fit.yaml").string()));
  EXPECT_EQ(bad.status, 2);
  EXPECT_THAT(bad.output, HasSubstr("no column 'enb_id'"));
  std::filesystem::remove_all(dir);
}

// A model named on the command line has no file to point at; a data file that is a
// device or a folder is named as such instead of read forever or misread.
TEST(ChannelCommand, BadModelsAndDataFilesAreNamedPlainly) {
  const auto probe =
      test::runCommand(test::skyroute("channel probe --model nope --height 80 --distance 10"));
  EXPECT_EQ(probe.status, 2);
  EXPECT_THAT(probe.output, HasSubstr("error: channel.model: unknown channel model 'nope'"));
  const auto fit = test::runCommand(test::skyroute("channel fit /dev/zero"));
  EXPECT_EQ(fit.status, 2);
  EXPECT_THAT(fit.output, HasSubstr("/dev/zero: is not a regular file (a device or a pipe)"));
  const std::string small = std::string(SKYROUTE_SOURCE_DIR) + "/tests/data/small.yaml";
  const auto dir =
      std::filesystem::temp_directory_path() / ("skyroute_fitfile_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  for (const std::string& fit_file : {std::string("/dev/zero"), dir.string()}) {
    const std::string scenario = (dir / "s.yaml").string();
    std::ofstream(scenario) << test::readFile(small)
                            << "channel: {model: empirical_fit, parameters: {fit_file: " << fit_file
                            << "}}\n";
    const auto o = test::runCommand(test::skyroute("train " + scenario + " --inproc"));
    EXPECT_EQ(o.status, 2) << fit_file;
    EXPECT_THAT(o.output, HasSubstr("channel.parameters.fit_file: " + fit_file +
                                    (fit_file == dir.string() ? " is a folder, not a file"
                                                              : " is not a regular file")))
        << o.output;
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace skyroute
