# Which Python 3 the bindings and the Python-driven tests use, found without any -D option.
#
# A plain `cmake -S . -B build` must work on a machine whose first `python3` on PATH is an interpreter
# without numpy (a pyenv or a virtualenv beside Debian's /usr/bin/python3). FindPython3 stops at the first
# interpreter it finds, so the interpreter is chosen here first: Python3_EXECUTABLE when the user gave it
# (never overridden), otherwise the first candidate, in PATH order and then the system's own, that imports
# numpy. The result is handed to FindPython3 through Python3_EXECUTABLE, so the development files found
# belong to the same interpreter.
#
# Sets:
#   ROBOSSIS_PYTHON_WITH_NUMPY   interpreter that imports numpy (empty if none)
#   ROBOSSIS_PYTHON_WITH_PYTEST  interpreter that imports numpy and pytest (empty if none)
#   ROBOSSIS_PYTHON_SKIP_REASON  why the Python parts are skipped (empty when they are not)

include_guard(GLOBAL)

function(_robossis_python_imports interpreter modules out)
  set(_code "")
  foreach(_m IN LISTS modules)
    string(APPEND _code "import ${_m};")
  endforeach()
  execute_process(COMMAND "${interpreter}" -c "${_code}" RESULT_VARIABLE _rc OUTPUT_QUIET ERROR_QUIET)
  if(_rc EQUAL 0)
    set(${out} TRUE PARENT_SCOPE)
  else()
    set(${out} FALSE PARENT_SCOPE)
  endif()
endfunction()

set(ROBOSSIS_PYTHON_WITH_NUMPY "")
set(ROBOSSIS_PYTHON_WITH_PYTEST "")
set(ROBOSSIS_PYTHON_SKIP_REASON "")

if(Python3_EXECUTABLE)
  set(_robossis_py_candidates "${Python3_EXECUTABLE}")
else()
  set(_robossis_py_candidates "")
  foreach(_name python3 python)
    find_program(_robossis_py_on_path NAMES ${_name} NO_CACHE)
    if(_robossis_py_on_path)
      list(APPEND _robossis_py_candidates "${_robossis_py_on_path}")
    endif()
    unset(_robossis_py_on_path)
  endforeach()
  list(APPEND _robossis_py_candidates /usr/bin/python3 /usr/local/bin/python3)
  list(REMOVE_DUPLICATES _robossis_py_candidates)
endif()

foreach(_candidate IN LISTS _robossis_py_candidates)
  if(NOT EXISTS "${_candidate}")
    continue()
  endif()
  _robossis_python_imports("${_candidate}" "numpy" _has_numpy)
  if(NOT _has_numpy)
    message(STATUS "robossis: ${_candidate} has no numpy; not used for the Python parts")
    continue()
  endif()
  if(NOT ROBOSSIS_PYTHON_WITH_NUMPY)
    set(ROBOSSIS_PYTHON_WITH_NUMPY "${_candidate}")
  endif()
  _robossis_python_imports("${_candidate}" "numpy;pytest" _has_pytest)
  if(_has_pytest)
    set(ROBOSSIS_PYTHON_WITH_NUMPY "${_candidate}")
    set(ROBOSSIS_PYTHON_WITH_PYTEST "${_candidate}")
    break()
  endif()
endforeach()

if(NOT ROBOSSIS_PYTHON_WITH_NUMPY)
  if(Python3_EXECUTABLE)
    set(ROBOSSIS_PYTHON_SKIP_REASON "numpy is not importable by Python3_EXECUTABLE=${Python3_EXECUTABLE}")
  else()
    set(ROBOSSIS_PYTHON_SKIP_REASON
      "no Python 3 with numpy among: ${_robossis_py_candidates} (Debian: apt-get install python3-dev python3-numpy)")
  endif()
elseif(NOT Python3_EXECUTABLE)
  set(Python3_EXECUTABLE "${ROBOSSIS_PYTHON_WITH_NUMPY}" CACHE FILEPATH "Python 3 interpreter (chosen by robossis: imports numpy)")
endif()
if(ROBOSSIS_PYTHON_WITH_NUMPY AND NOT ROBOSSIS_PYTHON_WITH_PYTEST)
  message(STATUS "robossis: Python tests skipped (pytest is not importable by ${ROBOSSIS_PYTHON_WITH_NUMPY}; "
                 "Debian: apt-get install python3-pytest)")
endif()
