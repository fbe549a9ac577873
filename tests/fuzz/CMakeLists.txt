# Fuzz targets: one LLVMFuzzerTestOneInput per parser. Each is built as a replay driver (any
# compiler) that CTest runs over its committed corpus and crash regressions, so the normal suite
# replays them; with SHM_FUZZ (Clang) also as a libFuzzer binary fuzz_<name> (scripts/fuzz.sh).
# corpus/<name>/ holds the seeds, regressions/<name>/ every input that once failed. Inputs that
# still fail on a known, open bug wait in pending/<name>/, which no test runs.
add_library(shm_fuzz_util STATIC fuzz_util.cpp)
shm_set_warnings(shm_fuzz_util)

set(SHM_FUZZ_TARGETS config fcd param_file net_file dataset)
set(deps_config shm::config shm::rl)
set(deps_fcd shm::traffic)
set(deps_param_file shm::nn)
set(deps_net_file shm::traffic)
set(deps_dataset shm::detect)

foreach(name ${SHM_FUZZ_TARGETS})
  add_executable(replay_${name} fuzz_${name}.cpp replay_main.cpp)
  target_link_libraries(replay_${name} PRIVATE shm_fuzz_util ${deps_${name}})
  shm_set_warnings(replay_${name})
  set(inputs ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
    list(APPEND inputs ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
  endif()
  add_test(NAME fuzz:${name} COMMAND replay_${name} ${inputs})
  set_tests_properties(fuzz:${name} PROPERTIES LABELS fuzz)
  if(SHM_FUZZ)
    add_executable(fuzz_${name} fuzz_${name}.cpp)
    target_link_libraries(fuzz_${name} PRIVATE shm_fuzz_util ${deps_${name}})
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
    shm_set_warnings(fuzz_${name})
  endif()
endforeach()
