#pragma once
// The C++ side of libsptune_control: one controller as a real-time loop runs
// it, built by open() from a gains file and the scenario it was designed on,
// and then stepped sample by sample exactly as the simulator steps it (the
// same joint reference, StateEstimator and Controller). Everything that
// allocates happens in the constructor; step() and reset() do not allocate
// or throw.
#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include "lib/control/controller.hpp"
#include "lib/model/leg_kinematics.hpp"
#include "lib/model/platform.hpp"
#include "lib/sim/state_estimator.hpp"
#include "runtime/include/sptune/control.h"

namespace sptune::runtime {

// An open() that failed: the C status and the message.
class OpenError : public std::runtime_error {
 public:
  OpenError(sptune_status status, const std::string& what) : std::runtime_error(what), status_(status) {}
  sptune_status status() const { return status_; }

 private:
  sptune_status status_;
};

struct OpenRequest {
  std::optional<std::string> gains_json, gains_path, scenario_json, scenario_path, case_name;
  std::uint64_t seed = 0;
  bool allow_other_scenario = false;
};

class ControllerRuntime {
 public:
  explicit ControllerRuntime(const OpenRequest& request);  // throws OpenError
  ~ControllerRuntime();

  sptune_status step(double t, const sptune_reference& reference, const sptune_measurement& measurement,
                     sptune_output& output) noexcept;
  void reset(const double* start_pose) noexcept;

  const char* last_error() const noexcept { return message_.data(); }
  const std::string& type() const { return type_; }
  double sample_period() const { return sample_period_; }
  int computation_delay() const { return computation_delay_; }
  sptune_measurement_kind measurement_kind() const { return kind_; }

 private:
  sptune_status fail(sptune_status status, const char* format, ...) noexcept;

  std::array<char, 1024> message_{};
  std::string type_;
  std::string mode_;  // the measurement mode, for messages
  double sample_period_ = 0.0;
  int computation_delay_ = 0;
  sptune_measurement_kind kind_ = SPTUNE_MEASURE_POSE;
  std::unique_ptr<const Platform> nominal_;  // the law's model and the IK/FK geometry
  std::unique_ptr<Controller> law_;
  std::unique_ptr<StateEstimator> estimator_;
  LegKinematics reference_kinematics_;
  ControllerInput in_;
  ControllerOutput out_;
  bool started_ = false;
  bool needs_reset_ = false;
  std::optional<Vec6> start_pose_;
};

}  // namespace sptune::runtime
