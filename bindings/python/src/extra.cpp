// Areas written concurrently (teleop, sim, imaging): bound when their headers exist.
#include "bindings.hpp"
#include "common.hpp"

namespace robossis::python {

void bind_extra(py::module_&) {}

}  // namespace robossis::python
