# clang++ vectorizes every lane loop of the batch kernels (issue 16, item 3): emits the
# headers of SPECS (specs whose atoms need no library call, which no loop vectorizer takes),
# compiles a translation unit that calls each formula's NAME_batch with CXX, FLAGS and
# -Rpass=loop-vectorize, and fails unless clang reports "vectorized loop" at every lane loop of
# the time loops (the loops after `#pragma clang loop unroll(disable)`). clang 14 had left
# task 2's lanes scalar (the roots' lanes forwarded by load PRE), versioned the margins
# twin's on `stride == 1`, and SLP-vectorized short ones in pieces (docs/codegen.md).
#
#   cmake -DTLTLC=<tltlc> -DCXX=<clang++> -DFLAGS=<flags> -DSPECS=<a.tltl;b.tltl>
#         -DSCRATCH=<dir> -P lane_loops_vectorize.cmake
cmake_minimum_required(VERSION 3.25)

file(REMOVE_RECURSE "${SCRATCH}")
file(MAKE_DIRECTORY "${SCRATCH}")
set(failures "")
set(checked 0)
include(${CMAKE_CURRENT_LIST_DIR}/emit_exact.cmake)
foreach(spec IN LISTS SPECS)
  emit_exact(${spec} ${SCRATCH})
  set(header ${SCRATCH}/${stem}.hpp)
  set(calls "")
  foreach(name IN LISTS formulas)
    string(APPEND calls "  ${ns}::${name}_batch(s, n, 8, out);\n")
  endforeach()
  file(WRITE ${SCRATCH}/${stem}.cc
       "#include \"${stem}.hpp\"\n"
       "void use(const double* s, std::size_t n, double* out) {\n${calls}}\n")

  # The lines of the lane loops: two lines below each pragma (the pragma, #endif, the loop).
  # (Read whole and split on newlines: the C++ text's ';', '[' and ']' would split or join
  # CMake list items.)
  file(READ ${header} text)
  string(REGEX REPLACE "[][;]" "_" text "${text}")
  string(REPLACE "\n" ";" lines "${text}")
  set(expected "")
  set(number 0)
  foreach(line_text IN LISTS lines)
    math(EXPR number "${number} + 1")
    if(line_text STREQUAL "#pragma clang loop unroll(disable)")
      math(EXPR loop_line "${number} + 2")
      list(APPEND expected ${loop_line})
    endif()
  endforeach()
  list(LENGTH expected count)
  if(count EQUAL 0)
    message(FATAL_ERROR "${header} has no lane loop: the spec list is out of date")
  endif()

  execute_process(COMMAND "${CXX}" -std=c++17 ${FLAGS} -Rpass=loop-vectorize -c
                          -o ${SCRATCH}/${stem}.o ${SCRATCH}/${stem}.cc
                  WORKING_DIRECTORY ${SCRATCH} TIMEOUT 300
                  RESULT_VARIABLE rc ERROR_VARIABLE remarks)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${stem}.cc does not compile (${rc}): ${remarks}")
  endif()
  foreach(loop_line IN LISTS expected)
    math(EXPR checked "${checked} + 1")
    string(REGEX MATCH "${stem}\\.hpp:${loop_line}:[0-9]+: remark: vectorized loop" hit
           "${remarks}")
    if(NOT hit)
      list(APPEND failures "${stem}.hpp:${loop_line}")
    endif()
  endforeach()
endforeach()
if(failures)
  message(FATAL_ERROR "lane loops ${CXX} did not vectorize: ${failures}")
endif()
message(STATUS "${checked} lane loops vectorized")
