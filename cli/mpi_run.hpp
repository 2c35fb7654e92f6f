#pragma once
// How a command evaluates its batches: on this process's OpenMP team, or as
// one rank of an MPI job (`mpirun -n N sptune <command> ... --mpi`), where
// rank 0 runs the command and writes every output and ranks 1..N-1 only
// evaluate (docs/cluster.md). MPI is initialised only when --mpi is given
// and the process was started by mpirun (or srun); --mpi without it runs on
// this process alone and says so.
#include <memory>
#include <string>

#include "ga/evaluator.hpp"
#include "ga/problem.hpp"

namespace sptune::cli {

class MpiRun {
 public:
  MpiRun(bool requested, int threads, bool quiet);
  ~MpiRun();
  MpiRun(const MpiRun&) = delete;
  MpiRun& operator=(const MpiRun&) = delete;

  bool worker() const { return rank_ > 0; }
  int ranks() const { return size_; }
  // Ranks > 0: evaluate `problem`'s tasks until rank 0 is done.
  void serve(const ga::Problem& problem) const;
  // Rank 0: the evaluator of the command's batches (MPI farm, or OpenMP when
  // alone). Create it right after the problem, before anything that may throw:
  // its destruction releases the workers.
  std::unique_ptr<ga::Evaluator> evaluator() const;
  // Rank 0: a log line on the layout, and on idle workers when a batch of
  // `batch_size` candidates of `parts` simulations each is smaller than the farm.
  void describe(std::size_t batch_size, std::size_t parts = 1) const;

 private:
  bool active_ = false;
  int rank_ = 0, size_ = 1;
  int threads_;
  bool quiet_;
};

// Started by mpirun / srun with more than one rank (from the launcher's environment).
int launcher_ranks();
// Exit-2 message when a binary started by mpirun on several ranks is not told --mpi.
std::string mpirun_without_flag_message(int ranks);

}  // namespace sptune::cli
