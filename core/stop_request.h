#pragma once
// StopRequest: "stop this long piece of work early" (Ctrl-C), set from outside — app/'s signal handler —
// and polled by loops that can stop cleanly between units of work (a render between frames). A lock-free
// atomic, so setting it from a signal handler and reading it from every thread are both safe.
#include <atomic>
#include <stdexcept>
#include <string>

namespace rotorlab {

class StopRequest {
 public:
  void request() { flag_.store(1); }
  void clear() { flag_.store(0); }
  bool requested() const { return flag_.load() != 0; }

 private:
  std::atomic<int> flag_{0};
  static_assert(std::atomic<int>::is_always_lock_free, "a signal handler sets it");
};

// Thrown by work that stopped on a request; the command exits 130 (app/command.h) after every temporary
// went with the stack.
class Interrupted : public std::runtime_error {
 public:
  explicit Interrupted(const std::string& what = "interrupted; no partial output was kept")
      : std::runtime_error(what) {}
};

// Throws Interrupted if `stop` (may be nullptr) was requested.
inline void throw_if_stopped(const StopRequest* stop) {
  if (stop != nullptr && stop->requested()) throw Interrupted();
}

}  // namespace rotorlab
