# Example programs. robossis_demo is the README's main demo. Every example also runs as the ctest
# `example.<name>` (it must exit 0), so the tests keep the examples working.
# robossis_add_example(<name> SOURCES <files...> [LIBS <targets...>])
function(robossis_add_example name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE robossis::robossis ${ARG_LIBS})
  target_compile_definitions(${name} PRIVATE ROBOSSIS_URDF_DIR="${ROBOSSIS_URDF_DIR}")
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/examples")
  robossis_target_warnings(${name})
  if(ROBOSSIS_BUILD_TESTS)
    add_test(NAME example.${name} COMMAND ${name})
  endif()
endfunction()

robossis_add_example(robossis_demo SOURCES contact_demo.cpp)
robossis_add_example(sat_example SOURCES sat_example.cpp)
robossis_add_example(robossis_workspace SOURCES robossis_workspace.cpp)
robossis_add_example(sigma7_example SOURCES sigma7_example.cpp)
