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

# Self-test of report.py and scripts/bench on synthetic results (no pytest, no benchmark run): exit status
# 0 only when every target was measured and met. ROBOSSIS_PYTHON_WITH_NUMPY comes from
# cmake/RobossisPython.cmake (empty when no usable Python 3 was found: then the test is not registered).
if(ROBOSSIS_BUILD_TESTS AND ROBOSSIS_PYTHON_WITH_NUMPY)
  add_test(NAME benchmarks_report_selftest
           COMMAND "${ROBOSSIS_PYTHON_WITH_NUMPY}" "${CMAKE_CURRENT_SOURCE_DIR}/report_selftest.py")
endif()
