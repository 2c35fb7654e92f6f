# Runs a small design, a short simulation, a short verify and a short compare-lmi, then reads
# every CSV they wrote with Python's csv module (check_csv_fields.py): header
# and rows must have the same number of fields.
set(work ${BINARY}/csv-check)
file(REMOVE_RECURSE ${work})
file(MAKE_DIRECTORY ${work})
function(run_sptune)
  execute_process(COMMAND ${SPTUNE} ${ARGN} RESULT_VARIABLE rc OUTPUT_QUIET)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "sptune ${ARGN} failed (${rc})")
  endif()
endfunction()
run_sptune(design ${ROOT}/tests/schema/small_design.json -q --no-refine --out ${work}/design)
run_sptune(simulate --horizon 0.2 --ts 1e-3 -q --out ${work}/simulate)
run_sptune(-q verify -n 4 --no-sensitivity --out ${work}/verify)
run_sptune(-q compare-lmi --horizon 2 --population 8 --generations 2 --thesis-generations 2
           --refine-evaluations 0 --out ${work}/compare-lmi)
# Every kind of CSV sptune writes must be among those checked.
foreach(expected design/pareto.csv design/history.csv design/trace-no_load.csv simulate/trace.csv
                 compare-lmi/sptune_ga_front.csv compare-lmi/trace_lqr.csv
                 verify/samples.csv verify/trace-worst-uncertain.csv)
  if(NOT EXISTS ${work}/${expected})
    message(FATAL_ERROR "expected output ${expected} was not written")
  endif()
endforeach()
file(GLOB_RECURSE outputs ${work}/*.csv)
execute_process(COMMAND ${PYTHON} ${CMAKE_CURRENT_LIST_DIR}/check_csv_fields.py ${outputs} RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "a CSV output is not valid RFC 4180 (see above)")
endif()
