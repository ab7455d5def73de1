# clang++ vectorizes every lane loop of the batch kernels (issue 16, item 3): emits the
# headers of SPECS (specs whose atoms need no library call, which no vectorizer takes),
# compiles a translation unit that calls each formula's NAME_batch with CXX and FLAGS, and
# checks clang's remarks at every lane loop of the time loops (the loops after the pragmas):
#
# - EXPECT=vectorized (AVX2): the loop keeps `#pragma clang loop unroll(disable)`, and
#   -Rpass=loop-vectorize reports "vectorized loop" there. clang 14 had left task 2's lanes
#   scalar (the roots' lanes forwarded by load PRE), versioned the margins twin's on
#   `stride == 1`, and SLP-vectorized short ones in pieces;
# - EXPECT=unrolled (AVX-512): the loop takes `#pragma clang loop unroll(full)`, and
#   -Rpass=loop-unroll reports it "completely unrolled loop with 8 iterations". Kept, the loop
#   was one 8-wide iteration with every lane array in memory, and its state loads gathers.
#
# The lanes functions' assembly must have no gather instruction, and for AVX2 no scalar
# arithmetic on doubles either. (For AVX-512 the SLP vectorizer leaves some operations of some
# lanes 1- or 2-wide; docs/codegen.md, "The batch kernel".)
#
#   cmake -DTLTLC=<tltlc> -DCXX=<clang++> -DFLAGS=<flags> -DEXPECT=<vectorized|unrolled>
#         -DSPECS=<a.tltl;b.tltl> -DSCRATCH=<dir> -P lane_loops_vectorize.cmake
cmake_minimum_required(VERSION 3.25)

if(EXPECT STREQUAL "vectorized")
  set(passes -Rpass=loop-vectorize)
  set(loop_remark "vectorized loop")
elseif(EXPECT STREQUAL "unrolled")
  set(passes -Rpass=loop-unroll)
  set(loop_remark "completely unrolled loop with 8 iterations")
else()
  message(FATAL_ERROR "EXPECT must be vectorized or unrolled, not '${EXPECT}'")
endif()
# Reads FILE into the list OUT, an item per line. (Read whole and split on newlines: the
# text's ';', '[' and ']' would split or join CMake list items, so they become '_'.)
function(read_lines file out)
  file(READ ${file} text)
  string(REGEX REPLACE "[][;]" "_" text "${text}")
  string(REPLACE "\n" ";" text "${text}")
  set(${out} "${text}" PARENT_SCOPE)
endfunction()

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
  read_lines(${header} lines)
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

  execute_process(COMMAND "${CXX}" -std=c++17 ${FLAGS} ${passes} -S
                          -o ${SCRATCH}/${stem}.s ${SCRATCH}/${stem}.cc
                  WORKING_DIRECTORY ${SCRATCH} TIMEOUT 300
                  RESULT_VARIABLE rc ERROR_VARIABLE remarks)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${stem}.cc does not compile (${rc}): ${remarks}")
  endif()
  foreach(loop_line IN LISTS expected)
    math(EXPR checked "${checked} + 1")
    string(REGEX MATCH "${stem}\\.hpp:${loop_line}:[0-9]+: remark: ${loop_remark}" hit
           "${remarks}")
    if(NOT hit)
      list(APPEND failures "${stem}.hpp:${loop_line} (no \"${loop_remark}\")")
    endif()
  endforeach()
  # The lanes functions' assembly: no gather (clang's AVX-512 loads of the lanes' state in a
  # kept loop), and after the loop vectorizer no scalar arithmetic on doubles.
  set(forbidden "vgather[a-z]+")
  if(EXPECT STREQUAL "vectorized")
    list(APPEND forbidden "v(add|sub|mul|div|min|max|sqrt)sd" "vfn?m(add|sub)[0-9]+sd")
  endif()
  list(JOIN forbidden "|" forbidden)
  read_lines(${SCRATCH}/${stem}.s assembly)
  set(in_lanes FALSE)
  foreach(instruction IN LISTS assembly)
    if(instruction MATCHES "^(_Z[A-Za-z0-9_]*_lanes[A-Za-z0-9_]*):")
      set(in_lanes TRUE)
      set(function ${CMAKE_MATCH_1})
    elseif(instruction MATCHES "\\.cfi_endproc")
      set(in_lanes FALSE)
    elseif(in_lanes AND instruction MATCHES "^\t(${forbidden})\t")
      list(APPEND failures "${stem}.s: ${function}: ${CMAKE_MATCH_1}")
      set(in_lanes FALSE)  # one failure per function
    endif()
  endforeach()
endforeach()
if(failures)
  message(FATAL_ERROR "lane loops ${CXX} did not vectorize as expected: ${failures}")
endif()
message(STATUS "${checked} lane loops ${EXPECT}")
