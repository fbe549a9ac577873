# shm_add_module(NAME SOURCES ... [PUBLIC_DEPS ...] [PRIVATE_DEPS ...])
# One library target per module, aliased as shm::NAME, headers included as <NAME/...>.
function(shm_add_module name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(shm_${name} ${ARG_SOURCES})
  add_library(shm::${name} ALIAS shm_${name})
  target_include_directories(shm_${name} PUBLIC ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(shm_${name} PUBLIC ${ARG_PUBLIC_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  shm_set_warnings(shm_${name})
endfunction()

function(shm_set_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
  # GCC 12 reports -Wrestrict inside libstdc++ for plain std::string concatenation (GCC PR 105651).
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    target_compile_options(${target} PRIVATE -Wno-restrict)
  endif()
endfunction()

# shm_add_test(NAME SOURCES ... DEPS ...)
# One Catch2 executable per test file group; each TEST_CASE becomes a CTest test.
function(shm_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} shm_catch_main)
  target_compile_definitions(${name} PRIVATE SHM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  shm_set_warnings(${name})
  catch_discover_tests(${name} TEST_PREFIX "${name}:" PROPERTIES ENVIRONMENT "SUMO_HOME=/usr/share/sumo")
endfunction()
