// Areas written concurrently: bound when their headers exist (teleop/sim landed; imaging when present).
#include "bindings.hpp"
#include "common.hpp"

namespace robossis::python {

void bind_extra(py::module_& m) {
  bind_teleop(m);
}

}  // namespace robossis::python
