#include "lib/control/controller_registry.hpp"

#include <functional>

#include "lib/config/name_choice.hpp"
#include "lib/config/input_error.hpp"
#include "lib/config/json_loader.hpp"
#include "lib/config/json_saver.hpp"
#include "lib/config/field_reference.hpp"
#include "lib/config/json_schema.hpp"
#include "lib/control/computed_torque_pd.hpp"
#include "lib/fuzzy/fuzzy_system_spec.hpp"
#include "lib/control/fuzzy_pid.hpp"
#include "lib/control/hybrid_sync_smc.hpp"
#include "lib/control/independent_pid.hpp"
#include "lib/control/joint_ismc.hpp"
#include "lib/control/task_fsmc.hpp"
#include "lib/control/task_fsmc_pi.hpp"
#include "lib/control/task_ismc.hpp"
#include "lib/control/task_nfsmc.hpp"
#include "lib/control/task_smc.hpp"

namespace sptune {
namespace {

// The parameters of controller type C, typed.
template <class C>
class TypedParameters final : public ControllerParameters {
 public:
  using P = typename C::Params;
  explicit TypedParameters(P p) : p_(std::move(p)) {}
  std::string_view type() const override { return C::kType; }
  std::unique_ptr<ControllerParameters> clone() const override { return std::make_unique<TypedParameters>(p_); }
  std::unique_ptr<Controller> make_controller(const Platform& nominal) const override {
    return std::make_unique<C>(p_, nominal);
  }
  void set_numbers(std::string_view key, std::span<const double> values, const JsonPath& at) override {
    const std::string error = set_number_field(p_, key, values);
    if (!error.empty()) throw InputError(at.where(), error);
  }
  std::optional<std::vector<double>> numbers(std::string_view key) const override {
    // visit_fields is one non-const list for all visitors; number_field only reads.
    return number_field(const_cast<P&>(p_), key);
  }
  FuzzySystemSpec* fuzzy_system(std::string_view key) override { return find_field<FuzzySystemSpec>(p_, key); }

 private:
  P p_;
};

struct Entry {
  std::string type;
  std::function<std::unique_ptr<ControllerParameters>(const nlohmann::json&, const JsonPath&)> load;
  std::function<nlohmann::json(const nlohmann::json&, const JsonPath&)> normalize;
  std::function<nlohmann::json()> schema;
};

template <class C>
Entry entry() {
  using P = typename C::Params;
  return {std::string(C::kType),
          [](const nlohmann::json& j, const JsonPath& at) -> std::unique_ptr<ControllerParameters> {
            return std::make_unique<TypedParameters<C>>(load_from_json<P>(j, at));
          },
          [](const nlohmann::json& j, const JsonPath& at) { return save_value(load_from_json<P>(j, at)); },
          [] { return schema_of<P>(FieldDoc{}); }};
}

// The registry: one line per controller.
const std::vector<Entry>& registry() {
  static const std::vector<Entry> entries = {
      entry<IndependentPid>(), entry<TaskSmc>(), entry<TaskIsmc>(), entry<JointIsmc>(), entry<ComputedTorquePd>(),
      entry<HybridSyncSmc>(), entry<FuzzyPid>(), entry<TaskFsmc>(), entry<TaskFsmcPi>(), entry<TaskNfsmc>(),
  };
  return entries;
}

const Entry& find(const std::string& type, const JsonPath& at) {
  for (const Entry& e : registry())
    if (e.type == type) return e;
  throw InputError(at.key("type").where(), unknown_name_message("controller type", type, controller_types()));
}

}  // namespace

void ControllerSpec::resolve(const FieldChecker& c) { inline_fuzzy_files(params, c.path().key("params")); }

std::vector<std::string> controller_types() {
  std::vector<std::string> out;
  for (const Entry& e : registry()) out.push_back(e.type);
  return out;
}

std::unique_ptr<ControllerParameters> load_controller_parameters(const ControllerSpec& spec, const JsonPath& at) {
  return find(spec.type, at).load(spec.params, at.key("params"));
}

std::unique_ptr<Controller> make_controller(const ControllerSpec& spec, const Platform& nominal, const JsonPath& at) {
  return load_controller_parameters(spec, at)->make_controller(nominal);
}

nlohmann::json normalized_parameters(const ControllerSpec& spec, const JsonPath& at) {
  return find(spec.type, at).normalize(spec.params, at.key("params"));
}

nlohmann::json controller_parameter_schema(const std::string& type) { return find(type, JsonPath{}).schema(); }

}  // namespace sptune
