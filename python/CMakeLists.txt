# The Python module `tltl`: a pybind11 core (_tltl: the front end, kernel loading, the
# interpreter) and the pure-Python package in python/tltl, assembled in
# ${PROJECT_BINARY_DIR}/python/tltl so that PYTHONPATH=${PROJECT_BINARY_DIR}/python imports it.
# Specs are compiled at run time with the C++ compiler and flags chosen here (docs/python.md).

# The compiler's static libraries go into a shared object.
set_target_properties(tltl_model tltl_frontend tltl_backend tltl_tools
                      PROPERTIES POSITION_INDEPENDENT_CODE ON)

set(TLTL_PYTHON_DIR ${PROJECT_BINARY_DIR}/python)
set(TLTL_PYTHON_PACKAGE_DIR ${TLTL_PYTHON_DIR}/tltl)

pybind11_add_module(_tltl MODULE src/module.cc src/formula.cc src/frontend_binding.cc
                    src/over_time.cc src/monitor.cc)
target_link_libraries(_tltl PRIVATE tltl_compiler fmt::fmt ${CMAKE_DL_LIBS} tltl_warnings)
set_target_properties(_tltl PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${TLTL_PYTHON_PACKAGE_DIR})

# What tltl.compile runs to build a spec's kernel library: the project's C++ compiler with
# these flags (the benchmarks' -O3 -march=native). TLTL_CXX and TLTL_CXXFLAGS override them at
# run time.
set(TLTL_PYTHON_SPEC_FLAGS "-std=c++17 -O3 -march=native -fPIC -shared"
    CACHE STRING "Flags tltl.compile passes to the C++ compiler for a spec's kernel library")
configure_file(tltl/_config.py.in ${TLTL_PYTHON_PACKAGE_DIR}/_config.py @ONLY)

set(tltl_python_sources __init__.py _errors.py _cache.py _compile.py _spec.py _reward.py)
set(tltl_python_copies)
foreach(f ${tltl_python_sources})
  add_custom_command(OUTPUT ${TLTL_PYTHON_PACKAGE_DIR}/${f}
                     COMMAND ${CMAKE_COMMAND} -E copy_if_different
                             ${CMAKE_CURRENT_SOURCE_DIR}/tltl/${f} ${TLTL_PYTHON_PACKAGE_DIR}/${f}
                     DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tltl/${f})
  list(APPEND tltl_python_copies ${TLTL_PYTHON_PACKAGE_DIR}/${f})
endforeach()
add_custom_target(tltl_python ALL DEPENDS ${tltl_python_copies} _tltl)

# Installed where /usr/bin/python3 looks under the prefix (Debian: /usr/local/lib/python3.X/
# dist-packages for /usr/local, /usr/lib/python3.X/dist-packages for /usr).
set(TLTL_PYTHON_INSTALL_DIR
    "${CMAKE_INSTALL_LIBDIR}/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages"
    CACHE STRING "Where the tltl Python package is installed, relative to the prefix")
install(TARGETS _tltl LIBRARY DESTINATION ${TLTL_PYTHON_INSTALL_DIR}/tltl)
install(FILES ${tltl_python_copies} ${TLTL_PYTHON_PACKAGE_DIR}/_config.py
        DESTINATION ${TLTL_PYTHON_INSTALL_DIR}/tltl)
