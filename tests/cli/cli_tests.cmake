# End-to-end tests of the tltlc command line: exit status, stdout and stderr are goldens in
# tests/cli (see tests/compiler/CMakeLists.txt for tltl_golden_test and how to re-bless).
set(cli ${TLTL_TESTS_DIR}/cli)
set(d tests/cli)

tltl_golden_test(cli.check_task1 RC 0 STDOUT ${cli}/check_task1.stdout
                 ARGS check examples/arm2d/task1.tltl)
tltl_golden_test(cli.check_task2 RC 0 STDOUT ${cli}/check_task2.stdout
                 ARGS check examples/arm2d/task2.tltl)
tltl_golden_test(cli.eval_paper_example RC 0 STDOUT ${cli}/eval_paper_example.stdout
                 ARGS eval ${d}/paper_example.tltl ${d}/paper_example.csv)
tltl_golden_test(cli.eval_one_formula RC 0 STDOUT ${cli}/eval_one_formula.stdout
                 ARGS eval ${d}/paper_example.tltl ${d}/with_header.csv --formula phi)
tltl_golden_test(cli.eval_vector_layout RC 0 STDOUT ${cli}/eval_vector_layout.stdout
                 ARGS eval ${d}/vector_spec.tltl ${d}/vector_ok.csv)
tltl_golden_test(cli.eval_unknown_formula RC 1 STDERR ${cli}/eval_unknown_formula.stderr
                 ARGS eval ${d}/paper_example.tltl ${d}/paper_example.csv --formula nope)
foreach(bad bad_columns bad_number bad_nan bad_inf empty header_only bad_header empty_cell
            bad_first_row bad_first_row_hex)
  tltl_golden_test(cli.csv_${bad} RC 1 STDERR ${cli}/csv_${bad}.stderr
                   ARGS eval ${d}/vector_spec.tltl ${d}/${bad}.csv)
endforeach()
# A UTF-8 byte-order mark before the header is skipped (issue 17: 17).
tltl_golden_test(cli.csv_byte_order_mark RC 0 STDOUT ${cli}/eval_vector_layout.stdout
                 ARGS eval ${d}/vector_spec.tltl ${d}/bom.csv)
tltl_golden_test(cli.missing_spec RC 1 STDERR ${cli}/missing_spec.stderr
                 ARGS check ${d}/does_not_exist.tltl)
tltl_golden_test(cli.missing_csv RC 1 STDERR ${cli}/missing_csv.stderr
                 ARGS eval ${d}/paper_example.tltl ${d}/does_not_exist.csv)
tltl_golden_test(cli.no_subcommand RC 2 STDOUT IGNORE STDERR IGNORE ARGS)
tltl_golden_test(cli.eval_missing_argument RC 2 STDOUT IGNORE STDERR IGNORE
                 ARGS eval ${d}/paper_example.tltl)
tltl_golden_test(cli.eval_spec_with_errors RC 1 STDERR ${cli}/eval_spec_with_errors.stderr
                 ARGS eval tests/diagnostics/sema_unknown_name.tltl ${d}/paper_example.csv)

# emit: the shorthand `tltlc SPEC` prints the same header as `tltlc emit SPEC`.
tltl_golden_test(cli.emit_shorthand RC 0 STDOUT ${PROJECT_SOURCE_DIR}/generated/examples/arm2d/task1.hpp
                 ARGS examples/arm2d/task1.tltl)
tltl_golden_test(cli.emit_bad_namespace RC 2 STDERR ${cli}/emit_bad_namespace.stderr
                 ARGS emit examples/arm2d/task1.tltl --namespace 1bad)
tltl_golden_test(cli.emit_spec_with_errors RC 1 STDERR ${cli}/emit_spec_with_errors.stderr
                 ARGS emit tests/diagnostics/sema_recursive.tltl)
tltl_golden_test(cli.emit_namespace RC 0 STDOUT ${cli}/emit_namespace.stdout
                 ARGS emit ${d}/paper_example.tltl --namespace robot::tasks)
# --kernels exact: the short header of exact and batch kernels; a wrong choice is a usage error.
tltl_golden_test(cli.emit_kernels_exact RC 0 STDOUT ${cli}/emit_kernels_exact.stdout
                 ARGS emit ${d}/paper_example.tltl --kernels exact)
