# The Python module's tests (pytest, Debian's python3-pytest), one ctest test per file, run
# with the built package on PYTHONPATH. Kernel libraries and oracle programs are cached in
# the build directory, so re-runs skip the C++ compiler.
set(tltl_python_env
    PYTHONPATH=${PROJECT_BINARY_DIR}/python
    PYTHONDONTWRITEBYTECODE=1
    TLTL_TEST_CACHE=${CMAKE_CURRENT_BINARY_DIR}/cache
    TLTL_CACHE_DIR=${CMAKE_CURRENT_BINARY_DIR}/cache
    TLTL_BUILD_DIR=${PROJECT_BINARY_DIR}
    TLTL_CMAKE=${CMAKE_COMMAND})
foreach(area values over_time errors cache reward install)
  add_test(NAME python.${area}
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
                   ${CMAKE_CURRENT_SOURCE_DIR}/test_${area}.py
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(python.${area} PROPERTIES ENVIRONMENT "${tltl_python_env}"
                                                 LABELS python)
endforeach()
set_tests_properties(python.install PROPERTIES RESOURCE_LOCK tltl_install)
