#include "ga/stop_signal.hpp"

#include <stdexcept>

namespace sptune::ga {
namespace {

static_assert(std::atomic<bool>::is_always_lock_free, "a signal handler may only touch lock-free atomics");

// A handler gets no user argument, so the flag it sets has to be reachable
// from a global; it is the only one in ga/.
std::atomic<std::atomic<bool>*> g_flag{nullptr};

extern "C" void on_sigint(int) {
  std::atomic<bool>* flag = g_flag.load();
  if (flag == nullptr || flag->exchange(true)) {
    std::signal(SIGINT, SIG_DFL);  // second Ctrl-C: die as without us
    std::raise(SIGINT);
  }
}

}  // namespace

SigintStop::SigintStop(std::atomic<bool>& flag) {
  std::atomic<bool>* expected = nullptr;
  if (!g_flag.compare_exchange_strong(expected, &flag))
    throw std::logic_error("SigintStop: another SigintStop is already installed");
  struct sigaction action {};
  action.sa_handler = on_sigint;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART;  // keep I/O in progress running; the engine checks the flag itself
  sigaction(SIGINT, &action, &previous_);
}

SigintStop::~SigintStop() {
  sigaction(SIGINT, &previous_, nullptr);
  g_flag.store(nullptr);
}

}  // namespace sptune::ga
