# sptune_optim: design problems (search spaces, objectives, constraints) on top
# of the simulation core and the GA engine, NLopt refinement.
add_library(sptune_optim
  design_spec.cpp
  objective_catalogue.cpp
  objective_aggregate.cpp
  gain_layout.cpp
  design_samples.cpp
  design_problem.cpp
  scenario_check.cpp
  bound_contact.cpp
  chattering_check.cpp
  design_proof.cpp
  front_choice.cpp
  local_search.cpp
  refinement.cpp
  design_run.cpp
  design_report.cpp
  fixed_step_certificate.cpp
  integrator_choice.cpp
  design_certificate.cpp
  simulation_batch.cpp
  lqr.cpp
  lmi/affine_matrix.cpp
  lmi/lmi_problem.cpp
  lmi/sdp_solver.cpp
  siso/choi_lmi_design.cpp
  siso/sliding_decay_rate.cpp
  siso/siso_design_problems.cpp
  siso/lmi_comparison.cpp
  siso/lmi_comparison_files.cpp
  verify/distribution.cpp
  verify/uncertain_parameter.cpp
  verify/uncertainty_spec.cpp
  verify/clopper_pearson.cpp
  verify/sample_statistics.cpp
  verify/verification_problem.cpp
  verify/verification_run.cpp
  verify/verification_settings.cpp
  verify/verification_report.cpp
)
add_library(sptune::optim ALIAS sptune_optim)
find_package(Boost 1.74 REQUIRED)  # header-only Boost.Math: beta and normal quantiles
set_target_properties(sptune_optim PROPERTIES EXPORT_NAME optim)
target_link_libraries(sptune_optim PUBLIC sptune_core sptune_ga sptune_ga_openmp PRIVATE Boost::headers NLopt::nlopt SLICOT::slicot SDPA::sdpa OpenMP::OpenMP_CXX)
sptune_warnings(sptune_optim)
# The headers every design source includes (cmake/PrecompiledHeaders.cmake).
set(SPTUNE_OPTIM_PCH_HEADERS <nlohmann/json.hpp> <Eigen/Dense> <string> <vector>)
if(SPTUNE_PCH)
  sptune_precompile(sptune_optim ${SPTUNE_OPTIM_PCH_HEADERS})
endif()
install(TARGETS sptune_optim EXPORT sptuneTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})

# sptune_studies: the thesis studies of `sptune reproduce` (optim/studies/),
# apart so that what needs only the design and verification problems (the
# fuzz harnesses) does not build them.
add_library(sptune_studies
  studies/study_context.cpp
  studies/study_record.cpp
  studies/claim_rule.cpp
  studies/study_plot.cpp
  studies/thesis_presets.cpp
  studies/controller_comparison.cpp
  studies/percent_error_table.cpp
  studies/reproduction_report.cpp
  studies/thesis_conclusions.cpp
  studies/study_registry.cpp
  studies/ch5_step_study.cpp
  studies/ch5_controllers_study.cpp
  studies/ch5_hybrid_study.cpp
  studies/ch6_tables_study.cpp
  studies/ch6_siso_study.cpp
  studies/ch6_moga_study.cpp
  studies/ch6_joint_vs_task_study.cpp
  studies/ch4_fuzzy_pid_study.cpp
  studies/ch5_fsmc_study.cpp
  studies/ch7_nfsmc_study.cpp
  studies/ch3_fk_study.cpp
  studies/fk_test_paths.cpp
  studies/study_design.cpp
)
add_library(sptune::studies ALIAS sptune_studies)
set_target_properties(sptune_studies PROPERTIES EXPORT_NAME studies)
target_link_libraries(sptune_studies PUBLIC sptune_optim PRIVATE OpenMP::OpenMP_CXX)
sptune_warnings(sptune_studies)
if(SPTUNE_PCH)
  sptune_precompile(sptune_studies ${SPTUNE_OPTIM_PCH_HEADERS})
endif()
install(TARGETS sptune_studies EXPORT sptuneTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})

# sptune_report: report.html from the output folders of design, verify and
# reproduce (optim/report/); it reads their files, not the problems.
find_package(md4c REQUIRED CONFIG)  # Debian libmd4c-html0-dev: REPRODUCTION.md to HTML
add_library(sptune_report
  report/html_text.cpp
  report/svg_chart.cpp
  report/output_files.cpp
  report/report_page.cpp
  report/trace_charts.cpp
  report/design_page.cpp
  report/verify_page.cpp
  report/reproduction_page.cpp
  report/run_report.cpp
)
add_library(sptune::report ALIAS sptune_report)
set_target_properties(sptune_report PROPERTIES EXPORT_NAME report)
target_link_libraries(sptune_report PUBLIC sptune_optim PRIVATE md4c::md4c-html)
sptune_warnings(sptune_report)
install(TARGETS sptune_report EXPORT sptuneTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
