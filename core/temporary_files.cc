#include "core/temporary_files.h"

#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <set>

namespace rotorlab {
namespace {

struct Registry {
  std::mutex mutex;
  std::multiset<std::string> paths;
};

void remove_registered();

// Never destroyed: the atexit handler may run after static destructors of this file would have.
Registry& registry() {
  static Registry* r = [] {
    auto* made = new Registry;
    std::atexit(remove_registered);
    return made;
  }();
  return *r;
}

void remove_registered() {
  Registry& r = registry();
  std::lock_guard<std::mutex> lock(r.mutex);
  for (const std::string& p : r.paths) {
    if (p.empty()) continue;
    std::error_code ignored;
    std::filesystem::remove_all(p, ignored);
  }
  r.paths.clear();
}

}  // namespace

TemporaryPath::TemporaryPath(std::string path) : path_(std::move(path)) {
  Registry& r = registry();
  std::lock_guard<std::mutex> lock(r.mutex);
  r.paths.insert(path_);
}

TemporaryPath::~TemporaryPath() {
  Registry& r = registry();
  std::lock_guard<std::mutex> lock(r.mutex);
  const auto it = r.paths.find(path_);
  if (it != r.paths.end()) r.paths.erase(it);
}

int registered_temporary_paths() {
  Registry& r = registry();
  std::lock_guard<std::mutex> lock(r.mutex);
  return static_cast<int>(r.paths.size());
}

}  // namespace rotorlab
