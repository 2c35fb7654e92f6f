#pragma once
// A certified robust decay rate of the SISO ISMC's ideal sliding motion.
// On s = 0 the equivalent control removes the matched part of the
// uncertainty and projects the rest by Pi = I - B (G B)^-1 G (thesis (6.9)),
// leaving (with u ~ u0 = -K x inside dB, docs/siso-lmi.md)
//   x' = (A - BK) x + Pi D F (E_A - E_B K) x + (bounded, non-vanishing terms),
// F = diag(f), |f_i| <= 1. alpha is certified when some P >= I, diagonal
// Lambda >= 0 satisfy
//   [ Ac'P + P Ac + 2 alpha P + Ec' Lambda Ec   P Pi D  ]
//   [ D' Pi' P                                  -Lambda ]  <= -margin I,
// i.e. V = x'Px decays at least as e^{-2 alpha t} for every admissible F.
// Without a surface (the plain nominal loop) Pi = I. alpha* is the largest
// certified alpha, by bisection.
#include <optional>

#include "lib/siso/choi_plant.hpp"

namespace sptune {

struct DecayCertificate {
  bool certified = false;  // some alpha >= lower end of the search is certified
  double alpha = 0.0;      // largest certified alpha (to `tolerance`)
  double nominal_bound = 0.0;  // -max Re eig(A - BK): no alpha above it can be certified
  int solves = 0;
};

// One feasibility test (one SDP).
bool decay_rate_certified(const siso::Row3& K, const std::optional<siso::Row3>& G, double alpha);

DecayCertificate certified_decay_rate(const siso::Row3& K, const std::optional<siso::Row3>& G,
                                      double lower = -1.0, double tolerance = 1e-4);

}  // namespace sptune
