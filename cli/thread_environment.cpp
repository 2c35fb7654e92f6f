#include "cli/thread_environment.hpp"

#include <dlfcn.h>
#include <unistd.h>

#include <cstdlib>

namespace sptune::cli {
namespace {

bool is_set(const char* name) { return std::getenv(name) != nullptr; }

// OpenBLAS's own setter, when the BLAS loaded is OpenBLAS (reference BLAS has none).
void openblas_on_one_thread() {
  using SetThreads = void (*)(int);
  if (void* f = dlsym(RTLD_DEFAULT, "openblas_set_num_threads")) reinterpret_cast<SetThreads>(f)(1);
}

}  // namespace

void share_threads_with_the_machine(char** argv) {
  // OpenBLAS also takes GOTO_NUM_THREADS, after OPENBLAS_NUM_THREADS.
  const bool blas_by_user = is_set("OPENBLAS_NUM_THREADS") || is_set("GOTO_NUM_THREADS");
  if (!blas_by_user) setenv("OPENBLAS_NUM_THREADS", "1", 0);
  setenv("BLIS_NUM_THREADS", "1", 0);
  setenv("MKL_NUM_THREADS", "1", 0);
  if (!is_set("OMP_WAIT_POLICY") && !is_set("GOMP_SPINCOUNT")) {
    setenv("OMP_WAIT_POLICY", "passive", 1);
    execv("/proc/self/exe", argv);  // returns only when it failed
  }
  if (!blas_by_user) openblas_on_one_thread();
}

}  // namespace sptune::cli
