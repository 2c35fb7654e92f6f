#include "optim/studies/study_registry.hpp"

#include "lib/config/input_error.hpp"
#include "lib/config/name_choice.hpp"

namespace sptune {

const std::vector<StudyDefinition>& thesis_studies() {
  static const std::vector<StudyDefinition> studies = {
      ch3_fk_study(), ch4_fuzzy_pid_study(), ch5_step_study(), ch5_controllers_study(), ch5_hybrid_study(), ch5_fsmc_study(),
      ch6_tables_study(),    ch6_siso_study(), ch6_moga_study(),        ch6_joint_vs_task_study(), ch7_nfsmc_study(),
  };
  return studies;
}

const StudyDefinition& find_study(const std::string& name) {
  std::vector<std::string> names;
  for (const auto& s : thesis_studies()) {
    if (s.name == name) return s;
    names.push_back(s.name);
  }
  throw InputError("study", unknown_name_message("study", name, names));
}

}  // namespace sptune
