# The Python package's tests, by Debian's interpreter against the package in build/python. Where
# ../shared/vendor/python holds the real Gymnasium and PettingZoo (Debian packages neither), the tests
# import them from there, as a user's pip-installed ones; the package is never copied in.
get_filename_component(SHM_VENDOR_PYTHON ${PROJECT_SOURCE_DIR}/../shared/vendor/python ABSOLUTE)
set(SHM_PYTHON_TESTS test_env test_spaces test_vector test_training)
set(SHM_TEST_PYTHONPATH ${PROJECT_BINARY_DIR}/python)
if(EXISTS ${SHM_VENDOR_PYTHON}/gymnasium)
  set(SHM_TEST_PYTHONPATH ${SHM_TEST_PYTHONPATH}:${SHM_VENDOR_PYTHON})
  list(APPEND SHM_PYTHON_TESTS test_gymnasium)
else()
  message(STATUS "Python tests: no ${SHM_VENDOR_PYTHON}/gymnasium, so test_gymnasium is left out")
endif()
foreach(name ${SHM_PYTHON_TESTS})
  add_test(NAME python:${name} COMMAND /usr/bin/python3 -m unittest -v ${name}
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(python:${name} PROPERTIES LABELS python ENVIRONMENT
                       "PYTHONPATH=${SHM_TEST_PYTHONPATH};SUMO_HOME=/usr/share/sumo;PYTHONDONTWRITEBYTECODE=1")
endforeach()
