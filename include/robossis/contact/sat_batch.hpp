/// @file
/// SAT over N box pairs: arrays in, arrays out (Python and benchmarks). No heap; noexcept.
#pragma once

#include <cstddef>

#include "robossis/contact/sat.hpp"

namespace robossis {

/// out[k] = sat_contact(a[k], b[k], output) for k < n.
template <class S>
void sat_contact_batch(const ObbT<S>* a, const ObbT<S>* b, std::size_t n, ContactT<S>* out,
                       SatOutput output = SatOutput::kWithPoint) noexcept {
  for (std::size_t k = 0; k < n; ++k) out[k] = sat_contact(a[k], b[k], output);
}

/// out[k] = sat_overlap(a[k], b[k]) for k < n.
template <class S>
void sat_overlap_batch(const ObbT<S>* a, const ObbT<S>* b, std::size_t n, bool* out) noexcept {
  for (std::size_t k = 0; k < n; ++k) out[k] = sat_overlap(a[k], b[k]);
}

}  // namespace robossis
