# sptune_config: config structs and their JSON edge (field lists, loader,
# saver, schema, input errors), the fixed-size Eigen types, the documents
# compiled into the binary and the version. Includes no other lib/ folder.
configure_file(embedded_documents.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/embedded_documents.cpp @ONLY)
configure_file(${PROJECT_SOURCE_DIR}/lib/version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/lib/version.hpp @ONLY)
sptune_lib_folder(config
  did_you_mean.cpp
  name_choice.cpp
  json_loader.cpp
  atomic_file.cpp
  csv_field.cpp
  json_file.cpp
  referenced_file.cpp
  text_hash.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/embedded_documents.cpp
)
target_include_directories(sptune_config PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/generated>)
# The loader and saver are templates over nlohmann::json: JSON is public.
target_link_libraries(sptune_config PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/generated/lib/version.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/sptune/lib)
