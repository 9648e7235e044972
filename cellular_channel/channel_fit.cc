#include "cellular_channel/channel_fit.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <numeric>
#include <set>
#include <sstream>

#include <yaml-cpp/yaml.h>
#include <Eigen/Dense>

#include "common/csv.h"
#include "common/file_io.h"
#include "common/rng.h"

namespace skyroute {

namespace {

const std::vector<std::string> kColumns = {"enb_id",   "distance_2d_m", "elevation_angle_deg",
                                           "height_m", "rsrp_dbm",      "rsrq_db"};
// What a measurement may hold, by column of kColumns: [lo, hi], or (lo, hi] when
// `lo_open`; one absurd row would bend the whole fit.
struct PhysicalRange {
  double lo, hi;
  bool lo_open;
  const char* meaning;
};
const PhysicalRange kPhysical[] = {
    {0, 0, false, ""},  // enb_id: a name
    {0.0, 100000.0, true, "a horizontal distance in (0, 100 km]"},
    {-90.0, 90.0, false, "an angle in [-90, 90] degrees"},
    {0.0, 10000.0, false, "a height above ground in [0, 10 km]"},
    {-180.0, 0.0, false, "an RSRP in [-180, 0] dBm"},
    {-50.0, 10.0, false, "an RSRQ in [-50, 10] dB"},
};

double slantLog(const DroneMeasurement& m, const FitOptions& o) {
  const double dh = m.height_m - o.reference_height_m;
  return std::log10(
      std::max(std::sqrt(m.distance_2d_m * m.distance_2d_m + dh * dh), o.min_distance_m));
}

// Least squares of y on [cell intercepts or one intercept, log10 r, h] over `rows`.
// Returns the coefficients: intercepts (one per cell in `cells` order, or one), b, c.
Eigen::VectorXd solve(const std::vector<DroneMeasurement>& data,
                      const std::vector<std::size_t>& rows, bool rsrq,
                      const std::vector<std::string>* cells, const FitOptions& o) {
  const int intercepts = cells ? static_cast<int>(cells->size()) : 1;
  Eigen::MatrixXd x = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(rows.size()), intercepts + 2);
  Eigen::VectorXd y(static_cast<Eigen::Index>(rows.size()));
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const DroneMeasurement& m = data[rows[i]];
    const auto r = static_cast<Eigen::Index>(i);
    int column = 0;
    if (cells) {
      column = static_cast<int>(std::find(cells->begin(), cells->end(), m.cell) - cells->begin());
    }
    x(r, column) = 1.0;
    x(r, intercepts) = slantLog(m, o);
    x(r, intercepts + 1) = m.height_m;
    y(r) = rsrq ? m.rsrq_db : m.rsrp_dbm;
  }
  return x.colPivHouseholderQr().solve(y);
}

double predict(const Eigen::VectorXd& beta, const DroneMeasurement& m,
               const std::vector<std::string>* cells, const FitOptions& o) {
  const int intercepts = cells ? static_cast<int>(cells->size()) : 1;
  double intercept = beta(0);
  if (cells) {
    const auto it = std::find(cells->begin(), cells->end(), m.cell);
    // A cell absent from the training folds gets the mean intercept.
    intercept = it != cells->end() ? beta(it - cells->begin()) : beta.head(intercepts).mean();
  }
  return intercept + beta(intercepts) * slantLog(m, o) + beta(intercepts + 1) * m.height_m;
}

double cvRmse(const std::vector<DroneMeasurement>& data, const std::vector<int>& fold, bool rsrq,
              const std::vector<std::string>* cells, const FitOptions& o) {
  double sse = 0.0;
  for (int k = 0; k < o.folds; ++k) {
    std::vector<std::size_t> train;
    for (std::size_t i = 0; i < data.size(); ++i)
      if (fold[i] != k) train.push_back(i);
    const Eigen::VectorXd beta = solve(data, train, rsrq, cells, o);
    for (std::size_t i = 0; i < data.size(); ++i) {
      if (fold[i] != k) continue;
      const double e =
          (rsrq ? data[i].rsrq_db : data[i].rsrp_dbm) - predict(beta, data[i], cells, o);
      sse += e * e;
    }
  }
  return std::sqrt(sse / static_cast<double>(data.size()));
}

