// The sample loop, and the per-sample calls of the metrics, the trace recorder,
// the leg sensor and the controllers, must not touch the heap: this binary
// counts every operator new (plain, array, aligned, nothrow) and, outside
// sanitizer builds, whose runtime owns malloc, every malloc, calloc, realloc,
// posix_memalign, aligned_alloc and memalign (Eigen's dynamic-size storage
// comes through malloc).
#include <gtest/gtest.h>

#include <atomic>
#include <cerrno>
#include <cstdlib>
#include <memory>
#include <new>

#include <Eigen/Core>

#include "lib/control/controller_registry.hpp"
#include "lib/scenario/prepared_scenario.hpp"
#include "lib/sim/closed_loop.hpp"
#include "lib/model/leg_kinematics.hpp"
#include "lib/model/platform.hpp"
#include "lib/scenario/scenario_file.hpp"
#include "lib/nn/fk_training.hpp"
#include "lib/sim/leg_sensor.hpp"
#include "lib/sim/metrics_accumulator.hpp"
#include "lib/sim/trace_recorder.hpp"

// GCC cannot see that these replacements pair malloc with free.
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"

namespace {
std::atomic<long> g_allocations{0};
}  // namespace

// GCC says so with a macro, clang with a feature test.
#if defined(__SANITIZE_ADDRESS__)
#define SPTUNE_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define SPTUNE_ASAN 1
#endif
#endif

// Every way to the heap is counted: the malloc family (outside sanitizer
// builds) and every replaceable operator new, plain, array, aligned and
// nothrow (the array and nothrow forms call the plain ones by default, the
// aligned ones aligned_alloc, which ASan owns: so they are replaced too).
void* counted_aligned(std::size_t n, std::size_t align);
#if defined(SPTUNE_ASAN)
void* operator new(std::size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
void* counted_aligned(std::size_t n, std::size_t align) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return std::aligned_alloc(align, (n + align - 1) / align * align);
}
#else
extern "C" void* __libc_malloc(std::size_t n);
extern "C" void* __libc_calloc(std::size_t n, std::size_t size);
extern "C" void* __libc_realloc(void* p, std::size_t n);
extern "C" void* __libc_memalign(std::size_t align, std::size_t n);
// Interpose glibc's allocation functions for the whole process; operator new below goes through them.
extern "C" void* malloc(std::size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_malloc(n);
}
extern "C" void* calloc(std::size_t n, std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_calloc(n, size);
}
extern "C" void* realloc(void* p, std::size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_realloc(p, n);
}
extern "C" int posix_memalign(void** out, std::size_t align, std::size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  *out = __libc_memalign(align, n);
  return *out ? 0 : ENOMEM;
}
extern "C" void* aligned_alloc(std::size_t align, std::size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_memalign(align, n);
}
extern "C" void* memalign(std::size_t align, std::size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_memalign(align, n);
}
void* operator new(std::size_t n) {
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
void* counted_aligned(std::size_t n, std::size_t align) { return aligned_alloc(align, n == 0 ? align : n); }
#endif
// Every other form explicitly: ASan replaces them all itself, so a form left
// to the default would bypass the count there and pair its new with our free.
void* operator new[](std::size_t n) { return operator new(n); }
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  try {
    return operator new(n);
  } catch (...) {
    return nullptr;
  }
}
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept { return operator new(n, std::nothrow); }
void* operator new(std::size_t n, std::align_val_t a) {
  if (void* p = counted_aligned(n, static_cast<std::size_t>(a))) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n, std::align_val_t a) { return operator new(n, a); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }

