// Branch-free choice between two values, for the scheduler's coin-flip conditions (sign of a
// velocity, whether a bucket is empty), where a mispredicted branch costs more than computing both
// sides. Compilers turn a plain ternary into a branch in these places.
#pragma once
#include <cstdint>
#include <emmintrin.h>  // SSE2, part of x86-64

namespace granular::md {

// c ? a : b: a conditional move on x86-64 (written out: the compiler's choice is a branch here),
// else by masking.
inline std::int32_t select(bool c, std::int32_t a, std::int32_t b) {
#if defined(__x86_64__)
  const std::uint32_t flag = c;
  asm("testl %1, %1\n\tcmovnzl %2, %0" : "+r"(b) : "r"(flag), "r"(a) : "cc");
  return b;
#else
  const std::int32_t mask = -static_cast<std::int32_t>(c);
  return (a & mask) | (b & ~mask);
#endif
}
inline std::uint64_t select(bool c, std::uint64_t a, std::uint64_t b) {
#if defined(__x86_64__)
  const std::uint64_t flag = c;
  asm("testq %1, %1\n\tcmovnzq %2, %0" : "+r"(b) : "r"(flag), "r"(a) : "cc");
  return b;
#else
  const std::uint64_t mask = -static_cast<std::uint64_t>(c);
  return (a & mask) | (b & ~mask);
#endif
}
// c ? a : b and max(0, t) = (t > 0 ? t : 0) for doubles, in SSE2 registers: compilers fold the
// scalar forms back into branches.
inline double select(bool c, double a, double b) {
  const __m128d mask = _mm_castsi128_pd(_mm_set1_epi64x(-static_cast<std::int64_t>(c)));
  return _mm_cvtsd_f64(_mm_or_pd(_mm_and_pd(mask, _mm_set_sd(a)), _mm_andnot_pd(mask, _mm_set_sd(b))));
}
inline double positive_part(double t) { return _mm_cvtsd_f64(_mm_max_sd(_mm_set_sd(t), _mm_setzero_pd())); }
template <class T>
T* select(bool c, T* a, T* b) {
  return reinterpret_cast<T*>(select(c, reinterpret_cast<std::uintptr_t>(a), reinterpret_cast<std::uintptr_t>(b)));
}

}  // namespace granular::md
