#include "cli/mpi_run.hpp"

#include <mpi.h>

#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>

#include "ga/mpi_evaluator.hpp"
#include "ga/mpi_fault.hpp"
#include "ga/openmp_evaluator.hpp"

namespace sptune::cli {
namespace {

int env_int(const char* name) {
  const char* v = std::getenv(name);
  return v ? std::atoi(v) : 0;
}

// SPTUNE_TEST_MPI_FAULT="RANK:GENERATION[:throw]" (tests only).
ga::MpiFault fault_for(int rank) {
  ga::MpiFault f;
  const char* v = std::getenv("SPTUNE_TEST_MPI_FAULT");
  if (!v) return f;
  int r = -1;
  long g = -1;
  char kind[16] = "abort";
  if (std::sscanf(v, "%d:%ld:%15s", &r, &g, kind) >= 2 && r == rank) {
    f.generation = g;
    f.abort = std::string(kind) != "throw";
  }
  return f;
}

}  // namespace

int launcher_ranks() {
  // Open MPI's mpirun, and PMI launchers (srun --mpi=pmi2). Not SLURM_NTASKS:
  // a batch job sets it for every process, launched by srun or not.
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE"})
    if (const int n = env_int(name); n > 0) return n;
  return 0;
}

std::string mpirun_without_flag_message(int ranks) {
  return "started by mpirun on " + std::to_string(ranks) +
         " ranks without --mpi: every rank would run the whole job. Add --mpi (design, verify, ga-bench) to share "
         "the evaluations among the ranks, or run without mpirun (docs/cluster.md)";
}

MpiRun::MpiRun(bool requested, int threads, bool quiet) : threads_(threads), quiet_(quiet) {
  if (!requested) return;
  if (launcher_ranks() == 0) {
    if (!quiet_)
      std::cerr << "sptune: --mpi: not started by mpirun or srun; running on this process alone\n";
    return;
  }
  int provided = 0;
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);  // OpenMP inside, MPI from the main thread
  active_ = true;
  PMPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

MpiRun::~MpiRun() {
  if (active_) PMPI_Finalize();
}

void MpiRun::serve(const ga::Problem& problem) const {
  ga::serve_mpi_tasks_with_fault({&problem}, MPI_COMM_WORLD, threads_, fault_for(rank_));
}

std::unique_ptr<ga::Evaluator> MpiRun::evaluator() const {
  if (!active_) return std::make_unique<ga::OpenMpEvaluator>(threads_);
  return std::make_unique<ga::MpiEvaluator>(MPI_COMM_WORLD, threads_);
}

void MpiRun::describe(std::size_t batch_size, std::size_t parts) const {
  if (!active_ || quiet_) return;
  std::cerr << "sptune: MPI: " << size_ << " ranks: rank 0 runs the engine and writes the outputs, " << size_ - 1
            << " workers evaluate";
  if (threads_ > 0) std::cerr << " on " << threads_ << " threads each";
  std::cerr << "\n";
  const std::size_t units = batch_size * parts;
  if (parts > 1)
    std::cerr << "sptune: MPI: a batch of " << batch_size << " candidates is " << units << " simulations ("
              << parts << " each), handed out one by one\n";
  if (size_ == 1)
    std::cerr << "sptune: MPI: one rank only: rank 0 evaluates on its own threads\n";
  else if (static_cast<std::size_t>(size_ - 1) > units)
    std::cerr << "sptune: MPI: " << size_ - 1 << " workers for batches of " << units
              << " evaluations: some workers stay idle (the results do not change)\n";
}

}  // namespace sptune::cli
