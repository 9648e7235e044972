// Fitting the empirical_fit model to drone measurements: ordinary least squares (Eigen)
// of RSRP and RSRQ on log10(slant range) and height, with k-fold cross-validation, and
// the same with one intercept per measured cell (how much of the residual is site to
// site difference rather than distance and height).
#pragma once

#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "cellular_channel/empirical_model.h"
#include "common/error.h"

namespace skyroute {

// Bad measurements or a fit they cannot support: input the user can fix (exit 2).
class FitError : public InputError {
 public:
  using InputError::InputError;
};

struct DroneMeasurement {
  std::string cell;  // the serving cell's id
  double distance_2d_m = 0.0;
  double height_m = 0.0;
  double rsrp_dbm = 0.0;
  double rsrq_db = 0.0;
};

// The column layout of shared/data/suburban_lte_drone_measurements.csv:
//   enb_id,distance_2d_m,elevation_angle_deg,height_m,rsrp_dbm,rsrq_db
// Throws FitError naming the file, the line and what is wrong (a missing column, a
// value that is not a number).
std::vector<DroneMeasurement> readMeasurementsCsv(const std::string& path);

struct FitOptions {
  int folds = 5;
  std::uint64_t seed = 1;  // of the fold assignment
  double reference_height_m = 0.0;
  double min_distance_m = 10.0;
};

struct QuantityFit {
  LogDistanceFit fit;
  double train_rmse_db = 0.0;
  double cv_rmse_db = 0.0;                        // k-fold, the model as the scenario uses it
  double cv_rmse_site_offsets_db = 0.0;           // k-fold, with one intercept per cell
  std::map<std::string, double> site_offsets_db;  // per cell, relative to fit.intercept_db
};

struct ChannelFit {
  QuantityFit rsrp;
  QuantityFit rsrq;
  std::size_t rows = 0;
  int folds = 0;
};

// Throws FitError for fewer rows than folds or a degenerate design (one height only).
ChannelFit fitEmpiricalModel(const std::vector<DroneMeasurement>& rows, const FitOptions& options);

// The fit file `channel.parameters.fit_file` reads (its `parameters` map) with the
// validation figures as comments and keys of their own.
std::string fitYaml(const ChannelFit& fit, const std::string& data_path, const FitOptions& options);

}  // namespace skyroute
