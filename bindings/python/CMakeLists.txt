# Python bindings (pybind11): filled in by the Python-bindings issue. Only the option exists so far.
message(STATUS "robossis: Python bindings not implemented yet (ROBOSSIS_BUILD_PYTHON has no effect)")
