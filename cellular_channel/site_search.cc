#include "cellular_channel/site_search.h"

#include <algorithm>
#include <cmath>

#include "cellular_channel/interference.h"

namespace skyroute {

namespace {

// Floating-point slack on both bounds, far below any dB or metre that matters.
constexpr double kDistanceSlackM = 1e-6;
constexpr double kPowerSlackDb = 1e-9;
// At most this many buckets, so the per-bucket far sums stay cheap.
constexpr double kMaxBuckets = 4096.0;

// Per-thread scratch of the search, so a cell of the radio map allocates nothing.
thread_local std::vector<int> ring_sites;
thread_local std::vector<double> distances;

std::vector<Point> positions(const std::vector<Site>& sites) {
  std::vector<Point> points;
  for (const Site& s : sites) points.push_back(s.position);
  return points;
}

// About one site per bucket, never finer than a cell nor more than kMaxBuckets.
double bucketSize(const Scenario& s) {
  const double width = s.grid.cols() * s.grid.cellSize(),
               height = s.grid.rows() * s.grid.cellSize();
  const double per_site =
      std::sqrt(width * height / static_cast<double>(std::max<std::size_t>(1, s.sites.size())));
  return std::max({per_site, s.grid.cellSize(), std::sqrt(width * height / kMaxBuckets)});
}

}  // namespace

SiteSearch::SiteSearch(const Scenario& scenario, const ChannelModel& model)
    : scenario_(scenario),
      model_(model),
      bucket_m_(bucketSize(scenario)),
      index_(positions(scenario.sites), bucket_m_, {-bucket_m_, -bucket_m_},
             {scenario.grid.cols() * scenario.grid.cellSize() + bucket_m_,
              scenario.grid.rows() * scenario.grid.cellSize() + bucket_m_}),
      ceiling_step_(bucket_m_ / 16.0) {
  cols_ = index_.cols();
  rows_ = index_.rows();
  const double reach = std::hypot(cols_, rows_) * bucket_m_;
  for (double d = 0.0; d <= reach + ceiling_step_; d += ceiling_step_) {
    ceiling_table_.push_back(model.rsrpCeilingDbm(scenario.sites, d, scenario.altitude_m));
  }
  const auto& exact_within = scenario.channel.interference.exact_within_m;
  if (!exact_within || !std::isfinite(ceiling_table_.front()) ||
      !std::isfinite(model.rsrpFloorDbm(scenario.sites, 0.0, scenario.altitude_m))) {
    return;
  }
  exact_rings_ = static_cast<int>(std::ceil(*exact_within / bucket_m_));
  // The power one far site can give, by bucket offset: [floor at the farthest distance,
  // ceiling at the nearest] between two buckets that far apart.
  std::vector<double> low(static_cast<std::size_t>(cols_) * rows_), high(low.size());
  for (int dy = 0; dy < rows_; ++dy) {
    for (int dx = 0; dx < cols_; ++dx) {
      const double near = bucket_m_ * std::hypot(std::max(dx - 1, 0), std::max(dy - 1, 0));
      const double far = bucket_m_ * std::hypot(dx + 1, dy + 1);
      const std::size_t i = static_cast<std::size_t>(dy) * cols_ + dx;
      low[i] = milliwatts(model.rsrpFloorDbm(scenario.sites, far, scenario.altitude_m));
      high[i] = milliwatts(model.rsrpCeilingDbm(scenario.sites, near, scenario.altitude_m));
    }
  }
  far_low_mw_.assign(low.size(), 0.0);
  far_high_mw_.assign(low.size(), 0.0);
  for (int by = 0; by < rows_; ++by) {
    for (int bx = 0; bx < cols_; ++bx) {
      const std::size_t b = static_cast<std::size_t>(by) * cols_ + bx;
      for (int cy = 0; cy < rows_; ++cy) {
        for (int cx = 0; cx < cols_; ++cx) {
          const int dx = std::abs(cx - bx), dy = std::abs(cy - by);
          const int count = index_.countIn(cy * cols_ + cx);
          if (std::max(dx, dy) <= *exact_rings_ || count == 0) continue;
          const std::size_t offset = static_cast<std::size_t>(dy) * cols_ + dx;
          far_low_mw_[b] += count * low[offset];
          far_high_mw_[b] += count * high[offset];
        }
      }
    }
  }
}

double SiteSearch::ceilingAt(double distance_m) const {
  // The table's entry at or below the distance: the ceiling there is at least as high.
  const double k = std::floor(std::max(0.0, distance_m) / ceiling_step_);
  const std::size_t i = std::min(ceiling_table_.size() - 1, static_cast<std::size_t>(k));
  return ceiling_table_[i];
}

bool SiteSearch::enough(Point p, int ring, int nearest, int min_ring, const NearbyLinks& out,
                        double strongest) const {
  if (ring < min_ring) return false;
  const double next = index_.ringMinDistance(p, ring + 1) - kDistanceSlackM;
  if (static_cast<int>(out.links.size()) < nearest) return false;
  distances.clear();
  for (const LinkMeasurement& l : out.links) distances.push_back(l.distance_m);
  std::nth_element(distances.begin(), distances.begin() + (nearest - 1), distances.end());
  if (!(distances[static_cast<std::size_t>(nearest - 1)] < next)) return false;
  return ceilingAt(next) + kPowerSlackDb < strongest;
}

void SiteSearch::linksAt(Point p, int nearest, bool need_power, NearbyLinks& out) const {
  out.links.clear();
  out.far_mid_mw = out.far_low_mw = 0.0;
  const bool aggregate = need_power && exact_rings_ && index_.covers(p);
  double strongest = -std::numeric_limits<double>::infinity();
  if (need_power && !aggregate) {
    // An exact sum asks every ring, so every site: asked in site order, nothing to sort.
    for (int s = 0; s < static_cast<int>(scenario_.sites.size()); ++s)
      out.links.push_back(model_.link(scenario_.sites, s, p, scenario_.altitude_m));
  } else {
    const int last = index_.lastRing(p);
    // Rings that must be asked whatever the ceilings say.
    const int min_ring = !need_power ? 0 : *exact_rings_;
    for (int ring = 0; ring <= last; ++ring) {
      ring_sites.clear();
      index_.appendRing(p, ring, ring_sites);
      for (const int s : ring_sites) {
        out.links.push_back(model_.link(scenario_.sites, s, p, scenario_.altitude_m));
        strongest = std::max(strongest, out.links.back().rsrp_dbm);
      }
      if (ring == last || enough(p, ring, nearest, min_ring, out, strongest)) break;
    }
    std::sort(out.links.begin(), out.links.end(),
              [](const LinkMeasurement& a, const LinkMeasurement& b) { return a.site < b.site; });
  }
  out.rsrp_dbm.resize(out.links.size());
  out.summed.resize(out.links.size());
  const int bx = index_.bucketX(p.x), by = index_.bucketY(p.y);
  for (std::size_t i = 0; i < out.links.size(); ++i) {
    out.rsrp_dbm[i] = out.links[i].rsrp_dbm;
    if (!aggregate) {
      out.summed[i] = 1;
      continue;
    }
    const Point q = scenario_.sites[static_cast<std::size_t>(out.links[i].site)].position;
    const int ring =
        std::max(std::abs(index_.bucketX(q.x) - bx), std::abs(index_.bucketY(q.y) - by));
    out.summed[i] = ring <= *exact_rings_ ? 1 : 0;
  }
  if (aggregate) addFarPower(p, out);
  if (model_.rsrqFromInterference()) {
    const double denominator_db = rsrqDenominatorDb(out, scenario_.channel.interference);
    for (LinkMeasurement& l : out.links) l.rsrq_db = l.rsrp_dbm - denominator_db;
  }
}

void SiteSearch::addFarPower(Point p, NearbyLinks& out) const {
  const std::size_t b = static_cast<std::size_t>(index_.bucketY(p.y)) * cols_ + index_.bucketX(p.x);
  out.far_low_mw = far_low_mw_[b];
  out.far_mid_mw = 0.5 * (far_low_mw_[b] + far_high_mw_[b]);
}

namespace {
// The exactly summed power of `near` (mW), leaving out position `skip`.
double summedMw(const NearbyLinks& near, int skip) {
  double sum = 0.0;
  for (std::size_t i = 0; i < near.links.size(); ++i) {
    if (near.summed[i] && static_cast<int>(i) != skip) sum += milliwatts(near.rsrp_dbm[i]);
  }
  return sum;
}
}  // namespace

double sinrDb(const NearbyLinks& near, int serving, const InterferenceSpec& spec) {
  if (near.far_mid_mw == 0.0) return sinrDb(near.rsrp_dbm, serving, spec);
  const double interference_mw = milliwatts(spec.noisePerResourceElementDbm()) +
                                 spec.load * (summedMw(near, serving) + near.far_mid_mw);
  return near.rsrp_dbm[static_cast<std::size_t>(serving)] - 10.0 * std::log10(interference_mw);
}

double rsrqDenominatorDb(const NearbyLinks& near, const InterferenceSpec& spec) {
  if (near.far_mid_mw == 0.0) return rsrqDenominatorDb(near.rsrp_dbm, spec);
  const double rssi_mw = 12.0 * milliwatts(spec.noisePerResourceElementDbm()) +
                         (2.0 + 10.0 * spec.load) * (summedMw(near, -1) + near.far_mid_mw);
  return 10.0 * std::log10(rssi_mw);
}

double errorBoundDb(const NearbyLinks& near, const InterferenceSpec& spec) {
  if (near.far_mid_mw == 0.0) return 0.0;
  // The estimate takes the bracket's middle; the arithmetic mean is nearer its top than
  // its bottom in ratio, so the bottom end bounds the error. SINR leaves out the serving
  // site, the strongest summed one (a larger share for the far sites); RSRQ does not.
  const double noise = milliwatts(spec.noisePerResourceElementDbm()), all = summedMw(near, -1);
  double strongest = 0.0;
  for (std::size_t i = 0; i < near.links.size(); ++i) {
    if (near.summed[i]) strongest = std::max(strongest, milliwatts(near.rsrp_dbm[i]));
  }
  const auto ratioDb = [&](double exact_mw, double weight) {
    return 10.0 * std::log10((exact_mw + weight * near.far_mid_mw) /
                             (exact_mw + weight * near.far_low_mw));
  };
  const double sinr = ratioDb(noise + spec.load * (all - strongest), spec.load);
  const double rsrq =
      ratioDb(12.0 * noise + (2.0 + 10.0 * spec.load) * all, 2.0 + 10.0 * spec.load);
  return std::max(sinr, rsrq);
}

}  // namespace skyroute
