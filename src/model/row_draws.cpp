#include "fetrans/model/row_draws.hpp"

#include <algorithm>

namespace fetrans {

void philox_words(std::uint64_t seed, const std::uint64_t* keys, Index rows, Index blocks,
                  std::uint32_t draw, std::uint32_t* out) {
  // The rounds of philox4x32_10 (core/random.hpp) on kLanes counters side by side, written so
  // that the compiler vectorises the lane loops (32 × 32 → 64-bit multiplies).
  constexpr int kLanes = 16;
  constexpr std::uint32_t kMul0 = 0xD2511F53u, kMul1 = 0xCD9E8D57u;
  constexpr std::uint32_t kWeyl0 = 0x9E3779B9u, kWeyl1 = 0xBB67AE85u;
  alignas(64) std::uint32_t c0[kLanes], c1[kLanes], c2[kLanes], c3[kLanes];
  Index row[kLanes], block[kLanes];
  const Index total = rows * blocks;
  Index i = 0, b = 0;  // the (row, block) of the next lane: rows vary fastest
  for (Index first = 0; first < total; first += kLanes) {
    const int used = static_cast<int>(std::min<Index>(kLanes, total - first));
    for (int l = 0; l < kLanes; ++l) {
      if (l < used) {
        row[l] = i;
        block[l] = b;
        if (++i == rows) i = 0, ++b;
      } else {
        row[l] = row[0];
        block[l] = block[0];
      }
      const std::uint64_t key = keys[row[l]];
      c0[l] = static_cast<std::uint32_t>(block[l]);
      c1[l] = draw;
      c2[l] = static_cast<std::uint32_t>(key);
      c3[l] = static_cast<std::uint32_t>(key >> 32);
    }
    std::uint32_t k0 = static_cast<std::uint32_t>(seed), k1 = static_cast<std::uint32_t>(seed >> 32);
    for (int round = 0; round < 10; ++round) {
      for (int l = 0; l < kLanes; ++l) {
        const std::uint64_t p0 = std::uint64_t{kMul0} * c0[l];
        const std::uint64_t p1 = std::uint64_t{kMul1} * c2[l];
        c0[l] = static_cast<std::uint32_t>(p1 >> 32) ^ c1[l] ^ k0;
        c1[l] = static_cast<std::uint32_t>(p1);
        c2[l] = static_cast<std::uint32_t>(p0 >> 32) ^ c3[l] ^ k1;
        c3[l] = static_cast<std::uint32_t>(p0);
      }
      k0 += kWeyl0;
      k1 += kWeyl1;
    }
    for (int l = 0; l < used; ++l) {
      std::uint32_t* o = out + 4 * block[l] * rows + row[l];
      o[0] = c0[l];
      o[rows] = c1[l];
      o[2 * rows] = c2[l];
      o[3 * rows] = c3[l];
    }
  }
}

void RowDraws::fill(Index per_row, std::uint32_t draw) {
  const Index blocks = (per_row + 3) / 4;
  words_.resize(static_cast<std::size_t>(4 * blocks * rows()));
  philox_words(seed_, keys_.data(), rows(), blocks, draw, words_.data());
}

}  // namespace fetrans
