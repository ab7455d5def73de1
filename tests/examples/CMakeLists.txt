# Tests of the paper's examples.
add_executable(tltl_examples_tests arm2d_test.cc)
target_link_libraries(tltl_examples_tests PRIVATE tltl_arm2d tltl_arm2d_specs GTest::gtest_main)
gtest_discover_tests(tltl_examples_tests DISCOVERY_TIMEOUT 60)

# The compiled arm specs against the reference interpreter on recorded rollouts.
add_executable(tltl_arm2d_interpreter_tests arm2d_interpreter_test.cc)
target_link_libraries(tltl_arm2d_interpreter_tests PRIVATE tltl_arm2d tltl_arm2d_specs
                                                           tltl_compiler GTest::gtest_main)
target_compile_definitions(tltl_arm2d_interpreter_tests PRIVATE
                           TLTL_ARM2D_DIR="${PROJECT_SOURCE_DIR}/examples/arm2d")
gtest_discover_tests(tltl_arm2d_interpreter_tests DISCOVERY_TIMEOUT 60)

# The comparison rewards of the 2-D arm study on constructed trajectories.
add_executable(tltl_rewards_tests rewards_test.cc)
target_link_libraries(tltl_rewards_tests PRIVATE tltl_arm2d_rewards tltl_arm2d_specs tltl_warnings
                                                 GTest::gtest_main)
gtest_discover_tests(tltl_rewards_tests DISCOVERY_TIMEOUT 60)
# The reward-comparison study in --quick mode: outputs written, TLTL learning improves.
add_test(NAME arm2d_study_quick
         COMMAND tltl_arm2d_study --quick --out ${CMAKE_CURRENT_BINARY_DIR}/study_quick)
set_tests_properties(arm2d_study_quick PROPERTIES TIMEOUT 120 LABELS example)

# The gradient learner of the 2-D arm: BPTT against finite differences, Adam, short runs.
add_executable(tltl_gradient_learner_tests gradient_learner_test.cc)
target_link_libraries(tltl_gradient_learner_tests PRIVATE tltl_arm2d_gradient tltl_arm2d_specs
                      tltl_warnings GTest::gtest_main)
gtest_discover_tests(tltl_gradient_learner_tests DISCOVERY_TIMEOUT 60)

# The toast-placing example (examples/toast); the interpreter comparison runs `tltlc eval`.
add_executable(tltl_toast_tests toast_test.cc)
target_link_libraries(tltl_toast_tests PRIVATE tltl_toast tltl_toast_specs tltl_warnings
                                               GTest::gtest_main)
target_compile_definitions(tltl_toast_tests PRIVATE TLTL_TLTLC="$<TARGET_FILE:tltlc>"
                           TLTL_TOAST_SPEC="${PROJECT_SOURCE_DIR}/examples/toast/toast.tltl")
add_dependencies(tltl_toast_tests tltlc)
gtest_discover_tests(tltl_toast_tests DISCOVERY_TIMEOUT 60)
# The toast trainer end to end: the paper's run (80 iterations x 10 samples, seed 1) learns
# the task with the TLTL reward (bad flags: the program tests below).
add_test(NAME toast_train_tltl
         COMMAND tltl_toast_train --reward tltl --csv ${CMAKE_CURRENT_BINARY_DIR}/toast_tltl.csv)
set_tests_properties(toast_train_tltl PROPERTIES PASS_REGULAR_EXPRESSION " (8|9|10)/10 succeed"
                                                 TIMEOUT 120 LABELS example)

# The example programs' command lines (issue 15, issue 17 findings 3, 14, 22): --help answers
# with the usage on stdout and exit 0; a bad flag, an infinite epsilon and huge counts are
# usage errors (exit 2) naming the flag, never an abort; an output path in a missing
# directory fails (exit 1) with a message before any training, leaving no file behind.
set(TLTL_RUN_PROGRAM ${CMAKE_CURRENT_SOURCE_DIR}/run_program.cmake)
function(tltl_program_test name rc)
  cmake_parse_arguments(P "" "STDOUT;STDERR;WORKDIR" "ARGS;FILES;NO_FILES" ${ARGN})
  string(JOIN "|" command ${P_ARGS})  # run_program.cmake splits it again
  set(defs "-DCOMMAND=${command}" -DEXPECT_RC=${rc})
  if(DEFINED P_STDOUT)
    list(APPEND defs "-DSTDOUT_REGEX=${P_STDOUT}")
  endif()
  if(DEFINED P_STDERR)
    list(APPEND defs "-DSTDERR_REGEX=${P_STDERR}")
  endif()
  # Each test runs in a scratch directory of its own (its check for left-over temporary
  # files must not see another test's, running beside it under ctest -j).
  if(NOT DEFINED P_WORKDIR)
    set(P_WORKDIR ${CMAKE_CURRENT_BINARY_DIR}/program_tests/${name})
  endif()
  string(JOIN "|" files ${P_FILES})
  string(JOIN "|" no_files ${P_NO_FILES})
  list(APPEND defs "-DWORKDIR=${P_WORKDIR}" "-DEXPECT_FILES=${files}"
       "-DEXPECT_NO_FILES=${no_files}")
  add_test(NAME ${name} COMMAND ${CMAKE_COMMAND} ${defs} -P ${TLTL_RUN_PROGRAM})
  set_tests_properties(${name} PROPERTIES LABELS example TIMEOUT 90)
