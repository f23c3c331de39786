// Which builds of the double SAT core this library compiles (private to src/contact/; set them at the
// library's build, e.g. -DROBOSSIS_SAT_AVX2=0 in CMAKE_CXX_FLAGS):
//   ROBOSSIS_SAT_SSE2    SSE2 (baseline on x86-64, no -m flags needed); 0 forces the portable code.
//   ROBOSSIS_SAT_AVX2    the SIMD core for AVX2, chosen at run time (GCC/Clang on x86); 0 leaves it out.
//   ROBOSSIS_SAT_AVX512  the same SIMD core for AVX-512 F/VL/DQ (GCC only: Clang has no per-function
//                        switch for FP contraction, which AVX-512F's FMA would otherwise change bits with).
// All builds give the same bits: same operations, same order.
#pragma once

#ifndef ROBOSSIS_SAT_SSE2
#if defined(__SSE2__) || defined(_M_X64) || (defined(_M_IX86_FP) && _M_IX86_FP >= 2)
#define ROBOSSIS_SAT_SSE2 1
#else
#define ROBOSSIS_SAT_SSE2 0
#endif
#endif

#ifndef ROBOSSIS_SAT_AVX2
#if ROBOSSIS_SAT_SSE2 && (defined(__x86_64__) || defined(__i386__)) && (defined(__GNUC__) || defined(__clang__))
#define ROBOSSIS_SAT_AVX2 1
#else
#define ROBOSSIS_SAT_AVX2 0
#endif
#endif

#if !ROBOSSIS_SAT_AVX2
#undef ROBOSSIS_SAT_AVX512  // the AVX-512 build is the SIMD core's second build
#define ROBOSSIS_SAT_AVX512 0
#elif !defined(ROBOSSIS_SAT_AVX512)
#if defined(__GNUC__) && !defined(__clang__)
#define ROBOSSIS_SAT_AVX512 1
#else
#define ROBOSSIS_SAT_AVX512 0
#endif
#endif