tltl_golden_test(cli.emit_kernels_bad RC 2 STDERR ${cli}/emit_kernels_bad.stderr
                 ARGS emit ${d}/paper_example.tltl --kernels fast)

# The interpreter refuses trajectories it would take minutes on (instead of hanging).
tltl_golden_test(cli.eval_too_long RC 1 STDERR ${cli}/eval_too_long.stderr
                 ARGS eval ${d}/nested_until.tltl ${d}/long.csv)

# tltlc never loses a file (issue 17: 1, 2, 9, 10): see output_file_cases.cmake.
foreach(case same_as_input cut_short directory pipe_output unchanged)
  add_test(NAME cli.files_${case}
           COMMAND ${CMAKE_COMMAND} -DTLTLC=$<TARGET_FILE:tltlc>
                   -DSPEC=${cli}/paper_example.tltl
                   -DSCRATCH=${CMAKE_CURRENT_BINARY_DIR}/files_${case} -DCASE=${case}
                   -P ${cli}/output_file_cases.cmake)
endforeach()

# The command line itself (22): --version, a mistyped subcommand, reserved namespaces.
tltl_golden_test(cli.version RC 0 STDOUT ${cli}/version.stdout ARGS --version)
tltl_golden_test(cli.unknown_subcommand RC 2 STDERR ${cli}/unknown_subcommand.stderr
                 ARGS chek ${d}/paper_example.tltl)
tltl_golden_test(cli.subcommand_help RC 0 STDOUT IGNORE ARGS emit --help)
set(reserved_namespaces _Foo a__b std std::x)
foreach(i RANGE 3)
  list(GET reserved_namespaces ${i} ns)
  tltl_golden_test(cli.emit_reserved_namespace_${i} RC 2
                   STDERR ${cli}/emit_reserved_namespace_${i}.stderr
                   ARGS emit ${d}/paper_example.tltl --namespace ${ns})
endforeach()
# Left-nested U costs ~n^4 (it was estimated n^3 and ran for hours) (issue 17: 12).
tltl_golden_test(cli.eval_too_long_nested_left RC 1 STDERR ${cli}/eval_too_long_nested_left.stderr
                 ARGS eval ${d}/nested_until_left.tltl ${d}/long.csv)
# 3000 formulas on 255 steps fit in well under 1 GB (the dense memo took 3.4 GB) (issue 17: 11).
if(NOT TLTL_SANITIZE)
  add_test(NAME cli.eval_memory_linear
           COMMAND ${CMAKE_COMMAND} -DTLTLC=$<TARGET_FILE:tltlc>
                   -DSCRATCH=${CMAKE_CURRENT_BINARY_DIR}/eval_memory_linear
                   -P ${cli}/eval_memory_linear.cmake)
endif()
tltl_golden_test(cli.help RC 0 STDOUT IGNORE ARGS --help)

# Robustness over time and explanations (docs/language.md, "The command line").
tltl_golden_test(cli.eval_signal RC 0 STDOUT ${cli}/eval_signal.stdout
                 ARGS eval ${d}/over_time.tltl ${d}/over_time.csv --signal)
tltl_golden_test(cli.eval_prefix RC 0 STDOUT ${cli}/eval_prefix.stdout
                 ARGS eval ${d}/over_time.tltl ${d}/over_time.csv --prefix --formula holds)
tltl_golden_test(cli.eval_explain RC 0 STDOUT ${cli}/eval_explain.stdout
                 ARGS eval ${d}/over_time.tltl ${d}/over_time.csv --explain)
foreach(format csv json)
  tltl_golden_test(cli.eval_explain_${format} RC 0 STDOUT ${cli}/eval_explain_${format}.stdout
                   ARGS eval ${d}/over_time.tltl ${d}/over_time.csv --explain --format ${format})
endforeach()
tltl_golden_test(cli.eval_signal_explain RC 2 STDERR ${cli}/eval_signal_explain.stderr
                 ARGS eval ${d}/over_time.tltl ${d}/over_time.csv --signal --explain)