QuantityFit fitQuantity(const std::vector<DroneMeasurement>& data, const std::vector<int>& fold,
                        bool rsrq, const std::vector<std::string>& cells, const FitOptions& o) {
  std::vector<std::size_t> all(data.size());
  std::iota(all.begin(), all.end(), 0);
  const Eigen::VectorXd beta = solve(data, all, rsrq, nullptr, o);
  QuantityFit q;
  q.fit = {beta(0), beta(1), beta(2)};
  double sse = 0.0;
  for (const DroneMeasurement& m : data) {
    const double e = (rsrq ? m.rsrq_db : m.rsrp_dbm) - predict(beta, m, nullptr, o);
    sse += e * e;
  }
  q.train_rmse_db = std::sqrt(sse / static_cast<double>(data.size()));
  q.cv_rmse_db = cvRmse(data, fold, rsrq, nullptr, o);
  q.cv_rmse_site_offsets_db = cvRmse(data, fold, rsrq, &cells, o);
  const Eigen::VectorXd per_cell = solve(data, all, rsrq, &cells, o);
  const double mean = per_cell.head(static_cast<Eigen::Index>(cells.size())).mean();
  for (std::size_t c = 0; c < cells.size(); ++c) {
    q.site_offsets_db[cells[c]] = per_cell(static_cast<Eigen::Index>(c)) - mean;
  }
  return q;
}

}  // namespace

std::vector<DroneMeasurement> readMeasurementsCsv(const std::string& path) {
  // Read line by line, so size is no limit; a device (/dev/zero) would never end.
  if (const auto why = unreadableDataFile(path, UINTMAX_MAX)) throw FitError(path + ": " + *why);
  std::ifstream in(path);
  if (!in) throw FitError(path + ": cannot read the file");
  std::string line;
  if (!std::getline(in, line)) throw FitError(path + ": empty file, expected a header line");
  const std::vector<std::string> header = splitCsvLine(line);
  std::vector<int> index;
  for (const std::string& column : kColumns) {
    const auto it = std::find(header.begin(), header.end(), column);
    if (it == header.end()) {
      std::string expected;
      for (const auto& c : kColumns) expected += (expected.empty() ? "" : ",") + c;
      throw FitError(path + ":1: no column '" + column + "'; expected the layout " + expected +
                     " (the suburban drone campaign's)");
    }
    index.push_back(static_cast<int>(it - header.begin()));
  }
  std::vector<DroneMeasurement> rows;
  for (int number = 2; std::getline(in, line); ++number) {
    if (line.empty() || line == "\r") continue;
    const std::vector<std::string> f = splitCsvLine(line);
    const auto number_at = [&](int column) {
      const int i = index[static_cast<std::size_t>(column)];
      const std::string where =
          path + ":" + std::to_string(number) + ": " + kColumns[static_cast<std::size_t>(column)];
      double v = 0.0;
      if (!csvNumber(f, i, v) || !std::isfinite(v)) {
        const std::string text =
            static_cast<std::size_t>(i) < f.size() ? f[static_cast<std::size_t>(i)] : "";
        throw FitError(where + " is not a number: '" + text + "'");
      }
      const PhysicalRange& range = kPhysical[static_cast<std::size_t>(column)];
      if ((range.lo_open ? v <= range.lo : v < range.lo) || v > range.hi) {
        char value[32];
        std::snprintf(value, sizeof value, "%g", v);
        throw FitError(where + " = " + value + " is not a physical value (expected " +
                       range.meaning + ")");
      }
      return v;
    };
    DroneMeasurement m;
    m.cell =
        static_cast<std::size_t>(index[0]) < f.size() ? f[static_cast<std::size_t>(index[0])] : "";
    m.distance_2d_m = number_at(1);
    m.height_m = number_at(3);
    m.rsrp_dbm = number_at(4);
    m.rsrq_db = number_at(5);
    rows.push_back(m);
  }
  return rows;
}

