#pragma once
// A trained forward-kinematics network (thesis section 3.4): leg lengths ->
// pose [x y z alpha beta gamma], an Mlp 6 -> hidden... -> 6 with the
// normalisation of its training data. Saved as JSON with a schema version,
// the hash of the platform geometry it was trained for, the range of leg
// lengths it saw and a training summary; it refuses to serve another
// platform, and tells when leg lengths are outside its range (a network
// extrapolates silently, so the caller must not trust it there).
#include <filesystem>
#include <nlohmann/json_fwd.hpp>  // declarations only: the loader is in the .cpp
#include <optional>
#include <string>
#include <vector>

#include "lib/config/field_checker.hpp"
#include "lib/config/field_doc.hpp"
#include "lib/config/json_path.hpp"
#include "lib/model/platform.hpp"
#include "lib/model/types.hpp"
#include "lib/nn/mlp.hpp"

namespace sptune {

// What training did, saved with the network (numbers for the reader, not
// inputs: a loaded network is never retrained from them).
struct FkTrainingRecord {
  std::string sampling;          // uniform | latin_hypercube
  int samples = 0;               // training poses
  int test_samples = 0;          // held-out poses, drawn separately inside the workspace
  double widen = 0.0;            // training box = workspace widened by this fraction of its span per side
  int seed = 0;
  std::string trainer = "lbfgs";  // lbfgs | lm (Levenberg-Marquardt)
  int evaluations = 0;           // L-BFGS loss+gradient evaluations, or LM iterations
  double seconds = 0.0;          // wall time of the optimisation
  double train_mse = 0.0;        // normalised outputs
  double test_mse = 0.0;         // normalised outputs
  double test_max_position_error = 0.0;  // m, max over samples and x, y, z
  double test_max_angle_error = 0.0;     // rad, max over samples and the three angles
  std::string stop_reason;

  template <class V>
  void visit_fields(V& v) {
    v.field("sampling", sampling);
    v.field("samples", samples, {.bounds = Bounds::non_negative()});
    v.field("test_samples", test_samples, {.bounds = Bounds::non_negative()});
    v.field("widen", widen, {.unit = "fraction of the span", .bounds = Bounds::non_negative()});
    v.field("seed", seed);
    v.field("trainer", trainer, {.description = "lbfgs | lm (Levenberg-Marquardt)", .required = false});
    v.field("evaluations", evaluations, {.bounds = Bounds::non_negative()});
    v.field("seconds", seconds, {.unit = "s", .bounds = Bounds::non_negative()});
    v.field("train_mse", train_mse, {.bounds = Bounds::non_negative()});
    v.field("test_mse", test_mse, {.bounds = Bounds::non_negative()});
    v.field("test_max_position_error", test_max_position_error, {.unit = "m", .bounds = Bounds::non_negative()});
    v.field("test_max_angle_error", test_max_angle_error, {.unit = "rad", .bounds = Bounds::non_negative()});
    v.field("stop_reason", stop_reason);
  }
};

// The file format (schema_version 1). The pose for legs q:
//   u = (q - input_offset) ./ input_scale
//   pose = output_offset + output_linear u + output_scale .* mlp(u)
struct FkNetworkFile {
  int schema_version = 1;
  std::string kind = "sptune-fk-network";
  std::string platform_hash;
  std::vector<int> layers;  // 6, hidden..., 6
  Vec6 input_offset = Vec6::Zero(), input_scale = Vec6::Ones();
  Vec6 output_offset = Vec6::Zero(), output_scale = Vec6::Ones();
  Mat6 output_linear = Mat6::Zero();  // the linear skip path on the normalised legs
  Vec6 legs_lower = Vec6::Zero(), legs_upper = Vec6::Zero();  // leg lengths seen in training, m
  std::vector<double> parameters;  // per layer: W (column-major), then b
  std::optional<FkTrainingRecord> training;

  template <class V>
  void visit_fields(V& v) {
    v.field("schema_version", schema_version, {.description = "format version (1)", .bounds = Bounds::closed(1, 1)});
    v.field("kind", kind, {.description = "\"sptune-fk-network\""});
    v.field("platform_hash", platform_hash, {.description = "hash of the joint geometry the network was trained for"});
    v.field("layers", layers, {.description = "neurons per layer: 6, hidden..., 6"});
    v.field("input_offset", input_offset, {.unit = "m"});
    v.field("input_scale", input_scale, {.unit = "m", .bounds = Bounds::positive()});
    v.field("output_offset", output_offset, {.unit = "m, rad"});
    v.field("output_scale", output_scale, {.unit = "m, rad", .bounds = Bounds::positive()});
    v.field("output_linear", output_linear,
            {.description = "linear path from the normalised legs to the pose (rows: x..gamma)", .unit = "m, rad"});
    v.field("legs_lower", legs_lower, {.description = "shortest leg lengths in the training data", .unit = "m"});
    v.field("legs_upper", legs_upper, {.description = "longest leg lengths in the training data", .unit = "m"});
    v.field("parameters", parameters, {.description = "weights and biases, layer by layer"});
    v.field("training", training, {.description = "what training did"});
  }
  void check(const FieldChecker& c) const;
};

// Hash of the joint positions b_i, p_i (all forward kinematics depends on):
// "fnv1a64:" and 16 hex digits.
std::string platform_geometry_hash(const Platform& platform);

class FkNetwork {
 public:
  explicit FkNetwork(const FkNetworkFile& file);  // `file` must have passed its checks
  FkNetwork(Mlp mlp, std::string platform_hash, Vec6 legs_lower, Vec6 legs_upper,
            std::optional<FkTrainingRecord> training);

  FkNetworkFile to_file() const;
  const Mlp& mlp() const { return mlp_; }
  const std::string& platform_hash() const { return hash_; }
  const Vec6& legs_lower() const { return legs_lower_; }
  const Vec6& legs_upper() const { return legs_upper_; }
  const std::optional<FkTrainingRecord>& training() const { return training_; }

  // The first leg (0-5) outside the training range, or -1.
  int leg_out_of_range(const Vec6& legs) const;
  // The network's pose for `legs` (no range check; see leg_out_of_range).
  Vec6 estimate(const Vec6& legs, MlpWorkspace& ws) const;

  // Throws InputError naming `where` unless trained for this geometry.
  void check_platform(const Platform& platform, const std::string& where) const;

 private:
  Mlp mlp_;
  std::string hash_;
  Vec6 legs_lower_, legs_upper_;
  std::optional<FkTrainingRecord> training_;
};

FkNetwork load_fk_network(const nlohmann::json& doc, const JsonPath& at);
FkNetwork load_fk_network_file(const std::filesystem::path& path);
// Written whole or not at all.
void save_fk_network_file(const FkNetwork& net, const std::filesystem::path& path);

}  // namespace sptune
