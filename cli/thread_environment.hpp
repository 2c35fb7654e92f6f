#pragma once
// How sptune's threads share the machine with other work (docs/user-guide.md, section 8).
// sptune's parallelism is its own OpenMP team over independent work
// (--threads); a BLAS starting threads of its own inside each worker, or idle
// workers spinning, make a loaded machine many times slower.
namespace sptune::cli {

// First thing in main(), with main's argv. Unless the user has set them:
// OPENBLAS_NUM_THREADS, BLIS_NUM_THREADS and MKL_NUM_THREADS = 1 (whichever
// BLAS libblas.so.3 is), and OMP_WAIT_POLICY = passive (idle workers sleep).
// libgomp and OpenBLAS read these only when they load, so when the wait policy
// is unset (and GOMP_SPINCOUNT too) sptune sets them and executes itself once
// again, same arguments, same process. If that fails it runs on with libgomp's
// default policy and OpenBLAS set to one thread at run time.
void share_threads_with_the_machine(char** argv);

}  // namespace sptune::cli
