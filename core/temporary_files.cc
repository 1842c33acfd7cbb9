#include "core/temporary_files.h"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <set>
#include <vector>

namespace rotorlab {
namespace {

struct Registry {
  std::mutex mutex;
  std::multiset<std::string> paths;
  std::multiset<std::string> folders;  // created by the command: removed only if empty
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
  // Innermost first: a folder's path is longer than its parent's.
  std::vector<std::string> folders(r.folders.begin(), r.folders.end());
  std::sort(folders.begin(), folders.end(), [](const std::string& a, const std::string& b) { return a.size() > b.size(); });
  for (const std::string& f : folders) ::rmdir(f.c_str());
  r.folders.clear();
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

CreatedFolders::CreatedFolders(std::vector<std::string> folders) : folders_(std::move(folders)) {
  Registry& r = registry();
  std::lock_guard<std::mutex> lock(r.mutex);
  r.folders.insert(folders_.begin(), folders_.end());
}

CreatedFolders::~CreatedFolders() {
  Registry& r = registry();
  std::lock_guard<std::mutex> lock(r.mutex);
  for (const std::string& f : folders_) {
    const auto it = r.folders.find(f);
    if (it != r.folders.end()) r.folders.erase(it);
  }
}

void remove_registered_temporary_paths() { remove_registered(); }

namespace {
constexpr int kMaxChildren = 1024;
std::atomic<int> g_children[kMaxChildren];  // pids, 0 for a free slot: lock-free, no allocation
}  // namespace

void register_child_process(int pid) {
  for (auto& slot : g_children) {
    int empty = 0;
    if (slot.compare_exchange_strong(empty, pid)) return;
  }
}

void unregister_child_process(int pid) {
  for (auto& slot : g_children) {
    int same = pid;
    if (slot.compare_exchange_strong(same, 0)) return;
  }
}

void stop_child_processes() {
  for (auto& slot : g_children) {
    if (const int pid = slot.load(); pid > 0) ::kill(pid, SIGKILL);
  }
  for (auto& slot : g_children) {
    if (const int pid = slot.exchange(0); pid > 0) ::waitpid(pid, nullptr, 0);
  }
}

int registered_temporary_paths() {
  Registry& r = registry();
  std::lock_guard<std::mutex> lock(r.mutex);
  return static_cast<int>(r.paths.size());
}

}  // namespace rotorlab
