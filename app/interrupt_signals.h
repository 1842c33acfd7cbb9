#pragma once
// SIGINT and SIGTERM while a command runs long work: the handler only sets a StopRequest, which the work
// polls (render between frames), so the command cleans up its temporaries and exits 130 instead of dying
// mid-write. The previous handlers come back when the guard goes.
#include <csignal>

#include "core/stop_request.h"

namespace rotorlab {

class InterruptSignals {
 public:
  InterruptSignals();  // clears the request and installs the handlers
  ~InterruptSignals();
  InterruptSignals(const InterruptSignals&) = delete;
  InterruptSignals& operator=(const InterruptSignals&) = delete;

  // The request the handlers set (one per process: a signal handler can only reach static storage).
  static const StopRequest& stop();

 private:
  struct sigaction old_int_ = {}, old_term_ = {};
};

}  // namespace rotorlab
