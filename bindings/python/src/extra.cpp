// Areas written concurrently: bound when their headers exist (teleop, sim, imaging).
#include "bindings.hpp"
#include "common.hpp"

namespace robossis::python {

void bind_extra(py::module_& m) {
  bind_teleop(m);
  bind_imaging(m);
}

}  // namespace robossis::python
