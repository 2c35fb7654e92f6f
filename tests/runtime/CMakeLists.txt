# The controller runtime (runtime/, libsptune_control): its bit-identity with
# the simulator for every controller type and measurement mode
# (replay_case.cmake), through the example program examples/runtime/replay.c
# linked against the shared library (and once against the static one).
add_executable(sptune_replay ${PROJECT_SOURCE_DIR}/examples/runtime/replay.c)
target_link_libraries(sptune_replay PRIVATE sptune_runtime)
add_executable(sptune_replay_static ${PROJECT_SOURCE_DIR}/examples/runtime/replay.c)
target_link_libraries(sptune_replay_static PRIVATE sptune_runtime_static)
if(SPTUNE_SANITIZE OR SPTUNE_SANITIZE_THREAD)
  # The sanitizers' C++ runtime (UBSan's vptr checks in the library's C++)
  # comes only with a C++ link; a C program links as C everywhere else.
  set_target_properties(sptune_replay sptune_replay_static PROPERTIES LINKER_LANGUAGE CXX)
endif()

# Absolute paths, where the committed designs were run by relative ones: the
# scenario a gains file names is the same by any path (docs/reliability.md).
set(scenarios ${PROJECT_SOURCE_DIR}/scenarios)
set(presets ${scenarios}/thesis/controllers)
# sptune_runtime_replay(NAME SCENARIO CONTROLLER [CASE c] [HORIZON s] [MODE m] [SEED n] [REPLAY target])
function(sptune_runtime_replay name scenario controller)
  cmake_parse_arguments(ARG "" "CASE;HORIZON;MODE;REPLAY;SEED" "" ${ARGN})
  if(NOT ARG_REPLAY)
    set(ARG_REPLAY sptune_replay)
  endif()
  set(args -DSPTUNE=$<TARGET_FILE:sptune> -DREPLAY=$<TARGET_FILE:${ARG_REPLAY}> -DSCENARIO=${scenario}
           -DCONTROLLER=${controller} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/replay-${name})
  foreach(opt CASE HORIZON MODE SEED)
    if(ARG_${opt})
      list(APPEND args -D${opt}=${ARG_${opt}})
    endif()
  endforeach()
  add_test(NAME runtime.bit_identity.${name} COMMAND ${CMAKE_COMMAND} ${args} -P ${CMAKE_CURRENT_SOURCE_DIR}/replay_case.cmake
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(runtime.bit_identity.${name} PROPERTIES TIMEOUT 600 LABELS runtime)
endfunction()

# The committed designs, on their own scenarios, whole horizon, every case.
sptune_runtime_replay(default_design ${scenarios}/examples/sampled_task_ismc.json ${PROJECT_SOURCE_DIR}/results/default-design/gains.json)
sptune_runtime_replay(two_case_design ${scenarios}/examples/robust_task_ismc.json ${PROJECT_SOURCE_DIR}/results/two-case-design/gains.json)
sptune_runtime_replay(fsmc_pi_design ${scenarios}/examples/robust_fsmc_pi.json ${PROJECT_SOURCE_DIR}/results/fsmc-pi-design/gains.json)
sptune_runtime_replay(fuzzy_pid_design ${scenarios}/examples/robust_fuzzy_pid.json ${PROJECT_SOURCE_DIR}/results/fuzzy-pid-design/gains.json)
sptune_runtime_replay(hybrid_design ${scenarios}/examples/robust_hybrid_sync_smc.json ${PROJECT_SOURCE_DIR}/results/hybrid-design/gains.json)
sptune_runtime_replay(nfsmc_design ${scenarios}/examples/robust_nfsmc.json ${PROJECT_SOURCE_DIR}/results/nfsmc-design/gains.json)
# Every controller type's thesis preset (and a computed-torque PD, which has
# none) on the loaded ch5 case, the first second.
set(loaded ${scenarios}/thesis/ch5_fast_loaded.json)
foreach(preset pid_table_5_2 task_smc task_ismc joint_ismc hybrid_sync_smc task_fsmc task_fsmc_pi task_nfsmc)
  sptune_runtime_replay(preset_${preset} ${loaded} ${presets}/${preset}.json HORIZON 1)
endforeach()
# The PID and fuzzy PID of chapter 4 on their own scenario (Ts = 10 us), both cases.
foreach(preset pid_ch4 fuzzy_pid)
  sptune_runtime_replay(preset_${preset} ${scenarios}/thesis/ch4_fuzzy_pid.json ${presets}/${preset}.json HORIZON 0.2)
endforeach()
sptune_runtime_replay(computed_torque_pd ${loaded} ${CMAKE_CURRENT_SOURCE_DIR}/computed_torque_pd.json HORIZON 1)
# The pose from leg lengths: Newton-Raphson, the network, the network + Newton-Raphson.
set(legs_scenario ${scenarios}/examples/ch5_fast_legs_hybrid.json)
sptune_runtime_replay(legs_hybrid ${legs_scenario} - HORIZON 1)
sptune_runtime_replay(legs_newton ${legs_scenario} - HORIZON 1 MODE legs)
sptune_runtime_replay(legs_nn ${legs_scenario} - HORIZON 1 MODE legs_nn)
sptune_runtime_replay(legs_fsmc_pi ${legs_scenario} ${presets}/task_fsmc_pi.json HORIZON 1 MODE legs)
# The static library gives the same.
sptune_runtime_replay(static_library ${loaded} ${presets}/task_ismc.json HORIZON 0.3 REPLAY sptune_replay_static)
# The check can fail: the NFSMC's network weights from another seed give
# other forces, and the replay must say so (exit 1).
sptune_runtime_replay(catches_other_seed ${loaded} ${presets}/task_nfsmc.json HORIZON 0.05 SEED 12345)

# The C ABI on bad input (through the shared library, as a program uses it).
sptune_add_test(runtime_tests SOURCES runtime_errors_test.cpp LIBS sptune_runtime nlohmann_json::nlohmann_json)
target_compile_definitions(runtime_tests PRIVATE SPTUNE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The installed tree serves an out-of-tree program (CMake package and
# pkg-config). Not in the sanitizer trees: a program built outside them
# cannot load a sanitized library (the sanitizer runtime must come first);
# what it checks is the packaging, the same in every tree.
# The Debian package too (runtime.debian_package): CPack's .deb, its
# dependencies resolved by apt (simulated: nothing is installed), unpacked,
# and the example built and run against it.
if(NOT SPTUNE_SANITIZE AND NOT SPTUNE_SANITIZE_THREAD)
  foreach(from install package)
    set(name installed_example)
    if(from STREQUAL "package")
      set(name debian_package)
    endif()
    add_test(NAME runtime.${name}
             COMMAND ${CMAKE_COMMAND} -DBUILD=${PROJECT_BINARY_DIR} -DSOURCE=${PROJECT_SOURCE_DIR}
                     -DOUT=${CMAKE_CURRENT_BINARY_DIR}/${name} -DCC=${CMAKE_C_COMPILER} -DFROM=${from}
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/installed_example.cmake)
    # Both install the same build tree (its install manifest): one at a time.
    set_tests_properties(runtime.${name} PROPERTIES TIMEOUT 600 LABELS runtime RESOURCE_LOCK sptune_install)
  endforeach()
endif()