endfunction()

set(tltl_programs tltl_arm2d_train tltl_arm2d_grad tltl_toast_train tltl_point_mass_demo
                  tltl_arm2d_study tltl_arm2d_cost)
foreach(program IN LISTS tltl_programs)
  tltl_program_test(${program}.help 0 ARGS $<TARGET_FILE:${program}> --help
                    STDOUT "Usage: ${program} .OPTIONS.")
  set(required)
  if(program STREQUAL "tltl_arm2d_study")
    set(required --out unused)
  endif()
  tltl_program_test(${program}.bad_flag 2
                    ARGS $<TARGET_FILE:${program}> ${required} --no-such-flag 1
                    STDERR "--no-such-flag")
endforeach()
# The same validation under the same names, the runtime's limits.
foreach(program tltl_arm2d_train tltl_arm2d_grad tltl_toast_train tltl_point_mass_demo)
  tltl_program_test(${program}.epsilon_inf 2 ARGS $<TARGET_FILE:${program}> --epsilon inf
                    STDERR "--epsilon: must be finite, got inf")
  tltl_program_test(${program}.epsilon_nan 2 ARGS $<TARGET_FILE:${program}> --epsilon nan
                    STDERR "--epsilon: must be finite, got nan")
  tltl_program_test(${program}.iterations_max 2
                    ARGS $<TARGET_FILE:${program}> --iterations 18446744073709551615
                    STDERR "--iterations: Value 18446744073709551615 not in range 1 to 10000000")
  tltl_program_test(${program}.iterations_1e11 2 ARGS $<TARGET_FILE:${program}> --iterations 1e11
                    STDERR "--iterations: Value 1e11 not in range 1 to 10000000")
  tltl_program_test(${program}.iterations_zero 2 ARGS $<TARGET_FILE:${program}> --iterations 0
                    STDERR "--iterations: Value 0 not in range 1 to 10000000")
  tltl_program_test(${program}.samples_one 2 ARGS $<TARGET_FILE:${program}> --samples 1
                    STDERR "--samples: Value 1 not in range 2 to 100000")
  tltl_program_test(${program}.threads_text 2 ARGS $<TARGET_FILE:${program}> --threads two
                    STDERR "--threads")
  tltl_program_test(${program}.csv_missing_dir 1
                    ARGS $<TARGET_FILE:${program}> --iterations 1 --csv missing/dir/log.csv
                    STDERR "cannot write missing/dir/log.csv: directory missing/dir does not exist"
                    WORKDIR ${CMAKE_CURRENT_BINARY_DIR}/programs/${program}.csv_missing_dir)
endforeach()
tltl_program_test(tltl_arm2d_study.jobs_zero 2 ARGS $<TARGET_FILE:tltl_arm2d_study> --out x --jobs 0
                  STDERR "--jobs: Value 0 not in range 1 to 256")
tltl_program_test(tltl_arm2d_study.quote_in_gnuplot 2
                  ARGS $<TARGET_FILE:tltl_arm2d_study> --out x "--gnuplot=a'b"
                  STDERR "--gnuplot: must not contain a single quote")
tltl_program_test(tltl_arm2d_study.grid_without_task 2
                  ARGS $<TARGET_FILE:tltl_arm2d_study> --out x --grid 0.1
                  STDERR "--grid needs --task 1 or --task 2")
tltl_program_test(tltl_arm2d_study.grid_bad_point 2
                  ARGS $<TARGET_FILE:tltl_arm2d_study> --out x --task 2 --grid 0.1:0.05,0.2
                  STDERR "--grid: task 2 takes c2:c3 per point, got '0.2'")
tltl_program_test(tltl_arm2d_study.grid_negative 2
                  ARGS $<TARGET_FILE:tltl_arm2d_study> --out x --task 1 --grid -0.5
                  STDERR "--grid: not a finite number >= 0: '-0.5'")
tltl_program_test(tltl_arm2d_study.no_out 2 ARGS $<TARGET_FILE:tltl_arm2d_study>
                  STDERR "--out is required")
tltl_program_test(tltl_toast_train.bad_reward 2 ARGS $<TARGET_FILE:tltl_toast_train> --reward nope
                  STDERR "--reward: nope not in")
tltl_program_test(tltl_arm2d_train.bad_task 2 ARGS $<TARGET_FILE:tltl_arm2d_train> --task 3
                  STDERR "--task: 3 not in")
