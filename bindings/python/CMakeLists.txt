# Python bindings (pybind11 + numpy): extension module robossis._robossis and the package `robossis`.
# After a build the package sits in <build>/python/robossis/, so
#   PYTHONPATH=<build>/python /usr/bin/python3 -c "import robossis"
# works; `cmake --install` copies it into the interpreter's site-packages (platlib).
# Skipped with a STATUS message when Python 3, pybind11 or numpy is missing.

find_package(Python3 COMPONENTS Interpreter Development.Module QUIET)
if(NOT Python3_FOUND)
  message(STATUS "robossis: Python bindings skipped (Python 3 interpreter + development files not found)")
  return()
endif()
find_package(pybind11 CONFIG QUIET)
if(NOT pybind11_FOUND)
  message(STATUS "robossis: Python bindings skipped (pybind11 not found; Debian: apt-get install pybind11-dev)")
  return()
endif()
execute_process(COMMAND "${Python3_EXECUTABLE}" -c "import numpy; print(numpy.__version__)"
  RESULT_VARIABLE _robossis_numpy_rc OUTPUT_VARIABLE _robossis_numpy_version ERROR_QUIET
  OUTPUT_STRIP_TRAILING_WHITESPACE)
if(NOT _robossis_numpy_rc EQUAL 0)
  message(STATUS "robossis: Python bindings skipped (numpy not importable by ${Python3_EXECUTABLE})")
  return()
endif()
message(STATUS "robossis: Python bindings for ${Python3_EXECUTABLE} (Python ${Python3_VERSION}, "
               "numpy ${_robossis_numpy_version}, pybind11 ${pybind11_VERSION})")

set(ROBOSSIS_PYTHON_PACKAGE_DIR "${PROJECT_BINARY_DIR}/python/robossis")

file(GLOB _robossis_py_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp")
pybind11_add_module(robossis_python MODULE NO_EXTRAS ${_robossis_py_sources})
target_link_libraries(robossis_python PRIVATE robossis::robossis)
target_include_directories(robossis_python PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/src")
set_target_properties(robossis_python PROPERTIES
  OUTPUT_NAME _robossis
  LIBRARY_OUTPUT_DIRECTORY "${ROBOSSIS_PYTHON_PACKAGE_DIR}"
  LIBRARY_OUTPUT_DIRECTORY_RELEASE "${ROBOSSIS_PYTHON_PACKAGE_DIR}"
  LIBRARY_OUTPUT_DIRECTORY_DEBUG "${ROBOSSIS_PYTHON_PACKAGE_DIR}"
  LIBRARY_OUTPUT_DIRECTORY_RELWITHDEBINFO "${ROBOSSIS_PYTHON_PACKAGE_DIR}")
robossis_target_warnings(robossis_python)

# Pure-Python package files, copied next to the extension at build time.
file(GLOB _robossis_py_package_files CONFIGURE_DEPENDS
  "${CMAKE_CURRENT_SOURCE_DIR}/robossis/*.py" "${CMAKE_CURRENT_SOURCE_DIR}/robossis/*.pyi"
  "${CMAKE_CURRENT_SOURCE_DIR}/robossis/py.typed")
set(_robossis_py_copied "")
foreach(_f IN LISTS _robossis_py_package_files)
  get_filename_component(_name "${_f}" NAME)
  add_custom_command(OUTPUT "${ROBOSSIS_PYTHON_PACKAGE_DIR}/${_name}"
    COMMAND ${CMAKE_COMMAND} -E copy_if_different "${_f}" "${ROBOSSIS_PYTHON_PACKAGE_DIR}/${_name}"
    DEPENDS "${_f}" COMMENT "robossis python: ${_name}" VERBATIM)
  list(APPEND _robossis_py_copied "${ROBOSSIS_PYTHON_PACKAGE_DIR}/${_name}")
endforeach()
add_custom_target(robossis_python_files ALL DEPENDS ${_robossis_py_copied})
add_dependencies(robossis_python robossis_python_files)

# Type stubs of the extension, generated from its pybind11 signatures after every build.
add_custom_command(TARGET robossis_python POST_BUILD
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/tools/gen_stubs.py" "${PROJECT_BINARY_DIR}/python"
          "${ROBOSSIS_PYTHON_PACKAGE_DIR}/_robossis.pyi"
  COMMENT "robossis python: _robossis.pyi" VERBATIM)

# Installation into the interpreter's platform site-packages, overridable. sysconfig's platlib is the
# directory `pip install` would use (Debian: /usr/local/lib/python3.X/dist-packages, on sys.path and outside the
# distribution's own /usr/lib/python3/dist-packages); Python3_SITEARCH is the fallback.
execute_process(COMMAND "${Python3_EXECUTABLE}" -c "import sysconfig; print(sysconfig.get_path('platlib'))"
  RESULT_VARIABLE _robossis_platlib_rc OUTPUT_VARIABLE _robossis_platlib ERROR_QUIET OUTPUT_STRIP_TRAILING_WHITESPACE)
if(NOT _robossis_platlib_rc EQUAL 0 OR _robossis_platlib STREQUAL "")
  set(_robossis_platlib "${Python3_SITEARCH}")
endif()
set(ROBOSSIS_PYTHON_INSTALL_DIR "${_robossis_platlib}" CACHE PATH
  "Where `cmake --install` puts the robossis Python package (default: the interpreter's site-packages)")
install(TARGETS robossis_python LIBRARY DESTINATION "${ROBOSSIS_PYTHON_INSTALL_DIR}/robossis" COMPONENT python)
install(FILES ${_robossis_py_package_files} "${ROBOSSIS_PYTHON_PACKAGE_DIR}/_robossis.pyi" DESTINATION "${ROBOSSIS_PYTHON_INSTALL_DIR}/robossis" COMPONENT python)

if(ROBOSSIS_BUILD_TESTS)
  add_test(NAME python.pytest
    COMMAND "${Python3_EXECUTABLE}" -m pytest -q -p no:cacheprovider "${CMAKE_CURRENT_SOURCE_DIR}/tests"
    WORKING_DIRECTORY "${PROJECT_BINARY_DIR}")
  set_tests_properties(python.pytest PROPERTIES
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;ROBOSSIS_SOURCE_DIR=${PROJECT_SOURCE_DIR};ROBOSSIS_TEST_OUTPUT_DIR=${PROJECT_BINARY_DIR}/python-test-output"
    TIMEOUT 600)
endif()
