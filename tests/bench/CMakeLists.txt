# Google Benchmark programs. Each area has its own folder.
find_package(benchmark REQUIRED)
if(TLTL_BUILD_RUNTIME AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/runtime/CMakeLists.txt)
  add_subdirectory(runtime)
endif()
add_subdirectory(window)
add_subdirectory(codegen)
