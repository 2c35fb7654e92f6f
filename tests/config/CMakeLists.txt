sptune_add_test(config_tests SOURCES did_you_mean_test.cpp json_fields_test.cpp csv_field_test.cpp atomic_file_test.cpp LIBS sptune_core)
target_compile_definitions(config_tests PRIVATE
  SPTUNE_SCHEMA_DIR="${PROJECT_SOURCE_DIR}/scenarios/schema"
  SPTUNE_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios")
