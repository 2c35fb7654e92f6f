#pragma once
// Ctrl-C as a cooperative stop: while a SigintStop lives, the first SIGINT
// sets the flag (which Nsga2Options::stop_flag points to, so the run writes
// its checkpoint and returns between generations); a second SIGINT
// terminates the process as usual. The previous handler is restored on
// destruction. One SigintStop at a time.
#include <atomic>
#include <signal.h>

#include <csignal>

namespace sptune::ga {

class SigintStop {
 public:
  explicit SigintStop(std::atomic<bool>& flag);
  ~SigintStop();
  SigintStop(const SigintStop&) = delete;
  SigintStop& operator=(const SigintStop&) = delete;

 private:
  struct sigaction previous_ {};
};

}  // namespace sptune::ga
