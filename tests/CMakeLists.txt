add_library(shm_catch_main STATIC catch_main.cpp)
target_link_libraries(shm_catch_main PUBLIC Catch2::Catch2)

# Tests mirror src/: one folder per module, tagged [module].
foreach(module core config geo traffic deck nn detect rl dist env experiment apps python fuzz scripts)
  if(NOT SHM_WITH_SUMO AND module MATCHES "^(experiment|apps|python)$")
    continue()  # they run live traffic
  endif()
  if(module STREQUAL "python" AND NOT TARGET shm_python_core)
    continue()  # the package is not built (sanitized builds)
  endif()
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()
