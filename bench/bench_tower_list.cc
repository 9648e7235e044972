// How fast a cell-tower list of millions of rows is read (`sites_from:`,
// common/tower_list.h), and that it is read without holding it: a list in the
// OpenCelliD format is written to a temporary file (rows spread over a region 200 km
// wide, about 1 % of them on the 10 km x 4 km map plus its 2 km margin), then read
// `--repetitions` times; the median time, the rows per second and the peak resident
// memory before and after reading are printed. Plain and gzip-compressed.
#include <sys/resource.h>
#include <zlib.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "common/rng.h"
#include "common/tower_list.h"

namespace {

long peakResidentKb() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss;
}

void writeList(const std::string& path, long long rows, bool gzip) {
  skyroute::Rng rng(7, "bench.towers");
  gzFile out = gzopen(path.c_str(), gzip ? "wb6" : "wbT");  // T: plain
  gzputs(out,
         "radio,mcc,net,area,cell,unit,lon,lat,range,samples,changeable,created,updated,"
         "averageSignal\n");
  char row[256];
  double lat = 0.0, lon = 0.0;
  for (long long i = 0; i < rows; ++i) {
    // The three sectors of a mast (rows i / 3) share its network and stand near it.
    if (i % 3 == 0) lat = 2.0 + 1.8 * rng.uniform01(), lon = 100.8 + 1.8 * rng.uniform01();
    std::snprintf(row, sizeof row,
                  "LTE,502,%d,%lld,%lld,%lld,%.6f,%.6f,1000,%d,1,1262304000,1262307600,0\n",
                  12 + static_cast<int>((i / 3) % 3), 10000 + i % 500, (i / 3) << 8 | (i % 3),
                  i % 504, lon, lat, 1 + static_cast<int>(i % 9));
    gzputs(out, row);
  }
  gzclose(out);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Reads a generated OpenCelliD tower list of N rows and prints the median time"};
  long long rows = 2'000'000;
  int repetitions = 5;
  app.add_option("--rows", rows, "Rows of the list")->capture_default_str();
  app.add_option("--repetitions", repetitions, "Reads per format")->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  const skyroute::MapProjection projection({2.9, 101.74}, 10000, 4000);
  const skyroute::Grid grid(40, 16, 250);
  for (const bool gzip : {false, true}) {
    const std::string path = (std::filesystem::temp_directory_path() /
                              (gzip ? "bench_towers.csv.gz" : "bench_towers.csv"))
                                 .string();
    writeList(path, rows, gzip);
    const long before_kb = peakResidentKb();
    std::vector<double> seconds;
    skyroute::TowerSelection selection;
    std::size_t sites = 0;
    for (int r = 0; r < repetitions; ++r) {
      skyroute::TowerListSpec spec;
      spec.path = path;
      const auto start = std::chrono::steady_clock::now();
      sites = skyroute::readTowerList(spec, projection, grid, selection).size();
      seconds.push_back(
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    }
    std::sort(seconds.begin(), seconds.end());
    const double median = seconds[seconds.size() / 2];
    std::printf(
        "%s list, %lld rows (%.0f MB): median %.3f s, %.2f M rows/s; kept %lld cells as %zu sites; "
        "peak resident memory %.1f MB before reading, %.1f MB after\n",
        gzip ? "gzip" : "plain", rows, static_cast<double>(std::filesystem::file_size(path)) / 1e6,
        median, static_cast<double>(rows) / median / 1e6, selection.cells, sites,
        static_cast<double>(before_kb) / 1024.0, static_cast<double>(peakResidentKb()) / 1024.0);
    std::filesystem::remove(path);
  }
  return 0;
}
