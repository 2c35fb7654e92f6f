#pragma once
// Every control sample's controller input and output, as the simulator
// computed them: the reference, the true pose and rate, the measured leg
// lengths, the controller seed and the leg forces it commanded (before the
// computation delay and the actuator). Replayed through the controller
// runtime, a machine's controller must command the same forces bit for bit
// (docs/deployment.md); written as CSV with round-trip precision.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "lib/control/controller.hpp"

namespace sptune {

class ControlLog {
 public:
  struct Row {
    double t = 0.0;
    Reference ref;
    Vec6 pose = Vec6::Zero(), rate = Vec6::Zero();  // the plant's, true
    Vec6 legs = Vec6::Zero();                       // as measured (noise, quantisation)
    Vec6 forces = Vec6::Zero();                     // commanded at this sample
  };

  void reset(std::uint64_t controller_seed, std::size_t expected_samples);
  void add(const ControllerInput& in, const Vec6& true_pose, const Vec6& true_rate, const Vec6& forces);

  std::uint64_t controller_seed() const { return seed_; }
  const std::vector<Row>& rows() const { return rows_; }

  // `header` lines go first, each as a "# " comment.
  std::string csv(const std::vector<std::string>& header = {}) const;
  void write_csv(const std::filesystem::path& path, const std::vector<std::string>& header = {}) const;

 private:
  std::uint64_t seed_ = 0;
  std::vector<Row> rows_;
};

}  // namespace sptune
