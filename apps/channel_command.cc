#include "apps/channel_command.h"

#include <cmath>
#include <cstdio>
#include <ostream>

#include <CLI/CLI.hpp>

#include "cellular_channel/channel_fit.h"
#include "cellular_channel/channel_model.h"
#include "cellular_channel/interference.h"
#include "common/error.h"
#include "common/file_io.h"

namespace skyroute {

ChannelCommands addChannelCommand(CLI::App& app, ChannelCommandOptions& options) {
  CLI::App* channel =
      app.add_subcommand("channel", "Fit channel models to measurements, probe them");
  channel->require_subcommand(1);
  ChannelCommands commands;
  commands.fit = channel->add_subcommand(
      "fit", "Fit a channel model to drone measurements (least squares, k-fold cross-validation)");
  commands.fit
      ->add_option("data", options.data,
                   "Measurements CSV: enb_id,distance_2d_m,elevation_angle_deg,height_m,"
                   "rsrp_dbm,rsrq_db")
      ->required();
  commands.fit->add_option("--model", options.model, "Model to fit")->capture_default_str();
  commands.fit->add_option("--out", options.out, "Fit file to write (YAML)");
  commands.fit->add_option("--folds", options.folds, "Cross-validation folds")
      ->check(CLI::Range(2, 100))
      ->capture_default_str();
  commands.fit->add_option("--seed", options.seed, "Seed of the fold assignment")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();

  commands.probe = channel->add_subcommand(
      "probe", "Print one link of a model: path loss, LoS probability, RSRP, RSRQ, SINR");
  commands.probe->add_option("--model", options.model, "Channel model")->required();
  commands.probe->add_option("--height", options.height_m, "UAV height above ground (m)")
      ->check(CLI::Range(0.0, 1000.0))
      ->capture_default_str();
  commands.probe
      ->add_option("--distance", options.distance_m, "Horizontal distance to the site (m)")
      ->check(CLI::Range(0.0, 100000.0))
      ->capture_default_str();
  commands.probe->add_option("--frequency", options.frequency_mhz, "Carrier (MHz)")
      ->check(CLI::Range(400.0, 100000.0))
      ->capture_default_str();
  commands.probe->add_option("--site-height", options.site_height_m, "Site antenna height (m)")
      ->check(CLI::Range(1.0, 300.0))
      ->capture_default_str();
  commands.probe->add_option("--tx-power", options.tx_power_dbm, "Site transmit power (dBm)")
      ->capture_default_str();
  commands.probe->add_option("--scenario", options.scenario,
                             "Take channel.parameters (and interference) from this scenario");
  return commands;
}

int runChannelFit(const ChannelCommandOptions& options, std::ostream& out, std::ostream& err) {
  if (options.model != "empirical_fit") {
    err << "error: --model " << options.model << ": only empirical_fit is fitted to measurements\n";
    return kExitBadInput;
  }
  if (!options.out.empty()) {
    if (const int status =
            reportingBadInput(err, [&] { return checkOutputFile(options.out, "--out"), 0; }))
      return status;
  }
  FitOptions fit_options;
  fit_options.folds = options.folds;
  fit_options.seed = options.seed;
  ChannelFit fit;
  try {
    fit = fitEmpiricalModel(readMeasurementsCsv(options.data), fit_options);
  } catch (const FitError& e) {
    err << "error: " << e.what() << "\n";
    return kExitBadInput;
  }
  char line[256];
  out << "empirical_fit on " << options.data << ": " << fit.rows << " measurements, " << fit.folds
      << "-fold cross-validation\n";
  const auto report = [&](const char* name, const QuantityFit& q) {
    std::snprintf(line, sizeof line,
                  "%s = %.3f %+.3f log10(r) %+.5f h   RMSE train %.3f dB, cross-validated %.3f dB "
                  "(%.3f dB with one intercept per cell)\n",
                  name, q.fit.intercept_db, q.fit.log_distance_db, q.fit.height_db_per_m,
                  q.train_rmse_db, q.cv_rmse_db, q.cv_rmse_site_offsets_db);
    out << line;
  };
  report("RSRP", fit.rsrp);
  report("RSRQ", fit.rsrq);
  if (!options.out.empty()) {
    try {
      writeFileAtomically(options.out, fitYaml(fit, options.data, fit_options));
    } catch (const std::runtime_error& e) {
      err << "error: " << e.what() << "\n";
      return kExitFailed;
    }
    out << "wrote " << options.out << "\n";
  }
  return 0;
}

int runChannelProbe(const ChannelCommandOptions& options, std::ostream& out, std::ostream& err) {
  Scenario scenario;
  if (const int status = reportingBadInput(err, [&] {
        if (!options.scenario.empty()) scenario = loadScenario(options.scenario);
        return 0;
      })) {
    return status;
  }
  scenario.channel.model = options.model;
  scenario.altitude_m = options.height_m;
  Site site;
  site.name = "probe";
  site.antenna_height_m = options.site_height_m;
  site.tx_power_dbm = options.tx_power_dbm;
  site.frequency_mhz = options.frequency_mhz;
  scenario.sites = {site};
  std::unique_ptr<ChannelModel> model;
  if (const int status =
          reportingBadInput(err, [&] { return model = makeChannelModel(scenario), 0; })) {
    return status;
  }
  const LinkMeasurement link =
      model->link(scenario.sites, 0, {options.distance_m, 0.0}, options.height_m);
  const ChannelModel::Budget budget =
      model->budget(scenario.sites[0], options.distance_m, options.height_m);
  const auto value = [](double v, const char* format) {
    if (std::isnan(v)) return std::string("n/a (not part of this model)");
    char text[64];
    std::snprintf(text, sizeof text, format, v);
    return std::string(text);
  };
  const InterferenceSpec& i = scenario.channel.interference;
  out << "model " << model->name() << ": site " << options.site_height_m << " m high, "
      << options.tx_power_dbm << " dBm at " << options.frequency_mhz << " MHz; UAV "
      << options.height_m << " m high, " << options.distance_m << " m away (3-D "
      << value(std::hypot(options.distance_m, options.height_m - options.site_height_m), "%.1f m")
      << ")\n";
  out << "LoS probability  " << value(budget.los_probability, "%.4f") << "\n";
  out << "path loss        " << value(budget.path_loss_db, "%.2f dB") << "\n";
  out << "shadowing sigma  " << value(budget.shadowing_sigma_db, "%.2f dB") << "\n";
  out << "RSRP             " << value(link.rsrp_dbm, "%.2f dBm") << "\n";
  out << "RSRQ             " << value(link.rsrq_db, "%.2f dB")
      << (model->rsrqFromInterference() ? " (this site alone, load " + value(i.load, "%g") + ")"
                                        : " (the model's)")
      << "\n";
  out << "SINR             " << value(sinrDb({link.rsrp_dbm}, 0, i), "%.2f dB")
      << " (this site alone: against noise " << value(i.noisePerResourceElementDbm(), "%.1f dBm")
      << " per resource element)\n";
  return 0;
}

}  // namespace skyroute
