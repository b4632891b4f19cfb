cmake_minimum_required(VERSION 3.22)
project(hbird VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "MuJoCo testbench for iterative learning control of a quadrotor on a test stand")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(HBIRD_BUILD_TESTS "Build the test suite" ON)
option(HBIRD_BUILD_BENCHMARKS "Build the benchmarks" ON)

# Every dependency is a Debian 12 package (scripts/setup.sh installs them).
find_package(mujoco 2.2.2 REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(fmt REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(OpenSSL REQUIRED COMPONENTS Crypto)
find_package(Threads REQUIRED)

# The version string recorded in every output (git describe when available).
find_package(Git QUIET)
set(HBIRD_VERSION_STRING "${PROJECT_VERSION}")
if(GIT_FOUND AND EXISTS "${CMAKE_SOURCE_DIR}/.git")
  execute_process(COMMAND ${GIT_EXECUTABLE} describe --always --dirty --tags
                  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
                  OUTPUT_VARIABLE HBIRD_GIT_DESCRIBE
                  OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  if(HBIRD_GIT_DESCRIBE)
    set(HBIRD_VERSION_STRING "${PROJECT_VERSION}+${HBIRD_GIT_DESCRIBE}")
  endif()
endif()
configure_file(src/version.h.in ${CMAKE_BINARY_DIR}/generated/hbird/version.h @ONLY)

set(HBIRD_WARNINGS -Wall -Wextra -Wpedantic -Wno-unused-parameter)

# --- ILC mathematics: Eigen only ----------------------------------------------
file(GLOB HBIRD_ILC_SOURCES CONFIGURE_DEPENDS src/ilc/*.cc)
add_library(hbird_ilc STATIC ${HBIRD_ILC_SOURCES})
target_include_directories(hbird_ilc PUBLIC include)
target_link_libraries(hbird_ilc PUBLIC Eigen3::Eigen)
target_compile_options(hbird_ilc PRIVATE ${HBIRD_WARNINGS})

# --- Plant, linearisation, trial runner, scenarios, outputs -------------------
file(GLOB HBIRD_SOURCES CONFIGURE_DEPENDS src/*.cc)
add_library(hbird STATIC ${HBIRD_SOURCES})
target_include_directories(hbird PUBLIC include ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(hbird PUBLIC hbird_ilc mujoco::mujoco fmt::fmt yaml-cpp
                      nlohmann_json::nlohmann_json OpenSSL::Crypto Threads::Threads)
target_compile_options(hbird PRIVATE ${HBIRD_WARNINGS})

# --- Rendering: OSMesa (no display) + FFmpeg; only the executables link it --
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(FFMPEG REQUIRED IMPORTED_TARGET
                  libavcodec libavformat libavutil libswscale)
file(GLOB HBIRD_RENDER_SOURCES CONFIGURE_DEPENDS src/render/*.cc)
add_library(hbird_render STATIC ${HBIRD_RENDER_SOURCES})
target_link_libraries(hbird_render PUBLIC hbird PkgConfig::OSMESA
                      PkgConfig::FFMPEG Threads::Threads)
target_compile_options(hbird_render PRIVATE ${HBIRD_WARNINGS})

add_executable(hbird_cli apps/hbird_main.cc)
set_target_properties(hbird_cli PROPERTIES OUTPUT_NAME hbird)
target_link_libraries(hbird_cli PRIVATE hbird hbird_render CLI11::CLI11)
target_compile_options(hbird_cli PRIVATE ${HBIRD_WARNINGS})

if(HBIRD_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  file(GLOB HBIRD_TEST_SOURCES CONFIGURE_DEPENDS tests/*_test.cc)
  add_executable(hbird_tests ${HBIRD_TEST_SOURCES})
  target_link_libraries(hbird_tests PRIVATE hbird hbird_render GTest::gtest
                        GTest::gtest_main)
  target_compile_definitions(hbird_tests PRIVATE
    HBIRD_TEST_BINARY="$<TARGET_FILE:hbird_cli>"
    HBIRD_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  add_dependencies(hbird_tests hbird_cli)
  include(GoogleTest)
  gtest_discover_tests(hbird_tests DISCOVERY_TIMEOUT 60
                       PROPERTIES TIMEOUT 600)
endif()

if(HBIRD_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  file(GLOB HBIRD_BENCH_SOURCES CONFIGURE_DEPENDS bench/*.cc)
  if(HBIRD_BENCH_SOURCES)
    add_executable(hbird_bench ${HBIRD_BENCH_SOURCES})
    target_link_libraries(hbird_bench PRIVATE hbird hbird_render
                          benchmark::benchmark)
    target_compile_definitions(hbird_bench PRIVATE
      HBIRD_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  endif()
endif()
