# A helper of the codegen test scripts (batch_bits.cmake, lane_loops_vectorize.cmake):
# emit_exact(SPEC DIR) writes DIR/<stem>.hpp with the spec's exact kernels (a fatal error if
# tltlc refuses) and sets, in the caller, `stem`, `ns` (the spec's namespace: its `spec`
# line's name, else the stem) and `formulas` (the names of its formulas).
function(emit_exact spec dir)
  get_filename_component(stem_ ${spec} NAME_WE)
  execute_process(COMMAND "${TLTLC}" emit ${spec} -o ${dir}/${stem_}.hpp --kernels exact
                  RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "tltlc emit ${spec} failed: ${err}")
  endif()
  file(STRINGS ${spec} spec_line REGEX "^spec [A-Za-z0-9_]+")
  set(ns_ ${stem_})
  if(spec_line)
    string(REGEX REPLACE "^spec ([A-Za-z0-9_]+).*" "\\1" ns_ "${spec_line}")
  endif()
  set(names_ "")
  file(STRINGS ${spec} lines REGEX "^formula [A-Za-z0-9_]+ =")
  foreach(line IN LISTS lines)
    string(REGEX REPLACE "^formula ([A-Za-z0-9_]+) =.*" "\\1" name "${line}")
    list(APPEND names_ ${name})
  endforeach()
  set(stem ${stem_} PARENT_SCOPE)
  set(ns ${ns_} PARENT_SCOPE)
  set(formulas ${names_} PARENT_SCOPE)
endfunction()
