// The number types the contact law is written for: double, one contact, and Lanes<W>, W
// contacts at once in one vector register (GCC/Clang vector extensions: W = 2 fills SSE2's
// 128 bits, on every x86-64; W = 4 AVX's 256). Each lane's operations are those of double
// (IEEE +, -, *, /, sqrt, negation and |x| as sign-bit operations, no fused multiply-add), so
// each contact of a Lanes evaluation has the bits of its double evaluation; dem_lanes_test
// checks that.
#pragma once

#include <cmath>
#include <cstdint>

namespace suffusion::dem {

// The register types of W lanes (GCC takes no vector_size on a type that depends on W).
template <int W>
struct LaneRegister;
template <>
struct LaneRegister<2> {
  typedef double Raw __attribute__((vector_size(16)));
  typedef std::int64_t Bits __attribute__((vector_size(16)));
};
template <>
struct LaneRegister<4> {
  typedef double Raw __attribute__((vector_size(32)));
  typedef std::int64_t Bits __attribute__((vector_size(32)));
};

template <int W>
struct Lanes {
  using Raw = typename LaneRegister<W>::Raw;
  using Bits = typename LaneRegister<W>::Bits;
  Raw v;

  Lanes() = default;
  Lanes(double x) {  // NOLINT(google-explicit-constructor): the law's constants, in every lane
    for (int l = 0; l < W; ++l) v[l] = x;
  }
  explicit Lanes(Raw x) : v(x) {}
  double operator[](int lane) const { return v[lane]; }
};

// A lane-wise comparison's result: all bits set where it holds.
template <int W>
struct LanesMask {
  typename Lanes<W>::Bits bits;
};

template <int W>
inline Lanes<W> operator+(Lanes<W> a, Lanes<W> b) {
  return Lanes<W>(a.v + b.v);
}
template <int W>
inline Lanes<W> operator-(Lanes<W> a, Lanes<W> b) {
  return Lanes<W>(a.v - b.v);
}
template <int W>
inline Lanes<W> operator*(Lanes<W> a, Lanes<W> b) {
  return Lanes<W>(a.v * b.v);
}
template <int W>
inline Lanes<W> operator/(Lanes<W> a, Lanes<W> b) {
  return Lanes<W>(a.v / b.v);
}
template <int W>
inline Lanes<W> operator-(Lanes<W> a) {
  return Lanes<W>(-a.v);
}
template <int W>
inline LanesMask<W> operator>(Lanes<W> a, Lanes<W> b) {
  return {a.v > b.v};
}

// The root of each lane; SSE2's two-lane root, on each half of four lanes (no AVX builtin
// here: the law is also compiled outside the AVX2 pass).
template <int W>
inline Lanes<W> sqrt(Lanes<W> a) {
#if defined(__SSE2__)
  if constexpr (W == 2) {
    return Lanes<W>(__builtin_ia32_sqrtpd(a.v));
  } else if constexpr (W == 4) {
    const auto low = __builtin_ia32_sqrtpd(__builtin_shufflevector(a.v, a.v, 0, 1));
    const auto high = __builtin_ia32_sqrtpd(__builtin_shufflevector(a.v, a.v, 2, 3));
    return Lanes<W>(__builtin_shufflevector(low, high, 0, 1, 2, 3));
  }
#endif
  Lanes<W> root;
  for (int l = 0; l < W; ++l) root.v[l] = std::sqrt(a.v[l]);
  return root;
}

// |a|: the sign bit cleared, as std::fabs.
template <int W>
inline Lanes<W> abs(Lanes<W> a) {
  using Bits = typename Lanes<W>::Bits;
  Bits magnitude;
  for (int l = 0; l < W; ++l) magnitude[l] = INT64_MAX;
  return Lanes<W>(reinterpret_cast<typename Lanes<W>::Raw>(reinterpret_cast<Bits>(a.v) & magnitude));
}

// Where `mask` holds, a; elsewhere b.
template <int W>
inline Lanes<W> select(LanesMask<W> mask, Lanes<W> a, Lanes<W> b) {
  using Bits = typename Lanes<W>::Bits;
  const Bits x = reinterpret_cast<Bits>(a.v), y = reinterpret_cast<Bits>(b.v);
  return Lanes<W>(reinterpret_cast<typename Lanes<W>::Raw>((x & mask.bits) | (y & ~mask.bits)));
}

// The same three for double, so that the law reads alike on both.
inline double sqrt(double a) { return std::sqrt(a); }
inline double abs(double a) { return std::fabs(a); }
inline double select(bool mask, double a, double b) { return mask ? a : b; }

}  // namespace suffusion::dem
