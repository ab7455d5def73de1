# All tests: compiler unit tests, diagnostics and CLI goldens, fuzz replay, runtime tests.
include(GoogleTest)

# Golden tests compare a command's output byte for byte with files in the source tree.
# Re-bless with `TLTL_BLESS=1 ctest --preset default -L golden` and review `git diff`.
set(TLTL_GOLDEN_RUNNER ${CMAKE_CURRENT_SOURCE_DIR}/run_golden.cmake)
set(TLTL_TESTS_DIR ${PROJECT_SOURCE_DIR}/tests)

# tltl_golden_test(NAME RC <n|nonzero> [STDOUT <file>] [STDERR <file>] [STDIN <file>]
#                  ARGS <args...>)
# Runs `tltlc ARGS` from the source root (so paths in messages are relative), with STDIN's
# contents on its standard input.
function(tltl_golden_test name)
  cmake_parse_arguments(G "" "RC;STDOUT;STDERR;STDIN" "ARGS" ${ARGN})
  add_test(NAME ${name}
           COMMAND ${CMAKE_COMMAND}
                   "-DCOMMAND=$<TARGET_FILE:tltlc>;${G_ARGS}"
                   -DWORKDIR=${PROJECT_SOURCE_DIR}
                   -DEXPECT_RC=${G_RC}
                   -DSTDOUT_FILE=${G_STDOUT}
                   -DSTDERR_FILE=${G_STDERR}
                   -DSTDIN_FILE=${G_STDIN}
                   -DACTUAL_DIR=${CMAKE_CURRENT_BINARY_DIR}/actual
                   -P ${TLTL_GOLDEN_RUNNER})
  set_tests_properties(${name} PROPERTIES LABELS golden)
endfunction()

add_subdirectory(compiler)
add_subdirectory(codegen)

# The installed package works for a downstream project (find_package + tltl_add_specs).
add_test(NAME downstream.install
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR}
                 -DSCRATCH=${CMAKE_CURRENT_BINARY_DIR}/downstream -DCXX=${CMAKE_CXX_COMPILER}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/downstream/run.cmake)
# python.install installs the same build: not both at once (install_manifest.txt).
set_tests_properties(downstream.install PROPERTIES RESOURCE_LOCK tltl_install)
# tltl_add_specs in scratch projects (issue 17: 19, 20).
foreach(case same_stem dash_stem make_rerun)
  add_test(NAME specs_cmake.${case}
           COMMAND ${CMAKE_COMMAND} -DTLTLC=$<TARGET_FILE:tltlc>
                   -DSPECS_CMAKE=${PROJECT_SOURCE_DIR}/cmake/TltlSpecs.cmake
                   -DSCRATCH=${CMAKE_CURRENT_BINARY_DIR}/specs_cmake/${case}
                   -DCXX=${CMAKE_CXX_COMPILER} -DCASE=${case}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/specs_cmake/run.cmake)
endforeach()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/CMakeLists.txt)
  add_subdirectory(fuzz)
endif()
if(TLTL_BUILD_RUNTIME AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/runtime/CMakeLists.txt)
  add_subdirectory(runtime)
  add_subdirectory(examples)
endif()
if(TLTL_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(TLTL_BUILD_PYTHON)
  add_subdirectory(python)
endif()
