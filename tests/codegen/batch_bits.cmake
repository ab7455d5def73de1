# Batch and single kernels bit for bit under a compiler's default flags (issue 16): emits the
# headers of SPECS and SHORT_SPECS (exact kernels only), writes batch_bits_entries.h with every
# formula's single and batch kernel and the longest trajectory to check it on (500 steps for
# SPECS; 200 for SHORT_SPECS, whose kernels may be cubic in n, as a `U` or `T` with temporal
# operands on both sides is), compiles batch_bits_driver.cc with CXX and FLAGS (a ;-list, e.g.
# -O3;-march=native) and runs it.
#
#   cmake -DTLTLC=<tltlc> -DCXX=<c++> -DFLAGS=<flags> -DSPECS=<a.tltl;b.tltl>
#         [-DSHORT_SPECS=<c.tltl>] -DSOURCE_DIR=<repo> -DSCRATCH=<dir> -P batch_bits.cmake
cmake_minimum_required(VERSION 3.25)

file(REMOVE_RECURSE "${SCRATCH}")
file(MAKE_DIRECTORY "${SCRATCH}")
set(includes "")
set(entries "")
include(${CMAKE_CURRENT_LIST_DIR}/emit_exact.cmake)
foreach(spec IN LISTS SPECS SHORT_SPECS)
  set(max_steps 500)
  if(spec IN_LIST SHORT_SPECS)
    set(max_steps 200)
  endif()
  emit_exact(${spec} ${SCRATCH})
  string(APPEND includes "#include \"${stem}.hpp\"\n")
  foreach(name IN LISTS formulas)
    string(APPEND entries "    {\"${ns}::${name}\", ${ns}::state_dim, ${max_steps}, "
                          "&${ns}::${name}, &${ns}::${name}_batch},\n")
  endforeach()
endforeach()
file(WRITE ${SCRATCH}/batch_bits_entries.h
     "// Written by batch_bits.cmake.\n#pragma once\n#include <cstddef>\n${includes}\n"
     "struct Entry {\n  const char* name;\n  std::size_t state_dim;\n  std::size_t max_steps;\n"
     "  double (*single)(const double*, std::size_t);\n"
     "  void (*batch)(const double*, std::size_t, std::size_t, double*);\n};\n"
     "inline const Entry kEntries[] = {\n${entries}};\n")
execute_process(COMMAND "${CXX}" -std=c++17 -Wall -Wextra -Wshadow -Werror -pedantic ${FLAGS}
                        -I${SCRATCH} -o ${SCRATCH}/driver
                        ${SOURCE_DIR}/tests/codegen/batch_bits_driver.cc
                TIMEOUT 400 RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the driver does not compile (${rc}): ${err}")
endif()
execute_process(COMMAND ${SCRATCH}/driver RESULT_VARIABLE rc OUTPUT_VARIABLE out)
message(STATUS "${out}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "batch and single kernels differ")
endif()
