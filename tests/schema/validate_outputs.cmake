# Runs a small design and validates its gains.json, and every committed
# scenario, against the JSON Schemas in scenarios/schema/ (python3-jsonschema).
set(work ${BINARY}/schema-check)
file(REMOVE_RECURSE ${work})
file(MAKE_DIRECTORY ${work})
execute_process(COMMAND ${SPTUNE} design ${ROOT}/tests/schema/small_design.json -q --no-refine --out ${work}/run
                RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "sptune design failed (${rc})")
endif()
file(GLOB_RECURSE scenarios ${ROOT}/scenarios/*.json)
list(FILTER scenarios EXCLUDE REGEX "/schema/|/controllers/|/fk/")  # fk/: test paths and networks, not scenarios
execute_process(COMMAND ${PYTHON} ${ROOT}/tests/schema/validate.py ${ROOT}/scenarios/schema/gains.schema.json
                        ${work}/run/gains.json RESULT_VARIABLE rc1)
execute_process(COMMAND ${PYTHON} ${ROOT}/tests/schema/validate.py ${ROOT}/scenarios/schema/scenario.schema.json
                        ${scenarios} ${ROOT}/tests/schema/small_design.json RESULT_VARIABLE rc2)
if(NOT rc1 EQUAL 0 OR NOT rc2 EQUAL 0)
  message(FATAL_ERROR "schema validation failed")
endif()
