// Removes the macros of sat_attributes_begin.hpp at the end of the detail header that included it (no
// include guard, on purpose). Not a public header.
#undef ROBOSSIS_SAT_INLINE
#undef ROBOSSIS_SAT_COLD
