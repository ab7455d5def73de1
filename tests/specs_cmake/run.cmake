# tltl_add_specs in a scratch project (one case per run), against the built tltlc.
#
#   cmake -DTLTLC=<tltlc> -DSPECS_CMAKE=<cmake/TltlSpecs.cmake> -DSCRATCH=<dir> -DCXX=<compiler>
#         -DCASE=<name> -P run.cmake
#
# same_stem: a/reach.tltl and b/reach.tltl in one call are a configure error naming both.
# dash_stem: NAMESPACE robot with task-1.tltl gives robot::task_1, which compiles and runs.
# make_rerun: with the Makefile generator, after `touch spec.tltl` one build reruns tltlc
#   and the next does not (an unchanged header kept its old time stamp, so every build
#   reran it); the header's time stamp is kept.
cmake_minimum_required(VERSION 3.25)

file(REMOVE_RECURSE "${SCRATCH}")
set(src "${SCRATCH}/src")
file(MAKE_DIRECTORY "${src}/a" "${src}/b")
set(spec "state s\nformula phi = F (s > 0)\n")
file(WRITE "${src}/a/reach.tltl" "${spec}")
file(WRITE "${src}/b/reach.tltl" "${spec}")
file(WRITE "${src}/task-1.tltl" "${spec}")
file(WRITE "${src}/main.cc" "#include \"task-1.hpp\"\nint main() {\n"
           "  const double s[2] = {-1, 2};\n  return robot::task_1::phi(s, 2) == 2 ? 0 : 1;\n}\n")

if(CASE STREQUAL "same_stem")
  set(call "tltl_add_specs(specs SPECS a/reach.tltl b/reach.tltl)")
elseif(CASE STREQUAL "dash_stem" OR CASE STREQUAL "make_rerun")
  string(CONCAT call "tltl_add_specs(specs SPECS task-1.tltl NAMESPACE robot)\n"
         "add_executable(main main.cc)\ntarget_link_libraries(main PRIVATE specs)")
else()
  message(FATAL_ERROR "unknown CASE ${CASE}")
endif()
file(WRITE "${src}/CMakeLists.txt"
     "cmake_minimum_required(VERSION 3.25)\nproject(specs_test LANGUAGES CXX)\n"
     "add_executable(tltl::tltlc IMPORTED)\n"
     "set_target_properties(tltl::tltlc PROPERTIES IMPORTED_LOCATION \"${TLTLC}\")\n"
     "include(\"${SPECS_CMAKE}\")\n${call}\n")

function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE r OUTPUT_VARIABLE o ERROR_VARIABLE e)
  set(rc "${r}" PARENT_SCOPE)
  set(out "${o}${e}" PARENT_SCOPE)
endfunction()
set(build "${SCRATCH}/build")
run(${CMAKE_COMMAND} -S "${src}" -B "${build}" -G "Unix Makefiles" -DCMAKE_CXX_COMPILER=${CXX})

if(CASE STREQUAL "same_stem")
  if(rc EQUAL 0)
    message(FATAL_ERROR "two specs with the stem `reach` were accepted")
  endif()
  string(REGEX REPLACE "[ \n]+" " " flat "${out}")  # CMake wraps long messages
  if(NOT flat MATCHES "specs a/reach.tltl and b/reach.tltl have the same stem `reach`")
    message(FATAL_ERROR "the error does not name both specs:\n${out}")
  endif()
  return()
endif()
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "configure failed:\n${out}")
endif()
run(${CMAKE_COMMAND} --build "${build}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "build failed:\n${out}")
endif()
if(CASE STREQUAL "dash_stem")
  run("${build}/main")
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "robot::task_1::phi gave a wrong value (exit status ${rc})")
  endif()
  return()
endif()
# make_rerun
set(header "${build}/specs/task-1.hpp")
# The header and the stamp (if any) older than the spec, as after `touch spec.tltl`.
execute_process(COMMAND touch -d "2000-01-01 00:00:00" "${header}"
                        "${build}/specs_stamps/task-1.stamp")
execute_process(COMMAND touch -d "2001-01-01 00:00:00" "${src}/task-1.tltl")
run(${CMAKE_COMMAND} --build "${build}")
if(NOT rc EQUAL 0 OR NOT out MATCHES "tltlc emit")
  message(FATAL_ERROR "the build after touching the spec did not rerun tltlc:\n${out}")
endif()
run(${CMAKE_COMMAND} --build "${build}")
if(NOT rc EQUAL 0 OR out MATCHES "tltlc emit")
  message(FATAL_ERROR "a second build reran tltlc on an unchanged spec:\n${out}")
endif()
file(TIMESTAMP "${header}" year "%Y" UTC)
if(NOT year STREQUAL "2000")
  message(FATAL_ERROR "the unchanged header was rewritten (its time stamp is of ${year})")
endif()
