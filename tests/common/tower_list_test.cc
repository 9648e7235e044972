// The tower-list reader against what the second hostile sweep gave it: one endless line
// (plain and gzip), a gzip stream cut at a line end or with a wrong CRC, a device, a
// folder and a pipe as the list, a UTF-8 byte-order mark, old Mac line endings, an empty
// file name and fields of megabytes in the error line.
#include <sys/stat.h>
#include <zlib.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/error.h"
#include "common/geo.h"
#include "common/scenario.h"
#include "common/tower_list.h"

namespace skyroute {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

const char* const kHeader =
    "radio,mcc,net,area,cell,unit,lon,lat,range,samples,changeable,created,updated,"
    "averageSignal";
const char* const kRow = "LTE,502,12,1,15616257,30,101.75,2.91,1000,5,1,0,0,0";

class TowerListInput : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("skyroute_tower_input_" +
            std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string write(const std::string& name, const std::string& text) const {
    const std::string path = (dir_ / name).string();
    std::ofstream(path, std::ios::binary) << text;
    return path;
  }
  std::string writeGzip(const std::string& name, const std::string& text) const {
    const std::string path = (dir_ / name).string();
    gzFile out = gzopen(path.c_str(), "wb");
    gzwrite(out, text.data(), static_cast<unsigned>(text.size()));
    gzclose(out);
    return path;
  }
  // The sites read, or the error's text.
  static std::string read(const std::string& path, TowerSelection* selection = nullptr) {
    TowerListSpec spec;
    spec.path = path;
    TowerSelection kept;
    try {
      const MapProjection projection({2.9, 101.74}, 10000, 4000);
      const auto sites = readTowerList(spec, projection, Grid(40, 16, 250), kept);
      if (selection) *selection = kept;
      return std::to_string(sites.size()) + " sites";
    } catch (const InputError& e) {
      return e.what();
    }
  }

  fs::path dir_;
};

// Before: a 255 kB .gz of one 256 MiB line took 17.5 GB; now the line is refused at
// 4096 bytes, plain or compressed, before more is held.
TEST_F(TowerListInput, ALineLongerThan4096BytesIsRefusedAtItsLine) {
  const std::string endless = std::string(kHeader) + "\n" + kRow + "\n" + std::string(1 << 22, ',');
  const std::string expected =
      ":3: a line longer than 4096 bytes: not a tower list (a row has 14 short fields)";
  EXPECT_EQ(read(write("long.csv", endless)), (dir_ / "long.csv").string() + expected);
  EXPECT_EQ(read(writeGzip("long.csv.gz", endless)), (dir_ / "long.csv.gz").string() + expected);
  EXPECT_EQ(
      read(write("fits.csv", std::string(kHeader) + "\n" + kRow + "," + std::string(4000, 'x'))),
      (dir_ / "fits.csv").string() +
          ":2: a tower row has 14 columns (radio,mcc,net,area,cell,unit,lon,lat,range,"
          "samples,changeable,created,updated,averageSignal), this one has 15");
}

// Before: a .gz cut at a line end read 21 of 66 rows without a word.
TEST_F(TowerListInput, AGzipStreamCutShortOrWithAWrongCrcIsAnError) {
  std::string text = std::string(kHeader) + "\n";
  for (int i = 0; i < 200; ++i) text += std::string(kRow) + "\n";
  const std::string whole = writeGzip("whole.csv.gz", text);
  TowerSelection selection;
  EXPECT_EQ(read(whole, &selection), "1 sites");
  EXPECT_EQ(selection.rows, 200);
  std::ifstream in(whole, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string cut = write("cut.csv.gz", bytes.substr(0, bytes.size() - 8));  // no trailer
  EXPECT_EQ(read(cut), cut + ": the gzip stream is cut short (the file is truncated)");
  std::string wrong = bytes;
  wrong[wrong.size() - 8] = static_cast<char>(wrong[wrong.size() - 8] ^ 0x5a);  // the CRC-32
  EXPECT_THAT(read(write("crc.csv.gz", wrong)),
              HasSubstr("crc.csv.gz: the gzip stream is damaged: incorrect data check"));
}

// Before: /dev/zero or a FIFO hung, a folder read as "0 rows".
TEST_F(TowerListInput, ADeviceAPipeOrAFolderIsRefused) {
  EXPECT_EQ(read("/dev/zero"),
            "/dev/zero: the tower list is not a regular file (a device or a pipe)");
  const std::string fifo = (dir_ / "fifo").string();
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_EQ(read(fifo), fifo + ": the tower list is not a regular file (a device or a pipe)");
  EXPECT_EQ(read(dir_.string()), dir_.string() + ": the tower list is a folder, not a file");
}

// Before: a byte-order mark made the header a bad row ("got '\xEF\xBB\xBFradio'"), and
// CR-only line endings read the whole list as one line.
TEST_F(TowerListInput, AByteOrderMarkAndEveryLineEndingRead) {
  TowerSelection selection;
  for (const char* end : {"\n", "\r\n", "\r"}) {
    const std::string text = "\xEF\xBB\xBF" + std::string(kHeader) + end + kRow + end + kRow + end;
    EXPECT_EQ(read(write("ends.csv", text), &selection), "1 sites") << int(end[0]) << end[1];
    EXPECT_EQ(selection.rows, 2);
  }
  const std::string no_header = "\xEF\xBB\xBF" + std::string(kRow);  // one line, no end
  EXPECT_EQ(read(write("one.csv", no_header), &selection), "1 sites");
}

// Before: error lines echoed a field of megabytes whole.
TEST_F(TowerListInput, AHugeFieldIsShownAsAnExcerpt) {
  const std::string radio(3000, 'Q');
  const std::string path = write("field.csv", radio + ",502,12,1,1,30,101.75,2.9,1000,5,1,0,0,0\n");
  EXPECT_EQ(read(path), path + ":1:1: radio: must be one of GSM, UMTS, CDMA, LTE, NR, got '" +
                            std::string(80, 'Q') + "...' (3000 bytes)");
}

TEST_F(TowerListInput, AnEmptyFileNameIsRefusedAtItsKey) {
  const std::string scenario = write("s.yaml",
                                     "area: {width_m: 10000, height_m: 4000, cell_size_m: 250,\n"
                                     "       origin: {latitude_deg: 2.9, longitude_deg: 101.74}}\n"
                                     "sites_from: {file: ''}\nstart: [0, 0]\ngoal: [1, 1]\n");
  try {
    loadScenario(scenario);
    FAIL() << "an empty tower list name was accepted";
  } catch (const ConfigError& e) {
    EXPECT_THAT(
        e.what(),
        HasSubstr("s.yaml:3:20: sites_from.file: names no file (give the tower list's path)"));
  }
}

}  // namespace
}  // namespace skyroute
