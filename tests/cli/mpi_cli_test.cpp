// The MPI task farm end to end, under Open MPI's mpirun on this machine
// (as root, oversubscribed): 2 and 3 ranks give the bytes of one thread for
// a small design (its tasks one case of one candidate each) and for ga-bench; a worker that dies or throws ends the job
// naming its rank, and --resume from the checkpoint (with or without MPI)
// finishes with the uninterrupted front; the launcher misuses are refused or
// stated. In the sanitizer tree too, with Open MPI's own leaks suppressed
// (tests/sanitizers/lsan-openmpi.supp).
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "tests/cli/run_command.hpp"

namespace sptune::test {
namespace {

const std::string kDesign = std::string(SPTUNE_SOURCE_DIR) + "/tests/schema/small_design.json";

class MpiCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = make_temp_dir("mpi-cli");
  }
  void TearDown() override {
    if (!dir_.empty()) std::filesystem::remove_all(dir_);
  }
  std::string out(const std::string& name) const { return (dir_ / name).string(); }
  std::filesystem::path dir_;
};

TEST_F(MpiCli, DesignOnTwoAndThreeRanksGivesTheFrontOfOneThread) {
  const auto one = run_sptune("-q design " + kDesign + " --no-refine --threads 1 --out " + out("one"));
  ASSERT_EQ(one.exit_status, 0) << one.err;
  for (int ranks : {2, 3}) {
    const std::string o = out("ranks" + std::to_string(ranks));
    const auto r = run_sptune_under(mpirun(ranks), "design " + kDesign + " --no-refine --threads 1 --mpi --out " + o);
    ASSERT_EQ(r.exit_status, 0) << r.err;
    EXPECT_NE(r.err.find("sptune: MPI: " + std::to_string(ranks) + " ranks"), std::string::npos) << r.err;
    // One task per (candidate, case): the two cases of a candidate may run on different workers.
    EXPECT_NE(r.err.find("a batch of 8 candidates is 16 simulations (2 each)"), std::string::npos) << r.err;
    for (const char* file : {"pareto.csv", "pareto.json", "gains.json"})  // history.csv holds wall times
      EXPECT_EQ(read_file(dir_ / "one" / file), read_file(std::filesystem::path(o) / file)) << file << ", " << ranks << " ranks";
  }
}

TEST_F(MpiCli, GaBenchOnTwoAndThreeRanksGivesTheFrontOfOneThread) {
  const std::string args = "ga-bench --problem zdt1 --pop 24 --generations 15 --seed 3 --threads 1";
  ASSERT_EQ(run_sptune(args + " --out " + out("one")).exit_status, 0);
  for (int ranks : {2, 3}) {
    const std::string o = out("ranks" + std::to_string(ranks));
    const auto r = run_sptune_under(mpirun(ranks), "-q " + args + " --mpi --out " + o);
    ASSERT_EQ(r.exit_status, 0) << r.err;
    EXPECT_NE(nlohmann::json::parse(r.out)["evaluator"].get<std::string>().find("mpi("), std::string::npos) << r.out;
    for (const char* file : {"pareto.csv", "pareto.json"})
      EXPECT_EQ(read_file(dir_ / "one" / file), read_file(std::filesystem::path(o) / file)) << file << ", " << ranks << " ranks";
  }
}

TEST_F(MpiCli, VerifyOnThreeRanksGivesTheBytesOfOneThread) {
  const std::string args = "verify -n 10 --no-sensitivity --threads 1";
  ASSERT_EQ(run_sptune("-q " + args + " --out " + out("one")).exit_status, 0);
  const auto r = run_sptune_under(mpirun(3), "-q " + args + " --mpi --out " + out("three"));
  ASSERT_EQ(r.exit_status, 0) << r.err;
  for (const char* file : {"verify.json", "samples.csv", "worst-sample.json"})
    EXPECT_EQ(read_file(dir_ / "one" / file), read_file(dir_ / "three" / file)) << file;
}

