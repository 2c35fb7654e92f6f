// The design run end to end through the CLI on a small problem: outputs exist
// and load back, threads do not change results, resume gives the same front,
// the chosen gains re-simulate to the recorded objectives, bad input fails
// before any simulation.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "tests/cli/case_metrics.hpp"
#include "tests/cli/run_command.hpp"
#include "tests/cli/small_design.hpp"

namespace sptune::test {
namespace {

using nlohmann::json;

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

class DesignCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = make_temp_dir("design");
    write_file(dir_ / "small.json", small_design().dump(2));
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  CommandResult design(const std::string& out, const std::string& extra = "") {
    return run_sptune("design " + (dir_ / "small.json").string() + " -q --out " + (dir_ / out).string() + " " + extra);
  }
  std::filesystem::path dir_;
};

TEST_F(DesignCli, TheCertificateFlagsACoarseStepAndAutoChoosesAFinerOne) {
  // Ts = 5 ms with one RK4 step per sample: the certificate fails, warns and
  // names a step; "auto" then designs with RK4 at a step that passes.
  json s = small_design(0.6, 2);
  s["simulation"]["sample_period"] = 0.005;
  s["simulation"]["integrator"] = {{"method", "rk4"}, {"rk4_max_step", 0.005}};
  s["design"]["refine"]["enabled"] = false;
  write_file(dir_ / "coarse.json", s.dump(2));
  const CommandResult coarse =
      run_sptune("design " + (dir_ / "coarse.json").string() + " --threads 2 --out " + (dir_ / "c").string());
  ASSERT_EQ(coarse.exit_status, 0) << coarse.err;
  const json cert = json::parse(slurp(dir_ / "c/run.json")).at("fixed_step_certificate");
  EXPECT_FALSE(cert["passed"].get<bool>()) << cert.dump();
  EXPECT_NE(coarse.out.find("FAILED"), std::string::npos) << coarse.out;
  EXPECT_NE(coarse.err.find("warning: the fixed-step results deviate"), std::string::npos) << coarse.err;

  s["simulation"]["integrator"]["method"] = "auto";
  write_file(dir_ / "auto.json", s.dump(2));
  const CommandResult automatic =
      run_sptune("design " + (dir_ / "auto.json").string() + " --threads 2 --out " + (dir_ / "au").string());
  ASSERT_EQ(automatic.exit_status, 0) << automatic.err;
  const json run = json::parse(slurp(dir_ / "au/run.json"));
  const json& chosen = run.at("integrator_choice").at("chosen");
  EXPECT_EQ(chosen["method"], "rk4");
  EXPECT_LT(chosen["rk4_max_step"].get<double>(), 0.005);
  // The design run at the chosen step is certified in its turn.
  EXPECT_TRUE(run.at("fixed_step_certificate").at("passed").get<bool>()) << run["fixed_step_certificate"].dump();
  EXPECT_NE(automatic.out.find("integrator auto:"), std::string::npos) << automatic.out;
}

TEST_F(DesignCli, SmallDesignWritesValidOutputsThatResimulate) {
  const CommandResult r = design("a", "--threads 2");
  ASSERT_EQ(r.exit_status, 0) << r.err;
  for (const char* f : {"pareto.csv", "pareto.json", "gains.json", "history.csv", "run.json", "checkpoint.json",
                        "trace-no_load.csv", "trace-loaded.csv"})
    EXPECT_TRUE(std::filesystem::exists(dir_ / "a" / f)) << f;
  const json gains = json::parse(slurp(dir_ / "a/gains.json"));
  EXPECT_EQ(gains["schema_version"], 1);
  EXPECT_EQ(gains["controller"]["type"], "task_ismc");
  EXPECT_EQ(gains["cases"], json::array({"no_load", "loaded"}));
  ASSERT_TRUE(gains["objectives"].contains("worst rms_error[x,y,z]"));
  for (const auto& p : gains["parameters"]) EXPECT_TRUE(p.contains("unit")) << p.dump();
  const json history = json::parse(slurp(dir_ / "a/run.json"));
  EXPECT_EQ(history["generations"], 3);
  EXPECT_EQ(history["evaluations"], 32);
  // The recorded objectives are reproduced by simulating the gains again.
  EXPECT_EQ(history["final_objectives_resimulated"][0], gains["objectives"]["worst rms_error[x,y,z]"]);
  // The certificate: every candidate's RK4 and CVODE values, a verdict that
  // follows from them and the threshold.
  const json& cert = history.at("fixed_step_certificate");
  ASSERT_TRUE(cert.contains("candidates")) << cert.dump();
  EXPECT_GE(cert["candidates"].size(), 2u);
  EXPECT_EQ(cert["candidates"][0]["role"].get<std::string>().rfind("chosen", 0), 0u);
  EXPECT_EQ(cert["quantities"].size(), 2u);
  EXPECT_EQ(cert["threshold"], 0.01);
  if (!cert["worst"].is_null())
    EXPECT_EQ(cert["passed"].get<bool>(), cert["worst"].get<double>() <= 0.01) << cert.dump();

  // sptune simulate with the exported controller reproduces the per-case objective exactly.
  const CommandResult s = run_sptune("simulate " + (dir_ / "small.json").string() + " -q -c " +
                                     (dir_ / "a/gains.json").string() + " --out " + (dir_ / "s").string());
  ASSERT_EQ(s.exit_status, 0) << s.err;
  const json m = json::parse(slurp(dir_ / "s/metrics.json"));
  for (const auto& c : m["cases"]) {
    EXPECT_EQ(worst_translation_rms(c), gains["objectives_per_case"][c["name"].get<std::string>()]["worst rms_error[x,y,z]"].get<double>())
        << c["name"];
  }

  const CommandResult hdr = run_sptune("export " + (dir_ / "a/gains.json").string() + " --format header");
  ASSERT_EQ(hdr.exit_status, 0) << hdr.err;
  EXPECT_NE(hdr.out.find("inline constexpr double g1[6] = {"), std::string::npos) << hdr.out;
  const CommandResult js = run_sptune("export " + (dir_ / "a/gains.json").string());
  EXPECT_EQ(json::parse(js.out)["controller"], "task_ismc");
}

TEST_F(DesignCli, ThreadsDoNotChangeTheFrontAndResumeMatches) {
  ASSERT_EQ(design("t1", "--threads 1 --no-refine").exit_status, 0);
  ASSERT_EQ(design("t2", "--threads 2 --no-refine").exit_status, 0);
  EXPECT_EQ(slurp(dir_ / "t1/pareto.csv"), slurp(dir_ / "t2/pareto.csv"));
  EXPECT_EQ(slurp(dir_ / "t1/pareto.json"), slurp(dir_ / "t2/pareto.json"));
  // A 1-generation run's checkpoint, resumed to 3 generations, ends where the full run does.
  json one = small_design();
  one["design"]["ga"]["generations"] = 1;
  write_file(dir_ / "one.json", one.dump());
  ASSERT_EQ(run_sptune("design " + (dir_ / "one.json").string() + " -q --no-refine --out " + (dir_ / "g1").string())
                .exit_status,
            0);
  const CommandResult resumed = design("res", "--no-refine --resume " + (dir_ / "g1/checkpoint.json").string());
  ASSERT_EQ(resumed.exit_status, 0) << resumed.err;
  EXPECT_EQ(slurp(dir_ / "t1/pareto.json"), slurp(dir_ / "res/pareto.json"));
}

TEST_F(DesignCli, BadDesignsFailBeforeSimulating) {
  auto expect_error = [&](json d, const std::string& needle) {
    write_file(dir_ / "bad.json", d.dump());
    const CommandResult r = run_sptune("design " + (dir_ / "bad.json").string() + " -q --out " + (dir_ / "bad").string());
    EXPECT_EQ(r.exit_status, 2) << needle;
    EXPECT_NE(r.err.find(needle), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir_ / "bad/pareto.csv"));
  };
  json d = small_design();
  d["design"]["search"]["kp"]["lower"] = 2e5;
  expect_error(d, "/design/search/kp/lower: empty or inverted range");
  d = small_design();
  d["design"]["objectives"][0]["metric"] = "rms_eror";
  expect_error(d, "did you mean \"rms_error\"");
  d = small_design();
  d["design"]["search"]["kq"] = {{"lower", 1}, {"upper", 2}};
  expect_error(d, "/design/search/kq: unknown parameter of task_ismc \"kq\"");
  d = small_design();
  d["design"]["cases"] = {"no_lod"};
  expect_error(d, "unknown case \"no_lod\" (did you mean \"no_load\"?)");
  d = small_design();
  d["cases"][0]["trajectory"]["type"] = "spiral";
  expect_error(d, "/cases/0/trajectory");
  d = small_design();
  d["design"]["ga"]["population"] = 7;
  expect_error(d, "population must be even");
  CommandResult p = run_sptune("design " + (dir_ / "small.json").string() + " -q --prefer 1,2,3 --out " +
                               (dir_ / "pref").string());
  EXPECT_EQ(p.exit_status, 2);
  EXPECT_NE(p.err.find("one weight per objective"), std::string::npos) << p.err;
  const CommandResult r = run_sptune("design " + (dir_ / "small.json").string() + " -q --out /proc/no/such");
  EXPECT_EQ(r.exit_status, 2);
  EXPECT_NE(r.err.find("output folder"), std::string::npos) << r.err;
}

