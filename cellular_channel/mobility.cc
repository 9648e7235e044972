#include "cellular_channel/mobility.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <set>

namespace skyroute {

const char* mobilityEventName(MobilityEventKind kind) {
  switch (kind) {
    case MobilityEventKind::kHandover:
      return "handover";
    case MobilityEventKind::kHandoverFailure:
      return "handover failure";
    case MobilityEventKind::kRadioLinkFailure:
      return "radio link failure";
    case MobilityEventKind::kReestablishment:
      return "re-establishment";
  }
  return "?";
}

std::string describeMobility(const MobilitySpec& s) {
  char line[512];
  const int n =
      s.algorithm == HandoverAlgorithm::kA3Rsrp
          ? std::snprintf(line, sizeof line,
                          "A3 on RSRP: hysteresis %g dB, offset %g dB, time-to-trigger %g ms",
                          s.a3.hysteresis_db, s.a3.offset_db, s.a3.time_to_trigger_s * 1000.0)
          : std::snprintf(line, sizeof line, "A2/A4 on RSRQ: below %g dB, a neighbour %g dB better",
                          s.a2_threshold_db, s.a4_neighbour_offset_db);
  std::snprintf(line + n, sizeof line - static_cast<std::size_t>(n),
                "; layer-3 filter k %d, measured every %g ms; interruption %g ms; radio link "
                "failure below Qout %g dB (Qin %g dB), N310 %d, T310 %g ms, N311 %d; ping-pong "
                "within %g s",
                s.filter_k, s.measurement_period_s * 1000.0, s.interruption_s * 1000.0, s.qout_db,
                s.qin_db, s.n310, s.t310_s * 1000.0, s.n311, s.ping_pong_s);
  return line;
}

std::string mobilityText(const MobilityMetrics& m) {
  const auto count = [](int n, const char* one, const char* many) {
    return std::to_string(n) + " " + (n == 1 ? one : many);
  };
  char rate[96];
  std::snprintf(rate, sizeof rate, " (%.2f per km, ", m.handoversPerKm());
  char interrupted[48];
  std::snprintf(interrupted, sizeof interrupted, ", %.2f s interrupted", m.interruption_s);
  return count(m.handovers, "handover", "handovers") + rate +
         count(m.ping_pongs, "ping-pong", "ping-pongs") + "), " +
         count(m.handover_failures, "handover failure", "handover failures") + ", " +
         count(m.radio_link_failures, "radio link failure", "radio link failures") + interrupted;
}

namespace {

// A time in whole frames, rounded up (a small tolerance keeps 0.05 s at 5 frames).
long long framesOf(double seconds) {
  return static_cast<long long>(std::ceil(seconds / kRadioFrameS - 1e-9));
}

struct Filtered {
  double rsrp_dbm = 0.0;
  double rsrq_db = 0.0;
};

struct FrameSum {
  int site = -1;
  double rsrp_db = 0.0;
  double rsrq_db = 0.0;
  int frames = 0;
};

class MobilityMachine {
 public:
  MobilityMachine(RadioView& view, const MobilitySpec& spec)
      : view_(view), spec_(spec), a_(std::pow(0.5, spec.filter_k / 4.0)) {}

  MobilityTrace fly(double duration_s, int first_serving) {
    const long long last = lastRadioFrame(duration_s);
    const long long measure_every = framesPerMeasurement(spec_);
    serving_ = first_serving >= 0 ? first_serving : view_.strongest(0.0);
    for (frame_ = 0; frame_ <= last; ++frame_) {
      t_ = static_cast<double>(frame_) * kRadioFrameS;
      const bool measuring = frame_ % measure_every == 0;
      step(measuring);
      if (measuring) trace_.serving.push_back(mode_ == Mode::kConnected ? serving_ : -1);
    }
    trace_.metrics.flown_m = view_.flownM(duration_s);
    trace_.final_serving = mode_ == Mode::kConnected   ? serving_
                           : mode_ == Mode::kExecuting ? target_
                                                       : view_.strongest(t_);
    trace_.ended_executing = mode_ == Mode::kExecuting;
    return trace_;
  }

