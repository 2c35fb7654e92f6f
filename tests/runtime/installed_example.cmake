# The installed runtime serves a program built outside the tree: install the
# build into a staging folder (FROM=install: cmake --install with DESTDIR;
# FROM=package: the Debian package CPack builds, its dependencies resolved by
# apt on this system and its files unpacked), configure and build
# examples/runtime against it with find_package(sptune COMPONENTS runtime),
# and build the same program with pkg-config alone; both replay a control log
# of the installed sptune bit for bit.
#
# cmake -DBUILD=<build dir> -DSOURCE=<source dir> -DOUT=<dir> -DCC=<c compiler> -DFROM=install|package
#       -P installed_example.cmake
cmake_minimum_required(VERSION 3.25)
file(REMOVE_RECURSE ${OUT})
set(stage ${OUT}/stage)
function(run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} failed (${rc}):\n${out}\n${err}")
  endif()
  set(last_output "${out}" PARENT_SCOPE)
endfunction()
if(FROM STREQUAL "package")
  set(prefix ${stage}/usr)
  run("cpack" cpack --config ${BUILD}/CPackConfig.cmake -B ${OUT}/package)
  file(GLOB deb ${OUT}/package/sptune_*.deb)
  if(NOT deb)
    message(FATAL_ERROR "cpack made no .deb")
  endif()
  run("dpkg-deb --field" dpkg-deb --field ${deb} Depends)
  message("Depends: ${last_output}")
  foreach(dependency libfuzzylite libsundials-cvode libnlopt libmd4c-html0 libstdc)
    if(NOT last_output MATCHES "${dependency}")
      message(FATAL_ERROR "the package does not depend on ${dependency}")
    endif()
  endforeach()
  run("dpkg-deb --contents" dpkg-deb --contents ${deb})
  if(last_output MATCHES "python|/usr/local")
    message(FATAL_ERROR "the package holds files outside /usr or the Python module")
  endif()
  # Every dependency can be installed from this system's apt sources.
  run("apt-get install --simulate" apt-get install --simulate ${deb})
  run("dpkg-deb -x" dpkg-deb -x ${deb} ${stage})
else()
  set(prefix ${stage}/usr/local)
  run("install" ${CMAKE_COMMAND} -E env DESTDIR=${stage} ${CMAKE_COMMAND} --install ${BUILD} --prefix /usr/local)
endif()
foreach(f include/sptune/control.h lib/libsptune_control.so.1 lib/libsptune_control.a
          lib/cmake/sptune/sptuneConfig.cmake lib/cmake/sptune/sptuneRuntimeTargets.cmake
          lib/pkgconfig/sptune-control.pc bin/sptune)
  if(NOT EXISTS ${prefix}/${f})
    message(FATAL_ERROR "not installed: ${f}")
  endif()
endforeach()
run("configure the example" ${CMAKE_COMMAND} -S ${SOURCE}/examples/runtime -B ${OUT}/example -G Ninja
    -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_C_COMPILER=${CC} -DCMAKE_BUILD_TYPE=Release)
run("build the example" ${CMAKE_COMMAND} --build ${OUT}/example)
run("pkg-config" ${CMAKE_COMMAND} -E env PKG_CONFIG_PATH=${prefix}/lib/pkgconfig
    pkg-config --define-prefix --cflags --libs sptune-control)
string(STRIP "${last_output}" flags)
separate_arguments(flags UNIX_COMMAND "${flags}")
run("cc with pkg-config" ${CC} -std=c99 -O2 -o ${OUT}/replay_pkgconfig ${SOURCE}/examples/runtime/replay.c ${flags})

set(gains ${SOURCE}/results/default-design/gains.json)
set(scenario ${SOURCE}/scenarios/examples/sampled_task_ismc.json)
run("installed sptune simulate --control-log" ${prefix}/bin/sptune -q simulate ${scenario} -c ${gains}
    --control-log --out ${OUT}/run)
foreach(program ${OUT}/example/sptune_replay ${OUT}/replay_pkgconfig)
  run("${program}" ${CMAKE_COMMAND} -E env LD_LIBRARY_PATH=${prefix}/lib ${program} ${gains} ${OUT}/run/control.csv)
  message("${program}: ${last_output}")
  if(NOT last_output MATCHES "\n0 of ([0-9]+) samples with forces not bit-identical")
    message(FATAL_ERROR "${program} did not reproduce the simulator's forces")
  endif()
endforeach()
file(REMOVE_RECURSE ${OUT})
