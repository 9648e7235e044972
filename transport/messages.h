// Conversions between the plain data of the components (lockstep batches, radio map,
// run results) and the IDL types on the wire. Decoding checks every size and number
// and throws BadMessage, so a malformed sample is dropped before it reaches any logic.
#pragma once

#include <stdexcept>
#include <string>

#include "common/lockstep.h"
#include "common/radio_map.h"
#include "common/run_result.h"
#include "idl/skyroute_run.h"
#include "idl/skyroute_step.h"

namespace skyroute {

class BadMessage : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

msg::ActionBatch toMsg(const std::string& run_id, const ActionBatch& batch);
ActionBatch fromMsg(const msg::ActionBatch& m);

msg::LinkQuery toMsg(const std::string& run_id, const LinkQuery& query);
LinkQuery fromMsg(const msg::LinkQuery& m);

msg::LinkReport toMsg(const std::string& run_id, const LinkReport& report);
LinkReport fromMsg(const msg::LinkReport& m);

msg::ObservationBatch toMsg(const std::string& run_id, const ObservationBatch& batch);
ObservationBatch fromMsg(const msg::ObservationBatch& m);
// The same, the batch's columns moved rather than copied (a lockstep tick's largest
// message, about 130 kB at 1,024 slots).
msg::ObservationBatch toMsg(const std::string& run_id, ObservationBatch&& batch);
ObservationBatch fromMsg(msg::ObservationBatch&& m);

msg::RadioMap toMsg(const std::string& run_id, const std::string& model, const RadioMap& radio);
// Checks the map against the grid it must cover.
RadioMap fromMsg(const msg::RadioMap& m, const Grid& expected_grid);

msg::ScenarioText toMsg(const RunAnnouncement& announcement);
RunAnnouncement fromMsg(const msg::ScenarioText& m);

msg::EpisodeStats toMsg(const std::string& run_id, std::uint32_t tick,
                        const std::vector<FinishedEpisode>& finished);

msg::Policy toPolicyMsg(const std::string& run_id, const RunResult& run);
RunResult fromPolicyMsg(const msg::Policy& m);

}  // namespace skyroute
