#include "transport/control.h"

#include "idl/skyroute_run.h"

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

}  // namespace skyroute
