#pragma once
// A damped oscillator driven by a zero-order-held input, with its exact
// solution: the known answer the plant integrators' restart and continue
// paths are tested against. 200 samples of 1 ms; the input changes every
// sample when `jumps`, else it is held (the loop then continues instead of
// restarting, unless `restart_always`).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "lib/sim/plant_integrator.hpp"

namespace sptune::test {

inline constexpr double kOscillatorW = 40.0, kOscillatorZeta = 0.1;

struct HeldOscillator final : OdeSystem {
  double u = 0.0;
  int rhs(double, const double* y, double* dy) override {
    dy[0] = y[1];
    dy[1] = u - 2 * kOscillatorZeta * kOscillatorW * y[1] - kOscillatorW * kOscillatorW * y[0];
    return 0;
  }
};

inline double held_input(bool jumps, int k) { return jumps ? 50.0 * std::sin(0.37 * k) : 30.0; }

// Exact step of the linear system over dt with u held: x relative to the
// static deflection u/w^2 oscillates freely.
inline void exact_step(double u, double dt, double& x, double& v) {
  const double w = kOscillatorW, z = kOscillatorZeta;
  const double xs = u / (w * w), wd = w * std::sqrt(1 - z * z), a = z * w;
  const double x0 = x - xs, v0 = v;
  const double e = std::exp(-a * dt), c = std::cos(wd * dt), s = std::sin(wd * dt);
  x = xs + e * (x0 * c + (v0 + a * x0) / wd * s);
  v = e * (v0 * c - (a * v0 + w * w * x0) / wd * s);
}

struct HeldRun {
  std::vector<double> x;
  IntegratorStats stats;
};

// The integrated run; `mid` (if given) receives x at each sample's middle
// too (the dense output).
inline HeldRun run_held(PlantIntegrator& integrator, bool jumps, bool restart_always, std::vector<double>* mid = nullptr) {
  HeldOscillator plant;
  double y[2] = {0.01, 0.0};
  HeldRun out;
  integrator.begin_run();
  const IntegratorStats before = integrator.stats();
  for (int k = 0; k < 200; ++k) {
    const double t = 1e-3 * k;
    if (k > 0 && !jumps && !restart_always) {
      integrator.extend(t + 1e-3);
    } else {
      plant.u = held_input(jumps, k);
      integrator.reset(plant, t, y, t + 1e-3);
    }
    if (mid) {
      double ym[2];
      EXPECT_TRUE(integrator.advance(t + 5e-4, ym)) << integrator.last_error();
      mid->push_back(ym[0]);
    }
    EXPECT_TRUE(integrator.advance(t + 1e-3, y)) << integrator.last_error();
    out.x.push_back(y[0]);
  }
  out.stats = integrator.stats() - before;
  return out;
}

// The exact x at each sample's end (and middle, into `mid`).
inline std::vector<double> exact_held(bool jumps, std::vector<double>* mid = nullptr) {
  double x = 0.01, v = 0.0;
  std::vector<double> out;
  for (int k = 0; k < 200; ++k) {
    const double u = held_input(jumps, k);
    if (mid) {
      double xm = x, vm = v;
      exact_step(u, 5e-4, xm, vm);
      mid->push_back(xm);
    }
    exact_step(u, 1e-3, x, v);
    out.push_back(x);
  }
  return out;
}

}  // namespace sptune::test
