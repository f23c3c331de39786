# Google Benchmark programs, built into <build>/benchmarks/. Each area directory calls robossis_add_benchmark().
# Run them through scripts/bench, which writes JSON and prints the ratios against FCL measured in the same run.
find_package(benchmark REQUIRED)

# robossis_add_benchmark(<name> SOURCES <files...> [LIBS <targets...>])
function(robossis_add_benchmark name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE robossis::core benchmark::benchmark ${ARG_LIBS})
  target_include_directories(${name} PRIVATE "${PROJECT_SOURCE_DIR}/tests" "${PROJECT_SOURCE_DIR}/benchmarks")
  target_compile_definitions(${name} PRIVATE ROBOSSIS_URDF_DIR="${ROBOSSIS_URDF_DIR}")
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/benchmarks")
  robossis_target_warnings(${name})
endfunction()

robossis_add_area_subdirectories()
