# Fails when a source file includes a header from a layer it must not see.
#   top level:  {cli, python} -> optim -> {lib, ga} -> base; runtime -> lib
#               lib and ga never include each other; base includes none of them;
#               nothing includes the runtime, and the runtime sees lib/ alone.
#   inside lib, bottom up:  config, model, {fuzzy, nn}, control, sim, {scenario, siso}
#               a folder includes itself and the folders below it, never a
#               sibling (the ones in braces) or a folder above it.
# Every project include names its layer from the repository root
# ("lib/sim/trajectory.hpp"), so a relative include cannot slip past.
# The CMake targets state the same order (base/, lib/*/CMakeLists.txt).
#
# cmake -DROOT=<tree> -P check_layering.cmake: ROOT is the repository, or
# the planted tree (tests/architecture/planted) that proves a violation fails.
cmake_minimum_required(VERSION 3.25)
if(NOT ROOT)
  message(FATAL_ERROR "usage: cmake -DROOT=<tree> -P check_layering.cmake")
endif()

set(forbidden_base lib/ ga/ optim/ cli/ python/ runtime/)
set(forbidden_lib ga/ optim/ cli/ python/ runtime/)
set(forbidden_ga lib/ optim/ cli/ python/ runtime/)
set(forbidden_optim cli/ python/ runtime/)
set(forbidden_cli python/ runtime/)
set(forbidden_python cli/ runtime/)
set(forbidden_runtime ga/ optim/ cli/ python/)
set(layers base lib ga optim cli python runtime)

# The lib/ folders, one level per entry, bottom up; siblings share a level.
set(lib_levels "config" "model" "fuzzy nn" "control" "sim" "scenario siso")
set(level 0)
set(lib_folders "")
foreach(entry IN LISTS lib_levels)
  string(REPLACE " " ";" folders "${entry}")
  foreach(folder IN LISTS folders)
    set(level_${folder} ${level})
    list(APPEND lib_folders ${folder})
  endforeach()
  math(EXPR level "${level} + 1")
endforeach()
# Files directly in lib/ (the generated version header) belong to config.
set(level_ 0)

set(violations "")
set(checked 0)
foreach(layer IN LISTS layers)
  file(GLOB_RECURSE files "${ROOT}/${layer}/*.h" "${ROOT}/${layer}/*.hpp" "${ROOT}/${layer}/*.cpp" "${ROOT}/${layer}/*.in")
  foreach(f IN LISTS files)
    math(EXPR checked "${checked} + 1")
    file(RELATIVE_PATH rel "${ROOT}" "${f}")
    set(from "")
    if(layer STREQUAL "lib" AND rel MATCHES "^lib/([^/]+)/")
      set(from "${CMAKE_MATCH_1}")
      if(NOT from IN_LIST lib_folders)
        string(APPEND violations "\n  ${rel}: lib/${from} is in no level of lib_levels (check_layering.cmake)")
        continue()
      endif()
    endif()
    file(STRINGS "${f}" lines REGEX "^[ \t]*#[ \t]*include[ \t]*[\"<]")
    foreach(line IN LISTS lines)
      if(line MATCHES "^[ \t]*#[ \t]*include[ \t]*\"" AND NOT line MATCHES "\"(base|lib|ga|optim|cli|python|runtime)/")
        string(APPEND violations "\n  ${rel}: ${line}  (a project include names its layer from the root)")
        continue()
      endif()
      foreach(bad IN LISTS forbidden_${layer})
        if(line MATCHES "[\"<]${bad}")
          string(APPEND violations "\n  ${rel}: ${line}  (${layer}/ never includes ${bad})")
        endif()
      endforeach()
      if(layer STREQUAL "lib" AND line MATCHES "[\"<]lib/(([^/\">]+)/)?")
        set(to "${CMAKE_MATCH_2}")
        if(to STREQUAL from OR (to STREQUAL "" AND from STREQUAL "config"))
          continue()
        endif()
        if(NOT to IN_LIST lib_folders AND NOT to STREQUAL "")
          string(APPEND violations "\n  ${rel}: ${line}  (lib/${to} is in no level of lib_levels)")
        elseif(NOT level_${to} LESS level_${from})
          string(APPEND violations "\n  ${rel}: ${line}  (lib/${from} includes only lib/ folders below it)")
        endif()
      endif()
    endforeach()
  endforeach()
endforeach()
if(violations)
  message(FATAL_ERROR "layering violations:${violations}")
endif()
if(checked EQUAL 0)
  message(FATAL_ERROR "no source files under ${ROOT}: nothing checked")
endif()
message(STATUS "layering ok (${checked} files)")
