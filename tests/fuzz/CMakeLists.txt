# Fuzzing. Each target is one LLVMFuzzerTestOneInput in fuzz_<target>.cpp.
#
# - Always: fuzz-replay-<target>, the target with a plain main() built by
#   the normal compiler, and one CTest test per seed and per past crasher
#   ("fuzz-replay <target>: <file>").
# - With -DFANDECK_FUZZ=ON (clang; the whole tree is then built with
#   -fsanitize=fuzzer-no-link,address,undefined): fuzz-<target>, the
#   libFuzzer binary. .ci/run builds them in build-fuzz and runs each 60 s.
#
# Seeds: corpus/<target>/, plus the traces and configurations the tests use.
set(FUZZ_TARGETS evemu libinput_record decoder config control)
set(seeds_evemu ${PROJECT_SOURCE_DIR}/tests/traces/*.evemu ${PROJECT_SOURCE_DIR}/tests/traces/*.desc
                ${PROJECT_SOURCE_DIR}/tests/traces/*.events ${PROJECT_SOURCE_DIR}/tests/traces/synthetic/*.evemu)
set(seeds_libinput_record ${PROJECT_SOURCE_DIR}/tests/traces/synthetic/*.yaml ${PROJECT_SOURCE_DIR}/daemon/data/*.yml)
set(seeds_decoder)
set(seeds_config ${PROJECT_SOURCE_DIR}/daemon/fandeck.toml ${PROJECT_SOURCE_DIR}/tests/kiosk/configs/*/*.toml)
set(seeds_control)

foreach(t ${FUZZ_TARGETS})
  set(dirs ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${t} ${CMAKE_CURRENT_SOURCE_DIR}/crashers/${t})
  file(GLOB files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${t}/* ${CMAKE_CURRENT_SOURCE_DIR}/crashers/${t}/*
       ${seeds_${t}})
  add_executable(fuzz-replay-${t} replay_main.cpp fuzz_${t}.cpp)
  target_link_libraries(fuzz-replay-${t} PRIVATE fandeck_daemon)
  foreach(f ${files})
    file(RELATIVE_PATH name ${PROJECT_SOURCE_DIR} ${f})
    add_test(NAME "fuzz-replay ${t}: ${name}" COMMAND fuzz-replay-${t} ${f})
  endforeach()
  if(FANDECK_FUZZ)
    add_executable(fuzz-${t} fuzz_${t}.cpp)
    target_link_libraries(fuzz-${t} PRIVATE fandeck_daemon)
    target_link_options(fuzz-${t} PRIVATE -fsanitize=fuzzer)
    # The seed directories, for .ci/run: one per line.
    string(REPLACE ";" "\n" seed_lines "${dirs};${seeds_${t}}")
    file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/seeds-${t}.txt "${seed_lines}\n")
  endif()
endforeach()