TEST_F(MpiCli, AWorkerThatDiesEndsTheJobAndResumeFinishesTheUninterruptedFront) {
  const auto whole = run_sptune("-q design " + kDesign + " --no-refine --threads 1 --out " + out("whole"));
  ASSERT_EQ(whole.exit_status, 0) << whole.err;
  // Rank 1 aborts when the first task of generation 2 reaches it.
  const auto r = run_sptune_under(mpirun(3, "SPTUNE_TEST_MPI_FAULT=1:2"),
                                  "design " + kDesign + " --no-refine --threads 1 --mpi --out " + out("killed"));
  EXPECT_NE(r.exit_status, 0);
  EXPECT_NE(r.err.find("MPI rank 1: injected fault at generation 2"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir_ / "killed" / "pareto.csv"));
  const auto checkpoint = nlohmann::json::parse(read_file(dir_ / "killed" / "checkpoint.json"));
  EXPECT_EQ(checkpoint["state"]["generation"].get<int>(), 1);  // the last complete generation, whole
  // Resume without MPI, and on two ranks: the uninterrupted run's front.
  const std::string cp = out("killed") + "/checkpoint.json";
  const auto alone = run_sptune("-q design " + kDesign + " --no-refine --threads 1 --resume " + cp + " --out " + out("alone"));
  ASSERT_EQ(alone.exit_status, 0) << alone.err;
  const auto two = run_sptune_under(mpirun(2), "-q design " + kDesign + " --no-refine --mpi --resume " + cp + " --out " + out("two"));
  ASSERT_EQ(two.exit_status, 0) << two.err;
  for (const char* file : {"pareto.csv", "pareto.json"}) {
    EXPECT_EQ(read_file(dir_ / "whole" / file), read_file(dir_ / "alone" / file)) << file;
    EXPECT_EQ(read_file(dir_ / "whole" / file), read_file(dir_ / "two" / file)) << file;
  }
}

TEST_F(MpiCli, AWorkerThatThrowsEndsTheJobNamingRankAndCandidate) {
  const auto r = run_sptune_under(mpirun(3, "SPTUNE_TEST_MPI_FAULT=2:1:throw"),
                                  "design " + kDesign + " --no-refine --threads 1 --mpi --out " + out("threw"));
  EXPECT_EQ(r.exit_status, 1) << r.err;
  EXPECT_NE(r.err.find("the evaluation failed on MPI rank 2, generation 1, candidate"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("injected exception"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("resume with --resume"), std::string::npos) << r.err;
  EXPECT_EQ(nlohmann::json::parse(read_file(dir_ / "threw" / "checkpoint.json"))["state"]["generation"].get<int>(), 0);
}

TEST_F(MpiCli, LauncherMisusesAreRefusedOrStated) {
  // mpirun without --mpi: every rank refuses, instead of running N copies.
  const auto copies = run_sptune_under(mpirun(2), "ga-bench --pop 8 --generations 2");
  EXPECT_EQ(copies.exit_status, 2);
  EXPECT_NE(copies.err.find("without --mpi"), std::string::npos) << copies.err;
  // --mpi without mpirun: runs alone and says so.
  const auto alone = run_sptune("ga-bench --pop 8 --generations 2 --mpi");
  EXPECT_EQ(alone.exit_status, 0) << alone.err;
  EXPECT_NE(alone.err.find("not started by mpirun"), std::string::npos) << alone.err;
  // More workers than a generation has candidates: idle workers, the same front.
  const std::string args = "ga-bench --problem zdt2 --pop 4 --generations 6 --threads 1";
  ASSERT_EQ(run_sptune(args + " --out " + out("one")).exit_status, 0);
  const auto many = run_sptune_under(mpirun(6), args + " --mpi --out " + out("six"));
  ASSERT_EQ(many.exit_status, 0) << many.err;
  EXPECT_NE(many.err.find("some workers stay idle"), std::string::npos) << many.err;
  EXPECT_EQ(read_file(dir_ / "one" / "pareto.csv"), read_file(dir_ / "six" / "pareto.csv"));
}

}  // namespace
}  // namespace sptune::test
