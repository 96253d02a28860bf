cmake_minimum_required(VERSION 3.20)
project(alphadecomp VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()

# `pip install .` (scikit-build, setup.py) builds the Python package: the
# module and the CLI, each with the library linked in statically, and nothing
# else (no tests, no benchmarks, no C++ headers or CMake package).
if(SKBUILD)
  set(_default_extras OFF)
  set(_default_shared OFF)
else()
  set(_default_extras ON)
  set(_default_shared ON)
endif()
option(ALPHADECOMP_TESTS "Build the tests" ${_default_extras})
option(ALPHADECOMP_BENCH "Build the benchmarks" ${_default_extras})
option(ALPHADECOMP_SANITIZE "Build with ASan and UBSan" OFF)
# Shared by default: the heavy dependencies (CGAL, Boost, Clipper, GLPK, stb)
# stay private to the library, so an installed package needs none of them.
option(BUILD_SHARED_LIBS "Build the library as a shared object" ${_default_shared})

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

# Tests run several times slower under the sanitizers; their timeouts scale.
set(ALPHADECOMP_TEST_TIMEOUT 1200)
if(ALPHADECOMP_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
  set(ALPHADECOMP_TEST_TIMEOUT 4800)
endif()

find_package(PkgConfig REQUIRED)
pkg_check_modules(POLYCLIPPING REQUIRED IMPORTED_TARGET polyclipping)
find_package(CGAL REQUIRED)
find_package(Boost REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(Threads REQUIRED)
find_library(STB_LIBRARY stb REQUIRED)
find_library(GLPK_LIBRARY glpk REQUIRED)

# Warnings are errors for the project's own targets only.
set(ALPHADECOMP_WARNINGS -Wall -Wextra -Wpedantic -Werror -Wno-unused-parameter
  # GCC 12 reports false -Wrestrict positives inside std::string (GCC bug 105329).
  -Wno-restrict)

# GLPK is loaded only when the exact solver first runs (src/select/glpk.cpp):
# its headers are needed here, its library at run time, by this soname.
find_path(GLPK_INCLUDE_DIR glpk.h REQUIRED)
get_filename_component(GLPK_REAL_LIBRARY ${GLPK_LIBRARY} REALPATH)
get_filename_component(GLPK_REAL_NAME ${GLPK_REAL_LIBRARY} NAME)
if(GLPK_REAL_NAME MATCHES "^(libglpk\\.so\\.[0-9]+)")
  set(GLPK_SONAME ${CMAKE_MATCH_1})
else()
  set(GLPK_SONAME libglpk.so)
endif()

file(GLOB_RECURSE LIB_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/*.cpp)
list(FILTER LIB_SOURCES EXCLUDE REGEX "/src/app/")

# include/alphadecomp/version.hpp, from the project's version above.
set(ALPHADECOMP_GENERATED_INCLUDE ${PROJECT_BINARY_DIR}/include)
configure_file(cmake/version.hpp.in ${ALPHADECOMP_GENERATED_INCLUDE}/alphadecomp/version.hpp @ONLY)

# The explorer's page is kept as plain HTML (src/explore/page.html) and
# compiled in as bytes, regenerated whenever the page changes.
set(EXPLORE_PAGE_CPP ${PROJECT_BINARY_DIR}/generated/explore_page_html.cpp)
add_custom_command(OUTPUT ${EXPLORE_PAGE_CPP}
  COMMAND ${CMAKE_COMMAND} -DINPUT=${PROJECT_SOURCE_DIR}/src/explore/page.html -DOUTPUT=${EXPLORE_PAGE_CPP}
          -DSYMBOL=explore_page_html -P ${PROJECT_SOURCE_DIR}/cmake/embed.cmake
  DEPENDS ${PROJECT_SOURCE_DIR}/src/explore/page.html ${PROJECT_SOURCE_DIR}/cmake/embed.cmake
  COMMENT "Embedding src/explore/page.html")
list(APPEND LIB_SOURCES ${EXPLORE_PAGE_CPP})
set(ALPHADECOMP_DEPS PkgConfig::POLYCLIPPING CGAL::CGAL Boost::boost nlohmann_json::nlohmann_json
  ${STB_LIBRARY} Threads::Threads ${CMAKE_DL_LIBS})
# Compiled once, linked twice: into the library that is installed (shared
# by default) and into a static archive for the CLI, which so starts
# without the dynamic loader resolving the library's symbols at every run.
add_library(alphadecomp_objects OBJECT ${LIB_SOURCES})
set_target_properties(alphadecomp_objects PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(alphadecomp_objects PUBLIC ${PROJECT_SOURCE_DIR}/include ${ALPHADECOMP_GENERATED_INCLUDE}
  PRIVATE ${PROJECT_SOURCE_DIR}/src ${GLPK_INCLUDE_DIR})
target_compile_options(alphadecomp_objects PRIVATE ${ALPHADECOMP_WARNINGS})
target_compile_definitions(alphadecomp_objects PRIVATE ALPHADECOMP_GLPK_SONAME="${GLPK_SONAME}")
target_link_libraries(alphadecomp_objects PRIVATE ${ALPHADECOMP_DEPS})

add_library(alphadecomp $<TARGET_OBJECTS:alphadecomp_objects>)
add_library(alphadecomp::alphadecomp ALIAS alphadecomp)
set_target_properties(alphadecomp PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}
  POSITION_INDEPENDENT_CODE ON)
target_include_directories(alphadecomp PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${ALPHADECOMP_GENERATED_INCLUDE}>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(alphadecomp PRIVATE ${ALPHADECOMP_DEPS})

if(BUILD_SHARED_LIBS)
  add_library(alphadecomp_static STATIC $<TARGET_OBJECTS:alphadecomp_objects>)
  target_include_directories(alphadecomp_static PUBLIC ${PROJECT_SOURCE_DIR}/include ${ALPHADECOMP_GENERATED_INCLUDE})
  # stb and GMP are linked in too where their archives exist (both are
  # position-independent on Debian); the shared GMP that CGAL names is then
  # not needed, and --as-needed drops it.
  find_library(STB_STATIC_LIBRARY libstb.a)
  find_library(GMP_STATIC_LIBRARY libgmp.a)
  set(ALPHADECOMP_STATIC_DEPS ${ALPHADECOMP_DEPS})
  if(STB_STATIC_LIBRARY)
    list(TRANSFORM ALPHADECOMP_STATIC_DEPS REPLACE "^${STB_LIBRARY}$" "${STB_STATIC_LIBRARY}")
  endif()
  if(GMP_STATIC_LIBRARY)
    list(PREPEND ALPHADECOMP_STATIC_DEPS ${GMP_STATIC_LIBRARY})
  endif()
  target_link_libraries(alphadecomp_static PRIVATE ${ALPHADECOMP_STATIC_DEPS})
  set(ALPHADECOMP_CLI_LIBRARY alphadecomp_static)
else()
  set(ALPHADECOMP_CLI_LIBRARY alphadecomp)
endif()

file(GLOB APP_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/app/*.cpp)
add_executable(alphadecomp_cli ${APP_SOURCES})
set_target_properties(alphadecomp_cli PROPERTIES OUTPUT_NAME alphadecomp)
target_compile_options(alphadecomp_cli PRIVATE ${ALPHADECOMP_WARNINGS})
target_include_directories(alphadecomp_cli PRIVATE ${PROJECT_SOURCE_DIR}/src)
# --as-needed: only the shared libraries the program calls are loaded.
target_link_options(alphadecomp_cli PRIVATE -Wl,--as-needed)
target_link_libraries(alphadecomp_cli PRIVATE ${ALPHADECOMP_CLI_LIBRARY} CLI11::CLI11 nlohmann_json::nlohmann_json
  Threads::Threads)

# Real data lives beside the repository; tests and benchmarks skip without it.
set(ALPHADECOMP_DATA_DIR "${PROJECT_SOURCE_DIR}/../shared/data" CACHE PATH "Shared real data")

if(ALPHADECOMP_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  file(GLOB TEST_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/*_test.cpp)
  foreach(src ${TEST_SOURCES})
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src})
    target_compile_options(${name} PRIVATE ${ALPHADECOMP_WARNINGS})
    # Under the sanitizers GCC 12 reports maybe-uninitialized inside
    # libstdc++'s std::regex/std::function (false positives; the tests use regex).
    if(ALPHADECOMP_SANITIZE AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
      target_compile_options(${name} PRIVATE -Wno-maybe-uninitialized)
    endif()
    target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/tests ${PROJECT_SOURCE_DIR}/bench)
    target_compile_definitions(${name} PRIVATE
      ALPHADECOMP_DATA_DIR="${ALPHADECOMP_DATA_DIR}"
      ALPHADECOMP_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/data"
      ALPHADECOMP_CLI="$<TARGET_FILE:alphadecomp_cli>")
    target_link_libraries(${name} PRIVATE alphadecomp GTest::gtest_main nlohmann_json::nlohmann_json)
    # Only the command-line tests need the CLI built first.
    if(name MATCHES "^cli_")
      add_dependencies(${name} alphadecomp_cli)
    endif()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT ${ALPHADECOMP_TEST_TIMEOUT})
  endforeach()
endif()

if(ALPHADECOMP_BENCH)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    file(GLOB BENCH_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/bench/*.cpp)
    foreach(src ${BENCH_SOURCES})
      get_filename_component(name ${src} NAME_WE)
      add_executable(${name} ${src})
      target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/bench)
      target_compile_definitions(${name} PRIVATE ALPHADECOMP_DATA_DIR="${ALPHADECOMP_DATA_DIR}")
      target_link_libraries(${name} PRIVATE alphadecomp benchmark::benchmark Boost::boost)
    endforeach()
    # The repair candidates compared in bench_repair: GEOS's C API when present.
    find_library(GEOS_C_LIBRARY geos_c)
    find_path(GEOS_C_INCLUDE geos_c.h)
    if(GEOS_C_LIBRARY AND GEOS_C_INCLUDE)
      target_compile_definitions(bench_repair PRIVATE ALPHADECOMP_HAVE_GEOS)
      target_include_directories(bench_repair PRIVATE ${GEOS_C_INCLUDE})
      target_link_libraries(bench_repair PRIVATE ${GEOS_C_LIBRARY})
    endif()
    target_link_libraries(bench_repair PRIVATE PkgConfig::POLYCLIPPING)
  endif()
endif()

# ---------------------------------------------------------------- install
include(GNUInstallDirs)
if(SKBUILD)
  # bin/ of the wheel's data: pip puts the CLI beside the interpreter (venv/bin, ~/.local/bin).
  install(TARGETS alphadecomp_cli RUNTIME DESTINATION bin)
else()
include(CMakePackageConfigHelpers)
install(TARGETS alphadecomp EXPORT alphadecompTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS alphadecomp_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/alphadecomp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES ${ALPHADECOMP_GENERATED_INCLUDE}/alphadecomp/version.hpp
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/alphadecomp)
install(EXPORT alphadecompTargets NAMESPACE alphadecomp::
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/alphadecomp)
configure_package_config_file(cmake/alphadecompConfig.cmake.in
  ${PROJECT_BINARY_DIR}/alphadecompConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/alphadecomp)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/alphadecompConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/alphadecompConfig.cmake ${PROJECT_BINARY_DIR}/alphadecompConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/alphadecomp)
endif()

if(ALPHADECOMP_TESTS)
  # Installs into the build tree, then builds examples/cpp against the
  # installed package alone, as a consumer would.
  add_test(NAME install_and_consume
    COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DBINARY_DIR=${PROJECT_BINARY_DIR}
            -DGENERATOR=${CMAKE_GENERATOR} -DSANITIZE=${ALPHADECOMP_SANITIZE}
            -P ${PROJECT_SOURCE_DIR}/cmake/install_test.cmake)
  set_tests_properties(install_and_consume PROPERTIES TIMEOUT 600)
endif()

# ---------------------------------------------------------------- fuzzing
# libFuzzer targets (fuzz/*.cpp), each linked with its own copy of the library
# built with coverage instrumentation, ASan and UBSan. Needs clang++:
#   cmake -S . -B build-fuzz -DCMAKE_CXX_COMPILER=clang++ -DALPHADECOMP_FUZZ=ON
# scripts/fuzz.sh does that and runs every target.
option(ALPHADECOMP_FUZZ "Build the libFuzzer targets (clang only)" OFF)
if(ALPHADECOMP_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "ALPHADECOMP_FUZZ needs clang++ (-fsanitize=fuzzer); configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  set(FUZZ_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g)
  add_library(alphadecomp_fuzzlib STATIC ${LIB_SOURCES})
  target_include_directories(alphadecomp_fuzzlib PUBLIC ${PROJECT_SOURCE_DIR}/include ${ALPHADECOMP_GENERATED_INCLUDE}
    PRIVATE ${PROJECT_SOURCE_DIR}/src ${GLPK_INCLUDE_DIR})
  target_compile_options(alphadecomp_fuzzlib PRIVATE ${FUZZ_FLAGS} -fsanitize=fuzzer-no-link)
  target_compile_definitions(alphadecomp_fuzzlib PRIVATE ALPHADECOMP_GLPK_SONAME="${GLPK_SONAME}")
  target_link_libraries(alphadecomp_fuzzlib PUBLIC ${ALPHADECOMP_DEPS})
  file(GLOB FUZZ_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/fuzz/*.cpp)
  foreach(src ${FUZZ_SOURCES})
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src})
    target_compile_options(${name} PRIVATE ${FUZZ_FLAGS} -fsanitize=fuzzer)
    target_link_options(${name} PRIVATE ${FUZZ_FLAGS} -fsanitize=fuzzer)
    target_link_libraries(${name} PRIVATE alphadecomp_fuzzlib)
  endforeach()
endif()

# ---------------------------------------------------------------- python
# The pybind11 module and its pytest suite (python/); skipped with a status
# message when pybind11 or the Python headers are missing.
option(ALPHADECOMP_PYTHON "Build the Python bindings when pybind11 is found" ON)
if(ALPHADECOMP_PYTHON)
  add_subdirectory(python)
endif()

# ---------------------------------------------------------------- bit-identical on MPEG-7
# MPEG-7 images through bridges, features and decompose at 14 alpha with both
# engines, against the digests recorded for all 1400
# (tests/data/identical/mpeg7_14_alpha.txt, scripts/check-identical.sh). The
# whole set costs about 25 CPU-minutes, more than the rest of the suite
# together, so ctest takes every N-th image by name (a fixed stride, the same
# images every run) and N = 1 checks all 1400. Sanitized runs are about ten
# times slower, hence the sparser stride there. Skips (77) without the data.
if(ALPHADECOMP_TESTS)
  if(ALPHADECOMP_SANITIZE)
    set(identical_every 50)
  else()
    set(identical_every 10)
  endif()
  set(ALPHADECOMP_IDENTICAL_EVERY ${identical_every} CACHE STRING
      "The bit-identical test checks every N-th MPEG-7 image (1 = all 1400)")
  math(EXPR identical_timeout "${ALPHADECOMP_TEST_TIMEOUT} * 20 / ${ALPHADECOMP_IDENTICAL_EVERY}")
  if(identical_timeout LESS ALPHADECOMP_TEST_TIMEOUT)
    set(identical_timeout ${ALPHADECOMP_TEST_TIMEOUT})
  endif()
  add_test(NAME mpeg7_bit_identical_14_alpha
    COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/check-identical.sh --cli $<TARGET_FILE:alphadecomp_cli>
            --every ${ALPHADECOMP_IDENTICAL_EVERY} --jobs 2 --data ${ALPHADECOMP_DATA_DIR})
  set_tests_properties(mpeg7_bit_identical_14_alpha PROPERTIES LABELS data SKIP_RETURN_CODE 77
    PROCESSORS 2 TIMEOUT ${identical_timeout})
endif()

# ---------------------------------------------------------------- eval against gt_eval.py
# `alphadecomp eval` must report gt_eval.py's figures (the project's yardstick,
# beside the data); each test skips (77) without gt_eval, numpy or the split.
if(ALPHADECOMP_TESTS)
  set(ALPHADECOMP_GT_EVAL "${ALPHADECOMP_DATA_DIR}/../tools/gt_eval.py" CACHE FILEPATH "gt_eval.py")
  # Debian's interpreter first: numpy is installed for it.
  find_program(ALPHADECOMP_PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
  find_program(ALPHADECOMP_PYTHON3 NAMES python3)
  if(ALPHADECOMP_PYTHON3)
    foreach(split fixture dev)
      if(split STREQUAL "fixture")
        set(dir ${PROJECT_SOURCE_DIR}/tests/data/eval)
      else()
        set(dir ${ALPHADECOMP_DATA_DIR}/shape-structure)
      endif()
      add_test(NAME eval_vs_gt_eval_${split}
        COMMAND ${ALPHADECOMP_PYTHON3} ${PROJECT_SOURCE_DIR}/tests/eval_gt_eval_test.py $<TARGET_FILE:alphadecomp_cli>
                ${ALPHADECOMP_GT_EVAL} ${dir} ${PROJECT_BINARY_DIR}/eval-vs-gt-eval-${split})
      set_tests_properties(eval_vs_gt_eval_${split} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT ${ALPHADECOMP_TEST_TIMEOUT})
    endforeach()
  endif()
  add_test(NAME eval_browser
    COMMAND bash ${PROJECT_SOURCE_DIR}/tests/eval_browser_test.sh $<TARGET_FILE:alphadecomp_cli>
            ${PROJECT_SOURCE_DIR}/tests/data/eval ${PROJECT_BINARY_DIR}/eval-browser ${ALPHADECOMP_DATA_DIR}/shape-structure)
  set_tests_properties(eval_browser PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT ${ALPHADECOMP_TEST_TIMEOUT})
endif()

# ---------------------------------------------------------------- explorer in a browser
# Drives the explore page in headless Chromium; skipped (77) without chromium.
if(ALPHADECOMP_TESTS)
  add_test(NAME explore_browser
    COMMAND bash ${PROJECT_SOURCE_DIR}/tests/explore_browser_test.sh $<TARGET_FILE:alphadecomp_cli>
            ${PROJECT_BINARY_DIR}/explore-browser)
  set_tests_properties(explore_browser PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT ${ALPHADECOMP_TEST_TIMEOUT})
endif()
