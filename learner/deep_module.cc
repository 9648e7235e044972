#include "learner/deep_module.h"

#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <system_error>

#include <dlfcn.h>

#include "common/error.h"

namespace skyroute {
namespace {

std::string modulePath() {
  if (const char* path = std::getenv("SKYROUTE_DEEP_MODULE"); path && *path) return path;
  std::error_code error;
  const std::filesystem::path program = std::filesystem::read_symlink("/proc/self/exe", error);
  if (error) return kDeepModuleFile;  // the loader's own search path
  return (program.parent_path().parent_path() / "lib" / kDeepModuleFile).string();
}

struct Opened {
  const DeepModule* module = nullptr;
  std::string failure;  // why not, when module is null
};

Opened openModule() {
  const std::string path = modulePath();
  // RTLD_LOCAL: libtorch's symbols stay out of the program's global scope.
  void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) {
    const char* why = dlerror();
    return {nullptr, "cannot open " + path + " (" + (why ? why : "unknown") +
                         "); it is built with libtorch (cmake -DSKYROUTE_TORCH=ON)"};
  }
  using Entry = const DeepModule* (*)();
  const auto entry = reinterpret_cast<Entry>(dlsym(handle, kDeepModuleEntry));
  if (!entry) return {nullptr, path + " has no entry point " + kDeepModuleEntry};
  const DeepModule* module = entry();
  if (!module || module->version != kDeepModuleVersion) {
    return {nullptr, path + " is version " + std::to_string(module ? module->version : 0) +
                         ", this build needs " + std::to_string(kDeepModuleVersion)};
  }
  return {module, {}};  // never closed: its learners' code must outlive them
}

}  // namespace

const DeepModule& deepModule(const std::string& needed_by) {
  static std::once_flag once;
  static Opened opened;
  std::call_once(once, [] { opened = openModule(); });
  if (!opened.module) {
    throw UsageError(needed_by + " needs the deep learners' module " + kDeepModuleFile + ": " +
                     opened.failure);
  }
  return *opened.module;
}

}  // namespace skyroute
