// A small generated drive-test log in the layout of shared/data/a2g_lte_drive_test/,
// with values known by construction, for the measured_map tests (which must not need
// the real files). Cells 1 and 2 are logged on a 50 m lattice over x < 2500 m of the
// small test map: cell 1 serving at -70 dBm / -8 dB at 60 m and -80 dBm / -12 dB at
// 100 m, cell 2 detected at -90 dBm / -15 dB at both. Nothing is logged east of 2500 m.
#pragma once

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

namespace skyroute::test {

inline constexpr double kLogOriginLatitude = 2.9;
inline constexpr double kLogOriginLongitude = 101.7;

inline void writeDriveTestLogs(const std::filesystem::path& directory) {
  std::filesystem::create_directories(directory);
  constexpr double kDegree = 3.14159265358979323846 / 180.0;
  constexpr double kEarth = 6371008.8;
  for (const auto& [file, rsrp, rsrq] :
       {std::tuple{"60m.csv", -70.0, -8.0}, std::tuple{"100m.csv", -80.0, -12.0}}) {
    std::ofstream out(directory / file);
    out << "Time,Latitude,Longitude,Physical cell identity (LTE detected) - 1,"
           "RSRP (LTE detected) - 1,RSRQ (LTE detected) - 1,Physical cell identity (LTE pcell),"
           "RSRP (LTE pcell),RSRQ (LTE pcell)\n";
    out << "00:00:00.000,,,,,,,,\n";  // a row without position is skipped
    for (double x = 0; x < 2500; x += 50) {
      for (double y = 0; y <= 1500; y += 50) {
        char line[256];
        std::snprintf(
            line, sizeof line, "00:00:01.000,%.10f,%.10f,2,-90.0,-15.0,1,%.1f,%.1f\n",
            kLogOriginLatitude + y / (kEarth * kDegree),
            kLogOriginLongitude + x / (kEarth * kDegree * std::cos(kLogOriginLatitude * kDegree)),
            rsrp, rsrq);
        out << line;
      }
    }
  }
  std::ofstream(directory / "notes.txt") << "not a log: ignored\n";
}

// The channel section and origin that put the small map over the generated log.
inline std::string withMeasuredMap(std::string small_yaml, const std::filesystem::path& logs) {
  const auto replace = [&](const std::string& from, const std::string& to) {
    small_yaml.replace(small_yaml.find(from), from.size(), to);
  };
  replace("cell_size_m: 250}",
          "cell_size_m: 250, origin: {latitude_deg: 2.9, longitude_deg: 101.7}}");
  replace("{name: W,", "{name: W, pci: 1,");
  replace("{name: C,", "{name: C, pci: 2,");
  return small_yaml + "channel:\n  model: measured_map\n  parameters: {data: \"" + logs.string() +
         "\", radius_m: 60, altitude_gap_m: 40}\n";
}

}  // namespace skyroute::test
