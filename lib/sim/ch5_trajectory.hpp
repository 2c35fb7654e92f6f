#pragma once
// The fast tracking trajectories of thesis (5.16). The thesis prints two
// versions: section 5.1.4 (`ch5_circle`: 0.15 m circle, small heave, pitch and
// yaw) and section 5.3.3 (`ch5_fast`: 0.10 m circle, large heave, roll and
// yaw). Both are one family: an x–y circle and angles whose amplitude grows as
// A(1 − e^{−kt}), and a decaying chirp in z. Offsets are added to the home pose.
#include <array>
#include <numbers>

#include "lib/sim/trajectory.hpp"

namespace sptune {

class FieldChecker;

// Coefficients of the family; the two named versions are below.
//   x = A(1 − e^{−kt}) cos ωt,  y = A(1 − e^{−kt}) sin ωt
//   z = a/(1 + 0.9t) · sin(0.2πt(0.1 + 5.9t)/10.5 + π/24)
//   angle_i = A_i(1 − e^{−k_i t}) sin ω_i t
struct Ch5Shape {
  double xy_amplitude = 0.0;  // A, m
  double xy_decay = 0.0;      // k, 1/s
  double xy_frequency = 1.88 * std::numbers::pi;  // ω, rad/s
  double z_amplitude = 0.0;                       // a, m
  std::array<double, 3> angle_amplitude{};        // A_i for alpha, beta, gamma, rad
  std::array<double, 3> angle_decay{};            // k_i, 1/s
  std::array<double, 3> angle_frequency{};        // ω_i, rad/s
};

// Section 5.3.3 (the thesis' "fast trajectory").
Ch5Shape ch5_fast_shape();

// Section 5.1.4. β0 and γ0 are not given by the thesis: 10° (a project decision).
struct Ch5CircleParams {
  double beta0 = std::numbers::pi / 18.0;   // rad
  double gamma0 = std::numbers::pi / 18.0;  // rad
  // Beyond π/4 the ZYX angles come close to the β = ±π/2 singularity.
  static constexpr double kMaxAmplitude = std::numbers::pi / 4.0;

  void check(const FieldChecker& c) const;  // names keys as the trajectory JSON does
  void validate() const;                    // check() with no file, for code-built params
};
Ch5Shape ch5_circle_shape(const Ch5CircleParams& p);

// Defined for t >= 0; before 0 it holds the t = 0 pose at rest.
class Ch5Trajectory final : public Trajectory {
 public:
  Ch5Trajectory(const Ch5Shape& shape, const Vec6& home_pose);
  Reference at(double t) const override;

 private:
  Ch5Shape shape_;
  Vec6 home_;
};

}  // namespace sptune
