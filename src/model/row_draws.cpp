#include "fetrans/model/row_draws.hpp"

#include <algorithm>

#if defined(__AVX2__) || defined(__AVX512F__)
#include <immintrin.h>
#endif

namespace fetrans {

namespace {

constexpr std::uint32_t kMul0 = 0xD2511F53u, kMul1 = 0xCD9E8D57u;
constexpr std::uint32_t kWeyl0 = 0x9E3779B9u, kWeyl1 = 0xBB67AE85u;
#if defined(__AVX512F__)
constexpr int kLanes = 16;
#else
constexpr int kLanes = 8;
#endif

/// The ten rounds of philox4x32_10 (core/random.hpp) on kLanes counters side by side:
/// in[q·kLanes + l] is word q of counter l; word q of its output block goes to out[q·stride + l].
void philox_lanes(const std::uint32_t* in, std::uint32_t* out, Index stride, std::uint64_t seed) {
  std::uint32_t k0 = static_cast<std::uint32_t>(seed), k1 = static_cast<std::uint32_t>(seed >> 32);
#if defined(__AVX512F__)
  // As the AVX2 branch below, 16 lanes at a time; each product's halves moved into place by
  // one in-lane shuffle.
  __m512i x0 = _mm512_loadu_si512(in), x1 = _mm512_loadu_si512(in + kLanes);
  __m512i x2 = _mm512_loadu_si512(in + 2 * kLanes), x3 = _mm512_loadu_si512(in + 3 * kLanes);
  const __m512i m0 = _mm512_set1_epi32(static_cast<int>(kMul0));
  const __m512i m1 = _mm512_set1_epi32(static_cast<int>(kMul1));
  auto mul = [](__m512i a, __m512i m, __m512i& lo, __m512i& hi) {
    const __m512i even = _mm512_mul_epu32(a, m);
    const __m512i odd = _mm512_mul_epu32(_mm512_srli_epi64(a, 32), m);
    lo = _mm512_mask_shuffle_epi32(even, 0xAAAA, odd, _MM_PERM_CDAB);
    hi = _mm512_mask_shuffle_epi32(odd, 0x5555, even, _MM_PERM_CDAB);
  };
  for (int round = 0; round < 10; ++round) {
    __m512i lo0, hi0, lo1, hi1;
    mul(x0, m0, lo0, hi0);
    mul(x2, m1, lo1, hi1);
    x0 = _mm512_xor_si512(_mm512_xor_si512(hi1, x1), _mm512_set1_epi32(static_cast<int>(k0)));
    x1 = lo1;
    x2 = _mm512_xor_si512(_mm512_xor_si512(hi0, x3), _mm512_set1_epi32(static_cast<int>(k1)));
    x3 = lo0;
    k0 += kWeyl0;
    k1 += kWeyl1;
  }
  _mm512_storeu_si512(out, x0);
  _mm512_storeu_si512(out + stride, x1);
  _mm512_storeu_si512(out + 2 * stride, x2);
  _mm512_storeu_si512(out + 3 * stride, x3);
#elif defined(__AVX2__)
  // 32 × 32 → 64-bit products of the even and the odd lanes, recombined into their low and
  // high halves.
  auto load = [](const std::uint32_t* p) { return _mm256_loadu_si256(reinterpret_cast<const __m256i*>(p)); };
  __m256i x0 = load(in), x1 = load(in + kLanes), x2 = load(in + 2 * kLanes), x3 = load(in + 3 * kLanes);
  const __m256i m0 = _mm256_set1_epi32(static_cast<int>(kMul0));
  const __m256i m1 = _mm256_set1_epi32(static_cast<int>(kMul1));
  auto mul = [](__m256i a, __m256i m, __m256i& lo, __m256i& hi) {
    const __m256i even = _mm256_mul_epu32(a, m);
    const __m256i odd = _mm256_mul_epu32(_mm256_srli_epi64(a, 32), m);
    lo = _mm256_blend_epi32(even, _mm256_slli_epi64(odd, 32), 0xAA);
    hi = _mm256_blend_epi32(_mm256_srli_epi64(even, 32), odd, 0xAA);
  };
  for (int round = 0; round < 10; ++round) {
    __m256i lo0, hi0, lo1, hi1;
    mul(x0, m0, lo0, hi0);
    mul(x2, m1, lo1, hi1);
    x0 = _mm256_xor_si256(_mm256_xor_si256(hi1, x1), _mm256_set1_epi32(static_cast<int>(k0)));
    x1 = lo1;
    x2 = _mm256_xor_si256(_mm256_xor_si256(hi0, x3), _mm256_set1_epi32(static_cast<int>(k1)));
    x3 = lo0;
    k0 += kWeyl0;
    k1 += kWeyl1;
  }
  _mm256_storeu_si256(reinterpret_cast<__m256i*>(out), x0);
  _mm256_storeu_si256(reinterpret_cast<__m256i*>(out + stride), x1);
  _mm256_storeu_si256(reinterpret_cast<__m256i*>(out + 2 * stride), x2);
  _mm256_storeu_si256(reinterpret_cast<__m256i*>(out + 3 * stride), x3);
#else
  std::uint32_t c[4][kLanes];
  std::copy(in, in + 4 * kLanes, &c[0][0]);
  for (int round = 0; round < 10; ++round) {
    for (int l = 0; l < kLanes; ++l) {
      const std::uint64_t p0 = std::uint64_t{kMul0} * c[0][l];
      const std::uint64_t p1 = std::uint64_t{kMul1} * c[2][l];
      c[0][l] = static_cast<std::uint32_t>(p1 >> 32) ^ c[1][l] ^ k0;
      c[1][l] = static_cast<std::uint32_t>(p1);
      c[2][l] = static_cast<std::uint32_t>(p0 >> 32) ^ c[3][l] ^ k1;
      c[3][l] = static_cast<std::uint32_t>(p0);
    }
    k0 += kWeyl0;
    k1 += kWeyl1;
  }
  for (int q = 0; q < 4; ++q) std::copy(c[q], c[q] + kLanes, out + q * stride);
#endif
}

/// Row i of philox_words: its blocks kLanes at a time (the rows left over by the whole groups).
void philox_row(std::uint64_t seed, std::uint64_t key, Index i, Index rows, Index blocks,
                std::uint32_t draw, std::uint32_t* out) {
  alignas(64) std::uint32_t in[4 * kLanes], words[4 * kLanes];
  std::fill(in + kLanes, in + 2 * kLanes, draw);
  std::fill(in + 2 * kLanes, in + 3 * kLanes, static_cast<std::uint32_t>(key));
  std::fill(in + 3 * kLanes, in + 4 * kLanes, static_cast<std::uint32_t>(key >> 32));
  for (Index first = 0; first < blocks; first += kLanes) {
    const int used = static_cast<int>(std::min<Index>(kLanes, blocks - first));
    for (int l = 0; l < kLanes; ++l)
      in[l] = static_cast<std::uint32_t>(first + l);  // idle lanes compute blocks never stored
    philox_lanes(in, words, kLanes, seed);
    for (int l = 0; l < used; ++l) {
      std::uint32_t* o = out + 4 * (first + l) * rows + i;
      for (int q = 0; q < 4; ++q) o[q * rows] = words[q * kLanes + l];
    }
  }
}

}  // namespace

void philox_words(std::uint64_t seed, const std::uint64_t* keys, Index rows, Index blocks,
                  std::uint32_t draw, std::uint32_t* out) {
  // Whole groups of kLanes rows: block b of kLanes consecutive rows per call, its words stored
  // straight into `out`; the other rows kLanes blocks per call.
  const Index grouped = rows / kLanes * kLanes;
  alignas(64) std::uint32_t in[4 * kLanes];
  std::fill(in + kLanes, in + 2 * kLanes, draw);
  for (Index i = 0; i < grouped; i += kLanes) {
    for (int l = 0; l < kLanes; ++l) {
      in[2 * kLanes + l] = static_cast<std::uint32_t>(keys[i + l]);
      in[3 * kLanes + l] = static_cast<std::uint32_t>(keys[i + l] >> 32);
    }
    for (Index b = 0; b < blocks; ++b) {
      std::fill(in, in + kLanes, static_cast<std::uint32_t>(b));
      philox_lanes(in, out + 4 * b * rows + i, rows, seed);
    }
  }
  for (Index i = grouped; i < rows; ++i) philox_row(seed, keys[i], i, rows, blocks, draw, out);
}

void RowDraws::fill(Index per_row, std::uint32_t draw) {
  const Index blocks = (per_row + 3) / 4;
  words_.resize(static_cast<std::size_t>(4 * blocks * rows()));
  philox_words(seed_, keys_.data(), rows(), blocks, draw, words_.data());
}

}  // namespace fetrans
