# Code generator tests: the differential test (generated kernels against the reference
# interpreter, on >= 1000 random formulas and an exhaustive set), the golden headers under
# generated/ (byte for byte, and compiled with strict warnings by g++ and clang++).
set(TLTL_DIFF_FILES 10)
set(TLTL_DIFF_PER_FILE 100)
set(gen_dir ${CMAKE_CURRENT_BINARY_DIR}/generated)

add_executable(tltl_random_specs random_specs.cc)
target_link_libraries(tltl_random_specs PRIVATE tltl_warnings)

set(stems exhaustive)
math(EXPR last "${TLTL_DIFF_FILES} - 1")
foreach(k RANGE ${last})
  list(APPEND stems random_${k})
endforeach()

set(spec_outputs)
set(registry_sources)
foreach(stem ${stems})
  list(APPEND spec_outputs ${gen_dir}/${stem}.tltl ${gen_dir}/registry_${stem}.cc)
  list(APPEND registry_sources ${gen_dir}/registry_${stem}.cc)
endforeach()
add_custom_command(
  OUTPUT ${spec_outputs}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${gen_dir}
  COMMAND tltl_random_specs ${gen_dir} ${TLTL_DIFF_FILES} ${TLTL_DIFF_PER_FILE} 7
  DEPENDS tltl_random_specs
  COMMENT "Writing random specs for the differential test")

set(headers)
foreach(stem ${stems})
  add_custom_command(
    OUTPUT ${gen_dir}/${stem}.hpp
    COMMAND tltlc emit ${gen_dir}/${stem}.tltl -o ${gen_dir}/${stem}.hpp
    DEPENDS ${gen_dir}/${stem}.tltl tltlc
    COMMENT "tltlc emit ${stem}.tltl")
  list(APPEND headers ${gen_dir}/${stem}.hpp)
endforeach()

add_executable(tltl_differential_tests differential_test.cc ${registry_sources} ${headers})
target_include_directories(tltl_differential_tests PRIVATE ${gen_dir}
                                                           ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(tltl_differential_tests PRIVATE
                           TLTL_GENERATED_SPEC_DIR="${gen_dir}")
if(TLTL_SANITIZE)
  target_compile_definitions(tltl_differential_tests PRIVATE TLTL_DIFFERENTIAL_TRIALS=3)
endif()
target_link_libraries(tltl_differential_tests PRIVATE tltl_frontend GTest::gtest_main)
gtest_discover_tests(tltl_differential_tests DISCOVERY_TIMEOUT 60)
