# The tltlc compiler: a library with the front end (tltl_frontend) and the command line.
add_library(tltl_frontend STATIC
  ast.cc
  codegen.cc
  codegen_grad.cc
  derivative.cc
  diagnostics.cc
  frontend.cc
  infinity_check.cc
  interpreter.cc
  interpreter_cost.cc
  interval.cc
  kernel_plan.cc
  lexer.cc
  model.cc
  normalize.cc
  output_file.cc
  parser.cc
  sema.cc
  summary.cc
  trajectory_csv.cc
)
target_include_directories(tltl_frontend PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tltl_frontend PUBLIC fmt::fmt PRIVATE tltl_warnings)

add_executable(tltlc main.cc)
target_compile_definitions(tltlc PRIVATE TLTL_VERSION="${PROJECT_VERSION}")
target_link_libraries(tltlc PRIVATE tltl_frontend CLI11::CLI11 tltl_warnings)
