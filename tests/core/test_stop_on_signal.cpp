// A signal during a run sets the stop request instead of killing the process, further signals
// are only counted, a nested guard keeps the request, and the handlers in place before come
// back afterwards.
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

TEST(StopOnSignal, FurtherSignalsAreCountedNotFatal) {
  const StopOnSignal stop;
  std::raise(SIGINT);
  std::raise(SIGINT);  // the default action would end this test program
  std::raise(SIGTERM);
  EXPECT_TRUE(stop.requested());
  EXPECT_EQ(stop.signals(), 3);
  EXPECT_EQ(stop_signal_name(), "SIGINT");
}

TEST(StopOnSignal, ANestedGuardKeepsARequestMadeDuringSetup) {
  const StopOnSignal command;
  std::raise(SIGTERM);
  const StopOnSignal loop;
  EXPECT_TRUE(loop.requested());
  EXPECT_THROW(stop_point("setup"), Interrupted);
}

}  // namespace
}  // namespace biofsi::core
