# The tltlc compiler, in layers that depend only downward (the build enforces it: each
# library links only the layers below it):
#   tltl_model     the checked spec (state layout, DAGs, atoms), intervals, normalization,
#                  reading a whole file
#   tltl_frontend  lexer, parser, sema: source text to a model, with diagnostics
#   tltl_backend   lowering, names table, recurrence emitter and printers: a model to C++
#   tltl_tools     the reference interpreter and its cost estimate, the trajectory readers
#                  (CSV, .npy, standard input), `tltlc plot` (regions, gnuplot script, running
#                  gnuplot), and writing output files safely (temporary + rename)
#   tltlc          the command line, on all of them
# tltl_compiler is all four, for tests and the Python module.
add_library(tltl_model STATIC
  cpp_identifiers.cc
  diagnostics.cc
  horizon.cc
  interval.cc
  model.cc
  normalize.cc
  read_file.cc
)
target_include_directories(tltl_model PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tltl_model PUBLIC fmt::fmt PRIVATE tltl_warnings)

add_library(tltl_frontend STATIC
  ast.cc
  frontend.cc
  infinity_check.cc
  lexer.cc
  parser.cc
  sema.cc
  summary.cc
)
target_link_libraries(tltl_frontend PUBLIC tltl_model PRIVATE tltl_warnings)

# The helpers of the generated headers are real source files (compiler/helpers/), embedded
# into the back end at build time.
set(helper_files ${CMAKE_CURRENT_SOURCE_DIR}/helpers/minmax.h
                 ${CMAKE_CURRENT_SOURCE_DIR}/helpers/sqrt.h
                 ${CMAKE_CURRENT_SOURCE_DIR}/helpers/fma.h
                 ${CMAKE_CURRENT_SOURCE_DIR}/helpers/generic.h)
set(embedded ${CMAKE_CURRENT_BINARY_DIR}/embedded_helpers.cc)
add_custom_command(
  OUTPUT ${embedded}
  COMMAND ${CMAKE_COMMAND} -DHELPER_DIR=${CMAKE_CURRENT_SOURCE_DIR}/helpers
          -DHELPER_NAMES=minmax,sqrt,fma,generic -DOUTPUT=${embedded}
          -P ${PROJECT_SOURCE_DIR}/cmake/EmbedHelpers.cmake
  DEPENDS ${helper_files} ${PROJECT_SOURCE_DIR}/cmake/EmbedHelpers.cmake
  COMMENT "Embedding the generated headers' helpers")

add_library(tltl_backend STATIC
  algebra.cc
  argument_sweep.cc
  codegen.cc
  derivative.cc
  emit_kernels.cc
  kernel_plan.cc
  lower.cc
  monitor.cc
  names.cc
  recurrence.cc
  reduction.cc
  top_layer.cc
  ${embedded}
)
target_include_directories(tltl_backend PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tltl_backend PUBLIC tltl_model PRIVATE tltl_warnings)

add_library(tltl_tools STATIC
  eval_report.cc
  gnuplot.cc
  interpreter.cc
  interpreter_cost.cc
  npy_reader.cc
  output_file.cc
  plot.cc
  plot_command.cc
  trajectory_csv.cc
  trajectory_input.cc
)
target_link_libraries(tltl_tools PUBLIC tltl_model PRIVATE tltl_warnings)

add_library(tltl_compiler INTERFACE)
target_link_libraries(tltl_compiler INTERFACE tltl_frontend tltl_backend tltl_tools)

add_executable(tltlc main.cc)
target_compile_definitions(tltlc PRIVATE TLTL_VERSION="${PROJECT_VERSION}")
target_link_libraries(tltlc PRIVATE tltl_compiler CLI11::CLI11 tltl_warnings)
