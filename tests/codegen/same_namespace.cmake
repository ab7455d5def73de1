# Two headers from different specs that share a namespace (and so would define the same
# kernels) must not compile together: the compiler stops at `detail::header_from_spec`, naming
# both headers. Run with -DTLTLC=... -DCXX=... -DSOURCE_DIR=... -DSCRATCH=... (ctest).
file(MAKE_DIRECTORY ${SCRATCH})
foreach(spec bounded truncated)
  execute_process(COMMAND ${TLTLC} emit ${SOURCE_DIR}/tests/golden/${spec}.tltl --namespace robot
                          -o ${SCRATCH}/${spec}.hpp
                  RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "tltlc emit ${spec}.tltl failed")
  endif()
endforeach()
# One header twice is fine (its guard), two different ones are an error.
file(WRITE ${SCRATCH}/twice.cc "#include \"bounded.hpp\"\n#include \"bounded.hpp\"\nint main() {}\n")
file(WRITE ${SCRATCH}/both.cc "#include \"bounded.hpp\"\n#include \"truncated.hpp\"\nint main() {}\n")
execute_process(COMMAND ${CXX} -std=c++17 -fsyntax-only -I${SCRATCH} ${SCRATCH}/twice.cc
                RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "one header included twice does not compile:\n${err}")
endif()
execute_process(COMMAND ${CXX} -std=c++17 -fsyntax-only -I${SCRATCH} ${SCRATCH}/both.cc
                RESULT_VARIABLE rc ERROR_VARIABLE err)
if(rc EQUAL 0)
  message(FATAL_ERROR "two headers of namespace robot from different specs compiled together")
endif()
foreach(expected "header_from_spec" "bounded.hpp" "truncated.hpp")
  string(FIND "${err}" "${expected}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "the error does not name `${expected}`:\n${err}")
  endif()
endforeach()
message(STATUS "two specs with one namespace: refused, naming both headers")
