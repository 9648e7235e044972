// The project's IDL files as text, compiled in (idl/CMakeLists.txt), for the exports
// that hand the topic types to other tools: an MCAP schema of encoding `omgidl` is the
// IDL text that defines its type (https://mcap.dev/spec/registry#omgidl).
#pragma once

#include <string>
#include <vector>

namespace skyroute {

struct IdlFile {
  std::string name;  // "skyroute_step.idl"
  std::string text;
};

const std::vector<IdlFile>& idlFiles();

}  // namespace skyroute