# Trajectory inputs (issue 15): header columns picked by name (others ignored with a note),
# episodes, standard input, and NumPy .npy files.
tltl_golden_test(cli.eval_extra_columns RC 0 STDOUT ${cli}/eval_vector_layout.stdout
                 STDERR ${cli}/eval_extra_columns.stderr
                 ARGS eval ${d}/vector_spec.tltl ${d}/extra_columns.csv)
tltl_golden_test(cli.eval_missing_column RC 1 STDERR ${cli}/eval_missing_column.stderr
                 ARGS eval ${d}/vector_spec.tltl ${d}/missing_column.csv)
tltl_golden_test(cli.eval_episodes RC 0 STDOUT ${cli}/eval_episodes.stdout
                 ARGS eval ${d}/vector_spec.tltl ${d}/episodes.csv)
tltl_golden_test(cli.eval_episodes_one_formula RC 0 STDOUT ${cli}/eval_episodes_one_formula.stdout
                 ARGS eval ${d}/vector_spec.tltl ${d}/episodes.csv --formula hold)
tltl_golden_test(cli.eval_episodes_repeated RC 1 STDERR ${cli}/eval_episodes_repeated.stderr
                 ARGS eval ${d}/vector_spec.tltl ${d}/episodes_repeated.csv)
tltl_golden_test(cli.eval_stdin RC 0 STDOUT ${cli}/eval_vector_layout.stdout
                 STDIN ${cli}/vector_ok.csv ARGS eval ${d}/vector_spec.tltl -)
tltl_golden_test(cli.eval_stdin_error RC 1 STDERR ${cli}/eval_stdin_error.stderr
                 STDIN ${cli}/bad_number.csv ARGS eval ${d}/vector_spec.tltl -)
tltl_golden_test(cli.eval_npy RC 0 STDOUT ${cli}/eval_vector_layout.stdout
                 ARGS eval ${d}/vector_spec.tltl ${d}/npy/vector_ok.npy)
tltl_golden_test(cli.eval_npy_f4_big_fortran RC 0 STDOUT ${cli}/eval_vector_layout.stdout
                 ARGS eval ${d}/vector_spec.tltl ${d}/npy/vector_ok_f4_big_fortran.npy)
tltl_golden_test(cli.eval_npy_stdin RC 0 STDOUT ${cli}/eval_vector_layout.stdout
                 STDIN ${cli}/npy/vector_ok.npy ARGS eval ${d}/vector_spec.tltl -)
foreach(bad bad_dtype bad_1d bad_width bad_nan truncated)
  tltl_golden_test(cli.npy_${bad} RC 1 STDERR ${cli}/npy_${bad}.stderr
                   ARGS eval ${d}/vector_spec.tltl ${d}/npy/${bad}.npy)
endforeach()
# A .npy name on a file that is not one: the magic is named.
tltl_golden_test(cli.npy_not_npy RC 1 STDERR ${cli}/npy_not_npy.stderr
                 ARGS eval ${d}/vector_spec.tltl ${d}/npy/not_npy.npy)

# tltlc plot (issue 15): the gnuplot scripts of the example specs (goldens), usage errors,
# and pictures through gnuplot (plot_cases.cmake).
tltl_golden_test(cli.plot_task1_script RC 0 STDOUT ${cli}/plot_task1.gp
                 ARGS plot examples/arm2d/task1.tltl examples/arm2d/task1_sample.csv
                      --x ee[0] --y ee[1] --script -)
tltl_golden_test(cli.plot_task2_script RC 0 STDOUT ${cli}/plot_task2.gp
                 ARGS plot examples/arm2d/task2.tltl examples/arm2d/task1_sample.csv
                      --x ee[0] --y ee[1] --script -)
# The toast scene from above (boxes: the toaster, the slot) and from the side (the table).
tltl_golden_test(cli.plot_toast_script RC 0 STDOUT ${cli}/plot_toast.gp
                 STDERR ${cli}/plot_toast.stderr
                 ARGS plot examples/toast/toast.tltl ${d}/toast_sample.csv
                      --x ee[0] --y ee[1] --script -)
