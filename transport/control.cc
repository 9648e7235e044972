#include "transport/control.h"

#include "idl/skyroute_run.h"
#include "transport/dds_node.h"

namespace skyroute {

void sendControl(eprosima::fastdds::dds::DataWriter* writer, const std::string& run_id,
                 const std::string& sender, const std::string& command, const std::string& reason) {
  msg::Control message;
  message.run_id(run_id);
  message.sender(sender);
  message.command(command);
  message.reason(reason);
  writer->write(&message);
}

int takeEndOfRun(eprosima::fastdds::dds::DataReader* reader, const std::string& run_id) {
  int status = -1;
  takeAll<msg::Control>(reader, [&](const msg::Control& m, const auto&) {
    if (m.run_id() != run_id) return;
    if (m.command() == command::kShutdown) status = 0;
    if (m.command() == command::kAbort) status = 1;
  });
  return status;
}

}  // namespace skyroute
