# A downstream project: finds the installed tltl package, compiles a spec at build time with
# tltl_add_specs, and checks the kernel's value. Built by the ctest `downstream.install`.
cmake_minimum_required(VERSION 3.25)
project(tltl_downstream LANGUAGES CXX)

find_package(tltl REQUIRED)
tltl_add_specs(reach_specs SPECS reach.tltl NAMESPACE downstream)
add_executable(downstream main.cc)
target_link_libraries(downstream PRIVATE reach_specs)
if(TARGET tltl::runtime)
  target_link_libraries(downstream PRIVATE tltl::runtime)
  target_compile_definitions(downstream PRIVATE DOWNSTREAM_HAS_RUNTIME=1)
endif()