TEST_F(DesignCli, BadCheckpointIsBadInputNamingTheFile) {
  auto expect_refused = [&](const std::filesystem::path& checkpoint, const std::string& needle) {
    const CommandResult r = design("bad", "--no-refine --resume " + checkpoint.string());
    EXPECT_EQ(r.exit_status, 2) << r.err;
    EXPECT_NE(r.err.find(checkpoint.string()), std::string::npos) << "message does not name the file: " << r.err;
    EXPECT_NE(r.err.find(needle), std::string::npos) << "missing \"" << needle << "\" in: " << r.err;
    EXPECT_EQ(r.err.find("internal error"), std::string::npos) << r.err;
  };
  // A checkpoint of a 1-generation run of another scenario (another name).
  json other = small_design();
  other["name"] = "other";
  other["design"]["ga"]["generations"] = 1;
  write_file(dir_ / "other.json", other.dump());
  ASSERT_EQ(run_sptune("design " + (dir_ / "other.json").string() + " -q --no-refine --out " + (dir_ / "o").string())
                .exit_status,
            0);
  const std::string good = slurp(dir_ / "o/checkpoint.json");
  expect_refused(dir_ / "o/checkpoint.json", "another run");

  write_file(dir_ / "truncated.json", good.substr(0, good.size() / 2));
  expect_refused(dir_ / "truncated.json", "truncated or not valid JSON");
  expect_refused(dir_ / "small.json", "not an sptune GA checkpoint");  // a scenario, not a checkpoint
  json future = json::parse(good);
  future["version"] = 99;
  write_file(dir_ / "future.json", future.dump());
  expect_refused(dir_ / "future.json", "version 99");
  EXPECT_FALSE(std::filesystem::exists(dir_ / "bad/pareto.csv"));
}

