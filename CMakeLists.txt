# Top-level build of tltl: the tltlc compiler, the runtime library and their tests.
cmake_minimum_required(VERSION 3.25)
project(tltl VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(TLTL_BUILD_TESTS "Build the tests" ON)
option(TLTL_BUILD_BENCHMARKS "Build the Google Benchmark programs under tests/bench" ON)
option(TLTL_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(TLTL_LIBFUZZER "Build the libFuzzer targets (needs clang)" OFF)
option(TLTL_BUILD_RUNTIME "Build the learning runtime (needs Eigen)" ON)
option(TLTL_BUILD_PYTHON "Build the Python module (needs Python 3 and pybind11)" ON)

# Warnings for all project code.
add_library(tltl_warnings INTERFACE)
target_compile_options(tltl_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow
                                               -Wnon-virtual-dtor -Wconversion-null)

if(TLTL_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)
if(TLTL_BUILD_PYTHON)
  # The system interpreter (Debian's /usr/bin/python3 has numpy); the presets point at it.
  find_package(Python3 COMPONENTS Interpreter Development.Module)
  if(Python3_FOUND)
    find_package(pybind11 CONFIG)
  endif()
  if(NOT Python3_FOUND OR NOT pybind11_FOUND)
    message(STATUS "Python 3 or pybind11 not found: the Python module is not built")
    set(TLTL_BUILD_PYTHON OFF)
  endif()
endif()

add_subdirectory(compiler)
if(TLTL_BUILD_RUNTIME)
  add_subdirectory(runtime)
endif()

include(cmake/TltlSpecs.cmake)
include(cmake/Install.cmake)
if(TLTL_BUILD_RUNTIME)
  add_subdirectory(examples)
endif()
if(TLTL_BUILD_PYTHON)
  add_subdirectory(python)
endif()

if(TLTL_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
