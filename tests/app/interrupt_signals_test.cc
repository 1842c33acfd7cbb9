#include "app/interrupt_signals.h"

#include <gtest/gtest.h>

#include <csignal>

namespace rotorlab {
namespace {

sighandler_t current_handler(int signal) {
  struct sigaction now = {};
  sigaction(signal, nullptr, &now);
  return now.sa_handler;
}

TEST(InterruptSignals, CtrlCAndTermOnlyRequestAStopWhileTheGuardLives) {
  ASSERT_EQ(current_handler(SIGINT), SIG_DFL);  // this test binary's own disposition
  {
    const InterruptSignals signals;
    EXPECT_FALSE(InterruptSignals::stop().requested());
    std::raise(SIGINT);  // would end the test binary without the handler
    EXPECT_TRUE(InterruptSignals::stop().requested());
  }
  {
    const InterruptSignals signals;  // a new guard starts with no request
    EXPECT_FALSE(InterruptSignals::stop().requested());
    std::raise(SIGTERM);
    EXPECT_TRUE(InterruptSignals::stop().requested());
  }
  EXPECT_EQ(current_handler(SIGINT), SIG_DFL);  // the previous dispositions are back
  EXPECT_EQ(current_handler(SIGTERM), SIG_DFL);
}

}  // namespace
}  // namespace rotorlab
