# Checks that docs/runtime.md shows docs/examples/train_point_mass.cc verbatim: the ```cpp
# block right after the line `<!-- docs/examples/train_point_mass.cc -->` must equal the file.
#   cmake -DDOC=<runtime.md> -DSOURCE=<train_point_mass.cc> -P docs_example_sync.cmake
cmake_minimum_required(VERSION 3.25)
file(READ "${DOC}" doc)
file(READ "${SOURCE}" source)
set(marker "<!-- docs/examples/train_point_mass.cc -->\n```cpp\n")
string(FIND "${doc}" "${marker}" at)
if(at EQUAL -1)
  message(FATAL_ERROR "${DOC}: no line `<!-- docs/examples/train_point_mass.cc -->` followed by ```cpp")
endif()
string(LENGTH "${marker}" marker_length)
math(EXPR begin "${at} + ${marker_length}")
string(SUBSTRING "${doc}" ${begin} -1 rest)
string(FIND "${rest}" "```\n" end)
string(SUBSTRING "${rest}" 0 ${end} block)
if(NOT block STREQUAL source)
  file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/docs_example_block.cc" "${block}")
  message(FATAL_ERROR "the example in ${DOC} differs from ${SOURCE}; copy the file into the "
                      "block (the block as found: ${CMAKE_CURRENT_BINARY_DIR}/docs_example_block.cc)")
endif()
