// `skyroute channel fit DATA.csv --model empirical_fit --out FIT.yaml` fits a channel
// model to drone measurements and reports its cross-validated RMSE;
// `skyroute channel probe --model NAME --height H --distance D [--frequency F]` prints
// one link's path loss, LoS probability, RSRP, RSRQ and SINR, to check a model by hand.
#pragma once

#include <iosfwd>
#include <string>

namespace CLI {
class App;
}

namespace skyroute {

struct ChannelCommandOptions {
  // fit
  std::string data;
  std::string model = "empirical_fit";
  std::string out;
  int folds = 5;
  unsigned long long seed = 1;
  // probe
  double height_m = 80.0;
  double distance_m = 500.0;
  double frequency_mhz = 1800.0;
  double site_height_m = 25.0;
  double tx_power_dbm = 46.0;
  std::string scenario;  // take channel.parameters from it
};

struct ChannelCommands {
  CLI::App* fit = nullptr;
  CLI::App* probe = nullptr;
};

ChannelCommands addChannelCommand(CLI::App& app, ChannelCommandOptions& options);

// 0; 2 for bad input (a wrong file layout, an unknown model).
int runChannelFit(const ChannelCommandOptions& options, std::ostream& out, std::ostream& err);
int runChannelProbe(const ChannelCommandOptions& options, std::ostream& out, std::ostream& err);

}  // namespace skyroute
