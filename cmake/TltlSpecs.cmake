# tltl_add_specs: compiles .tltl specs into C++ headers at build time.
#
#   tltl_add_specs(<target> SPECS <spec.tltl>... [NAMESPACE <ns>] [OUTPUT_DIR <dir>])
#
# Creates an INTERFACE library <target> whose include directory holds <stem>.hpp for every
# spec (the stem is the file name without `.tltl`). A header is regenerated when its spec or
# tltlc changes. NAMESPACE puts every header's code in namespace <ns>::<stem> (default: the
# spec's own name); OUTPUT_DIR defaults to ${CMAKE_CURRENT_BINARY_DIR}/<target>.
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

  set(headers)
  foreach(spec IN LISTS ARG_SPECS)
    get_filename_component(spec_path ${spec} ABSOLUTE)
    get_filename_component(stem ${spec} NAME_WLE)
    set(header ${ARG_OUTPUT_DIR}/${stem}.hpp)
    set(ns_args)
    if(ARG_NAMESPACE)
      set(ns_args --namespace ${ARG_NAMESPACE}::${stem})
    endif()
    add_custom_command(
      OUTPUT ${header}
      COMMAND ${CMAKE_COMMAND} -E make_directory ${ARG_OUTPUT_DIR}
      COMMAND ${tltlc} emit ${spec_path} -o ${header} ${ns_args}
      DEPENDS ${spec_path} ${tltlc}
      COMMENT "tltlc emit ${spec}"
      VERBATIM)
    list(APPEND headers ${header})
  endforeach()

  add_custom_target(${target}_headers DEPENDS ${headers})
  add_library(${target} INTERFACE)
  target_include_directories(${target} INTERFACE $<BUILD_INTERFACE:${ARG_OUTPUT_DIR}>)
  target_compile_features(${target} INTERFACE cxx_std_17)
  add_dependencies(${target} ${target}_headers)
endfunction()
