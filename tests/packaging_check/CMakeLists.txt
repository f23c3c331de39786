# Packaging checks (ctest): install this build into a scratch prefix and build/run tests/packaging/consumer
# against it with find_package, and build/run tests/packaging/subdir, which uses add_subdirectory.
# The projects under tests/packaging/ are separate CMake projects; that directory has no CMakeLists.txt of
# its own so robossis_add_area_subdirectories() does not add it to this build.
set(ROBOSSIS_PACKAGING_JOBS 2 CACHE STRING "Parallel jobs of the packaging checks' own builds")
set(_pkg_args
  -DROBOSSIS_BUILD_DIR=${PROJECT_BINARY_DIR}
  -DROBOSSIS_SOURCE_DIR=${PROJECT_SOURCE_DIR}
  -DGENERATOR=${CMAKE_GENERATOR}
  -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
  -DC_COMPILER=${CMAKE_C_COMPILER}
  -DBUILD_TYPE=$<IF:$<CONFIG:>,Release,$<CONFIG>>
  -DJOBS=${ROBOSSIS_PACKAGING_JOBS})
get_target_property(_eigen_dirs Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
string(REPLACE ";" "|" _eigen_dirs "${_eigen_dirs}")
list(APPEND _pkg_args "-DEIGEN_INCLUDE_DIRS_BAR=${_eigen_dirs}")
if(TARGET robossis_python)
  list(APPEND _pkg_args -DPYTHON=${Python3_EXECUTABLE} -DPYTHON_INSTALL_DIR=${ROBOSSIS_PYTHON_INSTALL_DIR})
endif()
add_test(NAME packaging.find_package
  COMMAND ${CMAKE_COMMAND} ${_pkg_args} -DMODE=find_package
          -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/find_package -P ${CMAKE_CURRENT_SOURCE_DIR}/run_check.cmake)
add_test(NAME packaging.add_subdirectory
  COMMAND ${CMAKE_COMMAND} ${_pkg_args} -DMODE=add_subdirectory
          -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/add_subdirectory -P ${CMAKE_CURRENT_SOURCE_DIR}/run_check.cmake)
set_tests_properties(packaging.find_package packaging.add_subdirectory PROPERTIES TIMEOUT 600 LABELS packaging)