tltl_golden_test(cli.plot_toast_side_script RC 0 STDOUT ${cli}/plot_toast_side.gp
                 STDERR ${cli}/plot_toast.stderr
                 ARGS plot examples/toast/toast.tltl ${d}/toast_sample.csv
                      --x ee[0] --y ee[2] --script -)
# No trajectory: the regions only.
tltl_golden_test(cli.plot_regions_only_script RC 0 STDOUT ${cli}/plot_task2_regions.gp
                 ARGS plot examples/arm2d/task2.tltl --x ee[0] --y ee[1] --script -)
# Several episodes, from standard input.
tltl_golden_test(cli.plot_episodes_script RC 0 STDOUT ${cli}/plot_episodes.gp
                 STDIN ${cli}/episodes.csv
                 ARGS plot ${d}/vector_spec.tltl - --x q[0] --y q[1] --script -)
tltl_golden_test(cli.plot_no_output RC 2 STDERR ${cli}/plot_no_output.stderr
                 ARGS plot examples/arm2d/task1.tltl examples/arm2d/task1_sample.csv
                      --x ee[0] --y ee[1])
tltl_golden_test(cli.plot_bad_extension RC 2 STDERR ${cli}/plot_bad_extension.stderr
                 ARGS plot examples/arm2d/task1.tltl examples/arm2d/task1_sample.csv
                      --x ee[0] --y ee[1] -o out.jpg)
tltl_golden_test(cli.plot_output_is_input RC 2 STDERR ${cli}/plot_output_is_input.stderr
                 ARGS plot examples/arm2d/task1.tltl examples/arm2d/task1_sample.csv
                      --x ee[0] --y ee[1] --script examples/arm2d/task1_sample.csv)
tltl_golden_test(cli.plot_unknown_component RC 1 STDERR ${cli}/plot_unknown_component.stderr
                 ARGS plot examples/arm2d/task1.tltl examples/arm2d/task1_sample.csv
                      --x ee[0] --y ee[2] --script -)
tltl_golden_test(cli.plot_same_component RC 1 STDERR ${cli}/plot_same_component.stderr
                 ARGS plot examples/arm2d/task1.tltl examples/arm2d/task1_sample.csv
                      --x ee[0] --y ee[0] --script -)
tltl_golden_test(cli.plot_missing_axis RC 2 STDOUT IGNORE STDERR IGNORE
                 ARGS plot examples/arm2d/task1.tltl examples/arm2d/task1_sample.csv --x ee[0])
foreach(case png svg regions_only no_gnuplot gnuplot_fails)
  add_test(NAME cli.plot_${case}
           COMMAND ${CMAKE_COMMAND} -DTLTLC=$<TARGET_FILE:tltlc> -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                   -DSCRATCH=${CMAKE_CURRENT_BINARY_DIR}/plot_${case} -DCASE=${case}
                   -P ${cli}/plot_cases.cmake)
endforeach()
# Episodes: an `episode` column in the signal's CSV, an "episode" key in the explanations.
tltl_golden_test(cli.eval_signal_episodes RC 0 STDOUT ${cli}/eval_signal_episodes.stdout
                 ARGS eval ${d}/over_time.tltl ${d}/over_time_episodes.csv --signal)
tltl_golden_test(cli.eval_explain_episodes RC 0 STDOUT ${cli}/eval_explain_episodes.stdout
                 ARGS eval ${d}/over_time.tltl ${d}/over_time_episodes.csv --explain --format json)

# Boolean fields: 0/1 columns; another value is a row error naming the column.
tltl_golden_test(cli.eval_bool RC 0 STDOUT ${cli}/eval_bool.stdout
                 ARGS eval ${d}/gripper.tltl ${d}/gripper_ok.csv)
tltl_golden_test(cli.eval_bool_explain RC 0 STDOUT ${cli}/eval_bool_explain.stdout
                 ARGS eval ${d}/gripper.tltl ${d}/gripper_ok.csv --explain)
tltl_golden_test(cli.csv_bad_bool RC 1 STDERR ${cli}/csv_bad_bool.stderr
                 ARGS eval ${d}/gripper.tltl ${d}/bad_bool.csv)
tltl_golden_test(cli.check_bool RC 0 STDOUT ${cli}/check_bool.stdout
                 ARGS check ${d}/gripper.tltl)
