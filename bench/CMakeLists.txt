# Google Benchmark: campaign cost against raw mj_step, law updates, rendering.
find_package(benchmark REQUIRED)
add_executable(hbird_bench
  hbird_bench.cc
  render_bench.cc
)
set_target_properties(hbird_bench PROPERTIES
                      RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_include_directories(hbird_bench PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(hbird_bench PRIVATE hbird_output hbird_trial hbird_render
                      hbird_rig
                      benchmark::benchmark)
target_compile_definitions(hbird_bench PRIVATE
  HBIRD_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  HBIRD_BENCH_PLUGIN="$<TARGET_FILE:hbird_bench_gradient_optimal_plugin>")

# The built-in gradient-optimal law as a plugin, for the plugin-cost target.
add_library(hbird_bench_gradient_optimal_plugin MODULE
  gradient_optimal_plugin.cc)
target_include_directories(hbird_bench_gradient_optimal_plugin PRIVATE
  ${PROJECT_SOURCE_DIR})
target_link_libraries(hbird_bench_gradient_optimal_plugin PRIVATE hbird_laws)
set_target_properties(hbird_bench_gradient_optimal_plugin PROPERTIES PREFIX ""
                      CXX_VISIBILITY_PRESET hidden)
add_dependencies(hbird_bench hbird_bench_gradient_optimal_plugin)
