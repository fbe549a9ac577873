# The scripts that write what the docs show, by Debian's interpreter (matplotlib).
add_test(NAME scripts:test_generated_docs COMMAND /usr/bin/python3 -m unittest -v test_generated_docs
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(scripts:test_generated_docs PROPERTIES LABELS scripts ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1")
