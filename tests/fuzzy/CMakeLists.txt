sptune_add_test(fuzzy_tests SOURCES compiled_fuzzy_test.cpp compiled_fuzzy_edit_test.cpp fuzzy_files_test.cpp fuzzy_properties_test.cpp fuzzy_edge_cases_test.cpp
                LIBS sptune_core)
target_compile_definitions(fuzzy_tests PRIVATE SPTUNE_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios")
