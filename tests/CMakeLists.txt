# All tests: compiler unit tests, diagnostics and CLI goldens, fuzz replay, runtime tests.
include(GoogleTest)
add_subdirectory(compiler)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/runtime/CMakeLists.txt)
  add_subdirectory(runtime)
endif()
if(TLTL_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
