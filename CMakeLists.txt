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

# ---------------------------------------------------------------- dependencies
# Every dependency is found here, once; the targets below take their share
# from these lists.
find_package(PkgConfig REQUIRED)
pkg_check_modules(POLYCLIPPING REQUIRED IMPORTED_TARGET polyclipping)
find_package(CGAL REQUIRED)
find_package(Boost REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(Threads REQUIRED)
find_library(STB_LIBRARY stb REQUIRED)
find_library(GLPK_LIBRARY glpk REQUIRED)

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

# The core library's, all private to it.
set(ALPHADECOMP_DEPS PkgConfig::POLYCLIPPING CGAL::CGAL Boost::boost nlohmann_json::nlohmann_json
  ${STB_LIBRARY} Threads::Threads ${CMAKE_DL_LIBS})
# The same for the static archive the CLI links: stb and GMP are linked in
# too where their archives exist (both are position-independent on Debian);
# the shared GMP that CGAL names is then not needed, and --as-needed drops it.
find_library(STB_STATIC_LIBRARY libstb.a)
find_library(GMP_STATIC_LIBRARY libgmp.a)
set(ALPHADECOMP_STATIC_DEPS ${ALPHADECOMP_DEPS})
if(STB_STATIC_LIBRARY)
  list(TRANSFORM ALPHADECOMP_STATIC_DEPS REPLACE "^${STB_LIBRARY}$" "${STB_STATIC_LIBRARY}")
endif()
if(GMP_STATIC_LIBRARY)
  list(PREPEND ALPHADECOMP_STATIC_DEPS ${GMP_STATIC_LIBRARY})
endif()
# The tools' (pictures, pages, batch, explorer, eval), beside the core.
set(ALPHADECOMP_TOOLS_DEPS nlohmann_json::nlohmann_json Threads::Threads)
# The command line's, beside both libraries.
set(ALPHADECOMP_CLI_DEPS CLI11::CLI11 nlohmann_json::nlohmann_json Threads::Threads)

# Warnings are errors for the project's own targets only.
set(ALPHADECOMP_WARNINGS -Wall -Wextra -Wpedantic -Werror -Wno-unused-parameter
  # GCC 12 reports false -Wrestrict positives inside std::string (GCC bug 105329).
  -Wno-restrict)

# ---------------------------------------------------------------- sources
# The core library, alphadecomp::alphadecomp: the paper's pipeline from the
# input files to the written results, stage by stage (src/<stage>/; its
# public headers in include/alphadecomp/, alphadecomp.hpp their umbrella).
set(ALPHADECOMP_SOURCES
  # errors, limits, normalisation, the integer grid, the minimum enclosing circle (Sec. 3)
  src/geometry/errors.cpp src/geometry/limits.cpp src/geometry/geometry.cpp src/geometry/mec.cpp
  src/geometry/normalize.cpp src/geometry/sweep.cpp src/geometry/ring_locator.cpp src/geometry/edge_index.cpp
  # helpers shared by the readers and writers
  src/io/io_detail.cpp
  # readers of polygon files (.poly, WKT, GeoJSON, shape-structure JSON) and load()
  src/read/readers.cpp src/read/read_poly.cpp src/read/read_wkt.cpp src/read/read_json.cpp
  # images: decoding them and tracing them into polygons (Sec. 6, input)
  src/trace/image_read.cpp src/trace/image_netpbm.cpp src/trace/image_trace.cpp
  # alpha-bridges and pockets from the exterior medial axis (Sec. 4.2)
  src/medial/build.cpp src/medial/closed_forms.cpp src/medial/dispatch.cpp src/medial/interval_index.cpp
  src/medial/proxy.cpp src/medial/query.cpp
  # alpha-bridges by the alpha-convolution, the second engine (Sec. 4.2)
  src/convolution/elements.cpp src/convolution/engine.cpp src/convolution/pocket.cpp
  src/convolution/hole_root.cpp src/convolution/edge_grid.cpp src/convolution/edge_tree.cpp
  src/convolution/check_bridges.cpp
  # concavity, the pocket hierarchy, persistence across alpha (Sec. 4.1, 4.3)
  src/concavity/features.cpp src/concavity/hierarchy.cpp
  # candidate cuts, early rejection, cut sets and conflicts (Sec. 5.1, 5.2)
  src/cuts/simplify.cpp src/cuts/cdt.cpp src/cuts/proper.cpp src/cuts/visibility.cpp src/cuts/angles.cpp
  src/cuts/reject.cpp src/cuts/cut_sets.cpp src/cuts/repair.cpp
  # selecting the cuts: the knapsack DP (Eqs. 4-5) and the exact 0/1 program (Sec. 5.3)
  src/select/select.cpp src/select/dp.cpp src/select/exact.cpp src/select/glpk.cpp
  # the natural preset's part cuts
  src/parts/part_cuts.cpp
  # decompose(), Steiner cuts, the split into components, the checker, presets (Sec. 5)
  src/decompose/pipeline.cpp src/decompose/decompose.cpp src/decompose/leftovers.cpp src/decompose/steiner.cpp
  src/decompose/split.cpp
  src/decompose/check.cpp src/decompose/parts.cpp src/decompose/preset.cpp
  # approximate convex decomposition, the baseline (Sec. 6.1)
  src/acd/acd.cpp src/acd/concavity.cpp src/acd/geodesic.cpp
  # writers: .poly, WKT, GeoJSON (of polygons and of parts), the JSON reports, atomic outputs
  src/write/writers.cpp src/write/parts_geojson.cpp src/write/report.cpp src/write/outputs.cpp)
set(ALPHADECOMP_HEADERS acd.hpp alphadecomp.hpp bridges.hpp convolution.hpp cuts.hpp decompose.hpp errors.hpp
  features.hpp geometry.hpp io.hpp limits.hpp options.hpp part_cuts.hpp parts.hpp preset.hpp report.hpp trace.hpp
  types.hpp)

# The tools, alphadecomp::tools: what is drawn, shown and run on top of the
# core. Only draw.hpp and demo.hpp are public; the SVG canvas, the pages, the
# batch runner, the explorer and eval keep their headers beside their code.
set(ALPHADECOMP_TOOLS_SOURCES
  # SVG pictures of each stage, HTML pages
  src/render/svg.cpp src/render/draw.cpp src/render/html.cpp
  # the built-in sample shapes
  src/demo/demo_shapes.cpp
  # many shapes in parallel: JSONL, CSV, galleries
  src/batch/batch.cpp
  # the interactive explorer page
  src/explore/data.cpp src/explore/page.cpp src/explore/page_template.cpp
  # scoring against human decompositions (gt_eval's definitions)
  src/eval/dataset.cpp src/eval/metrics.cpp src/eval/report.cpp src/eval/gallery.cpp)
set(ALPHADECOMP_TOOLS_HEADERS demo.hpp draw.hpp)

# The command line (thin: options, then one library call).
set(ALPHADECOMP_CLI_SOURCES src/app/main.cpp src/app/common.cpp src/app/acd_options.cpp src/app/cmd_info.cpp
  src/app/cmd_trace.cpp src/app/cmd_bridges.cpp src/app/cmd_features.cpp src/app/cmd_decompose.cpp
  src/app/cmd_demo.cpp src/app/cmd_batch.cpp src/app/cmd_explore.cpp src/app/cmd_eval.cpp)

# A source or public header on disk that no list above names is an error
# here rather than a link error or a header missing from the installed package.
file(GLOB_RECURSE _unlisted RELATIVE ${PROJECT_SOURCE_DIR} CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/*.cpp)
list(REMOVE_ITEM _unlisted ${ALPHADECOMP_SOURCES} ${ALPHADECOMP_TOOLS_SOURCES} ${ALPHADECOMP_CLI_SOURCES})
file(GLOB _unlisted_headers RELATIVE ${PROJECT_SOURCE_DIR}/include/alphadecomp CONFIGURE_DEPENDS
  ${PROJECT_SOURCE_DIR}/include/alphadecomp/*)
list(REMOVE_ITEM _unlisted_headers ${ALPHADECOMP_HEADERS} ${ALPHADECOMP_TOOLS_HEADERS})
list(TRANSFORM _unlisted_headers PREPEND include/alphadecomp/)
list(APPEND _unlisted ${_unlisted_headers})
if(_unlisted)
  list(JOIN _unlisted " " _unlisted)
  message(FATAL_ERROR "Not in any source or header list of CMakeLists.txt: ${_unlisted}")
endif()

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
list(APPEND ALPHADECOMP_TOOLS_SOURCES ${EXPLORE_PAGE_CPP})

# ---------------------------------------------------------------- libraries
# How the project's own library code is compiled: the public headers, the
# private ones in src/, and the given dependencies.
function(alphadecomp_compile target deps)
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
    $<BUILD_INTERFACE:${ALPHADECOMP_GENERATED_INCLUDE}>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
    PRIVATE ${PROJECT_SOURCE_DIR}/src ${GLPK_INCLUDE_DIR})
  target_compile_definitions(${target} PRIVATE ALPHADECOMP_GLPK_SONAME="${GLPK_SONAME}")
  target_link_libraries(${target} PRIVATE ${deps})
endfunction()

# Each library is compiled once and linked twice: into the library that is
# installed (shared by default) and, with BUILD_SHARED_LIBS, into a static
# archive `name`_static for the CLI, which so starts without the dynamic
# loader resolving the libraries' symbols at every run. `uses` is the other
# library this one links publicly ("" for none).
function(alphadecomp_library name export_name sources deps static_deps uses)
  add_library(${name}_objects OBJECT ${sources})
  set_target_properties(${name}_objects PROPERTIES POSITION_INDEPENDENT_CODE ON)
  target_compile_options(${name}_objects PRIVATE ${ALPHADECOMP_WARNINGS})
  alphadecomp_compile(${name}_objects "${deps}")

  add_library(${name} $<TARGET_OBJECTS:${name}_objects>)
  add_library(alphadecomp::${export_name} ALIAS ${name})
  set_target_properties(${name} PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}
    POSITION_INDEPENDENT_CODE ON EXPORT_NAME ${export_name})
  alphadecomp_compile(${name} "${deps}")
  target_link_libraries(${name} PUBLIC ${uses})

  if(BUILD_SHARED_LIBS)
    add_library(${name}_static STATIC $<TARGET_OBJECTS:${name}_objects>)
    alphadecomp_compile(${name}_static "${static_deps}")
    if(uses)
      target_link_libraries(${name}_static PUBLIC ${uses}_static)
    endif()
  endif()
endfunction()

include(GNUInstallDirs)
alphadecomp_library(alphadecomp alphadecomp "${ALPHADECOMP_SOURCES}" "${ALPHADECOMP_DEPS}"
  "${ALPHADECOMP_STATIC_DEPS}" "")
alphadecomp_library(alphadecomp_tools tools "${ALPHADECOMP_TOOLS_SOURCES}" "${ALPHADECOMP_TOOLS_DEPS}"
  "${ALPHADECOMP_TOOLS_DEPS}" alphadecomp)
# Installed beside the core, the tools find it there.
set_target_properties(alphadecomp_tools PROPERTIES INSTALL_RPATH "$ORIGIN")
if(BUILD_SHARED_LIBS)
  set(ALPHADECOMP_CLI_LIBRARIES alphadecomp_tools_static alphadecomp_static)
else()
  set(ALPHADECOMP_CLI_LIBRARIES alphadecomp_tools alphadecomp)
endif()

add_executable(alphadecomp_cli ${ALPHADECOMP_CLI_SOURCES})
set_target_properties(alphadecomp_cli PROPERTIES OUTPUT_NAME alphadecomp)
target_compile_options(alphadecomp_cli PRIVATE ${ALPHADECOMP_WARNINGS})
target_include_directories(alphadecomp_cli PRIVATE ${PROJECT_SOURCE_DIR}/src)
# --as-needed: only the shared libraries the program calls are loaded.
target_link_options(alphadecomp_cli PRIVATE -Wl,--as-needed)
target_link_libraries(alphadecomp_cli PRIVATE ${ALPHADECOMP_CLI_LIBRARIES} ${ALPHADECOMP_CLI_DEPS})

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
    target_link_libraries(${name} PRIVATE alphadecomp_tools alphadecomp GTest::gtest_main nlohmann_json::nlohmann_json)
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
if(SKBUILD)
  # bin/ of the wheel's data: pip puts the CLI beside the interpreter (venv/bin, ~/.local/bin).
  install(TARGETS alphadecomp_cli RUNTIME DESTINATION bin)
else()
include(CMakePackageConfigHelpers)
# Both libraries in one export set: alphadecomp::alphadecomp (the pipeline,
# alphadecomp.hpp) and alphadecomp::tools (draw.hpp, demo.hpp), which links it.
install(TARGETS alphadecomp alphadecomp_tools EXPORT alphadecompTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS alphadecomp_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
list(TRANSFORM ALPHADECOMP_HEADERS PREPEND include/alphadecomp/ OUTPUT_VARIABLE _core_headers)
list(TRANSFORM ALPHADECOMP_TOOLS_HEADERS PREPEND include/alphadecomp/ OUTPUT_VARIABLE _tools_headers)
install(FILES ${_core_headers} ${ALPHADECOMP_GENERATED_INCLUDE}/alphadecomp/version.hpp ${_tools_headers}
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
  add_library(alphadecomp_fuzzlib STATIC ${ALPHADECOMP_SOURCES})
  alphadecomp_compile(alphadecomp_fuzzlib "${ALPHADECOMP_DEPS}")
  target_compile_options(alphadecomp_fuzzlib PRIVATE ${FUZZ_FLAGS} -fsanitize=fuzzer-no-link)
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
