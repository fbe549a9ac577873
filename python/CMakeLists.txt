# The Python package shm_traffic: pybind11 module _core plus the pure-Python Gymnasium layer, laid
# out in build/python/shm_traffic so that PYTHONPATH=build/python imports it from the build tree.
# Debian's interpreter, where its numpy and torch live, whatever python3 comes first on the PATH.
if(EXISTS /usr/bin/python3 AND NOT Python3_EXECUTABLE)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 CONFIG REQUIRED)

set(SHM_PYTHON_DIR ${PROJECT_BINARY_DIR}/python/shm_traffic)
pybind11_add_module(shm_python_core core.cpp)
set_target_properties(shm_python_core PROPERTIES OUTPUT_NAME _core LIBRARY_OUTPUT_DIRECTORY ${SHM_PYTHON_DIR})
target_link_libraries(shm_python_core PRIVATE shm::experiment shm::rl shm::detect)
target_compile_definitions(shm_python_core PRIVATE SHM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
shm_set_warnings(shm_python_core)

set(SHM_PYTHON_SOURCES __init__.py spaces.py env.py vector.py training.py)
foreach(f ${SHM_PYTHON_SOURCES})
  configure_file(shm_traffic/${f} ${SHM_PYTHON_DIR}/${f} COPYONLY)
endforeach()

# Debian's python3 looks in /usr/local/lib/python3.X/dist-packages for the default prefix.
set(SHM_PYTHON_INSTALL_DIR "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages"
    CACHE STRING "Where cmake --install puts the shm_traffic package, relative to the prefix")
install(TARGETS shm_python_core LIBRARY DESTINATION ${SHM_PYTHON_INSTALL_DIR}/shm_traffic)
list(TRANSFORM SHM_PYTHON_SOURCES PREPEND ${SHM_PYTHON_DIR}/)
install(FILES ${SHM_PYTHON_SOURCES} DESTINATION ${SHM_PYTHON_INSTALL_DIR}/shm_traffic)