ChannelFit fitEmpiricalModel(const std::vector<DroneMeasurement>& rows, const FitOptions& options) {
  if (options.folds < 2) throw FitError("cross-validation needs at least 2 folds");
  if (rows.size() < static_cast<std::size_t>(options.folds) * 3) {
    throw FitError("too few measurements (" + std::to_string(rows.size()) + ") for " +
                   std::to_string(options.folds) + " folds");
  }
  std::set<double> heights, distances;
  std::set<std::string> cell_set;
  for (const DroneMeasurement& m : rows) {
    heights.insert(m.height_m);
    distances.insert(m.distance_2d_m);
    cell_set.insert(m.cell);
  }
  if (heights.size() < 2 || distances.size() < 2) {
    throw FitError("the measurements need at least two heights and two distances to fit");
  }
  // Folds: a seeded shuffle dealt round-robin, so each fold is a random tenth (fifth...).
  std::vector<std::size_t> order(rows.size());
  std::iota(order.begin(), order.end(), 0);
  Rng rng(options.seed, "channel_fit/folds");
  for (std::size_t i = order.size(); i > 1; --i) {
    std::swap(order[i - 1], order[rng.below(static_cast<std::uint32_t>(i))]);
  }
  std::vector<int> fold(rows.size());
  for (std::size_t i = 0; i < order.size(); ++i)
    fold[order[i]] = static_cast<int>(i % static_cast<std::size_t>(options.folds));
  const std::vector<std::string> cells(cell_set.begin(), cell_set.end());
  ChannelFit fit;
  fit.rows = rows.size();
  fit.folds = options.folds;
  fit.rsrp = fitQuantity(rows, fold, false, cells, options);
  fit.rsrq = fitQuantity(rows, fold, true, cells, options);
  return fit;
}

std::string fitYaml(const ChannelFit& fit, const std::string& data_path,
                    const FitOptions& options) {
  YAML::Emitter out;
  out << YAML::Comment("empirical_fit coefficients, written by `skyroute channel fit`.")
      << YAML::Newline
      << YAML::Comment(
             "Use with: channel: {model: empirical_fit, parameters: {fit_file: THIS_FILE}}");
  out << YAML::BeginMap;
  out << YAML::Key << "model" << YAML::Value << "empirical_fit";
  out << YAML::Key << "data" << YAML::Value << YAML::DoubleQuoted << data_path;
  out << YAML::Key << "rows" << YAML::Value << fit.rows;
  const auto coefficients = [&](const char* key, const QuantityFit& q) {
    out << YAML::Key << key << YAML::Value << YAML::Flow << YAML::BeginMap
        << YAML::DoublePrecision(6) << YAML::Key << "intercept_db" << YAML::Value
        << q.fit.intercept_db << YAML::Key << "log_distance_db" << YAML::Value
        << q.fit.log_distance_db << YAML::Key << "height_db_per_m" << YAML::Value
        << q.fit.height_db_per_m << YAML::EndMap;
  };
  out << YAML::Key << "parameters" << YAML::Value << YAML::BeginMap;
  coefficients("rsrp", fit.rsrp);
  coefficients("rsrq", fit.rsrq);
  out << YAML::Key << "residual_rmse_db" << YAML::Value << YAML::DoublePrecision(4)
      << fit.rsrp.train_rmse_db;
  out << YAML::Key << "reference_height_m" << YAML::Value << options.reference_height_m;
  out << YAML::Key << "min_distance_m" << YAML::Value << options.min_distance_m;
  out << YAML::EndMap;
  const auto validation = [&](const char* key, const QuantityFit& q) {
    out << YAML::Key << key << YAML::Value << YAML::Flow << YAML::BeginMap
        << YAML::DoublePrecision(5) << YAML::Key << "train_rmse_db" << YAML::Value
        << q.train_rmse_db << YAML::Key << "cv_rmse_db" << YAML::Value << q.cv_rmse_db << YAML::Key
        << "cv_rmse_with_cell_offsets_db" << YAML::Value << q.cv_rmse_site_offsets_db
        << YAML::EndMap;
  };
  out << YAML::Key << "validation" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "folds" << YAML::Value << fit.folds;
  out << YAML::Key << "seed" << YAML::Value << options.seed;
  validation("rsrp", fit.rsrp);
  validation("rsrq", fit.rsrq);
  out << YAML::Key << "rsrp_cell_offsets_db" << YAML::Value << YAML::Flow << YAML::BeginMap;
  for (const auto& [cell, offset] : fit.rsrp.site_offsets_db)
    out << YAML::Key << YAML::DoubleQuoted << cell << YAML::Value << YAML::DoublePrecision(4)
        << offset;
  out << YAML::EndMap << YAML::EndMap << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

}  // namespace skyroute
