#pragma once
// For tests only, not part of the MPI evaluator's API (ga/mpi_evaluator.hpp):
// a fault injected on a worker, to check how the farm reports a worker that
// dies or a task that throws. The CLI sets it from SPTUNE_TEST_MPI_FAULT
// (cli/mpi_run.cpp) for its MPI tests.
#include <mpi.h>

#include <vector>

#include "ga/problem.hpp"

namespace sptune::ga {

// When the first task of `generation` arrives, `abort` ends the whole job (as
// a worker that dies would), otherwise the task throws (as a candidate whose
// evaluation fails).
struct MpiFault {
  long generation = -1;  // < 0: none
  bool abort = true;
};

// serve_mpi_tasks (ga/mpi_evaluator.hpp) with `fault` injected.
void serve_mpi_tasks_with_fault(const std::vector<const Problem*>& problems, MPI_Comm comm, int threads,
                                const MpiFault& fault);

}  // namespace sptune::ga
