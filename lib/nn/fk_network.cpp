#include "lib/nn/fk_network.hpp"

#include <cmath>
#include <cstdint>
#include <cstdio>

#include "lib/config/atomic_file.hpp"
#include "lib/config/json_file.hpp"
#include "lib/config/json_saver.hpp"

namespace sptune {

void FkNetworkFile::check(const FieldChecker& c) const {
  if (kind != "sptune-fk-network") c.fail("kind", "expected \"sptune-fk-network\", got \"" + kind + "\"");
  if (layers.size() < 2 || layers.front() != 6 || layers.back() != 6)
    c.fail("layers", "a forward-kinematics network has 6 inputs and 6 outputs: [6, hidden..., 6]");
  for (int n : layers)
    if (n < 1 || n > 4096) c.fail("layers", "every layer needs 1 to 4096 neurons");
  std::size_t count = 0;
  for (std::size_t l = 0; l + 1 < layers.size(); ++l) count += std::size_t(layers[l + 1]) * (layers[l] + 1);
  if (parameters.size() != count)
    c.fail("parameters", "layers " + std::to_string(layers.size()) + " need " + std::to_string(count) +
                             " parameters, the file has " + std::to_string(parameters.size()));
  for (std::size_t i = 0; i < parameters.size(); ++i)
    if (!std::isfinite(parameters[i])) c.fail("parameters", "entry " + std::to_string(i) + " is not finite");
  for (int i = 0; i < 6; ++i)
    if (!(legs_lower(i) > 0.0 && legs_lower(i) <= legs_upper(i)))
      c.fail("legs_lower", "the leg range must be positive with legs_lower <= legs_upper (leg " +
                               std::to_string(i + 1) + ")");
}

std::string platform_geometry_hash(const Platform& platform) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  auto add = [&](double x) {
    char text[32];
    const int n = std::snprintf(text, sizeof text, "%.17g;", x);
    for (int i = 0; i < n; ++i) {
      h ^= static_cast<unsigned char>(text[i]);
      h *= 0x100000001b3ULL;
    }
  };
  for (int j = 0; j < 6; ++j)
    for (int r = 0; r < 3; ++r) add(platform.base_joints()(r, j));
  for (int j = 0; j < 6; ++j)
    for (int r = 0; r < 3; ++r) add(platform.platform_joints()(r, j));
  char out[32];
  std::snprintf(out, sizeof out, "fnv1a64:%016llx", static_cast<unsigned long long>(h));
  return out;
}

namespace {
Mlp mlp_of(const FkNetworkFile& f) {
  Mlp m(f.layers);
  m.set_parameters(Eigen::Map<const Eigen::VectorXd>(f.parameters.data(), Eigen::Index(f.parameters.size())));
  m.set_normalisation(f.input_offset, f.input_scale, f.output_offset, f.output_scale);
  m.set_output_linear(f.output_linear);
  return m;
}
}  // namespace

FkNetwork::FkNetwork(const FkNetworkFile& file)
    : FkNetwork(mlp_of(file), file.platform_hash, file.legs_lower, file.legs_upper, file.training) {}

FkNetwork::FkNetwork(Mlp mlp, std::string platform_hash, Vec6 legs_lower, Vec6 legs_upper,
                     std::optional<FkTrainingRecord> training)
    : mlp_(std::move(mlp)),
      hash_(std::move(platform_hash)),
      legs_lower_(legs_lower),
      legs_upper_(legs_upper),
      training_(std::move(training)) {}

FkNetworkFile FkNetwork::to_file() const {
  FkNetworkFile f;
  f.platform_hash = hash_;
  f.layers = mlp_.layer_sizes();
  f.input_offset = mlp_.input_offset();
  f.input_scale = mlp_.input_scale();
  f.output_offset = mlp_.output_offset();
  f.output_scale = mlp_.output_scale();
  f.output_linear = mlp_.output_linear();
  f.legs_lower = legs_lower_;
  f.legs_upper = legs_upper_;
  f.parameters.assign(mlp_.parameters().data(), mlp_.parameters().data() + mlp_.parameter_count());
  f.training = training_;
  return f;
}

int FkNetwork::leg_out_of_range(const Vec6& legs) const {
  for (int i = 0; i < 6; ++i)
    if (!(legs(i) >= legs_lower_(i) && legs(i) <= legs_upper_(i))) return i;  // NaN is out of range too
  return -1;
}

Vec6 FkNetwork::estimate(const Vec6& legs, MlpWorkspace& ws) const {
  Vec6 pose;
  mlp_.evaluate(legs.data(), pose.data(), ws);
  return pose;
}

void FkNetwork::check_platform(const Platform& platform, const std::string& where) const {
  const std::string mine = platform_geometry_hash(platform);
  if (mine != hash_)
    throw InputError(where, "the network was trained for another platform (geometry " + hash_ +
                                ", this platform's is " + mine + "): train one for it with `sptune fk-train`");
}

FkNetwork load_fk_network(const nlohmann::json& doc, const JsonPath& at) {
  return FkNetwork(load_from_json<FkNetworkFile>(doc, at));
}

FkNetwork load_fk_network_file(const std::filesystem::path& path) {
  return load_fk_network(read_json_file(path), JsonPath{path.string(), ""});
}

void save_fk_network_file(const FkNetwork& net, const std::filesystem::path& path) {
  write_file_atomically(path, save_value(net.to_file()).dump(1) + "\n");
}

}  // namespace sptune
