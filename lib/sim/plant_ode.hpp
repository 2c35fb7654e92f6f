#pragma once
// The plant between two control samples: state [X, Xd] (12), leg forces held
// (zero-order hold) and the disturbance of the period held too:
//   M Xdd + Cv + G = J^T (f_applied - f_fric(qdot) - f_dist).
#include "lib/model/actuator_spec.hpp"
#include "lib/model/platform_dynamics.hpp"
#include "lib/sim/plant_integrator.hpp"

namespace sptune {

class PlantOde final : public OdeSystem {
 public:
  PlantOde(const Platform& plant, const FrictionSpec& friction) : plant_(plant), friction_(friction) {}

  void hold(const Vec6& applied_forces, const Vec6& disturbance) {
    applied_ = applied_forces;
    disturbance_ = disturbance;
  }
  int rhs(double t, const double* y, double* ydot) override;
  DynamicsStatus last_status() const { return status_; }

 private:
  const Platform& plant_;
  FrictionSpec friction_;
  Vec6 applied_ = Vec6::Zero(), disturbance_ = Vec6::Zero();
  DynamicsData d_;
  DynamicsStatus status_ = DynamicsStatus::ok;
};

}  // namespace sptune
