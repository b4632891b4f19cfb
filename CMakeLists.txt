cmake_minimum_required(VERSION 3.22)
project(hbird VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "MuJoCo testbench for iterative learning control of a quadrotor on a test stand")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# Position-independent code everywhere: law plugins link the laws library
# into a shared object, and the Python module links every part into one.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
# Unity build: each target's sources compiled eight to a translation unit,
# so Eigen, fmt, yaml-cpp, nlohmann-json and GoogleTest are parsed once per
# eight files, not once per file (header parsing is about half of a source's
# compile time here; the clean builds that CI does, twice, are the cost that
# matters). It requires that no two sources of a target define the same name
# in an anonymous namespace: shared helpers go in a header instead.
# -DCMAKE_UNITY_BUILD=OFF builds one file per compiler run.
option(CMAKE_UNITY_BUILD "Compile each target's sources in batches" ON)
set(CMAKE_UNITY_BUILD_BATCH_SIZE 8 CACHE STRING "Sources per unity batch")
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(HBIRD_BUILD_TESTS "Build the test suite" ON)
option(HBIRD_BUILD_BENCHMARKS "Build the benchmarks" ON)
option(HBIRD_BUILD_PYTHON "Build the hbird Python module (pybind11)" ON)
# Debian's interpreter, which has numpy: the first python3 on PATH may not.
set(HBIRD_PYTHON_EXECUTABLE /usr/bin/python3 CACHE FILEPATH
    "Python the module is built for and its tests run with")
# A second build tree for scripts/test_sanitizers.sh: every target built with
# ASan + UBSan, any UB fatal (system libraries stay uninstrumented).
option(HBIRD_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
# A clang-only tree for scripts/fuzz.sh: the libFuzzer targets in tests/fuzz.
option(HBIRD_FUZZ "Build the libFuzzer targets (clang)" OFF)

if(HBIRD_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(HBIRD_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "HBIRD_FUZZ needs clang (CMAKE_CXX_COMPILER=clang++)")
  endif()
  # Coverage for the fuzzer in every hbird library; the fuzz targets add
  # -fsanitize=fuzzer (libFuzzer's main) when they link.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined
                      -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# Every dependency is a Debian 12 package (scripts/setup.sh installs them).
find_package(mujoco 2.2.2 REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(fmt REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(OpenSSL REQUIRED COMPONENTS Crypto)
find_package(Threads REQUIRED)
find_package(NLopt REQUIRED)  # libnlopt-cxx-dev: hbird fit's optimisers

# The version string recorded in every output (git describe when available).
find_package(Git QUIET)
set(HBIRD_VERSION_STRING "${PROJECT_VERSION}")
if(GIT_FOUND AND EXISTS "${PROJECT_SOURCE_DIR}/.git")
  execute_process(COMMAND ${GIT_EXECUTABLE} describe --always --dirty --tags
                  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                  OUTPUT_VARIABLE HBIRD_GIT_DESCRIBE
                  OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  if(HBIRD_GIT_DESCRIBE)
    set(HBIRD_VERSION_STRING "${PROJECT_VERSION}+${HBIRD_GIT_DESCRIBE}")
  endif()
endif()
set(HBIRD_GENERATED_DIR ${PROJECT_BINARY_DIR}/generated)

set(HBIRD_WARNINGS -Wall -Wextra -Wpedantic -Wno-unused-parameter)

# The library: one target per part (hbird/CMakeLists.txt lists them in
# dependency order). Its build tree is build/parts, so that build/hbird is
# the executable.
include(GNUInstallDirs)
set(HBIRD_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/hbird)
add_subdirectory(hbird parts)
if(HBIRD_BUILD_PYTHON)
  set(Python_EXECUTABLE ${HBIRD_PYTHON_EXECUTABLE})
  set(PYBIND11_FINDPYTHON ON)
  find_package(Python 3.11 REQUIRED COMPONENTS Interpreter Development.Module)
  find_package(pybind11 2.10 REQUIRED CONFIG)
  add_subdirectory(hbird/python python_module)
endif()

# The installed package: bin/hbird, the parts' libraries and headers, the
# model and scenarios under share/hbird, the examples, and hbirdConfig.cmake.
include(CMakePackageConfigHelpers)
include(cmake/hbird_part_dependencies.cmake)
hbird_part_dependency_table(HBIRD_PART_TABLE)
set(HBIRD_INSTALL_DATADIR ${CMAKE_INSTALL_DATADIR}/hbird)
file(STRINGS hbird/laws/plugin_abi.h HBIRD_ABI_LINE
     REGEX "^#define HBIRD_PLUGIN_ABI_VERSION ")
string(REGEX REPLACE ".* ([0-9]+)$" "\\1" HBIRD_PLUGIN_ABI_VERSION
       "${HBIRD_ABI_LINE}")
configure_package_config_file(cmake/hbirdConfig.cmake.in
  ${PROJECT_BINARY_DIR}/hbirdConfig.cmake
  INSTALL_DESTINATION ${HBIRD_INSTALL_CMAKEDIR}
  PATH_VARS HBIRD_INSTALL_DATADIR)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/hbirdConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/hbirdConfig.cmake
              ${PROJECT_BINARY_DIR}/hbirdConfigVersion.cmake
        DESTINATION ${HBIRD_INSTALL_CMAKEDIR})
install(FILES models/hummingbird_stand.xml
        DESTINATION ${HBIRD_INSTALL_DATADIR}/models)
install(FILES
  scenarios/dryden_moderate.yaml
  scenarios/events_gust.yaml
  scenarios/events_payload.yaml
  scenarios/events_reference_switch.yaml
  scenarios/events_reference_switch_reset.yaml
  scenarios/manoeuvre_references.yaml
  scenarios/mismatch_com_offset.yaml
  scenarios/mismatch_inertia.yaml
  scenarios/mismatch_motor_lag.yaml
  scenarios/monte_carlo.yaml
  scenarios/one_minus_cosine_gust.yaml
  scenarios/open_loop_noilc.yaml
  scenarios/paper_gilc.yaml
  scenarios/paper_gilc_gust.yaml
  scenarios/paper_noilc.yaml
  scenarios/paper_noilc_gust.yaml
  scenarios/realistic_stand.yaml
  DESTINATION ${HBIRD_INSTALL_DATADIR}/scenarios)
install(FILES
  examples/custom_law/CMakeLists.txt
  examples/custom_law/inverse_model_law.cc
  examples/custom_law/inverse_model.yaml
  DESTINATION ${HBIRD_INSTALL_DATADIR}/examples/custom_law)

if(HBIRD_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(HBIRD_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

if(HBIRD_FUZZ)
  add_subdirectory(tests/fuzz fuzz)
endif()
