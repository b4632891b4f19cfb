# A learning-law plugin built outside hbird, against the installed package:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<hbird prefix> && cmake --build build
#   <prefix>/bin/hbird run inverse_model.yaml --plugin build/inverse_model_law.so
cmake_minimum_required(VERSION 3.22)
project(hbird_custom_law LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

# Only the laws part: Eigen and fmt, none of MuJoCo, OSMesa, FFmpeg, matio, NLopt.
find_package(hbird 0.1 REQUIRED COMPONENTS laws)

# A plugin is a MODULE library: loaded with dlopen, never linked against.
add_library(inverse_model_law MODULE inverse_model_law.cc)
target_link_libraries(inverse_model_law PRIVATE hbird::laws)
set_target_properties(inverse_model_law PROPERTIES PREFIX ""
                      CXX_VISIBILITY_PRESET hidden)