TEST_F(DesignCli, ThesisPresetRunsWithTheThesisGaSettings) {
  // The thesis preset with its GA settings (population 20, 20 generations,
  // pc 0.8, pm 0.01) on a shortened horizon.
  json t = json::parse(slurp(std::filesystem::path(SPTUNE_SOURCE_DIR) / "scenarios/thesis/design_task_ismc.json"));
  EXPECT_EQ(t["design"]["ga"]["population"], 20);
  EXPECT_EQ(t["design"]["ga"]["generations"], 20);
  t["simulation"]["horizon"] = 0.02;
  write_file(dir_ / "thesis.json", t.dump());
  const CommandResult r = run_sptune("design " + (dir_ / "thesis.json").string() + " -q --out " + (dir_ / "th").string());
  ASSERT_EQ(r.exit_status, 0) << r.err;
  const json run = json::parse(slurp(dir_ / "th/run.json"));
  EXPECT_EQ(run["evaluations"], 20 * 21);
  EXPECT_EQ(run["design"]["ga"]["crossover"], 0.8);
  EXPECT_EQ(run["design"]["ga"]["mutation"], 0.01);
}

}  // namespace
}  // namespace sptune::test

namespace sptune::test {
namespace {

TEST(DesignResume, AResumeSaysHowFarItRanOrWhyItRanNothing) {
  const auto dir = make_temp_dir("design-resume");
  for (int g : {1, 2, 3}) {
    json s = small_design(0.2, g);
    write_file(dir / ("g" + std::to_string(g) + ".json"), s.dump());
  }
  const auto design = [&](int g, const std::string& out, const std::string& extra) {
    return run_sptune("design " + (dir / ("g" + std::to_string(g) + ".json")).string() + " --no-refine --no-certificate --out " +
                      (dir / out).string() + " " + extra);
  };
  ASSERT_EQ(design(2, "two", "-q").exit_status, 0);
  const std::string checkpoint = (dir / "two/checkpoint.json").string();
  const CommandResult longer = design(3, "three", "--resume " + checkpoint);
  ASSERT_EQ(longer.exit_status, 0) << longer.err;
  EXPECT_NE(longer.err.find("resumed at generation 2, ran to 3"), std::string::npos) << longer.err;
  // The resumed run's history goes on from the checkpoint's: the same
  // hypervolumes for generations 0-2, then generation 3's, none zero or nan.
  const auto hv_column = [&](const std::string& out) {
    std::vector<double> hv;
    std::istringstream in(read_file(dir / out / "history.csv"));
    std::string line;
    std::getline(in, line);
    while (std::getline(in, line)) {
      std::istringstream cells(line);
      std::string c;
      for (int i = 0; i < 3; ++i) std::getline(cells, c, ',');
      hv.push_back(std::stod(c));
    }
    return hv;
  };
  const std::vector<double> before = hv_column("two"), after = hv_column("three");
  ASSERT_EQ(before.size(), 3u);
  ASSERT_EQ(after.size(), 4u);
  for (std::size_t g = 0; g < 3; ++g) EXPECT_EQ(after[g], before[g]) << g;
  for (double h : after) EXPECT_TRUE(h > 0.0 && std::isfinite(h)) << h;
  EXPECT_GE(after[3], 0.99 * after[2]);
  const CommandResult shorter = design(1, "one", "--resume " + checkpoint);
  ASSERT_EQ(shorter.exit_status, 0) << shorter.err;
  EXPECT_NE(shorter.err.find("the checkpoint is at generation 2, at or past the 1 generations this design asks for: "
                             "no generation was run"),
            std::string::npos)
      << shorter.err;
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace sptune::test

namespace sptune::test {
namespace {

TEST(DesignHypervolume, WithoutAReferencePointTheRunSaysWhyAndWhereItCameFromOtherwise) {
  const auto dir = make_temp_dir("design-hv");
  json s = small_design(0.2, 1);
  s["design"]["refine"]["enabled"] = false;
  write_file(dir / "ok.json", s.dump());
  const CommandResult ok = run_sptune("design " + (dir / "ok.json").string() + " --no-certificate --out " + (dir / "ok").string());
  ASSERT_EQ(ok.exit_status, 0) << ok.err;
  EXPECT_EQ(json::parse(read_file(dir / "ok/run.json"))["reference_point_source"], "twice the base design's objectives");
  // A force limit no design meets: the base design is infeasible, so there is no reference point.
  s["design"]["constraints"] = json::array({{{"type", "max_peak_force"}, {"limit", 1.0}}});
  write_file(dir / "none.json", s.dump());
  const CommandResult none =
      run_sptune("design " + (dir / "none.json").string() + " --no-certificate --out " + (dir / "none").string());
  EXPECT_NE(none.err.find("note: hypervolume: none: the base design's objectives are infeasible, so no hypervolume is "
                          "recorded; give design.reference_point"),
            std::string::npos)
      << none.err;
  const json run = json::parse(read_file(dir / "none/run.json"));
  EXPECT_EQ(run["reference_point"], json::array());
  EXPECT_EQ(run["reference_point_source"].get<std::string>().rfind("none: ", 0), 0u);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace sptune::test

namespace sptune::test {
namespace {

std::vector<std::vector<std::string>> csv_rows(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> row;
    std::string cell;
    bool quoted = false;
    for (char c : line) {
      if (c == '"') quoted = !quoted;
      else if (c == ',' && !quoted) row.push_back(cell), cell.clear();
      else cell += c;
    }
    row.push_back(cell);
    rows.push_back(row);
  }
  return rows;
}

TEST(DesignOutputs, TheKneeRespectsDecadesAndTheRefinedDesignIsTheOneMarked) {
  // One generation and 20 refinement steps: the GA's knee is far from the
  // front's best, so the refinement finds a point that dominates it.
  const auto dir = make_temp_dir("design-outputs");
  json s = small_design(0.2, 1);
  s["design"]["refine"]["max_evaluations"] = 20;
  write_file(dir / "d.json", s.dump());
  const CommandResult r = run_sptune("design " + (dir / "d.json").string() + " --no-certificate --out " + (dir / "o").string());
  ASSERT_EQ(r.exit_status, 0) << r.err;
  const json run = json::parse(read_file(dir / "o/run.json"));
  const json gains = json::parse(read_file(dir / "o/gains.json"));
  const auto rows = csv_rows(read_file(dir / "o/pareto.csv"));
  ASSERT_GE(rows.size(), 3u);
  const std::size_t genes = 3, role = genes + 4, chosen = genes + 3;
  ASSERT_EQ(rows[0][role], "role");

  // The knee, recomputed from the front rows: each objective in log10 when
  // the front spans more than two decades (the chattering objective does).
  std::vector<std::vector<double>> f;
  std::size_t ga_choice = 0;
  for (std::size_t k = 1; k < rows.size(); ++k) {
    if (rows[k][role] == "refined") continue;
    if (rows[k][role] == "ga_choice") ga_choice = f.size();
    f.push_back({std::stod(rows[k][genes]), std::stod(rows[k][genes + 1])});
  }
  std::vector<bool> log(2);
  std::vector<double> lo(2, 1e300), hi(2, -1e300);
  for (const auto& p : f)
    for (int i = 0; i < 2; ++i) lo[i] = std::min(lo[i], p[i]), hi[i] = std::max(hi[i], p[i]);
  for (int i = 0; i < 2; ++i) {
    log[i] = lo[i] > 0 && hi[i] > 100 * lo[i];
    EXPECT_EQ(run["choice"]["normalisation"][i]["scale"], log[i] ? "log10" : "linear") << i;
  }
  EXPECT_TRUE(log[1]) << "the chattering front spans less than two decades: the test no longer contrasts the scales";
  std::size_t knee = 0;
  double best = 1e300;
  for (std::size_t k = 0; k < f.size(); ++k) {
    double d = 0;
    for (int i = 0; i < 2; ++i) {
      const double u = log[i] ? (std::log10(f[k][i]) - std::log10(lo[i])) / (std::log10(hi[i]) - std::log10(lo[i]))
                              : (f[k][i] - lo[i]) / (hi[i] - lo[i]);
      d += u * u;
    }
    if (d < best) best = d, knee = k;
  }
  EXPECT_EQ(ga_choice, knee);

  // The refined design: kept, the row marked chosen, the GA's choice not;
  // it is what gains.json holds and no objective is worse than the GA's.
  ASSERT_TRUE(gains["refined"].get<bool>()) << r.out;
  EXPECT_EQ(gains["refinement"]["rule"].get<std::string>().rfind("kept only when feasible", 0), 0u);
  const auto& last = rows.back();
  EXPECT_EQ(last[role], "refined");
  EXPECT_EQ(last[chosen], "1");
  int marked = 0;
  for (std::size_t k = 1; k < rows.size(); ++k) marked += rows[k][chosen] == "1";
  EXPECT_EQ(marked, 1);
  const auto labels = run["objective_names"];
  for (int i = 0; i < 2; ++i) {
    EXPECT_EQ(std::stod(last[genes + i]), gains["objectives"][labels[i].get<std::string>()].get<double>());
    EXPECT_LE(std::stod(last[genes + i]), f[ga_choice][i]) << i;
  }
  EXPECT_EQ(std::stod(last[0]), gains["controller"]["params"]["k"][0].get<double>());  // the gene k, on every axis
  const json pareto = json::parse(read_file(dir / "o/pareto.json"));
  EXPECT_TRUE(pareto["refined"]["chosen"].get<bool>());
  for (const auto& p : pareto["population"]) EXPECT_FALSE(p["chosen"].get<bool>());
  if (std::filesystem::exists(dir / "o/pareto.svg"))
    EXPECT_NE(read_file(dir / "o/pareto.svg").find("GA choice before refinement"), std::string::npos);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace sptune::test

namespace sptune::test {
namespace {

TEST(DesignOutputs, AChosenDesignThatChattersIsWarnedAboutAndASmoothOneIsNot) {
  // The boundary layer searched only where its sampled loop is unstable
  // (Ts K/(phi m) >> 2 on the rotational axes), then only where it is stable.
  const auto dir = make_temp_dir("design-chatter");
  const auto run_with_phi = [&](double lower, double upper, const std::string& out) {
    json s = small_design(0.2, 1);
    s["design"]["search"]["phi"] = {{"lower", lower}, {"upper", upper}, {"log", true}};
    s["design"]["refine"]["enabled"] = false;
    write_file(dir / (out + ".json"), s.dump());
    const CommandResult r =
        run_sptune("design " + (dir / (out + ".json")).string() + " --no-certificate --out " + (dir / out).string());
    EXPECT_EQ(r.exit_status, 0) << r.err;
    return std::make_pair(r, json::parse(read_file(dir / out / "run.json")).at("chattering_check"));
  };
  const auto [thin, thin_check] = run_with_phi(0.001, 0.003, "thin");
  EXPECT_FALSE(thin_check["switching_margin"]["stable"].get<bool>()) << thin_check.dump();
  EXPECT_GT(thin_check["switching_margin"]["loop_gain"].get<double>(), 2.0);
  EXPECT_GT(thin_check["force_reversal_rate"].get<double>(), 0.2);
  EXPECT_NE(thin.err.find("warning: the chosen design's sampled switching loop is unstable"), std::string::npos) << thin.err;
  EXPECT_NE(thin.err.find("warning: the chosen design chatters"), std::string::npos) << thin.err;
  const auto [wide, wide_check] = run_with_phi(0.5, 2.0, "wide");
  EXPECT_TRUE(wide_check["switching_margin"]["stable"].get<bool>()) << wide_check.dump();
  EXPECT_LT(wide_check["force_reversal_rate"].get<double>(), 0.2);
  EXPECT_EQ(wide_check["warnings"], json::array());
  EXPECT_EQ(wide.err.find("warning: the chosen design"), std::string::npos) << wide.err;
  std::filesystem::remove_all(dir);
}

TEST(SimulateCli, ARunThatLeavesTheBoxPrintsTheSwitchingMargin) {
  // The thesis gains at Ts = 10 ms: the switching loop gain is hundreds of times its limit.
  const auto dir = make_temp_dir("simulate-margin");
  json s = small_design(0.3, 1);
  s.erase("design");
  s["simulation"]["sample_period"] = 0.01;
  s["cases"] = json::array({s["cases"][0]});
  write_file(dir / "s.json", s.dump());
  const CommandResult r = run_sptune("simulate " + (dir / "s.json").string() + " -q --out " + (dir / "o").string());
  EXPECT_EQ(r.exit_status, 1) << r.out;
  EXPECT_NE(r.out.find("switching loop gain Ts*K/(phi*m) = "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(": the sampled switching loop is unstable"), std::string::npos) << r.out;
  const json c = json::parse(read_file(dir / "o/metrics.json"))["cases"][0];
  EXPECT_NE(c["status"], "completed");
  EXPECT_NE(c["stability_hint"].get<std::string>().find("stable below 2"), std::string::npos);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace sptune::test
