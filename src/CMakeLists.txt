# Modules in dependency order (../shared/DESIGN.md): each may use only those above it. dist (the MPI
# wrapper) implements rl::Collective; experiment (sweeps over ranks) and the apps use it.
# experiment runs live traffic, so it needs SUMO (SHM_WITH_SUMO).
foreach(module core config geo traffic deck nn detect rl dist env experiment)
  if(module STREQUAL "experiment" AND NOT SHM_WITH_SUMO)
    continue()
  endif()
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()
