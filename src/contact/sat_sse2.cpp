// The SSE2 path of the double entry points (the portable one where SSE2 is not compiled in). Out of line
// in its own translation unit: the entry points call it after the CPU dispatch, and the SIMD builds call
// it for the rare reports they do not compute themselves.
#include "robossis/contact/detail/sat_dispatch.hpp"
#include "robossis/contact/detail/sat_portable.hpp"
#include "robossis/contact/detail/sat_result.hpp"
#include "sat_build_config.hpp"

#if ROBOSSIS_SAT_SSE2
#include "sat_core_sse2.hpp"
#include "sat_math_sse2.hpp"
#endif

namespace robossis::detail {

Contact sat_contact_sse2(const Obb& a, const Obb& b, SatOutput output) noexcept {
#if ROBOSSIS_SAT_SSE2
  SatCore<double> c;
  sat_core_sse2<SatCoreMode::kContact>(a, b, c);
  return sat_contact_from_core<SatSse2Math>(a, b, c, output);
#else
  return sat_contact_portable(a, b, output);
#endif
}

bool sat_overlap_sse2(const Obb& a, const Obb& b) noexcept {
#if ROBOSSIS_SAT_SSE2
  SatCore<double> c;
  sat_core_sse2<SatCoreMode::kOverlap>(a, b, c);
  return c.state == SatCore<double>::kColliding;
#else
  return sat_overlap_portable(a, b);
#endif
}

void sat_axis_overlaps_sse2(const Obb& a, const Obb& b, double (&overlaps)[kSatAxisCount]) noexcept {
#if ROBOSSIS_SAT_SSE2
  SatCore<double> c;
  sat_core_sse2<SatCoreMode::kAll>(a, b, c);
  sat_axis_overlaps_from_core(c, overlaps);
#else
  sat_axis_overlaps_portable(a, b, overlaps);
#endif
}

}  // namespace robossis::detail
