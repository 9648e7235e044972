// The empirical fit behind `skyroute channel fit`: known coefficients recovered from
// synthetic measurements, the fit file read back by a YAML reader, bad CSV named.
#include "cellular_channel/channel_fit.h"

#include <cmath>
#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

namespace skyroute {
namespace {

TEST(ChannelFit, RecoversKnownCoefficientsFromSyntheticMeasurements) {
  // RSRP = -40 - 20 log10(r) - 0.01 h, RSRQ = -2 - 4 log10(r) - 0.02 h, with +-0.5 dB
  // alternating noise, so the residual RMSE is 0.5 dB.
  std::vector<DroneMeasurement> rows;
  int k = 0;
  for (const double h : {10.0, 40.0, 70.0, 100.0}) {
    for (double d = 20; d <= 1000; d += 10) {
      const double r = std::sqrt(d * d + h * h);
      const double noise = (k++ % 2 == 0) ? 0.5 : -0.5;
      rows.push_back({k % 3 == 0 ? "cell-a" : "cell-b", d, h,
                      -40 - 20 * std::log10(r) - 0.01 * h + noise,
                      -2 - 4 * std::log10(r) - 0.02 * h - noise});
    }
  }
  const ChannelFit fit = fitEmpiricalModel(rows, {});
  EXPECT_NEAR(fit.rsrp.fit.intercept_db, -40.0, 0.05);
  EXPECT_NEAR(fit.rsrp.fit.log_distance_db, -20.0, 0.02);
  EXPECT_NEAR(fit.rsrp.fit.height_db_per_m, -0.01, 0.001);
  EXPECT_NEAR(fit.rsrq.fit.log_distance_db, -4.0, 0.02);
  EXPECT_NEAR(fit.rsrp.train_rmse_db, 0.5, 0.01);
  EXPECT_NEAR(fit.rsrp.cv_rmse_db, 0.5, 0.02);
  EXPECT_EQ(fit.rows, rows.size());
  EXPECT_THAT(fitYaml(fit, "synthetic.csv", {}),
              ::testing::HasSubstr("rsrp: {intercept_db: -39.98"));
}

// The fit file is YAML a reader accepts whatever the data path holds: a colon, quotes, a
// '#' and a backslash would each break hand-written YAML.
TEST(ChannelFit, TheFitFileReadsBackWhateverTheDataPathHolds) {
  std::vector<DroneMeasurement> rows;
  for (double d = 50; d <= 1000; d += 50) {
    for (const double h : {20.0, 60.0}) {
      const double r = std::sqrt(d * d + h * h);
      rows.push_back({"cell \"a\"", d, h, -30 - 20 * std::log10(r), -1 - 5 * std::log10(r)});
    }
  }
  const ChannelFit fit = fitEmpiricalModel(rows, {});
  const std::string path = "runs: 2024 #1/\"drone\" log\\x.csv";
  const YAML::Node yaml = YAML::Load(fitYaml(fit, path, {}));
  EXPECT_EQ(yaml["data"].as<std::string>(), path);
  EXPECT_EQ(yaml["model"].as<std::string>(), "empirical_fit");
  EXPECT_EQ(yaml["rows"].as<std::size_t>(), rows.size());
  EXPECT_NEAR(yaml["parameters"]["rsrp"]["intercept_db"].as<double>(), -30.0, 1e-4);
  EXPECT_NEAR(yaml["parameters"]["rsrp"]["log_distance_db"].as<double>(), -20.0, 1e-4);
  EXPECT_NEAR(yaml["parameters"]["rsrq"]["log_distance_db"].as<double>(), -5.0, 1e-4);
  EXPECT_EQ(yaml["validation"]["folds"].as<int>(), fit.folds);
  EXPECT_TRUE(yaml["validation"]["rsrp_cell_offsets_db"]["cell \"a\""].IsDefined());
}

TEST(ChannelFit, AWrongLayoutIsNamed) {
  const std::string path = ::testing::TempDir() + "/wrong_layout.csv";
  std::ofstream(path) << "enb,distance,height,rsrp\n1,100,50,-80\n";
  try {
    readMeasurementsCsv(path);
    FAIL() << "no error";
  } catch (const FitError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr(":1: no column 'enb_id'; expected the layout "
                                               "enb_id,distance_2d_m,elevation_angle_deg,"));
  }
  std::ofstream(path) << "enb_id,distance_2d_m,elevation_angle_deg,height_m,rsrp_dbm,rsrq_db\n"
                      << "1,100,3,50,-80,-9\n1,abc,3,50,-80,-9\n";
  try {
    readMeasurementsCsv(path);
    FAIL() << "no error";
  } catch (const FitError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr(":3: distance_2d_m is not a number: 'abc'"));
  }
}

// Rows no drone can measure are refused with their line, before they bend the fit.
TEST(ChannelFit, NonPhysicalRowsAreRefusedWithTheirLine) {
  const std::string path = ::testing::TempDir() + "/non_physical.csv";
  const std::string header = "enb_id,distance_2d_m,elevation_angle_deg,height_m,rsrp_dbm,rsrq_db\n";
  const std::pair<const char*, const char*> cases[] = {
      {"1,1e308,3,50,-80,-9", ":3: distance_2d_m = 1e+308 is not a physical value"},
      {"1,0,3,50,-80,-9", ":3: distance_2d_m = 0 is not a physical value"},
      {"1,-5,3,50,-80,-9", ":3: distance_2d_m = -5 is not a physical value"},
      {"1,100,3,1e300,-80,-9", ":3: height_m = 1e+300 is not a physical value"},
      {"1,100,3,50,20,-9", ":3: rsrp_dbm = 20 is not a physical value"},
      {"1,100,3,50,-80,inf", ":3: rsrq_db is not a number: 'inf'"},
  };
  for (const auto& [row, message] : cases) {
    std::ofstream(path) << header << "1,100,3,50,-80,-9\n" << row << "\n";
    try {
      readMeasurementsCsv(path);
      ADD_FAILURE() << "no error for " << row;
    } catch (const FitError& e) {
      EXPECT_THAT(e.what(), ::testing::HasSubstr(path + message)) << row;
    }
  }
}

}  // namespace
}  // namespace skyroute
