#pragma once
// W neighbouring cells' values of one quantity as one GCC vector (W = 1: a
// plain double). The per-cell collision code (collision.hpp) is written once
// for a value type T and runs on a pack of cells by the vector operators, so
// the stream-collide loop is vectorised without relying on the
// auto-vectoriser, which gives up on the 19 possibly aliasing streams.
#include <cstring>

namespace biofsi::lbm {

template <int W>
struct PackOf {
  typedef double type __attribute__((vector_size(W * sizeof(double))));
};
template <>
struct PackOf<1> {
  using type = double;
};
template <int W>
using Pack = typename PackOf<W>::type;

// Cells per pack of the bulk sweep: one native vector register (8 doubles with
// AVX-512, 4 with AVX2). Wider GCC vectors are split by the compiler, and it
// scalarised some of their uniform operands (a uniform force ran 2.7x slower).
#if defined(__AVX512F__)
inline constexpr int native_pack_width = 8;
#else
inline constexpr int native_pack_width = 4;
#endif

// Unaligned loads and stores (a row's blocks start anywhere).
template <int W>
[[gnu::always_inline]] inline Pack<W> load_pack(const double* from) {
  Pack<W> v;
  std::memcpy(&v, from, sizeof v);
  return v;
}
template <int W>
[[gnu::always_inline]] inline void store_pack(double* to, const Pack<W>& v) {
  std::memcpy(to, &v, sizeof v);
}
template <int W>
[[gnu::always_inline]] inline Pack<W> broadcast(double value) {
  return Pack<W>{} + value;
}

}  // namespace biofsi::lbm
