#include <gtest/gtest.h>
#include <signal.h>

#include <atomic>
#include <csignal>

#include "ga/stop_signal.hpp"

namespace sptune::ga {
namespace {

void (*current_handler())(int) {
  struct sigaction now {};
  sigaction(SIGINT, nullptr, &now);
  return now.sa_handler;
}

TEST(GaStopSignal, SigintSetsTheFlagAndTheOldHandlerComesBack) {
  std::signal(SIGINT, SIG_IGN);  // a known previous handler
  std::atomic<bool> flag{false};
  {
    SigintStop guard(flag);
    EXPECT_NE(current_handler(), SIG_IGN);
    std::raise(SIGINT);  // synchronous: the handler has run when raise returns
    EXPECT_TRUE(flag.load());
  }
  EXPECT_EQ(current_handler(), SIG_IGN);
  std::signal(SIGINT, SIG_DFL);
}

TEST(GaStopSignal, OnlyOneAtATime) {
  std::atomic<bool> a{false}, b{false};
  SigintStop guard(a);
  EXPECT_THROW(SigintStop second(b), std::logic_error);
}

}  // namespace
}  // namespace sptune::ga