# The exploration flags of the arm programs (examples/arm2d/exploration.h).
foreach(program tltl_arm2d_train tltl_arm2d_study tltl_arm2d_cost)
  set(required)
  if(program STREQUAL "tltl_arm2d_study")
    set(required --out unused)
  endif()
  tltl_program_test(${program}.noise_knots_zero 2
                    ARGS $<TARGET_FILE:${program}> ${required} --noise-knots 0
                    STDERR "--noise-knots: Value 0 not in range 1 to 100000")
  tltl_program_test(${program}.covariance_floor_negative 2
                    ARGS $<TARGET_FILE:${program}> ${required} --covariance-floor -1
                    STDERR "--covariance-floor: must be finite and > 0, got -1")
  tltl_program_test(${program}.gain_inf 2 ARGS $<TARGET_FILE:${program}> ${required} --gain inf
                    STDERR "--gain: must be finite and >= 0, got inf")
endforeach()
tltl_program_test(tltl_arm2d_train.noise_knots_beyond_horizon 1
                  ARGS $<TARGET_FILE:tltl_arm2d_train> --iterations 1 --noise-knots 201
                  STDERR "noise knot interval must be in .1, horizon 200., got 201")
tltl_program_test(tltl_arm2d_train.literal_task1 2 ARGS $<TARGET_FILE:tltl_arm2d_train> --literal
                  STDERR "--literal needs --task 2")
tltl_program_test(tltl_arm2d_cost.smoke 0
                  ARGS $<TARGET_FILE:tltl_arm2d_cost> --repeats 1 --samples 2
                  STDOUT "episodic REPS update: +[0-9.]+ ns per step")
# Issue 17, finding 3: --paths (and --trajectories) in a missing directory fail with a
# message, before training, and write nothing.
foreach(program tltl_arm2d_train tltl_arm2d_grad tltl_toast_train)
  tltl_program_test(${program}.paths_missing_dir 1
                    ARGS $<TARGET_FILE:${program}> --iterations 1 --samples 2 --csv log.csv
                         --paths missing/dir/p.txt
                    STDERR "cannot write missing/dir/p.txt: directory missing/dir does not exist"
                    WORKDIR ${CMAKE_CURRENT_BINARY_DIR}/programs/${program}.paths_missing_dir
                    NO_FILES log.csv)
  tltl_program_test(${program}.trajectories_missing_dir 1
                    ARGS $<TARGET_FILE:${program}> --iterations 1 --samples 2 --eval-runs 1
                         --csv log.csv --trajectories missing/dir
                    STDERR "cannot create directory missing/dir"
                    WORKDIR ${CMAKE_CURRENT_BINARY_DIR}/programs/${program}.trajectories_missing_dir)
  tltl_program_test(${program}.outputs_written 0
                    ARGS $<TARGET_FILE:${program}> --iterations 2 --samples 2 --eval-runs 2
                         --csv log.csv --paths paths.txt --trajectories eps
                    WORKDIR ${CMAKE_CURRENT_BINARY_DIR}/programs/${program}.outputs_written
                    FILES log.csv paths.txt eps/episode_0.csv eps/episode_1.csv
                          eps/robustness.csv)
endforeach()

# Issue 15: the episodes that RunPolicy wrote read back by `tltlc eval`, which gives the
# robustness the program computed (to 1e-12 relative: kernel against interpreter).
add_executable(tltl_approx_equal approx_equal.cc)
function(tltl_eval_episodes_test name spec formula episodes)
  add_test(NAME ${name}
           COMMAND ${CMAKE_COMMAND} "-DCOMMAND=${ARGN}" -DTLTLC=$<TARGET_FILE:tltlc>
                   -DAPPROX_EQUAL=$<TARGET_FILE:tltl_approx_equal>
                   -DSPEC=${spec} -DFORMULA=${formula} -DEPISODES=${episodes}
                   -DWORKDIR=${CMAKE_CURRENT_BINARY_DIR}/programs/${name}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/eval_episodes.cmake)
  set_tests_properties(${name} PROPERTIES LABELS example TIMEOUT 120)
endfunction()
tltl_eval_episodes_test(arm2d_train.episodes_eval ${PROJECT_SOURCE_DIR}/examples/arm2d/task1.tltl
                        phi1 3 $<TARGET_FILE:tltl_arm2d_train> --task 1 --iterations 5 --samples 6
                        --eval-runs 3 --csv log.csv)
tltl_eval_episodes_test(arm2d_grad.episodes_eval ${PROJECT_SOURCE_DIR}/examples/arm2d/task2.tltl
                        phi2 2 $<TARGET_FILE:tltl_arm2d_grad> --task 2 --iterations 2 --eval-runs 2
                        --csv log.csv)
tltl_eval_episodes_test(toast_train.episodes_eval ${PROJECT_SOURCE_DIR}/examples/toast/toast.tltl
                        phi 2 $<TARGET_FILE:tltl_toast_train> --iterations 2 --samples 4
                        --eval-runs 2 --csv log.csv)