namespace sptune {
namespace {

// Keeps the compiler from dropping an allocation whose result is unused.
void keep_alive(const void* p) { asm volatile("" : : "g"(p) : "memory"); }

TEST(NoAllocation, TheCounterSeesEveryEntryPoint) {
  const auto counts = [](auto&& allocate) {
    const long before = g_allocations.load();
    allocate();
    return g_allocations.load() - before;
  };
  struct alignas(64) Wide {
    double v[8];
  };
  // keep_alive: new and delete of an unused pointer may be elided.
  EXPECT_GE(counts([] {
              int* p = new int[7];
              keep_alive(p);
              delete[] p;
            }),
            1)
      << "new[]";
  EXPECT_GE(counts([] {
              int* p = new (std::nothrow) int(1);
              keep_alive(p);
              delete p;
            }),
            1)
      << "nothrow new";
  EXPECT_GE(counts([] {
              Wide* p = new Wide{};
              keep_alive(p);
              delete p;
            }),
            1)
      << "aligned new";
  EXPECT_GE(counts([] {
              Wide* p = new Wide[3];
              keep_alive(p);
              delete[] p;
            }),
            1)
      << "aligned new[]";
#if !defined(SPTUNE_ASAN)
  EXPECT_GE(counts([] {
              void* p = std::calloc(4, 8);
              keep_alive(p);
              std::free(p);
            }),
            1)
      << "calloc";
  EXPECT_GE(counts([] {
              void* p = std::malloc(8);
              void* q = std::realloc(p, 4096);
              keep_alive(q);
              std::free(q);
            }),
            2)
      << "realloc";
  EXPECT_GE(counts([] {
              void* p = nullptr;
              ASSERT_EQ(posix_memalign(&p, 64, 256), 0);
              keep_alive(p);
              std::free(p);
            }),
            1)
      << "posix_memalign";
  EXPECT_GE(counts([] {
              void* p = std::aligned_alloc(64, 256);
              keep_alive(p);
              std::free(p);
            }),
            1)
      << "aligned_alloc";
#endif
}

TEST(NoAllocation, TheCounterSeesEigenAndNew) {
  // What the other tests rely on: both ways to the heap are counted.
  const long before = g_allocations.load();
  Eigen::VectorXd v = Eigen::VectorXd::Zero(8);
  keep_alive(v.data());
#if !defined(SPTUNE_ASAN)
  EXPECT_EQ(g_allocations.load() - before, 1);
#endif
  auto p = std::make_unique<int>(3);
  keep_alive(p.get());
  EXPECT_GT(g_allocations.load() - before, 0);
}

TEST(NoAllocation, MetricsAndTracePerSample) {
  MetricsOptions o;
  o.step = StepAnalysisOptions{.dof = "z", .size = 0.01};
  MetricsAccumulator acc(o);
  TraceRecorder trace({.decimation = 10});
  const Vec6 home = (Vec6() << 0, 0, 1.563, 0, 0, 0).finished();
  const int n = 5000;
  acc.reset(home, 1e-3);
  trace.reset(n);
  const std::size_t capacity = trace.capacity();
  Reference ref;
  ref.pose = home;
  Vec6 pose = home, f = Vec6::Constant(100.0), s = Vec6::Zero();

  const long before = g_allocations.load();
  for (int k = 0; k < n; ++k) {
    const double t = 1e-3 * k;
    ref.pose(kZ) = home(kZ) + 0.01;
    pose(kZ) = home(kZ) + 0.01 * (1 - std::exp(-t / 0.05));
    f(0) = 100.0 * std::sin(t);
    s(2) = ref.pose(kZ) - pose(kZ);
    acc.add_sample(t, ref, pose, f, &s);
    acc.add_intersample(t + 5e-4, ref.pose, pose);
    trace.add_sample(t, ref, pose, f, &s);
  }
  EXPECT_EQ(g_allocations.load() - before, 0);
  EXPECT_EQ(trace.capacity(), capacity);  // the reserve was enough
  EXPECT_EQ(trace.size(), 500u);
  const SimMetrics m = acc.result();
  EXPECT_EQ(m.samples, n);
  ASSERT_TRUE(m.sliding.has_value());
  EXPECT_TRUE(m.step->rise_time.has_value());  // the step path ran too

  // Reusing the accumulator for the next simulation keeps its buffer too.
  const long before_reset = g_allocations.load();
  acc.reset(home, 1e-3);
  EXPECT_EQ(g_allocations.load() - before_reset, 0);
}

TEST(NoAllocation, HybridSyncSmcCompute) {
  // The joint-space law with model feed-forward and the synchronisation integral.
  const Platform nominal = Platform::from_spec(default_scenario().platform);
  auto c = make_controller({"hybrid_sync_smc", {{"lambda1", 1000}, {"lambda3", 500}, {"k", 1000}, {"mu", 2}}},
                           nominal, {});
  ControllerInput in;
  in.ts = 1e-4;
  in.ref.pose = nominal.home_pose();
  in.legs_ref = leg_lengths(nominal, in.ref.pose);
  ControllerOutput out;

  const long before = g_allocations.load();
  ASSERT_EQ(c->reset(in), ControlStatus::ok);
  for (int k = 0; k < 100; ++k) {
    in.t = k * in.ts;
    in.ref.pose(kX) = 0.01 * std::sin(in.t);
    in.legs = in.legs_ref - 1e-4 * Vec6::LinSpaced(-1, 1);
    ASSERT_EQ(c->compute(in, out), ControlStatus::ok);
  }
  EXPECT_EQ(g_allocations.load() - before, 0);
}

TEST(NoAllocation, TaskNfsmcResetAndCompute) {
  // Six networks trained every sample, the fuzzy switching and the nominal
  // dynamics: all storage is made when the controller is built.
  const Platform nominal = Platform::from_spec(default_scenario().platform);
  const std::string fis = std::string(SPTUNE_SCENARIO_DIR) + "/thesis/controllers/task_fsmc_switching.fis";
  auto c = make_controller({"task_nfsmc",
                            {{"lambda", 200}, {"k", 3e4}, {"s_scale", 0.01}, {"network_scale", 3000},
                             {"network", {{"hidden", 8}, {"learning_rate", 1.0}}},
                             {"switching", {{"file", fis}}}}},
                           nominal, {});
  ControllerInput in;
  in.ts = 1e-3;
  in.seed = 5;
  ControllerOutput out;
  const long before = g_allocations.load();
  for (int k = 0; k < 200; ++k) {
    in.t = k * in.ts;
    in.ref.pose = nominal.home_pose();
    in.ref.pose(kX) = 0.01 * std::sin(in.t);
    in.ref.rate(kX) = 0.01 * std::cos(in.t);
    in.pose = nominal.home_pose();
    in.pose(kX) = 0.009 * std::sin(in.t);
    in.rate = Vec6::Zero();
    if (k == 0) {
      ASSERT_EQ(c->reset(in), ControlStatus::ok);
    }
    ASSERT_EQ(c->compute(in, out), ControlStatus::ok);
  }
  EXPECT_EQ(g_allocations.load() - before, 0);
}

TEST(NoAllocation, LegSensorsWithAndWithoutPoseEstimate) {
  // `legs` mode with noise, quantisation and filtered rates: the FK estimate
  // for a task-space law, leg lengths alone for the hybrid SMC (no FK).
  const Platform nominal = Platform::from_spec(default_scenario().platform);
  const MeasurementSpec spec{.mode = MeasurementMode::legs, .noise_std = 2e-6, .quantum = 1e-6, .derivative_filter = 2e-3};
  const ControllerSpec specs[] = {
      {"hybrid_sync_smc", {{"lambda1", 1000}, {"lambda3", 500}, {"k", 1000}, {"mu", 2}}},
      {"task_ismc", {{"g1", 100}, {"k", 1000}, {"kp", 4e4}, {"kd", 200}}}};
  for (const ControllerSpec& cs : specs) {
    auto c = make_controller(cs, nominal, {});
    LegSensor sensor(spec, nominal, 1e-3, 3, c->uses_measured_pose());
    ControllerInput in;
    in.ts = 1e-3;
    ControllerOutput out;
    Vec6 pose = nominal.home_pose(), rate = Vec6::Zero();

    const long before = g_allocations.load();
    for (int k = 0; k < 100; ++k) {
      in.t = k * in.ts;
      rate(kX) = 0.01 * std::cos(in.t);
      pose(kX) = 0.01 * std::sin(in.t);
      in.ref.pose = pose;
      in.ref.rate = rate;
      in.legs_ref = leg_lengths(nominal, in.ref.pose);
      ASSERT_TRUE(sensor.measure(pose, rate, k == 0, in)) << sensor.error();
      if (k == 0) {
      ASSERT_EQ(c->reset(in), ControlStatus::ok);
    }
      ASSERT_EQ(c->compute(in, out), ControlStatus::ok) << cs.type;
    }
    EXPECT_EQ(g_allocations.load() - before, 0) << cs.type;
    EXPECT_EQ(sensor.fk_iterations() > 0, c->uses_measured_pose()) << cs.type;
  }
}

TEST(NoAllocation, NetworkEstimatesInTheSampleLoop) {
  // legs_nn and legs_hybrid: the network's forward pass and Newton-Raphson
  // from it, per sample, with no allocation.
  const Platform nominal = Platform::from_spec(default_scenario().platform);
  FkTrainingOptions o;
  o.hidden = {9, 7};
  o.samples = 300;
  o.test_samples = 50;
  o.max_evaluations = 200;
  const auto net = std::make_shared<const FkNetwork>(train_fk_network(nominal, o));
  for (const MeasurementMode mode : {MeasurementMode::legs_nn, MeasurementMode::legs_hybrid}) {
    MeasurementSpec spec;
    spec.mode = mode;
    spec.network = "net.json";
    spec.fk_network = net;
    spec.noise_std = 1e-6;
    LegSensor sensor(spec, nominal, 1e-3, 3);
    ControllerInput in;
    Vec6 pose = nominal.home_pose(), rate = Vec6::Zero();
    ASSERT_TRUE(sensor.measure(pose, rate, true, in)) << sensor.error();
    const long before = g_allocations.load();
    for (int k = 1; k < 100; ++k) {
      pose(kX) = 0.01 * std::sin(k * 1e-2);
      ASSERT_TRUE(sensor.measure(pose, rate, false, in)) << sensor.error();
    }
    EXPECT_EQ(g_allocations.load() - before, 0) << enum_name(mode);
  }
}

TEST(NoAllocation, TheSampleLoopAllocatesNothingPerSample) {
  // A whole closed-loop run allocates only in its setup (the controller's
  // reset, the metrics' buffers, the trace's reserve): a run ten times longer
  // makes exactly as many allocations, for each integrator, with a trace and
  // without, with a one-sample computation delay and without.
  const ScenarioSpec spec = embedded_scenario("simulate");  // thesis/ch5_fast_loaded: ISMC, 200 kg, disturbance
  const PreparedScenario prepared = prepare_scenario(spec, "simulate");
  ASSERT_FALSE(prepared.cases.empty());
  ASSERT_TRUE(spec.controller.has_value());
  ClosedLoopSimulator sim;
  for (const IntegratorMethod method :
       {IntegratorMethod::rk4, IntegratorMethod::cvode_adams, IntegratorMethod::cvode_bdf, IntegratorMethod::arkode_erk})
    for (const int delay : {0, 1})
      for (const bool traced : {false, true}) {
        auto allocations_of_run = [&](double horizon) {
          SimulationSetup setup = prepared.cases.front().setup(prepared.nominal);
          setup.options.integrator.method = method;
          setup.options.computation_delay = delay;
          setup.options.sample_period = 1e-3;
          setup.options.horizon = horizon;
          auto controller = make_controller(*spec.controller, prepared.nominal, JsonPath{"simulate", "/controller"});
          TraceRecorder trace({.decimation = 10});
          const long before = g_allocations.load();
          const SimSummary r = sim.run(setup, *controller, 7, traced ? &trace : nullptr);
          const long count = g_allocations.load() - before;
          EXPECT_TRUE(r.ok()) << enum_name(method) << ": " << r.reason;
          EXPECT_EQ(r.samples, std::lround(horizon / setup.options.sample_period)) << enum_name(method);
          return count;
        };
        (void)allocations_of_run(0.05);  // the simulator makes its integrator once per method
        const long short_run = allocations_of_run(0.1), long_run = allocations_of_run(1.0);
        const std::string what = std::string(enum_name(method)) + ", delay " + std::to_string(delay) + (traced ? ", traced" : "") +
                                 ": 900 more samples made " + std::to_string(long_run - short_run) + " more allocations";
        if (method == IntegratorMethod::cvode_bdf) {
          // SUNDIALS 6 clones BDF's saved Jacobian (a dense SUNMatrix: 4 mallocs) in
          // cvLsInitialize, which the first CVode call after each CVodeReInit runs;
          // sptune restarts CVODE every sample, where the held force jumps. Bounded
          // here so nothing else joins it (docs/reliability.md).
          EXPECT_LE(long_run - short_run, 4 * 900) << what;
        } else {
          EXPECT_EQ(long_run, short_run) << what;
        }
      }
}

}  // namespace
}  // namespace sptune
