// The controller runtime's step time and allocations, per controller type
// and leg-sensor mode: the median, 99.9th percentile and worst of 10^6
// sptune_controller_step calls (through the C ABI and the shared library, as
// a machine's loop calls it), and the allocations counted by an interposed
// allocator over all of them (bench/counting_allocator.hpp). The inputs are
// a closed-loop simulation's own controller inputs (1 s of the scenario's
// first case), replayed over and over; each pass starts with a reset, so the
// steps that start the law are among those timed.
//
//   runtime_step_bench [--steps N] [--filter TEXT]
//
// Exit status 1 when a step failed or allocated. docs/deployment.md has the
// figures.
#include <sptune/control.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <new>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "bench/counting_allocator.hpp"
#include "lib/control/controller_registry.hpp"
#include "lib/scenario/gains_file.hpp"
#include "lib/scenario/prepared_scenario.hpp"
#include "lib/scenario/scenario_file.hpp"
#include "lib/sim/closed_loop.hpp"

namespace sptune {
namespace {

const std::filesystem::path kScenarios(SPTUNE_SCENARIO_DIR);

std::string read(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

struct Config {
  std::string name;
  std::string scenario;    // under scenarios/
  std::string controller;  // a file under scenarios/, JSON text, or "" for the scenario's own
  std::string mode;        // a measurement mode replacing the scenario's, or ""
  double horizon = 1.0;
};

const char* const kComputedTorquePd = R"({"type": "computed_torque_pd", "params": {"kp": 40000.0, "kd": 360.0}})";

std::vector<Config> configs() {
  const std::string loaded = "thesis/ch5_fast_loaded.json", presets = "thesis/controllers/";
  return {
      {"pid", loaded, presets + "pid_table_5_2.json"},
      {"task_smc", loaded, presets + "task_smc.json"},
      {"task_ismc", loaded, presets + "task_ismc.json"},
      {"joint_ismc", loaded, presets + "joint_ismc.json"},
      {"computed_torque_pd", loaded, kComputedTorquePd},
      {"hybrid_sync_smc", loaded, presets + "hybrid_sync_smc.json"},
      {"fuzzy_pid", "thesis/ch4_fuzzy_pid.json", presets + "fuzzy_pid.json", "", 0.2},
      {"task_fsmc", loaded, presets + "task_fsmc.json"},
      {"task_fsmc_pi", loaded, presets + "task_fsmc_pi.json"},
      {"task_nfsmc", loaded, presets + "task_nfsmc.json"},
      {"default design (task_ismc)", "examples/sampled_task_ismc.json", "../results/default-design/gains.json"},
      {"task_ismc, legs (Newton-Raphson)", "examples/ch5_fast_legs_hybrid.json", "", "legs"},
      {"task_ismc, legs_nn", "examples/ch5_fast_legs_hybrid.json", "", "legs_nn"},
      {"task_ismc, legs_hybrid", "examples/ch5_fast_legs_hybrid.json", "", "legs_hybrid"},
  };
}

struct Result {
  double median = 0, p999 = 0, worst = 0;  // s
  std::uint64_t allocations = 0;
  std::uint64_t open_allocations = 0;  // by sptune_controller_open: the count reaches into the library
  std::string error;
};

Result run(const Config& c, long steps) {
  const std::filesystem::path scenario_path = kScenarios / c.scenario;
  nlohmann::json scenario = nlohmann::json::parse(read(scenario_path));
  if (!c.mode.empty()) {
    scenario["simulation"]["measurement"]["mode"] = c.mode;
    if (c.mode == "legs") scenario["simulation"]["measurement"].erase("network");
  }
  scenario["simulation"]["horizon"] = c.horizon;
  for (auto& cs : scenario["cases"]) cs.erase("horizon");
  const std::string scenario_text = scenario.dump();

  std::string controller_text, controller_source = "<controller>";
  if (!c.controller.empty()) {
    if (c.controller.front() == '{') {
      controller_text = c.controller;
    } else {
      controller_source = (kScenarios / c.controller).string();
      controller_text = read(controller_source);
    }
  }
  // The simulated loop's controller inputs, as `sptune simulate --control-log` records them.
  const ScenarioSpec spec = load_scenario(scenario, scenario_path.string());
  const PreparedScenario prepared = prepare_scenario(spec, scenario_path.string());
  JsonPath at;
  const ControllerSpec controller =
      controller_text.empty() ? *spec.controller
                              : load_controller_document(nlohmann::json::parse(controller_text), controller_source, at);
  auto law = make_controller(controller, prepared.nominal, at);
  ControlLog log;
  ClosedLoopSimulator sim;
  const SimSummary summary = sim.run(prepared.cases.front().setup(prepared.nominal), *law, case_seed(1, 0), nullptr, &log);
  Result r;
  if (!summary.ok()) {
    r.error = "the simulation for the inputs did not finish: " + summary.reason;
    return r;
  }

  sptune_open_options o;
  sptune_open_options_init(&o);
  o.gains_json = controller_text.empty() ? nullptr : controller_text.c_str();
  o.gains_path = controller_source.c_str();
  o.scenario_json = scenario_text.c_str();
  o.scenario_path = scenario_path.c_str();
  o.seed = log.controller_seed();
  o.allow_other_scenario = 1;  // the horizon is shortened
  sptune_controller* h = nullptr;
  bench::start_counting_allocations();
  const sptune_status opened = sptune_controller_open(&o, &h);
  r.open_allocations = bench::stop_counting_allocations();
  if (opened != SPTUNE_OK) {
    r.error = std::string("open: ") + sptune_controller_last_error(h);
    sptune_controller_close(h);
    return r;
  }
  // Inputs in the C structs, made before timing.
  const auto& rows = log.rows();
  const sptune_measurement_kind kind = sptune_controller_measurement_kind(h);
  std::vector<sptune_reference> refs(rows.size());
  std::vector<sptune_measurement> meas(rows.size());
  for (std::size_t k = 0; k < rows.size(); ++k) {
    std::memcpy(refs[k].pose, rows[k].ref.pose.data(), sizeof refs[k].pose);
    std::memcpy(refs[k].rate, rows[k].ref.rate.data(), sizeof refs[k].rate);
    std::memcpy(refs[k].acc, rows[k].ref.acc.data(), sizeof refs[k].acc);
    meas[k].kind = kind;
    std::memcpy(meas[k].pose, rows[k].pose.data(), sizeof meas[k].pose);
    std::memcpy(meas[k].rate, rows[k].rate.data(), sizeof meas[k].rate);
    std::memcpy(meas[k].legs, rows[k].legs.data(), sizeof meas[k].legs);
  }
  const double* start = rows.front().pose.data();
  std::vector<double> times(static_cast<std::size_t>(steps));
  sptune_output out;
  auto pass = [&](long n, bool timed) {
    for (long i = 0; i < n; ++i) {
      const std::size_t k = static_cast<std::size_t>(i) % rows.size();
      if (k == 0) sptune_controller_reset(h, start);
      const auto t0 = std::chrono::steady_clock::now();
      const sptune_status s = sptune_controller_step(h, rows[k].t, &refs[k], &meas[k], &out);
      const auto t1 = std::chrono::steady_clock::now();
      if (s != SPTUNE_OK) return false;
      if (timed) times[static_cast<std::size_t>(i)] = std::chrono::duration<double>(t1 - t0).count();
    }
    return true;
  };
  if (!pass(static_cast<long>(rows.size()), false)) {  // warm the caches
    r.error = std::string("step: ") + sptune_controller_last_error(h);
  } else {
    bench::start_counting_allocations();
    const bool ok = pass(steps, true);
    r.allocations = bench::stop_counting_allocations();
    if (!ok) r.error = std::string("step: ") + sptune_controller_last_error(h);
  }
  sptune_controller_close(h);
  if (!r.error.empty()) return r;
  std::sort(times.begin(), times.end());
  r.median = times[times.size() / 2];
  r.p999 = times[std::min(times.size() - 1, static_cast<std::size_t>(0.999 * static_cast<double>(times.size())))];
  r.worst = times.back();
  return r;
}

// The counter must see each kind of allocation, or its zeros mean nothing.
// (Each pointer escapes through `seen`: unused allocations may be elided.)
void* volatile seen = nullptr;
bool allocator_counts_every_kind() {
  bench::start_counting_allocations();
  void* a = std::malloc(16);
  seen = a;
  void* b = std::calloc(4, 4);
  seen = b;
  void* c = std::realloc(nullptr, 16);
  seen = c;
  void* d = nullptr;
  const int e = posix_memalign(&d, 64, 64);
  seen = d;
  void* f = std::aligned_alloc(64, 64);
  seen = f;
  void* g = ::operator new(16);
  seen = g;
  void* h = ::operator new(64, std::align_val_t(64));
  seen = h;
  const std::uint64_t counted = bench::stop_counting_allocations();
  std::free(a);
  std::free(b);
  std::free(c);
  if (e == 0) std::free(d);
  std::free(f);
  ::operator delete(g);
  ::operator delete(h, std::align_val_t(64));
  std::printf("allocator check: %llu of 7 allocations counted\n\n", static_cast<unsigned long long>(counted));
  return counted == 7;
}

}  // namespace
}  // namespace sptune

int main(int argc, char** argv) {
  long steps = 1000000;
  std::string filter;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--steps") && i + 1 < argc) steps = std::atol(argv[++i]);
    else if (!std::strcmp(argv[i], "--filter") && i + 1 < argc) filter = argv[++i];
    else {
      std::fprintf(stderr, "usage: %s [--steps N] [--filter TEXT]\n", argv[0]);
      return 2;
    }
  }
  if (steps < 1) steps = 1;
  if (!sptune::allocator_counts_every_kind()) {
    std::printf("ERROR OCCURRED: the interposed allocator does not count every kind of allocation\n");
    return 1;
  }
  std::printf("| controller | steps | median | p99.9 | worst | allocations in steps | (in open) |\n"
              "|---|---|---|---|---|---|---|\n");
  int status = 0;
  for (const auto& c : sptune::configs()) {
    if (!filter.empty() && c.name.find(filter) == std::string::npos) continue;
    const sptune::Result r = sptune::run(c, steps);
    if (!r.error.empty()) {
      std::printf("| %s | ERROR OCCURRED: %s |\n", c.name.c_str(), r.error.c_str());
      status = 1;
      continue;
    }
    std::printf("| %s | %ld | %.2f us | %.2f us | %.1f us | %llu | %llu |\n", c.name.c_str(), steps, 1e6 * r.median,
                1e6 * r.p999, 1e6 * r.worst, static_cast<unsigned long long>(r.allocations),
                static_cast<unsigned long long>(r.open_allocations));
    std::fflush(stdout);
    if (r.allocations != 0) status = 1;
  }
  return status;
}
