# Modules in dependency order (../shared/DESIGN.md): each may use only those above it.
foreach(module core config traffic deck nn detect rl env experiment)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()
