/// @file
/// The portable path of the SAT entry points: the portable core and SatPortableMath, for any scalar type.
/// sat.hpp runs it for every scalar type but double (whose paths are compiled in src/contact/); the compiled
/// part runs it for double as the reference path (SatPath::kScalar). Not a public header.
#pragma once

#include "robossis/contact/contact_types.hpp"
#include "robossis/contact/detail/sat_contact_point.hpp"
#include "robossis/contact/detail/sat_core.hpp"
#include "robossis/contact/detail/sat_result.hpp"
#include "robossis/contact/obb.hpp"

#include "robossis/contact/detail/sat_attributes_begin.hpp"

namespace robossis::detail {

template <class S>
[[nodiscard]] ROBOSSIS_SAT_INLINE ContactT<S> sat_contact_portable(const ObbT<S>& a, const ObbT<S>& b,
                                                                   SatOutput output) noexcept {
  SatCore<S> c;
  sat_core_portable<SatCoreMode::kContact, SatPortableMath>(a, b, c);
  return sat_contact_from_core<SatPortableMath>(a, b, c, output);
}

template <class S>
[[nodiscard]] ROBOSSIS_SAT_INLINE bool sat_overlap_portable(const ObbT<S>& a, const ObbT<S>& b) noexcept {
  SatCore<S> c;
  sat_core_portable<SatCoreMode::kOverlap, SatPortableMath>(a, b, c);
  return c.state == SatCore<S>::kColliding;
}

template <class S>
ROBOSSIS_SAT_INLINE void sat_axis_overlaps_portable(const ObbT<S>& a, const ObbT<S>& b,
                                                    S (&overlaps)[kSatAxisCount]) noexcept {
  SatCore<S> c;
  sat_core_portable<SatCoreMode::kAll, SatPortableMath>(a, b, c);
  sat_axis_overlaps_from_core(c, overlaps);
}

}  // namespace robossis::detail

#include "robossis/contact/detail/sat_attributes_end.hpp"
