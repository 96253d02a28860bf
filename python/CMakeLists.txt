# The Python module `alphadecomp` (pybind11), built against both library targets.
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

# The package `alphadecomp` (python/alphadecomp/: the Python side, the type
# stubs and py.typed) with the compiled module `alphadecomp._core` in it. The
# build tree gets the same layout in ${CMAKE_CURRENT_BINARY_DIR}/alphadecomp,
# the sources linked in, so PYTHONPATH=<build>/python imports it.
# NO_EXTRAS: no LTO, which would cost minutes on a small machine for no gain here.
pybind11_add_module(alphadecomp_py MODULE NO_EXTRAS alphadecomp_py.cpp)
set_target_properties(alphadecomp_py PROPERTIES
  OUTPUT_NAME _core
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/alphadecomp
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)
target_compile_options(alphadecomp_py PRIVATE ${ALPHADECOMP_WARNINGS})
target_link_libraries(alphadecomp_py PRIVATE alphadecomp_tools alphadecomp nlohmann_json::nlohmann_json)

file(GLOB _py_package_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/alphadecomp/*)
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/alphadecomp)
foreach(f ${_py_package_files})
  get_filename_component(name ${f} NAME)
  file(CREATE_LINK ${f} ${CMAKE_CURRENT_BINARY_DIR}/alphadecomp/${name} SYMBOLIC)
endforeach()

if(SKBUILD)
  # setup.py maps the package to python/alphadecomp; setuptools adds the
  # Python files, scikit-build what CMake installs there.
  install(TARGETS alphadecomp_py LIBRARY DESTINATION python/alphadecomp)
else()
  set(ALPHADECOMP_PYTHON_INSTALL_DIR
    "${CMAKE_INSTALL_LIBDIR}/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/site-packages"
    CACHE STRING "Where cmake --install puts the Python package, relative to the prefix")
  # The module finds the installed libalphadecomp from its own place.
  file(RELATIVE_PATH _py_to_lib "/prefix/${ALPHADECOMP_PYTHON_INSTALL_DIR}/alphadecomp" "/prefix/${CMAKE_INSTALL_LIBDIR}")
  set_target_properties(alphadecomp_py PROPERTIES INSTALL_RPATH "$ORIGIN/${_py_to_lib}")
  install(TARGETS alphadecomp_py LIBRARY DESTINATION ${ALPHADECOMP_PYTHON_INSTALL_DIR}/alphadecomp)
  install(FILES ${_py_package_files} DESTINATION ${ALPHADECOMP_PYTHON_INSTALL_DIR}/alphadecomp)
endif()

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
    set(_py_test_env "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR};ALPHADECOMP_DATA=${ALPHADECOMP_DATA_DIR};ALPHADECOMP_TEST_DATA=${PROJECT_SOURCE_DIR}/tests/data;ALPHADECOMP_CLI=$<TARGET_FILE:alphadecomp_cli>;ALPHADECOMP_EXAMPLES=${PROJECT_SOURCE_DIR}/examples/python;MPLBACKEND=Agg;PYTHONDONTWRITEBYTECODE=1")
    set_tests_properties(python_bindings PROPERTIES TIMEOUT ${ALPHADECOMP_TEST_TIMEOUT}
      ENVIRONMENT "${sanitizer_env}${_py_test_env}")
    # `pip install .` into a venv and for the user, from a copy of the
    # sources: a build of its own (library, module, CLI), kept in
    # <build>/pip-install/src/_skbuild so that a rerun is incremental. About
    # 9 CPU minutes cold; the timeout allows for a machine shared with builds.
    if(NOT ALPHADECOMP_SANITIZE)
      add_test(NAME python_pip_install
        COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_package.py -k pip
        WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
      set_tests_properties(python_pip_install PROPERTIES TIMEOUT 5400
        ENVIRONMENT "${_py_test_env};ALPHADECOMP_PIP_TEST_DIR=${PROJECT_BINARY_DIR}/pip-install")
    endif()
  else()
    message(STATUS "alphadecomp: ${Python_EXECUTABLE} lacks pytest or numpy; the Python tests are not registered")
  endif()
endif()
