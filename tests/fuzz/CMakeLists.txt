# Fuzzing of the tltlc front end (see README.md). Always: tltl_fuzz_replay, a standalone
# driver that runs the seed corpus and a bounded, seeded mutation loop (ctest fuzz_replay).
# With TLTL_LIBFUZZER=ON (clang): tltl_fuzz_frontend, the libFuzzer binary, and the ctest
# fuzz_frontend_libfuzzer, which runs it for a bounded number of runs over the corpus.
set(TLTL_FUZZ_CORPUS ${CMAKE_CURRENT_SOURCE_DIR}/corpus)
set(TLTL_FUZZ_DICT ${CMAKE_CURRENT_SOURCE_DIR}/dict)

# Sanitizer builds run the front end about three times slower: fewer mutants keep the ctest
# at about half a minute there too.
if(TLTL_SANITIZE)
  set(tltl_fuzz_default_iterations 4000)
else()
  set(tltl_fuzz_default_iterations 10000)
endif()
set(TLTL_FUZZ_REPLAY_ITERATIONS ${tltl_fuzz_default_iterations} CACHE STRING
    "Mutants the fuzz_replay test runs after the corpus")
set(TLTL_FUZZ_REPLAY_SEED 20240611 CACHE STRING "Seed of the fuzz_replay mutation loop")
# An input that takes more than 1 s in a release build is a hang. Debug and sanitizer builds
# run the front end about three times slower, so they allow 4 s.
if(TLTL_SANITIZE OR CMAKE_BUILD_TYPE STREQUAL "Debug")
  set(tltl_fuzz_default_max_seconds 4)
else()
  set(tltl_fuzz_default_max_seconds 1)
endif()
set(TLTL_FUZZ_MAX_SECONDS ${tltl_fuzz_default_max_seconds} CACHE STRING
    "An input that takes longer than this in fuzz_replay is a hang (inputs take milliseconds)")
set(TLTL_FUZZ_LIBFUZZER_RUNS 20000 CACHE STRING
    "Runs of the fuzz_frontend_libfuzzer test")

# ---- the replay driver: any compiler -----------------------------------------------------
add_executable(tltl_fuzz_replay fuzz_replay.cc fuzz_frontend.cc)
target_link_libraries(tltl_fuzz_replay PRIVATE tltl_compiler tltl_warnings)

add_test(NAME fuzz_replay
         COMMAND tltl_fuzz_replay --seed=${TLTL_FUZZ_REPLAY_SEED}
                 --iterations=${TLTL_FUZZ_REPLAY_ITERATIONS} --max-len=2048
                 --dict=${TLTL_FUZZ_DICT} --max-seconds=${TLTL_FUZZ_MAX_SECONDS}
                 --artifact-prefix=${CMAKE_CURRENT_BINARY_DIR}/ ${TLTL_FUZZ_CORPUS})
set_tests_properties(fuzz_replay PROPERTIES LABELS fuzz TIMEOUT 600)

# ---- the libFuzzer binary: clang only -----------------------------------------------------
if(TLTL_LIBFUZZER)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "TLTL_LIBFUZZER needs clang (CMAKE_CXX_COMPILER=clang++), not "
                        "${CMAKE_CXX_COMPILER_ID}")
  endif()

  # A copy of the compiler's model, front end and tools (the interpreter, the CSV reader)
  # built with coverage instrumentation, so that libFuzzer sees the edges inside the compiler
  # and not only in the target: the layers' sources, read from their targets so that they
  # stay in step.
  set(tltl_fuzzcov_sources)
  foreach(layer tltl_model tltl_frontend tltl_tools)
    get_target_property(layer_dir ${layer} SOURCE_DIR)
    get_target_property(layer_sources ${layer} SOURCES)
    foreach(source IN LISTS layer_sources)
      if(NOT IS_ABSOLUTE ${source})
        set(source ${layer_dir}/${source})
      endif()
      list(APPEND tltl_fuzzcov_sources ${source})
    endforeach()
  endforeach()
  add_library(tltl_frontend_fuzzcov STATIC ${tltl_fuzzcov_sources})
  get_target_property(model_includes tltl_model INCLUDE_DIRECTORIES)
  target_include_directories(tltl_frontend_fuzzcov PUBLIC ${model_includes})
  target_link_libraries(tltl_frontend_fuzzcov PUBLIC fmt::fmt)
  # -O1 even in Debug builds (the fuzz preset): unoptimized, instrumented standard-library
  # code makes libFuzzer several times slower, and -O1 -g still gives exact stacks.
  set(tltl_fuzz_opt $<$<CONFIG:Debug>:-O1>)
  target_compile_options(tltl_frontend_fuzzcov PRIVATE -fsanitize=fuzzer-no-link ${tltl_fuzz_opt})

  add_executable(tltl_fuzz_frontend fuzz_frontend.cc)
  target_compile_options(tltl_fuzz_frontend PRIVATE -fsanitize=fuzzer ${tltl_fuzz_opt})
  target_link_options(tltl_fuzz_frontend PRIVATE -fsanitize=fuzzer)
  target_link_libraries(tltl_fuzz_frontend PRIVATE tltl_frontend_fuzzcov tltl_warnings)

  # The run works on a fresh copy of the corpus in the build dir (libFuzzer adds the inputs
  # it finds to its first corpus directory); crash files go to the build dir too.
  add_test(NAME fuzz_frontend_libfuzzer
           COMMAND ${CMAKE_COMMAND}
                   -DFUZZER=$<TARGET_FILE:tltl_fuzz_frontend>
                   -DCORPUS=${TLTL_FUZZ_CORPUS}
                   -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/libfuzzer
                   -DDICT=${TLTL_FUZZ_DICT}
                   -DRUNS=${TLTL_FUZZ_LIBFUZZER_RUNS}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/run_libfuzzer.cmake)
  set_tests_properties(fuzz_frontend_libfuzzer PROPERTIES LABELS fuzz TIMEOUT 900)
endif()
