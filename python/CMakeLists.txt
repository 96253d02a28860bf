# The Python module `alphadecomp` (pybind11), built against the library target.
# Debian's interpreter is preferred over whatever python3 comes first on PATH
# (pyenv shims, virtualenvs), because python3-numpy, python3-pytest and
# python3-matplotlib are installed for it; override with -DPython_EXECUTABLE.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python interpreter for the bindings")
endif()
find_package(Python COMPONENTS Interpreter Development.Module QUIET)
if(Python_FOUND)
  set(PYBIND11_FINDPYTHON ON)
  find_package(pybind11 CONFIG QUIET)
endif()
if(NOT Python_FOUND OR NOT pybind11_FOUND)
  message(STATUS "alphadecomp: pybind11 or the Python headers not found; no Python bindings")
  return()
endif()

# NO_EXTRAS: no LTO, which would cost minutes on a small machine for no gain here.
pybind11_add_module(alphadecomp_py MODULE NO_EXTRAS alphadecomp_py.cpp)
set_target_properties(alphadecomp_py PROPERTIES
  OUTPUT_NAME alphadecomp
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)
target_compile_options(alphadecomp_py PRIVATE ${ALPHADECOMP_WARNINGS})
target_link_libraries(alphadecomp_py PRIVATE alphadecomp)

set(ALPHADECOMP_PYTHON_INSTALL_DIR
  "${CMAKE_INSTALL_LIBDIR}/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/site-packages"
  CACHE STRING "Where cmake --install puts the Python module, relative to the prefix")
# The module finds the installed libalphadecomp from its own place.
file(RELATIVE_PATH _py_to_lib "/prefix/${ALPHADECOMP_PYTHON_INSTALL_DIR}" "/prefix/${CMAKE_INSTALL_LIBDIR}")
set_target_properties(alphadecomp_py PROPERTIES INSTALL_RPATH "$ORIGIN/${_py_to_lib}")
install(TARGETS alphadecomp_py LIBRARY DESTINATION ${ALPHADECOMP_PYTHON_INSTALL_DIR})

if(ALPHADECOMP_TESTS)
  execute_process(COMMAND ${Python_EXECUTABLE} -c "import pytest, numpy"
    RESULT_VARIABLE _py_test_deps OUTPUT_QUIET ERROR_QUIET)
  if(_py_test_deps EQUAL 0)
    add_test(NAME python_bindings
      COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests
      WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
    # The interpreter is not sanitized, so the runtimes are preloaded; Python
    # itself does not free everything at exit, so leak checking is off here.
    set(sanitizer_env "")
    if(ALPHADECOMP_SANITIZE)
      execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libasan.so OUTPUT_VARIABLE asan_lib OUTPUT_STRIP_TRAILING_WHITESPACE)
      execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libubsan.so OUTPUT_VARIABLE ubsan_lib OUTPUT_STRIP_TRAILING_WHITESPACE)
      execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libstdc++.so OUTPUT_VARIABLE stdcxx_lib OUTPUT_STRIP_TRAILING_WHITESPACE)
      set(sanitizer_env "LD_PRELOAD=${asan_lib}:${ubsan_lib}:${stdcxx_lib};ASAN_OPTIONS=detect_leaks=0:abort_on_error=1;")
    endif()
    set_tests_properties(python_bindings PROPERTIES TIMEOUT ${ALPHADECOMP_TEST_TIMEOUT}
      ENVIRONMENT "${sanitizer_env}PYTHONPATH=$<TARGET_FILE_DIR:alphadecomp_py>;ALPHADECOMP_DATA=${ALPHADECOMP_DATA_DIR};ALPHADECOMP_TEST_DATA=${PROJECT_SOURCE_DIR}/tests/data;ALPHADECOMP_CLI=$<TARGET_FILE:alphadecomp_cli>;ALPHADECOMP_EXAMPLES=${PROJECT_SOURCE_DIR}/examples/python;MPLBACKEND=Agg;PYTHONDONTWRITEBYTECODE=1")
  else()
    message(STATUS "alphadecomp: ${Python_EXECUTABLE} lacks pytest or numpy; the Python tests are not registered")
  endif()
endif()
