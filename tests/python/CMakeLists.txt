# The Python package's tests (unittest), one ctest entry per file, against the package in the
# build tree and the tools beside it (they make the sample data the tests read).
foreach(subject catalog frames metrics predictors benchmarks dataset docs_example)
  add_test(NAME python.${subject}
    COMMAND ${Python3_EXECUTABLE} -m unittest -v test_${subject}
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(python.${subject} PROPERTIES TIMEOUT 300 ENVIRONMENT
    "PYTHONPATH=${CMAKE_BINARY_DIR}/python;ROSE_TOOLS=${CMAKE_BINARY_DIR}/tools;PYTHONDONTWRITEBYTECODE=1")
endforeach()
