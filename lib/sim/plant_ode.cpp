#include "lib/sim/plant_ode.hpp"

#include "lib/model/friction.hpp"

namespace sptune {

int PlantOde::rhs(double, const double* y, double* ydot) {
  const Eigen::Map<const Vec6> x(y), xd(y + 6);
  status_ = compute_dynamics(plant_, x, xd, d_);
  if (status_ != DynamicsStatus::ok) return -1;
  const Vec6 net = applied_ - friction_forces(friction_, d_.leg_rates) - disturbance_;
  Eigen::Map<Vec6> vel(ydot), acc(ydot + 6);
  vel = xd;
  acc = d_.mass_ldlt.solve(d_.kin.jacobian.transpose() * net - d_.coriolis - d_.gravity);
  if (!acc.allFinite()) {
    status_ = DynamicsStatus::non_finite;
    return -1;
  }
  return 0;
}

}  // namespace sptune
