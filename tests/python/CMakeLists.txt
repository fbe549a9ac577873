# The Python package's tests, by Debian's interpreter against the package in build/python.
foreach(name test_env test_spaces test_vector test_training)
  add_test(NAME python:${name} COMMAND /usr/bin/python3 -m unittest -v ${name}
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(python:${name} PROPERTIES LABELS python
                       ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;SUMO_HOME=/usr/share/sumo")
endforeach()

# The Gymnasium path: the stand-in package in fake_gymnasium/ first on the path.
add_test(NAME python:test_gymnasium COMMAND /usr/bin/python3 -m unittest -v test_gymnasium
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(python:test_gymnasium PROPERTIES LABELS python ENVIRONMENT
  "PYTHONPATH=${CMAKE_CURRENT_SOURCE_DIR}/fake_gymnasium:${PROJECT_BINARY_DIR}/python;SUMO_HOME=/usr/share/sumo;PYTHONDONTWRITEBYTECODE=1")
