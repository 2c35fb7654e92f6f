#pragma once
// Batch evaluation over MPI ranks (Open MPI): a task farm. Rank 0 runs the
// engine and hands out chunks of a batch to the workers (ranks 1..N-1), each
// of which evaluates its chunk on its own OpenMP team and sends the values
// back. The unit of work is a part of a candidate (Problem::num_parts: a
// design's simulation of one case under one sample), so a generation offers
// candidates x parts units; rank 0 combines each candidate's parts. Load
// balancing is dynamic (two chunks in flight per worker, a new one as soon
// as one comes back: a diverging candidate stops early, others run to the
// horizon) and results are stored by their index in the batch,
// never by arrival, so any rank count gives the results of one thread.
//
// Every rank builds the same problem from the same input; workers call
// serve_mpi_tasks() until rank 0's evaluator shuts the farm down (its
// destructor does, also when the engine throws). A task that throws on a
// worker comes back as an error naming the rank and the candidate; rank 0
// lets the other tasks in flight finish, then throws MpiTaskError.
//
// Its own target (sptune_ga_mpi): the engine and the OpenMP evaluator need no MPI.
//
// MPI_Comm_rank, MPI_Init and MPI_Finalize are called by their PMPI_ names:
// Debian's sequential MUMPS (pulled in by SDPA) exports stubs of those three
// under the MPI_ names, and a binary that links both may bind them to the
// stubs (every rank then says it is rank 0).
#include <mpi.h>

#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

#include "ga/evaluator.hpp"

namespace sptune::ga {

class MpiTaskError : public std::runtime_error {
 public:
  MpiTaskError(int rank, std::uint64_t generation, std::size_t index, const std::string& what);
  int rank() const { return rank_; }
  std::size_t index() const { return index_; }

 private:
  int rank_;
  std::size_t index_;
};

class MpiEvaluator final : public Evaluator {
 public:
  // On rank 0 of `comm`. `threads` is rank 0's own team when it is alone.
  // `problems`: the problems the workers serve, in the same order (empty:
  // the one problem of serve_mpi_tasks); evaluate() takes one of them.
  MpiEvaluator(MPI_Comm comm, int threads, std::vector<const Problem*> problems = {});
  ~MpiEvaluator() override;
  MpiEvaluator(const MpiEvaluator&) = delete;
  MpiEvaluator& operator=(const MpiEvaluator&) = delete;

  std::string name() const override;
  void evaluate(const Problem& problem, const EvaluationBatch& batch, EvaluationResults& results) override;
  // Tells every worker to return from serve_mpi_tasks (once; also on destruction).
  void shutdown();

  int workers() const { return size_ - 1; }
  // Tasks (messages) the last batch was cut into.
  std::size_t last_batch_tasks() const { return tasks_; }
  // Each worker's team size, as it announced it (empty until the first batch).
  const std::vector<int>& worker_threads() const { return worker_threads_; }

 private:
  void meet_workers();

  MPI_Comm comm_;
  int size_ = 1;
  int threads_;
  bool met_ = false;
  bool stopped_ = false;
  std::vector<int> worker_threads_;
  std::vector<const Problem*> problems_;
  std::size_t tasks_ = 0;
};

// On ranks 1..N-1: evaluates the tasks of `problem` on `threads` OpenMP
// threads (0: the OpenMP default) until rank 0 shuts the farm down.
void serve_mpi_tasks(const Problem& problem, MPI_Comm comm, int threads);
// The same for several problems (a task names its problem by its index here).
void serve_mpi_tasks(const std::vector<const Problem*>& problems, MPI_Comm comm, int threads);

}  // namespace sptune::ga
