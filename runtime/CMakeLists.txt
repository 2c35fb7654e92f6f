# libsptune_control: the C ABI controller runtime (include/sptune/control.h)
# over lib/ — the control law, the joint reference and the pose estimate
# exactly as the simulator runs them (docs/deployment.md). Shared (exports
# the sptune_* symbols only) and static; sptune::runtime and
# sptune::runtime_static in the installed CMake package, sptune-control in
# pkg-config.
set(SPTUNE_RUNTIME_SOURCES src/controller_runtime.cpp src/control_c_api.cpp)

add_library(sptune_runtime SHARED ${SPTUNE_RUNTIME_SOURCES})
add_library(sptune_runtime_static STATIC ${SPTUNE_RUNTIME_SOURCES})
foreach(target sptune_runtime sptune_runtime_static)
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_compile_definitions(${target} PRIVATE SPTUNE_CONTROL_BUILDING)
  sptune_warnings(${target})
  set_target_properties(${target} PROPERTIES OUTPUT_NAME sptune_control)
endforeach()
add_library(sptune::runtime ALIAS sptune_runtime)
add_library(sptune::runtime_static ALIAS sptune_runtime_static)
target_link_libraries(sptune_runtime PRIVATE sptune_scenario)
target_link_libraries(sptune_runtime_static PUBLIC sptune_scenario)
set_target_properties(sptune_runtime PROPERTIES
  EXPORT_NAME runtime VERSION ${SPTUNE_CONTROL_ABI}.0.0 SOVERSION ${SPTUNE_CONTROL_ABI}
  C_VISIBILITY_PRESET hidden CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON
  LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/sptune_control.map)
target_link_options(sptune_runtime PRIVATE -Wl,--version-script=${CMAKE_CURRENT_SOURCE_DIR}/sptune_control.map)
# Every symbol resolved at link time, so a missing library fails the build,
# not a machine's loop at load time. Not in the sanitizer trees: there the
# sanitizer runtime comes with the executable that loads the library.
if(NOT SPTUNE_SANITIZE AND NOT SPTUNE_SANITIZE_THREAD AND NOT SPTUNE_FUZZ)
  target_link_options(sptune_runtime PRIVATE -Wl,--no-undefined)
endif()
set_target_properties(sptune_runtime_static PROPERTIES EXPORT_NAME runtime_static)

# The shared library in an export set of its own: a program that uses only
# the runtime (find_package(sptune COMPONENTS runtime)) needs a C compiler and
# nothing of the core's build dependencies. The static one needs the core.
install(TARGETS sptune_runtime EXPORT sptuneRuntimeTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS sptune_runtime_static EXPORT sptuneTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(EXPORT sptuneRuntimeTargets NAMESPACE sptune:: FILE sptuneRuntimeTargets.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/sptune)
install(FILES include/sptune/control.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/sptune)
configure_file(sptune-control.pc.in ${CMAKE_CURRENT_BINARY_DIR}/sptune-control.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/sptune-control.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