 private:
  enum class Mode { kConnected, kExecuting, kReestablishing };

  void step(bool measuring) {
    if (mode_ != Mode::kConnected) {
      if (frame_ < until_frame_) return interrupted();
      mode_ == Mode::kExecuting ? completeHandover() : reestablish();
      if (mode_ != Mode::kConnected) return;  // the handover failed
    }
    if (monitorRadioLink()) return;
    if (spec_.l1_averaging || measuring) sampleCells();
    if (measuring) measureCells();
    if (spec_.algorithm == HandoverAlgorithm::kA3Rsrp) reportA3();
  }

  // ---- radio link monitoring: ns-3's LteUePhy::RlfDetection and LteUeRrc's counters.
  // Returns true when the link failed at this frame.
  bool monitorRadioLink() {
    if (t310_expires_ >= 0 && frame_ >= t310_expires_) {
      event(MobilityEventKind::kRadioLinkFailure, -1);
      ++trace_.metrics.radio_link_failures;
      startReestablishment();
      return true;
    }
    const double sinr = view_.sinrDb(t_, serving_);
    const bool evaluating_out_of_sync = t310_expires_ < 0;
    const bool good = evaluating_out_of_sync ? sinr >= spec_.qout_db : sinr > spec_.qin_db;
    if (evaluating_out_of_sync == good) {  // a frame that breaks the run
      run_frames_ = 0;
      indications_ = 0;
      return false;
    }
    ++run_frames_;
    const double window = evaluating_out_of_sync ? spec_.qout_window_s : spec_.qin_window_s;
    if (run_frames_ < framesOf(window)) return false;
    run_frames_ = 0;
    ++indications_;
    if (evaluating_out_of_sync && indications_ == spec_.n310) {
      t310_expires_ = frame_ + framesOf(spec_.t310_s);
      indications_ = 0;
    } else if (!evaluating_out_of_sync && indications_ == spec_.n311) {
      resetRadioLinkMonitoring();
    }
    return false;
  }

  void resetRadioLinkMonitoring() {
    t310_expires_ = -1;
    run_frames_ = 0;
    indications_ = 0;
  }

  // ---- measurements and events
  // Layer 1: each cell's RSRP and RSRQ summed (dB) over the frames since the last
  // measurement; a cell the last frame does not measure is not reported.
  void sampleCells() {
    view_.measure(t_, serving_, samples_);
    if (!spec_.l1_averaging) frame_sums_.clear();
    if (sameCellsAsSummed()) {  // most frames: added in place, the same sums
      for (std::size_t i = 0; i < samples_.size(); ++i) {
        FrameSum& sum = frame_sums_[i];
        sum.rsrp_db += samples_[i].rsrp_dbm, sum.rsrq_db += samples_[i].rsrq_db, ++sum.frames;
      }
      return;
    }
    kept_sums_.clear();
    std::size_t next_old = 0;  // both lists come mostly in ascending site order
    for (const CellSample& s : samples_) {
      FrameSum sum{s.site};
      if (next_old < frame_sums_.size() && frame_sums_[next_old].site == s.site) {
        sum = frame_sums_[next_old++];
      } else {
        for (const FrameSum& old : frame_sums_)
          if (old.site == s.site) sum = old;
      }
      sum.rsrp_db += s.rsrp_dbm, sum.rsrq_db += s.rsrq_db, ++sum.frames;
      kept_sums_.push_back(sum);
    }
    std::swap(frame_sums_, kept_sums_);
  }

  bool sameCellsAsSummed() const {
    if (samples_.size() != frame_sums_.size()) return false;
    for (std::size_t i = 0; i < samples_.size(); ++i)
      if (samples_[i].site != frame_sums_[i].site) return false;
    return true;
  }

