# A downstream project: builds against an *installed* robossis (find_package), as a user would.
#   cmake -S tests/packaging/consumer -B <dir> -DCMAKE_PREFIX_PATH=<robossis prefix>
# tests/packaging_check/ runs this after `cmake --install` into a temporary prefix.
cmake_minimum_required(VERSION 3.16)
project(robossis_consumer LANGUAGES C CXX)

include(GNUInstallDirs)
find_package(robossis 0.1 CONFIG REQUIRED COMPONENTS core urdf)

add_executable(robossis_consumer ../main.cpp)
target_link_libraries(robossis_consumer PRIVATE robossis::robossis)
# The consumer checks that the library found this directory by itself (no ROBOSSIS_DATA_DIR).
target_compile_definitions(robossis_consumer PRIVATE ROBOSSIS_EXPECTED_DATA_DIR="${robossis_DATA_DIR}")
install(TARGETS robossis_consumer RUNTIME DESTINATION bin)

# The C API, when the installed package has it: a C99 program linking the shared robossis::c.
if(TARGET robossis::c)
  add_executable(robossis_consumer_c ../consumer_c.c)
  set_target_properties(robossis_consumer_c PROPERTIES C_STANDARD 99 C_EXTENSIONS OFF
    INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
  target_link_libraries(robossis_consumer_c PRIVATE robossis::c m)
  target_compile_definitions(robossis_consumer_c PRIVATE ROBOSSIS_EXPECTED_DATA_DIR="${robossis_DATA_DIR}")
  install(TARGETS robossis_consumer_c RUNTIME DESTINATION bin)
endif()
