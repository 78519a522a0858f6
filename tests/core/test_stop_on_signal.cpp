// A signal during a run sets the stop request instead of killing the process, and the
// handlers in place before come back afterwards.
#include <gtest/gtest.h>

#include <csignal>

#include "core/stop_on_signal.hpp"

namespace biofsi::core {
namespace {

volatile std::sig_atomic_t outer_calls = 0;
void outer_handler(int) { outer_calls = outer_calls + 1; }

TEST(StopOnSignal, ASignalRequestsAStopAndTheOldHandlerComesBack) {
  std::signal(SIGTERM, outer_handler);
  {
    const StopOnSignal stop;
    EXPECT_FALSE(stop.requested());
    std::raise(SIGTERM);  // without the guard's handler this would run outer_handler
    EXPECT_TRUE(stop.requested());
    EXPECT_EQ(outer_calls, 0);
  }
  std::raise(SIGTERM);
  EXPECT_EQ(outer_calls, 1);
  const StopOnSignal again;  // a new guard starts without a request
  EXPECT_FALSE(again.requested());
  std::raise(SIGINT);
  EXPECT_TRUE(again.requested());
  std::signal(SIGTERM, SIG_DFL);
}

}  // namespace
}  // namespace biofsi::core
