#pragma once
// Choi-type LMI design of the SISO ISMC benchmark (IEEE TAC 2007, the
// thesis' ref. [55]): a robust guaranteed-cost nominal gain and the surface
// S = B' X^-1. With the uncertainty in norm-bounded form
// [dA dB] = D F [E_A E_B], F = diag(f) with |f_i| <= 1, and X = P^-1, L = K X,
// the robust guaranteed-cost condition
//   (A + BK + D F E_K)' P + P (A + BK + D F E_K) + Q + K'RK < 0,  E_K = E_A + E_B K,
// holds for all admissible F if (S-procedure with a diagonal multiplier
// Lambda, which commutes with the diagonal F) the LMI
//   [ AX + XA' + BL + L'B' + D Lambda D'   (E_A X + E_B L)'   X        L'     ]
//   [ E_A X + E_B L                        -Lambda            0        0      ]
//   [ X                                    0                  -Q^-1    0      ]  < 0
//   [ L                                    0                  0        -R^-1  ]
// is feasible; trace(W) with [W I; I X] >= 0 (so W >= P) is minimised. The
// derivation is in docs/siso-lmi.md.
#include <string>
#include <vector>

#include "lib/siso/choi_plant.hpp"
#include "optim/lmi/sdp_solver.hpp"

namespace sptune {

struct ChoiLmiOptions {
  siso::Mat3 Q = siso::Mat3::Identity();
  double R = 1.0;
  double margin = 1e-6;  // strictness: every "< 0" is "<= -margin I", X, Lambda >= margin I
};

struct ChoiLmiDesign {
  lmi::SdpResult sdp;                    // solver status, phase, min eigenvalue of each block
  std::vector<std::string> block_names;  // same order as sdp.min_eigenvalues
  bool feasible = false;                 // solver success and every block verified
  siso::Row3 K = siso::Row3::Zero();     // thesis convention u0 = -K x (K = -L X^-1)
  siso::Row3 G = siso::Row3::Zero();     // S = B' X^-1 scaled so that G B = 1
  siso::Mat3 X = siso::Mat3::Zero();
  siso::Vec3 lambda = siso::Vec3::Zero();
  double cost_bound = 0.0;               // trace(W) >= trace(P)
};

ChoiLmiDesign design_choi_lmi(const ChoiLmiOptions& options = {});

}  // namespace sptune
