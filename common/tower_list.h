// Base-station sites from a cell-tower list in the OpenCelliD / Mozilla Location Service
// CSV format (https://wiki.opencellid.org/wiki/Menu_map_view#Database):
//   radio,mcc,net,area,cell,unit,lon,lat,range,samples,changeable,created,updated,averageSignal
// one row per cell, an optional header line, plain or gzip-compressed. `unit` is the
// UMTS PSC or the LTE / NR PCI. The list is read in one pass, keeping only the rows that
// pass the filters, so a list of the whole world's 40 million cells needs no more memory
// than the few it keeps. The cells of one mast are merged into one site: for LTE by eNB
// id (cell >> 8, 3GPP TS 36.413: the 28-bit E-UTRAN cell id is the 20-bit eNB id and an
// 8-bit cell), for the other radios by position (cells within `merge_within_m` of a
// site's first cell). What a tower list does not hold (mast height, power, carrier) comes
// from stated defaults that the scenario may override.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "common/geo.h"
#include "common/scenario.h"

namespace skyroute {

class ConfigNode;

struct TowerListSpec {
  std::string path;                 // resolved against the scenario's folder
  std::vector<std::string> radios;  // kept radios; empty keeps every one
  std::optional<int> mcc;
  std::vector<int> nets;  // empty keeps every network of the mcc
  int min_samples = 1;
  double margin_m = 2000.0;  // towers this far outside the map still serve it
  double merge_within_m = 50.0;
  double antenna_height_m = 30.0;  // a typical macro mast
  double tx_power_dbm = 46.0;      // 40 W, a macro cell's budget (as the sites' default)
  // Carrier by radio: the most used band of each generation in Europe and Asia
  // (GSM 900, UMTS band 1, LTE band 3, NR band n78).
  std::map<std::string, double> frequency_mhz = {
      {"GSM", 900.0}, {"UMTS", 2100.0}, {"CDMA", 850.0}, {"LTE", 1800.0}, {"NR", 3500.0}};
};

// What the filters kept and removed.
struct TowerSelection {
  long long rows = 0;
  long long outside = 0;  // outside the map plus the margin
  long long other_radio = 0;
  long long other_network = 0;  // mcc or net
  long long few_samples = 0;
  long long cells = 0;  // kept
  long long sites = 0;

  std::string summary(const TowerListSpec& spec) const;
};

// `sites_from:` of a scenario; the file is resolved against `scenario_file`'s folder.
TowerListSpec readTowerListSpec(const ConfigNode& node, const std::string& scenario_file);

// The sites of the list over `grid`. Throws ConfigError naming file, line and column for
// a bad row.
std::vector<Site> readTowerList(const TowerListSpec& spec, const MapProjection& projection,
                                const Grid& grid, TowerSelection& selection);

}  // namespace skyroute
