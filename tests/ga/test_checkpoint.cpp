#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <unistd.h>
#include <string>

#include "ga/checkpoint.hpp"
#include "ga/config_error.hpp"
#include "ga/nsga2.hpp"
#include "ga/problems/zdt.hpp"
#include "ga/serial_evaluator.hpp"
#include "test_helpers.hpp"

namespace sptune::ga {
namespace {

namespace fs = std::filesystem;

class GaCheckpoint : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("sptune_ga_ckpt_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "_" +
            std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  static Nsga2Options options(std::size_t generations) {
    Nsga2Options o;
    o.population = 16;
    o.termination.max_generations = generations;
    o.seed = 77;
    o.reference_point = {1.1, 1.1};
    return o;
  }

  fs::path dir_;
};

std::string error_of(const Problem& p, const Nsga2Options& o) {
  SerialEvaluator e;
  try {
    run_nsga2(p, e, o);
  } catch (const ConfigError& err) {
    return err.what();
  }
  return "";
}

TEST_F(GaCheckpoint, ResumeGivesTheUninterruptedResultBitForBit) {
  const testing::NoisyZdt1 problem;
  SerialEvaluator evaluator;
  const auto full = run_nsga2(problem, evaluator, options(30));

  auto first = options(12);
  first.checkpoint_path = path("run.json");
  const auto part = run_nsga2(problem, evaluator, first);
  EXPECT_EQ(part.summary.generations, 12u);
  EXPECT_FALSE(fs::exists(path("run.json.tmp")));  // renamed into place

  auto rest = options(30);
  rest.resume_from = path("run.json");
  const auto resumed = run_nsga2(problem, evaluator, rest);
  EXPECT_TRUE(resumed.summary.resumed);
  EXPECT_EQ(resumed.summary.resumed_from_generation, 12u);
  testing::expect_same_population(full.population, resumed.population);
  EXPECT_EQ(resumed.summary.evaluations, full.summary.evaluations);
  ASSERT_EQ(resumed.summary.history.size(), full.summary.history.size());
  for (std::size_t g = 0; g < full.summary.history.size(); ++g) {
    EXPECT_EQ(resumed.summary.history[g].hypervolume, full.summary.history[g].hypervolume) << g;
    EXPECT_EQ(resumed.summary.history[g].front_size, full.summary.history[g].front_size) << g;
  }
}

TEST_F(GaCheckpoint, StopFlagWritesTheCheckpointAndResumeFinishesTheRun) {
  const testing::PartlyNan problem;  // NaN and inf values must survive the file too
  SerialEvaluator evaluator;
  auto o = options(25);
  o.reference_point = {2.0, 4.0};
  const auto full = run_nsga2(problem, evaluator, o);

  std::atomic<bool> stop{false};
  auto stopped = o;
  stopped.checkpoint_path = path("stop.json");
  stopped.stop_flag = &stop;
  stopped.on_generation = [&](const GenerationRecord& r) {
    if (r.generation == 9) stop = true;  // as a SIGINT handler would
  };
  const auto part = run_nsga2(problem, evaluator, stopped);
  EXPECT_EQ(part.summary.reason, TerminationReason::stopped_by_user);
  EXPECT_EQ(part.summary.generations, 9u);
  const Checkpoint c = load_checkpoint(path("stop.json"));
  EXPECT_EQ(c.generation, 9u);

  auto rest = o;
  rest.resume_from = path("stop.json");
  const auto resumed = run_nsga2(problem, evaluator, rest);
  EXPECT_EQ(resumed.summary.reason, TerminationReason::max_generations);
  testing::expect_same_population(full.population, resumed.population);
  EXPECT_EQ(resumed.summary.non_finite_evaluations, full.summary.non_finite_evaluations);
}

TEST_F(GaCheckpoint, FileIsVersionedJsonWithTheRngStateAsText) {
  const Zdt problem(1, 5);
  SerialEvaluator evaluator;
  auto o = options(3);
  o.checkpoint_path = path("c.json");
  run_nsga2(problem, evaluator, o);
  std::ifstream in(path("c.json"));
  const auto doc = nlohmann::json::parse(in);
  EXPECT_EQ(doc.at("format"), "sptune-ga-checkpoint");
  EXPECT_EQ(doc.at("version"), kCheckpointVersion);
  EXPECT_EQ(doc.at("state").at("generation"), 3);
  EXPECT_EQ(doc.at("state").at("rng").get<std::string>().rfind("xoshiro256** ", 0), 0u);
  EXPECT_EQ(doc.at("state").at("population").at("decisions").size(), 16u);
  EXPECT_EQ(doc.at("settings").at("seed"), 77);
}

TEST_F(GaCheckpoint, CorruptFilesAreRejectedWithTheReason) {
  const Zdt problem(1, 5);
  auto o = options(5);
  auto write = [&](const std::string& text) {
    std::ofstream(path("bad.json")) << text;
    o.resume_from = path("bad.json");
    return error_of(problem, o);
  };
  EXPECT_NE(write("{ not json").find("not valid JSON"), std::string::npos);
  EXPECT_NE(write("{\"format\": \"sptune-ga-").find("truncated or not valid JSON"), std::string::npos);
  EXPECT_NE(write("[1,2]").find("not an sptune GA checkpoint"), std::string::npos);
  EXPECT_NE(write(R"({"format":"other"})").find("not an sptune GA checkpoint"), std::string::npos);
  EXPECT_NE(write(R"({"name":"a scenario"})").find("not an sptune GA checkpoint"), std::string::npos);
  EXPECT_NE(write(R"({"format":"sptune-ga-checkpoint","version":99})").find("version 99 is not supported"),
            std::string::npos);

  // A good file with one field removed names that field.
  auto good = options(2);
  good.checkpoint_path = path("good.json");
  SerialEvaluator evaluator;
  run_nsga2(problem, evaluator, good);
  std::ifstream in(path("good.json"));
  auto doc = nlohmann::json::parse(in);
  doc["state"].erase("rng");
  EXPECT_NE(write(doc.dump()).find("/state/rng: missing"), std::string::npos);
  doc = nlohmann::json::parse(std::ifstream(path("good.json")));
  doc["state"]["population"]["decisions"][3].erase(0);
  EXPECT_NE(write(doc.dump()).find("/state/population/decisions/3"), std::string::npos);
  doc = nlohmann::json::parse(std::ifstream(path("good.json")));
  doc["state"]["rng"] = "xoshiro256** 12";
  EXPECT_NE(write(doc.dump()).find("/state/rng"), std::string::npos);

  // Decisions are checked against their genes (here [0, 1]), and so are the genes themselves.
  doc = nlohmann::json::parse(std::ifstream(path("good.json")));
  doc["state"]["population"]["decisions"][2][1] = 1e308;
  EXPECT_NE(write(doc.dump()).find("/state/population/decisions/2/1: value 1e+308 is outside its gene [0, 1]"),
            std::string::npos);
  doc = nlohmann::json::parse(std::ifstream(path("good.json")));
  doc["state"]["population"]["decisions"][0][0] = "nan";
  EXPECT_NE(write(doc.dump()).find("/state/population/decisions/0/0"), std::string::npos);
  doc = nlohmann::json::parse(std::ifstream(path("good.json")));
  doc["problem"]["genes"][0]["lower"] = 2.0;
  EXPECT_NE(write(doc.dump()).find("/problem/genes"), std::string::npos);
  // A generation count that wraps the history check around.
  doc = nlohmann::json::parse(std::ifstream(path("good.json")));
  doc["state"]["generation"] = std::numeric_limits<std::uint64_t>::max();
  doc["state"]["history"] = nlohmann::json::array();
  EXPECT_NE(write(doc.dump()).find("/state/history"), std::string::npos);
  // Deep nesting is refused while parsing, before anything recurses over it.
  EXPECT_NE(write(std::string(300000, '[') + std::string(300000, ']')).find("nested deeper than 64 levels"),
            std::string::npos);

  o.resume_from = path("does_not_exist.json");
  EXPECT_NE(error_of(problem, o).find("cannot open"), std::string::npos);
}

TEST_F(GaCheckpoint, MismatchedProblemOrSettingsAreRejectedNamingTheField) {
  SerialEvaluator evaluator;
  auto o = options(2);
  o.checkpoint_path = path("m.json");
  run_nsga2(Zdt(1, 5), evaluator, o);
  auto resume = options(4);
  resume.resume_from = path("m.json");

  EXPECT_NE(error_of(Zdt(1, 6), resume).find("problem dimension (genes) is 5 in the checkpoint but 6 now"),
            std::string::npos);
  EXPECT_NE(error_of(Zdt(2, 5), resume).find("problem name"), std::string::npos);
  EXPECT_NE(error_of(Zdt(2, 5), resume).find("checkpoint '" + path("m.json") + "': written by another run"),
            std::string::npos);
  try {  // a caller above ga/ reports it as bad input naming the file
    run_nsga2(Zdt(2, 5), evaluator, resume);
    ADD_FAILURE() << "resumed a checkpoint of another problem";
  } catch (const CheckpointError& e) {
    EXPECT_EQ(e.file(), path("m.json"));
    EXPECT_EQ(e.reason().rfind("written by another run: problem name", 0), 0u) << e.reason();
  }
  auto bad = resume;
  bad.population = 20;
  EXPECT_NE(error_of(Zdt(1, 5), bad).find("population is 16 in the checkpoint but 20"), std::string::npos);
  bad = resume;
  bad.seed = 78;
  EXPECT_NE(error_of(Zdt(1, 5), bad).find("seed"), std::string::npos);
  bad = resume;
  bad.eta_c = 15;
  EXPECT_NE(error_of(Zdt(1, 5), bad).find("eta_c"), std::string::npos);
  bad = resume;
  bad.mutation_probability = 0.5;
  EXPECT_NE(error_of(Zdt(1, 5), bad).find("mutation_probability"), std::string::npos);
  bad = resume;
  bad.reference_point = {2.0, 2.0};
  EXPECT_NE(error_of(Zdt(1, 5), bad).find("reference_point is [1.1, 1.1]"), std::string::npos);
  EXPECT_EQ(error_of(Zdt(1, 5), resume), "");
}

TEST_F(GaCheckpoint, UnwritablePathIsAConfigError) {
  auto o = options(1);
  o.checkpoint_path = path("no/such/dir/c.json");
  const std::string e = error_of(Zdt(1, 5), o);
  EXPECT_NE(e.find(path("no/such/dir/c.json")), std::string::npos) << e;
  EXPECT_NE(e.find("cannot write"), std::string::npos) << e;
}

}  // namespace
}  // namespace sptune::ga