  void measureCells() {
    std::map<int, Filtered> next;
    for (const FrameSum& sum : frame_sums_) {
      const int site = sum.site;
      const CellSample s{site, sum.rsrp_db / sum.frames, sum.rsrq_db / sum.frames};
      const auto old = filtered_.find(s.site);
      Filtered f{s.rsrp_dbm, s.rsrq_db};
      if (old != filtered_.end()) {
        f.rsrp_dbm = (1.0 - a_) * old->second.rsrp_dbm + a_ * s.rsrp_dbm;
        f.rsrq_db = (1.0 - a_) * old->second.rsrq_db + a_ * s.rsrq_db;
      }
      next[s.site] = f;
    }
    filtered_ = std::move(next);  // a cell no longer measured starts afresh
    frame_sums_.clear();
    const auto serving = filtered_.find(serving_);
    if (serving == filtered_.end()) return;  // the serving cell was not measured
    if (spec_.algorithm == HandoverAlgorithm::kA3Rsrp) {
      enterOrLeaveA3(serving->second.rsrp_dbm);
    } else {
      decideA2A4(serving->second.rsrq_db);
    }
  }

  void enterOrLeaveA3(double serving_dbm) {
    const A3Spec& a3 = spec_.a3At(view_.altitudeM(t_));
    for (const auto& [site, f] : filtered_) {
      if (site == serving_) continue;
      const bool entering = f.rsrp_dbm - a3.hysteresis_db > serving_dbm + a3.offset_db;
      const bool leaving = f.rsrp_dbm + a3.hysteresis_db < serving_dbm + a3.offset_db;
      if (entering) {
        if (!triggered_.count(site)) pending_.emplace(site, frame_);
      } else {
        pending_.erase(site);
        if (leaving) triggered_.erase(site);
      }
    }
    for (auto it = pending_.begin(); it != pending_.end();) {  // no longer measured
      it = filtered_.count(it->first) ? std::next(it) : pending_.erase(it);
    }
    for (auto it = triggered_.begin(); it != triggered_.end();) {
      it = filtered_.count(*it) ? std::next(it) : triggered_.erase(it);
    }
  }

  void reportA3() {
    const long long ttt = framesOf(spec_.a3At(view_.altitudeM(t_)).time_to_trigger_s);
    for (auto it = pending_.begin(); it != pending_.end();) {
      if (frame_ - it->second < ttt) {
        ++it;
        continue;
      }
      triggered_.insert(it->first);
      it = pending_.erase(it);
    }
    if (static_cast<int>(triggered_.size()) < spec_.triggering_cells) return;
    int best = -1;
    for (int site : triggered_) {
      if (best < 0 || filtered_.at(site).rsrp_dbm > filtered_.at(best).rsrp_dbm) best = site;
    }
    startHandover(best);
  }

  // ns-3's A2A4RsrqHandoverAlgorithm: below the A2 threshold, the best neighbour by RSRQ
  // if it is the offset better.
  void decideA2A4(double serving_rsrq_db) {
    if (serving_rsrq_db >= spec_.a2_threshold_db) return;
    int best = -1;
    for (const auto& [site, f] : filtered_) {
      if (site != serving_ && (best < 0 || f.rsrq_db > filtered_.at(best).rsrq_db)) best = site;
    }
    if (best >= 0 && filtered_.at(best).rsrq_db - serving_rsrq_db >= spec_.a4_neighbour_offset_db)
      startHandover(best);
  }

  // ---- execution, failure, re-establishment
  void startHandover(int target) {
    target_ = target;
    target_sinr_sum_ = 0.0;
    target_frames_ = 0;
    enterInterruption(Mode::kExecuting, spec_.interruption_s);
  }

