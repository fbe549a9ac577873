# Instrumented builds, set before any target is defined so every module, test and app gets them.
# SHM_SANITIZE: AddressSanitizer + UndefinedBehaviorSanitizer (GCC or Clang), halting at the first
#   report, for the CI's second test pass (build-asan/).
# SHM_FUZZ: Clang's libFuzzer instrumentation on everything, plus the fuzz_* targets of tests/fuzz
#   (scripts/fuzz.sh builds them in build-fuzz/).
if(SHM_SANITIZE OR SHM_FUZZ)
  set(SHM_SANITIZER_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_compile_options(${SHM_SANITIZER_FLAGS})
  add_link_options(${SHM_SANITIZER_FLAGS})
endif()
if(SHM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "SHM_FUZZ needs Clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
