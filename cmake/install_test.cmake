# Run by ctest: install the project into a scratch prefix, then configure,
# build and run examples/cpp against that prefix only.
set(prefix ${BINARY_DIR}/install-test/prefix)
set(consumer ${BINARY_DIR}/install-test/consumer)
file(REMOVE_RECURSE ${BINARY_DIR}/install-test)
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BINARY_DIR} --prefix ${prefix} RESULT_VARIABLE rc)
if(rc)
  message(FATAL_ERROR "cmake --install failed: ${rc}")
endif()
# A sanitized library needs a sanitized program: the ASan runtime must load first.
set(flags "")
if(SANITIZE)
  set(flags -DCMAKE_CXX_FLAGS=-fsanitize=address,undefined -DCMAKE_EXE_LINKER_FLAGS=-fsanitize=address,undefined)
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -S ${SOURCE_DIR}/examples/cpp -B ${consumer} -G ${GENERATOR}
                        -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=Release ${flags} RESULT_VARIABLE rc)
if(rc)
  message(FATAL_ERROR "configuring the example against the installed package failed: ${rc}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build ${consumer} RESULT_VARIABLE rc)
if(rc)
  message(FATAL_ERROR "building the example failed: ${rc}")
endif()
execute_process(COMMAND ${consumer}/decompose_example OUTPUT_VARIABLE out RESULT_VARIABLE rc)
if(rc)
  message(FATAL_ERROR "the example failed: ${rc}\n${out}")
endif()
if(NOT out MATCHES "elbow: 2 components")
  message(FATAL_ERROR "unexpected output from the example:\n${out}")
endif()
message(STATUS "${out}")
# The installed CLI has the library linked in and loads GLPK by itself for
# the exact solver.
execute_process(COMMAND ${prefix}/bin/alphadecomp decompose ${SOURCE_DIR}/tests/data/two_chains.poly --solver exact
                        --no-timing OUTPUT_VARIABLE out ERROR_VARIABLE err RESULT_VARIABLE rc)
if(rc OR NOT out MATCHES "\"solver\": \"exact\"")
  message(FATAL_ERROR "the installed CLI failed with --solver exact (${rc}):\n${err}")
endif()
message(STATUS "installed CLI: --solver exact works")
