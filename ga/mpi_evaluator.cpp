#include "ga/mpi_evaluator.hpp"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <deque>
#include <thread>

#include "ga/mpi_fault.hpp"
#include "ga/openmp_evaluator.hpp"

namespace sptune::ga {
namespace {

enum Tag : int { kReady = 1, kTask = 2, kResult = 3, kStop = 4 };

// A chunk: units [first, first + count) of a batch, unit u being part
// u % parts of candidate u / parts (Problem::num_parts), with the seeds and
// genes of the candidates it touches, from first_candidate on.
struct TaskHeader {
  std::uint64_t problem, generation, first, count, dimension, objectives, constraints, parts, part_size,
      first_candidate, candidates;
};
struct ResultHeader {
  std::uint64_t first, count, failed_index;  // failed_index: the candidate
  std::int32_t ok;
};

template <class T>
void append(std::vector<char>& buf, const T* data, std::size_t n) {
  const auto* p = reinterpret_cast<const char*>(data);
  buf.insert(buf.end(), p, p + n * sizeof(T));
}

template <class T>
const char* take(const char* p, T* out, std::size_t n) {
  // An empty span (a problem without constraints) may have a null data():
  // memcpy's pointers must not be null even for zero bytes.
  if (n > 0) std::memcpy(out, p, n * sizeof(T));
  return p + n * sizeof(T);
}

// Waits for a message by polling with a growing pause (1 µs to 200 µs) instead
// of Open MPI's busy wait, so a rank that waits leaves its core to the ranks
// that compute (rank 0 usually shares a node with workers). The added latency
// is below 0.5 % of a design candidate's tens of milliseconds.
void wait_for(MPI_Comm comm, int source, int tag, MPI_Status& status) {
  auto pause = std::chrono::microseconds(1);
  for (int flag = 0;;) {
    MPI_Iprobe(source, tag, comm, &flag, &status);
    if (flag) return;
    std::this_thread::sleep_for(pause);
    pause = std::min(2 * pause, std::chrono::microseconds(200));
  }
}

std::vector<char> receive(MPI_Comm comm, int source, int tag, MPI_Status& status) {
  wait_for(comm, source, tag, status);
  int bytes = 0;
  MPI_Get_count(&status, MPI_BYTE, &bytes);
  std::vector<char> buf(static_cast<std::size_t>(bytes));
  MPI_Recv(buf.data(), bytes, MPI_BYTE, status.MPI_SOURCE, status.MPI_TAG, comm, MPI_STATUS_IGNORE);
  return buf;
}

}  // namespace

MpiTaskError::MpiTaskError(int rank, std::uint64_t generation, std::size_t index, const std::string& what)
    : std::runtime_error("MPI rank " + std::to_string(rank) + ", generation " + std::to_string(generation) +
                         ", candidate " + std::to_string(index) + ": " + what),
      rank_(rank),
      index_(index) {}

MpiEvaluator::MpiEvaluator(MPI_Comm comm, int threads, std::vector<const Problem*> problems)
    : comm_(comm), threads_(threads), problems_(std::move(problems)) {
  MPI_Comm_size(comm_, &size_);
}

MpiEvaluator::~MpiEvaluator() { shutdown(); }

std::string MpiEvaluator::name() const {
  return "mpi(" + std::to_string(size_) + " ranks: 1 engine + " + std::to_string(size_ - 1) + " workers)";
}

void MpiEvaluator::meet_workers() {
  if (met_) return;
  met_ = true;
  worker_threads_.assign(static_cast<std::size_t>(size_ - 1), 1);
  for (int w = 1; w < size_; ++w) {
    MPI_Status status;
    wait_for(comm_, w, kReady, status);
    MPI_Recv(&worker_threads_[static_cast<std::size_t>(w - 1)], 1, MPI_INT, w, kReady, comm_, MPI_STATUS_IGNORE);
  }
}

void MpiEvaluator::shutdown() {
  if (stopped_ || size_ < 2) return;
  stopped_ = true;
  meet_workers();  // a worker that never got a task is still waiting to say it is ready
  for (int w = 1; w < size_; ++w) MPI_Send(nullptr, 0, MPI_BYTE, w, kStop, comm_);
}

void MpiEvaluator::evaluate(const Problem& problem, const EvaluationBatch& batch, EvaluationResults& results) {
  if (size_ < 2) {  // alone: rank 0 evaluates on its own team
    OpenMpEvaluator local(threads_);
    local.evaluate(problem, batch, results);
    return;
  }
  meet_workers();
  std::uint64_t problem_index = 0;
  if (!problems_.empty()) {
    const auto it = std::find(problems_.begin(), problems_.end(), &problem);
    if (it == problems_.end()) throw std::logic_error("MpiEvaluator: " + problem.name() + " is not served by the workers");
    problem_index = static_cast<std::uint64_t>(it - problems_.begin());
  }
  const std::size_t n = batch.size(), m = results.num_objectives, k = results.num_constraints;
  // Units of work: every part of every candidate, so that a generation of
  // fewer candidates than workers still keeps them all busy.
  const std::size_t parts = problem.num_parts(), width = problem.part_size(), units = n * parts;
  std::vector<double> values(units * width);
  // Chunks of one worker team each, handed out in unit order.
  std::deque<std::pair<std::size_t, std::size_t>> pending;  // first unit, count
  std::vector<std::size_t> chunk_of(worker_threads_.begin(), worker_threads_.end());
  const std::size_t smallest = *std::min_element(chunk_of.begin(), chunk_of.end());
  for (std::size_t first = 0; first < units; first += smallest)
    pending.emplace_back(first, std::min(smallest, units - first));
  tasks_ = pending.size();
  std::vector<int> in_flight(static_cast<std::size_t>(size_), 0);
  int outstanding = 0;
  bool failed = false;
  int error_rank = 0;
  std::size_t error_index = 0;
  std::string error_text;
  auto send_to = [&](int w) {
    const auto [first, count] = pending.front();
    pending.pop_front();
    const std::size_t c0 = first / parts, c1 = (first + count - 1) / parts + 1;
    std::vector<char> buf;
    const TaskHeader h{problem_index, batch.generation, first, count, batch.dimension, m, k, parts, width, c0, c1 - c0};
    append(buf, &h, 1);
    append(buf, batch.seeds.data() + c0, c1 - c0);
    append(buf, batch.decisions.data() + c0 * batch.dimension, (c1 - c0) * batch.dimension);
    MPI_Send(buf.data(), static_cast<int>(buf.size()), MPI_BYTE, w, kTask, comm_);
    ++in_flight[static_cast<std::size_t>(w)];
    ++outstanding;
  };
  auto fill = [&] {
    for (int round = 0; round < 2; ++round)  // two chunks in flight per worker
      for (int w = 1; w < size_ && !pending.empty() && !failed; ++w)
        if (in_flight[static_cast<std::size_t>(w)] <= round) send_to(w);
  };
  fill();
  while (outstanding > 0) {
    MPI_Status status;
    const std::vector<char> buf = receive(comm_, MPI_ANY_SOURCE, kResult, status);
    const int w = status.MPI_SOURCE;
    --in_flight[static_cast<std::size_t>(w)];
    --outstanding;
    ResultHeader h{};
    const char* p = take(buf.data(), &h, 1);
    if (h.ok) {
      take(p, values.data() + h.first * width, h.count * width);
    } else if (!failed || h.failed_index < error_index) {  // report the lowest index, as the OpenMP evaluator does
      failed = true;
      error_rank = w;
      error_index = h.failed_index;
      error_text.assign(p, buf.data() + buf.size());
    }
    if (!failed && !pending.empty()) send_to(w);
  }
  if (failed) throw MpiTaskError(error_rank, batch.generation, error_index, error_text);
  combine_batch(problem, batch, values, results);  // on rank 0, from the values one thread computes
}

void serve_mpi_tasks(const Problem& problem, MPI_Comm comm, int threads) {
  serve_mpi_tasks_with_fault(std::vector<const Problem*>{&problem}, comm, threads, MpiFault{});
}

void serve_mpi_tasks(const std::vector<const Problem*>& problems, MPI_Comm comm, int threads) {
  serve_mpi_tasks_with_fault(problems, comm, threads, MpiFault{});
}

void serve_mpi_tasks_with_fault(const std::vector<const Problem*>& problems, MPI_Comm comm, int threads,
                                const MpiFault& fault) {
  int rank = 0;
  PMPI_Comm_rank(comm, &rank);
  OpenMpEvaluator team(threads);
  const int team_size = team.threads();
  MPI_Send(&team_size, 1, MPI_INT, 0, kReady, comm);
  for (;;) {
    MPI_Status status;
    wait_for(comm, 0, MPI_ANY_TAG, status);
    if (status.MPI_TAG == kStop) {
      MPI_Recv(nullptr, 0, MPI_BYTE, 0, kStop, comm, MPI_STATUS_IGNORE);
      return;
    }
    const std::vector<char> buf = receive(comm, 0, kTask, status);
    TaskHeader h{};
    const char* p = take(buf.data(), &h, 1);
    const Problem& problem = *problems.at(std::min<std::size_t>(h.problem, problems.size() - 1));
    const bool inject = fault.generation >= 0 && h.generation == static_cast<std::uint64_t>(fault.generation);
    if (inject && fault.abort) {
      std::fprintf(stderr, "sptune: MPI rank %d: injected fault at generation %llu, candidate %llu: aborting\n", rank,
                   static_cast<unsigned long long>(h.generation), static_cast<unsigned long long>(h.first_candidate));
      std::fflush(stderr);
      MPI_Abort(comm, 70);
    }
    EvaluationBatch chunk;
    chunk.dimension = h.dimension;
    chunk.generation = h.generation;
    chunk.first_index = h.first_candidate;
    chunk.seeds.resize(h.candidates);
    chunk.decisions.resize(h.candidates * h.dimension);
    p = take(p, chunk.seeds.data(), h.candidates);
    take(p, chunk.decisions.data(), h.candidates * h.dimension);
    std::vector<double> values(h.count * h.part_size);
    std::vector<char> out;
    ResultHeader r{h.first, h.count, 0, 1};
    std::string error;
    const std::size_t first_local = h.first - h.first_candidate * h.parts;
    std::size_t failed_unit = first_local;  // the team names the unit that threw; else the task's first
    try {
      if (h.problem >= problems.size() || h.objectives != problem.num_objectives() ||
          h.constraints != problem.num_constraints() || h.parts != problem.num_parts() ||
          h.part_size != problem.part_size())
        throw std::runtime_error("rank " + std::to_string(rank) + " built another problem (" + problem.name() + ")");
      if (inject) throw std::runtime_error("injected exception");
      team.evaluate_parts(problem, chunk, first_local, h.count, values, &failed_unit);
    } catch (const std::exception& e) {
      error = e.what();
    } catch (...) {
      error = "unknown exception";
    }
    if (!error.empty()) {
      r.ok = 0;
      r.failed_index = h.first_candidate + failed_unit / std::max<std::uint64_t>(h.parts, 1);
      append(out, &r, 1);
      append(out, error.data(), error.size());
    } else {
      append(out, &r, 1);
      append(out, values.data(), values.size());
    }
    MPI_Send(out.data(), static_cast<int>(out.size()), MPI_BYTE, 0, kResult, comm);
  }
}

}  // namespace sptune::ga
