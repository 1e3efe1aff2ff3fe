#pragma once
// A fluid particle's neighbour list: of the candidates [first, last) (contiguous in the sorted
// particle arrays), the ones within the support are appended to `nb` in ascending order.
// With AVX2, four candidates at a time: the in-support test in one vector, then the passing
// indices packed to the front of the vector (a permutation looked up from the 4-bit mask) and
// stored at once; with AVX-512, eight at a time, packed by a compress in a register (a
// compress straight to memory is microcoded on some CPUs). The portable loop is the reference
// (and the path of builds without AVX2); all give the same list (`NeighbourList.*` tests).
#include <array>
#include <bit>
#include <cstdint>

#if defined(__AVX2__)
#include <immintrin.h>
#endif

namespace surfsph::sph {

using ListIndex = std::int64_t;  // 64-bit: as wide as the doubles in the SIMD loops over the list

// Doubles in one SIMD register of the build: the width of the list's and the pair loops' blocks.
#if defined(__AVX512F__)
inline constexpr int simd_lanes = 8;
#else
inline constexpr int simd_lanes = 4;
#endif
// How far past its last candidate's slot append_in_support may write (its last vector store).
inline constexpr int append_overrun = simd_lanes - 1;

// Appends to nb[m...] every b in [first, last) with (xa - x[b])^2 + (za - z[b])^2 < r2_max and
// b != self; returns the new length. Writes up to (last - first) + append_overrun entries past nb[m].
inline int append_in_support_portable(const double* x, const double* z, double xa, double za, double r2_max,
                                      ListIndex self, ListIndex first, ListIndex last, ListIndex* nb, int m) {
  for (ListIndex b = first; b < last; ++b) {
    const double rx = xa - x[b], rz = za - z[b];
    nb[m] = b;  // branch-free: whether a candidate is in is a coin toss, a branch would mispredict
    m += (rx * rx + rz * rz < r2_max) & (b != self);
  }
  return m;
}

#if defined(__AVX2__) && !defined(__AVX512F__)
namespace detail {
// For each 4-bit mask, the vpermd control that moves the 64-bit lanes whose bit is set to the
// front, in order (each 64-bit lane is two 32-bit ones).
inline constexpr std::array<std::array<std::int32_t, 8>, 16> pack_lanes = [] {
  std::array<std::array<std::int32_t, 8>, 16> t{};
  for (int mask = 0; mask < 16; ++mask) {
    int k = 0;
    for (int lane = 0; lane < 4; ++lane)
      if (mask & (1 << lane)) { t[mask][2 * k] = 2 * lane; t[mask][2 * k + 1] = 2 * lane + 1; ++k; }
    for (; k < 4; ++k) { t[mask][2 * k] = 0; t[mask][2 * k + 1] = 1; }
  }
  return t;
}();
}  // namespace detail
#endif

inline int append_in_support(const double* x, const double* z, double xa, double za, double r2_max,
                             ListIndex self, ListIndex first, ListIndex last, ListIndex* nb, int m) {
#if defined(__AVX512F__)
  const __m512d xa8 = _mm512_set1_pd(xa), za8 = _mm512_set1_pd(za), r2_max8 = _mm512_set1_pd(r2_max);
  const __m512i self8 = _mm512_set1_epi64(self), iota = _mm512_set_epi64(7, 6, 5, 4, 3, 2, 1, 0);
  for (ListIndex b = first; b < last; b += 8) {
    const __mmask8 valid = last - b >= 8 ? 0xFF : static_cast<__mmask8>((1u << (last - b)) - 1);  // masked loads at the row's end
    const __m512d rx = _mm512_sub_pd(xa8, _mm512_maskz_loadu_pd(valid, x + b));
    const __m512d rz = _mm512_sub_pd(za8, _mm512_maskz_loadu_pd(valid, z + b));
    const __m512d r2 = _mm512_fmadd_pd(rx, rx, _mm512_mul_pd(rz, rz));
    const __m512i idx = _mm512_add_epi64(_mm512_set1_epi64(b), iota);
    const __mmask8 in = _mm512_mask_cmp_pd_mask(valid, r2, r2_max8, _CMP_LT_OQ) & _mm512_cmpneq_epi64_mask(idx, self8);
    _mm512_storeu_si512(nb + m, _mm512_maskz_compress_epi64(in, idx));
    m += std::popcount(static_cast<unsigned>(in));
  }
  return m;
#elif defined(__AVX2__)
  const __m256d xa4 = _mm256_set1_pd(xa), za4 = _mm256_set1_pd(za), r2_max4 = _mm256_set1_pd(r2_max);
  const __m256i self4 = _mm256_set1_epi64x(self), iota = _mm256_set_epi64x(3, 2, 1, 0);
  auto block = [&](ListIndex b, __m256d xb, __m256d zb, int valid) {
    const __m256d rx = _mm256_sub_pd(xa4, xb), rz = _mm256_sub_pd(za4, zb);
    const __m256d r2 = _mm256_fmadd_pd(rx, rx, _mm256_mul_pd(rz, rz));
    const __m256i idx = _mm256_add_epi64(_mm256_set1_epi64x(b), iota);
    const int in = _mm256_movemask_pd(_mm256_cmp_pd(r2, r2_max4, _CMP_LT_OQ));
    const int is_self = _mm256_movemask_pd(_mm256_castsi256_pd(_mm256_cmpeq_epi64(idx, self4)));
    const int mask = in & ~is_self & valid;
    const __m256i perm = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(detail::pack_lanes[mask].data()));
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(nb + m), _mm256_permutevar8x32_epi32(idx, perm));
    m += std::popcount(static_cast<unsigned>(mask));
  };
  ListIndex b = first;
  for (; b + 4 <= last; b += 4) block(b, _mm256_loadu_pd(x + b), _mm256_loadu_pd(z + b), 0xF);
  if (b < last) {  // the last 1-3 candidates: masked loads (nothing read past the row's end)
    const int valid = (1 << (last - b)) - 1;
    const __m256i load = _mm256_cmpgt_epi64(_mm256_set1_epi64x(last - b), iota);
    block(b, _mm256_maskload_pd(x + b, load), _mm256_maskload_pd(z + b, load), valid);
  }
  return m;
#else
  return append_in_support_portable(x, z, xa, za, r2_max, self, first, last, nb, m);
#endif
}

}  // namespace surfsph::sph
