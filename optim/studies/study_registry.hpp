#pragma once
// The studies of `sptune reproduce`, in report order. Adding a study = one
// new file defining its StudyDefinition plus one line in study_registry.cpp.
#include <string>
#include <vector>

#include "optim/studies/study.hpp"

namespace sptune {

const std::vector<StudyDefinition>& thesis_studies();
// Throws InputError with a suggestion for an unknown name.
const StudyDefinition& find_study(const std::string& name);

// One definition per study file.
StudyDefinition ch3_fk_study();
StudyDefinition ch5_step_study();
StudyDefinition ch5_controllers_study();
StudyDefinition ch5_hybrid_study();
StudyDefinition ch6_tables_study();
StudyDefinition ch6_siso_study();
StudyDefinition ch6_moga_study();
StudyDefinition ch6_joint_vs_task_study();
StudyDefinition ch4_fuzzy_pid_study();
StudyDefinition ch5_fsmc_study();
StudyDefinition ch7_nfsmc_study();

}  // namespace sptune
