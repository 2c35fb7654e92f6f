# sptune_fuzzy: fuzzy systems (.fis/.fll on fuzzylite) and their compiled
# evaluator. Includes config/ and model/, never nn/; fuzzylite stays inside.
sptune_lib_folder(fuzzy
  fuzzy_text_check.cpp
  fuzzy_system.cpp
  compiled_fuzzy.cpp
  fuzzy_system_spec.cpp
  fuzzy_tuning.cpp
)
target_link_libraries(sptune_fuzzy PUBLIC sptune_model PRIVATE PkgConfig::fuzzylite)