  // The interruption takes this frame and the ones up to until_frame_, where the new
  // cell serves (or, for a handover, it turns out to fail).
  void enterInterruption(Mode mode, double seconds) {
    mode_ = mode;
    until_frame_ = frame_ + framesOf(seconds);
    pending_.clear();
    triggered_.clear();
    frame_sums_.clear();
    resetRadioLinkMonitoring();
    if (until_frame_ > frame_) return interrupted();
    mode == Mode::kExecuting ? completeHandover() : reestablish();  // no interruption at all
  }

  void interrupted() {
    trace_.metrics.interruption_s += kRadioFrameS;
    if (mode_ != Mode::kExecuting) return;
    target_sinr_sum_ += view_.sinrDb(t_, target_);
    ++target_frames_;
  }

  void completeHandover() {
    const double mean_sinr = target_frames_ > 0
                                 ? target_sinr_sum_ / static_cast<double>(target_frames_)
                                 : view_.sinrDb(t_, target_);
    if (mean_sinr < spec_.qout_db) {
      event(MobilityEventKind::kHandoverFailure, -1);
      ++trace_.metrics.handover_failures;
      startReestablishment();
      return;
    }
    MobilityEvent& e = event(MobilityEventKind::kHandover, target_);
    e.ping_pong = target_ == before_last_ && last_handover_frame_ >= 0 &&
                  frame_ - last_handover_frame_ <= framesOf(spec_.ping_pong_s);
    trace_.metrics.ping_pongs += e.ping_pong ? 1 : 0;
    ++trace_.metrics.handovers;
    before_last_ = serving_;
    last_handover_frame_ = frame_;
    serving_ = target_;
    mode_ = Mode::kConnected;
  }

  void startReestablishment() {
    before_last_ = -1;  // a re-establishment is no handover to return from
    last_handover_frame_ = -1;
    enterInterruption(Mode::kReestablishing, spec_.reestablishment_s);
  }

  void reestablish() {
    const int cell = view_.strongest(t_);
    event(MobilityEventKind::kReestablishment, cell);
    serving_ = cell;
    filtered_.clear();
    mode_ = Mode::kConnected;
  }

  MobilityEvent& event(MobilityEventKind kind, int to) {
    trace_.events.push_back({kind, t_, view_.flownM(t_), serving_, to, false});
    return trace_.events.back();
  }

  RadioView& view_;
  const MobilitySpec& spec_;
  const double a_;  // the layer-3 filter's weight of a new measurement
  MobilityTrace trace_;
  long long frame_ = 0;
  double t_ = 0.0;
  Mode mode_ = Mode::kConnected;
  int serving_ = -1;
  int target_ = -1;
  long long until_frame_ = 0;  // the first frame after the interruption
  double target_sinr_sum_ = 0.0;
  long long target_frames_ = 0;
  int before_last_ = -1;
  long long last_handover_frame_ = -1;
  std::vector<CellSample> samples_;
  std::vector<FrameSum> frame_sums_;  // layer 1, since the last measurement
  std::vector<FrameSum> kept_sums_;   // the next frame's, reused
  std::map<int, Filtered> filtered_;
  std::map<int, long long> pending_;  // A3 entered at frame
  std::set<int> triggered_;
  long long t310_expires_ = -1;  // -1: T310 not running
  long long run_frames_ = 0;     // consecutive frames below Qout / above Qin
  int indications_ = 0;
};

}  // namespace

long long lastRadioFrame(double duration_s) {
  return static_cast<long long>(std::floor(duration_s / kRadioFrameS + 1e-9));
}

long long framesPerMeasurement(const MobilitySpec& spec) {
  return std::max(1LL, std::llround(spec.measurement_period_s / kRadioFrameS));
}

MobilityTrace flyMobility(RadioView& view, double duration_s, const MobilitySpec& spec,
                          int first_serving) {
  return MobilityMachine(view, spec).fly(duration_s, first_serving);
}

}  // namespace skyroute
