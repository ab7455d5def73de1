# tltl_add_specs: compiles .tltl specs into C++ headers at build time.
#
#   tltl_add_specs(<target> SPECS <spec.tltl>... [NAMESPACE <ns>] [OUTPUT_DIR <dir>])
#
# Creates an INTERFACE library <target> whose include directory holds <stem>.hpp for every
# spec (the stem is the file name without `.tltl`; two specs with one stem are an error). A
# header is regenerated when its spec or tltlc changes, and rewritten only when its text
# changes. NAMESPACE puts every header's code in namespace <ns>::<stem as an identifier>
# (`task-1.tltl` -> <ns>::task_1; default: the spec's own name); OUTPUT_DIR defaults to
# ${CMAKE_CURRENT_BINARY_DIR}/<target>.
# tltlc comes from the build tree (target `tltlc`) or an installed package (`tltl::tltlc`).
function(tltl_add_specs target)
  cmake_parse_arguments(PARSE_ARGV 1 ARG "" "NAMESPACE;OUTPUT_DIR" "SPECS")
  if(ARG_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "tltl_add_specs: unexpected arguments: ${ARG_UNPARSED_ARGUMENTS}")
  endif()
  if(NOT ARG_SPECS)
    message(FATAL_ERROR "tltl_add_specs(${target}): SPECS needs at least one .tltl file")
  endif()
  if(NOT ARG_OUTPUT_DIR)
    set(ARG_OUTPUT_DIR ${CMAKE_CURRENT_BINARY_DIR}/${target})
  endif()
  if(TARGET tltl::tltlc)
    set(tltlc tltl::tltlc)
  elseif(TARGET tltlc)
    set(tltlc tltlc)
  else()
    message(FATAL_ERROR "tltl_add_specs: no tltlc (find_package(tltl) or build tltl first)")
  endif()

  # Each spec's rule writes a stamp after tltlc: an unchanged header keeps its time stamp (so
  # what includes it is not rebuilt), and the stamp, newer than the spec, keeps Makefiles from
  # rerunning tltlc on every build after `touch spec.tltl`.
  set(stamp_dir ${CMAKE_CURRENT_BINARY_DIR}/${target}_stamps)
  set(stamps)
  set(seen_stems)
  set(seen_specs)
  foreach(spec IN LISTS ARG_SPECS)
    get_filename_component(spec_path ${spec} ABSOLUTE)
    get_filename_component(stem ${spec} NAME_WLE)
    set(header ${ARG_OUTPUT_DIR}/${stem}.hpp)
    list(FIND seen_stems "${stem}" seen)
    if(NOT seen EQUAL -1)
      list(GET seen_specs ${seen} first)
      message(FATAL_ERROR
              "tltl_add_specs(${target}): specs ${first} and ${spec} have the same stem "
              "`${stem}`, so both would be ${header}; rename one, or give each its own "
              "tltl_add_specs target")
    endif()
    list(APPEND seen_stems "${stem}")
    list(APPEND seen_specs "${spec}")
    set(ns_args)
    if(ARG_NAMESPACE)
      # The stem as an identifier, made as tltlc makes the default spec name:
      # `task-1` -> `task_1`, `2d` -> `spec_2d`.
      string(REGEX REPLACE "[^A-Za-z0-9]" "_" ident "${stem}")
      if(NOT ident MATCHES "^[A-Za-z]")
        set(ident "spec_${ident}")
      endif()
      string(REGEX REPLACE "__+" "_" ident "${ident}")
      if(ident MATCHES "_$")
        string(APPEND ident "spec")
      endif()
      set(ns_args --namespace ${ARG_NAMESPACE}::${ident})
    endif()
    set(stamp ${stamp_dir}/${stem}.stamp)
    add_custom_command(
      OUTPUT ${stamp}
      BYPRODUCTS ${header}
      COMMAND ${CMAKE_COMMAND} -E make_directory ${ARG_OUTPUT_DIR} ${stamp_dir}
      COMMAND ${tltlc} emit ${spec_path} -o ${header} ${ns_args}
      COMMAND ${CMAKE_COMMAND} -E touch ${stamp}
      DEPENDS ${spec_path} ${tltlc}
      COMMENT "tltlc emit ${spec}"
      VERBATIM)
    list(APPEND stamps ${stamp})
  endforeach()

  add_custom_target(${target}_headers DEPENDS ${stamps})
  add_library(${target} INTERFACE)
  target_include_directories(${target} INTERFACE $<BUILD_INTERFACE:${ARG_OUTPUT_DIR}>)
  target_compile_features(${target} INTERFACE cxx_std_17)
  add_dependencies(${target} ${target}_headers)
endfunction()
