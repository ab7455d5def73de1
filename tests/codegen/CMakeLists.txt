# Code generator tests: the differential test (generated kernels against the reference
# interpreter, on >= 600 random formulas and an exhaustive set), the gradient test (gradient
# kernels against finite differences, smooth kernels against the exact ones and their bound),
# the golden headers under generated/ (byte for byte, and compiled with strict warnings by g++
# and clang++).
# 6 files of 100 random formulas: each spec flavor (random_specs.cc) at least once, and CI
# within its time (a registry compiles in about 20 s, 50 s under the sanitizers).
set(TLTL_DIFF_FILES 6)
set(TLTL_DIFF_PER_FILE 100)
set(stems exhaustive functions edges)
if(TLTL_SANITIZE)
  # Under the sanitizers (memory errors, not coverage) 100 random formulas, the exhaustive set,
  # the edge cases and the functions; the default build checks all 600 random formulas.
  set(TLTL_DIFF_FILES 1)
endif()
math(EXPR TLTL_DIFF_MIN_KERNELS "${TLTL_DIFF_FILES} * ${TLTL_DIFF_PER_FILE}")
set(gen_dir ${CMAKE_CURRENT_BINARY_DIR}/generated)

add_executable(tltl_random_specs random_specs.cc)
target_link_libraries(tltl_random_specs PRIVATE tltl_warnings)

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

# Every random spec's header compiles cleanly under strict warnings: all of them with g++ and
# a sample (the edge cases, the exhaustive set and one random file) with clang++. The
# warnings that matter here (unused parameters, shadowing, pedantic) come from the front end,
# so -fsyntax-only checks them quickly; the golden headers below are compiled at -O2 too. Not
# under the sanitizers (the same headers, and CI's time).
find_program(TLTL_GXX NAMES g++ g++-12)
find_program(TLTL_CLANGXX NAMES clang++ clang++-14)
if(NOT TLTL_SANITIZE)
  foreach(stem ${stems})
    set(tu ${CMAKE_CURRENT_BINARY_DIR}/strict/random_${stem}.cc)
    file(WRITE ${tu} "#include \"${gen_dir}/${stem}.hpp\"\nint main() { return 0; }\n")
    set(strict -std=c++17 -Wall -Wextra -Werror -pedantic -Wshadow -fsyntax-only ${tu})
    add_custom_target(tltl_random_header_${stem} ALL DEPENDS ${gen_dir}/${stem}.hpp)
    if(TLTL_GXX)
      add_test(NAME codegen.strict_gcc.random.${stem} COMMAND ${TLTL_GXX} ${strict})
    endif()
    if(TLTL_CLANGXX AND stem MATCHES "^(edges|exhaustive|random_0)$")
      add_test(NAME codegen.strict_clang.random.${stem} COMMAND ${TLTL_CLANGXX} ${strict})
    endif()
  endforeach()
endif()

# The registries (and so the generated kernels) are compiled once, into an object library
# that both the differential test and the gradient test link.
add_library(tltl_differential_kernels OBJECT ${registry_sources} ${headers})
target_include_directories(tltl_differential_kernels PRIVATE ${gen_dir} ${CMAKE_CURRENT_SOURCE_DIR})
# The generated sources are large and straight-line: no debug info and no optimization, so
# that the test builds in reasonable time (it checks values, not speed; -O0 compiles a
# registry about 5x faster than -O1). The kernels are compiled optimized by the golden
# headers' strict -O2 builds, the examples and the benchmarks.
set_source_files_properties(${registry_sources} PROPERTIES COMPILE_OPTIONS "-g0;-O0")

