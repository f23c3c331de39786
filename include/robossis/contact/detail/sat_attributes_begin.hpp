// Defines the function attributes of the SAT cores for the detail header that includes it. Deliberately
// without include guard: every such header includes it after its own includes and includes
// sat_attributes_end.hpp at its end, so the macros exist only inside that header and never reach the
// code that includes contact/sat.hpp. Not a public header.
#if defined(ROBOSSIS_SAT_INLINE) || defined(ROBOSSIS_SAT_COLD)
#error "sat_attributes_begin.hpp: the previous detail header did not include sat_attributes_end.hpp"
#endif

// Forces inlining of the small SAT helpers, so their arrays become registers (GCC's heuristics otherwise
// keep the edge block out of line and in memory) and so a SIMD build inlines them into its own
// instruction set.
#if defined(__GNUC__) || defined(__clang__)
#define ROBOSSIS_SAT_INLINE inline __attribute__((always_inline))
#elif defined(_MSC_VER)
#define ROBOSSIS_SAT_INLINE __forceinline
#else
#define ROBOSSIS_SAT_INLINE inline
#endif

// Out of line and laid out away from the hot code: the rare paths (refused input).
#if defined(__GNUC__) || defined(__clang__)
#define ROBOSSIS_SAT_COLD __attribute__((noinline, cold))
#else
#define ROBOSSIS_SAT_COLD
#endif
