// Branch-free choice between two values, for the scheduler's coin-flip conditions (sign of a
// velocity, whether a bucket is empty), where a mispredicted branch costs more than computing both
// sides. Compilers turn a plain ternary into a branch in these places.
#pragma once
#include <cstdint>

namespace granular::md {

// c ? a : b, by masking.
inline std::int32_t select(bool c, std::int32_t a, std::int32_t b) {
  const std::int32_t mask = -static_cast<std::int32_t>(c);
  return (a & mask) | (b & ~mask);
}
inline std::uint64_t select(bool c, std::uint64_t a, std::uint64_t b) {
  const std::uint64_t mask = -static_cast<std::uint64_t>(c);
  return (a & mask) | (b & ~mask);
}
template <class T>
T* select(bool c, T* a, T* b) {
  return reinterpret_cast<T*>(select(c, reinterpret_cast<std::uintptr_t>(a), reinterpret_cast<std::uintptr_t>(b)));
}

}  // namespace granular::md
