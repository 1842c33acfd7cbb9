#include "app/interrupt_signals.h"

namespace rotorlab {
namespace {

StopRequest g_stop;

extern "C" void on_interrupt_signal(int) { g_stop.request(); }

}  // namespace

InterruptSignals::InterruptSignals() {
  g_stop.clear();
  struct sigaction action = {};
  action.sa_handler = on_interrupt_signal;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, &old_int_);
  sigaction(SIGTERM, &action, &old_term_);
}

InterruptSignals::~InterruptSignals() {
  sigaction(SIGINT, &old_int_, nullptr);
  sigaction(SIGTERM, &old_term_, nullptr);
}

const StopRequest& InterruptSignals::stop() { return g_stop; }

}  // namespace rotorlab
