// Proof that the ThreadSanitizer suite can fail: OpenMP threads increment a
// shared counter without synchronisation, which TSan must report (the ctest
// test passes only on its "data race" warning). Built only with
// SPTUNE_SANITIZE_THREAD.
#include <cstdio>

int main() {
  long counter = 0;
#pragma omp parallel for num_threads(2)
  for (int i = 0; i < 100000; ++i) counter = counter + 1;  // the race
  std::printf("counter %ld\n", counter);
  return 0;
}