foreach(test differential gradient over_time)
  add_executable(tltl_${test}_tests ${test}_test.cc $<TARGET_OBJECTS:tltl_differential_kernels>)
  target_include_directories(tltl_${test}_tests PRIVATE ${gen_dir} ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(tltl_${test}_tests PRIVATE TLTL_GENERATED_SPEC_DIR="${gen_dir}"
                                                       TLTL_DIFF_MIN_KERNELS=${TLTL_DIFF_MIN_KERNELS})
  if(TLTL_SANITIZE)
    target_compile_definitions(tltl_${test}_tests PRIVATE TLTL_DIFFERENTIAL_TRIALS=3)
  endif()
  target_link_libraries(tltl_${test}_tests PRIVATE tltl_compiler GTest::gtest_main)
  gtest_discover_tests(tltl_${test}_tests DISCOVERY_TIMEOUT 60)
endforeach()

# Where the host runs FMA code, the kernels are built with it: then the batch kernels take the
# vector square root of detail::sqrt_lanes (AVX) and detail::lane_sqrt is the FMA-only version
# (docs/codegen.md); under the sanitizers they stay baseline x86-64 (SSE2 square roots, and
# lane_sqrt = std::sqrt), so both builds of CI run a different branch of the header.
include(CheckCXXSourceRuns)
set(CMAKE_REQUIRED_FLAGS -mfma)
check_cxx_source_runs("int main() { return __builtin_cpu_supports(\"fma\") ? 0 : 1; }"
                      TLTL_HOST_RUNS_FMA)
unset(CMAKE_REQUIRED_FLAGS)
if(TLTL_HOST_RUNS_FMA AND NOT TLTL_SANITIZE)
  target_compile_options(tltl_differential_kernels PRIVATE -mfma)
endif()

# Golden headers: generated/<path>.hpp is what `tltlc emit <path>.tltl` prints for every spec
# in examples/ and tests/golden/. Re-bless with TLTL_BLESS=1 ctest --preset default -L golden.
file(GLOB_RECURSE golden_specs CONFIGURE_DEPENDS RELATIVE ${PROJECT_SOURCE_DIR}
     ${PROJECT_SOURCE_DIR}/examples/*.tltl ${PROJECT_SOURCE_DIR}/tests/golden/*.tltl)
foreach(spec IN LISTS golden_specs)
  string(REGEX REPLACE "\\.tltl$" ".hpp" rel_header ${spec})
  string(REGEX REPLACE "[/.]" "_" test_name ${spec})
  set(golden ${PROJECT_SOURCE_DIR}/generated/${rel_header})
  tltl_golden_test(codegen.golden.${test_name} RC 0 STDOUT ${golden} ARGS emit ${spec})
  # Every golden header compiles cleanly under strict warnings with both compilers; GCC is
  # made to emit every inline function so that warnings of the optimizer show up too. Not
  # under the sanitizers: the same headers with the same compilers (and CI's time).
  if(TLTL_SANITIZE)
    continue()
  endif()
  set(tu ${CMAKE_CURRENT_BINARY_DIR}/strict/${test_name}.cc)
  file(WRITE ${tu} "#include \"${golden}\"\nint main() { return 0; }\n")
  set(strict -std=c++17 -Wall -Wextra -Werror -pedantic -Wshadow -O2 -c ${tu} -o /dev/null)
  if(TLTL_GXX)
    add_test(NAME codegen.strict_gcc.${test_name}
             COMMAND ${TLTL_GXX} ${strict} -fkeep-inline-functions)
  endif()
  if(TLTL_CLANGXX)
    add_test(NAME codegen.strict_clang.${test_name} COMMAND ${TLTL_CLANGXX} ${strict})
  endif()
  # With FMA the batch kernels use the other detail::lane_sqrt (compile only).
  if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
    if(TLTL_GXX)
      add_test(NAME codegen.strict_gcc_fma.${test_name}
               COMMAND ${TLTL_GXX} ${strict} -mfma -mavx512f -fkeep-inline-functions)
    endif()
    if(TLTL_CLANGXX)
      add_test(NAME codegen.strict_clang_fma.${test_name} COMMAND ${TLTL_CLANGXX} ${strict} -mfma)
    endif()
  endif()
endforeach()

# Under -ffast-math, -Ofast or -ffinite-math-only the NaN tests would compile away: every
# header refuses with #error, under both compilers.
set(fast_tu ${CMAKE_CURRENT_BINARY_DIR}/strict/fast_math.cc)
file(WRITE ${fast_tu} "#include \"${PROJECT_SOURCE_DIR}/generated/examples/arm2d/task1.hpp\"\nint main() {}\n")
foreach(flag -ffast-math -Ofast -ffinite-math-only)
  foreach(compiler gcc clang)
    set(exe ${TLTL_GXX})
    if(compiler STREQUAL clang)
      set(exe ${TLTL_CLANGXX})
    endif()
    if(exe)
      add_test(NAME codegen.refuses${flag}.${compiler}
               COMMAND ${exe} -std=c++17 ${flag} -fsyntax-only ${fast_tu})
      set_tests_properties(codegen.refuses${flag}.${compiler} PROPERTIES
                           PASS_REGULAR_EXPRESSION "tltl kernels need IEEE NaNs")
    endif()
  endforeach()
endforeach()

# Two specs with one namespace in one translation unit: a compile error naming both.
add_test(NAME codegen.same_namespace_refused
         COMMAND ${CMAKE_COMMAND} -DTLTLC=$<TARGET_FILE:tltlc> -DCXX=${CMAKE_CXX_COMPILER}
                 -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DSCRATCH=${CMAKE_CURRENT_BINARY_DIR}/same_ns
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/same_namespace.cmake)

# The generated API through tltl_add_specs, as a user builds it.
tltl_add_specs(tltl_test_specs
  SPECS ${PROJECT_SOURCE_DIR}/examples/arm2d/task1.tltl ${PROJECT_SOURCE_DIR}/examples/arm2d/task2.tltl
        ${PROJECT_SOURCE_DIR}/tests/golden/truncated.tltl ${PROJECT_SOURCE_DIR}/tests/golden/long_window.tltl)
add_executable(tltl_kernel_api_tests kernel_api_test.cc kernel_api_other.cc)
target_link_libraries(tltl_kernel_api_tests PRIVATE tltl_test_specs GTest::gtest_main)
gtest_discover_tests(tltl_kernel_api_tests DISCOVERY_TIMEOUT 60)
if(TLTL_HOST_RUNS_FMA)
  # Built for this host (AVX-512 where it has it), so the batch kernels' widest branch runs.
  add_executable(tltl_lane_sqrt_tests lane_sqrt_test.cc)
  target_compile_options(tltl_lane_sqrt_tests PRIVATE -march=native -mfma)
  target_link_libraries(tltl_lane_sqrt_tests PRIVATE tltl_test_specs GTest::gtest_main)
  gtest_discover_tests(tltl_lane_sqrt_tests DISCOVERY_TIMEOUT 60)
endif()

# Huge time bounds (issue 17: 7): every kernel kind of huge_bounds.tltl on a few steps against
# the interpreter, under a 1 GB address-space limit (not under the sanitizers, which reserve
# more than that; there the test checks the work sizes and values without the limit).
tltl_add_specs(tltl_huge_bounds_specs SPECS ${CMAKE_CURRENT_SOURCE_DIR}/huge_bounds.tltl)
add_executable(tltl_huge_bounds_tests huge_bounds_test.cc)
target_compile_definitions(tltl_huge_bounds_tests PRIVATE
                           TLTL_HUGE_BOUNDS_SPEC="${CMAKE_CURRENT_SOURCE_DIR}/huge_bounds.tltl")
target_link_libraries(tltl_huge_bounds_tests PRIVATE tltl_huge_bounds_specs tltl_compiler
                                                     GTest::gtest_main)
if(TLTL_SANITIZE)
  add_test(NAME codegen.huge_bounds COMMAND tltl_huge_bounds_tests)
else()
  add_test(NAME codegen.huge_bounds
           COMMAND sh -c "ulimit -v 1000000 && exec \"$0\"" $<TARGET_FILE:tltl_huge_bounds_tests>)
endif()
set_tests_properties(codegen.huge_bounds PROPERTIES TIMEOUT 120)

# Wide vectors (issue 17: 13): norm of a 65536-component state, dist and dot with a constant
# vector; the header's size, its -O2 compile, and every kernel kind against the interpreter.
add_test(NAME codegen.wide_vector
         COMMAND ${CMAKE_COMMAND} -DTLTLC=$<TARGET_FILE:tltlc> -DCXX=${CMAKE_CXX_COMPILER}
                 -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DSCRATCH=${CMAKE_CURRENT_BINARY_DIR}/wide_vector
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/wide_vector.cmake)
set_tests_properties(codegen.wide_vector PROPERTIES TIMEOUT 300)
# clang++ vectorizes every lane loop of the benchmark specs' batch kernels (issue 16, item 3):
# for AVX2 its loop vectorizer, for AVX-512 (x86-64-v4) its SLP vectorizer after the full
# unrolling; no gathers either way. Compiled only, so the host's CPU does not matter.
if(TLTL_CLANGXX AND NOT TLTL_SANITIZE)
  set(lane_loop_specs ${PROJECT_SOURCE_DIR}/examples/arm2d/task1.tltl
      ${PROJECT_SOURCE_DIR}/examples/arm2d/task2.tltl ${CMAKE_CURRENT_SOURCE_DIR}/goal_sequence.tltl
      ${PROJECT_SOURCE_DIR}/tests/bench/codegen/cliffs.tltl
      ${PROJECT_SOURCE_DIR}/tests/bench/codegen/horizon.tltl
      ${PROJECT_SOURCE_DIR}/tests/bench/codegen/margins_task1.tltl
      ${PROJECT_SOURCE_DIR}/tests/bench/codegen/margins_task2.tltl
      ${PROJECT_SOURCE_DIR}/tests/bench/codegen/margins_goals.tltl
      ${PROJECT_SOURCE_DIR}/tests/golden/boolean.tltl ${PROJECT_SOURCE_DIR}/tests/golden/bounded.tltl)
  foreach(target avx2 v4)
    set(flags "-O3;-mavx2;-mfma")
    set(expect vectorized)
    if(target STREQUAL "v4")
      set(flags "-O3;-march=x86-64-v4")
      set(expect unrolled)
    endif()
    add_test(NAME codegen.clang_lane_loops_vectorize.${target}
             COMMAND ${CMAKE_COMMAND} -DTLTLC=$<TARGET_FILE:tltlc> -DCXX=${TLTL_CLANGXX}
                     "-DFLAGS=${flags}" -DEXPECT=${expect} "-DSPECS=${lane_loop_specs}"
                     -DSCRATCH=${CMAKE_CURRENT_BINARY_DIR}/lane_loops/${target}
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/lane_loops_vectorize.cmake)
    set_tests_properties(codegen.clang_lane_loops_vectorize.${target} PROPERTIES TIMEOUT 300)
  endforeach()
endif()
# Batch and single kernels bit for bit under each compiler's default floating-point flags
# (issue 16: g++ contracts products into sums with -ffp-contract=fast): the arm tasks, the
# three-goal sequence and the random formulas over every function, at -O2, -O3 and
# -O3 -march=native, with g++ and clang++.
# Without -march=native (baseline x86-64, no FMA instructions) nothing can be contracted, so
# those runs check only the small specs. The random formulas are checked up to 200 steps: a `U`
# or `T` with temporal operands on both sides is cubic in n, and 500 steps took 70 s to run.
set(batch_bits_specs ${PROJECT_SOURCE_DIR}/examples/arm2d/task1.tltl
    ${PROJECT_SOURCE_DIR}/examples/arm2d/task2.tltl ${CMAKE_CURRENT_SOURCE_DIR}/goal_sequence.tltl)
if(NOT TLTL_SANITIZE)
  foreach(cxx gcc clang)
    set(compiler ${TLTL_GXX})
    if(cxx STREQUAL "clang")
      set(compiler ${TLTL_CLANGXX})
    endif()
    if(NOT compiler)
      continue()
    endif()
    foreach(flags "-O2" "-O3" "-O3;-march=native")
      string(REPLACE ";" "_" flag_name "${flags}")
      string(REGEX REPLACE "[-=]" "" flag_name "${flag_name}")
      set(name codegen.batch_bits.${cxx}.${flag_name})
      set(short_specs "")
      if(flag_name MATCHES "native")
        set(short_specs ${gen_dir}/functions.tltl)
      endif()
      add_test(NAME ${name}
               COMMAND ${CMAKE_COMMAND} -DTLTLC=$<TARGET_FILE:tltlc> -DCXX=${compiler}
                       "-DFLAGS=${flags}" "-DSPECS=${batch_bits_specs}"
                       "-DSHORT_SPECS=${short_specs}"
                       -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                       -DSCRATCH=${CMAKE_CURRENT_BINARY_DIR}/batch_bits/${cxx}_${flag_name}
                       -P ${CMAKE_CURRENT_SOURCE_DIR}/batch_bits.cmake)
      set_tests_properties(${name} PROPERTIES TIMEOUT 500)
    endforeach()
  endforeach()
endif()
# The spec constants of generated headers equal the model's values, bit for bit (issue 15).
tltl_add_specs(tltl_constants_specs
  SPECS ${PROJECT_SOURCE_DIR}/tests/golden/constants.tltl
        ${PROJECT_SOURCE_DIR}/examples/toast/toast.tltl)
add_executable(tltl_constants_tests constants_test.cc)
target_link_libraries(tltl_constants_tests PRIVATE tltl_test_specs tltl_constants_specs
                      tltl_compiler GTest::gtest_main tltl_warnings)
target_compile_definitions(tltl_constants_tests PRIVATE TLTL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(tltl_constants_tests DISCOVERY_TIMEOUT 60)
