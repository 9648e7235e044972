// The control topic: processes say they are ready, a federation's learner says its part
// is done (its results acknowledged), the learner (or a federation's aggregator) says the
// run is over, anyone says it failed.
#pragma once

#include <string>

#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>

namespace skyroute {

namespace command {
inline constexpr const char* kReady = "ready";
inline constexpr const char* kFinished = "finished";
inline constexpr const char* kShutdown = "shutdown";
inline constexpr const char* kAbort = "abort";
}  // namespace command

// Takes the waiting control messages of `run_id` and returns the exit status they ask
// for: 0 on shutdown, 1 on abort, -1 when neither came.
int takeEndOfRun(eprosima::fastdds::dds::DataReader* reader, const std::string& run_id);

void sendControl(eprosima::fastdds::dds::DataWriter* writer, const std::string& run_id,
                 const std::string& sender, const std::string& command,
                 const std::string& reason = "");

}  // namespace skyroute
